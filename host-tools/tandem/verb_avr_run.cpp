// tandem avr-run: run an AVR ELF under simavr in simulated time, print its UART0 output,
// and exit with the firmware's verdict (see host-tools/avrsim). Text is printed as it is;
// the leader firmware's protocol frames are decoded (or shown as hex), never written to the
// terminal raw; --uart-out keeps the exact bytes in a file.
#include <fstream>
#include <iostream>

#include "tandem/avrsim/simulator.hpp"
#include "tandem/serial/uart_text.hpp"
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
  static std::string frames = "decoded", uart_out;
  verb->add_option("--frames", frames,
                   "Protocol frames in the output: decoded (one line each) or hex; other "
                   "binary bytes are always shown as hex")
      ->capture_default_str()
      ->check(CLI::IsMember({"decoded", "hex"}));
  verb->add_option("--uart-out", uart_out, "Also write the exact UART0 bytes to this file");
  verb->callback([&ctx] {
    std::ofstream raw;
    if (!uart_out.empty()) {
      raw.open(uart_out, std::ios::binary);
      if (!raw) throw Failure("--uart-out " + uart_out + ": cannot write", Exit::Usage);
    }
    avrsim::VerdictResult r;
    try {
      r = avrsim::run_verdict(elf, max_s, options);
    } catch (const std::exception& e) {
      throw Failure(e.what(), Exit::Usage);
    }
    if (raw.is_open() && !raw.write(r.output.data(), static_cast<std::streamsize>(r.output.size())))
      throw Failure("--uart-out " + uart_out + ": write failed");
    if (!quiet)
      std::cout << serial::uart_text(r.output, frames == "hex" ? serial::FrameView::Hex
                                                               : serial::FrameView::Decoded)
                << std::flush;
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
