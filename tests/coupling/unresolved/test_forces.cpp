// The unresolved route's force models (coupling/unresolved/forces/) against their closed forms:
// Stokes drag and its eps scaling (paper Eqs. 6-8), the Newton regime, Ergun's pressure drop from
// Gidaspow's law, Stokes' rotational drag 8 pi mu a^3 Omega, the lift directions, and the
// self-induced velocity correction's root.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/unresolved/forces/Drag.h"
#include "coupling/unresolved/forces/Lift.h"
#include "coupling/unresolved/forces/SelfInducedVelocity.h"

using namespace ballast::coupling;

namespace {
LocalFluid water(double uz) {
  LocalFluid f;
  f.velocity = Eigen::Vector3d(0, 0, uz);
  f.viscosity_Pa_s = 1e-3;
  f.density_kg_m3 = 1000.0;
  return f;
}
}  // namespace

TEST(Drag, PaperLawStokesAndNewtonLimits) {
  StoneKinematics s;
  s.diameter_m = 1e-4;
  LocalFluid f = water(1e-3);  // Re = 0.1
  EXPECT_NEAR(schillerNaumannBeta(f, s) / (3 * M_PI * 1e-3 * 1e-4), 1.0, 1e-12);
  f.eps = 0.5;  // Eq. 8 puts eps into Re_b: the Stokes drag grows as 1/eps
  EXPECT_NEAR(schillerNaumannBeta(f, s) / (3 * M_PI * 1e-3 * 1e-4 / 0.5), 1.0, 1e-12);
  // Newton regime: Cd = 0.44, F = 0.125 pi d^2 0.44 rho U^2.
  s.diameter_m = 0.05;
  f = water(1.0);  // Re = 5e4
  EXPECT_NEAR(schillerNaumannBeta(f, s) * 1.0, 0.125 * M_PI * 0.05 * 0.05 * 0.44 * 1000.0, 1e-12);
  // Eq. 7 is continuous enough at Re = 1000 (the two branches differ by 4 %).
  EXPECT_NEAR(paperDragCoefficient(1000.0) / 0.44, 1.0, 0.05);
}

// Eq. 7 with Ganser's shape factors (coupling.drag = "ganser"). References:
// - a sphere (psi = 1) is Eq. 7 itself;
// - Stokes regime: the dynamic shape factor 1 / K1 of a cube (psi = 0.806) is 1.08 (Hinds 1999,
//   "Aerosol Technology", Table 3.2);
// - Newton regime, the paper's psi = 0.91 at Re 1e4-5e4 (its 20-50 mm water stones): within 5 % of the
//   independent correlation of Haider & Levenspiel (1989, Powder Technol. 58, 63-70), Cd = 24/Re
//   (1 + A Re^B) + C / (1 + D/Re) with A, B, C, D polynomials in psi (measured: 0.6-3.5 %).
TEST(Drag, GanserShapeFactorsAgainstPublishedReferences) {
  StoneKinematics s;
  s.diameter_m = 0.02;
  const LocalFluid f = water(0.3);
  EXPECT_EQ(ganserBeta(f, s, ganserShapeFactors(1.0)), schillerNaumannBeta(f, s));
  EXPECT_NEAR(1.0 / ganserShapeFactors(0.806).k1, 1.08, 0.01);
  const double psi = 0.91;
  const double A = std::exp(2.3288 - 6.4581 * psi + 2.4486 * psi * psi), B = 0.0964 + 0.5565 * psi;
  const double C = std::exp(4.905 - 13.8944 * psi + 18.4222 * psi * psi - 10.2599 * psi * psi * psi);
  const double D = std::exp(1.4681 + 12.2584 * psi - 20.7322 * psi * psi + 15.8855 * psi * psi * psi);
  for (double re : {1e4, 2e4, 3e4, 5e4}) {
    const double haiderLevenspiel = 24.0 / re * (1.0 + A * std::pow(re, B)) + C / (1.0 + D / re);
    EXPECT_NEAR(shapeDragCoefficient(re, ganserShapeFactors(psi)) / haiderLevenspiel, 1.0, 0.05) << "Re " << re;
  }
  // The drag force follows: beta |u_r| = 0.125 pi d^2 Cd rho u_r^2 at Re = 6000 (0.3 m/s, 20 mm).
  EXPECT_NEAR(ganserBeta(f, s, ganserShapeFactors(psi)) * 0.3,
              0.125 * M_PI * 0.02 * 0.02 * shapeDragCoefficient(6000.0, ganserShapeFactors(psi)) * 1000.0 * 0.09, 1e-12);
}

