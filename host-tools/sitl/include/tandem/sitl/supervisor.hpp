// `tandem sitl`: starts every process of a real-binary software-in-the-loop run (plan.hpp),
// relays and taps the serial lines and, with faults, the navdata; applies the fault
// schedule; prints a live status line; stops everything on the duration, on SIGINT or
// SIGTERM, or when a child dies unexpectedly; writes each process's log, scene.csv, the
// follower's CSV, faults.csv and result.json into the run's directory.
#pragma once

#include <string>

#include "tandem/follower/follower_config.hpp"
#include "tandem/sim/scenario.hpp"
#include "tandem/sitl/plan.hpp"

namespace tandem::sitl {

struct SitlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs one SITL flight; returns 0 when it ran for the whole duration (or until a
// signal), 1 when a child died unexpectedly or a part failed (named on stderr).
// `follower_yaml`: the follower's configuration text (variant already set).
int run_sitl(const SitlOptions& o, const sim::Scenario& s, const follower::FollowerConfig& fc,
             const std::string& follower_yaml);

// Stops a running run_sitl() from a signal handler.
void request_stop();

}  // namespace tandem::sitl
