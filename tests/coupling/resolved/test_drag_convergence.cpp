// The stopping rule of the drag calibration runs (coupling/resolved/drag/DragConvergence.h) on
// signals whose mean is known in closed form:
//  - a relaxing steady drag F(t) = A (1 + e^(-t/T)): the steady rule stops where two consecutive
//    window means differ by less than tol, and the mean it gives is that window's exact mean;
//  - a shedding wake F(t) = A + a sin(2 pi t / P): never steady to tol (a / A = 2 %, windows of a
//    non-integer number of periods), but stationary; a batch of b samples averages the sine to
//    within a P / (pi b), so the grand mean is within that of A;
//  - the same wake on a linear drift: neither rule may stop it while the drift between the two
//    halves of the batches exceeds their noise;
//  - white noise of standard deviation s around A (fixed seed): the batch-means standard error
//    estimates s / sqrt(N) (N samples) to within its chi-square spread with 2m - 1 = 7 degrees of
//    freedom (a factor 0.4-1.6 at 98 %), and A lies within 3 standard errors of the mean;
//  - louder noise, whose first 2m batches have a standard error 4 tol: the run goes on until the
//    batches since the transient bring it below tol, about 16 times as many samples.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coupling/resolved/drag/DragConvergence.h"

using namespace ballast::coupling;

TEST(DragConvergence, SteadyRelaxationStopsAtTheFirstWindowPairWithinTolerance) {
  const double A = 2.0, T = 300.0, tol = 2e-3;
  const long w = 400;
  DragConvergence c(w, w, 4, tol);
  auto F = [&](long t) { return A * (1.0 + std::exp(-double(t) / T)); };
  // Window k (k = 0, 1, ...) has mean A (1 + e^(-kw/T) (1 - e^(-w/T)) / (w (1 - e^(-1/T)))).
  auto windowMean = [&](long k) {
    double s = 0.0;
    for (long t = k * w; t < (k + 1) * w; ++t) s += F(t);
    return s / double(w);
  };
  long kStop = 1;
  while (std::abs(windowMean(kStop) - windowMean(kStop - 1)) >= tol * windowMean(kStop)) ++kStop;
  long t = 0;
  while (!c.add(F(t), true)) ++t;
  EXPECT_EQ(c.rule(), DragRule::Steady);
  EXPECT_EQ(t + 1, (kStop + 1) * w);
  EXPECT_NEAR(c.mean(), windowMean(kStop), 1e-12 * A);
  EXPECT_LT(c.uncertainty(), tol);
}

TEST(DragConvergence, TransientSamplesDoNotStopTheRun) {
  DragConvergence c(100, 50, 2, 1e-2);
  for (long t = 0; t < 1000; ++t) ASSERT_FALSE(c.add(1.0, false)) << "stopped during the transient at " << t;
  long t = 0;
  while (!c.add(1.0, true)) ++t;
  EXPECT_LT(t, 200);
  EXPECT_DOUBLE_EQ(c.mean(), 1.0);
}

TEST(DragConvergence, SheddingWakeStopsAsStationaryWithTheMeanOfTheSine) {
  const double A = 1.0, a = 0.02, P = 137.3, tol = 2e-3;
  const long window = 5000, batch = 1000;
  const int m = 4;
  DragConvergence c(window, batch, m, tol);
  long t = 0;
  for (; t < 200000 && !c.add(A + a * std::sin(2.0 * M_PI * double(t) / P), true); ++t) {}
  ASSERT_EQ(c.rule(), DragRule::Stationary);
  // The first 2m batches already meet the rule: the sine's batch means scatter by < a P / (pi b).
  EXPECT_EQ(t + 1, 2 * m * batch);
  EXPECT_NEAR(c.mean(), A, a * P / (M_PI * batch * 2 * m));
  EXPECT_LE(c.uncertainty(), tol);
}

TEST(DragConvergence, DriftingWakeIsNotStopped) {
  const double A = 1.0, a = 0.02, P = 137.3, tol = 2e-3;
  const double slope = 2e-6;  // per sample: 1.6e-2 A over the 2m batches, the window change 1e-2 > tol
  DragConvergence c(5000, 1000, 4, tol);
  for (long t = 0; t < 40000; ++t)
    ASSERT_FALSE(c.add(A + slope * double(t) + a * std::sin(2.0 * M_PI * double(t) / P), true)) << "stopped at " << t;
  EXPECT_EQ(c.rule(), DragRule::None);
  // Not converged: the mean of all 40 000 samples (all after the transient here), A + slope
  // 39 999 / 2 up to the sine's residue a P / (pi N), and no uncertainty claimed.
  EXPECT_NEAR(c.mean(), A + slope * 39999.0 / 2.0, a * P / (M_PI * 40000.0));
  EXPECT_TRUE(std::isnan(c.uncertainty()));
  // Negative control: without the drift the same signal is stationary within these samples.
  DragConvergence flat(5000, 1000, 4, tol);
  bool stopped = false;
  for (long t = 0; t < 40000 && !stopped; ++t) stopped = flat.add(A + a * std::sin(2.0 * M_PI * double(t) / P), true);
  EXPECT_TRUE(stopped);
}

TEST(DragConvergence, WhiteNoiseStandardErrorMatchesSigmaOverRootN) {
  const double A = 3.0, s = 0.05, tol = 2e-3;
  const long batch = 2000;
  const int m = 4;
  DragConvergence c(1000000, batch, m, tol);
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> noise(0.0, s);
  long t = 0;
  for (; t < 1000000 && !c.add(A + noise(rng), true); ++t) {}
  ASSERT_EQ(c.rule(), DragRule::Stationary);
  EXPECT_EQ(t + 1, 2 * m * batch);  // s / sqrt(16000) = 4e-4 of the mean 3: within tol at once
  const double expected = s / std::sqrt(double(2 * m * batch)) / A;
  EXPECT_GT(c.uncertainty(), 0.4 * expected);
  EXPECT_LT(c.uncertainty(), 1.6 * expected);
  EXPECT_NEAR(c.mean(), A, 3.0 * c.uncertainty() * A);
}

TEST(DragConvergence, LoudNoiseRunsUntilTheStandardErrorIsBelowTolerance) {
  const double A = 1.0, tol = 2e-3;
  const long batch = 100;
  const int m = 4;
  const double s = 4.0 * tol * A * std::sqrt(double(2 * m * batch));  // SE of 2m batches: 4 tol
  DragConvergence c(1000000, batch, m, tol);
  std::mt19937_64 rng(777);
  std::normal_distribution<double> noise(0.0, s);
  long t = 0;
  for (; t < 1000000 && !c.add(A + noise(rng), true); ++t) {}
  ASSERT_EQ(c.rule(), DragRule::Stationary);
  const double batches = double(t + 1) / double(batch);
  EXPECT_GT(batches, 4.0 * 2 * m);  // (4 tol / tol)^2 = 16 times 2m expected; the estimate scatters
  EXPECT_LT(batches, 32.0 * 2 * m);
  EXPECT_LE(c.uncertainty(), tol);
  EXPECT_LT(s / std::sqrt(double(t + 1)) / A, 1.6 * tol);  // the true standard error at the stop
  EXPECT_NEAR(c.mean(), A, 3.0 * s / std::sqrt(double(t + 1)));
}
