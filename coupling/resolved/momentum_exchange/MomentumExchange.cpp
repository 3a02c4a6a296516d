#include "coupling/resolved/momentum_exchange/MomentumExchange.h"

#include <cmath>
#include <stdexcept>

#include "coupling/parallel/PlaneOrderedSums.h"

namespace ballast::coupling {

namespace {
// The wall point x_w = x + delta c_q of a link, global cell coordinates.
Eigen::Vector3d wallPoint(const lbm::Block& b, const lbm::LatticeInfo& L, const lbm::WallLink& l) {
  const Eigen::Vector3d c(L.c[l.q][0], L.c[l.q][1], L.c[l.q][2]);
  return cellCentre(b, l.cell) + l.delta * c;
}
}  // namespace

const std::vector<HydroLoad>& MomentumExchange::apply(lbm::Fluid& fluid, const std::vector<LatticeSphere>& spheres,
                                                      const SphereMapping& mapping, SphereBoundary scheme) {
  const auto& b = fluid.block();
  const lbm::LatticeInfo L = fluid.lattice();
  const auto& links = mapping.links();
  const auto& sphereOf = mapping.linkSphere();
  const long n = long(links.size());
  wallVelocity_.resize(std::size_t(n));
  momentum_.resize(std::size_t(n));
  wallPoint_.resize(std::size_t(n));
#pragma omp parallel for schedule(static) if (n >= 4096)
  for (long k = 0; k < n; ++k) {
    wallPoint_[std::size_t(k)] = wallPoint(b, L, links[std::size_t(k)]);
    const Eigen::Vector3d uw = surfaceVelocity(spheres[std::size_t(sphereOf[std::size_t(k)])], wallPoint_[std::size_t(k)]);
    wallVelocity_[std::size_t(k)] = {uw.x(), uw.y(), uw.z()};
  }
  fluid.bounceBackMovingLinks(links, scheme == SphereBoundary::Bouzidi ? lbm::WallScheme::Bouzidi : lbm::WallScheme::Staircase,
                              wallVelocity_.data(), momentum_.data());
  // The sums in link order, one thread, per sphere and plane of the links' fluid cells, then the
  // planes in order (coupling/parallel/PlaneOrderedSums.h): the same for every thread count and,
  // where the pipe axis is cut into blocks, on every block to the last bit.
  offset_.assign(spheres.size() + 1, 0);
  firstPlane_.resize(spheres.size());
  for (std::size_t s = 0; s < spheres.size(); ++s) {  // the planes of fluid cells next to the sphere
    const double z = spheres[s].centre.z(), r = spheres[s].radius;
    firstPlane_[s] = int(std::floor(z - r)) - 1;
    offset_[s + 1] = offset_[s] + std::size_t(int(std::ceil(z + r)) + 1 - firstPlane_[s]) * 6;  // to ceil(z + r)
  }
  planes_.assign(offset_.back(), 0.0);
  for (long k = 0; k < n; ++k) {
    const std::size_t s = std::size_t(sphereOf[std::size_t(k)]);
    const int plane = b.zOf(links[std::size_t(k)].cell) + b.origin[2] - firstPlane_[s];
    const std::size_t at = offset_[s] + std::size_t(plane) * 6;
    if (plane < 0 || at >= offset_[s + 1]) throw std::logic_error("momentum exchange: a link's fluid cell lies outside its sphere's planes");
    double* slot = &planes_[at];
    const Eigen::Vector3d dF(momentum_[std::size_t(k)][0], momentum_[std::size_t(k)][1], momentum_[std::size_t(k)][2]);
    const Eigen::Vector3d dT = (wallPoint_[std::size_t(k)] - spheres[s].centre).cross(dF);
    for (int a = 0; a < 3; ++a) slot[a] += dF[a], slot[3 + a] += dT[a];
  }
  sumPlanesInOrder(fluid.halo().get(), planes_, offset_, 6, sums_);
  load_.assign(spheres.size(), HydroLoad{});
  for (std::size_t s = 0; s < spheres.size(); ++s) {
    load_[s].force = Eigen::Vector3d(sums_[6 * s], sums_[6 * s + 1], sums_[6 * s + 2]);
    load_[s].torque = Eigen::Vector3d(sums_[6 * s + 3], sums_[6 * s + 4], sums_[6 * s + 5]);
  }
  return load_;
}

}  // namespace ballast::coupling