TEST(Drag, GidaspowGivesErgunPressureDropInAFixedBed) {
  // -eps dp/dz = n F / 1 with n = (1 - eps) / V_b stones per bed volume (model A), U = eps u.
  // Ergun (1952): -dp/dz = 150 mu (1-eps)^2 U / (eps^3 d^2) + 1.75 rho (1-eps) U^2 / (eps^3 d).
  StoneKinematics s;
  s.diameter_m = 0.03;
  for (double eps : {0.38, 0.45, 0.6}) {
    for (double u : {1e-3, 0.05, 0.5}) {
      LocalFluid f = water(u);
      f.eps = eps;
      const double F = gidaspowBeta(f, s) * u, Vb = M_PI / 6 * std::pow(0.03, 3);
      const double dpdz = (1 - eps) / Vb * F / eps, U = eps * u;
      const double ergun = 150e-3 * (1 - eps) * (1 - eps) * U / (std::pow(eps, 3) * 9e-4) +
                           1.75 * 1000 * (1 - eps) * U * U / (std::pow(eps, 3) * 0.03);
      EXPECT_NEAR(dpdz / ergun, 1.0, 1e-12) << eps << " " << u;
    }
  }
  // Dilute side (Wen & Yu): tends to the single-sphere Stokes drag times eps^-2.65 (Re -> 0).
  LocalFluid f = water(1e-9);  // Re ~ 1e-6: the inertial term is 1e-5
  f.eps = 0.95;
  s.diameter_m = 1e-3;
  EXPECT_NEAR(gidaspowBeta(f, s) / (3 * M_PI * 1e-3 * 1e-3 * std::pow(0.95, -2.65)), 1.0, 1e-4);
}

// Non-spherical stones of sphericity psi = 0.91 (Table 1): Ergun with the surface-equivalent size
// psi d in the dense branch (Bird, Stewart & Lightfoot 2002, Eq. 6.4-12); in the dilute branch
// Wen & Yu's Cd scaled as Ganser's (1993): the Stokes limit the sphere's over K1 (Cd = 24 / (Re K1)),
// the Newton regime 0.44 K2. K1 = (1/3 + 2/3 psi^-1/2)^-1, K2 = 10^(1.8148 (-log10 psi)^0.5743), Ganser 1993.
TEST(Drag, GidaspowWithTheShapeFactor) {
  const double psi = 0.91;
  const ShapeFactors k = ganserShapeFactors(psi);
  StoneKinematics s;
  s.diameter_m = 0.03;
  for (double eps : {0.4, 0.7}) {
    LocalFluid f = water(0.2);
    f.eps = eps;
    const double F = gidaspowBeta(f, s, k) * 0.2, Vb = M_PI / 6 * std::pow(0.03, 3), ds = psi * 0.03;
    const double dpdz = (1 - eps) / Vb * F / eps, U = eps * 0.2;
    const double ergun = 150e-3 * (1 - eps) * (1 - eps) * U / (std::pow(eps, 3) * ds * ds) +
                         1.75 * 1000 * (1 - eps) * U * U / (std::pow(eps, 3) * ds);
    EXPECT_NEAR(dpdz / ergun, 1.0, 1e-12) << eps;
  }
  LocalFluid f = water(1e-9);  // Re ~ 1e-6: Stokes
  f.eps = 0.95;
  s.diameter_m = 1e-3;
  EXPECT_NEAR(gidaspowBeta(f, s, k) / (3 * M_PI * 1e-3 * 1e-3 * std::pow(0.95, -2.65) / k.k1), 1.0, 1e-4);
  f = water(2.0);  // Re = 0.95 * 1000 * 0.03 * 2 / 1e-3 = 57 000: Newton, Cd = 0.44 K2
  f.eps = 0.95;
  s.diameter_m = 0.03;
  const double newton = 0.75 * 0.44 * k.k2 * 2.0 * 0.95 * 0.05 * 1000 * std::pow(0.95, -2.65) / 0.03 * (M_PI / 6 * 2.7e-5) / 0.05;
  EXPECT_NEAR(gidaspowBeta(f, s, k) / newton, 1.0, 1e-12);
  EXPECT_NEAR(gidaspowBeta(f, s, k) / gidaspowBeta(f, s), k.k2, 1e-12);  // 0.857 / 0.44 = 1.95
  // Ganser's law at zero slip is its own Stokes limit (it read K1 times the sphere's until 2026-12-25).
  s.diameter_m = 1e-3;
  EXPECT_NEAR(ganserBeta(water(0.0), s, k) / ganserBeta(water(1e-9), s, k), 1.0, 1e-4);
}

