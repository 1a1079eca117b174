#include "tandem/pose/p3p.hpp"

#include "tandem/pose/ding_p3p.hpp"
#include "tandem/pose/inscribed_angle_p3p.hpp"
#include "tandem/pose/lambda_twist_p3p.hpp"

namespace tandem::pose {

std::string_view to_string(P3PSolver solver) {
  switch (solver) {
    case P3PSolver::InscribedAngle:
      return "inscribed-angle";
    case P3PSolver::InscribedAngleSampled:
      return "inscribed-angle-sampled";
    case P3PSolver::LambdaTwist:
      return "lambda-twist";
    case P3PSolver::Ding:
      return "ding";
  }
  return "?";
}

int solve_p3p(P3PSolver solver, const P3PBearings& bearings, const P3PPoints& points,
              P3PSolutions& out) {
  switch (solver) {
    case P3PSolver::InscribedAngle:
      return solve_inscribed_angle(bearings, points, out);
    case P3PSolver::InscribedAngleSampled:
      return solve_inscribed_angle_sampled(bearings, points, out);
    case P3PSolver::LambdaTwist:
      return solve_lambda_twist(bearings, points, out);
    case P3PSolver::Ding:
      return solve_ding(bearings, points, out);
  }
  return 0;
}

TrackingResult solve_p3p_tracking(const P3PBearings& bearings, const P3PPoints& points,
                                  const P3PSolution& previous, P3PSolutions& out) {
  return track_inscribed_angle(bearings, points, previous, out);
}

}  // namespace tandem::pose
