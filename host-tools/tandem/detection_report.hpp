// `tandem detect --report`: per frame, whether the detector claims the marker and, when a
// FRAME.json with ball labels lies beside the frame, whether the three markers are the
// labelled balls; in total, the detection rate and the false claims on frames without
// the pattern. It tells a user whether a colour LUT is good on their frames.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tandem/vision/detection.hpp"
#include "truth_labels.hpp"

namespace tandem::cli {

enum class TruthVerdict {
  NoTruth,        // no FRAME.json beside the frame
  Found,          // the three markers are three distinct visible labelled balls
  Missed,         // the frame shows the pattern, the detector did not find it
  FalseClaim,     // no ball to find, the detector claims the marker
  CorrectReject,  // no ball to find, no claim
  WrongBalls,     // a claim whose markers are not three labelled balls
};
const char* to_string(TruthVerdict v);

// A marker matches a ball within max(2 px, 0.35 radius), as bench_vision scores.
TruthVerdict judge_detection(const vision::Detection& d, const std::vector<LabelledBall>* truth);

class DetectionReport {
 public:
  // Reads FRAME.json beside `path` when present (a malformed one: reported on stderr, the
  // frame counted without truth). Returns the frame's verdict.
  TruthVerdict add(const std::string& path, const vision::Detection& d);
  std::string summary() const;  // one line
  nlohmann::json summary_json() const;

 private:
  int frames_ = 0, claimed_ = 0, ambiguous_ = 0, too_few_ = 0;
  int with_pattern_ = 0, found_ = 0, wrong_ = 0, without_pattern_ = 0, false_claims_ = 0;
  int bad_truth_ = 0;
};

}  // namespace tandem::cli
