// tandem deploy against loopback stand-ins started here: pyftpdlib as the drone's FTP
// server (root = a temporary /data/video), a telnetd stand-in running /bin/sh, the
// emulator as the drone's program.elf, and a pty as the debug serial port. Nothing is
// ever sent to a non-loopback address (the --dry-run case uses the default address
// but contacts nothing).
#include <pty.h>
#include <sys/stat.h>
#include <termios.h>

#include <poll.h>
#include <algorithm>
#include <catch2/catch.hpp>
#include <csignal>
#include <fstream>
#include <iterator>
#include <sstream>

#include "../support/process.hpp"
#include "tandem/deploy/deploy_plan.hpp"
#include "tandem/link.hpp"

using namespace tandem;
using test::Process;

namespace {
std::string port_of(const Process& p) {
  std::istringstream in(p.wait_for_line("listening", 15));
  std::string w, port;
  in >> w >> port;
  return port;
}
std::string slurp(const std::string& path) {
  return test::read_text(path);
}
size_t count(const std::string& s, const std::string& needle) {
  size_t n = 0;
  for (size_t p = s.find(needle); p != std::string::npos; p = s.find(needle, p + 1))
    ++n;
  return n;
}
void kill_pidfile(const std::string& path) {
  std::ifstream in(path);
  pid_t pid = 0;
  if (in >> pid && pid > 0) ::kill(pid, SIGTERM);
}
}  // namespace

TEST_CASE("deploy plan: version probe, serial device, quoting, autostart hook", "[deploy]") {
  using deploy::DroneVersion;
  CHECK(deploy::parse_version_probe("TANDEM_V1\n") == DroneVersion::V1);
  const auto log = deploy::parse_log_report(
      "# __TANDEM_LOG_HEAD__\n  \ndrone-proxy: unknown argument 'x'\n\nusage: drone-proxy\n"
      "__TANDEM_LOG_TAIL__\n"
      "  --verbose\n");
  CHECK(log.first_line == "drone-proxy: unknown argument 'x'");
  CHECK(log.tail == "  --verbose\n");
  CHECK(deploy::parse_version_probe("# TANDEM_V2\r\n") == DroneVersion::V2);
  CHECK(deploy::parse_version_probe("TANDEM_V0\n") == DroneVersion::Unknown);
  CHECK(deploy::serial_device_for(DroneVersion::V1) == "/dev/ttyPA0");
  CHECK(deploy::serial_device_for(DroneVersion::V2) == "/dev/ttyO3");
  CHECK(deploy::shell_quote("a b'c") == "'a b'\\''c'");
  deploy::DeployOptions o;
  o.binaries = {"build/arm/bin/drone-proxy"};
  CHECK(deploy::remote_path(o, o.binaries[0]) == "/data/video/drone-proxy");
  const auto start = deploy::start_commands(o, "/dev/ttyO3", true);
  CHECK(start.back() ==
        "'/data/video/drone-proxy' --serial '/dev/ttyO3' > '/data/video/drone-proxy.log' 2>&1 "
        "< /dev/null & echo $! > '/data/video/drone-proxy.pid'");
  CHECK(std::find(start.begin(), start.end(), "dmesg -n 1") != start.end());
  const auto hook = deploy::autostart_commands(o, true);
  CHECK(hook.front() == "mount -o remount,rw / 2>/dev/null; true");
  bool sed = false;
  for (const auto& c : hook)
    sed = sed || c.find(
                     "sed -i '/check_update.sh/i [ -x /data/video/tandem-autostart.sh ] && "
                     "/data/video/tandem-autostart.sh &'") != std::string::npos;
  CHECK(sed);
}

