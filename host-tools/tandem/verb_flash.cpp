// tandem flash: write the leader firmware with avrdude, after checking the port and the
// image (exists, valid Intel hex, fits the part); --dry-run checks the image and prints the
// exact avrdude command instead (avrdude 7.1 has no dry-run programmer).
#include <iostream>

#include "tandem/flash/avrdude.hpp"
#include "verbs.hpp"

namespace tandem::cli {

void add_flash(CLI::App& app, Context& ctx) {
  auto* verb = app.add_subcommand(
      "flash", "Flash the leader firmware with avrdude (make flash; PROGRAMMER, PORT, PART, BAUD)");
  static flash::FlashOptions o;
  static bool dry_run = false;
  verb->add_option("--hex", o.hex, "Intel hex image")->capture_default_str();
  verb->add_option("--programmer,-c", o.programmer,
                   "avrdude programmer (arduino, stk500v2, usbasp, ...)")
      ->capture_default_str();
  verb->add_option(
      "--port,-P", o.port,
      "Serial port of the programmer or bootloader (default /dev/ttyUSB0; 'usb' for USB "
      "programmers)");
  verb->add_option("--part,-p", o.part, "avrdude part (m1284p, m644p)")->capture_default_str();
  verb->add_option("--baud,-b", o.baud, "Serial baud rate (0: avrdude's default)")
      ->capture_default_str();
  verb->add_option("--avrdude", o.avrdude, "avrdude program")->capture_default_str();
  verb->add_flag(
      "--no-verify", [](int64_t) { o.verify = false; }, "Skip the read-back verification (-V)");
  verb->add_flag("--dry-run,-n", dry_run, "Print the avrdude command instead of running it");
  verb->callback([&ctx] {
    const std::vector<std::string> argv = flash::avrdude_command(o);
    // The image is checked in the dry run too: it says what the real run would do.
    if (auto why = flash::check_hex(o)) throw Failure(*why, Exit::Usage);
    if (dry_run) {
      std::cout << flash::shell_line(argv) << "\n";
      return;
    }
    if (auto why = flash::check_port(o)) throw Failure(*why, Exit::Usage);
    std::cerr << "+ " << flash::shell_line(argv) << "\n";
    std::string error;
    const int rc = flash::run(argv, &error);
    if (rc < 0) throw Failure(error + " (install avrdude, or give --avrdude)", Exit::Usage);
    if (rc != 0) throw Failure("avrdude failed (exit " + std::to_string(rc) + ")");
    ctx.exit_code = Exit::Ok;
  });
}

}  // namespace tandem::cli
