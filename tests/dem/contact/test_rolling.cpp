// A sphere launched sliding on a plane: transition to rolling at 5/7 v0, then rolling resistance.
#include "../Scenarios.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace ballast::dem::test {
namespace {

constexpr double kRadius = 0.015;
constexpr double kG = 9.81;
constexpr double kDt = 2e-5;

// Stone resting on the floor at its Hertz equilibrium overlap, given v0 along x and spin w0 about y.
World rollingStone(RollingModel model, double muR, double v0, double w0) {
  Scenario s;
  s.config.rolling.model = model;
  s.stoneWall = {0.55, 0.5, muR};
  World w = makeWorld(s);
  w.addWall(floorWall());
  const double m = sphereMass(kRadius, w.material(kBallast).density_kg_m3);
  const double eStar = 1.0 / (2.0 * (1.0 - 0.25 * 0.25) / w.material(kBallast).youngs_modulus_Pa);
  const double delta = std::pow(m * kG / (4.0 / 3.0 * eStar * std::sqrt(kRadius)), 2.0 / 3.0);
  w.addStone({kRadius, {0, 0, kRadius - delta}, {v0, 0, 0}, {0, w0, 0}, kBallast});
  return w;
}

double runUntil(World& w, double t) {
  while (w.time_s() < t) w.step(kDt);
  return w.particles().velocity[0].x();
}

double stepOnce(World& w) {
  w.step(kDt);
  return w.particles().velocity[0].x();
}

// Reference: rigid-body mechanics of a solid sphere (I = 2/5 m R^2) with Coulomb friction:
// v_final = v0 (1 - 1 / (1 + m R^2 / I)) = 5/7 v0, reached at t = 2 v0 / (7 mu g) = 0.058 s.
// Tolerance 1 % (brief); the lever arm R - delta differs from R by 0.01 %.
TEST(SlidingToRolling, EndsAtFiveSeventhsOfInitialSpeed) {
  World w = rollingStone(RollingModel::ConstantTorque, 0.0, 1.0, 0.0);
  runUntil(w, 0.15);
  double sum = 0.0;
  int samples = 0;
  while (w.time_s() < 0.25) {
    sum += stepOnce(w);
    ++samples;
  }
  const double ratio = sum / samples / 1.0;
  std::printf("[figure] sliding->rolling v_final/v0 = %.5f (5/7 = %.5f)\n", ratio, 5.0 / 7.0);
  EXPECT_NEAR(ratio / (5.0 / 7.0), 1.0, 0.01);
  const double w0 = w.particles().angularVelocity[0].y();
  EXPECT_NEAR(w0 * kRadius / (sum / samples), 1.0, 0.01);  // rolls without slipping
}

class RollingResistance : public ::testing::TestWithParam<RollingModel> {};

// Reference: M_r = mu_r R F_n on a rolling solid sphere, a = M_r / (R (m + I/R^2)) = 5/7 mu_r g
// (EDEM manual CDT; the same torque for EPSD once fully mobilised). Fitted slope of v(t) over
// 0.1-0.4 s (pure rolling). Tolerance 2 % (brief).
TEST_P(RollingResistance, DeceleratesAtFiveSeventhsMuRG) {
  constexpr double muR = 0.15;
  World w = rollingStone(GetParam(), muR, 1.0, 0.0);
  runUntil(w, 0.1);
  double st = 0, sv = 0, stt = 0, stv = 0;
  int n = 0;
  while (w.time_s() < 0.4) {
    const double v = stepOnce(w), t = w.time_s();
    st += t; sv += v; stt += t * t; stv += t * v; ++n;
  }
  const double slope = (n * stv - st * sv) / (n * stt - st * st);
  const double expected = 5.0 / 7.0 * muR * kG;
  std::printf("[figure] rolling %s deceleration = %.5f m/s2, (5/7) mu_r g = %.5f\n",
              GetParam() == RollingModel::Epsd ? "EPSD" : "CDT", -slope, expected);
  EXPECT_NEAR(-slope / expected, 1.0, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Models, RollingResistance,
                         ::testing::Values(RollingModel::ConstantTorque, RollingModel::Epsd));

// Counts sign changes with hysteresis: a change counts only from above +eps to below -eps or back.
struct SignChanges {
  double eps;
  int count = 0;
  int sign = 0;
  void add(double x) {
    const int s = x > eps ? 1 : (x < -eps ? -1 : 0);
    if (s != 0 && sign != 0 && s != sign) ++count;
    if (s != 0) sign = s;
  }
};

struct RestBehaviour {
  int omegaChanges;   // omega_y, eps 1e-6 rad/s
  int torqueChanges;  // contact torque T_y, eps 1e-7 N m (1e-4 of mu_r R F_n)
  double finalOmega;  // |omega| at t = 1 s
};

// A stone rolling at 0.2 m/s on the floor (mu_r = 0.15) stops after ~0.19 s; sampled every step
// over 0.4-1.0 s (30000 steps).
RestBehaviour restBehaviour(RollingModel model) {
  World w = rollingStone(model, 0.15, 0.2, 0.2 / kRadius);
  runUntil(w, 0.4);
  SignChanges omega{1e-6}, torque{1e-7};
  while (w.time_s() < 1.0) {
    w.step(kDt);
    omega.add(w.particles().angularVelocity[0].y());
    torque.add(w.particles().torque[0].y());
  }
  return {omega.count, torque.count, w.particles().angularVelocity[0].norm()};
}

// Reference: Ai et al., Powder Technol. 206 (2011) 269, Sec. 3: the EPSD model comes to rest
// (its spring-dashpot transient decays, eta_r = 0.3), whereas the constant torque flips sign every
// step at rest (here it also leaves the stone creeping). Bounds: EPSD <= 10 sign changes of omega
// and of the torque and |omega| < 1e-6 rad/s at the end; CDT > 1000 torque flips.
TEST(RollingAtRest, EpsdDoesNotOscillateButConstantTorqueDoes) {
  const RestBehaviour epsd = restBehaviour(RollingModel::Epsd);
  const RestBehaviour cdt = restBehaviour(RollingModel::ConstantTorque);
  std::printf("[figure] at rest over 0.6 s: EPSD omega/torque sign changes %d/%d, |omega| %.2e; "
              "CDT %d/%d, |omega| %.2e rad/s\n", epsd.omegaChanges, epsd.torqueChanges,
              epsd.finalOmega, cdt.omegaChanges, cdt.torqueChanges, cdt.finalOmega);
  EXPECT_LE(epsd.omegaChanges, 10);
  EXPECT_LE(epsd.torqueChanges, 10);
  EXPECT_LT(epsd.finalOmega, 1e-6);
  EXPECT_GT(cdt.torqueChanges, 1000);
}

}  // namespace
}  // namespace ballast::dem::test
