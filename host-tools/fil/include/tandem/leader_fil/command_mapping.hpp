// How a leader Command reaches the AR.Drone model in the firmware-in-the-loop rig: the
// one small place that stands in for the drone proxy's command translator and Parrot's
// AT interpreter (to be replaced by those when they exist, for the closed-loop
// simulation). The proxy keeps the AT*REF take-off bit between commands (TakeOff sets
// it, Land clears it); Hover and Move only change AT*PCMD.
#pragma once

#include "tandem/messages.hpp"
#include "tandem/sim/drone_model.hpp"

namespace tandem::leader_fil {

struct ProxyLatch {
  bool takeoff = false;    // AT*REF bit 9, as the proxy last sent it
  bool emergency = false;  // AT*REF bit 8
};

void apply_command(const msg::Command& c, ProxyLatch& latch, sim::DroneModel& drone);

}  // namespace tandem::leader_fil
