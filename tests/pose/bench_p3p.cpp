// P3P benchmark (docs/pose.md §8): time per solve (median, p99) and the fraction of
// ground-truth solutions recovered, on the same problems, for the inscribed-angle
// solver, its sampled reference, the in-tree re-implementations of Lambda Twist and of
// Ding et al.'s adjoint solver (self-written baselines), and OpenCV's SOLVEPNP_P3P / AP3P through
// cv::solveP3P (when OpenCV is found at configure time); the tracking entry point and
// the whole PoseEstimator per frame; accuracy tables of the estimator under noise.
//   bench_p3p [problems=100000]
#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "tandem/pose/inscribed_angle_p3p.hpp"
#include "tandem/pose/p3p.hpp"
#include "tandem/pose/polynomial_roots.hpp"
#include "tandem/pose/pose_estimator.hpp"
#include "tandem/pose/synthetic_scenes.hpp"
#include "tandem/test/bench.hpp"

#if defined(__x86_64__)
#include <x86intrin.h>
#endif

#ifdef TANDEM_HAVE_OPENCV
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#endif

using namespace tandem;
using namespace tandem::pose;
using tandem::test::quantile;

namespace {

// A fenced cycle counter (x86: rdtscp), converted to ns against steady_clock.
std::uint64_t ticks() {
#if defined(__x86_64__)
  unsigned aux;
  _mm_lfence();
  const std::uint64_t t = __rdtscp(&aux);
  _mm_lfence();
  return t;
#else
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
#endif
}

struct Problem {
  P3PBearings bearings;
  P3PPoints points;
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  P3PSolution previous;  // the truth 1/60 s earlier (tracking)
  // The points' constants of the inscribed-angle solver, computed once per pattern (as the
  // follower can: its pattern is fixed), outside the timed solve.
  InscribedAnglePattern pattern;
};

std::vector<Problem> with_patterns(std::vector<Problem> problems) {
  for (auto& p : problems)
    p.pattern = inscribed_angle_pattern(p.points);
  return problems;
}

struct Stats {
  std::string name;
  std::vector<double> ticks;     // per solve, timer overhead removed
  long recovered = 0, near = 0;  // best solution within 1e-6 / within 1e-3
  std::vector<double> error;     // best solution's |R - R*|_F + |t - t*| / (1 + |t*|)
  double mean_ns = 0;            // batch throughput, no timer per solve
};

double best_error(const P3PSolutions& s, int n, const Problem& p) {
  double best = 1e300;
  for (int k = 0; k < n; ++k) {
    best = std::min(best, (s[k].R - p.R).norm() + (s[k].t - p.t).norm() / (1 + p.t.norm()));
  }
  return best;
}

std::vector<Problem> operating_range_problems(int n, std::uint64_t seed) {
  const auto cam = camera::CameraModel::reference();
  const auto pattern = geometry::MarkerPattern::paper();
  synthetic::SceneGenerator gen(cam, pattern, geometry::CameraMount::paper_vertical(),
                                synthetic::OperatingRange{}, seed);
  std::mt19937_64 rng(seed + 1);
  std::normal_distribution<double> j(0, 1);
  std::vector<Problem> out(n);
  for (auto& p : out) {
    const synthetic::Scene s = gen.next();
    p.bearings = {s.bearings[0], s.bearings[1], s.bearings[2]};
    p.points = {pattern.left, pattern.middle, pattern.right};
    p.R = s.camera_from_pattern.linear();
    p.t = s.camera_from_pattern.translation();
    p.previous.R =
        p.R * Eigen::AngleAxisd(0.01 * j(rng), Eigen::Vector3d(j(rng), j(rng), j(rng)).normalized())
                  .toRotationMatrix();
    p.previous.t = p.t + 0.01 * Eigen::Vector3d(j(rng), j(rng), j(rng));
  }
  return out;
}

// The usual solver benchmark: normalised image points uniform in [-1, 1]^2, depths
// 0.1-100, random rotations and triangles (vision.md 2.1).
std::vector<Problem> generic_problems(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), depth(0.1, 100);
  std::vector<Problem> out(n);
  for (auto& p : out) {
    Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
    q.normalize();
    p.R = q.toRotationMatrix();
    p.t = Eigen::Vector3d(u(rng), u(rng), u(rng));
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d x = Eigen::Vector3d(u(rng), u(rng), 1.0) * depth(rng);
      p.bearings[i] = x.normalized();
      p.points[i] = p.R.transpose() * (x - p.t);
    }
    p.previous = {p.R, p.t};
  }
  return out;
}

using Solve = std::function<int(const Problem&, P3PSolutions&)>;

