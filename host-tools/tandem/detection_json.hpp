// JSON of the detector's result, shared by `tandem detect` and `tandem pose`.
#pragma once

#include <nlohmann/json.hpp>

#include "tandem/vision/detection.hpp"

namespace tandem::cli {

// The reported markers: sub-pixel and bounding-box centres, radius (px), RHT scores, area
// and bounding box.
nlohmann::json markers_json(const vision::Detection& d);
// Status, count, markers, the tracking flags and every counter.
nlohmann::json detection_json(const vision::Detection& d);

}  // namespace tandem::cli
