// The WALE closure (lbm/turbulence/Wale.h, WaleClosure.h) against its analytic properties
// (Nicoud & Ducros 1999, Flow Turb. Combust. 62:183-200):
//   - pure shear gives S^d = 0, so nu_t = 0 exactly (Sec. 3);
//   - for an axisymmetric strain g = diag(a, -a/2, -a/2) and for a solid-body rotation the
//     operator has closed forms (derived below, by hand from their Eq. 13);
//   - near a no-slip wall nu_t = O(y^3) (Sec. 3, the property the model is named for);
//   - the gradient of a linear velocity field is exact, by central and by one-sided differences;
//   - Hagen-Poiseuille flow is pure shear: with WALE the pipe keeps the molecular viscosity and
//     the analytic profile (1 % at 20 cells, as test_poiseuille.cpp), where Smagorinsky adds
//     (Cs)^2 |S| and misses it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../pipe_poiseuille.h"
#include "lbm/turbulence/Wale.h"
#include "lbm/turbulence/WaleClosure.h"

using namespace ballast::lbm;

TEST(Wale, PureShearHasNoEddyViscosity) {
  const double g[3][3] = {{0.0, 0.3, -0.1}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};  // u(y, z): rank one
  EXPECT_EQ(waleEddyViscosity(g, 0.5), 0.0);
}

TEST(Wale, AxisymmetricStrainMatchesClosedForm) {
  // g = diag(a, -a/2, -a/2): g^2 = diag(a^2, a^2/4, a^2/4), S^d = diag(a^2/2, -a^2/4, -a^2/4),
  // S^d:S^d = 3 a^4 / 8, S:S = 3 a^2 / 2, so nu_t = Cw^2 a (3/8)^(3/2) / ((3/2)^(5/2) + (3/8)^(5/4)).
  const double a = 0.02, cw = 0.325;
  const double g[3][3] = {{a, 0.0, 0.0}, {0.0, -0.5 * a, 0.0}, {0.0, 0.0, -0.5 * a}};
  const double expected = cw * cw * a * std::pow(0.375, 1.5) / (std::pow(1.5, 2.5) + std::pow(0.375, 1.25));
  EXPECT_NEAR(waleEddyViscosity(g, cw), expected, 1e-14 * expected);
}

TEST(Wale, SolidBodyRotationMatchesClosedForm) {
  // Rotation w about z: S = 0, g^2 = diag(-w^2, -w^2, 0), S^d = diag(-1, -1, 2) w^2 / 3,
  // S^d:S^d = 2 w^4 / 3, so nu_t = Cw^2 (2/3)^(1/4) w.
  const double w = 0.01, cw = 0.5;
  const double g[3][3] = {{0.0, -w, 0.0}, {w, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  const double expected = cw * cw * std::pow(2.0 / 3.0, 0.25) * w;
  EXPECT_NEAR(waleEddyViscosity(g, cw), expected, 1e-14 * expected);
}

TEST(Wale, VanishesAsTheCubeOfTheWallDistance) {
  // Near a wall at y = 0: u = y (1 + x), v = -y^2/2, w = y/2 (divergence free), at x = z = 0:
  // g = [[y, 1, 0], [0, -y, 0], [0, 1/2, 0]]. Doubling y must multiply nu_t by 2^3 as y -> 0.
  auto nuT = [](double y) {
    const double g[3][3] = {{y, 1.0, 0.0}, {0.0, -y, 0.0}, {0.0, 0.5, 0.0}};
    return waleEddyViscosity(g, kWaleConstant);
  };
  for (double y : {1e-3, 1e-4}) {
    const double ratio = nuT(2.0 * y) / nuT(y);
    EXPECT_NEAR(ratio, 8.0, 0.01 * 8.0) << "y = " << y;
  }
}

TEST(WaleClosure, GradientOfALinearFieldIsExactBesideAWall) {
  // u_a = sum_j G[a][j] x_j on a 4^3 block; one cell's +x neighbour is a wall (one-sided there).
  const Block b({4, 4, 4});
  const double G[3][3] = {{0.01, -0.02, 0.005}, {0.03, 0.0, -0.01}, {0.002, 0.004, -0.01}};
  WaleClosure closure(b, kWaleConstant, 0.5);
  CellFlags flags(b, CellType::Fluid);
  for (std::size_t i = 0; i < b.cellCount(); ++i) {
    const auto c = b.coords(i);
    for (int a = 0; a < 3; ++a) closure.velocity(a)[i] = G[a][0] * c[0] + G[a][1] * c[1] + G[a][2] * c[2];
  }
  flags[b.index(2, 1, 1)] = CellType::Wall;
  for (std::size_t cell : {b.index(1, 1, 1), b.index(1, 2, 2), b.index(0, 0, 0)}) {
    double g[3][3];
    closure.gradient(flags, cell, g);
    for (int a = 0; a < 3; ++a)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(g[a][j], G[a][j], 1e-15) << "cell " << cell << " g" << a << j;
  }
}

namespace {
// Hagen-Poiseuille (pipe_poiseuille.h) 20 cells across, Re = umax D / nu = 200, ~4 viscous times.
poiseuille::Result pipeWithLes(LesModel closure) {
  FluidModel m;
  m.collision = CollisionKind::Regularized;
  m.nu = 0.005;
  m.wallScheme = WallScheme::Bouzidi;
  m.les = true, m.lesModel = closure;
  return poiseuille::run(m, 20.0, 0.05, 30000);
}
}  // namespace

TEST(WaleClosure, HagenPoiseuilleKeepsTheMolecularViscosity) {
  const poiseuille::Result wale = pipeWithLes(LesModel::Wale), smagorinsky = pipeWithLes(LesModel::Smagorinsky);
  std::printf("Poiseuille D=20 Re=200: WALE L2 error %.4f %%, max nu_t/nu %.2e; Smagorinsky %.4f %%, %.2e\n",
              100 * wale.l2Error, wale.maxNuRatio, 100 * smagorinsky.l2Error, smagorinsky.maxNuRatio);
  EXPECT_LT(wale.l2Error, 0.01);
  EXPECT_LT(wale.maxNuRatio, 1e-6);  // round-off of a rank-one gradient, not a closure
  // Smagorinsky: nu_t / nu = Cs^2 |S| / nu reaches 0.17^2 * 0.01 / 0.005 = 5.8 % at the wall.
  EXPECT_GT(smagorinsky.maxNuRatio, 0.03);
  EXPECT_GT(smagorinsky.l2Error, 2.0 * wale.l2Error);
}
