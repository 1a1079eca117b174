// What `tandem deploy` does on the drone, as data (pure, unit-tested): the shell
// commands sent over telnet, the autostart script uploaded over FTP, and the parsing of
// the drone's answers. The network side is in ftp_client/telnet_client.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tandem::deploy {

struct DeployOptions {
  std::string drone = "192.168.1.1";  // numeric IPv4 only
  uint16_t ftp_port = 21;
  uint16_t telnet_port = 23;
  std::string remote_dir = "/data/video";  // the drone's FTP root
  std::vector<std::string> binaries;       // local files; the first one is started
  std::string serial_device = "auto";      // auto: /dev/ttyPA0 on a 1.0, /dev/ttyO3 on a 2.0
  std::string program_args;                // extra arguments for the started program
  bool autostart = false;
  std::string boot_script = "/etc/init.d/rcS";
  bool dry_run = false;
  double verify_after_s = 1.0;  // how long the program must survive after the start
};

enum class DroneVersion { Unknown, V1, V2 };

// Prints TANDEM_V1 / TANDEM_V2 / TANDEM_V0 depending on which debug UART exists.
std::string version_probe_command();
DroneVersion parse_version_probe(const std::string& output);
// The debug serial port of each drone: 1.0 /dev/ttyPA0, 2.0 /dev/ttyO3.
std::string serial_device_for(DroneVersion v);

std::string basename_of(const std::string& path);
std::string remote_path(const DeployOptions& o, const std::string& local);
// The name a file is uploaded under before start_commands() renames it into place.
std::string upload_name(const std::string& local);
std::string shell_quote(const std::string& s);

// Command line that starts the program in the background and records its pid.
std::string start_command(const DeployOptions& o, const std::string& serial_device);
// Commands, in order: stop an earlier instance, rename the uploads into place, chmod, (quiet the
// kernel console when the port is the drone's console), start.
std::vector<std::string> start_commands(const DeployOptions& o, const std::string& serial_device,
                                        bool console_port);
// Prints TANDEM_RUNNING when the recorded pid is alive after verify_after_s.
std::string verify_command(const DeployOptions& o);
// The program's log when it did not stay up: its first lines (where a program names a
// bad argument, before its usage text) and its last lines.
std::string log_report_command(const DeployOptions& o);
constexpr const char* kLogHeadMark = "__TANDEM_LOG_HEAD__";
constexpr const char* kLogTailMark = "__TANDEM_LOG_TAIL__";
struct LogReport {
  std::string first_line;  // the first non-empty line: usually the error
  std::string tail;        // the last 5 lines
};
LogReport parse_log_report(const std::string& output);

// The boot-time script (uploaded next to the program) and the commands that hook it
// into the boot script once, before the line that starts Parrot's check_update.sh
// (which never returns), keeping a backup of the original.
std::string autostart_script(const DeployOptions& o, const std::string& serial_device,
                             bool console_port);
std::string autostart_script_name();
std::vector<std::string> autostart_commands(const DeployOptions& o, bool remount_root);

}  // namespace tandem::deploy
