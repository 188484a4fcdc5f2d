// The right-hand side allocates nothing (issue: "The right-hand side allocates nothing"): this
// test binary counts every global operator new, and evaluating ReducedDynamics, in rigid and in
// moving intervals of several bodies, must not add one.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "salto/dynamics.hpp"
#include "salto/io/dive_file.hpp"
#include "support/test_dives.hpp"

namespace {
std::atomic<long> allocations{0};
}  // namespace

// Counting replacements of the global allocation functions (this executable only).
void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace salto {
namespace {

// Evaluations per interval: enough to pass every code path many times.
constexpr int kEvaluations = 200;

// Allocations made by kEvaluations right-hand sides (and Omega) in each interval of the dive.
long AllocationsOfRhs(const Dive& dive) {
  ReducedDynamics rhs(dive.body, dive.motion, std::max(1.0, dive.L0_B.norm()));
  std::vector<double> stops = dive.motion.Breakpoints(0, dive.duration);
  stops.push_back(dive.duration);
  long during = 0;
  double a = 0;
  DiveState x{0.1, 0.9, 0.2, 1, 0, 0, 0, 0}, dxdt{};
  for (double b : stops) {
    rhs.SetInterval(a, b);  // may allocate: once per interval, not per evaluation
    const long before = allocations.load();
    for (int k = 0; k <= kEvaluations; ++k) {
      const double t = a + (b - a) * k / kEvaluations;
      rhs(x, dxdt, t);
      x[7] += 1e-3 * rhs.Omega(x, t).x();
    }
    during += allocations.load() - before;
    a = b;
  }
  return during;
}

TEST(Allocation, TheRightHandSideAllocatesNothingForTheExamples) {
  for (const char* name :
       {"default.yaml", "human_pike_two_and_half.yaml", "measured_arm.yaml",
        "two_segments_explicit.yaml", "designed_human_1.5_somersaults_2_twists.yaml"}) {
    const Dive dive = io::LoadDiveFile(std::string(SALTO_SOURCE_DIR) + "/examples/" + name);
    EXPECT_EQ(AllocationsOfRhs(dive), 0) << name;
  }
}

TEST(Allocation, TheRightHandSideAllocatesNothingForRandomTrees) {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 10; ++k) {
    const Dive dive = testing::RandomDive(rng, {.segments = 3 + k, .allow_linear = true});
    EXPECT_EQ(AllocationsOfRhs(dive), 0) << k;
  }
}

TEST(Allocation, TheCounterSeesAllocations) {
  // the check above could not fail if the counter were not wired in
  const long before = allocations.load();
  auto* v = new std::vector<double>(100);
  delete v;
  EXPECT_GE(allocations.load() - before, 2);
}

}  // namespace
}  // namespace salto
