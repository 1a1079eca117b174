#include "tandem/vision/detector.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace tandem::vision {

const char* to_string(DetectionStatus s) {
  switch (s) {
    case DetectionStatus::ok:
      return "ok";
    case DetectionStatus::too_few:
      return "too_few";
    case DetectionStatus::ambiguous:
      return "ambiguous";
    case DetectionStatus::invalid_frame:
      return "invalid_frame";
  }
  return "?";
}

namespace {

constexpr uint16_t kBg = 1, kFg = 2;
constexpr uint16_t kMaxTag = 16383;  // tags 1..16383 in the top 14 bits of a mark

// One Bayer quad per cell: key from (R, (G1+G2)/2, B); colour (2R, G1+G2, 2B).
struct BayerCells {
  static constexpr int kCellBytes = 2;
  static constexpr bool kHasPre = true;
  const uint8_t* data;
  int stride;
  int o_r, o_g1, o_g2, o_b;  // byte offsets inside the quad
  const uint8_t* cell(int qx, int qy) const { return data + 2 * qy * stride + 2 * qx; }
  int row_step() const { return 2 * stride; }
  int key(const uint8_t* c) const {
    return ColorLut::kIndexR[c[o_r]] | ColorLut::kIndexGSum[c[o_g1] + c[o_g2]] |
           ColorLut::kBin[c[o_b]];
  }
  void colour(const uint8_t* c, int out[3]) const {
    out[0] = 2 * c[o_r];
    out[1] = c[o_g1] + c[o_g2];
    out[2] = 2 * c[o_b];
  }
  // Index into the (R, B) pre-test table: if that says no, no green makes the quad the
  // marker's colour (most backgrounds: the marker needs B well below R).
  int pre_key(const uint8_t* c) const {
    return (ColorLut::kBin[c[o_r]] << 5) | ColorLut::kBin[c[o_b]];
  }
};

// Two YUYV pixel pairs (a 2x2 block) per cell: key from the block means of (Y, U, V);
// colour (sum Y, 2 sum U, 2 sum V) on the same 0..1020 scale.
struct YuyvCells {
  static constexpr int kCellBytes = 4;
  static constexpr bool kHasPre = false;
  int pre_key(const uint8_t*) const { return 0; }
  const uint8_t* data;
  int stride;
  const uint8_t* cell(int qx, int qy) const { return data + 2 * qy * stride + 4 * qx; }
  int row_step() const { return 2 * stride; }
  int key(const uint8_t* c) const {
    const uint8_t* d = c + stride;
    const int y = (c[0] + c[2] + d[0] + d[2] + 2) >> 2;
    const int u = (c[1] + d[1] + 1) >> 1;
    const int v = (c[3] + d[3] + 1) >> 1;
    return ColorLut::yuv_index(y, u, v);
  }
  void colour(const uint8_t* c, int out[3]) const {
    const uint8_t* d = c + stride;
    out[0] = c[0] + c[2] + d[0] + d[2];
    out[1] = 2 * (c[1] + d[1]);
    out[2] = 2 * (c[3] + d[3]);
  }
};

BayerCells bayer_cells(const ImageView& f) {
  BayerCells b{f.data, f.stride, 0, 0, 0, 0};
  bool first_green = true;
  for (int dy = 0; dy < 2; ++dy) {
    for (int dx = 0; dx < 2; ++dx) {
      const int off = dy * f.stride + dx;
      switch (bayer_channel(f.format, dx, dy)) {
        case 0:
          b.o_r = off;
          break;
        case 2:
          b.o_b = off;
          break;
        default:
          (first_green ? b.o_g1 : b.o_g2) = off;
          first_green = false;
      }
    }
  }
  return b;
}

uint32_t region_seed(int x0, int y0, int x1, int y1, int area) {
  uint32_t h = 2166136261u;
  for (int v : {x0, y0, x1, y1, area}) {
    h ^= static_cast<uint32_t>(v);
    h *= 16777619u;
  }
  return h;
}

// Crossing of level h going outwards from index `in` (s[in] >= h) towards `stop`
// (exclusive bound, step -1 or +1). Returns NaN if none.
float crossing(const float* s, int in, int stop, int dir, float h) {
  int k = in + dir;
  while (k != stop && s[k] >= h)
    k += dir;
  if (k == stop) return NAN;
  const int inner = k - dir;  // s[inner] >= h > s[k]
  const float t = (s[inner] - h) / (s[inner] - s[k]);
  return float(inner) + float(dir) * t;
}

// Edges of one line of projections s[0..n) around the region's extreme cells `a` and `b`
// (its first and last LUT member on this line). Each edge is where s crosses the half
// level between the inside peak next to it and the background two to three cells out,
// so neither shading nor a different neighbour on each side moves it. NaN where the
// step is lower than `min_step`.
void line_edges(const float* s, int n, int a, int b, float min_step, float* left, float* right) {
  *left = *right = NAN;
  if (a - 2 >= 0) {
    const float in = std::max(s[a], s[std::min(a + 1, b)]);
    const float out = a - 3 >= 0 ? std::min(s[a - 2], s[a - 3]) : s[a - 2];
    const float h = 0.5f * (in + out);
    const int start = s[a] >= h ? a : a + 1;
    if (in - out >= min_step && start <= b) *left = crossing(s, start, -1, -1, h);
  }
  if (b + 2 < n) {
    const float in = std::max(s[b], s[std::max(b - 1, a)]);
    const float out = b + 3 < n ? std::min(s[b + 2], s[b + 3]) : s[b + 2];
    const float h = 0.5f * (in + out);
    const int start = s[b] >= h ? b : b - 1;
    if (in - out >= min_step && start >= a) *right = crossing(s, start, n, +1, h);
  }
}

}  // namespace

