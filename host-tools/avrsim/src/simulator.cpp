#include "tandem/avrsim/simulator.hpp"

#include <elf.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

extern "C" {
#include <simavr/avr_eeprom.h>
#include <simavr/avr_ioport.h>
#include <simavr/avr_uart.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_elf.h>
#include <simavr/sim_io.h>
#include <simavr/sim_irq.h>
}

namespace tandem::avrsim {

namespace {

// Never sleep on the wall clock: idle time just advances the cycle counter.
void noop_sleep(avr_t*, avr_cycle_count_t) {}

// simavr's global logger prints "Loaded N .text ..." and friends to stdout; keep
// only errors, on stderr, so test output stays clean.
void quiet_logger(avr_t*, const int level, const char* format, va_list args) {
  if (level <= LOG_ERROR) std::vfprintf(stderr, format, args);
}

// The symbols of an ELF32 file's .symtab (simavr keeps only some of them).
std::vector<ElfSymbol> elf32_symbols(const std::string& path) {
  std::vector<ElfSymbol> out;
  std::ifstream in(path, std::ios::binary);
  const std::vector<char> f((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (f.size() < sizeof(Elf32_Ehdr)) return out;
  Elf32_Ehdr eh;
  std::memcpy(&eh, f.data(), sizeof eh);
  if (eh.e_ident[EI_CLASS] != ELFCLASS32 || eh.e_shentsize != sizeof(Elf32_Shdr)) return out;
  auto section = [&](size_t i, Elf32_Shdr* sh) {
    const size_t at = eh.e_shoff + i * sizeof(Elf32_Shdr);
    if (at + sizeof(Elf32_Shdr) > f.size()) return false;
    std::memcpy(sh, f.data() + at, sizeof *sh);
    return true;
  };
  for (size_t i = 0; i < eh.e_shnum; ++i) {
    Elf32_Shdr sym, str;
    if (!section(i, &sym) || sym.sh_type != SHT_SYMTAB || !section(sym.sh_link, &str)) continue;
    for (size_t k = 0; (k + 1) * sizeof(Elf32_Sym) <= sym.sh_size; ++k) {
      Elf32_Sym e;
      const size_t at = sym.sh_offset + k * sizeof(Elf32_Sym);
      if (at + sizeof e > f.size()) break;
      std::memcpy(&e, f.data() + at, sizeof e);
      const size_t n = str.sh_offset + e.st_name;
      if (n >= f.size()) continue;
      ElfSymbol s;
      s.name.assign(f.data() + n, strnlen(f.data() + n, f.size() - n));
      s.value = e.st_value;
      s.size = e.st_size;
      s.function = ELF32_ST_TYPE(e.st_info) == STT_FUNC;
      out.push_back(std::move(s));
    }
  }
  return out;
}

bool elf32_symbol(const std::string& path, const char* name, uint32_t* value) {
  for (const ElfSymbol& s : elf32_symbols(path)) {
    if (s.name == name) {
      *value = s.value;
      return true;
    }
  }
  return false;
}

RunState map_state(int s) {
  switch (s) {
    case cpu_Done:
      return RunState::Done;
    case cpu_Crashed:
      return RunState::Crashed;
    case cpu_Sleeping:
      return RunState::Sleeping;
    default:
      return RunState::Running;
  }
}

}  // namespace

std::vector<ElfSymbol> elf_symbols(const std::string& elf_path) {
  return elf32_symbols(elf_path);
}

Simulator::Simulator(const std::string& elf_path, const SimulatorOptions& options) {
  {
    std::ifstream probe(elf_path, std::ios::binary);
    if (!probe) throw std::runtime_error(elf_path + ": cannot open AVR ELF file");
    char magic[4] = {};
    probe.read(magic, 4);
    if (std::memcmp(magic,
                    "\x7f"
                    "ELF",
                    4) != 0)
      throw std::runtime_error(elf_path + ": not an ELF file");
  }
  avr_global_logger_set(quiet_logger);
  elf_firmware_t fw;
  std::memset(&fw, 0, sizeof fw);
  if (elf_read_firmware(elf_path.c_str(), &fw) != 0) {
    throw std::runtime_error(elf_path + ": simavr cannot read this ELF");
  }
  std::string mcu =
      !options.mcu.empty() ? options.mcu : (fw.mmcu[0] != '\0' ? fw.mmcu : "atmega1284p");
  avr_ = avr_make_mcu_by_name(mcu.c_str());
  if (avr_ == nullptr) {
    std::free(fw.flash);
    std::free(fw.eeprom);
    throw std::runtime_error(elf_path + ": simavr has no core '" + mcu + "'");
  }
  avr_init(avr_);
  avr_->log = LOG_ERROR;
  avr_->sleep = noop_sleep;
  if (options.frequency_hz != 0) {
    fw.frequency = options.frequency_hz;
  } else if (fw.frequency == 0) {
    fw.frequency = 14745600;
  }
  avr_load_firmware(avr_, &fw);
  // The end of static RAM, for stack measurements (data addresses carry 0x800000).
  // __heap_start exists only when malloc is linked; _end (after .noinit) always does.
  uint32_t heap = 0;
  if (elf32_symbol(elf_path, "__heap_start", &heap) || elf32_symbol(elf_path, "_end", &heap))
    heap_start_ = static_cast<uint16_t>(heap & 0xFFFFu);
  std::free(fw.flash);
  std::free(fw.eeprom);

  uint32_t flags = 0;
  avr_ioctl(avr_, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
  flags &= ~AVR_UART_FLAG_STDIO;  // we forward TX bytes ourselves
  avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
  uart_in_ = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT),
                          on_tx_irq, this);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON),
                          on_xon_irq, this);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF),
                          on_xoff_irq, this);
}

