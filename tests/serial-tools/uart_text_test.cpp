// uart_text: what `tandem avr-run` prints of a firmware's UART0. Text must come back byte
// for byte (the vector tests compare it with the native output); frames and other binary
// bytes must never reach the terminal raw.
#include <catch2/catch.hpp>

#include "tandem/link.hpp"
#include "tandem/serial/uart_text.hpp"

using namespace tandem;

namespace {
template <typename M>
std::string frame_bytes(Sender& tx, const M& m) {
  uint8_t f[frame::kMaxEncoded];
  const uint8_t n = tx.encode(m, f, sizeof f);
  return std::string(reinterpret_cast<const char*>(f), n);
}
bool printable(const std::string& s) {
  for (unsigned char c : s)
    if (!((c >= 0x20 && c <= 0x7E) || c == '\n' || c == '\t' || c == '\r')) return false;
  return true;
}
}  // namespace

TEST_CASE("uart_text: text only passes through unchanged", "[serial-tools]") {
  const std::string text = "group fixmath\r\n\tok 12\n@@TANDEM-VERDICT PASS\npartial";
  CHECK(serial::uart_text(text) == text);
  CHECK(serial::uart_text("") == "");
}

TEST_CASE("uart_text: frames decoded one per line, other binary as hex", "[serial-tools]") {
  Sender tx;
  msg::Heartbeat hb;
  hb.node = msg::NodeId::Leader;
  hb.protocol_version = msg::kProtocolVersion;
  msg::NavState nav;
  nav.altitude_mm = Millimetres16::from_int(812);
  std::string corrupted = frame_bytes(tx, nav);
  corrupted[4] = static_cast<char>(corrupted[4] ^ 0x10);
  // In order: the frames' sequence numbers are 0 (corrupted, dropped), 1, 2.
  std::string in = "boot";
  in += frame_bytes(tx, hb);
  in += "ready\n" + corrupted + std::string("\x01\x02\xff", 3);
  in += frame_bytes(tx, nav);
  in += "done\n";
  const std::string out = serial::uart_text(in);
  INFO(out);
  CHECK(printable(out));
  CHECK(out.rfind("boot\n[frame seq 1] Heartbeat ", 0) == 0);
  CHECK(out.find("\nready\n[binary, ") != std::string::npos);
  CHECK(out.find("\n[frame seq 2] NavState ") != std::string::npos);
  CHECK(out.find("altitude_mm=812mm") != std::string::npos);
  CHECK(out.find(" 01 02 ff\n") != std::string::npos);
  CHECK(out.size() >= 5);
  CHECK(out.substr(out.size() - 5) == "done\n");

  const std::string hex = serial::uart_text(frame_bytes(tx, hb), serial::FrameView::Hex);
  CHECK(hex.rfind("[frame, ", 0) == 0);
  CHECK(printable(hex));
}
