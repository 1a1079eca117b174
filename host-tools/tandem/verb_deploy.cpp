// tandem deploy: put drone-proxy (or any program) on an AR.Drone and start it:
// FTP upload (binary mode) to the drone's FTP root /data/video, then over telnet:
// chmod, start it on the drone's debug serial port (1.0: /dev/ttyPA0, 2.0: /dev/ttyO3,
// detected), optionally hook it into the boot script, and check it is still running.
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>

#include "tandem/deploy/deploy_plan.hpp"
#include "tandem/deploy/net_clients.hpp"
#include "tandem/proxy/proxy_args.hpp"
#include "verbs.hpp"

namespace tandem::cli {

namespace {
std::vector<uint8_t> read_binary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Failure(path + ": cannot read", Exit::Usage);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void step(const std::string& s) {
  std::cout << "deploy: " << s << std::endl;
}

std::string detect_serial_device(deploy::TelnetClient& shell) {
  const auto probe = shell.run(deploy::version_probe_command());
  const auto v = deploy::parse_version_probe(probe.output);
  const std::string dev = deploy::serial_device_for(v);
  if (dev.empty())
    throw Failure(
        "cannot tell the drone version (neither /dev/ttyO3 nor /dev/ttyPA0 exists); "
        "pass --serial-device");
  step(std::string("AR.Drone ") + (v == deploy::DroneVersion::V1 ? "1.0" : "2.0") +
       ": debug serial port " + dev);
  return dev;
}

void upload(const deploy::DeployOptions& o, const std::vector<std::vector<uint8_t>>& files,
            const std::string& dev, bool console) {
  deploy::FtpClient ftp(o.drone, o.ftp_port);
  for (size_t i = 0; i < o.binaries.size(); ++i) {
    ftp.store(deploy::upload_name(o.binaries[i]), files[i]);
    step("uploaded " + o.binaries[i] + " -> " + deploy::remote_path(o, o.binaries[i]) + " (" +
         std::to_string(files[i].size()) + " bytes, size checked)");
  }
  if (o.autostart) {
    const std::string s = deploy::autostart_script(o, dev, console);
    ftp.store(deploy::autostart_script_name(), std::vector<uint8_t>(s.begin(), s.end()));
    step("uploaded " + deploy::remote_path(o, deploy::autostart_script_name()));
  }
  ftp.quit();
}

// One telnet session, so that the shell which started the program is the one that
// checks it (and has reaped it if it died): the start commands (the first that fails
// is a Failure), the check, then the autostart hook if it runs or its log if not.
struct StartScript {
  std::vector<std::string> queue;
  std::string verify, log;
  std::vector<std::string> autostart;
  size_t next = 0;
  bool running = false;
  deploy::TelnetClient::Result verified, log_output;

