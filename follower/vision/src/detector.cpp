#include "tandem/vision/detector.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "cells.hpp"
#include "line_edges.hpp"
#include "member_gap.hpp"

namespace tandem::vision {

const char* to_string(DetectionStatus s) {
  switch (s) {
    case DetectionStatus::Ok:
      return "ok";
    case DetectionStatus::TooFew:
      return "too_few";
    case DetectionStatus::Ambiguous:
      return "ambiguous";
    case DetectionStatus::InvalidFrame:
      return "invalid_frame";
  }
  return "?";
}

namespace {

using detail::bayer_cells;
using detail::BayerCells;
using detail::line_edges;
using detail::YuyvCells;

// A cell's state in its mark: background, a member of the region grown, or a member found
// whose row span is not grown yet (only while a fill runs).
constexpr uint16_t kBg = 1, kFg = 2, kSeen = 3;
constexpr uint16_t kMaxTag = 16383;  // tags 1..16383 in the top 14 bits of a mark
// The scan prefetches this many probe rows ahead: with the vector pre-filter a probe row
// takes ~0.2 us, less than a line's trip from memory (bench_vision: 2 and 3 rows ahead cost
// 4-7 us less on a cold frame than 1).
constexpr int kAhead = 3;
// The triple is chosen among the kTop largest round regions: kMaxTriples triples.
constexpr int kTop = 8;
constexpr int kMaxTriples = kTop * (kTop - 1) * (kTop - 2) / 6;

uint32_t region_seed(int x0, int y0, int x1, int y1, int area) {
  uint32_t h = 2166136261u;
  for (int v : {x0, y0, x1, y1, area}) {
    h ^= static_cast<uint32_t>(v);
    h *= 16777619u;
  }
  return h;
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
  raw_points_.assign(size_t(4 * side), {0, 0});
  order_.assign(size_t(cfg_.max_regions + 1), 0);
  arc_points_.assign(size_t(cfg_.max_regions + 1) * size_t(kArcPoints), {0, 0});
}

bool Detector::begin_frame(const ImageView& f) {
  result_ = Detection{};
  n_regions_ = 0;
  if (f.data == nullptr || f.width != width_ || f.height != height_ ||
      f.stride < f.width * bytes_per_pixel(f.format)) {
    result_.status = DetectionStatus::InvalidFrame;
    return false;
  }
  next_tag();
  frame_ = f;
  return true;
}

// A new tag: every cell's cached verdict becomes unknown.
void Detector::next_tag() {
  uint16_t tag = static_cast<uint16_t>(tag_ >> 2);
  if (++tag > kMaxTag) {
    std::fill(marks_.begin(), marks_.end(), uint16_t{0});
    tag = 1;
  }
  tag_ = static_cast<uint16_t>(tag << 2);
}

// This frame's gains (held_gains) as bin tables, rebuilt only when they change; true if
// they did.
bool Detector::apply_gains(const std::optional<WhiteBalanceGains>& est) {
  const WhiteBalanceGains last = bins_.gains;
  const WhiteBalanceGains g = held_gains(est, last, cfg_.white_balance);
  balanced_bins(g, &bins_);
  result_.gain_r = g.r;
  result_.gain_b = g.b;
  return g.r != last.r || g.b != last.b;
}

const Detection& Detector::detect(const ImageView& frame) {
  if (!begin_frame(frame)) return result_;
  scan_frame(frame);
  finish();
  return result_;
}

// The windows use the last full scan's gains, as the light changes over seconds: a new
// light is picked up by the next full scan, which runs whenever the windows find fewer
// than three round regions.
const Detection& Detector::track(const ImageView& frame, const Detection& previous) {
  Marker prev[3];
  const int n_prev = std::clamp(previous.count, 0, 3);
  std::copy(previous.markers.begin(), previous.markers.begin() + n_prev, prev);
  if (!begin_frame(frame)) return result_;
  const bool bayer = is_bayer(frame.format);
  if (n_prev > 0) {
    if (bayer) {
      // No full scan yet: this frame's own gains, from a pass of their own (once).
      if (!(bins_.gains.r > 0.0f)) apply_gains(grey_world_gains(frame, cfg_.white_balance));
      result_.gain_r = bins_.gains.r;
      result_.gain_b = bins_.gains.b;
      scan_windows(bayer_cells(frame, &bins_), lut_rgb_.data(), prev, n_prev);
    } else {
      scan_windows(YuyvCells{frame.data, frame.stride}, lut_yuv_.data(), prev, n_prev);
    }
    if (n_regions_ >= 3) {
      result_.tracked = true;
      finish();
      return result_;
    }
  }
  scan_frame(frame);
  finish();
  return result_;
}

// Probes windows around the previous markers, aligned to the global probe grid, so
// tracking probes a subset of the full scan's probes and finds the very same regions.
template <class Cells>
void Detector::scan_windows(const Cells& cells, const uint8_t* lut, const Marker* prev,
                            int n_prev) {
  for (int i = 0; i < n_prev; ++i) {
    const Marker& m = prev[i];
    const float half = float(cfg_.track_radius_scale) * m.radius_px + float(cfg_.track_margin_px);
    int qx0 = int(std::floor((m.x_px - half) * 0.5f)), qx1 = int(std::ceil((m.x_px + half) * 0.5f));
    int qy0 = int(std::floor((m.y_px - half) * 0.5f)), qy1 = int(std::ceil((m.y_px + half) * 0.5f));
    qx0 = std::max(0, qx0);
    qy0 = std::max(0, qy0);
    qx1 = std::min(cw_ - 1, qx1);
    qy1 = std::min(ch_ - 1, qy1);
    qx0 = (qx0 + step_ - 1) / step_ * step_;
    qy0 = (qy0 + step_ - 1) / step_ * step_;
    if (qx0 <= qx1 && qy0 <= qy1) scan(cells, lut, qx0, qx1, qy0, qy1, true, nullptr);
  }
}

// The full scan, on the last gains (identity before any): the light changes over seconds,
// so in a running loop they are this frame's too. The scan takes the frame's grey world
// from its own probe rows as it reads them (the samples are a subset of the probes), and
// only if that gives other gains does it start over with them, on cached lines now; a
// frame is thus always classified with its own white balance. After track()'s windows
// (which ran on the last gains too) the full scan continues with their cells' verdicts.
void Detector::scan_frame(const ImageView& frame) {
  result_.full_scan = true;
  if (!is_bayer(frame.format)) {
    scan(YuyvCells{frame.data, frame.stride}, lut_yuv_.data(), 0, cw_ - 1, 0, ch_ - 1, true,
         nullptr);
    return;
  }
  if (!(bins_.gains.r > 0.0f)) balanced_bins(WhiteBalanceGains{}, &bins_);
  result_.gain_r = bins_.gains.r;
  result_.gain_b = bins_.gains.b;
  const BayerCells cells = bayer_cells(frame, &bins_);
  GreyWorld grey(frame, cfg_.white_balance);
  scan(cells, lut_rgb_.data(), 0, cw_ - 1, 0, ch_ - 1, true, &grey);
  if (!apply_gains(grey.gains())) return;
  next_tag();  // the verdicts so far are the old gains'
  n_regions_ = 0;
  result_.counters = DetectionCounters{};
  result_.rebalanced = true;
  scan(cells, lut_rgb_.data(), 0, cw_ - 1, 0, ch_ - 1, false, nullptr);
}

template <class Cells>
void Detector::scan(const Cells& cells, const uint8_t* lut, int qx0, int qx1, int qy0, int qy1,
                    bool cold, GreyWorld* grey) {
  const uint16_t fg = static_cast<uint16_t>(tag_ | kFg);
  const int step = step_;
  uint32_t probes = 0;
  // A local copy the compiler can keep in registers across the (rare) fill() calls.
  const Cells local = cells;
  const uint16_t* marks = marks_.data();
  const size_t cw = size_t(cw_);
  // `cold` (the frame is fresh from the camera's DMA, in no cache): load the first kAhead
  // probe rows' cells now, and while each probe row is scanned prefetch the one kAhead rows
  // on (every pixel row of it: the fills and measurements read the rows between the probes too).
  if (cold) fetch_rows(local, qx0, qx1, qy0, std::min(qy1, qy0 + kAhead * step - 1), false);
  if constexpr (Cells::kHasPre) update_probe_filter();
  const detail::ProbeFilter pf = probe_filter_;
  const bool seed_grow = cfg_.seed_in_grow_block;
  for (int qy = qy0; qy <= qy1; qy += step) {
    const uint8_t* row = local.cell(0, qy);
    const uint16_t* mrow = marks + size_t(qy) * cw;
    if (cold && qy + kAhead * step <= qy1) {
      const int next = qy + kAhead * step;
      fetch_rows(local, qx0, qx1, next, std::min(qy1, next + step - 1), true);
    }
    auto probe = [&](int qx) {
      const uint8_t* c = row + qx * Cells::kCellBytes;
      if constexpr (Cells::kHasPre) {
        if (!pre_rb_[size_t(local.pre_key(c))]) return;
      }
      const uint8_t v = lut[local.key(c)];
      if (v == ColorLut::kGrow && seed_grow) seed_block(cells, lut, qx, qy);
      if (v != ColorLut::kMarker) return;  // kGrow bins seed nothing themselves
      if (mrow[qx] == fg) return;          // already in a region
      fill(cells, lut, qx, qy, false);
    };
    int qx = qx0;
    if constexpr (Cells::kHasPre) {
      // 32 cells (16 probes) at a time through the vector pre-filter, in the same order.
      for (; step == 2 && qx + 31 <= qx1; qx += 32) {
        if (!local.any_candidate16(row + qx * Cells::kCellBytes, pf)) continue;
        for (int k = qx; k < qx + 32; k += 2)
          probe(k);
      }
    }
    for (; qx <= qx1; qx += step)
      probe(qx);
    if (grey != nullptr) {  // the grey world's rows of this band, cached by now
      for (int r = qy; r < std::min(qy + step, qy1 + 1); ++r) {
        if (grey->samples_row(r)) grey->add_row(r);
      }
    }
    probes += uint32_t((qx1 - qx0) / step + 1);
  }
  result_.counters.probes += probes;
  result_.counters.cells_classified += probes;
}

// A probe in the grow box: the first cell of its block (the step x step cells from it, right
// and down) in the seed box and in no region yet seeds one. A far dim ball's seed-coloured
// core can be 2 x 2 cells between the probes, its grow-coloured disc not (docs/vision.md §1.3).
template <class Cells>
void Detector::seed_block(const Cells& cells, const uint8_t* lut, int qx, int qy) {
  const uint16_t fg = static_cast<uint16_t>(tag_ | kFg);
  const int x1 = std::min(cw_ - 1, qx + step_ - 1), y1 = std::min(ch_ - 1, qy + step_ - 1);
  for (int y = qy; y <= y1; ++y) {
    for (int x = y == qy ? qx + 1 : qx; x <= x1; ++x) {
      ++result_.counters.cells_classified;
      if (lut[cells.key(cells.cell(x, y))] != ColorLut::kMarker) continue;
      if (marks_[size_t(y) * size_t(cw_) + size_t(x)] == fg) continue;
      fill(cells, lut, x, y, true);
    }
  }
}

// Whether a probe of the grid in the seed box lies in the region just grown (its members
// are this frame's foreground; row_lo_/row_hi_ its rows' extremes).
template <class Cells>
bool Detector::probe_seeds(const Cells& cells, const uint8_t* lut, const Region& r) const {
  const uint16_t fg = static_cast<uint16_t>(tag_ | kFg);
  for (int y = (r.y0 + step_ - 1) / step_ * step_; y <= r.y1; y += step_) {
    const int lo = row_lo_[size_t(y)], hi = row_hi_[size_t(y)];
    for (int x = (lo + step_ - 1) / step_ * step_; x <= hi; x += step_) {
      if (marks_[size_t(y) * size_t(cw_) + size_t(x)] != fg) continue;
      if (lut[cells.key(cells.cell(x, y))] == ColorLut::kMarker) return true;
    }
  }
  return false;
}

// The vector pre-filter for the frame's gains (cells.hpp), rebuilt when they change.
void Detector::update_probe_filter() {
  if (probe_gains_.r == bins_.gains.r && probe_gains_.b == bins_.gains.b) return;
  probe_filter_ = detail::probe_filter(pre_rb_.data(), bins_);
  probe_gains_ = bins_.gains;
}

// Every 64-byte line of the pixel rows of cell rows qy0..qy1 between cells qx0 and qx1, in
// address order (the hardware prefetcher follows): a software prefetch each, or, with
// `prefetch` false, a load each (independent loads: the core keeps dozens of misses in
// flight, where the probe loop alone would wait for them). docs/vision.md §3.3.
template <class Cells>
void Detector::fetch_rows(const Cells& cells, int qx0, int qx1, int qy0, int qy1, bool prefetch) {
  const int half = cells.row_step() / 2;  // a cell's second pixel row (bytes)
  uint32_t sum = 0;
  for (int qy = qy0; qy <= qy1; ++qy) {
    for (int r = 0; r < 2; ++r) {
      const uint8_t* first = cells.cell(qx0, qy) + r * half;
      const uint8_t* last = cells.cell(qx1, qy) + r * half + (Cells::kCellBytes - 1);
      // `first`, then the start of each later line up to `last`
      const uintptr_t a0 = (reinterpret_cast<uintptr_t>(first) | 63) + 1;
      const uintptr_t a1 = reinterpret_cast<uintptr_t>(last);
      if (prefetch) {
        __builtin_prefetch(first);
        for (uintptr_t a = a0; a <= a1; a += 64)
          __builtin_prefetch(reinterpret_cast<const uint8_t*>(a));
      } else {
        sum += *first;
        for (uintptr_t a = a0; a <= a1; a += 64)
          sum += *reinterpret_cast<const uint8_t*>(a);
      }
    }
  }
  if (!prefetch) touched_ = touched_ + sum;  // volatile: the loads must happen
}

template <class Cells>
void Detector::fill(const Cells& cells, const uint8_t* lut, int sx, int sy, bool block_seed) {
  const uint32_t serial = next_serial();
  Flood f{marks_.data(),
          stack_.data(),
          0,
          0,
          tag_,
          static_cast<uint16_t>(tag_ | kFg),
          static_cast<uint16_t>(tag_ | kBg),
          static_cast<uint16_t>(tag_ | kSeen)};
  Growth g{sx, sy, sx, sy};
  f.marks[size_t(sy) * size_t(cw_) + size_t(sx)] = f.seen;
  f.stack[f.sp++] = (uint32_t(sy) << 16) | uint32_t(sx);
  while (f.sp > 0) {
    const uint32_t v = f.stack[--f.sp];
    const int x = int(v & 0xFFFF), y = int(v >> 16);
    if (f.marks[size_t(y) * size_t(cw_) + size_t(x)] == f.fg) continue;  // in a span grown since
    grow_span(cells, lut, f, g, x, y, serial);
  }
  result_.counters.cells_classified += f.classified;
  ++result_.counters.regions;
  Region& r = regions_[size_t(n_regions_)];
  r.x0 = static_cast<int16_t>(g.x0);
  r.x1 = static_cast<int16_t>(g.x1);
  r.y0 = static_cast<int16_t>(g.y0);
  r.y1 = static_cast<int16_t>(g.y1);
  r.cells = g.cells;
  std::copy(g.sum, g.sum + 3, r.sum);
  r.border = g.border;
  // A probe of the seed box further on may lie in a region seed_block grew.
  r.from_block = block_seed && !probe_seeds(cells, lut, r);
  evaluate(cells, lut, r);
}

uint32_t Detector::next_serial() {
  if (++serial_ == 0) {  // wrapped: forget every stale row/column stamp
    std::fill(row_seen_.begin(), row_seen_.end(), 0u);
    std::fill(col_seen_.begin(), col_seen_.end(), 0u);
    serial_ = 1;
  }
  return serial_;
}

// Extreme cells of row y (a span xl..xr) and column x (cell y) of the region being grown
// (stamped `serial`).
inline void Detector::note_row(int y, int xl, int xr, uint32_t serial) {
  const auto lo = static_cast<int16_t>(xl), hi = static_cast<int16_t>(xr);
  if (row_seen_[size_t(y)] != serial) {
    row_seen_[size_t(y)] = serial;
    row_lo_[size_t(y)] = lo;
    row_hi_[size_t(y)] = hi;
  } else {
    row_lo_[size_t(y)] = std::min(row_lo_[size_t(y)], lo);
    row_hi_[size_t(y)] = std::max(row_hi_[size_t(y)], hi);
  }
}

inline void Detector::note_column(int x, int y, uint32_t serial) {
  const auto sy = static_cast<int16_t>(y);
  if (col_seen_[size_t(x)] != serial) {
    col_seen_[size_t(x)] = serial;
    col_lo_[size_t(x)] = col_hi_[size_t(x)] = sy;
  } else {
    col_lo_[size_t(x)] = std::min(col_lo_[size_t(x)], sy);
    col_hi_[size_t(x)] = std::max(col_hi_[size_t(x)], sy);
  }
}

// Whether cell x of row `mrow` (cell row y) joins the span grown beside it: a member found
// before (kSeen) or, classified now on first touch, in the LUT; it is then marked a member
// (kFg), else background.
template <class Cells>
inline bool Detector::joins(const Cells& cells, const uint8_t* lut, Flood& f, uint16_t* mrow, int x,
                            int y) {
  uint16_t& m = mrow[x];
  if ((m & ~uint16_t{3}) == f.tag) {  // known
    const bool seen = m == f.seen;
    if (seen) m = f.fg;
    return seen;
  }
  ++f.classified;
  const bool member = lut[cells.key(cells.cell(x, y))] != 0;
  m = member ? f.fg : f.bg;
  return member;
}

// The span of row y through the member (x, y): its run of members to the left and right
// (classified on first touch), each taken into the region; then the cells above and below
// the span, each classified on first touch and its members pushed. A scanline fill touches
// the same cells as a 4-neighbour one (the members and their 4-neighbours) with far fewer
// unpredictable branches: a row's verdicts come in runs.
template <class Cells>
void Detector::grow_span(const Cells& cells, const uint8_t* lut, Flood& f, Growth& g, int x, int y,
                         uint32_t serial) {
  uint16_t* mrow = f.marks + size_t(y) * size_t(cw_);
  mrow[x] = f.fg;
  int xl = x, xr = x;
  while (xl > 0 && joins(cells, lut, f, mrow, xl - 1, y))
    --xl;
  while (xr < cw_ - 1 && joins(cells, lut, f, mrow, xr + 1, y))
    ++xr;
  g.border |= xl == 0 || xr == cw_ - 1 || y == 0 || y == ch_ - 1;
  g.x0 = std::min(g.x0, xl);
  g.x1 = std::max(g.x1, xr);
  g.y0 = std::min(g.y0, y);
  g.y1 = std::max(g.y1, y);
  g.cells += xr - xl + 1;
  note_row(y, xl, xr, serial);
  const uint8_t* c = cells.cell(xl, y);
  for (int cx = xl; cx <= xr; ++cx, c += Cells::kCellBytes) {
    note_column(cx, y, serial);
    int col[3];
    cells.colour(c, col);
    g.sum[0] += uint32_t(col[0]);
    g.sum[1] += uint32_t(col[1]);
    g.sum[2] += uint32_t(col[2]);
  }
  // A cold frame: the fill grows down past the scan's prefetch, and the measurement window
  // reaches 3 cells below the region; fetch those rows while the fill works.
  const uint8_t* below = cells.cell(xl, std::min(y + 3, ch_ - 1));
  __builtin_prefetch(below);
  __builtin_prefetch(below + cells.row_step() / 2);
  if (y > 0) seed_row(cells, lut, f, xl, xr, y - 1);
  if (y < ch_ - 1) seed_row(cells, lut, f, xl, xr, y + 1);
}

// Cells xl..xr of row y beside a span: each classified on first touch, members pushed.
template <class Cells>
inline void Detector::seed_row(const Cells& cells, const uint8_t* lut, Flood& f, int xl, int xr,
                               int y) {
  uint16_t* mrow = f.marks + size_t(y) * size_t(cw_);
  const uint8_t* c = cells.cell(xl, y);
  for (int x = xl; x <= xr; ++x, c += Cells::kCellBytes) {
    uint16_t& m = mrow[x];
    if ((m & ~uint16_t{3}) == f.tag) continue;  // known: background, or in this region
    ++f.classified;
    if (lut[cells.key(c)]) {
      m = f.seen;
      f.stack[f.sp++] = (uint32_t(y) << 16) | uint32_t(x);
    } else {
      m = f.bg;
    }
  }
}

template <class Cells>
void Detector::evaluate(const Cells& cells, const uint8_t* lut, Region& g) {
  auto& c = result_.counters;
  if (!passes_shape(g)) return;
  int n = 0;
  if (!measure(cells, lut, g, &n)) {
    ++c.rejected_contrast;
    return;
  }
  if (g.radius_px < float(cfg_.min_radius_px)) {
    ++c.rejected_size;
    return;
  }
  if (!round_enough(g, n)) return;
  if (g.from_block && g.ragged) {  // a grow-box region: only a clean circle makes it a ball
    ++c.rejected_roundness;
    return;
  }
  if (!g.partial && arc_centre(g)) outer_arc_centre(g, raw_points_.data(), n, g.long_chord_px);
  keep_arc(g, n);
  ++(g.ragged ? c.ragged_regions : c.round_regions);
  if (n_regions_ >= cfg_.max_regions) {
    ++c.region_overflow;
    return;
  }
  ++n_regions_;
}

// Roundness: the RHT on the sub-pixel edge points, their second moments made isotropic
// first (a ball drawn out by motion blur is an ellipse; a square stays a square). Sets
// g.partial, g.ragged, g.roundness, g.votes; false (counted) if the region is no ball.
bool Detector::round_enough(Region& g, int n) {
  auto& c = result_.counters;
  EdgePoint* pts = points_.data();
  // The points before normalisation: the partial test, the outer-arc fit and the arc every
  // kept region keeps for its triple's refit (keep_arc) read them.
  std::copy(pts, pts + n, raw_points_.data());
  float mx, my;
  const float axis_ratio = normalize_moments(pts, n, &mx, &my);
  // The bbox aspect test again on the edge points' moments: a grown region's bbox takes
  // in the blurred rim, which makes a long ellipse look squarer than it is. A ball that a
  // rotor guard cuts along a chord is long too: it may still pass as a partial one.
  const float short_px = 2.0f * float(std::min(g.x1 - g.x0, g.y1 - g.y0) + 1);
  // A one-sided region (one_sided_centre) or a half disc (passes_shape) takes the same way:
  // only a circle can centre it.
  const bool elongated =
      g.one_sided || g.half_disc || axis_ratio > float(cfg_.max_aspect) * (1.0f + 1.0f / short_px);
  const uint32_t seed = region_seed(g.x0, g.y0, g.x1, g.y1, g.cells);
  if (elongated && !cfg_.elongated_partial) {
    ++c.rejected_aspect;
    return false;
  }
  RhtResult rht;
  if (!elongated) rht = rht_circle_test(pts, n, mx, my, g.radius_px, seed, cfg_.rht);
  g.partial = g.cap = false;
  // A ragged contour may be a ball cut by a rotor guard (its centre is then the circle's);
  // otherwise it is round only by the loose thresholds: a dim, noisy or blurred ball, or
  // a square or some clutter, which only the pattern tests of the triple tell apart.
  g.ragged = false;
  if (!rht.round || rht.inlier_fraction < float(cfg_.whole_inlier_fraction) ||
      rht.vote_fraction < float(cfg_.whole_vote_fraction)) {
    const RhtResult p = partial_circle(g, n, seed, elongated);
    g.ragged = rht.round && !p.round;  // round by the loose thresholds only
    if (!g.ragged) rht = p;
    // Long edge points that fit a circle after all: a cut ball, or a long piece of clutter
    // with a round end; only a triple can tell, where it ranks below the clean regions.
    g.ragged |= elongated;
  }
  g.roundness = rht.inlier_fraction;
  g.votes = rht.vote_fraction;
  // No circle test passed, but a ball seen only in part (a lit cap, a crescent) may still
  // be one: a cap, which only a triple can confirm, by the circle of the radius its two
  // partners imply through its outer arc (confirm_cap). Its radius is the longest chord's.
  if (!rht.round && cfg_.cap_min_fraction > 0 && second_chance(g)) {
    g.cap = g.partial = g.ragged = true;
    g.radius_px = g.long_chord_px;
    return true;
  }
  if (!rht.round) {
    ++(elongated ? c.rejected_aspect : c.rejected_roundness);
    return false;
  }
  return true;
}

// Second chance, on the raw edge points (no moment normalisation: it bends the arc of a
// ball partly hidden by a rotor guard, or of one whose shaded side is lost): a circle
// through most of them. Below the main inlier fraction the region is a partial ball, its
// centre and radius taken from the circle, as its chords are cut short.
RhtResult Detector::partial_circle(Region& g, int n, uint32_t seed, bool elongated) {
  RhtResult none;
  if (!second_chance(g)) return none;
  const EdgePoint* pts = raw_points_.data();
  float mx = 0, my = 0;
  for (int i = 0; i < n; ++i) {
    mx += pts[i].x;
    my += pts[i].y;
  }
  const RhtResult p = rht_circle_test(pts, n, mx / float(n), my / float(n), g.radius_px,
                                      seed ^ 0x9e3779b9u, cfg_.partial_rht);
  if (!p.round || !outliers_inside(pts, n, p)) return none;
  // Round without the normalisation after all (a shaded side can bend the normalised
  // contour): a whole ball, measured by its chords. Otherwise, or if its edge points are
  // too long for a whole ball, a cut one.
  if (p.inlier_fraction >= float(cfg_.whole_inlier_fraction) && !elongated) return p;
  g.partial = true;
  g.cx_px = p.cx;
  g.cy_px = p.cy;
  g.radius_px = p.r;
  return p;
}

// The region's raw edge points, at most kArcPoints of them evenly spread over the contour,
// kept with it for the triple's refit (refit_small_members, confirm_cap).
void Detector::keep_arc(Region& g, int n) {
  EdgePoint* out = arc_points_.data() + size_t(n_regions_) * size_t(kArcPoints);
  const int k = std::min(n, kArcPoints);
  for (int i = 0; i < k; ++i)
    out[i] = raw_points_[size_t(int64_t(i) * n / k)];
  g.n_arc = static_cast<int16_t>(k);
}

// Whether a small ball's centre is refitted to its outer arc (outer_arc_centre).
bool Detector::arc_centre(const Region& g) const {
  return cfg_.outer_arc_centre && g.long_chord_px <= float(cfg_.arc_max_radius_px);
}

// Whether a region that fails the main circle test gets the partial one.
bool Detector::second_chance(const Region& g) const {
  return cfg_.partial_rht.min_inlier_fraction > 0 &&
         g.radius_px >= float(cfg_.partial_min_radius_px);
}

// A ball cut by something in front of it: the edge points off its circle lie on the cut,
// inside the circle; a square's or a triangle's lie outside it, at the corners.
bool Detector::outliers_inside(const EdgePoint* pts, int n, const RhtResult& c) const {
  const float band = std::max(float(cfg_.partial_rht.min_tolerance),
                              float(cfg_.partial_rht.inlier_tolerance) * c.r);
  int outside = 0;
  for (int i = 0; i < n; ++i) {
    const float dx = pts[i].x - c.cx, dy = pts[i].y - c.cy, lim = c.r + band;
    outside += dx * dx + dy * dy > lim * lim ? 1 : 0;  // squared: no root per point
  }
  return float(outside) <= float(cfg_.partial_max_outside) * float(n);
}

// Border contact, bbox size and aspect, area and fill ratio (holes filled: g.solid).
bool Detector::passes_shape(Region& g) {
  auto& c = result_.counters;
  const int wc = g.x1 - g.x0 + 1, hc = g.y1 - g.y0 + 1;
  const int w = 2 * wc, h = 2 * hc;
  if (g.border && cfg_.reject_border) {
    ++c.rejected_border;
    return false;
  }
  const int max_px =
      g.from_block ? std::min(cfg_.max_bbox_px, cfg_.grow_block_max_px) : cfg_.max_bbox_px;
  if (std::max(w, h) > max_px || std::min(w, h) < cfg_.min_bbox_px) {
    ++c.rejected_size;
    return false;
  }
  // One cell of slack: a small blob's bbox is quantised to 2 px.
  const double long_px = std::max(w, h), short_px = std::min(w, h);
  g.half_disc = long_px > cfg_.max_aspect * short_px + 2.0;
  if (g.half_disc &&
      (short_px > cfg_.half_disc_max_px || long_px > cfg_.half_disc_max_aspect * short_px + 2.0)) {
    ++c.rejected_aspect;
    return false;
  }
  // Every row of a connected region between y0 and y1 holds at least one of its cells.
  int32_t solid = 0;
  for (int y = g.y0; y <= g.y1; ++y)
    solid += row_hi_[size_t(y)] - row_lo_[size_t(y)] + 1;
  g.solid = solid;
  if (4 * solid < cfg_.min_area_px) {
    ++c.rejected_size;
    return false;
  }
  const double fill = double(solid) / (double(wc) * double(hc));
  const bool big = std::min(w, h) >= cfg_.fill_check_min_px;
  if (fill < (big ? cfg_.min_fill : cfg_.min_fill_small) || (big && fill > cfg_.max_fill)) {
    ++c.rejected_fill;
    return false;
  }
  return true;
}

void Detector::finish() {
  const int n = n_regions_;
  const int top = std::min(n, kTop);
  rank_regions(n, top);
  int pick[3] = {0, 1, 2};
  const bool found = top < 3 || pick_triple(top, pick);  // fewer than three: nothing to choose
  const int count = std::min(n, 3);
  if (found && count == 3 && top >= 3) refit_small_members(pick);
  const int32_t smallest = report_markers(pick, count);
  result_.count = count;
  result_.status = count < 3 ? DetectionStatus::TooFew : DetectionStatus::Ok;
  if (count < 3) return;
  if (!found) {  // three round regions, but no three of them can be the pattern
    result_.status = DetectionStatus::TooFew;
    return;
  }
  if (is_ambiguous(top, pick, smallest)) result_.status = DetectionStatus::Ambiguous;
}

// Members of the chosen triple that look smaller than the pattern implies: a lit cap (the
// shaded side is darker than the colour model) or one cut by a rotor guard. Their chords'
// centre moves towards the part seen. The radius each should have is the larger of what
// its partners and the triangle's layout imply (a shading that makes all three small
// leaves the layout alone). A small whole ball is moved away from the light until its lit
// arc lies on that circle (shade_shift); a cut one or a cap is refitted to the circle
// through its outer arc (docs/vision.md §1.5, §1.7).
void Detector::refit_small_members(const int pick[3]) {
  if (cfg_.member_refit_ratio <= 0) return;
  Region* t[3] = {&regions_[size_t(order_[size_t(pick[0])])],
                  &regions_[size_t(order_[size_t(pick[1])])],
                  &regions_[size_t(order_[size_t(pick[2])])]};
  const Region* ct[3] = {t[0], t[1], t[2]};
  const int m = middle_member(ct);
  const float s = triangle_radius(ct, m);
  // One light for the three, its direction for each member read from its two partners'
  // brighter sides: a member's own higher step may be the rim of a rotor guard in front of
  // it (the cut is sharp and against the guard), not its lit limb.
  const float lx = t[0]->lit_dx + t[1]->lit_dx + t[2]->lit_dx;
  const float ly = t[0]->lit_dy + t[1]->lit_dy + t[2]->lit_dy;
  for (int i = 0; i < 3; ++i) {
    Region& g = *t[i];
    const float expect = std::max(expected_radius(ct, i, m), i == m ? nearer_radius(s) : s);
    const float ux = lx - g.lit_dx, uy = ly - g.lit_dy, un = std::hypot(ux, uy);
    if (!g.partial && cfg_.shade_max_radius_px > 0 && un > 0 &&
        g.long_chord_px <= float(cfg_.shade_max_radius_px)) {
      shade_shift(g, expect, ux / un, uy / un);
      continue;
    }
    if (!g.cap && g.radius_px >= float(cfg_.member_refit_ratio) * expect) continue;
    const KnownRadiusFit f = arc_fit(g, expect);
    if (!f.found) continue;
    g.cx_px = f.cx;
    g.cy_px = f.cy;
    if (g.cap) g.radius_px = expect;
  }
}

// A lit cap ends at the terminator, but its lit side is the ball's edge: the centre is
// moved by t against the light (ux, uy) so that the arc's points facing the light (within
// 60 deg of it) lie on the circle of radius r_px (least squares in t). Not moved towards
// the light, nor by more than half a radius.
void Detector::shade_shift(Region& g, float r_px, float ux, float uy) const {
  const EdgePoint* p = arc_points_.data() + size_t(&g - regions_.data()) * size_t(kArcPoints);
  float t = 0;
  for (int it = 0; it < 3; ++it) {
    float num = 0, den = 0;
    for (int i = 0; i < g.n_arc; ++i) {
      const float dx = p[i].x - g.cx_px + t * ux, dy = p[i].y - g.cy_px + t * uy;
      // sqrt, not hypot: pixel offsets cannot overflow, and hypotf is a libm call.
      const float d = std::sqrt(dx * dx + dy * dy), along = dx * ux + dy * uy;
      if (d <= 0 || along < 0.5f * d) continue;
      const float j = along / d;  // d(distance) / dt
      num += j * (d - r_px);
      den += j * j;
    }
    if (den <= 0) return;
    t -= num / den;
  }
  if (!(t > 0) || t > 0.5f * r_px) return;
  g.cx_px -= t * ux;
  g.cy_px -= t * uy;
}

// The radius member i of a triple should have, from its partners (m: the middle one). The
// outer balls are at one depth; the middle one is offset_radii ball radii nearer (outer
// balls of r px are f / r radii away, so its radius is r / (1 - r / (f / offset_radii)): with
// the reference camera's f = 600 px and the paper's 10 cm, r / (1 - r / 120 px)).
float Detector::expected_radius(const Region* const t[3], int i, int m) const {
  if (i != m) return t[3 - i - m]->radius_px;  // the other outer ball
  return nearer_radius(std::max(t[(m + 1) % 3]->radius_px, t[(m + 2) % 3]->radius_px));
}

// The middle ball's radius when the outer ones have r px (expected_radius).
float Detector::nearer_radius(float r) const {
  return r / std::max(0.5f, 1.0f - r / offset_scale_px());
}

// The outer balls' radius when the middle one has r px: the inverse of nearer_radius.
float Detector::farther_radius(float r) const {
  return r / (1.0f + r / offset_scale_px());
}

// f / offset_radii (px): the middle ball, offset_radii ball radii nearer than outer balls of
// r px, looks larger by 1 / (1 - r / this) (120 px with the reference camera).
float Detector::offset_scale_px() const {
  return float(cfg_.focal_length_px / cfg_.pattern.offset_radii);
}

// The outer balls' radius that the triangle's image implies (pattern_scale.hpp; m: the
// middle member): it comes from the centres' layout, so a shading or a guard that makes
// every member look smaller leaves it alone (true centres on the grid: within 1 % for
// balls under 7 px).
float Detector::triangle_radius(const Region* const t[3], int m) const {
  const Region* a = t[(m + 1) % 3];
  const Region* b = t[(m + 2) % 3];
  return implied_ball_radius_px({a->cx_px, a->cy_px}, {b->cx_px, b->cy_px},
                                {t[m]->cx_px, t[m]->cy_px}, cfg_.pattern);
}

// The centre of the circle of radius r_px through region g's outer arc (its kept points),
// within 0.6 r of the region's centre; within r of a one-sided region's, the mean of its
// edge points, all on the arc (one_sided_centre): the mean of an arc of 120-180 deg lies
// 0.64-0.83 r from the circle's centre, and no mean of points on a circle lies beyond r.
KnownRadiusFit Detector::arc_fit(const Region& g, float r_px) const {
  const size_t slot = size_t(&g - regions_.data());
  const float reach = g.one_sided ? 1.0f : 0.6f;
  return known_radius_centre(arc_points_.data() + slot * size_t(kArcPoints), g.n_arc, r_px, g.cx_px,
                             g.cy_px, reach * r_px);
}

// A triple with a cap member (at most one partial member: consistent() checks first) holds
// it only if the circle its partners imply fits its outer arc; *fixed is then the cap with
// that circle's centre and radius, for the pattern tests, and *m the middle member (of `t`
// on entry) again for the moved centre. True if there is no cap.
bool Detector::confirm_cap(const Region* t[3], Region* fixed, int* m) const {
  int c = -1;
  for (int i = 0; i < 3; ++i)
    if (t[i]->cap) c = i;
  if (c < 0) return true;
  const float r = expected_radius(t, c, *m);
  // A lit cap's longest chord crosses most of the ball (the whole of it along the
  // terminator when half of it is lit); a clutter piece beside two balls rarely does.
  if (t[c]->long_chord_px < float(cfg_.cap_min_chord) * r) return false;
  const KnownRadiusFit f = arc_fit(*t[c], r);
  const int n = t[c]->n_arc;
  if (!f.found || float(f.inliers) < float(cfg_.cap_min_fraction) * float(n) ||
      float(f.outside) > float(cfg_.cap_max_outside) * float(n)) {
    return false;
  }
  *fixed = *t[c];
  fixed->cx_px = f.cx;
  fixed->cy_px = f.cy;
  fixed->radius_px = r;
  t[c] = fixed;
  *m = middle_member(t);
  return true;
}

// Which of three members is the middle ball: the one not in the farthest-apart pair.
int Detector::middle_member(const Region* const t[3]) {
  float d2[3];
  for (int a = 0; a < 3; ++a) {
    const float dx = t[a]->cx_px - t[(a + 1) % 3]->cx_px, dy = t[a]->cy_px - t[(a + 1) % 3]->cy_px;
    d2[a] = dx * dx + dy * dy;
  }
  const int o = int(std::max_element(d2, d2 + 3) - d2);  // outer pair: o, o + 1
  return (o + 2) % 3;
}

// order_[0..top): the `top` largest round regions, largest first; ties broken by
// position so the choice does not depend on scan order.
void Detector::rank_regions(int n, int top) {
  for (int i = 0; i < n; ++i)
    order_[size_t(i)] = i;
  auto before = [&](int a, int b) {
    const Region& p = regions_[size_t(a)];
    const Region& q = regions_[size_t(b)];
    if (p.solid != q.solid) return p.solid > q.solid;
    if (p.y0 != q.y0) return p.y0 < q.y0;
    return p.x0 < q.x0;
  };
  std::partial_sort(order_.begin(), order_.begin() + top, order_.begin() + n, before);
}

const Detector::Region& Detector::ranked(int i) const {
  return regions_[size_t(order_[size_t(i)])];
}

// The smallest and largest radius of a triple.
void Detector::radius_range(const Region* const t[3], float* rmin, float* rmax) {
  *rmax = std::max({t[0]->radius_px, t[1]->radius_px, t[2]->radius_px});
  *rmin = std::min({t[0]->radius_px, t[1]->radius_px, t[2]->radius_px});
}

// Whether ranked regions i, j, k can be the one rigid pattern (size ratio and spread).
bool Detector::consistent(int i, int j, int k) const {
  const Region* t[3] = {&ranked(i), &ranked(j), &ranked(k)};
  if (int(t[0]->partial) + int(t[1]->partial) + int(t[2]->partial) > 1) return false;
  if (!stands_out(t)) return false;
  Region fixed;
  int m = middle_member(t);
  if (!confirm_cap(t, &fixed, &m)) return false;
  if (!similar_radii(t, m)) return false;
  if (cfg_.max_colour_difference > 0 && !similar_colour(t)) return false;
  const float rmean = (t[0]->radius_px + t[1]->radius_px + t[2]->radius_px) / 3.0f;
  const float lim = float(cfg_.max_spread_radii) * rmean;
  for (int a = 0; a < 3; ++a) {
    const Region* p = t[a];
    const Region* q = t[(a + 1) % 3];
    const float dx = p->cx_px - q->cx_px, dy = p->cy_px - q->cy_px;
    const float gap = float(cfg_.min_pair_gap) * (p->radius_px + q->radius_px);
    if (cfg_.max_spread_radii > 0 && dx * dx + dy * dy > lim * lim) return false;
    if (dx * dx + dy * dy < gap * gap) return false;
  }
  return plausible_triangle(t, m, rmean) && apart(t, m);
}

// Whether the members' radii are within max_radius_ratio of one another at one depth: the
// middle ball is 10 cm nearer (nearer_radius), 1.3x the outer ones' radius at 28 px, so its
// radius is taken back to theirs first (without that, a near pattern with an outer ball cut
// by a rotor guard, its radius measured 15 % short, failed at 1.6).
bool Detector::similar_radii(const Region* const t[3], int m) const {
  if (!(cfg_.max_radius_ratio > 0)) return true;
  float r[3] = {t[0]->radius_px, t[1]->radius_px, t[2]->radius_px};
  r[m] = farther_radius(r[m]);
  const float rmax = std::max({r[0], r[1], r[2]}), rmin = std::min({r[0], r[1], r[2]});
  return rmax <= float(cfg_.max_radius_ratio) * rmin;
}

// Whether a member stands out of its background ring by min_best_contrast_to_noise
// (ring_spread is the noise over the contrast).
bool Detector::stands_out(const Region* const t[3]) const {
  const float best = std::min({t[0]->ring_spread, t[1]->ring_spread, t[2]->ring_spread});
  return float(cfg_.min_best_contrast_to_noise) * best <= 1.0f;
}

// The colour of the cells between two members' rims (member_gap.hpp) against the line from
// their background rings' mean (0) to their mean colour (1).
detail::GapColour Detector::gap_colour(const Region& a, const Region& b) const {
  float fg[3], bg[3];
  for (int k = 0; k < 3; ++k) {
    fg[k] = 0.5f * (float(a.sum[k]) / float(a.cells) + float(b.sum[k]) / float(b.cells));
    bg[k] = 0.5f * (a.bg[k] + b.bg[k]);
  }
  const detail::Disc da{a.cx_px, a.cy_px, a.radius_px}, db{b.cx_px, b.cy_px, b.radius_px};
  const float m = float(cfg_.gap_margin_px);
  if (is_bayer(frame_.format))
    return detail::gap_colour(bayer_cells(frame_, &bins_), cw_, ch_, da, db, fg, bg, m, 16);
  return detail::gap_colour(YuyvCells{frame_.data, frame_.stride}, cw_, ch_, da, db, fg, bg, m, 16);
}

// Whether background separates the middle member from each outer one: not if the cells
// between them have the members' colour (max_gap_fill, max_gap_off). The outer pair is not
// asked: its segment passes the middle ball itself when the pattern is seen from level.
bool Detector::apart(const Region* const t[3], int m) const {
  if (!(cfg_.max_gap_fill > 0)) return true;
  const float lim = float(cfg_.max_gap_fill);
  for (int i = 1; i < 3; ++i) {
    const detail::GapColour g = gap_colour(*t[m], *t[(m + i) % 3]);
    if (g.along > lim && g.off <= float(cfg_.max_gap_off)) return false;  // NaN: no colour
  }
  return true;
}

// The three balls are one material under one light: their mean colours, as shares of
// the channel sum (shading cancels), differ little; clutter of another orange does not.
bool Detector::similar_colour(const Region* const t[3]) const {
  float share[3][3];
  for (int i = 0; i < 3; ++i) {
    const float sum = float(t[i]->sum[0]) + float(t[i]->sum[1]) + float(t[i]->sum[2]) + 1.0f;
    for (int k = 0; k < 3; ++k)
      share[i][k] = float(t[i]->sum[k]) / sum;
  }
  const float tol = float(cfg_.max_colour_difference);
  for (int k = 0; k < 3; ++k) {
    const float hi = std::max({share[0][k], share[1][k], share[2][k]});
    const float lo = std::min({share[0][k], share[1][k], share[2][k]});
    if (hi - lo > tol) return false;
  }
  return true;
}

// The triangle's shape: the farthest pair are the outer balls, the third (t[mi], the middle
// member) between them.
bool Detector::plausible_triangle(const Region* const t[3], int mi, float rmean) const {
  const Region* a = t[(mi + 1) % 3];
  const Region* b = t[(mi + 2) % 3];
  const Region* m = t[mi];
  const float ox = a->cx_px - b->cx_px, oy = a->cy_px - b->cy_px;
  const float len = std::sqrt(ox * ox + oy * oy);
  if (len < float(cfg_.min_spread_radii) * rmean || len <= 0.0f) return false;
  const float ux = (b->cx_px - a->cx_px) / len, uy = (b->cy_px - a->cy_px) / len;
  const float vx = m->cx_px - a->cx_px, vy = m->cy_px - a->cy_px;
  const float along = (vx * ux + vy * uy) / len, off = std::fabs(vy * ux - vx * uy) / len;
  if (cfg_.max_middle_offset > 0 && off > float(cfg_.max_middle_offset)) return false;
  const float lo = float(cfg_.middle_span_min);
  if (along < lo || along > 1.0f - lo) return false;
  return plausible_scale(a, b, m, rmean);
}

// The ball radius the triangle's image implies against the measured one (pattern_scale.hpp).
bool Detector::plausible_scale(const Region* a, const Region* b, const Region* m,
                               float rmean) const {
  if (cfg_.max_scale_ratio <= 0) return true;
  const float s = implied_ball_radius_px({a->cx_px, a->cy_px}, {b->cx_px, b->cy_px},
                                         {m->cx_px, m->cy_px}, cfg_.pattern);
  const float k = float(cfg_.max_scale_ratio);
  return rmean <= k * s && s <= k * rmean;
}

// What pick_triple ranks a triple by: fewest ragged members first (they fill in for a ball
// only where no clean region does), then the closest radii (one ball size at nearly one
// depth: a round clutter disc beside two near balls is larger), then the largest area.
// Always >= 0 (the spread term stays below one clean member's step), so a triple of three
// ragged members is tried too: three dim or blurred balls.
int64_t Detector::triple_score(int i, int j, int k) const {
  const Region* t[3] = {&ranked(i), &ranked(j), &ranked(k)};
  const int clean = 3 - int(t[0]->ragged) - int(t[1]->ragged) - int(t[2]->ragged);
  float rmin, rmax;
  radius_range(t, &rmin, &rmax);
  const int64_t spread = int64_t(1000.0f * std::min(rmax / std::max(rmin, 0.5f), 60.0f));
  return (int64_t(clean + 1) << 32) - spread * 65536 + (t[0]->solid + t[1]->solid + t[2]->solid);
}

// The best consistent triple among the `top` largest: the highest score >= 0, the first in
// (i, j, k) order among equals; false if none. Tried best first, as consistent() is what
// costs (a cap's known-radius fit, ~2 us): most frames stop at the first triple tried.
bool Detector::pick_triple(int top, int pick[3]) const {
  int64_t score[kMaxTriples];
  int8_t id[kMaxTriples][3];
  int n = 0;
  for (int i = 0; i < top; ++i) {
    for (int j = i + 1; j < top; ++j) {
      for (int k = j + 1; k < top; ++k, ++n) {
        score[n] = triple_score(i, j, k);
        id[n][0] = int8_t(i), id[n][1] = int8_t(j), id[n][2] = int8_t(k);
      }
    }
  }
  for (;;) {
    int b = -1;
    int64_t best = -1;
    for (int t = 0; t < n; ++t) {  // the first highest untried score (no branch on it)
      const bool higher = score[t] > best;
      best = higher ? score[t] : best;
      b = higher ? t : b;
    }
    if (b < 0) return false;
    if (consistent(id[b][0], id[b][1], id[b][2])) {
      std::copy(id[b], id[b] + 3, pick);
      return true;
    }
    score[b] = -1;  // tried
  }
}

// The picked regions as markers, top to bottom; returns the smallest one's area (cells).
int32_t Detector::report_markers(const int pick[3], int count) {
  int32_t smallest = 0;
  for (int i = 0; i < count; ++i) {
    const Region& g = ranked(pick[i]);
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
  return smallest;
}

// Another round region, nearly as large as the smallest picked one, that could stand in
// for one of the three.
bool Detector::is_ambiguous(int top, const int pick[3], int32_t smallest) const {
  const bool ragged = ranked(pick[0]).ragged || ranked(pick[1]).ragged || ranked(pick[2]).ragged;
  for (int i = 0; i < top; ++i) {
    if (i == pick[0] || i == pick[1] || i == pick[2]) continue;
    if (ranked(i).ragged && !ragged) continue;  // no doubt on three clean balls from a ragged one
    if (double(ranked(i).solid) < cfg_.ambiguity_area_ratio * double(smallest)) continue;
    if (consistent(i, pick[1], pick[2]) || consistent(pick[0], i, pick[2]) ||
        consistent(pick[0], pick[1], i)) {
      return true;
    }
  }
  return false;
}

template <class Cells>
bool Detector::measure(const Cells& cells, const uint8_t* lut, Region& g, int* n_points) {
  // Window: bbox plus 3 cells, clipped to the image.
  const int X0 = std::max(0, g.x0 - 3), X1 = std::min(cw_ - 1, g.x1 + 3);
  const int Y0 = std::max(0, g.y0 - 3), Y1 = std::min(ch_ - 1, g.y1 + 3);
  const Window win{X0, Y0, X1, Y1, X1 - X0 + 1, Y1 - Y0 + 1};
  if (!project(cells, lut, g, win)) return false;
  float max_row = 0, max_col = 0;
  line_edges_of(g, win, &max_row, &max_col);
  const int n = chord_centre(g, win, max_row, max_col);
  if (n < 0) return false;
  g.long_chord_px = std::max(max_row, max_col);  // cells = the diameter / 2 px
  if (cfg_.subpixel == SubpixelMethod::Centroid) centroid_centre(g, win);
  *n_points = n;
  return true;
}

// scratch_ (win.w x win.h): each cell's colour projected onto the line from the
// background mean (0; the window's outer ring, LUT members left out) to the region's
// mean colour (1); linear in the ball's coverage of a cell, as colours mix linearly at an
// edge. False if there is no background or no colour contrast to measure with.
template <class Cells>
bool Detector::project(const Cells& cells, const uint8_t* lut, Region& g, const Window& win) {
  int64_t bg[3] = {0, 0, 0}, bg2[6] = {0, 0, 0, 0, 0, 0};  // sums; products rr rg rb gg gb bb
  int n_bg = 0;
  auto add_bg = [&](int x, int y) {
    const uint8_t* c = cells.cell(x, y);
    if (lut[cells.key(c)]) return;
    int col[3];
    cells.colour(c, col);
    bg[0] += col[0];
    bg[1] += col[1];
    bg[2] += col[2];
    bg2[0] += col[0] * col[0];
    bg2[1] += col[0] * col[1];
    bg2[2] += col[0] * col[2];
    bg2[3] += col[1] * col[1];
    bg2[4] += col[1] * col[2];
    bg2[5] += col[2] * col[2];
    ++n_bg;
  };
  for (int x = win.x0; x <= win.x1; ++x) {
    add_bg(x, win.y0);
    add_bg(x, win.y1);
  }
  for (int y = win.y0 + 1; y < win.y1; ++y) {
    add_bg(win.x0, y);
    add_bg(win.x1, y);
  }
  if (n_bg == 0) return false;
  float mg[3], d[3];
  for (int k = 0; k < 3; ++k) {
    mg[k] = float(double(bg[k]) / n_bg);
    d[k] = float(g.sum[k]) / float(g.cells) - mg[k];
  }
  const float dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const float min_dd = std::max(16.0f, float(cfg_.min_contrast * cfg_.min_contrast));
  if (dd < min_dd) return false;
  g.ring_spread = ring_spread(bg, bg2, n_bg, d, dd);
  std::copy(mg, mg + 3, g.bg);
  if (float(cfg_.min_contrast_to_noise) * g.ring_spread > 1.0f) return false;
  const float k0 = d[0] / dd, k1 = d[1] / dd, k2 = d[2] / dd;
  const float share[3] = {k0 * d[0], k1 * d[1], k2 * d[2]};
  cells.sample_offset(share, &g.sample_dx, &g.sample_dy);
  const float off = k0 * mg[0] + k1 * mg[1] + k2 * mg[2];
  float* s = scratch_.data();
  for (int y = win.y0; y <= win.y1; ++y) {
    float* out = s + (y - win.y0) * win.w;
    const uint8_t* c = cells.cell(win.x0, y);
    for (int x = 0; x < win.w; ++x, c += Cells::kCellBytes) {
      int col[3];
      cells.colour(c, col);
      out[x] = k0 * float(col[0]) + k1 * float(col[1]) + k2 * float(col[2]) - off;
    }
  }
  return true;
}

// The standard deviation of the background ring's colours along d (the background to
// region colour), in units of |d|: the region's contrast against the sensor noise and
// texture around it. A noise speck in a large dim object stands 1-3 of them out.
float Detector::ring_spread(const int64_t sum[3], const int64_t sum2[6], int n, const float d[3],
                            float dd) {
  const double m[3] = {double(sum[0]) / n, double(sum[1]) / n, double(sum[2]) / n};
  auto cov = [&](int k, int i, int j) { return double(sum2[k]) / n - m[i] * m[j]; };
  const double var =
      d[0] * d[0] * cov(0, 0, 0) + d[1] * d[1] * cov(3, 1, 1) + d[2] * d[2] * cov(5, 2, 2) +
      2.0 * (d[0] * d[1] * cov(1, 0, 1) + d[0] * d[2] * cov(2, 0, 2) + d[1] * d[2] * cov(4, 1, 2));
  return float(std::sqrt(std::max(0.0, var)) / double(dd));
}

// Edges of every row (lo_/hi_[0..h)) and column (lo_/hi_[h..h+w)) of the region in
// scratch_, anchored on its extreme cells from the fill; NaN where there is none. The
// longest row and column chords (cells) go to *max_row, *max_col.
void Detector::line_edges_of(Region& g, const Window& win, float* max_row, float* max_col) {
  constexpr float kMinStep = 0.25f;
  const int W = win.w, H = win.h, X0 = win.x0, Y0 = win.y0;
  const float* s = scratch_.data();
  float lit_x = 0, lit_y = 0;
  for (int y = 0; y < H; ++y) {
    const int ay = Y0 + y;
    float l = NAN, r = NAN;
    if (ay >= g.y0 && ay <= g.y1) {
      float brighter;
      line_edges(s + y * W, W, row_lo_[size_t(ay)] - X0, row_hi_[size_t(ay)] - X0, kMinStep, &l, &r,
                 &brighter);
      lit_x += brighter;
    }
    lo_[size_t(y)] = l;
    hi_[size_t(y)] = r;
    if (r - l > *max_row) *max_row = r - l;
  }
  float* col = line_.data();
  for (int x = 0; x < W; ++x) {
    const int ax = X0 + x;
    float t = NAN, b = NAN;
    if (ax >= g.x0 && ax <= g.x1) {
      for (int y = 0; y < H; ++y)
        col[y] = s[y * W + x];
      float brighter;
      line_edges(col, H, col_lo_[size_t(ax)] - Y0, col_hi_[size_t(ax)] - Y0, kMinStep, &t, &b,
                 &brighter);
      lit_y += brighter;
    }
    lo_[size_t(H + x)] = t;
    hi_[size_t(H + x)] = b;
    if (b - t > *max_col) *max_col = b - t;
  }
  g.lit_dx = lit_x;
  g.lit_dy = lit_y;
}

// Chord midpoints: each row's lies on the vertical line through the centre (for a circle
// or an axis-aligned ellipse; nearly so for any near-circular one). Short chords cross the
// edge at a grazing angle: leave them out and weight the rest by length. Every edge of a
// line that is not much shorter than the longest is a contour point (points_) for the
// roundness test. Sets g's centre and radius; returns the number of points, or -1 if the
// edges could be measured on too few lines for a clean blob.
int Detector::chord_centre(Region& g, const Window& win, float max_row, float max_col) {
  const int W = win.w, H = win.h, X0 = win.x0, Y0 = win.y0;
  double sw_x = 0, sm_x = 0, sw_y = 0, sm_y = 0;
  EdgePoint* pts = points_.data();
  int n = 0;
  for (int i = 0; i < H + W; ++i) {
    const bool row = i < H;
    const float l = lo_[size_t(i)], r = hi_[size_t(i)];
    const float across =
        2.0f * float(row ? Y0 + i : X0 + i - H) + 0.5f + (row ? g.sample_dy : g.sample_dx);  // px
    const float base = float(row ? X0 : Y0);
    const float at = 0.5f + (row ? g.sample_dx : g.sample_dy);  // px, a cell's sample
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
      const float along = 2.0f * (base + e) + at;
      pts[n++] = row ? EdgePoint{along, across} : EdgePoint{across, along};
    }
    const float len = r - l;
    if (!(len >= 0.6f * max_len)) continue;  // also skips lines without both edges
    (row ? sw_x : sw_y) += len;
    (row ? sm_x : sm_y) += double(len) * (2.0 * (base + 0.5 * (l + r)) + at);
  }
  if (!enough_edges(g, n)) return -1;
  g.one_sided = sw_x <= 0 || sw_y <= 0;
  if (g.one_sided) return one_sided_centre(g, n, max_row, max_col);
  g.cx_px = float(sm_x / sw_x);
  g.cy_px = float(sm_y / sw_y);
  g.radius_px = 0.5f * (max_row + max_col);  // chord lengths in cells = diameters / 2 px
  return n;
}

// Whether n edge points measure region g: one per bbox row and column (cells), or
// large_edges_fraction of that for a region large_edges_px across (a near ball's shaded
// half may give no edge step); at least 6.
bool Detector::enough_edges(const Region& g, int n) const {
  const int wc = g.x1 - g.x0 + 1, hc = g.y1 - g.y0 + 1;
  const bool large = 2 * std::min(wc, hc) >= cfg_.large_edges_px;
  const double need = (large ? cfg_.large_edges_fraction : 1.0) * double(wc + hc);
  return n >= std::max(6, int(need));
}

// No row (or no column) has both edges: something in front of the ball cuts it along a
// line, with no step to measure there (a rotor guard against its shaded side, 12-30 px
// balls near the camera). The other lines' chords still cross the ball: a provisional
// centre (the edge points' mean) and their longest chord as the radius, for the partial
// test, which alone can centre it (round_enough). -1 if neither way has a chord.
int Detector::one_sided_centre(Region& g, int n, float max_row, float max_col) {
  if (!(max_row > 0) && !(max_col > 0)) return -1;
  float mx = 0, my = 0;
  for (int i = 0; i < n; ++i) {
    mx += points_[size_t(i)].x;
    my += points_[size_t(i)].y;
  }
  g.cx_px = mx / float(n);
  g.cy_px = my / float(n);
  g.radius_px = std::max(max_row, max_col);
  return n;
}

// The centre of the circle of radius r_px (the longest chord: a lit cap's, or a cut
// ball's, crosses the whole ball) through the contour's outer arc (raw edge points), by
// reweighted Gauss-Newton from the chords' centre. Points inside the circle count less
// and less (their biweight's width shrinks from 0.4 r to the edge noise in three steps): on a
// shaded ball the region ends at the terminator, before the ball does, and the chord midpoints move
// towards the light with it. Kept as it is when the arc does not fix the centre.
void Detector::outer_arc_centre(Region& g, const EdgePoint* pts, int n, float r_px) {
  const float r = r_px;
  const float band = std::max(1.0f, 0.08f * r);
  float cx = g.cx_px, cy = g.cy_px;
  int inside = 0;  // no point well inside the circle: nothing to correct
  const float in2 = (r - band) * (r - band);
  for (int i = 0; i < n; ++i) {
    const float dx = pts[i].x - cx, dy = pts[i].y - cy;
    inside += dx * dx + dy * dy < in2 ? 1 : 0;
  }
  if (inside == 0) return;
  for (const float w : {0.4f * r, 0.15f * r, band}) {
    float a = 0, b = 0, c = 0, ex = 0, ey = 0, sw = 0;  // normal matrix [a b; b c], right side
    const float inv_w2 = 1.0f / (w * w);
    for (int i = 0; i < n; ++i) {
      const float dx = pts[i].x - cx, dy = pts[i].y - cy;
      const float d2 = dx * dx + dy * dy;
      if (d2 <= 0.0f) continue;
      const float inv_d = 1.0f / std::sqrt(d2), d = d2 * inv_d;
      const float e = std::min(d - r, 2.0f * band);
      const float t = std::max(0.0f, 1.0f - e * e * inv_w2);  // biweight inside, 1 outside
      const float k = e < 0.0f ? t * t : 1.0f;
      const float ux = dx * inv_d, uy = dy * inv_d;
      a += k * ux * ux;
      b += k * ux * uy;
      c += k * uy * uy;
      ex += k * e * ux;
      ey += k * e * uy;
      sw += k;
    }
    const float det = a * c - b * b;
    if (det <= 0.05f * sw * sw) return;  // the arc is too short to fix both coordinates
    cx += (c * ex - b * ey) / det;
    cy += (a * ey - b * ex) / det;
  }
  // A small shift is the fit's noise on a ball the chords measured well already.
  const float shift = std::hypot(cx - g.cx_px, cy - g.cy_px);
  if (shift > 0.5f * r || shift < float(cfg_.arc_min_shift_px)) return;
  g.cx_px = cx;
  g.cy_px = cy;
}

// SubpixelMethod::Centroid: the centroid of scratch_'s weights clamped to [0, 1].
void Detector::centroid_centre(Region& g, const Window& win) {
  const float* s = scratch_.data();
  double sw = 0, sx = 0, sy = 0;
  for (int y = 0; y < win.h; ++y) {
    for (int x = 0; x < win.w; ++x) {
      const float w = std::clamp(s[y * win.w + x], 0.0f, 1.0f);
      sw += w;
      sx += w * x;
      sy += w * y;
    }
  }
  g.cx_px = float(2.0 * (win.x0 + sx / sw) + 0.5 + g.sample_dx);
  g.cy_px = float(2.0 * (win.y0 + sy / sw) + 0.5 + g.sample_dy);
}

}  // namespace tandem::vision