// Times every solver on every problem, interleaved per problem so that machine noise
// hits them alike; `passes` repetitions, per-solve ticks kept from all passes.
std::vector<Stats> run(const std::vector<Problem>& problems,
                       const std::vector<std::pair<std::string, Solve>>& solvers, int passes,
                       double ns_per_tick, double overhead) {
  std::vector<Stats> stats(solvers.size());
  volatile double sink = 0;
  for (size_t s = 0; s < solvers.size(); ++s) {
    stats[s].name = solvers[s].first;
    stats[s].ticks.reserve(problems.size() * passes);
  }
  for (int pass = 0; pass < passes; ++pass) {
    for (const Problem& p : problems) {
      for (size_t s = 0; s < solvers.size(); ++s) {
        P3PSolutions out;
        const std::uint64_t a = ticks();
        const int n = solvers[s].second(p, out);
        const std::uint64_t b = ticks();
        stats[s].ticks.push_back(static_cast<double>(b - a) - overhead);
        sink = sink + n;
        if (pass == 0) {
          const double e = best_error(out, n, p);
          stats[s].error.push_back(e);
          stats[s].recovered += e < 1e-6;
          stats[s].near += e < 1e-3;
        }
      }
    }
  }
  // Throughput without a timer around each call: chunks of 256 problems, solvers
  // interleaved chunk by chunk; the median chunk mean resists preemption on a loaded
  // machine.
  std::vector<std::vector<double>> chunk(solvers.size());
  for (size_t start = 0; start + 256 <= problems.size(); start += 256) {
    for (size_t s = 0; s < solvers.size(); ++s) {
      const std::uint64_t a = ticks();
      for (size_t i = start; i < start + 256; ++i) {
        P3PSolutions out;
        sink = sink + solvers[s].second(problems[i], out);
      }
      chunk[s].push_back(static_cast<double>(ticks() - a) * ns_per_tick / 256);
    }
  }
  for (size_t s = 0; s < solvers.size(); ++s)
    stats[s].mean_ns = quantile(chunk[s], 0.5);
  (void)ns_per_tick;
  return stats;
}

void print_table(const char* title, const std::vector<Stats>& stats, double ns_per_tick, size_t n) {
  std::printf("\n%s (%zu problems)\n\n", title, n);
  std::printf(
      "| solver | median ns | p99 ns | chunk mean ns | truth recovered (1e-6) | within 1e-3 | "
      "error median | error p99 |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const Stats& s : stats) {
    std::printf("| %s | %.0f | %.0f | %.0f | %.6f | %.6f | %.1e | %.1e |\n", s.name.c_str(),
                quantile(s.ticks, 0.5) * ns_per_tick, quantile(s.ticks, 0.99) * ns_per_tick,
                s.mean_ns, double(s.recovered) / n, double(s.near) / n, quantile(s.error, 0.5),
                quantile(s.error, 0.99));
  }
}

// Ratios to the two self-written baselines, both measured in this run.
void print_ratios(const std::vector<Stats>& stats) {
  const char* baselines[] = {"lambda-twist", "ding"};
  for (const char* name : baselines) {
    const Stats* base = nullptr;
    for (const Stats& s : stats) {
      if (s.name == name) base = &s;
    }
    if (!base) continue;
    std::printf(
        "\nratio to %s (the in-tree re-implementation, a self-written baseline; same run): ", name);
    for (const Stats& s : stats) {
      if (&s == base) continue;
      std::printf("%s median %.2fx p99 %.2fx mean %.2fx;  ", s.name.c_str(),
                  quantile(s.ticks, 0.5) / quantile(base->ticks, 0.5),
                  quantile(s.ticks, 0.99) / quantile(base->ticks, 0.99), s.mean_ns / base->mean_ns);
    }
    std::printf("\n");
  }
  // Before/after of the pattern precomputation, both measured here.
  const Stats *per_solve = nullptr, *once = nullptr;
  for (const Stats& s : stats) {
    if (s.name == "inscribed-angle") per_solve = &s;
    if (s.name == "inscribed-angle, pattern precomputed") once = &s;
  }
  if (per_solve && once) {
    std::printf(
        "inscribed-angle, pattern precomputed / pattern per solve (same run): median %.2fx "
        "p99 %.2fx mean %.2fx\n",
        quantile(once->ticks, 0.5) / quantile(per_solve->ticks, 0.5),
        quantile(once->ticks, 0.99) / quantile(per_solve->ticks, 0.99),
        once->mean_ns / per_solve->mean_ns);
  }
}