  std::optional<std::string> advance(const deploy::TelnetClient::Result* last) {
    if (last) {
      const std::string& done = queue[next - 1];
      if (done == verify) {
        verified = *last;
        running = last->output.find("TANDEM_RUNNING") != std::string::npos;
        if (running)
          queue.insert(queue.end(), autostart.begin(), autostart.end());
        else
          queue.push_back(log);
      } else if (done == log) {
        log_output = *last;
      } else if (last->status != 0) {
        throw Failure("on the drone: '" + done + "' failed (" + std::to_string(last->status) +
                      "): " + last->output);
      }
    }
    if (next == queue.size()) return std::nullopt;
    return queue[next++];
  }
};

// The program did not stay up: its first log line (the error, before any usage text)
// and the end of its log.
[[noreturn]] void report_not_running(const deploy::DeployOptions& o, const std::string& output) {
  const auto log = deploy::parse_log_report(output);
  throw Failure(deploy::basename_of(o.binaries[0]) + " is not running on the drone: " +
                (log.first_line.empty() ? "(its log is empty)" : log.first_line) +
                "\nthe end of its log:\n" + log.tail);
}

void start_and_verify(deploy::TelnetClient& shell, const deploy::DeployOptions& o,
                      const std::string& dev, bool console, bool default_boot) {
  StartScript script;
  script.queue = deploy::start_commands(o, dev, console);
  script.verify = deploy::verify_command(o);
  script.log = deploy::log_report_command(o);
  if (o.autostart) script.autostart = deploy::autostart_commands(o, default_boot);
  script.queue.push_back(script.verify);
  shell.session([&](const deploy::TelnetClient::Result* last) { return script.advance(last); });
  if (!script.running) report_not_running(o, script.log_output.output);
  const std::string& out = script.verified.output;
  const std::string pid = out.substr(out.find("pid"));
  step(deploy::basename_of(o.binaries[0]) + " is running on " + dev + " (" +
       pid.substr(0, pid.find('\n')) + ")");
  if (o.autostart)
    step("autostart installed in " + o.boot_script + " (backup " + o.boot_script + ".tandem-orig)");
}

void run(const deploy::DeployOptions& o, bool serial_given) {
  if (!proxy::is_ipv4_literal(o.drone))
    throw Failure("--drone '" + o.drone + "' is not a numeric IPv4 address", Exit::Usage);
  std::vector<std::vector<uint8_t>> files;
  for (const auto& b : o.binaries) {
    files.push_back(read_binary(b));
    if (files.back().empty()) throw Failure(b + ": empty file", Exit::Usage);
  }
  const bool default_boot = o.boot_script == deploy::DeployOptions{}.boot_script;
  const std::string target = o.drone + " (FTP " + std::to_string(o.ftp_port) + ", telnet " +
                             std::to_string(o.telnet_port) + ")";

  if (o.dry_run) {
    step("dry run: nothing is sent to " + target);
    for (size_t i = 0; i < o.binaries.size(); ++i)
      step("FTP STOR (binary) " + o.binaries[i] + " -> " +
           deploy::remote_path(o, deploy::upload_name(o.binaries[i])) + " (" +
           std::to_string(files[i].size()) + " bytes)");
    const std::string dev =
        serial_given ? o.serial_device : "<detected: /dev/ttyPA0 or /dev/ttyO3>";
    if (!serial_given) step("telnet: " + deploy::version_probe_command());
    for (const auto& c : deploy::start_commands(o, dev, !serial_given))
      step("telnet: " + c);
    step("telnet: " + deploy::verify_command(o));
    if (o.autostart) {
      step("FTP STOR " + deploy::remote_path(o, deploy::autostart_script_name()) + ":");
      std::cout << deploy::autostart_script(o, dev, !serial_given);
      for (const auto& c : deploy::autostart_commands(o, default_boot))
        step("telnet: " + c);
    }
    return;
  }

  try {
    step("connecting to " + target);
    deploy::TelnetClient shell(o.drone, o.telnet_port);
    const bool console = !serial_given;
    const std::string dev = serial_given ? o.serial_device : detect_serial_device(shell);
    upload(o, files, dev, console);
    start_and_verify(shell, o, dev, console, default_boot);
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const Failure*>(&e)) throw;
    throw Failure(e.what(), Exit::Failed);
  }
}
}  // namespace

void add_deploy(CLI::App& app, Context&) {
  auto* verb = app.add_subcommand(
      "deploy",
      "Upload programs to an AR.Drone (FTP), start the first one on the debug serial "
      "port (telnet), optionally at every boot");
  static deploy::DeployOptions o;
  static int ftp_port = 21, telnet_port = 23;
  verb->add_option("binaries", o.binaries, "Files to upload; the first one is started")->required();
  verb->add_option("--drone", o.drone, "The drone's numeric IPv4 address")->capture_default_str();
  verb->add_flag("--autostart", o.autostart, "Also start it at every boot (boot-script hook)");
  verb->add_flag("--dry-run", o.dry_run, "Print every step, contact nothing");
  auto* dev = verb->add_option("--serial-device", o.serial_device,
                               "Serial device for the program (default: detect 1.0/2.0)");
  verb->add_option("--program-args", o.program_args,
                   "Extra arguments for the started program (shell syntax)");
  verb->add_option("--remote-dir", o.remote_dir, "Where the FTP root is on the drone")
      ->capture_default_str();
  verb->add_option("--boot-script", o.boot_script, "Boot script to hook autostart into")
      ->capture_default_str();
  verb->add_option("--ftp-port", ftp_port, "FTP port")
      ->capture_default_str()
      ->check(CLI::Range(1, 65535));
  verb->add_option("--telnet-port", telnet_port, "Telnet port")
      ->capture_default_str()
      ->check(CLI::Range(1, 65535));
  verb->add_option("--verify-after", o.verify_after_s, "Seconds the program must survive")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 30.0));
  verb->callback([dev] {
    o.ftp_port = static_cast<uint16_t>(ftp_port);
    o.telnet_port = static_cast<uint16_t>(telnet_port);
    run(o, dev->count() > 0);
  });
}

}  // namespace tandem::cli