Detector::Detector(int width, int height, const ColorLut& lut, const DetectorConfig& config)
    : cfg_(config), width_(width), height_(height) {
  if (width < 4 || height < 4 || (width & 1) || (height & 1) || width > 8192 || height > 8192) {
    throw std::invalid_argument("Detector: frame size must be even, 4..8192 px");
  }
  if (cfg_.grid_step_px < 2 || (cfg_.grid_step_px & 1)) {
    throw std::invalid_argument("Detector: grid_step_px must be even and >= 2");
  }
  cw_ = width / 2;
  ch_ = height / 2;
  step_ = cfg_.grid_step_px / 2;
  lut_rgb_ = lut;
  lut_yuv_ = lut.to_yuv();
  pre_rb_.assign(32 * 32, 0);
  for (int i = 0; i < ColorLut::kSize; ++i) {
    if (lut[i] == ColorLut::kMarker) pre_rb_[size_t(((i >> 10) << 5) | (i & 31))] = 1;
  }
  const size_t cells = size_t(cw_) * size_t(ch_);
  marks_.assign(cells, 0);
  stack_.assign(cells, 0);
  cfg_.max_regions = std::max(cfg_.max_regions, 4);
  row_lo_.assign(size_t(ch_), 0);
  row_hi_.assign(size_t(ch_), 0);
  col_lo_.assign(size_t(cw_), 0);
  col_hi_.assign(size_t(cw_), 0);
  row_seen_.assign(size_t(ch_), 0);
  col_seen_.assign(size_t(cw_), 0);
  regions_.assign(size_t(cfg_.max_regions + 1), Region{});
  const int side = cfg_.max_bbox_px / 2 + 8;  // cells: bbox plus the 3-cell margins
  scratch_.assign(size_t(side) * size_t(side), 0.0f);
  line_.assign(size_t(side), 0.0f);
  lo_.assign(size_t(2 * side), 0.0f);
  hi_.assign(size_t(2 * side), 0.0f);
  points_.assign(size_t(4 * side), {0, 0});
  order_.assign(size_t(cfg_.max_regions + 1), 0);
}

