// Follower::on_frame (detect, pose, filter, control, supervisor), command() and the CSV
// row never touch the heap after construction: this binary replaces the global operator
// new and counts calls made while frames are processed.
#include <catch2/catch.hpp>

#include "tandem/follower/follower.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/scenarios.hpp"
#include "tandem/test/alloc_counter.hpp"

using tandem::test::g_allocations;

using namespace tandem;

TEST_CASE("follower: no heap allocation per frame, following or lost, paper or improved",
          "[follower][alloc]") {
  render::Renderer r;
  std::vector<std::vector<uint8_t>> frames;
  const render::HoverSequence seq(21, render::HoverOptions{});
  for (int k = 0; k < 30; ++k)
    frames.push_back(r.render(seq.frame(k), nullptr));
  render::HoverOptions gone;
  gone.pattern = false;
  for (uint64_t s = 1; s <= 10; ++s)
    frames.push_back(r.render(render::hover_scene(s, gone), nullptr));
  for (auto variant : {follower::ControllerVariant::Paper, follower::ControllerVariant::Improved}) {
    follower::FollowerConfig cfg;
    cfg.controller.variant = variant;
    cfg.filter.kind = variant == follower::ControllerVariant::Paper
                          ? follower::FilterKind::LowPass
                          : follower::FilterKind::AlphaBeta;
    follower::Follower f(cfg);
    std::string csv;
    csv.reserve(4096);
    msg::NavState nav;
    nav.flags.set(msg::NavFlags::kFlying, true);
    nav.ctrl_state = msg::CtrlState::Hovering;  // the take-off is over
    nav.vx_mm_s = MmPerS16::from_int(120);
    f.on_operator(follower::OperatorCommand::Start, 0);
    f.on_navstate(nav, 1000);
    int poses = 0, moves = 0;
    g_allocations = 0;
    tandem::test::g_count_allocations = true;
    uint64_t t = 1000000;
    for (const auto& px : frames) {
      f.on_navstate(nav, t);
      const follower::FrameRecord& rec =
          f.on_frame({px.data(), 640, 480, 640, vision::PixelFormat::BayerRggb}, t, t + 3000);
      poses += rec.pose_valid;
      moves += f.command(t + 10000)->mode == msg::CommandMode::Move;
      csv.clear();
      follower::append_csv_row(rec, &csv);
      t += 16667;
    }
    tandem::test::g_count_allocations = false;
    CHECK(g_allocations == 0);
    CHECK(poses >= 29);  // and it did see the pattern meanwhile
    CHECK(moves >= 28);
    CHECK(f.state() == follower::FollowerState::Lost);
  }
}
