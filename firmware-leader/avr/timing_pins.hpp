// Two spare pins that frame the work of the main loop, for a scope on the bench and for
// the cycle counts of bench_firmware under simavr:
//   PB0 high while received bytes are decoded (frame and message decoding),
//   PB1 high during the control step (odometry, mission, setpoint, control, encode).
#pragma once

#include <avr/io.h>

namespace tandem {
namespace leader_avr {
namespace pins {

inline void init() {
  DDRB |= (1 << DDB0) | (1 << DDB1);
  PORTB &= static_cast<uint8_t>(~((1 << PORTB0) | (1 << PORTB1)));
}
inline void decode_begin() {
  PORTB |= (1 << PORTB0);
}
inline void decode_end() {
  PORTB &= static_cast<uint8_t>(~(1 << PORTB0));
}
inline void control_begin() {
  PORTB |= (1 << PORTB1);
}
inline void control_end() {
  PORTB &= static_cast<uint8_t>(~(1 << PORTB1));
}

}  // namespace pins
}  // namespace leader_avr
}  // namespace tandem