bool Detector::begin_frame(const ImageView& f) {
  result_ = Detection{};
  n_regions_ = 0;
  if (f.data == nullptr || f.width != width_ || f.height != height_ ||
      f.stride < f.width * bytes_per_pixel(f.format)) {
    result_.status = DetectionStatus::invalid_frame;
    return false;
  }
  uint16_t tag = static_cast<uint16_t>(tag_ >> 2);
  if (++tag > kMaxTag) {
    std::fill(marks_.begin(), marks_.end(), uint16_t{0});
    tag = 1;
  }
  tag_ = static_cast<uint16_t>(tag << 2);
  return true;
}

const Detection& Detector::detect(const ImageView& frame) {
  if (!begin_frame(frame)) return result_;
  if (is_bayer(frame.format)) {
    run(bayer_cells(frame), lut_rgb_.data(), nullptr, 0);
  } else {
    run(YuyvCells{frame.data, frame.stride}, lut_yuv_.data(), nullptr, 0);
  }
  return result_;
}

const Detection& Detector::track(const ImageView& frame, const Detection& previous) {
  Marker prev[3];
  const int n_prev = std::clamp(previous.count, 0, 3);
  std::copy(previous.markers.begin(), previous.markers.begin() + n_prev, prev);
  if (!begin_frame(frame)) return result_;
  if (is_bayer(frame.format)) {
    run(bayer_cells(frame), lut_rgb_.data(), prev, n_prev);
  } else {
    run(YuyvCells{frame.data, frame.stride}, lut_yuv_.data(), prev, n_prev);
  }
  return result_;
}

template <class Cells>
void Detector::run(const Cells& cells, const uint8_t* lut, const Marker* prev, int n_prev) {
  for (int i = 0; i < n_prev; ++i) {
    const Marker& m = prev[i];
    const float half = float(cfg_.track_radius_scale) * m.radius_px + float(cfg_.track_margin_px);
    // Cell windows aligned to the global probe grid, so tracking probes a subset of the
    // full scan's probes and finds the very same regions.
    int qx0 = int(std::floor((m.x_px - half) * 0.5f)), qx1 = int(std::ceil((m.x_px + half) * 0.5f));
    int qy0 = int(std::floor((m.y_px - half) * 0.5f)), qy1 = int(std::ceil((m.y_px + half) * 0.5f));
    qx0 = std::max(0, qx0);
    qy0 = std::max(0, qy0);
    qx1 = std::min(cw_ - 1, qx1);
    qy1 = std::min(ch_ - 1, qy1);
    qx0 = (qx0 + step_ - 1) / step_ * step_;
    qy0 = (qy0 + step_ - 1) / step_ * step_;
    if (qx0 <= qx1 && qy0 <= qy1) scan(cells, lut, qx0, qx1, qy0, qy1);
  }
  if (n_prev > 0 && n_regions_ >= 3) {
    result_.tracked = true;
  } else {
    result_.full_scan = true;
    scan(cells, lut, 0, cw_ - 1, 0, ch_ - 1);
  }
  finish();
}

