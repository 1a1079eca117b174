// tandem param: the leader's parameters. `doc` prints (or writes into docs/firmware.md)
// the generated table; list/get/set/save/reset talk to the firmware over a serial port
// (the AVR's UART0 on a USB-serial adapter, 115200 8N1).
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "doc_subcommand.hpp"
#include "serial_options.hpp"
#include "tandem/leader/param_info.hpp"
#include "tandem/leader_tools/param_client.hpp"
#include "tandem/leader_tools/param_doc.hpp"
#include "verbs.hpp"

namespace tandem::cli {

namespace {

struct LinkOptions {
  PortOptions port{"/dev/ttyUSB0", 115200};
  int timeout_ms = 300;
};

void add_link_options(CLI::App* cmd, LinkOptions& o) {
  add_port_options(cmd, o.port, "the port wired to the leader's UART0");
  cmd->add_option("--timeout-ms", o.timeout_ms, "Wait this long per attempt (3 attempts)")
      ->capture_default_str();
}

struct Session {
  std::unique_ptr<leader_tools::SerialLink> link;
  std::unique_ptr<leader_tools::ParamClient> client;
  explicit Session(const LinkOptions& o) {
    try {
      link = std::make_unique<leader_tools::SerialLink>(o.port.device, o.port.baud);
    } catch (const posix::SerialError& e) {
      throw Failure(e.what(), Exit::Failed);
    }
    client = std::make_unique<leader_tools::ParamClient>(*link, o.timeout_ms);
  }
};

const char* status_text(msg::ParamStatus s) {
  switch (s) {
    case msg::ParamStatus::Ok:
      return "ok";
    case msg::ParamStatus::UnknownIndex:
      return "unknown parameter";
    case msg::ParamStatus::OutOfRange:
      return "out of range";
    case msg::ParamStatus::ReadOnly:
      return "read-only now";
    case msg::ParamStatus::StorageError:
      return "storage error";
  }
  return "?";
}

uint8_t index_of(const std::string& name) {
  const int i = leader_tools::resolve_param(name);
  if (i < 0)
    throw Failure("no parameter '" + name + "' (tandem param list, or docs/firmware.md)",
                  Exit::Usage);
  return static_cast<uint8_t>(i);
}

void check_table(const msg::ParamValue& v) {
  if (leader_tools::same_table(v)) return;
  std::ostringstream m;
  m << "the firmware's parameter table (" << static_cast<int>(v.count) << " parameters, CRC 0x"
    << std::hex << v.table_crc << ") is not this tool's (" << std::dec
    << static_cast<int>(leader::kParamCount) << ", 0x" << std::hex << leader::kParamTableCrc
    << "): build tandem and the firmware from the same source";
  throw Failure(m.str(), Exit::Incompatible);
}

void print(const msg::ParamValue& v) {
  const leader::ParamInfo& p = leader::param_info(v.index);
  std::cout << std::left << std::setw(3) << static_cast<int>(v.index) << std::setw(24) << p.name
            << std::right << std::setw(7) << v.value << "  " << std::left << std::setw(16) << p.unit
            << std::right << "default " << p.default_value << ", " << p.min << ".." << p.max
            << "\n";
}

}  // namespace

void add_param(CLI::App& app, Context& ctx) {
  auto* verb =
      app.add_subcommand("param", "The leader's parameters: table, and get/set over a serial port");
  verb->require_subcommand(1);

  add_doc_subcommand(verb, ctx, "Print the generated parameter table of docs/firmware.md",
                     leader_tools::render_param_table, leader_tools::replace_param_section);

  static LinkOptions link;

  auto* list = verb->add_subcommand("list", "Read every parameter from the leader");
  add_link_options(list, link);
  list->callback([] {
    Session s(link);
    for (uint8_t i = 0; i < leader::kParamCount; ++i) {
      const msg::ParamValue v = s.client->get(i);
      check_table(v);
      print(v);
    }
  });

  auto* get = verb->add_subcommand("get", "Read parameters (by name or index)");
  static std::vector<std::string> get_names;
  get->add_option("name", get_names, "Parameter names or indices")->required();
  add_link_options(get, link);
  get->callback([] {
    Session s(link);
    for (const std::string& n : get_names) {
      const msg::ParamValue v = s.client->get(index_of(n));
      check_table(v);
      print(v);
    }
  });

  auto* set = verb->add_subcommand("set", "Write a parameter (range-checked by the firmware)");
  static std::string set_name;
  static int32_t set_value = 0;
  static bool set_save = false;
  set->add_option("name", set_name, "Parameter name or index")->required();
  set->add_option("value", set_value, "New value, in the parameter's unit")->required();
  set->add_flag("--save", set_save, "Then store the parameters in EEPROM (on the ground only)");
  add_link_options(set, link);
  set->callback([] {
    Session s(link);
    const uint8_t i = index_of(set_name);
    const msg::ParamValue v = s.client->set(i, set_value);
    check_table(v);
    print(v);
    if (v.status != msg::ParamStatus::Ok)
      throw Failure(std::string("refused: ") + status_text(v.status), Exit::Failed);
    if (set_save && s.client->control(msg::MissionAction::SaveParams) != msg::AckStatus::Ok)
      throw Failure("saving refused (only on the ground)", Exit::Failed);
  });

  auto* save =
      verb->add_subcommand("save", "Store the current parameters in EEPROM (on the ground only)");
  add_link_options(save, link);
  save->callback([] {
    Session s(link);
    if (s.client->control(msg::MissionAction::SaveParams) != msg::AckStatus::Ok)
      throw Failure("saving refused (only on the ground)", Exit::Failed);
  });

  auto* reset = verb->add_subcommand(
      "reset", "Restore the compiled defaults, in RAM and EEPROM (on the ground)");
  add_link_options(reset, link);
  reset->callback([] {
    Session s(link);
    if (s.client->control(msg::MissionAction::ResetParams) != msg::AckStatus::Ok)
      throw Failure("reset refused (only on the ground)", Exit::Failed);
  });
}

}  // namespace tandem::cli
