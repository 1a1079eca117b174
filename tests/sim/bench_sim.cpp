// bench_sim: the closed loop's real-time factor on one core (simulated seconds per wall
// second, simavr and 60 Hz rendering included) and where the wall time goes. Baseline in
// the same run: the same scenario with every frame rendered in full (a self-written
// baseline: the renderer before region rendering).
//   bench_sim [SCENARIO [SIM_SECONDS [region]]]     default: circle 30; `region`: no baseline
#include <time.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "tandem/sim/closed_loop.hpp"

using namespace tandem;

namespace {

double cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct Measured {
  double wall_s = 0, cpu_s = 0;
  sim::RunResult r;
};

Measured measure(const std::string& name, double seconds, bool region) {
  sim::SimOptions o;
  o.scenario = sim::load_scenario(
      name, TANDEM_SIM_SCENARIO_DIR,
      {"duration_s=" + std::to_string(seconds), "leader.settle_s=2", "follower.start_s=0.5",
       std::string("camera.render_region=") + (region ? "true" : "false")});
  o.leader_elf = TANDEM_LEADER_ELF;
  o.follower = sim::follower_config_for(o.scenario, TANDEM_SOURCE_DIR);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_s();
  sim::Simulation s(o);
  Measured m;
  m.r = s.run();
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  m.cpu_s = cpu_s() - c0;
  return m;
}

void report(const char* label, const Measured& m) {
  const sim::Profile& p = m.r.profile;
  const double other = m.wall_s - p.leader_s - p.plant_s - p.render_s - p.follower_s;
  std::printf(
      "%-28s %6.1f s simulated in %6.2f s CPU (%6.2f s wall): %5.1fx real time on CPU time "
      "(%4.1fx on wall time; the wall figure includes other load on the machine)\n",
      label, m.r.simulated_s, m.cpu_s, m.wall_s, m.r.simulated_s / m.cpu_s,
      m.r.simulated_s / m.wall_s);
  std::printf("  (breakdown below in wall time)\n");
  std::printf("  leader (simavr + model) %6.2f s  %4.1f %%   %6.3f ms per simulated s\n",
              p.leader_s, 100 * p.leader_s / m.wall_s, 1000 * p.leader_s / m.r.simulated_s);
  std::printf("  follower plant          %6.2f s  %4.1f %%   (proxy core + emulator + model)\n",
              p.plant_s, 100 * p.plant_s / m.wall_s);
  std::printf(
      "  render                  %6.2f s  %4.1f %%   %6.3f ms per frame (%zu frames, %zu region, "
      "%zu redone)\n",
      p.render_s, 100 * p.render_s / m.wall_s, 1000 * p.render_s / double(m.r.frames), m.r.frames,
      m.r.region_frames, m.r.region_redone);
  if (m.r.region_frames > 0) {
    const auto& k = m.r.scenario;
    (void)k;
    std::printf("  mean region: %.0f px (%.1f %% of a 640x480 frame)\n",
                m.r.region_pixels / double(m.r.region_frames),
                100 * m.r.region_pixels / double(m.r.region_frames) / (640.0 * 480.0));
  }
  std::printf(
      "  follower core           %6.2f s  %4.1f %%   %6.3f ms per frame (pipeline, filter, "
      "control)\n",
      p.follower_s, 100 * p.follower_s / m.wall_s, 1000 * p.follower_s / double(m.r.frames));
  std::printf("  loop, logs, rest        %6.2f s  %4.1f %%\n", other, 100 * other / m.wall_s);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "circle";
  const double seconds = argc > 2 ? std::stod(argv[2]) : 30;
  std::printf("bench_sim: scenario %s (reference environment), %.0f s simulated, one core\n",
              name.c_str(), seconds);
  const Measured region = measure(name, seconds, true);
  report("region rendering (default)", region);
  if (argc > 3 && std::string(argv[3]) == "region") return 0;
  const Measured full = measure(name, seconds, false);
  report("baseline: full frames", full);
  std::printf("speed-up of region rendering over full frames: %.2fx (whole loop)\n",
              full.wall_s / region.wall_s);
  std::printf("frames with a pose: %zu / %zu (region), %zu / %zu (full)\n", region.r.frames_ok,
              region.r.frames, full.r.frames_ok, full.r.frames);
  return 0;
}
