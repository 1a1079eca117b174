#include "tandem/deploy/deploy_plan.hpp"

namespace tandem::deploy {

std::string version_probe_command() {
  return "if [ -e /dev/ttyO3 ]; then echo TANDEM_V2; elif [ -e /dev/ttyPA0 ]; then echo "
         "TANDEM_V1; else echo TANDEM_V0; fi";
}

DroneVersion parse_version_probe(const std::string& out) {
  if (out.find("TANDEM_V2") != std::string::npos) return DroneVersion::V2;
  if (out.find("TANDEM_V1") != std::string::npos) return DroneVersion::V1;
  return DroneVersion::Unknown;
}

std::string serial_device_for(DroneVersion v) {
  switch (v) {
    case DroneVersion::V1:
      return "/dev/ttyPA0";
    case DroneVersion::V2:
      return "/dev/ttyO3";
    default:
      return "";
  }
}

std::string basename_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string upload_name(const std::string& local) {
  return basename_of(local) + ".tandem-upload";
}

std::string remote_path(const DeployOptions& o, const std::string& local) {
  std::string dir = o.remote_dir;
  while (dir.size() > 1 && dir.back() == '/')
    dir.pop_back();
  return dir + "/" + basename_of(local);
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

namespace {
std::string program(const DeployOptions& o) {
  return remote_path(o, o.binaries.at(0));
}
std::string pidfile(const DeployOptions& o) {
  return program(o) + ".pid";
}
std::string logfile(const DeployOptions& o) {
  return program(o) + ".log";
}
}  // namespace

std::string start_command(const DeployOptions& o, const std::string& serial_device) {
  std::string cmd = shell_quote(program(o)) + " --serial " + shell_quote(serial_device);
  if (!o.program_args.empty()) cmd += " " + o.program_args;
  return cmd + " > " + shell_quote(logfile(o)) + " 2>&1 < /dev/null & echo $! > " +
         shell_quote(pidfile(o));
}

std::vector<std::string> start_commands(const DeployOptions& o, const std::string& serial_device,
                                        bool console_port) {
  std::vector<std::string> c;
  // An earlier instance holds the serial port: stop it first.
  c.push_back("[ -f " + shell_quote(pidfile(o)) + " ] && kill $(cat " + shell_quote(pidfile(o)) +
              ") 2>/dev/null; true");
  // Uploads land under a temporary name: a running binary cannot be overwritten ("text
  // file busy"), but it can be replaced by a rename.
  for (const auto& b : o.binaries) {
    c.push_back("mv -f " + shell_quote(remote_path(o, upload_name(b))) + " " +
                shell_quote(remote_path(o, b)));
    c.push_back("chmod 755 " + shell_quote(remote_path(o, b)));
  }
  // The debug port is also the kernel console: keep printk off the MCU's line.
  if (console_port) c.push_back("dmesg -n 1");
  c.push_back(start_command(o, serial_device));
  return c;
}

std::string verify_command(const DeployOptions& o) {
  const int ms = static_cast<int>(o.verify_after_s * 1000);
  const std::string wait = ms >= 1000 && ms % 1000 == 0 ? "sleep " + std::to_string(ms / 1000)
                                                        : "usleep " + std::to_string(ms * 1000);
  return wait + "; kill -0 $(cat " + shell_quote(pidfile(o)) +
         ") 2>/dev/null && echo TANDEM_RUNNING pid $(cat " + shell_quote(pidfile(o)) + ")";
}

std::string log_report_command(const DeployOptions& o) {
  const std::string log = shell_quote(logfile(o));
  // The marks frame the two parts (a prompt may come before the first); the quotes keep
  // them out of an echoed command line.
  return "echo __TANDEM_LOG\"\"_HEAD__; head -n 20 " + log +
         " 2>/dev/null; echo __TANDEM_LOG\"\"_TAIL__; tail -n 5 " + log + " 2>/dev/null";
}

LogReport parse_log_report(const std::string& output) {
  auto after_line_of = [&](const char* mark) {
    const size_t at = output.find(mark);
    const size_t nl = at == std::string::npos ? at : output.find('\n', at);
    return nl == std::string::npos ? nl : nl + 1;
  };
  const size_t head = after_line_of(kLogHeadMark), tail = after_line_of(kLogTailMark);
  LogReport r;
  if (tail != std::string::npos) r.tail = output.substr(tail);
  if (head == std::string::npos) return r;
  const std::string text = output.substr(head, output.find(kLogTailMark, head) - head);
  for (size_t pos = 0; pos < text.size() && r.first_line.empty();) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    const std::string line = text.substr(pos, nl - pos);
    if (line.find_first_not_of(" \t\r") != std::string::npos) r.first_line = line;
    pos = nl + 1;
  }
  return r;
}

std::string autostart_script_name() {
  return "tandem-autostart.sh";
}

std::string autostart_script(const DeployOptions& o, const std::string& serial_device,
                             bool console_port) {
  std::string s =
      "#!/bin/sh\n"
      "# Installed by `tandem deploy --autostart`: starts " +
      basename_of(o.binaries.at(0)) +
      " at boot, next to Parrot's program.elf.\n"
      "# Remove this file (or its line in the boot script) to disable it.\n";
  if (console_port) s += "dmesg -n 1\n";
  s += "sleep 5  # let program.elf bring up navdata and the AT port\n";
  s += start_command(o, serial_device) + "\n";
  return s;
}

std::vector<std::string> autostart_commands(const DeployOptions& o, bool remount_root) {
  const std::string script = remote_path(o, autostart_script_name());
  const std::string boot = shell_quote(o.boot_script);
  const std::string line = "[ -x " + script + " ] && " + script + " &";
  std::vector<std::string> c;
  if (remount_root) c.push_back("mount -o remount,rw / 2>/dev/null; true");
  c.push_back("chmod 755 " + shell_quote(script));
  c.push_back("[ -f " + boot + ".tandem-orig ] || cp " + boot + " " + boot + ".tandem-orig");
  // Insert once, before check_update.sh (it runs program.elf and never returns);
  // append if the boot script has no such line.
  c.push_back("grep -q " + shell_quote(autostart_script_name()) + " " + boot + " || { if grep -q " +
              "check_update.sh " + boot + "; then sed -i '/check_update.sh/i " + line + "' " +
              boot + "; else echo '[ -x " + script + " ] && " + script + " &' >> " + boot +
              "; fi; }");
  c.push_back("grep -c " + shell_quote(autostart_script_name()) + " " + boot);
  c.push_back("sync");
  return c;
}

}  // namespace tandem::deploy
