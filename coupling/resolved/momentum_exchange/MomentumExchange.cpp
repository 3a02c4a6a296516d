#include "coupling/resolved/momentum_exchange/MomentumExchange.h"

#include "lbm/boundary/BounceBack.h"

namespace ballast::coupling {

std::vector<HydroLoad> exchangeMomentum(lbm::Fluid& fluid, const std::vector<LatticeSphere>& spheres,
                                        const std::vector<SphereLink>& links, SphereBoundary scheme) {
  const auto& b = fluid.block();
  const lbm::LatticeInfo L = fluid.lattice();
  const long n = long(links.size());
  std::vector<HydroLoad> perLink(static_cast<std::size_t>(n));
  // Links in parallel: each reads fluid cells and writes one population of its own sphere cell,
  // which no link reads (SphereMapping.cpp).
#pragma omp parallel for schedule(static) if (n >= 4096)
  for (long k = 0; k < n; ++k) {
    const SphereLink& l = links[std::size_t(k)];
    const int q = l.q, o = L.opp[q];
    const Eigen::Vector3d c(L.c[q][0], L.c[q][1], L.c[q][2]);
    const auto g = b.coords(l.cell);
    const Eigen::Vector3d x(g[0] + b.origin[0] + 0.5, g[1] + b.origin[1] + 0.5, g[2] + b.origin[2] + 0.5);
    const LatticeSphere& s = spheres[std::size_t(l.sphere)];
    const Eigen::Vector3d xw = x + l.delta * c;
    const Eigen::Vector3d uw = surfaceVelocity(s, xw);
    const double uwArray[3] = {uw.x(), uw.y(), uw.z()};
    const double moving = lbm::movingWallTerm(L.w[q], L.c[q], uwArray);
    const double fq = fluid.population(q, l.cell);
    const bool interpolated = scheme == SphereBoundary::Bouzidi;
    const std::size_t behind = l.cell - b.offset(L.c[q]);
    const lbm::CellType tb = fluid.flags()[behind];
    const bool behindFlows = interpolated && (tb == lbm::CellType::Fluid || tb == lbm::CellType::Ghost);
    const double bounced = lbm::bouncedPopulation(interpolated, l.delta, fq, fluid.population(o, l.cell),
                                                  behindFlows ? fluid.population(q, behind) : 0.0, behindFlows, moving);
    fluid.setPopulation(o, l.cell + b.offset(L.c[q]), bounced);
    const Eigen::Vector3d dF = fq * (c - uw) - bounced * (-c - uw);
    perLink[std::size_t(k)] = {dF, (xw - s.centre).cross(dF)};
  }
  // The sums in link order, one thread: the same for every thread count.
  std::vector<HydroLoad> load(spheres.size());
  for (long k = 0; k < n; ++k) {
    HydroLoad& h = load[std::size_t(links[std::size_t(k)].sphere)];
    h.force += perLink[std::size_t(k)].force;
    h.torque += perLink[std::size_t(k)].torque;
  }
  return load;
}

}  // namespace ballast::coupling
