// Same results with 2 OpenMP threads twice, and with 1 thread (pair forces are stored per pair and
// summed serially in slot order; no floating-point atomics).
#include "Scenarios.h"

#include <gtest/gtest.h>
#include <omp.h>

namespace ballast::dem::test {
namespace {

Particles runWithThreads(int threads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  World w = agitatedPipe(1500, 0.02);  // > kMinParallelLoop stones and pairs: loops run parallel
  for (int n = 0; n < 300; ++n) w.step(7e-5);
  omp_set_num_threads(before);
  return w.particles();
}

// Reference: exact equality.
TEST(Determinism, BitForBitWithTwoThreadsTwiceAndOneThread) {
  const Particles a = runWithThreads(2), b = runWithThreads(2), c = runWithThreads(1);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.angularVelocity, b.angularVelocity);
  EXPECT_EQ(a.position, c.position);
  EXPECT_EQ(a.angularVelocity, c.angularVelocity);
}

}  // namespace
}  // namespace ballast::dem::test
