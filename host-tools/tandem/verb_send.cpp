// tandem send: send Command frames to a drone-proxy through a serial port (bench use with
// a USB-serial adapter): the command is repeated at --rate for --duration, as the
// controller would; when it stops, the proxy's failsafe hovers, then lands.
#include <chrono>
#include <iostream>
#include <thread>

#include "serial_options.hpp"
#include "tandem/link.hpp"
#include "tandem/serial/message_text.hpp"
#include "verbs.hpp"

namespace tandem::cli {

void add_send(CLI::App& app, Context&) {
  auto* verb = app.add_subcommand("send", "Send a Command to a drone-proxy over a serial port");
  static PortOptions port_options;
  static std::string action;
  static double roll = 0, pitch = 0, gaz = 0, yaw = 0, duration = 1.0, rate = 50;
  add_port_options(verb, port_options, "the drone-proxy's serial port (a USB-serial adapter)");
  verb->add_option("action", action,
                   "takeoff | land | hover | emergency | reset-emergency | ftrim | move")
      ->required()
      ->check(CLI::IsMember(
          {"takeoff", "land", "hover", "emergency", "reset-emergency", "ftrim", "move"}));
  verb->add_option("--roll", roll, "move: fraction of euler_angle_max, + tilts right")
      ->check(CLI::Range(-1.0, 1.0));
  verb->add_option("--pitch", pitch, "move: fraction of euler_angle_max, + nose up")
      ->check(CLI::Range(-1.0, 1.0));
  verb->add_option("--gaz", gaz, "move: fraction of control_vz_max, + climbs")
      ->check(CLI::Range(-1.0, 1.0));
  verb->add_option("--yaw", yaw, "move: fraction of control_yaw, + clockwise")
      ->check(CLI::Range(-1.0, 1.0));
  verb->add_option("--duration", duration, "Seconds to keep sending (0: one frame)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
  verb->add_option("--rate", rate, "Frames per second while sending")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 200.0));
  verb->callback([] {
    msg::Command c;
    try {
      c = serial::make_command(action, roll, pitch, gaz, yaw);
    } catch (const std::exception& e) {
      throw Failure(e.what(), Exit::Usage);
    }
    if (action != "move" && (roll != 0 || pitch != 0 || gaz != 0 || yaw != 0))
      throw Failure("--roll/--pitch/--gaz/--yaw only apply to move", Exit::Usage);
    posix::SerialPort port = open_port(port_options);
    try {
      Sender sender;
      uint8_t frame[frame::kMaxEncoded];
      const auto start = std::chrono::steady_clock::now();
      const auto period = std::chrono::duration<double>(1.0 / rate);
      size_t sent = 0;
      uint8_t payload[frame::kMaxPayload];
      const uint8_t plen = msg::encode_payload(c, payload, sizeof payload);
      const std::string text =
          serial::message_text(static_cast<uint8_t>(msg::MsgId::Command), payload, plen);
      do {
        const uint8_t n = sender.encode(c, frame, sizeof frame);
        port.write_all(frame, n);
        ++sent;
        std::this_thread::sleep_until(start + sent * period);
      } while (std::chrono::steady_clock::now() - start < std::chrono::duration<double>(duration));
      port.drain();
      std::cout << "sent " << sent << " x " << text << " to " << port.path() << "\n";
    } catch (const posix::SerialError& e) {
      throw Failure(e.what(), Exit::Failed);
    }
  });
}

}  // namespace tandem::cli