Simulator::~Simulator() {
  if (avr_ != nullptr) avr_terminate(avr_);
}

void Simulator::on_uart_tx(std::function<void(uint8_t)> callback) {
  tx_callback_ = std::move(callback);
}

void Simulator::on_tx_irq(avr_irq_t*, uint32_t value, void* param) {
  auto* self = static_cast<Simulator*>(param);
  if (self->tx_callback_) self->tx_callback_(static_cast<uint8_t>(value));
}

void Simulator::on_xon_irq(avr_irq_t*, uint32_t, void* param) {
  auto* self = static_cast<Simulator*>(param);
  self->xon_ = true;
  self->pump_rx();
}

void Simulator::on_xoff_irq(avr_irq_t*, uint32_t, void* param) {
  static_cast<Simulator*>(param)->xon_ = false;
}

void Simulator::pump_rx() {
  // XOFF can arrive synchronously inside avr_raise_irq, so re-check every byte.
  while (xon_ && !rx_queue_.empty()) {
    const uint8_t b = rx_queue_.front();
    rx_queue_.pop_front();
    avr_raise_irq(uart_in_, b);
  }
}

void Simulator::uart_send(const uint8_t* data, size_t size) {
  rx_queue_.insert(rx_queue_.end(), data, data + size);
  pump_rx();
}

RunState Simulator::run_cycles(uint64_t cycles) {
  const avr_cycle_count_t end = avr_->cycle + cycles;
  int st = avr_->state;
  while (avr_->cycle < end) {
    if (on_instruction_) on_instruction_(avr_->pc, avr_->cycle);
    st = avr_run(avr_);
    if (st == cpu_Done || st == cpu_Crashed) break;
  }
  return map_state(st);
}

RunState Simulator::run_until(const std::function<bool()>& done, uint64_t max_cycles) {
  const avr_cycle_count_t end = avr_->cycle + max_cycles;
  int st = avr_->state;
  while (avr_->cycle < end && !done()) {
    if (on_instruction_) on_instruction_(avr_->pc, avr_->cycle);
    st = avr_run(avr_);
    if (st == cpu_Done || st == cpu_Crashed) break;
  }
  return map_state(st);
}

uint64_t Simulator::cycle() const {
  return avr_->cycle;
}
uint32_t Simulator::frequency() const {
  return avr_->frequency;
}
RunState Simulator::state() const {
  return map_state(avr_->state);
}
std::string Simulator::mcu() const {
  return avr_->mmcu;
}

std::vector<uint8_t> Simulator::eeprom() const {
  avr_eeprom_desc_t desc{};
  desc.ee = nullptr;  // ask for a pointer to simavr's own buffer
  avr_ioctl(avr_, AVR_IOCTL_EEPROM_GET, &desc);
  if (desc.ee == nullptr) return {};
  return std::vector<uint8_t>(desc.ee, desc.ee + avr_->e2end + 1);
}

