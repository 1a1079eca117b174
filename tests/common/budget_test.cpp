// NavState at 100 Hz + Command at 50 Hz + telemetry at 10 Hz (and heartbeats, text)
// must fit a 115200-baud 8N1 link with at least 40 % headroom, from the real sizes.
#include <catch2/catch.hpp>

#include "tandem/link.hpp"
#include "tandem/protocol/protocol_doc.hpp"

using namespace tandem;

TEST_CASE("link budget from the real encoded sizes", "[messages][budget]") {
  const auto b = protocol::link_budget();
  // The budget's frame sizes are those a real encoder produces.
  uint8_t buf[frame::kMaxEncoded];
  Sender tx;
  CHECK(b.rows[0].frame_bytes == tx.encode(msg::NavState{}, buf, sizeof buf));
  CHECK(b.rows[2].frame_bytes == tx.encode(msg::Command{}, buf, sizeof buf));
  CHECK(b.rows[3].frame_bytes == tx.encode(msg::TrajectoryStatus{}, buf, sizeof buf));
  INFO("down " << b.down_bytes_per_s << " B/s, up " << b.up_bytes_per_s << " B/s, capacity "
               << b.capacity_bytes_per_s << " B/s");
  // Conservative: both directions' traffic as if it shared one direction.
  CHECK(b.total_utilisation() <= 0.60);
  CHECK(b.worst_direction_utilisation() <= 0.60);
}
