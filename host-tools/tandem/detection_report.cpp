#include "detection_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace tandem::cli {

const char* to_string(TruthVerdict v) {
  switch (v) {
    case TruthVerdict::NoTruth:
      return "no_truth";
    case TruthVerdict::Found:
      return "found";
    case TruthVerdict::Missed:
      return "missed";
    case TruthVerdict::FalseClaim:
      return "false_claim";
    case TruthVerdict::CorrectReject:
      return "correct_reject";
    case TruthVerdict::WrongBalls:
      return "wrong_balls";
  }
  return "?";
}

namespace {
bool claims(const vision::Detection& d) {
  return d.count == 3 && (d.status == vision::DetectionStatus::Ok ||
                          d.status == vision::DetectionStatus::Ambiguous);
}
}  // namespace

TruthVerdict judge_detection(const vision::Detection& d, const std::vector<LabelledBall>* truth) {
  if (truth == nullptr) return TruthVerdict::NoTruth;
  int visible = 0;
  for (const auto& b : *truth)
    visible += b.target ? 1 : 0;
  const bool claim = claims(d);
  if (visible == 0) return claim ? TruthVerdict::FalseClaim : TruthVerdict::CorrectReject;
  if (!claim) return TruthVerdict::Missed;
  if (visible < 3) return TruthVerdict::WrongBalls;  // part of the pattern is out of sight
  std::vector<bool> used(truth->size(), false);
  for (int i = 0; i < 3; ++i) {
    const auto& m = d.markers[size_t(i)];
    int best = -1;
    double bd = 1e30;
    for (size_t j = 0; j < truth->size(); ++j) {
      const auto& b = (*truth)[j];
      const double e = std::hypot(m.x_px - b.x_px, m.y_px - b.y_px);
      if (b.target && !used[j] && e < bd && e <= std::max(2.0, 0.35 * b.radius_px)) {
        bd = e;
        best = int(j);
      }
    }
    if (best < 0) return TruthVerdict::WrongBalls;
    used[size_t(best)] = true;
  }
  return TruthVerdict::Found;
}

TruthVerdict DetectionReport::add(const std::string& path, const vision::Detection& d) {
  ++frames_;
  if (claims(d)) ++claimed_;
  if (d.status == vision::DetectionStatus::Ambiguous) ++ambiguous_;
  if (d.status == vision::DetectionStatus::TooFew) ++too_few_;
  const std::string lj = json_beside(path);
  std::vector<LabelledBall> balls;
  bool have = false;
  if (std::ifstream(lj).good()) {
    try {
      balls = read_ball_labels(lj);
      have = true;
    } catch (const std::runtime_error& e) {
      ++bad_truth_;
      std::cerr << "tandem detect: " << e.what() << " (frame counted without truth)\n";
    }
  }
  const TruthVerdict v = judge_detection(d, have ? &balls : nullptr);
  switch (v) {
    case TruthVerdict::Found:
      ++with_pattern_;
      ++found_;
      break;
    case TruthVerdict::Missed:
      ++with_pattern_;
      break;
    case TruthVerdict::WrongBalls:
      ++with_pattern_;
      ++wrong_;
      break;
    case TruthVerdict::FalseClaim:
      ++without_pattern_;
      ++false_claims_;
      break;
    case TruthVerdict::CorrectReject:
      ++without_pattern_;
      break;
    case TruthVerdict::NoTruth:
      break;
  }
  return v;
}

std::string DetectionReport::summary() const {
  auto pct = [](int a, int b) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f %%", b > 0 ? 100.0 * a / b : 0.0);
    return std::string(buf);
  };
  std::string s = "detection report: " + std::to_string(frames_) + " frames, " +
                  std::to_string(claimed_) + " claim the marker (" + pct(claimed_, frames_) + "; " +
                  std::to_string(ambiguous_) + " ambiguous), " + std::to_string(too_few_) +
                  " too_few";
  if (with_pattern_ + without_pattern_ == 0) return s + "; no FRAME.json truth beside any frame";
  s += "; against FRAME.json: " + std::to_string(found_) + " of " + std::to_string(with_pattern_) +
       " frames with the pattern found (" + pct(found_, with_pattern_) + ", " +
       std::to_string(wrong_) + " wrong balls), " + std::to_string(false_claims_) + " of " +
       std::to_string(without_pattern_) + " frames without it claimed (" +
       pct(false_claims_, without_pattern_) + ")";
  return s;
}

nlohmann::json DetectionReport::summary_json() const {
  return {
      {"frames", frames_},
      {"claimed", claimed_},
      {"ambiguous", ambiguous_},
      {"too_few", too_few_},
      {"with_pattern", with_pattern_},
      {"found", found_},
      {"wrong_balls", wrong_},
      {"detection_rate", with_pattern_ > 0 ? double(found_) / with_pattern_ : 0.0},
      {"without_pattern", without_pattern_},
      {"false_claims", false_claims_},
      {"false_claim_rate", without_pattern_ > 0 ? double(false_claims_) / without_pattern_ : 0.0},
      {"unreadable_truth", bad_truth_}};
}

}  // namespace tandem::cli