TEST_CASE("deploy to loopback stand-ins: upload, start, verify, autostart", "[deploy]") {
  test::TempDir tmp("deploy");
  const std::string dir = tmp.path;
  const std::string root = dir + "/drone", remote = root + "/data/video",
                    boot = root + "/etc/init.d/rcS";
  REQUIRE(::system(("mkdir -p " + remote + " " + root + "/etc/init.d").c_str()) == 0);
  {
    std::ofstream rcs(boot);
    rcs << "#!/bin/sh\n/bin/wifi_setup.sh\n/bin/check_update.sh\n";
  }
  Process ftp({"/usr/bin/python3", TANDEM_TEST_DIR "/ftp_standin.py", remote}, dir + "/ftp.log");
  Process telnet({"/usr/bin/python3", TANDEM_TEST_DIR "/telnet_standin.py"}, dir + "/telnet.log");
  Process sim({TANDEM_CLI_BIN, "drone-sim", "--navdata-port", "0", "--at-port", "0"},
              dir + "/sim.log");
  const std::string ftp_port = port_of(ftp), telnet_port = port_of(telnet);
  REQUIRE(!ftp_port.empty());
  REQUIRE(!telnet_port.empty());
  std::istringstream sim_line(sim.wait_for_line("listening", 10));
  std::string w, nav_port, at_port;
  while (sim_line >> w) {
    if (w == "navdata") sim_line >> nav_port;
    if (w == "at") sim_line >> at_port;
  }
  REQUIRE(!at_port.empty());
  int master = -1, slave = -1;
  char name[128];
  termios t{};
  cfmakeraw(&t);
  REQUIRE(::openpty(&master, &slave, name, &t, nullptr) == 0);
  ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);

  // `tandem deploy` to the stand-ins, with the pty as the serial device.
  const std::vector<std::string> to_standins = {
      TANDEM_CLI_BIN,  "deploy",    "--drone",      "127.0.0.1", "--ftp-port",      ftp_port,
      "--telnet-port", telnet_port, "--remote-dir", remote,      "--serial-device", name};
  std::vector<std::string> deploy_cmd = to_standins;
  for (const std::string& a :
       {std::string("--program-args"),
        "--drone 127.0.0.1 --navdata-port " + nav_port + " --at-port " + at_port,
        std::string("--autostart"), std::string("--boot-script"), boot,
        std::string("--verify-after"), std::string("1"), std::string(TANDEM_PROXY_BIN)})
    deploy_cmd.push_back(a);
  std::string out;
  int rc = test::run_command(deploy_cmd, &out, 60);
  INFO(out << "\nftp:\n" << ftp.log() << "\ntelnet:\n" << telnet.log());
  REQUIRE(rc == 0);
  CHECK(out.find("uploaded " + std::string(TANDEM_PROXY_BIN)) != std::string::npos);
  CHECK(out.find("drone-proxy is running on " + std::string(name)) != std::string::npos);
  CHECK(out.find("autostart installed in " + boot) != std::string::npos);

  // Byte-identical (binary mode) and executable.
  std::ifstream a(TANDEM_PROXY_BIN, std::ios::binary), b(remote + "/drone-proxy", std::ios::binary);
  const std::string local((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
  const std::string uploaded((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
  CHECK(local == uploaded);
  struct stat st {};
  REQUIRE(::stat((remote + "/drone-proxy").c_str(), &st) == 0);
  CHECK((st.st_mode & 0111) == 0111);

  // The deployed proxy really runs: NavState frames on the serial port.
  Receiver rx;
  size_t navs = 0;
  CHECK(test::wait_until(
      [&] {
        uint8_t buf[256];
        ssize_t n;
        while ((n = ::read(master, buf, sizeof buf)) > 0)
          for (ssize_t i = 0; i < n; ++i)
            if (rx.push(buf[i]) && rx.id() == static_cast<uint8_t>(msg::MsgId::NavState)) ++navs;
        return navs >= 3;
      },
      15));

  // Autostart: script uploaded, hooked in once before check_update.sh, backup kept.
  const std::string script = slurp(remote + "/tandem-autostart.sh");
  CHECK(script.find("'" + remote + "/drone-proxy' --serial '" + name + "'") != std::string::npos);
  std::string rcs = slurp(boot);
  CHECK(count(rcs, "tandem-autostart.sh") == 2);  // one line: the test and the call
  CHECK(rcs.find("tandem-autostart.sh") < rcs.find("/bin/check_update.sh"));
  CHECK(slurp(boot + ".tandem-orig") == "#!/bin/sh\n/bin/wifi_setup.sh\n/bin/check_update.sh\n");

  // Deploying again replaces the running instance and does not hook twice.
  std::string pid_before = slurp(remote + "/drone-proxy.pid");
  rc = test::run_command(deploy_cmd, &out, 60);
  CHECK(rc == 0);
  CHECK(slurp(remote + "/drone-proxy.pid") != pid_before);
  // The old instance is gone (or a zombie waiting for whoever adopted it).
  CHECK(test::wait_until(
      [&] {
        const std::string stat = slurp("/proc/" + std::to_string(std::stoi(pid_before)) + "/stat");
        const auto paren = stat.rfind(')');
        return stat.empty() || (paren != std::string::npos && stat.compare(paren + 2, 1, "Z") == 0);
      },
      5));
  rcs = slurp(boot);
  CHECK(count(rcs, "tandem-autostart.sh") == 2);
  kill_pidfile(remote + "/drone-proxy.pid");

  // A program that dies at once is reported with its log.
  const std::string bad = dir + "/broken-proxy";
  {
    std::ofstream s(bad);
    s << "#!/bin/sh\necho 'cannot open /dev/ttyO3' >&2\nexit 3\n";
  }
  std::vector<std::string> bad_cmd = to_standins;
  bad_cmd.push_back(bad);
  rc = test::run_command(bad_cmd, &out, 60);
  CHECK(rc == 1);
  CHECK(out.find("broken-proxy is not running on the drone: cannot open /dev/ttyO3") !=
        std::string::npos);

  // A program that refuses its arguments prints the error first, then its usage text:
  // the error is what is shown, not only the end of the usage.
  std::vector<std::string> bad_args = deploy_cmd;
  for (size_t i = 0; i + 1 < bad_args.size(); ++i)
    if (bad_args[i] == "--program-args") bad_args[i + 1] = "--bogus-option";
  bad_args.erase(std::find(bad_args.begin(), bad_args.end(), "--autostart"));
  rc = test::run_command(bad_args, &out, 60);
  CAPTURE(out);
  CHECK(rc == 1);
  CHECK(out.find("drone-proxy is not running on the drone: drone-proxy: unknown argument "
                 "'--bogus-option'") != std::string::npos);
  CHECK(out.find("the end of its log:") != std::string::npos);

  ::close(master);
  ::close(slave);
}

TEST_CASE("deploy: dry run, bad address, nothing listening", "[deploy]") {
  std::string out;
  // The default address, but a dry run contacts nothing.
  CHECK(test::run_command({TANDEM_CLI_BIN, "deploy", "--dry-run", "--autostart", TANDEM_PROXY_BIN},
                          &out) == 0);
  CHECK(out.find("dry run: nothing is sent to 192.168.1.1") != std::string::npos);
  CHECK(out.find("FTP STOR (binary) ") != std::string::npos);
  CHECK(out.find("/data/video/drone-proxy") != std::string::npos);
  CHECK(out.find("TANDEM_V2") != std::string::npos);
  CHECK(out.find("check_update.sh") != std::string::npos);
  CHECK(test::run_command(
            {TANDEM_CLI_BIN, "deploy", "--drone", "drone.local", "--dry-run", TANDEM_PROXY_BIN},
            &out) == 2);
  CHECK(out.find("not a numeric IPv4 address") != std::string::npos);
  CHECK(test::run_command({TANDEM_CLI_BIN, "deploy", "--drone", "127.0.0.1", "--dry-run",
                           "/nonexistent/drone-proxy"},
                          &out) == 2);
  CHECK(out.find("/nonexistent/drone-proxy: cannot read") != std::string::npos);
  // Port 1 on loopback: nothing listens there (connection refused).
  CHECK(test::run_command({TANDEM_CLI_BIN, "deploy", "--drone", "127.0.0.1", "--telnet-port", "1",
                           "--ftp-port", "1", TANDEM_PROXY_BIN},
                          &out) == 1);
  CHECK(out.find("cannot connect to 127.0.0.1:1") != std::string::npos);
}
