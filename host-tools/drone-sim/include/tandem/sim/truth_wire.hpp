// The emulator's truth side channel (`tandem drone-sim --truth-udp ADDR:PORT`): the
// model's true state in one fixed-size UDP datagram, for a scene renderer in another
// process (`tandem sitl`). Little-endian IEEE doubles; versioned by the magic.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "tandem/sim/drone_model.hpp"

namespace tandem::sim {

struct TruthSample {
  double t_s = 0;  // the emulator's simulated time
  TrueState state;
  uint32_t sequence = 0;  // +1 per datagram: the receiver counts losses
};

constexpr size_t kTruthDatagramBytes = 4 + 4 + 11 * 8 + 1;

// Writes exactly kTruthDatagramBytes into `out`.
void encode_truth(const TruthSample& s, uint8_t* out);
// False for a datagram of another size, magic or flight phase.
bool decode_truth(const uint8_t* data, size_t size, TruthSample* out);

}  // namespace tandem::sim