void Simulator::set_eeprom(const std::vector<uint8_t>& bytes) {
  avr_eeprom_desc_t desc{};
  avr_ioctl(avr_, AVR_IOCTL_EEPROM_GET, &desc);
  if (desc.ee == nullptr) throw std::runtime_error("simavr core has no EEPROM");
  const size_t n = std::min<size_t>(bytes.size(), avr_->e2end + 1);
  std::memcpy(desc.ee, bytes.data(), n);
}

const uint8_t* Simulator::sram() const {
  return avr_->data;
}
uint16_t Simulator::ramend() const {
  return avr_->ramend;
}

void Simulator::reset(ResetKind kind) {
  avr_reset(avr_);
  // simavr 1.6 sets no reset flag itself; the firmware reads MCUSR to learn the cause.
  const avr_regbit_t flag = kind == ResetKind::PowerOn    ? avr_->reset_flags.porf
                            : kind == ResetKind::Watchdog ? avr_->reset_flags.wdrf
                            : kind == ResetKind::BrownOut ? avr_->reset_flags.borf
                                                          : avr_->reset_flags.extrf;
  avr_->data[flag.reg] = static_cast<uint8_t>(avr_->data[flag.reg] | (1u << flag.bit));
  xon_ = true;
  rx_queue_.clear();
}

void Simulator::paint_stack(uint8_t pattern) {
  if (heap_start_ == 0) throw std::runtime_error("the ELF has no __heap_start or _end symbol");
  paint_ = pattern;
  // Up to the stack pointer: everything below it is free now.
  const uint16_t sp = static_cast<uint16_t>(avr_->data[0x5D] | (avr_->data[0x5E] << 8));
  for (uint32_t a = heap_start_; a <= sp && a <= avr_->ramend; ++a)
    avr_->data[a] = pattern;
}

uint16_t Simulator::stack_high_water_bytes() const {
  uint32_t a = heap_start_;
  while (a <= avr_->ramend && avr_->data[a] == paint_)
    ++a;
  return static_cast<uint16_t>(avr_->ramend + 1 - a);
}

void Simulator::on_pin_irq(avr_irq_t*, uint32_t value, void* param) {
  auto* w = static_cast<PinWatch*>(param);
  const bool level = value != 0;
  if (level == w->level) return;  // simavr also reports writes that change nothing
  w->level = level;
  w->callback(level, w->sim->cycle());
}

void Simulator::on_pin_change(char port, uint8_t pin,
                              std::function<void(bool, uint64_t)> callback) {
  avr_irq_t* irq = avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(port), pin);
  if (irq == nullptr) throw std::runtime_error(std::string("no I/O port ") + port);
  pin_watches_.push_back(std::make_unique<PinWatch>(PinWatch{this, false, std::move(callback)}));
  avr_irq_register_notify(irq, on_pin_irq, pin_watches_.back().get());
}

VerdictResult run_verdict(const std::string& elf_path, double max_simulated_s,
                          const SimulatorOptions& options) {
  VerdictResult result;
  Simulator sim(elf_path, options);
  static constexpr const char* kMarker = "@@TANDEM-VERDICT ";
  bool have_verdict = false;
  sim.on_uart_tx([&](uint8_t b) {
    result.output.push_back(static_cast<char>(b));
    if (b == '\n') {
      const auto start = result.output.rfind(kMarker, result.output.size() - 1);
      if (start != std::string::npos &&
          result.output.find('\n', start) == result.output.size() - 1) {
        have_verdict = true;
        const std::string verdict = result.output.substr(start + std::strlen(kMarker));
        result.verdict = verdict.rfind("PASS", 0) == 0 ? Verdict::Pass : Verdict::Fail;
      }
    }
  });
  const RunState st = sim.run_until([&] { return have_verdict; },
                                    static_cast<uint64_t>(max_simulated_s * sim.frequency()));
  // Let the firmware finish its last bytes and stop by itself.
  if (have_verdict && st != RunState::Done && st != RunState::Crashed)
    sim.run_cycles(sim.frequency() / 100);
  result.simulated_s = sim.time_s();
  if (sim.state() == RunState::Crashed) {
    result.verdict = Verdict::Crashed;
  } else if (!have_verdict) {
    result.verdict = st == RunState::Done ? Verdict::NoVerdict : Verdict::Timeout;
  }
  return result;
}

}  // namespace tandem::avrsim