// Far and near-degenerate problems for the refinement study: generic ones with the pattern
// (22 cm triangle) 50-500 m away (apex angles of 0.03-0.25 deg), or with the third point
// within 1e-3 of the line through the others (nearly collinear).
std::vector<Problem> hard_problems(int n, std::uint64_t seed) {
  std::vector<Problem> out = generic_problems(n, seed);
  std::mt19937_64 rng(seed + 7);
  std::uniform_real_distribution<double> u(-1, 1), far(50, 500), t01(0, 1);
  const auto pattern = geometry::MarkerPattern::paper();
  for (size_t k = 0; k < out.size(); ++k) {
    Problem& p = out[k];
    if (k % 2 == 0) {
      p.points = {pattern.left, pattern.middle, pattern.right};
      p.t = Eigen::Vector3d(0.1 * u(rng), 0.1 * u(rng), far(rng));
    } else {
      const double a = t01(rng);
      p.points[2] = a * p.points[0] + (1 - a) * p.points[1] +
                    1e-3 * (p.points[0] - p.points[1]).norm() *
                        Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    }
    for (int i = 0; i < 3; ++i)
      p.bearings[i] = (p.R * p.points[i] + p.t).normalized();
    p.previous = {p.R, p.t};
  }
  return out;
}

// Largest relative distance-equation residual of a solution: the depths |R P + t| along
// the bearings, each equation over its squared side.
double distance_residual(const P3PSolution& s, const Problem& p) {
  double d[3], worst = 0;
  for (int k = 0; k < 3; ++k)
    d[k] = (s.R * p.points[k] + s.t).norm();
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3;
    const double side2 = (p.points[a] - p.points[b]).squaredNorm();
    const double cosab = p.bearings[a].normalized().dot(p.bearings[b].normalized());
    const double r = d[a] * d[a] + d[b] * d[b] - 2 * cosab * d[a] * d[b] - side2;
    worst = std::max(worst, std::fabs(r) / side2);
  }
  return worst;
}

// How much each refinement step buys (docs/pose.md §8.2): the inscribed-angle solver with
// 0-5 Newton steps on G and the distance-equation polish off, gated (the default) or
// always on, against the most refined one (5 + 5 steps, always polished). Per solution:
// the distance residual; per problem: the best solution's error against the truth and the
// largest pose difference of any solution to its nearest reference solution.
void refinement_study(const char* title, const std::vector<Problem>& problems, double ns_per_tick,
                      double overhead) {
  const double inf = std::numeric_limits<double>::infinity();
  struct Config {
    const char* name;
    IaRefinement r;
  };
  const std::vector<Config> configs = {
      {"Ferrari only", {0, inf, 0}},
      {"+1 Newton on G, no polish", {1, inf, 0}},
      {"+2 Newton on G, no polish", {2, inf, 0}},
      {"+5 Newton on G, no polish", {5, inf, 0}},
      {"0 on G, polish above 1e-11", {0, 1e-11, 4}},
      {"default: 1 on G, polish above 1e-11 (<= 4)", {1, 1e-11, 4}},
      {"reference: 5 on G, always 5 polish steps", {5, -1, 5}},
  };
  std::vector<std::pair<std::string, Solve>> solvers;
  for (const Config& c : configs) {
    const IaRefinement r = c.r;
    solvers.push_back({c.name, [r](const Problem& p, P3PSolutions& o) {
                         return solve_inscribed_angle(p.bearings, p.pattern, r, o);
                       }});
  }
  const std::vector<Stats> st = run(problems, solvers, 1, ns_per_tick, overhead);
  std::printf("\nRefinement steps, %s (%zu problems)\n\n", title, problems.size());
  std::printf(
      "| refinement | chunk mean ns | truth (1e-6) | error median | error max | residual p99 | "
      "residual max | to reference max | solution count differs |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  const IaRefinement ref_r = configs.back().r;
  for (size_t c = 0; c < configs.size(); ++c) {
    std::vector<double> res, diff;
    long count_differs = 0;
    for (const Problem& p : problems) {
      P3PSolutions out, ref;
      const int n = solve_inscribed_angle(p.bearings, p.pattern, configs[c].r, out);
      const int m = solve_inscribed_angle(p.bearings, p.pattern, ref_r, ref);
      count_differs += n != m;
      double worst = 0;
      for (int k = 0; k < n; ++k) {
        res.push_back(distance_residual(out[k], p));
        double nearest = inf;
        for (int j = 0; j < m; ++j) {
          nearest = std::min(nearest, (out[k].R - ref[j].R).norm() +
                                          (out[k].t - ref[j].t).norm() / (1 + ref[j].t.norm()));
        }
        worst = std::max(worst, nearest);
      }
      diff.push_back(worst);
    }
    std::printf("| %s | %.0f | %.6f | %.1e | %.1e | %.1e | %.1e | %.1e | %ld |\n", configs[c].name,
                st[c].mean_ns, double(st[c].recovered) / double(problems.size()),
                quantile(st[c].error, 0.5), quantile(st[c].error, 1.0), quantile(res, 0.99),
                quantile(res, 1.0), quantile(diff, 1.0), count_differs);
  }
}

#ifdef TANDEM_HAVE_OPENCV
int solve_opencv(const Problem& p, P3PSolutions& out, int flags) {
  cv::Mat object(3, 3, CV_64F), image(3, 2, CV_64F);
  for (int i = 0; i < 3; ++i) {
    for (int c = 0; c < 3; ++c)
      object.at<double>(i, c) = p.points[i][c];
    image.at<double>(i, 0) = p.bearings[i].x() / p.bearings[i].z();
    image.at<double>(i, 1) = p.bearings[i].y() / p.bearings[i].z();
  }
  std::vector<cv::Mat> rvecs, tvecs;
  const int n =
      cv::solveP3P(object, image, cv::Mat::eye(3, 3, CV_64F), cv::Mat(), rvecs, tvecs, flags);
  int count = 0;
  for (int k = 0; k < n && count < 4; ++k) {
    cv::Mat r;
    cv::Rodrigues(rvecs[k], r);
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b)
        out[count].R(a, b) = r.at<double>(a, b);
      out[count].t[a] = tvecs[k].at<double>(a);
    }
    ++count;
  }
  return count;
}

