// bench_firmware: the leader firmware's budgets, measured on the real ELF under simavr.
//   - control step (decode of the NavState frame + odometry + mission + setpoint +
//     control + Command encode), in cycles from the firmware's timing pins, over a full
//     circle mission (the paper's 2 m x 5 rounds at 0.5 m/s), navdata at 15 Hz and at
//     100 Hz; max, median, p99, and the worst case against the 2 ms budget;
//   - stack high-water mark by stack painting, with static RAM: against 75 % of 2 KiB;
//   - the same on the ATmega644P image.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "tandem/leader/params.hpp"
#include "tandem/leader_fil/rig.hpp"

using namespace tandem;
using namespace tandem::leader;
using namespace tandem::leader_fil;

namespace {

constexpr double kBudgetS = 0.002;  // 2 ms per control step
constexpr double kRamBudgetBytes = 2048 * 0.75;

struct Result {
  std::string name;
  size_t steps = 0;
  uint64_t max = 0, median = 0, p99 = 0, max_decode = 0, max_control = 0;
  uint32_t hz = 0;
  uint16_t stack = 0, static_ram = 0;
  bool done = false;
  double mission_s = 0;
};

Result measure(const char* elf, const char* name, double navdata_hz) {
  RigOptions o;
  o.elf = elf;
  o.navdata_hz = navdata_hz;
  o.timing_pins = true;
  Rig rig(o);
  rig.sim().paint_stack();
  rig.run(0.5);
  msg::ParamSet s;
  s.index = static_cast<uint8_t>(ParamId::Shape);
  s.value = 2;  // circle, the default 2 m x 5 rounds at 500 mm/s
  rig.send(s);
  rig.run(0.2);
  rig.start_mission();
  Result r;
  r.name = name;
  r.hz = static_cast<uint32_t>(navdata_hz);
  const double t0 = rig.time_s();
  r.done = rig.run_until([&] { return rig.text_time("state done").has_value(); }, 150);
  r.mission_s = rig.time_s() - t0;
  std::vector<uint64_t> total;
  for (const StepCycles& c : rig.steps) {
    total.push_back(c.total());
    r.max_decode = std::max(r.max_decode, c.decode);
    r.max_control = std::max(r.max_control, c.control);
  }
  std::sort(total.begin(), total.end());
  r.steps = total.size();
  if (!total.empty()) {
    r.max = total.back();
    r.median = total[total.size() / 2];
    r.p99 = total[total.size() * 99 / 100];
  }
  r.stack = rig.sim().stack_high_water_bytes();
  r.static_ram = static_cast<uint16_t>(rig.sim().static_ram_end() - 0x100);
  return r;
}

}  // namespace

int main() {
  const double f = 14745600.0;
  std::vector<Result> results = {measure(TANDEM_LEADER_ELF, "atmega1284p", 15),
                                 measure(TANDEM_LEADER_ELF, "atmega1284p", 100),
                                 measure(TANDEM_LEADER_ELF_644P, "atmega644p", 15)};
  bool ok = true;
  std::printf(
      "control step = NavState decode (PB0) + odometry..Command encode (PB1), cycles at "
      "14.7456 MHz; budget 2 ms = %.0f cycles\n",
      kBudgetS * f);
  std::printf("%-12s %6s %6s %9s %9s %9s %10s %10s %8s %7s %8s %9s\n", "part", "nav_hz", "steps",
              "median", "p99", "max", "max_ms", "of_budget", "stack_B", "static", "ram_use",
              "mission_s");
  for (const Result& r : results) {
    const double max_ms = r.max / f * 1000;
    const double ram = r.stack + r.static_ram;
    std::printf("%-12s %6u %6zu %9llu %9llu %9llu %10.3f %9.1f%% %8u %7u %7.1f%% %9.1f\n",
                r.name.c_str(), r.hz, r.steps, static_cast<unsigned long long>(r.median),
                static_cast<unsigned long long>(r.p99), static_cast<unsigned long long>(r.max),
                max_ms, 100 * r.max / (kBudgetS * f), r.stack, r.static_ram, 100 * ram / 2048.0,
                r.mission_s);
    std::printf("%-12s        worst decode %llu cycles, worst control step %llu cycles\n", "",
                static_cast<unsigned long long>(r.max_decode),
                static_cast<unsigned long long>(r.max_control));
    if (!r.done || r.steps == 0 || r.max > kBudgetS * f || ram > kRamBudgetBytes) ok = false;
  }
  std::printf("budgets: control step <= 2 ms, static RAM + stack <= 75 %% of 2 KiB (%.0f B): %s\n",
              kRamBudgetBytes, ok ? "met" : "NOT MET");
  return ok ? 0 : 1;
}
