#include "SettlingBox.h"

#include <chrono>
#include <cmath>

#include "coupling/resolved/ResolvedCoupling.h"
#include "dem/World.h"
#include "lbm/geometry/Box.h"

namespace ballast::coupling::test {

SettlingBoxResult settleInTenCateBox(const SettlingBoxCase& c) {
  const auto t0 = std::chrono::steady_clock::now();
  const double d = 0.015, rhoS = 1120.0, g = 9.81, startGap = 0.120;
  const double dx = d / c.cellsPerDiameter;
  const double dt = c.latticeVelocity * dx / c.fluid.uMax();
  const std::array<int, 3> n{int(std::lround(0.100 / dx)), int(std::lround(0.100 / dx)), int(std::lround(0.160 / dx))};
  lbm::FluidModel m;
  m.collision = lbm::CollisionKind::TRT;
  m.nu = c.fluid.mu_Pa_s / c.fluid.rho_kg_m3 * dt / (dx * dx);
  lbm::Box box(n, {false, false, false});  // closed: six no-slip walls at the faces
  auto fluid = lbm::makeFluid(m, box, lbm::Block(n));
  fluid->initialize([](std::array<int, 3>, double& rho, std::array<double, 3>& u) { rho = 1.0; u = {0, 0, 0}; });

  dem::Material stone;
  stone.density_kg_m3 = rhoS;
  dem::World world(dem::WorldConfig{}, {stone});
  world.setPairProperties(0, 0, dem::table3BallastBallast());
  dem::StoneSpec s;
  s.radius_m = d / 2.0;
  s.position_m = Eigen::Vector3d(n[0] * dx / 2.0, n[1] * dx / 2.0, startGap + d / 2.0);
  world.addStone(s);

  ResolvedParams p;
  p.dx_m = dx, p.dt_s = dt, p.fluidDensity_kg_m3 = c.fluid.rho_kg_m3, p.boundary = c.boundary;
  p.averageTwoSteps = c.averageTwoSteps;
  ResolvedCoupling coupling(*fluid, world, p);

  SettlingBoxResult r;
  r.reference_m_s = c.fluid.uMax();
  r.tau = 0.5 + 3.0 * m.nu;
  r.dt_s = dt;
  r.cells = n;
  const long maxSteps = long(std::ceil(c.maxTime_s / dt));
  for (long step = 0; step < maxSteps; ++step) {
    coupling.step();
    const double t = double(step + 1) * dt;
    const double vz = world.particles().velocity[0].z(), gap = world.particles().position[0].z() - d / 2.0;
    r.steps = step + 1;
    if (!std::isfinite(vz)) {
      r.finite = false;
      break;
    }
    r.series.push_back({t, gap, vz});
    if (-vz > r.uMax_m_s) r.uMax_m_s = -vz, r.tAtMax_s = t;
    if (gap < d) break;  // the bottom wall starts to brake the sphere (ten Cate Fig. 5)
  }
  r.error = r.uMax_m_s / r.reference_m_s - 1.0;
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ballast::coupling::test