template <class Cells>
void Detector::scan(const Cells& cells, const uint8_t* lut, int qx0, int qx1, int qy0, int qy1) {
  const uint16_t fg = static_cast<uint16_t>(tag_ | kFg);
  const int step = step_;
  uint32_t probes = 0;
  // A local copy the compiler can keep in registers across the (rare) fill() calls.
  const Cells local = cells;
  const uint16_t* marks = marks_.data();
  const size_t cw = size_t(cw_);
  // A frame fresh from the camera's DMA is in no cache. The probe loop's look-ups depend
  // on each other, so it would wait for the cache lines of a row one at a time; one pass
  // of independent loads first (a byte per 64-byte line) lets the core fetch dozens at once.
  // Measured: 70 -> 41 us per full frame with the frame evicted, +1 us when it is cached.
  {
    const int b0 = qx0 * Cells::kCellBytes, b1 = (qx1 + 1) * Cells::kCellBytes;
    const int half = local.row_step() / 2;
    uint32_t sum = 0;
    for (int qy = qy0; qy <= qy1; qy += step) {
      const uint8_t* r0 = local.cell(0, qy);
      for (int b = b0; b < b1; b += 64)
        sum += uint32_t(r0[b]) + r0[b + half];
    }
    touched_ = touched_ + sum;  // volatile: the loads must happen
  }
  for (int qy = qy0; qy <= qy1; qy += step) {
    const uint8_t* row = local.cell(0, qy);
    const uint16_t* mrow = marks + size_t(qy) * cw;
    for (int qx = qx0; qx <= qx1; qx += step) {
      const uint8_t* c = row + qx * Cells::kCellBytes;
      if constexpr (Cells::kHasPre) {
        if (!pre_rb_[size_t(local.pre_key(c))]) continue;
      }
      if (lut[local.key(c)] != ColorLut::kMarker) continue;  // kGrow bins seed nothing
      if (mrow[qx] == fg) continue;                          // already in a region
      fill(cells, lut, qx, qy);
    }
    probes += uint32_t((qx1 - qx0) / step + 1);
  }
  result_.counters.probes += probes;
  result_.counters.cells_classified += probes;
}

template <class Cells>
void Detector::fill(const Cells& cells, const uint8_t* lut, int sx, int sy) {
  Region& g = regions_[size_t(n_regions_)];
  if (++serial_ == 0) {  // wrapped: forget every stale row/column stamp
    std::fill(row_seen_.begin(), row_seen_.end(), 0u);
    std::fill(col_seen_.begin(), col_seen_.end(), 0u);
    serial_ = 1;
  }
  const uint32_t serial = serial_;
  const uint16_t tag = tag_, fg = static_cast<uint16_t>(tag_ | kFg),
                 bg = static_cast<uint16_t>(tag_ | kBg);
  const int cw = cw_, ch = ch_;
  const int row_step = cells.row_step();
  uint16_t* marks = marks_.data();
  uint32_t* stack = stack_.data();
  int16_t *row_lo = row_lo_.data(), *row_hi = row_hi_.data();
  int16_t *col_lo = col_lo_.data(), *col_hi = col_hi_.data();
  uint32_t *row_seen = row_seen_.data(), *col_seen = col_seen_.data();
  uint32_t classified = 0;
  int x0 = sx, x1 = sx, y0 = sy, y1 = sy;
  int32_t area = 0;
  uint32_t s0 = 0, s1 = 0, s2 = 0;
  bool border = false;

  marks[size_t(sy) * size_t(cw) + size_t(sx)] = fg;
  int sp = 0;
  stack[sp++] = (uint32_t(sy) << 16) | uint32_t(sx);
  while (sp > 0) {
    const uint32_t v = stack[--sp];
    const int x = int(v & 0xFFFF), y = int(v >> 16);
    ++area;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
    if (row_seen[y] != serial) {
      row_seen[y] = serial;
      row_lo[y] = row_hi[y] = static_cast<int16_t>(x);
    } else {
      row_lo[y] = std::min<int16_t>(row_lo[y], static_cast<int16_t>(x));
      row_hi[y] = std::max<int16_t>(row_hi[y], static_cast<int16_t>(x));
    }
    if (col_seen[x] != serial) {
      col_seen[x] = serial;
      col_lo[x] = col_hi[x] = static_cast<int16_t>(y);
    } else {
      col_lo[x] = std::min<int16_t>(col_lo[x], static_cast<int16_t>(y));
      col_hi[x] = std::max<int16_t>(col_hi[x], static_cast<int16_t>(y));
    }
    const uint8_t* c = cells.cell(x, y);
    int col[3];
    cells.colour(c, col);
    s0 += uint32_t(col[0]);
    s1 += uint32_t(col[1]);
    s2 += uint32_t(col[2]);
    const size_t idx = size_t(y) * size_t(cw) + size_t(x);
    // 4-neighbours: classify on first touch, remember the verdict for this frame.
    auto visit = [&](size_t n_idx, const uint8_t* nc, int nx, int ny) {
      uint16_t& m = marks[n_idx];
      if ((m & ~uint16_t{3}) == tag) return;  // known: background, or already in this region
      ++classified;
      if (lut[cells.key(nc)]) {
        m = fg;
        stack[sp++] = (uint32_t(ny) << 16) | uint32_t(nx);
      } else {
        m = bg;
      }
    };
    if (x > 0) {
      visit(idx - 1, c - Cells::kCellBytes, x - 1, y);
    } else {
      border = true;
    }
    if (x < cw - 1) {
      visit(idx + 1, c + Cells::kCellBytes, x + 1, y);
    } else {
      border = true;
    }
    if (y > 0) {
      visit(idx - size_t(cw), c - row_step, x, y - 1);
    } else {
      border = true;
    }
    if (y < ch - 1) {
      visit(idx + size_t(cw), c + row_step, x, y + 1);
    } else {
      border = true;
    }
  }
  g.x0 = static_cast<int16_t>(x0);
  g.x1 = static_cast<int16_t>(x1);
  g.y0 = static_cast<int16_t>(y0);
  g.y1 = static_cast<int16_t>(y1);
  g.cells = area;
  g.sum[0] = s0;
  g.sum[1] = s1;
  g.sum[2] = s2;
  g.border = border;
  result_.counters.cells_classified += classified;
  ++result_.counters.regions;
  evaluate(cells, lut, g);
}

