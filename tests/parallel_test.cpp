// Parallel batches and scans (include/salto/parallel.hpp, batch.hpp, design/scan.hpp): results
// identical bit for bit for every thread count, errors reported deterministically, progress
// counted exactly.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <random>
#include <set>
#include <stdexcept>
#include <thread>

#include "salto/batch.hpp"
#include "salto/design/scan.hpp"
#include "salto/parallel.hpp"
#include "salto/presets/one_arm_diver.hpp"
#include "support/test_dives.hpp"

namespace salto {
namespace {

// Bitwise equality of two doubles (NaN equal to the same NaN): "identical bit for bit".
bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectSameBits(const SimulationResult& a, const SimulationResult& b) {
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(SameBits(a.L_B[i], b.L_B[i]));
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(SameBits(a.q_WB.coeffs()[i], b.q_WB.coeffs()[i]));
  EXPECT_TRUE(SameBits(a.angles.twist, b.angles.twist));
  EXPECT_TRUE(SameBits(a.dynamic_phase, b.dynamic_phase));
  EXPECT_EQ(a.diagnostics.rhs_evaluations, b.diagnostics.rhs_evaluations);
  ASSERT_EQ(a.samples.t.size(), b.samples.t.size());
  for (size_t k = 0; k < a.samples.t.size(); ++k)
    EXPECT_TRUE(SameBits(a.samples.angles[k].somersault, b.samples.angles[k].somersault));
}

std::vector<Dive> RandomDives(int n) {
  std::mt19937_64 rng(20261212);
  std::vector<Dive> dives;
  for (int k = 0; k < n; ++k) dives.push_back(testing::RandomDive(rng, {.segments = 4}));
  return dives;
}

TEST(ParallelFor, RunsEveryIndexOnceAndCountsProgress) {
  for (int threads : {1, 2, 3, 8}) {
    std::vector<std::atomic<int>> hits(1000);
    std::vector<std::size_t> seen;
    ParallelOptions o{threads, [&](std::size_t done, std::size_t total) {
                        EXPECT_EQ(total, 1000u);
                        seen.push_back(done);  // serialised: no lock needed
                      }};
    ParallelFor(hits.size(), o, [&](std::size_t i) { ++hits[i]; });
    for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
    ASSERT_EQ(seen.size(), 1000u);
    for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], k + 1);
  }
}

TEST(ParallelFor, RethrowsTheSmallestFailingIndexForEveryThreadCount) {
  for (int threads : {1, 2, 4}) {
    try {
      ParallelFor(500, {threads, {}}, [](std::size_t i) {
        if (i % 97 == 13) throw std::runtime_error(std::to_string(i));
      });
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "13") << threads;
    }
  }
}

TEST(ParallelFor, ResolvesThreadCounts) {
  EXPECT_EQ(ResolveThreads(3, 10), 3);
  EXPECT_EQ(ResolveThreads(8, 2), 2);  // never more threads than items
  EXPECT_EQ(ResolveThreads(4, 0), 1);
  EXPECT_GE(ResolveThreads(0, 100), 1);
  EXPECT_LE(ResolveThreads(0, 100),
            static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
}

TEST(SimulateBatch, SameBitsAsOneAtATimeForEveryThreadCount) {
  const std::vector<Dive> dives = RandomDives(12);
  SimulateOptions o;
  o.samples = 7;
  std::vector<SimulationResult> alone;
  for (const Dive& d : dives) alone.push_back(Simulate(d, o));
  for (int threads : {1, 2, 3}) {
    const auto batch = SimulateBatch(dives, o, {threads, {}});
    ASSERT_EQ(batch.size(), dives.size());
    for (size_t k = 0; k < dives.size(); ++k) ExpectSameBits(batch[k], alone[k]);
  }
}

TEST(SimulateBatch, NamesTheFirstFailingDive) {
  std::vector<Dive> dives = RandomDives(6);
  SimulateOptions o;
  o.max_steps = 5;  // every dive fails; the report must name dive 0 for any thread count
  for (int threads : {1, 2, 4}) {
    try {
      SimulateBatch(dives, o, {threads, {}});
      FAIL() << "no exception";
    } catch (const BatchError& e) {
      EXPECT_EQ(e.index(), 0u);
      EXPECT_NE(std::string(e.what()).find("dive 0: more than 5 integration steps"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(Scan, SameCsvForEveryThreadCountAndProgressCountsPoints) {
  const BodyModel body = BodyModel::Build(OneArmDiver());
  design::ScanOptions o;
  o.l_min = 60;
  o.l_max = 120;
  o.l_step = 10;
  o.max_twists = 3;
  std::size_t last = 0, total = 0;
  const design::ScanResult one = design::Scan(body, design::OneArmTechnique(), o, {1, {}});
  const design::ScanResult two =
      design::Scan(body, design::OneArmTechnique(), o, {2, [&](std::size_t d, std::size_t t) {
                                                          last = d;
                                                          total = t;
                                                        }});
  EXPECT_EQ(design::ScanCsv(one), design::ScanCsv(two));
  EXPECT_EQ(one.max_feasible_twists, two.max_feasible_twists);
  ASSERT_EQ(one.limits.size(), two.limits.size());
  for (size_t n = 0; n < one.limits.size(); ++n) {
    EXPECT_TRUE(SameBits(one.limits[n].min_flight_time, two.limits[n].min_flight_time));
    EXPECT_EQ(one.limits[n].reason, two.limits[n].reason);
  }
  EXPECT_EQ(total, one.rows.size() + 4);  // rows plus one limit per n = 0..3
  EXPECT_EQ(last, total);
}

}  // namespace
}  // namespace salto
