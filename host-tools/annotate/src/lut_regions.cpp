// The colour regions as the detector's cells see them, found the plain way (every cell
// classified, 4-connected components): for pictures only, not for speed.
#include <algorithm>

#include "tandem/annotate/overlay.hpp"

namespace tandem::annotate {

std::vector<RegionBox> lut_regions(const vision::ImageView& f, const vision::ColorLut& lut,
                                   int min_cells, const vision::WhiteBalanceGains& wb) {
  const int cw = f.width / 2, ch = f.height / 2;
  std::vector<uint8_t> on(size_t(cw) * size_t(ch), 0);
  const bool bayer = vision::is_bayer(f.format);
  const vision::ColorLut yuv = bayer ? vision::ColorLut() : lut.to_yuv();
  const auto scale_r = vision::scaled_values(wb.r), scale_b = vision::scaled_values(wb.b);
  for (int qy = 0; qy < ch; ++qy) {
    for (int qx = 0; qx < cw; ++qx) {
      const uint8_t* c = f.data + size_t(2 * qy) * size_t(f.stride);
      const uint8_t* d = c + f.stride;
      int idx;
      if (bayer) {
        int v[3] = {0, 0, 0};
        const uint8_t px[4] = {c[2 * qx], c[2 * qx + 1], d[2 * qx], d[2 * qx + 1]};
        for (int k = 0; k < 4; ++k)
          v[vision::bayer_channel(f.format, k & 1, k >> 1)] += px[k];
        idx = vision::ColorLut::kIndexR[scale_r[size_t(v[0])]] |
              vision::ColorLut::kIndexGSum[size_t(v[1])] |
              vision::ColorLut::kBin[scale_b[size_t(v[2])]];
        on[size_t(qy) * size_t(cw) + size_t(qx)] = lut[idx];
      } else {
        const uint8_t* a = c + 4 * qx;
        const uint8_t* b = d + 4 * qx;
        idx = vision::ColorLut::yuv_index((a[0] + a[2] + b[0] + b[2] + 2) >> 2,
                                          (a[1] + b[1] + 1) >> 1, (a[3] + b[3] + 1) >> 1);
        on[size_t(qy) * size_t(cw) + size_t(qx)] = yuv[idx];
      }
    }
  }
  std::vector<RegionBox> out;
  std::vector<int> stack;
  for (int start = 0; start < cw * ch; ++start) {
    if (on[size_t(start)] != 1) continue;
    RegionBox r{cw, ch, -1, -1, 0};
    on[size_t(start)] = 2;
    stack.assign(1, start);
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      const int x = i % cw, y = i / cw;
      r.x0_px = std::min(r.x0_px, x);
      r.y0_px = std::min(r.y0_px, y);
      r.x1_px = std::max(r.x1_px, x);
      r.y1_px = std::max(r.y1_px, y);
      ++r.cells;
      const int n[4] = {x > 0 ? i - 1 : -1, x < cw - 1 ? i + 1 : -1, y > 0 ? i - cw : -1,
                        y < ch - 1 ? i + cw : -1};
      for (int j : n) {
        if (j >= 0 && on[size_t(j)] == 1) {
          on[size_t(j)] = 2;
          stack.push_back(j);
        }
      }
    }
    if (r.cells < min_cells) continue;
    r.x0_px *= 2;
    r.y0_px *= 2;
    r.x1_px = 2 * r.x1_px + 1;
    r.y1_px = 2 * r.y1_px + 1;
    out.push_back(r);
  }
  return out;
}

}  // namespace tandem::annotate