template <class Cells>
void Detector::evaluate(const Cells& cells, const uint8_t* lut, Region& g) {
  auto& c = result_.counters;
  const int wc = g.x1 - g.x0 + 1, hc = g.y1 - g.y0 + 1;
  const int w = 2 * wc, h = 2 * hc;
  if (g.border && cfg_.reject_border) {
    ++c.rejected_border;
    return;
  }
  if (std::max(w, h) > cfg_.max_bbox_px || std::min(w, h) < cfg_.min_bbox_px) {
    ++c.rejected_size;
    return;
  }
  // One cell of slack: a small blob's bbox is quantised to 2 px.
  if (double(std::max(w, h)) > cfg_.max_aspect * double(std::min(w, h)) + 2.0) {
    ++c.rejected_aspect;
    return;
  }
  // Every row of a connected region between y0 and y1 holds at least one of its cells.
  int32_t solid = 0;
  for (int y = g.y0; y <= g.y1; ++y)
    solid += row_hi_[size_t(y)] - row_lo_[size_t(y)] + 1;
  g.solid = solid;
  if (4 * solid < cfg_.min_area_px) {
    ++c.rejected_size;
    return;
  }
  const double fill = double(solid) / (double(wc) * double(hc));
  const bool big = std::min(w, h) >= cfg_.fill_check_min_px;
  if (fill < cfg_.min_fill || (big && fill > cfg_.max_fill)) {
    ++c.rejected_fill;
    return;
  }
  int n = 0;
  if (!measure(cells, lut, g, &n)) {
    ++c.rejected_contrast;
    return;
  }
  if (g.radius_px < float(cfg_.min_radius_px)) {
    ++c.rejected_size;
    return;
  }
  // Roundness: the RHT on the sub-pixel edge points, their second moments made isotropic
  // first (a ball drawn out by motion blur is an ellipse; a square stays a square).
  EdgePoint* pts = points_.data();
  float mx, my;
  normalize_moments(pts, n, &mx, &my);
  const RhtResult rht = rht_circle_test(pts, n, mx, my, g.radius_px,
                                        region_seed(g.x0, g.y0, g.x1, g.y1, g.cells), cfg_.rht);
  g.roundness = rht.inlier_fraction;
  g.votes = rht.vote_fraction;
  if (!rht.round) {
    ++c.rejected_roundness;
    return;
  }
  ++c.round_regions;
  if (n_regions_ >= cfg_.max_regions) {
    ++c.region_overflow;
    return;
  }
  ++n_regions_;
}

