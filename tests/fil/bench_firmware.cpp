// bench_firmware: the leader firmware's budgets, measured on the real ELF under simavr.
//   - control step (decode of the NavState frame + odometry + mission + setpoint +
//     control + Command encode), in cycles from the firmware's timing pins, over a full
//     circle mission (the paper's 2 m x 5 rounds at 0.5 m/s), navdata at 15 Hz and at
//     100 Hz; max, median, p99, and the worst case against the 2 ms budget;
//   - stack high-water mark by stack painting, with static RAM: against 75 % of 2 KiB;
//   - the same on the ATmega644P image.
//
// `bench_firmware --profile <figure>` (hover, line, circle, eight, waypoints) instead
// prints where the control steps of one mission (1284P, 15 Hz) spend their cycles, by
// function (self cycles, from the instruction trace while PB0 or PB1 is high).
#include <cxxabi.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "tandem/leader/params.hpp"
#include "tandem/leader_fil/rig.hpp"
#include "tandem/test/waypoints.hpp"

using namespace tandem;
using namespace tandem::leader;
using namespace tandem::leader_fil;

namespace {

constexpr double kBudgetS = 0.002;  // 2 ms per control step
constexpr double kRamBudgetBytes = 2048 * 0.75;

struct Result {
  std::string name;
  int shape = 0;
  size_t steps = 0;
  uint64_t max = 0, median = 0, p99 = 0, max_decode = 0, max_control = 0;
  uint64_t median_decode = 0, median_control = 0;
  uint32_t hz = 0;
  uint16_t stack = 0, static_ram = 0;
  bool done = false;
  double mission_s = 0;
};

void set(Rig& rig, ParamId id, int32_t v) {
  msg::ParamSet s;
  s.index = static_cast<uint8_t>(id);
  s.value = v;
  rig.send(s);
  rig.run(0.02);
}

// One mission of `shape` (the parameters' defaults: line 1.5 m x 6, circle 2 m x 5, eight
// 2 m x 1 m x 3, at 500 mm/s; waypoints: a 4-point list), all NavStates of the flight.
// Profile mode: cycles while a timing pin is high, by function: self, and inclusive
// (the functions on a shadow call stack kept from the stack pointer).
struct Profile {
  std::vector<avrsim::ElfSymbol> fns;  // sized functions, by address
  std::vector<uint64_t> self, inclusive, calls;
  struct Frame {
    size_t fn;
    uint16_t sp;
  };
  std::vector<Frame> stack;
  uint64_t cycle = 0;
  bool active = false;
  uint64_t other = 0;  // outside any sized function (libgcc)
  std::vector<uint64_t> other_by_label;
  std::vector<avrsim::ElfSymbol> labels;

