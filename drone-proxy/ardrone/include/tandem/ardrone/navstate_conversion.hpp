// Navdata (drone units, floats) -> the protocol's fixed-point NavState. The one place
// where drone conventions become protocol conventions: used by the proxy on the drone,
// and by the firmware-in-the-loop harness, which must feed the firmware exactly what
// the proxy would.
#pragma once

#include <cstdint>

#include "tandem/ardrone/navdata_types.hpp"
#include "tandem/messages.hpp"

namespace tandem::ardrone {

// The NavState flags that mirror ardrone_state bits.
msg::NavFlags nav_flags_from_state(uint32_t ardrone_state);

// Builds a NavState from one accepted navdata packet. `drone_time_us` is the drone
// clock already unwrapped by the caller (see navdata time option), or the receiver's
// clock when the packet had no time option (`time_from_receiver`, sets TimeFromProxy).
// Returns false, leaving `out` untouched, if a float field is not finite.
bool to_navstate(uint32_t ardrone_state, uint32_t navdata_sequence, const DemoOption& demo,
                 uint32_t drone_time_us, bool time_from_receiver, msg::NavState* out);

}  // namespace tandem::ardrone