TEST(Lift, RotationalDragStokesLimitAndMagnusDirection) {
  StoneKinematics s;
  s.diameter_m = 0.002;
  s.omega = Eigen::Vector3d(0, 0, 1.0);  // slow spin: Re_r = 1e3 * 4e-6 * 1 / 4e-3 = 1e-3
  LocalFluid f = water(0.0);
  const Eigen::Vector3d T = rotationalDragTorque(f, s);
  EXPECT_NEAR(T.z() / (-8 * M_PI * 1e-3 * std::pow(0.001, 3)), 1.0, 1e-12);  // opposes the spin
  // Magnus: a stone spinning about +z in a stream along +x relative to it is pushed along
  // Omega x u_rel; with the fluid at rest, u_rel = -u_b.
  s.velocity = Eigen::Vector3d(-1.0, 0, 0);  // fluid moves +x relative to the stone
  const Eigen::Vector3d F = magnusLift(f, s);
  EXPECT_NEAR(F.y() / (M_PI / 8 * std::pow(0.002, 3) * 1000 * (-1.0) * 1.0), 1.0, 1e-12);
  EXPECT_NEAR(F.x(), 0.0, 1e-18);
}

TEST(Lift, SaffmanMagnitudeInSimpleShear) {
  // Shear flow u_x = G y has vorticity -G z; a stone lagging the flow by U: F = 1.61 d^2
  // sqrt(mu rho G) U, directed across the stream towards the faster fluid (+y).
  const double G = 10.0, U = 0.01, d = 0.001;
  LocalFluid f = water(0.0);
  f.velocity = Eigen::Vector3d(U, 0, 0);
  f.vorticity = Eigen::Vector3d(0, 0, -G);
  StoneKinematics s;
  s.diameter_m = d;
  const Eigen::Vector3d F = saffmanLift(f, s);
  EXPECT_NEAR(F.y() / (1.61 * d * d * std::sqrt(1e-3 * 1000 * G) * U), 1.0, 1e-12);
  EXPECT_GT(F.y(), 0.0);
}

// The undisturbed slip r of the self-induced correction (forces/SelfInducedVelocity.h) solves
// |r| (1 - K(|r|) beta(r)) = |w| along w.
// - Stokes limit (rho = 0, so K = 1 / (5 pi mu l), and beta = 3 pi mu d constant): the closed form
//   |r| = |w| / (1 - 3 d / (5 l)). With l = 1.5 d that is |w| / 0.6; 1e-13 relative is the solver's
//   1e-14 bracket and round-off.
// - Schiller-Naumann at Re 1-1e5 with the advective blend: the residual of the equation must
//   vanish to 1e-12 of |w| (the drag law is smooth, so a 1e-14 bracket gives that).
TEST(SelfInducedVelocity, SolvesItsEquationStokesClosedFormAndSchillerNaumann) {
  const double mu = 0.01, d = 0.03, l = 1.5 * d;
  const Eigen::Vector3d w(0.01, -0.02, 0.05);
  LocalFluid stokes;
  stokes.viscosity_Pa_s = mu, stokes.density_kg_m3 = 0.0;
  const auto constant = [&](const Eigen::Vector3d&) { return 3.0 * M_PI * mu * d; };
  const Eigen::Vector3d r = undisturbedRelativeVelocity(w, stokes, l, constant);
  EXPECT_NEAR((r - w / 0.6).norm() / (w / 0.6).norm(), 0.0, 1e-13);

  StoneKinematics s;
  s.diameter_m = d;
  for (double speed : {3e-4, 3e-2, 1.0, 30.0}) {  // Re = rho |w| d / mu = 1 ... 1e5 (rho 1000)
    LocalFluid f = water(0.0);
    f.viscosity_Pa_s = mu;
    const Eigen::Vector3d ws = speed * w.normalized();
    auto beta = [&](const Eigen::Vector3d& rel) {
      LocalFluid g = f;
      g.velocity = rel;  // the stone at rest: the slip is the fluid's velocity
      return schillerNaumannBeta(g, s);
    };
    const Eigen::Vector3d rs = undisturbedRelativeVelocity(ws, f, l, beta);
    const double R = rs.norm(), K = selfInducedMobility(mu, f.density_kg_m3, l, R);
    EXPECT_NEAR(R * (1.0 - K * beta(rs)) / speed, 1.0, 1e-12) << "|w| = " << speed;
    EXPECT_NEAR(rs.normalized().dot(ws.normalized()), 1.0, 1e-15);
    EXPECT_GT(R, speed);  // the correction always raises the slip
  }
}
