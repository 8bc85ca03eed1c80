// The time-step loop does not allocate once the neighbour lists have their capacity: every
// heap allocation in this test binary is counted, and a stretch of steps without a neighbour
// rebuild must make none.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "dem/system.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Replacing the global allocation functions: GCC's -Wmismatched-new-delete cannot see that
// this operator new hands out malloc'ed memory, so silence it for these definitions.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace gs::dem {
namespace {

TEST(Allocation, NoHeapAllocationInStepsWithoutRebuild) {
  SystemConfig cfg;
  cfg.dt = 2e-5;
  cfg.gravity_y = -10;
  cfg.law.damping_mode = DampingMode::stable;
  Box b;
  b.length = 0.05;
  b.y_lo = -0.01;
  b.y_hi = 0.1;
  System sys(b, cfg);
  const int m = sys.add_material(PairMaterial::paper_substrate());
  sys.set_pair_material(0, 0, m);
  sys.walls().add_line(0, 0, 0, 1, m);
  RigidBody slider;  // a body with a wall and an external-force callback, as the scene uses
  slider.x = 0.025;
  slider.y = 0.05;
  slider.mass = 0.01;
  slider.lock_rotation = true;
  slider.gravity = false;
  slider.external = [](const RigidBody& rb, double) { return Wrench{-(rb.x - 0.025), 0, 0}; };
  const int body = sys.add_body(slider);
  sys.walls().add_segment(-0.005, 0, 0.005, 0, m, body);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 10; ++i)
      sys.add_particle(5e-3 * (i + 0.5), 2.6e-3 + 5.1e-3 * j, 2.5e-3, 2.5e4, 0);
  sys.setup();
  sys.run(20000);  // settle: lists reach their capacity
  long counted_steps = 0;
  for (int s = 0; s < 2000; ++s) {
    const auto builds = sys.neighbor_builds();
    const long before = g_allocations.load();
    sys.step();
    const long after = g_allocations.load();
    if (sys.neighbor_builds() == builds) {
      ++counted_steps;
      ASSERT_EQ(after - before, 0) << "step " << sys.step_count();
    }
  }
  EXPECT_GT(counted_steps, 1000);
}

}  // namespace
}  // namespace gs::dem