void Detector::finish() {
  const int n = n_regions_;
  for (int i = 0; i < n; ++i)
    order_[size_t(i)] = i;
  // Largest first; ties broken by position so the choice does not depend on scan order.
  auto before = [&](int a, int b) {
    const Region& p = regions_[size_t(a)];
    const Region& q = regions_[size_t(b)];
    if (p.solid != q.solid) return p.solid > q.solid;
    if (p.y0 != q.y0) return p.y0 < q.y0;
    return p.x0 < q.x0;
  };
  constexpr int kTop = 8;
  const int top = std::min(n, kTop);
  std::partial_sort(order_.begin(), order_.begin() + top, order_.begin() + n, before);
  // The largest consistent triple (by total area) among the largest eight.
  auto consistent = [&](int i, int j, int k) {
    const Region* t[3] = {&regions_[size_t(order_[size_t(i)])],
                          &regions_[size_t(order_[size_t(j)])],
                          &regions_[size_t(order_[size_t(k)])]};
    const float rmax = std::max({t[0]->radius_px, t[1]->radius_px, t[2]->radius_px});
    const float rmin = std::min({t[0]->radius_px, t[1]->radius_px, t[2]->radius_px});
    if (cfg_.max_radius_ratio > 0 && rmax > float(cfg_.max_radius_ratio) * rmin) return false;
    if (cfg_.max_spread_radii > 0) {
      const float lim = float(cfg_.max_spread_radii) *
                        (t[0]->radius_px + t[1]->radius_px + t[2]->radius_px) / 3.0f;
      for (int a = 0; a < 3; ++a) {
        const Region* p = t[a];
        const Region* q = t[(a + 1) % 3];
        const float dx = p->cx_px - q->cx_px, dy = p->cy_px - q->cy_px;
        if (dx * dx + dy * dy > lim * lim) return false;
      }
    }
    return true;
  };
  int pick[3] = {0, 1, 2};
  bool found = top < 3;  // fewer than three: nothing to choose
  if (top >= 3) {
    int32_t best = -1;
    for (int i = 0; i < top; ++i) {
      for (int j = i + 1; j < top; ++j) {
        for (int k = j + 1; k < top; ++k) {
          const int32_t area = regions_[size_t(order_[size_t(i)])].solid +
                               regions_[size_t(order_[size_t(j)])].solid +
                               regions_[size_t(order_[size_t(k)])].solid;
          if (area <= best || !consistent(i, j, k)) continue;
          best = area;
          pick[0] = i;
          pick[1] = j;
          pick[2] = k;
          found = true;
        }
      }
    }
  }
  const int count = std::min(n, 3);
  int32_t smallest = 0;
  for (int i = 0; i < count; ++i) {
    const Region& g = regions_[size_t(order_[size_t(pick[i])])];
    smallest = i == 0 ? g.solid : std::min(smallest, g.solid);
    Marker& m = result_.markers[size_t(i)];
    m.x_px = g.cx_px;
    m.y_px = g.cy_px;
    m.bbox_x_px = float(g.x0 + g.x1) + 0.5f;
    m.bbox_y_px = float(g.y0 + g.y1) + 0.5f;
    m.radius_px = g.radius_px;
    m.roundness = g.roundness;
    m.votes = g.votes;
    m.area_px = 4 * g.solid;
    m.x0_px = static_cast<int16_t>(2 * g.x0);
    m.y0_px = static_cast<int16_t>(2 * g.y0);
    m.x1_px = static_cast<int16_t>(2 * g.x1 + 1);
    m.y1_px = static_cast<int16_t>(2 * g.y1 + 1);
  }
  std::sort(result_.markers.begin(), result_.markers.begin() + count,
            [](const Marker& a, const Marker& b) { return a.y_px < b.y_px; });
  result_.count = count;
  result_.status = count < 3 ? DetectionStatus::too_few : DetectionStatus::ok;
  if (count < 3) return;
  if (!found) {  // three round regions, but no three of them can be the pattern
    result_.status = DetectionStatus::too_few;
    return;
  }
  // Ambiguous: another round region, nearly as large as the smallest chosen one, that
  // could stand in for one of the three.
  for (int i = 0; i < top; ++i) {
    if (i == pick[0] || i == pick[1] || i == pick[2]) continue;
    if (double(regions_[size_t(order_[size_t(i)])].solid) <
        cfg_.ambiguity_area_ratio * double(smallest)) {
      continue;
    }
    if (consistent(i, pick[1], pick[2]) || consistent(pick[0], i, pick[2]) ||
        consistent(pick[0], pick[1], i)) {
      result_.status = DetectionStatus::ambiguous;
      break;
    }
  }
}