  explicit Profile(const char* elf) {
    for (const avrsim::ElfSymbol& s : avrsim::elf_symbols(elf)) {
      if (s.function && s.size > 0) fns.push_back(s);
      if (!s.name.empty() && s.value < 0x800000u && s.name[0] != '.') labels.push_back(s);
    }
    auto by_addr = [](const avrsim::ElfSymbol& x, const avrsim::ElfSymbol& y) {
      return x.value < y.value;
    };
    std::sort(fns.begin(), fns.end(), by_addr);
    std::sort(labels.begin(), labels.end(), by_addr);
    self.assign(fns.size(), 0);
    inclusive.assign(fns.size(), 0);
    calls.assign(fns.size(), 0);
    other_by_label.assign(labels.size(), 0);
  }
  // The sized function holding pc, or fns.size().
  size_t find(uint32_t pc) const {
    auto it = std::upper_bound(fns.begin(), fns.end(), pc,
                               [](uint32_t v, const avrsim::ElfSymbol& s) { return v < s.value; });
    if (it == fns.begin()) return fns.size();
    --it;
    return pc < it->value + it->size ? static_cast<size_t>(it - fns.begin()) : fns.size();
  }
  size_t label(uint32_t pc) const {
    auto it = std::upper_bound(labels.begin(), labels.end(), pc,
                               [](uint32_t v, const avrsim::ElfSymbol& s) { return v < s.value; });
    return it == labels.begin() ? 0 : static_cast<size_t>(it - labels.begin() - 1);
  }
  uint32_t last_pc = 0;
  void instruction(uint32_t pc, uint64_t now, const uint8_t* data) {
    if (active) {
      const uint64_t d = now - cycle;
      const size_t f = find(last_pc);
      if (f < fns.size()) {
        self[f] += d;
      } else if (!labels.empty()) {
        other_by_label[label(last_pc)] += d;
      }
      other += f < fns.size() ? 0 : d;
      // Each function on the stack once (recursion aside), plus a leaf outside it.
      for (size_t i = 0; i < stack.size(); ++i) {
        bool seen = false;
        for (size_t j = 0; j < i; ++j)
          seen = seen || stack[j].fn == stack[i].fn;
        if (!seen) inclusive[stack[i].fn] += d;
      }
    }
    const uint16_t sp = static_cast<uint16_t>(data[0x5D] | (data[0x5E] << 8));
    while (!stack.empty() && sp > stack.back().sp)
      stack.pop_back();
    const size_t f = find(pc);
    if (f < fns.size() && fns[f].value == pc) {
      stack.push_back({f, sp});
      if ((data[0x25] & 0x03) != 0) ++calls[f];
    }
    active = (data[0x25] & 0x03) != 0;
    last_pc = pc;
    cycle = now;
  }
};

Result measure(const char* elf, const char* name, double navdata_hz, int shape,
               Profile* profile = nullptr) {
  RigOptions o;
  o.elf = elf;
  o.navdata_hz = navdata_hz;
  o.timing_pins = true;
  Rig rig(o);
  rig.sim().paint_stack();
  if (profile != nullptr) {
    const uint8_t* data = rig.sim().sram();  // data space from 0: PORTB 0x25, SP 0x5D
    rig.sim().on_instruction(
        [profile, data](uint32_t pc, uint64_t cycle) { profile->instruction(pc, cycle, data); });
  }
  rig.run(0.5);
  if (shape == 4) {
    for (const msg::Waypoint& w : test::waypoint_list({{1000, 0, 1000, 0, 0, 500},
                                                       {1000, 1000, 1400, 1571, 0, 500},
                                                       {0, 1000, 1000, 3141, 0, 500},
                                                       {0, 0, 1000, 0, 0, 500}})) {
      rig.send(w);
      rig.run(0.02);
    }
  }
  set(rig, ParamId::Shape, shape);
  rig.run(0.2);
  rig.start_mission();
  Result r;
  r.name = name;
  r.shape = shape;
  r.hz = static_cast<uint32_t>(navdata_hz);
  const double t0 = rig.time_s();
  // Only the steps of the mission: the frames sent before it (parameters, start) are
  // decoded into the first step's window and are not NavState decoding.
  const size_t first = rig.steps.size() + 1;
  r.done = rig.run_until([&] { return rig.text_time("state done").has_value(); }, 150);
  r.mission_s = rig.time_s() - t0;
  if (rig.steps.size() > first)
    rig.steps.erase(rig.steps.begin(), rig.steps.begin() + static_cast<long>(first));
  std::vector<uint64_t> total;
  for (const StepCycles& c : rig.steps) {
    total.push_back(c.total());
    r.max_decode = std::max(r.max_decode, c.decode);
    r.max_control = std::max(r.max_control, c.control);
  }
  std::vector<uint64_t> dec, ctl;
  for (const StepCycles& c : rig.steps) {
    dec.push_back(c.decode);
    ctl.push_back(c.control);
  }
  std::sort(dec.begin(), dec.end());
  std::sort(ctl.begin(), ctl.end());
  if (!dec.empty()) {
    r.median_decode = dec[dec.size() / 2];
    r.median_control = ctl[ctl.size() / 2];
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

std::string demangle(const std::string& name) {
  int status = 0;
  char* d = abi::__cxa_demangle(name.c_str(), nullptr, nullptr, &status);
  std::string out = status == 0 && d != nullptr ? d : name;
  std::free(d);
  return out;
}

int profile(const char* figure) {
  const char* shapes[] = {"hover", "line", "circle", "eight", "waypoints"};
  int shape = -1;
  for (int i = 0; i < 5; ++i)
    if (std::strcmp(figure, shapes[i]) == 0) shape = i;
  if (shape < 0) {
    std::fprintf(stderr,
                 "bench_firmware: unknown figure '%s' (hover, line, circle, eight, waypoints)\n",
                 figure);
    return 2;
  }
  Profile p(TANDEM_LEADER_ELF);
  const Result r = measure(TANDEM_LEADER_ELF, "atmega1284p", 15, shape, &p);
  const double steps = static_cast<double>(std::max<size_t>(r.steps, 1));
  std::printf(
      "%s mission, %zu steps, per step (timing pins high, before and during the mission):\n",
      figure, r.steps);
  std::printf("%9s %9s %7s  %s\n", "inclusive", "self", "calls", "function");
  std::vector<size_t> order(p.fns.size());
  for (size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](size_t x, size_t y) { return p.inclusive[x] > p.inclusive[y]; });
  for (size_t i : order) {
    if (p.inclusive[i] == 0 && p.self[i] == 0) continue;
    std::printf("%9.0f %9.0f %7.1f  %s\n", p.inclusive[i] / steps, p.self[i] / steps,
                p.calls[i] / steps, demangle(p.fns[i].name).c_str());
  }
  std::printf("outside sized functions (libgcc, by the label below): %.0f\n", p.other / steps);
  for (size_t i = 0; i < p.labels.size(); ++i)
    if (p.other_by_label[i] > 0)
      std::printf("%9s %9.0f %7s  %s\n", "", p.other_by_label[i] / steps, "",
                  p.labels[i].name.c_str());
  return 0;
}

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--profile") == 0) return profile(argv[2]);
  const double f = 14745600.0;
  std::vector<Result> results = {measure(TANDEM_LEADER_ELF, "atmega1284p", 15, 2),
                                 measure(TANDEM_LEADER_ELF, "atmega1284p", 100, 2),
                                 measure(TANDEM_LEADER_ELF_644P, "atmega644p", 15, 2),
                                 measure(TANDEM_LEADER_ELF, "atmega1284p", 15, 1),
                                 measure(TANDEM_LEADER_ELF, "atmega1284p", 15, 3),
                                 measure(TANDEM_LEADER_ELF, "atmega1284p", 15, 4),
                                 measure(TANDEM_LEADER_ELF, "atmega1284p", 15, 0)};
  const char* shapes[] = {"hover", "line", "circle", "eight", "waypoints"};
  bool ok = true;
  std::printf(
      "control step = NavState decode (PB0) + odometry..Command encode (PB1), cycles at "
      "14.7456 MHz; budget 2 ms = %.0f cycles\n",
      kBudgetS * f);
  std::printf("%-12s %-9s %6s %6s %9s %9s %9s %10s %10s %8s %7s %8s %9s\n", "part", "figure",
              "nav_hz", "steps", "median", "p99", "max", "max_ms", "of_budget", "stack_B", "static",
              "ram_use", "mission_s");
  for (const Result& r : results) {
    const double max_ms = r.max / f * 1000;
    const double ram = r.stack + r.static_ram;
    std::printf("%-12s %-9s %6u %6zu %9llu %9llu %9llu %10.3f %9.1f%% %8u %7u %7.1f%% %9.1f\n",
                r.name.c_str(), shapes[r.shape], r.hz, r.steps,
                static_cast<unsigned long long>(r.median), static_cast<unsigned long long>(r.p99),
                static_cast<unsigned long long>(r.max), max_ms, 100 * r.max / (kBudgetS * f),
                r.stack, r.static_ram, 100 * ram / 2048.0, r.mission_s);
    std::printf(
        "%-22s        decode median %llu max %llu cycles; control median %llu max %llu cycles\n",
        "", static_cast<unsigned long long>(r.median_decode),
        static_cast<unsigned long long>(r.max_decode),
        static_cast<unsigned long long>(r.median_control),
        static_cast<unsigned long long>(r.max_control));
    if (!r.done || r.steps == 0 || r.max > kBudgetS * f || ram > kRamBudgetBytes) ok = false;
  }
  std::printf("budgets: control step <= 2 ms, static RAM + stack <= 75 %% of 2 KiB (%.0f B): %s\n",
              kRamBudgetBytes, ok ? "met" : "NOT MET");
  return ok ? 0 : 1;
}
