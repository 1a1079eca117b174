// tandem avr-run: run an AVR ELF under simavr in simulated time, print its UART0 output,
// and exit with the firmware's verdict (see host-tools/avrsim).
#include <iostream>

#include "tandem/avrsim/simulator.hpp"
#include "verbs.hpp"

namespace tandem::cli {

void add_avr_run(CLI::App& app, Context& ctx) {
  auto* verb = app.add_subcommand(
      "avr-run",
      "Run an AVR test ELF under simavr; exit 0 PASS, 1 FAIL, 3 crash, 4 timeout, "
      "5 stopped without verdict");
  static std::string elf;
  static double max_s = 60;
  static avrsim::SimulatorOptions options;
  static bool quiet = false;
  verb->add_option("elf", elf, "AVR ELF file")->required();
  verb->add_option("--max-seconds", max_s, "Simulated-time limit")->capture_default_str();
  verb->add_option("--mcu", options.mcu, "Override the part (default: the ELF's .mmcu tag)");
  verb->add_option("--frequency", options.frequency_hz, "Override the clock in Hz");
  verb->add_flag("--quiet", quiet, "Do not echo the firmware's output");
  verb->callback([&ctx] {
    avrsim::VerdictResult r;
    try {
      r = avrsim::run_verdict(elf, max_s, options);
    } catch (const std::exception& e) {
      throw Failure(e.what(), Exit::Usage);
    }
    if (!quiet) std::cout << r.output << std::flush;
    switch (r.verdict) {
      case avrsim::Verdict::Pass:
        ctx.exit_code = Exit::Ok;
        break;
      case avrsim::Verdict::Fail:
        ctx.exit_code = Exit::Failed;
        break;
      case avrsim::Verdict::Crashed:
        std::cerr << "tandem avr-run: " << elf << ": firmware crashed\n";
        ctx.exit_code = Exit::Incompatible;
        break;
      case avrsim::Verdict::Timeout:
        std::cerr << "tandem avr-run: " << elf << ": no verdict within " << max_s
                  << " s simulated\n";
        ctx.exit_code = Exit::Timeout;
        break;
      case avrsim::Verdict::NoVerdict:
        std::cerr << "tandem avr-run: " << elf << ": stopped without a verdict\n";
        ctx.exit_code = Exit::NoVerdict;
        break;
    }
  });
}

}  // namespace tandem::cli
