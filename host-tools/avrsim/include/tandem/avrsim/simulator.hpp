// A reusable simavr harness: loads an AVR ELF, bridges UART0 with XON/XOFF flow
// control and runs in simulated time (a no-op sleep callback, so idle firmware runs
// thousands of times faster than real time). Used by the common-layer vector tests,
// the firmware-in-the-loop tests and `tandem avr-run`.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

struct avr_t;
struct avr_irq_t;

namespace tandem::avrsim {

enum class RunState { Running, Sleeping, Done, Crashed };

// Why a reset happened, as the firmware sees it in MCUSR.
enum class ResetKind { External, PowerOn, Watchdog, BrownOut };

// A symbol of an ELF's .symtab (for cycle profiles: function addresses are byte
// addresses, as avr_t::pc).
struct ElfSymbol {
  std::string name;  // as in the ELF (mangled)
  uint32_t value = 0;
  uint32_t size = 0;
  bool function = false;
};
std::vector<ElfSymbol> elf_symbols(const std::string& elf_path);

struct SimulatorOptions {
  std::string mcu;            // empty: from the ELF's .mmcu section, else atmega1284p
  uint32_t frequency_hz = 0;  // 0: from the ELF's .mmcu section, else 14745600
};

class Simulator {
 public:
  // Throws std::runtime_error naming the file when the ELF cannot be loaded.
  explicit Simulator(const std::string& elf_path, const SimulatorOptions& options = {});
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Called for every byte the firmware transmits on UART0, at the cycle it is sent.
  void on_uart_tx(std::function<void(uint8_t)> callback);
  // Queues bytes for UART0 RX; they are delivered as fast as the firmware's
  // receive FIFO accepts them (simavr applies the configured baud timing).
  void uart_send(const uint8_t* data, size_t size);
  void uart_send(const std::vector<uint8_t>& bytes) { uart_send(bytes.data(), bytes.size()); }
  size_t uart_rx_pending() const { return rx_queue_.size(); }

  // Runs until `cycles` more cycles have elapsed, or the firmware stops or crashes.
  RunState run_cycles(uint64_t cycles);
  RunState run_seconds(double seconds) {
    return run_cycles(static_cast<uint64_t>(seconds * frequency()));
  }
  // Runs until `done()` is true (checked between instructions/timer jumps), the
  // firmware stops, or `max_cycles` elapse.
  RunState run_until(const std::function<bool()>& done, uint64_t max_cycles);

  uint64_t cycle() const;
  uint32_t frequency() const;
  double time_s() const { return static_cast<double>(cycle()) / frequency(); }
  RunState state() const;
  std::string mcu() const;

  // EEPROM contents (persist across reset(), as on the real part).
  std::vector<uint8_t> eeprom() const;
  void set_eeprom(const std::vector<uint8_t>& bytes);
  // SRAM, for stack high-water measurements (addresses are data-space addresses).
  const uint8_t* sram() const;
  uint16_t ramend() const;
  // First free SRAM address after .data, .bss and .noinit (the ELF's __heap_start or _end);
  // static RAM is static_ram_end() - 0x100 on the ATmega644P/1284P.
  uint16_t static_ram_end() const { return heap_start_; }
  // Stack painting: fills the free SRAM (static_ram_end() .. RAMEND) with `pattern`; the
  // high-water mark is then the deepest byte the stack has overwritten since.
  void paint_stack(uint8_t pattern = 0xA5);
  uint16_t stack_high_water_bytes() const;

  // Called with the new level and the cycle whenever an I/O pin changes (e.g. 'B', 0).
  void on_pin_change(char port, uint8_t pin, std::function<void(bool, uint64_t)> callback);

  // Reset with the given cause flagged in MCUSR (external pin, power-on, watchdog,
  // brown-out). EEPROM is kept and RAM is not cleared (as on hardware); the cycle count
  // keeps running. reset() is an external reset.
  void reset(ResetKind kind = ResetKind::External);

  // Called before every instruction run_cycles()/run_until() executes, with its byte
  // address and the cycle count (for profiles; slows the simulation down). Empty: off.
  void on_instruction(std::function<void(uint32_t, uint64_t)> callback) {
    on_instruction_ = std::move(callback);
  }

  avr_t* raw() { return avr_; }

 private:
  static void on_tx_irq(avr_irq_t* irq, uint32_t value, void* param);
  static void on_xon_irq(avr_irq_t* irq, uint32_t value, void* param);
  static void on_xoff_irq(avr_irq_t* irq, uint32_t value, void* param);
  void pump_rx();

  struct PinWatch {
    Simulator* sim;
    bool level;
    std::function<void(bool, uint64_t)> callback;
  };
  static void on_pin_irq(avr_irq_t* irq, uint32_t value, void* param);

  avr_t* avr_ = nullptr;
  std::function<void(uint32_t, uint64_t)> on_instruction_;
  avr_irq_t* uart_in_ = nullptr;
  uint16_t heap_start_ = 0;
  uint8_t paint_ = 0xA5;
  std::vector<std::unique_ptr<PinWatch>> pin_watches_;
  bool xon_ = true;
  std::deque<uint8_t> rx_queue_;
  std::function<void(uint8_t)> tx_callback_;
};

// Verdict protocol for test firmware: the firmware prints a line
//   "@@TANDEM-VERDICT PASS" or "@@TANDEM-VERDICT FAIL <details>"
// and then stops (cli + sleep). run_verdict() reports which of these happened.
enum class Verdict { Pass, Fail, Crashed, Timeout, NoVerdict };
struct VerdictResult {
  Verdict verdict = Verdict::NoVerdict;
  std::string output;  // everything the firmware printed on UART0
  double simulated_s = 0;
};
VerdictResult run_verdict(const std::string& elf_path, double max_simulated_s,
                          const SimulatorOptions& options = {});

}  // namespace tandem::avrsim