// Where cv::solveP3P's time goes: the call alone, and the API pieces it runs around the
// solver (point undistortion, one Rodrigues conversion per solution), per call.
void opencv_breakdown(const std::vector<Problem>& problems, double ns_per_tick, double overhead) {
  std::vector<double> call[2], undistort, rodrigues, project;
  const size_t n = std::min<size_t>(problems.size(), 20000);
  volatile int sink = 0;
  for (size_t i = 0; i < n; ++i) {
    const Problem& p = problems[i];
    cv::Mat object(3, 3, CV_64F), image(3, 2, CV_64F);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c)
        object.at<double>(r, c) = p.points[r][c];
      image.at<double>(r, 0) = p.bearings[r].x() / p.bearings[r].z();
      image.at<double>(r, 1) = p.bearings[r].y() / p.bearings[r].z();
    }
    const cv::Mat k = cv::Mat::eye(3, 3, CV_64F);
    for (int f = 0; f < 2; ++f) {
      std::vector<cv::Mat> rvecs, tvecs;
      const std::uint64_t a = ticks();
      sink = sink + cv::solveP3P(object, image, k, cv::Mat(), rvecs, tvecs,
                                 f ? cv::SOLVEPNP_AP3P : cv::SOLVEPNP_P3P);
      const std::uint64_t b = ticks();
      call[f].push_back((static_cast<double>(b - a) - overhead) * ns_per_tick);
    }
    cv::Mat und;
    std::uint64_t a = ticks();
    cv::undistortPoints(image.reshape(2), und, k, cv::Mat());
    std::uint64_t b = ticks();
    undistort.push_back((static_cast<double>(b - a) - overhead) * ns_per_tick);
    cv::Mat rm = cv::Mat::eye(3, 3, CV_64F), rv;
    a = ticks();
    cv::Rodrigues(rm, rv);
    b = ticks();
    rodrigues.push_back((static_cast<double>(b - a) - overhead) * ns_per_tick);
    cv::Mat projected, tv = cv::Mat::zeros(3, 1, CV_64F);
    tv.at<double>(2) = 2.0;
    a = ticks();
    cv::projectPoints(object, rv, tv, k, cv::Mat(), projected);
    b = ticks();
    project.push_back((static_cast<double>(b - a) - overhead) * ns_per_tick);
    sink = sink + und.rows + rv.rows + projected.rows;
  }
  // OpenCV 4.6's solveP3P undistorts the points, solves, then per solution converts R
  // with Rodrigues and reprojects the points (projectPoints) to sort the solutions.
  const double pieces =
      quantile(undistort, 0.5) + 2 * (quantile(rodrigues, 0.5) + quantile(project, 0.5));
  std::printf(
      "\ncv::solveP3P breakdown (%zu calls, median ns): the call alone P3P %.0f, AP3P %.0f; its "
      "API "
      "pieces measured alone: undistortPoints of 3 points %.0f, per solution Rodrigues %.0f + "
      "projectPoints %.0f; with two solutions the pieces sum to %.0f ns, before any Mat set-up\n",
      n, quantile(call[0], 0.5), quantile(call[1], 0.5), quantile(undistort, 0.5),
      quantile(rodrigues, 0.5), quantile(project, 0.5), pieces);
}
#endif