template <class Cells>
bool Detector::measure(const Cells& cells, const uint8_t* lut, Region& g, int* n_points) {
  // Window: bbox plus 3 cells, clipped to the image.
  const int X0 = std::max(0, g.x0 - 3), X1 = std::min(cw_ - 1, g.x1 + 3);
  const int Y0 = std::max(0, g.y0 - 3), Y1 = std::min(ch_ - 1, g.y1 + 3);
  const int W = X1 - X0 + 1, H = Y1 - Y0 + 1;
  // Background: mean colour of the window's outer ring, LUT members left out.
  double bg[3] = {0, 0, 0};
  int n_bg = 0;
  auto add_bg = [&](int x, int y) {
    const uint8_t* c = cells.cell(x, y);
    if (lut[cells.key(c)]) return;
    int col[3];
    cells.colour(c, col);
    bg[0] += col[0];
    bg[1] += col[1];
    bg[2] += col[2];
    ++n_bg;
  };
  for (int x = X0; x <= X1; ++x) {
    add_bg(x, Y0);
    add_bg(x, Y1);
  }
  for (int y = Y0 + 1; y < Y1; ++y) {
    add_bg(X0, y);
    add_bg(X1, y);
  }
  if (n_bg == 0) return false;
  float mg[3], d[3];
  for (int k = 0; k < 3; ++k) {
    mg[k] = float(bg[k] / n_bg);
    d[k] = float(g.sum[k]) / float(g.cells) - mg[k];
  }
  const float dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  if (dd < 16.0f) return false;  // no colour contrast to measure with
  // s = 0 on the background mean, 1 on the region mean; linear in the ball's coverage of
  // a cell, because colours mix linearly at an edge.
  const float k0 = d[0] / dd, k1 = d[1] / dd, k2 = d[2] / dd;
  const float off = k0 * mg[0] + k1 * mg[1] + k2 * mg[2];
  float* s = scratch_.data();
  for (int y = Y0; y <= Y1; ++y) {
    float* out = s + (y - Y0) * W;
    const uint8_t* c = cells.cell(X0, y);
    for (int x = 0; x < W; ++x, c += Cells::kCellBytes) {
      int col[3];
      cells.colour(c, col);
      out[x] = k0 * float(col[0]) + k1 * float(col[1]) + k2 * float(col[2]) - off;
    }
  }
  // Edges of every row (lo_/hi_[0..H)) and column (lo_/hi_[H..H+W)) of the region,
  // anchored on its extreme cells from the fill; NaN where there is none.
  constexpr float kMinStep = 0.25f;
  float max_row = 0, max_col = 0;
  for (int y = 0; y < H; ++y) {
    const int ay = Y0 + y;
    float l = NAN, r = NAN;
    if (ay >= g.y0 && ay <= g.y1) {
      line_edges(s + y * W, W, row_lo_[size_t(ay)] - X0, row_hi_[size_t(ay)] - X0, kMinStep, &l,
                 &r);
    }
    lo_[size_t(y)] = l;
    hi_[size_t(y)] = r;
    if (r - l > max_row) max_row = r - l;
  }
  float* col = line_.data();
  for (int x = 0; x < W; ++x) {
    const int ax = X0 + x;
    float t = NAN, b = NAN;
    if (ax >= g.x0 && ax <= g.x1) {
      for (int y = 0; y < H; ++y)
        col[y] = s[y * W + x];
      line_edges(col, H, col_lo_[size_t(ax)] - Y0, col_hi_[size_t(ax)] - Y0, kMinStep, &t, &b);
    }
    lo_[size_t(H + x)] = t;
    hi_[size_t(H + x)] = b;
    if (b - t > max_col) max_col = b - t;
  }
  // Chord midpoints: each row's lies on the vertical line through the centre (for a
  // circle or an axis-aligned ellipse; nearly so for any near-circular one). Short chords
  // cross the edge at a grazing angle: leave them out and weight the rest by length.
  // Every edge of a line that is not much shorter than the longest is a contour point
  // for the roundness test.
  double sw_x = 0, sm_x = 0, sw_y = 0, sm_y = 0;
  EdgePoint* pts = points_.data();
  int n = 0;
  for (int i = 0; i < H + W; ++i) {
    const bool row = i < H;
    const float l = lo_[size_t(i)], r = hi_[size_t(i)];
    const float across = 2.0f * float(row ? Y0 + i : X0 + i - H) + 0.5f;  // px
    const float base = float(row ? X0 : Y0);
    const float max_len = row ? max_row : max_col;
    // A line's extent from the fill tells whether it is a short one even with one edge.
    const int ext = row ? (Y0 + i >= g.y0 && Y0 + i <= g.y1
                               ? row_hi_[size_t(Y0 + i)] - row_lo_[size_t(Y0 + i)] + 1
                               : 0)
                        : (X0 + i - H >= g.x0 && X0 + i - H <= g.x1
                               ? col_hi_[size_t(X0 + i - H)] - col_lo_[size_t(X0 + i - H)] + 1
                               : 0);
    if (float(ext) < 0.5f * max_len - 1.0f) continue;
    for (const float e : {l, r}) {
      if (!std::isfinite(e)) continue;
      const float along = 2.0f * (base + e) + 0.5f;
      pts[n++] = row ? EdgePoint{along, across} : EdgePoint{across, along};
    }
    const float len = r - l;
    if (!(len >= 0.6f * max_len)) continue;  // also skips lines without both edges
    (row ? sw_x : sw_y) += len;
    (row ? sm_x : sm_y) += double(len) * (2.0 * (base + 0.5 * (l + r)) + 0.5);
  }
  // A region whose edges could be measured on few of its lines is not a clean blob.
  if (n < std::max(6, (g.x1 - g.x0 + 1) + (g.y1 - g.y0 + 1))) return false;
  if (sw_x <= 0 || sw_y <= 0) return false;
  g.cx_px = float(sm_x / sw_x);
  g.cy_px = float(sm_y / sw_y);
  g.radius_px = 0.5f * (max_row + max_col);  // chord lengths in cells = diameters / 2 px
  if (cfg_.subpixel == SubpixelMethod::centroid) {
    double sw = 0, sx = 0, sy = 0;
    for (int y = 0; y < H; ++y) {
      for (int x = 0; x < W; ++x) {
        const float w = std::clamp(s[y * W + x], 0.0f, 1.0f);
        sw += w;
        sx += w * x;
        sy += w * y;
      }
    }
    g.cx_px = float(2.0 * (X0 + sx / sw) + 0.5);
    g.cy_px = float(2.0 * (Y0 + sy / sw) + 0.5);
  }
  *n_points = n;
  return true;
}

}  // namespace tandem::vision
