#include "detection_json.hpp"

namespace tandem::cli {

nlohmann::json markers_json(const vision::Detection& d) {
  nlohmann::json markers = nlohmann::json::array();
  for (int i = 0; i < d.count; ++i) {
    const auto& m = d.markers[size_t(i)];
    markers.push_back({{"x_px", m.x_px},
                       {"y_px", m.y_px},
                       {"bbox_x_px", m.bbox_x_px},
                       {"bbox_y_px", m.bbox_y_px},
                       {"radius_px", m.radius_px},
                       {"roundness", m.roundness},
                       {"votes", m.votes},
                       {"area_px", m.area_px},
                       {"bbox_px", {m.x0_px, m.y0_px, m.x1_px, m.y1_px}}});
  }
  return markers;
}

nlohmann::json detection_json(const vision::Detection& d) {
  const auto& c = d.counters;
  return {{"status", vision::to_string(d.status)},
          {"count", d.count},
          {"markers", markers_json(d)},
          {"tracked", d.tracked},
          {"full_scan", d.full_scan},
          {"counters",
           {{"probes", c.probes},
            {"cells_classified", c.cells_classified},
            {"regions", c.regions},
            {"rejected_border", c.rejected_border},
            {"rejected_size", c.rejected_size},
            {"rejected_aspect", c.rejected_aspect},
            {"rejected_fill", c.rejected_fill},
            {"rejected_contrast", c.rejected_contrast},
            {"rejected_roundness", c.rejected_roundness},
            {"round_regions", c.round_regions},
            {"ragged_regions", c.ragged_regions},
            {"region_overflow", c.region_overflow}}}};
}

}  // namespace tandem::cli