// The estimator on noisy pixel centres: errors by distance, and the paper's Table I
// setting (hover 1.6 m behind) for several noise levels.
void estimator_accuracy() {
  const auto cam = camera::CameraModel::reference();
  const auto pattern = geometry::MarkerPattern::paper();
  const auto mount = geometry::CameraMount::paper_vertical();
  PoseEstimatorConfig cfg;
  cfg.correct_sphere_bias = false;  // the inputs are exact centre projections plus noise
  const PoseEstimator est(cam, pattern, mount, cfg);
  synthetic::OperatingRange range;
  range.max_relative_yaw_rad = 15.0 * M_PI / 180;
  std::printf(
      "\nPoseEstimator, sigma 0.5 px on the centres, gravity given, relative yaw <= 15 deg, "
      "tilts <= 20 deg (10^4 frames per bin)\n\n");
  std::printf(
      "| distance | ok | ambiguous | no solution | wrong | position error median | p90 | "
      "rotation error median | p90 |\n|---|---|---|---|---|---|---|---|---|\n");
  for (double lo : {0.3, 1.0, 2.0, 3.0, 4.0}) {
    synthetic::OperatingRange r = range;
    r.min_distance_m = lo;
    r.max_distance_m = lo < 0.5 ? 1.0 : lo + 1.0;
    synthetic::SceneGenerator gen(cam, pattern, mount, r, 1000 + static_cast<int>(10 * lo));
    std::normal_distribution<double> noise(0, 0.5);
    int ok = 0, amb = 0, none = 0, wrong = 0;
    std::vector<double> pe, re;
    for (int c = 0; c < 10000; ++c) {
      const synthetic::Scene s = gen.next();
      PoseInput in;
      for (int i = 0; i < 3; ++i) {
        in.markers[i] = {s.pixels[i] + Eigen::Vector2d(noise(gen.rng()), noise(gen.rng())),
                         s.radius_px[i]};
      }
      in.gravity_cam = s.gravity_cam;
      const PoseEstimate e = est.estimate(in);
      ok += e.status == PoseStatus::Ok;
      amb += e.status == PoseStatus::Ambiguous;
      none += e.status == PoseStatus::NoSolution;
      if (e.status != PoseStatus::Ok) continue;
      const Eigen::Matrix3d d =
          e.pose.camera_from_pattern.linear().transpose() * s.camera_from_pattern.linear();
      const double rot = std::acos(std::clamp(0.5 * (d.trace() - 1), -1.0, 1.0)) * 180 / M_PI;
      wrong += rot > 30;
      re.push_back(rot);
      pe.push_back(
          (e.pose.camera_from_pattern.translation() - s.camera_from_pattern.translation()).norm());
    }
    std::printf(
        "| %.1f-%.1f m | %.4f | %.4f | %.4f | %d | %.1f mm | %.1f mm | %.2f deg | %.2f deg |\n",
        r.min_distance_m, r.max_distance_m, ok / 1e4, amb / 1e4, none / 1e4, wrong,
        1e3 * quantile(pe, 0.5), 1e3 * quantile(pe, 0.9), quantile(re, 0.5), quantile(re, 0.9));
  }
  std::printf(
      "\nTable I setting: hovering 1.6 m behind (1.5-1.7 m, tilts and relative yaw <= 5 deg), "
      "follower position in the paper's frame, 10^4 frames\n\n");
  std::printf(
      "| centre noise | RMSE x | RMSE y | RMSE z | std x | std y | std z | max |x| | max |y| | max "
      "|z| |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  synthetic::OperatingRange hover;
  hover.min_distance_m = 1.5, hover.max_distance_m = 1.7;
  hover.max_leader_tilt_rad = hover.max_follower_tilt_rad = hover.max_relative_yaw_rad =
      5.0 * M_PI / 180;
  for (double sigma : {0.1, 0.25, 0.5}) {
    synthetic::SceneGenerator gen(cam, pattern, mount, hover, 77);
    std::normal_distribution<double> noise(0, sigma);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero(),
                    mx = Eigen::Vector3d::Zero();
    int n = 0;
    for (int c = 0; c < 10000; ++c) {
      const synthetic::Scene s = gen.next();
      PoseInput in;
      for (int i = 0; i < 3; ++i) {
        in.markers[i] = {s.pixels[i] + Eigen::Vector2d(noise(gen.rng()), noise(gen.rng())),
                         s.radius_px[i]};
      }
      in.gravity_cam = s.gravity_cam;
      const PoseEstimate e = est.estimate(in);
      if (e.status != PoseStatus::Ok) continue;
      const Eigen::Isometry3d truth =
          s.camera_from_pattern.inverse() * mount.body_from_camera.inverse();
      const Eigen::Vector3d err =
          e.pose.follower_in_paper_m - geometry::pattern_to_paper(truth.translation());
      sum += err, sq += err.cwiseAbs2(), mx = mx.cwiseMax(err.cwiseAbs());
      ++n;
    }
    const Eigen::Vector3d rmse = (sq / n).cwiseSqrt();
    const Eigen::Vector3d mean = sum / n;
    const Eigen::Vector3d sd = (sq / n - mean.cwiseAbs2()).cwiseSqrt();
    std::printf(
        "| %.2f px | %.2f cm | %.2f cm | %.2f cm | %.2f cm | %.2f cm | %.2f cm | %.2f cm | %.2f cm "
        "| %.2f cm |\n",
        sigma, 100 * rmse.x(), 100 * rmse.y(), 100 * rmse.z(), 100 * sd.x(), 100 * sd.y(),
        100 * sd.z(), 100 * mx.x(), 100 * mx.y(), 100 * mx.z());
  }
}

// Design figures behind the defaults (docs/pose.md §6): how far the other P3P solution
// is from the constraints, the sort's correspondence errors by azimuth, the blob bias.
void design_figures(int n) {
  {
    // The cube root inside both cubic solvers.
    std::vector<double> xs(1 << 14);
    std::mt19937_64 rng(3);
    for (double& x : xs)
      x = std::exp(std::uniform_real_distribution<double>(-20, 20)(rng));
    volatile double sink = 0;
    const std::uint64_t a = ticks();
    for (int k = 0; k < 20; ++k) {
      for (double x : xs)
        sink = sink + std::cbrt(x);
    }
    const std::uint64_t b = ticks();
    for (int k = 0; k < 20; ++k) {
      for (double x : xs)
        sink = sink + cbrt_fast(x);
    }
    const std::uint64_t c = ticks();
    const double per = 1.0 / (20.0 * xs.size());
    std::printf(
        "\ncube root: std::cbrt %.1f ticks, cbrt_fast %.1f ticks per call (accumulated chain)\n",
        static_cast<double>(b - a) * per, static_cast<double>(c - b) * per);
  }
  const auto cam = camera::CameraModel::reference();
  const auto pattern = geometry::MarkerPattern::paper();
  const auto mount = geometry::CameraMount::paper_vertical();
  const P3PPoints pts{pattern.left, pattern.middle, pattern.right};
  {
    synthetic::SceneGenerator gen(cam, pattern, mount, synthetic::OperatingRange{}, 31);
    const Eigen::Vector3d body_up =
        mount.body_from_camera.linear().transpose() * -Eigen::Vector3d::UnitZ();
    std::vector<double> v[2][3];  // [true/other][tilt gravity, tilt body, view]
    for (int c = 0; c < n; ++c) {
      const synthetic::Scene s = gen.next();
      P3PSolutions sols;
      const int m = solve_p3p(P3PSolver::InscribedAngle,
                              {s.bearings[0], s.bearings[1], s.bearings[2]}, pts, sols);
      for (int k = 0; k < m; ++k) {
        const bool truth = (sols[k].R - s.camera_from_pattern.linear()).norm() +
                               (sols[k].t - s.camera_from_pattern.translation()).norm() <
                           1e-6;
        const Plausibility g = assess_plausibility(sols[k], -s.gravity_cam, true, {});
        const Plausibility b = assess_plausibility(sols[k], body_up, false, {});
        v[truth ? 0 : 1][0].push_back(g.tilt_rad * 180 / M_PI);
        v[truth ? 0 : 1][1].push_back(b.tilt_rad * 180 / M_PI);
        v[truth ? 0 : 1][2].push_back(g.view_angle_rad * 180 / M_PI);
      }
    }
    std::printf("\nThe P3P solutions in the operating range (%d poses): true vs other, degrees\n\n",
                n);
    std::printf(
        "| solution | tilt vs gravity p99 / max | min | tilt vs body up p99 / max | min | view "
        "angle p99 / max | min |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (int w = 0; w < 2; ++w) {
      std::printf("| %s (%zu) | %.1f / %.1f | %.1f | %.1f / %.1f | %.1f | %.1f / %.1f | %.1f |\n",
                  w ? "other" : "true", v[w][0].size(), quantile(v[w][0], 0.99),
                  quantile(v[w][0], 1.0), quantile(v[w][0], 0.0), quantile(v[w][1], 0.99),
                  quantile(v[w][1], 1.0), quantile(v[w][1], 0.0), quantile(v[w][2], 0.99),
                  quantile(v[w][2], 1.0), quantile(v[w][2], 0.0));
    }
  }
  {
    // The paper's rule alone (the sort trusted at any azimuth), noise-free, no previous.
    PoseEstimatorConfig cfg;
    cfg.correct_sphere_bias = false;
    cfg.max_sorted_azimuth_rad = M_PI;
    const PoseEstimator est(cam, pattern, mount, cfg);
    synthetic::SceneGenerator gen(cam, pattern, mount, synthetic::OperatingRange{}, 32);
    int right[8] = {}, wrong[8] = {};
    for (int c = 0; c < n; ++c) {
      const synthetic::Scene s = gen.next();
      PoseInput in;
      for (int i = 0; i < 3; ++i)
        in.markers[i] = {s.pixels[i], s.radius_px[i]};
      const PoseEstimate e = est.estimate(in);
      if (e.status != PoseStatus::Ok) continue;
      const Eigen::Vector3d centre = e.pose.camera_in_pattern_m;
      const int bin = std::min(
          7, static_cast<int>(std::fabs(std::atan2(centre.y(), centre.x())) * 180 / M_PI / 10));
      ((e.pose.camera_from_pattern.linear() - s.camera_from_pattern.linear()).norm() > 0.3
           ? wrong
           : right)[bin]++;
    }
    std::printf(
        "\nThe sort by image y alone (trusted at any azimuth), noise-free, no previous pose: "
        "chosen poses by "
        "their azimuth from the leader's back\n\n| azimuth | right | wrong correspondence "
        "|\n|---|---|---|\n");
    for (int b = 0; b < 8; ++b) {
      std::printf("| %d-%d deg | %d | %d |\n", 10 * b, 10 * b + 10, right[b], wrong[b]);
    }
  }
  {
    std::printf(
        "\nBlob-centre bias (bounding-box centre minus the centre's projection, px), ball 28 deg "
        "off axis "
        "along image x\n\n| distance | pinhole | pinhole closed form | reference lens (k1 = -0.36) "
        "|\n"
        "|---|---|---|---|\n");
    const camera::CameraModel pinhole(camera::Intrinsics{}, camera::Distortion{});
    for (double d : {0.3, 0.5, 1.0, 2.0}) {
      const double th = 28.0 * M_PI / 180;
      const Eigen::Vector3d c(std::sin(th) * d, 0, std::cos(th) * d);
      Eigen::Vector2d pp, pr;
      pinhole.project(c, &pp);
      cam.project(c, &pr);
      const double closed =
          600 * (sphere_image_centre(Eigen::Vector2d(std::tan(th), 0), std::asin(0.02 / d)).x() -
                 std::tan(th));
      std::printf("| %.1f m | %+.3f | %+.3f | %+.3f |\n", d,
                  (blob_centre_px(pinhole, c, 0.02, BlobCentre::BoundingBox) - pp).x(), closed,
                  (blob_centre_px(cam, c, 0.02, BlobCentre::BoundingBox) - pr).x());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::max(100, std::atoi(argv[1])) : 100000;
  // Timer calibration: ticks per ns over a steady_clock interval, and the empty timer.
  const auto c0 = std::chrono::steady_clock::now();
  const std::uint64_t k0 = ticks();
  std::vector<double> empty;
  for (int i = 0; i < 200000; ++i) {
    const std::uint64_t a = ticks();
    const std::uint64_t b = ticks();
    empty.push_back(static_cast<double>(b - a));
  }
  while (std::chrono::steady_clock::now() - c0 < std::chrono::milliseconds(200)) {
  }
  const double ns_per_tick =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - c0).count() /
      static_cast<double>(ticks() - k0);
  const double overhead = quantile(empty, 0.5);
  double load[3] = {0, 0, 0};
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3) load[0] = -1;
    std::fclose(f);
  }
  std::printf(
      "bench_p3p: %d problems; timer overhead %.0f ticks removed, %.3f ns per tick; load average "
      "%.2f\n"
      "error = |R - R*|_F + |t - t*| / (1 + |t*|) of the best solution; ratios are from this run\n",
      n, overhead, ns_per_tick, load[0]);

  std::vector<std::pair<std::string, Solve>> solvers = {
      {"inscribed-angle",
       [](const Problem& p, P3PSolutions& o) {
         return solve_p3p(P3PSolver::InscribedAngle, p.bearings, p.points, o);
       }},
      {"lambda-twist",
       [](const Problem& p, P3PSolutions& o) {
         return solve_p3p(P3PSolver::LambdaTwist, p.bearings, p.points, o);
       }},
      {"ding", [](const Problem& p,
                  P3PSolutions& o) { return solve_p3p(P3PSolver::Ding, p.bearings, p.points, o); }},
      {"inscribed-angle, pattern precomputed",
       [](const Problem& p, P3PSolutions& o) {
         return solve_inscribed_angle(p.bearings, p.pattern, o);
       }},
      {"inscribed-angle tracking",
       [](const Problem& p, P3PSolutions& o) {
         return solve_p3p_tracking(p.bearings, p.points, p.previous, o).count;
       }},
  };
  std::vector<std::pair<std::string, Solve>> slow = {
      {"inscribed-angle sampled (reference)",
       [](const Problem& p, P3PSolutions& o) {
         return solve_p3p(P3PSolver::InscribedAngleSampled, p.bearings, p.points, o);
       }},
#ifdef TANDEM_HAVE_OPENCV
      {"OpenCV SOLVEPNP_P3P (cv::solveP3P)",
       [](const Problem& p, P3PSolutions& o) { return solve_opencv(p, o, cv::SOLVEPNP_P3P); }},
      {"OpenCV SOLVEPNP_AP3P (cv::solveP3P)",
       [](const Problem& p, P3PSolutions& o) { return solve_opencv(p, o, cv::SOLVEPNP_AP3P); }},
#endif
  };

  const std::vector<Problem> op = with_patterns(operating_range_problems(n, 4242));
  std::vector<Stats> fast = run(op, solvers, 5, ns_per_tick, overhead);
  std::vector<Stats> rest = run(op, slow, 1, ns_per_tick, overhead);
  fast.insert(fast.end(), rest.begin(), rest.end());
  print_table(
      "Operating range: follower behind the leader, 0.3-5 m, tilts <= 20 deg, relative yaw <= 30 "
      "deg",
      fast, ns_per_tick, op.size());
  print_ratios(fast);
#ifndef TANDEM_HAVE_OPENCV
  std::printf(
      "(OpenCV not found at configure time: its rows are missing; scripts/bootstrap bench)\n");
#else
  std::printf(
      "(OpenCV %s; the rows include building the input Mats and converting rvecs back to R)\n",
      CV_VERSION);
  opencv_breakdown(op, ns_per_tick, overhead);
#endif

  const std::vector<Problem> gen = with_patterns(generic_problems(n, 99));
  std::vector<Stats> g =
      run(gen, {solvers[0], solvers[1], solvers[2], solvers[3]}, 3, ns_per_tick, overhead);
  print_table(
      "Generic problems: normalised image points in [-1,1]^2, depths 0.1-100 m, random triangles",
      g, ns_per_tick, gen.size());
  print_ratios(g);

  refinement_study("operating range", op, ns_per_tick, overhead);
  refinement_study("generic problems", gen, ns_per_tick, overhead);
  refinement_study("far (50-500 m) and nearly collinear problems",
                   with_patterns(hard_problems(n, 77)), ns_per_tick, overhead);

  // The whole estimator per frame (undistortion, P3P, bias correction, checks).
  {
    const auto cam = camera::CameraModel::reference();
    const auto pattern = geometry::MarkerPattern::paper();
    const auto mount = geometry::CameraMount::paper_vertical();
    synthetic::OperatingRange range;
    range.max_relative_yaw_rad = 15.0 * M_PI / 180;
    synthetic::SceneGenerator sg(cam, pattern, mount, range, 5);
    std::vector<PoseInput> inputs(std::min(n, 20000));
    for (auto& in : inputs) {
      const synthetic::Scene s = sg.next();
      for (int i = 0; i < 3; ++i)
        in.markers[i] = {s.pixels[i], s.radius_px[i]};
      in.gravity_cam = s.gravity_cam;
    }
    std::printf("\nPoseEstimator::estimate per frame (%zu frames, no previous pose)\n\n",
                inputs.size());
    std::printf("| configuration | median us | p99 us |\n|---|---|---|\n");
    for (bool bias : {false, true}) {
      PoseEstimatorConfig cfg;
      cfg.correct_sphere_bias = bias;
      const PoseEstimator est(cam, pattern, mount, cfg);
      std::vector<double> t;
      volatile int sink = 0;
      for (const PoseInput& in : inputs) {
        const std::uint64_t a = ticks();
        const PoseEstimate e = est.estimate(in);
        const std::uint64_t b = ticks();
        sink = sink + e.candidate_count;
        t.push_back((static_cast<double>(b - a) - overhead) * ns_per_tick * 1e-3);
      }
      std::printf("| %s | %.2f | %.2f |\n",
                  bias ? "with sphere-bias correction" : "no bias correction", quantile(t, 0.5),
                  quantile(t, 0.99));
    }
  }
  estimator_accuracy();
  design_figures(n);
  return 0;
}
