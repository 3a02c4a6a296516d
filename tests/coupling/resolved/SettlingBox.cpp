#include "SettlingBox.h"

#include <chrono>
#include <cmath>

#include "coupling/resolved/ResolvedCoupling.h"
#include "dem/World.h"
#include "lbm/geometry/Box.h"

namespace ballast::coupling::test {

SettlingBoxResult settleInTenCateBox(const SettlingBoxCase& c) {
  const auto t0 = std::chrono::steady_clock::now();
  const double d = 0.015, rhoS = 1120.0, startGap = 0.120;
  const double dx = d / c.cellsPerDiameter;
  const double dt = c.latticeVelocity * dx / c.fluid.uMax();
  const std::array<int, 3> n{int(std::lround(0.100 / dx)), int(std::lround(0.100 / dx)), int(std::lround(0.160 / dx))};
  lbm::FluidModel m;
  m.collision = c.collision;
  m.precision = c.precision;
  m.nu = c.fluid.mu_Pa_s / c.fluid.rho_kg_m3 * dt / (dx * dx);
  lbm::Box box(n, {false, false, false});  // closed: six no-slip walls at the faces
  auto fluid = lbm::makeFluid(m, box, lbm::Block(n));
  fluid->initialize([](std::array<int, 3>, double& rho, std::array<double, 3>& u) { rho = 1.0; u = {0, 0, 0}; });

  dem::Material stone;
  stone.density_kg_m3 = rhoS;
  dem::Material screen = stone;  // the bottom wall: same elastic constants
  screen.name = "bottom";
  dem::World world(dem::WorldConfig{}, {stone, screen});
  world.setPairProperties(0, 0, dem::table3BallastBallast());
  dem::StoneSpec s;
  s.radius_m = d / 2.0;
  // With a second sphere two diameters above, the pair starts 2 d lower so both fit in the box.
  s.position_m = Eigen::Vector3d(n[0] * dx / 2.0, n[1] * dx / 2.0, startGap - (c.secondSphere ? 2.0 * d : 0.0) + d / 2.0);
  world.addStone(s);
  if (c.secondSphere) {
    s.position_m += Eigen::Vector3d(0.1 * d, 0.0, 2.0 * d);
    world.addStone(s);
  }
  dem::Wall bottom{"bottom", dem::Plane{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()}, 1};
  if (c.untilRest) {
    world.addWall(bottom);
    world.setPairProperties(0, 1, dem::table3BallastWall());
  }

  ResolvedParams p;
  p.dx_m = dx, p.dt_s = dt, p.fluidDensity_kg_m3 = c.fluid.rho_kg_m3, p.boundary = c.boundary;
  p.averageTwoSteps = c.averageTwoSteps;
  if (c.untilRest) p.walls = {bottom};
  ResolvedCoupling coupling(*fluid, world, p);

  SettlingBoxResult r;
  r.reference_m_s = c.fluid.uMax();
  r.tau = 0.5 + 3.0 * m.nu;
  r.dt_s = dt;
  r.cells = n;
  const double eStar = 1.0 / (2.0 * (1.0 - stone.poisson_ratio * stone.poisson_ratio) / stone.youngs_modulus_Pa);
  const double mass = rhoS * M_PI / 6.0 * d * d * d;
  double fastest = 0.0;
  const auto& P = world.particles();
  const long maxSteps = long(std::ceil(c.maxTime_s / dt));
  for (long step = 0; step < maxSteps; ++step) {
    coupling.step();
    const double t = double(step + 1) * dt;
    const double vz = P.velocity[0].z(), gap = P.position[0].z() - d / 2.0;
    r.steps = step + 1;
    if (!std::isfinite(vz)) {
      r.finite = false;
      break;
    }
    r.series.push_back({t, gap, vz});
    if (-vz > r.uMax_m_s) r.uMax_m_s = -vz, r.tAtMax_s = t;
    r.finalSpeed_m_s = 0.0;
    for (std::size_t i = 0; i < P.position.size(); ++i) {
      r.minWallGap_m = std::min(r.minWallGap_m, P.position[i].z() - d / 2.0);
      r.finalSpeed_m_s = std::max(r.finalSpeed_m_s, P.velocity[i].norm());
    }
    fastest = std::max(fastest, r.finalSpeed_m_s);
    if (P.position.size() > 1) r.minPairGap_m = std::min(r.minPairGap_m, (P.position[1] - P.position[0]).norm() - d);
    if (!c.untilRest && gap < d) break;  // the bottom wall starts to brake the sphere (ten Cate Fig. 5)
  }
  // Hertz overlap of an undamped head-on impact at the fastest speed seen (Johnson 1985, Sec. 11.4):
  // delta = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), for the wall (m, R) and for the pair (m/2, R/2).
  const auto impact = [&](double mStar, double rStar) {
    return std::pow(15.0 * mStar * fastest * fastest / (16.0 * eStar * std::sqrt(rStar)), 0.4);
  };
  r.maxOverlapAllowed_m = std::max(impact(mass, d / 2.0), impact(mass / 2.0, d / 4.0));
  r.error = r.uMax_m_s / r.reference_m_s - 1.0;
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ballast::coupling::test
