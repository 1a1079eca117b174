// Follower::on_frame (detect, pose, filter, control, supervisor), command() and the CSV
// row never touch the heap after construction: this binary replaces the global operator
// new and counts calls made while frames are processed.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <new>

#include "tandem/follower/follower.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/scenarios.hpp"

namespace {
bool g_counting = false;
long g_allocations = 0;
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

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
    nav.vx_mm_s = MmPerS16::from_int(120);
    f.on_operator(follower::OperatorCommand::Start, 0);
    f.on_navstate(nav, 1000);
    int poses = 0, moves = 0;
    g_allocations = 0;
    g_counting = true;
    uint64_t t = 1000000;
    for (const auto& px : frames) {
      f.on_navstate(nav, t);
      const follower::FrameRecord& rec =
          f.on_frame({px.data(), 640, 480, 640, vision::PixelFormat::bayer_rggb}, t, t + 3000);
      poses += rec.pose_valid;
      moves += f.command(t + 10000)->mode == msg::CommandMode::Move;
      csv.clear();
      follower::append_csv_row(rec, &csv);
      t += 16667;
    }
    g_counting = false;
    CHECK(g_allocations == 0);
    CHECK(poses >= 29);  // and it did see the pattern meanwhile
    CHECK(moves >= 28);
    CHECK(f.state() == follower::FollowerState::Lost);
  }
}
