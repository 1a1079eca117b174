#include "tandem/leader_fil/command_mapping.hpp"

namespace tandem::leader_fil {

void apply_command(const msg::Command& c, ProxyLatch& latch, sim::DroneModel& drone) {
  using msg::CommandMode;
  switch (c.mode) {
    case CommandMode::Hover:
      drone.set_pcmd(false, 0, 0, 0, 0);
      break;
    case CommandMode::Move:
      drone.set_pcmd(true, c.roll.to_double(), c.pitch.to_double(), c.gaz.to_double(),
                     c.yaw_rate.to_double());
      break;
    case CommandMode::TakeOff:
      latch.takeoff = true;
      drone.set_pcmd(false, 0, 0, 0, 0);
      break;
    case CommandMode::Land:
      latch.takeoff = false;
      break;
    case CommandMode::Emergency:
      latch.emergency = true;
      break;
    case CommandMode::FlatTrim:
      drone.flat_trim();
      break;
    case CommandMode::ResetEmergency:
      latch.emergency = !latch.emergency;  // a toggle: the rising edge clears it on the ground
      break;
  }
  drone.set_ref(latch.takeoff, latch.emergency);
}

}  // namespace tandem::leader_fil
