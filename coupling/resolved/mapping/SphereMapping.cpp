#include "coupling/resolved/mapping/SphereMapping.h"

#include "coupling/resolved/reconstruction/Refill.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ballast::coupling {

namespace {
// Smallest t in (0, 1] with |p + t c - X| = r, p outside the sphere.
double linkFraction(const Eigen::Vector3d& p, const Eigen::Vector3d& c, const Eigen::Vector3d& X, double r) {
  const Eigen::Vector3d d = p - X;
  const double a = c.squaredNorm(), b = d.dot(c), cc = d.squaredNorm() - r * r;
  const double disc = std::max(0.0, b * b - a * cc);
  return std::clamp((-b - std::sqrt(disc)) / a, 1e-6, 1.0);
}

}  // namespace

SphereMapping::SphereMapping(const lbm::Fluid& fluid)
    : owner_(fluid.block().cellCount(), -1), next_(fluid.block().cellCount(), -1),
      across_(fluid.halo()->blockCount() > 1) {}

bool SphereMapping::inGhostPlane(const lbm::Block& b, std::size_t i) {
  const int z = b.zOf(i);
  return z < 0 || z >= b.size[2];
}

// A fluid cell of the block beyond a face of the pipe axis: a ghost of a z ghost plane, inside the
// block across the axis (the ghost columns of x and y are not this decomposition's).
bool SphereMapping::sharedFluid(const lbm::Fluid& fluid, std::size_t i) const {
  if (!across_ || fluid.flags()[i] != lbm::CellType::Ghost) return false;
  const auto& b = fluid.block();
  const auto g = b.coords(i);
  return inGhostPlane(b, i) && g[0] >= 0 && g[1] >= 0 && g[0] < b.size[0] && g[1] < b.size[1];
}

// The refill of a cell next to a block face reads the fluid neighbours beyond it, which the
// lattice's halo holds only in part (the populations that cross the face, in one layout). So the
// blocks swap the whole face plane's post-collision populations, in the direction where the block
// beyond refills a cell of that plane this call. Both blocks see the same cells there (every block
// maps every sphere onto its ghost planes too), so both know which messages go.
void SphereMapping::fetchGhostPopulations(const lbm::Fluid& fluid) {
  const auto& b = fluid.block();
  const int Q = fluid.lattice().Q;
  lbm::PlaneExchange& ex = *fluid.halo();
  const std::size_t plane = std::size_t(b.sx()) * b.sy();
  // Whether a cell of local plane z is uncovered this call (owner_ the last mapping, next_ this one).
  auto refillsIn = [&](int z) {
    for (std::size_t i = b.index(-1, -1, z), e = i + plane; i < e; ++i)
      if (owner_[i] >= 0 && next_[i] < 0) return true;
    return false;
  };
  auto pack = [&](bool wanted, int z, std::vector<double>& out) {
    out.assign(wanted ? plane * std::size_t(Q) : 0, 0.0);
    if (!wanted) return;
    for (int y = 0; y < b.size[1]; ++y)  // the interior across the axis: what a refill may read
      for (int x = 0; x < b.size[0]; ++x) {
        const std::size_t i = b.index(x, y, z), c = i % plane;
        for (int q = 0; q < Q; ++q) out[c * std::size_t(Q) + std::size_t(q)] = fluid.population(q, i);
      }
  };
  const bool low = ex.linked(2, 0), high = ex.linked(2, 1);
  // The block below refills in its high ghost plane's twin, our plane 0, when we refill in plane 0.
  pack(low && refillsIn(-1), 0, ghostSend_[0]);
  pack(high && refillsIn(b.size[2]), b.size[2] - 1, ghostSend_[1]);
  ghostFrom_[0].assign(low && refillsIn(0) ? plane * std::size_t(Q) : 0, 0.0);
  ghostFrom_[1].assign(high && refillsIn(b.size[2] - 1) ? plane * std::size_t(Q) : 0, 0.0);
  ex.exchange(2, ghostSend_[0], ghostSend_[1], ghostFrom_[0], ghostFrom_[1]);
}

double SphereMapping::populationOf(const lbm::Fluid& fluid, int q, std::size_t i) const {
  const auto& b = fluid.block();
  if (!sharedFluid(fluid, i)) return fluid.population(q, i);
  const std::size_t plane = std::size_t(b.sx()) * b.sy();
  const auto& from = ghostFrom_[b.zOf(i) < 0 ? 0 : 1];
  const std::size_t at = (i % plane) * std::size_t(fluid.lattice().Q) + std::size_t(q);
  if (at >= from.size()) throw std::logic_error("sphere mapping: a refill read a ghost cell whose populations were not sent");
  return from[at];
}

void SphereMapping::restore(lbm::Fluid& fluid, std::vector<std::int32_t> owners) {
  if (owners.size() != owner_.size())
    throw std::runtime_error("sphere mapping checkpoint holds " + std::to_string(owners.size()) + " cells, the lattice " +
                             std::to_string(owner_.size()));
  owner_ = std::move(owners);
  owned_.clear();
  linksValid_ = false;
  for (std::size_t i = 0; i < owner_.size(); ++i)
    if (owner_[i] >= 0) fluid.setCellType(i, lbm::CellType::Solid), owned_.push_back(i);
}

// The work is proportional to the spheres' bounding boxes and the owned cells, not to the grid:
// next_ is all -1 between calls, and only the cells a box touched are set and reset.
MappingChange SphereMapping::map(lbm::Fluid& fluid, const std::vector<LatticeSphere>& spheres) {
  const auto& b = fluid.block();
  const auto& flags = fluid.flags();
  const lbm::LatticeInfo L = fluid.lattice();
  MappingChange change;
  auto& touched = touched_;  // cells inside some sphere, possibly repeated
  touched.clear();
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const auto& s = spheres[k];
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::max(-1, int(std::floor(s.centre[a] - s.radius)) - b.origin[a]);
      hi[a] = std::min(b.size[a], int(std::ceil(s.centre[a] + s.radius)) - b.origin[a]);
    }
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) {
          const std::size_t i = b.index(x, y, z);
          if (flags[i] != lbm::CellType::Fluid && owner_[i] < 0 && !sharedFluid(fluid, i)) continue;  // walls, inlet, ... stay
          if ((cellCentre(b, x, y, z) - s.centre).squaredNorm() < s.radius * s.radius) {
            next_[i] = std::int32_t(k);  // a later sphere wins a shared cell
            touched.push_back(i);
          }
        }
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  const bool sameCells = linksValid_ && touched == owned_;  // nothing covered or uncovered
  // Covered cells, in cell order. A cell of a ghost plane (across_) is Solid here too, so that this
  // block's fluid cells link into it; the block that holds it counts its mass.
  for (std::size_t i : touched) {
    if (owner_[i] < 0) {
      fluid.setCellType(i, lbm::CellType::Solid);
      if (across_ && inGhostPlane(b, i)) continue;
      ++change.covered;
      for (int q = 0; q < L.Q; ++q) change.massRemoved += fluid.population(q, i);
    }
  }
  // Uncovered cells, in cell order; owner_ still holds the last mapping, next_ this one. A ghost
  // plane's cell turns back into a ghost, refilled by the block that holds it.
  if (across_) fetchGhostPopulations(fluid);
  const auto isFree = [&](std::size_t nb) {
    return (flags[nb] == lbm::CellType::Fluid || sharedFluid(fluid, nb)) && next_[nb] < 0 && owner_[nb] < 0;  // not refilled this step
  };
  const auto population = [&](int q, std::size_t nb) { return populationOf(fluid, q, nb); };
  for (std::size_t i : owned_) {
    if (next_[i] < 0 && across_ && inGhostPlane(b, i)) {
      fluid.setCellType(i, lbm::CellType::Ghost);
    } else if (next_[i] < 0) {
      ++change.uncovered;
      fluid.setCellType(i, lbm::CellType::Fluid);
      const std::size_t k = std::size_t(owner_[i]);  // sphere indices persist between steps
      const LatticeSphere resting{cellCentre(b, i), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0};
      refillCell(fluid, i, k < spheres.size() ? spheres[k] : resting, isFree, population);  // a removed sphere: at rest
      for (int q = 0; q < L.Q; ++q) change.massAdded += fluid.population(q, i);
    }
  }
  for (std::size_t i : owned_) owner_[i] = -1;
  for (std::size_t i : touched) owner_[i] = next_[i], next_[i] = -1;
  owned_.swap(touched);  // both keep their capacity for the next call
  findLinks(fluid, spheres, sameCells);
  return change;
}

// Links from fluid cells into sphere cells, by sphere cell and direction. Their order is free: a
// link reads populations of fluid cells and writes one of its sphere cell, so no link reads what
// another wrote (MomentumExchange.cpp); it fixes only the order of each stone's force sum. Two
// parallel passes over the owned cells (the directions that link, a bit per q; then the links at
// their offsets), so the order is the serial one for every thread count. The first pass depends on
// the cell types alone, so it is skipped when the owned cells are those of the last call.
void SphereMapping::findLinks(const lbm::Fluid& fluid, const std::vector<LatticeSphere>& spheres, bool sameCells) {
  if (!sameCells) findLinkDirections(fluid, spheres);
  const auto& b = fluid.block();
  const lbm::LatticeInfo L = fluid.lattice();
  const long m = long(owned_.size());
#pragma omp parallel for schedule(static) if (m >= 2048)
  for (long j = 0; j < m; ++j) {
    const std::size_t i = owned_[std::size_t(j)];
    const auto& s = spheres[std::size_t(owner_[i])];
    const auto g = b.coords(i);
    std::size_t k = linkStart_[std::size_t(j)];
    for (int q = 1; q < L.Q; ++q) {
      if (!(linkMask_[std::size_t(j)] >> q & 1u)) continue;
      const int x = g[0] - L.c[q][0], y = g[1] - L.c[q][1], z = g[2] - L.c[q][2];
      const Eigen::Vector3d c(L.c[q][0], L.c[q][1], L.c[q][2]);
      links_[k] = {std::uint32_t(i - b.offset(L.c[q])), std::uint8_t(q), linkFraction(cellCentre(b, x, y, z), c, s.centre, s.radius)};
      linkSphere_[k++] = owner_[i];
    }
  }
  linksValid_ = true;
}

// The first pass: per owned cell, the directions whose fluid neighbour links into it, and the
// links' offsets. A cell deeper in its sphere than the longest lattice link, sqrt(3), has no fluid
// neighbour: a fluid cell's centre lies outside every sphere (map() owns every cell whose centre is
// inside), so skipping it changes no mask.
void SphereMapping::findLinkDirections(const lbm::Fluid& fluid, const std::vector<LatticeSphere>& spheres) {
  const auto& b = fluid.block();
  const auto& flags = fluid.flags();
  const lbm::LatticeInfo L = fluid.lattice();
  constexpr double longestLink = 1.75;  // > sqrt(3)
  const long m = long(owned_.size());
  linkMask_.resize(std::size_t(m));
#pragma omp parallel for schedule(static) if (m >= 2048)
  for (long j = 0; j < m; ++j) {
    const std::size_t i = owned_[std::size_t(j)];
    const auto& s = spheres[std::size_t(owner_[i])];
    const double inner = s.radius - longestLink;
    const auto g = b.coords(i);
    std::uint32_t mask = 0;
    if (inner <= 0.0 || (cellCentre(b, g[0], g[1], g[2]) - s.centre).squaredNorm() >= inner * inner)
      for (int q = 1; q < L.Q; ++q) {
        // The fluid cell whose link along c_q ends in i. An owned cell may be a ghost (spheres are
        // mapped onto the ghost planes of a decomposed pipe), so its neighbour may lie beyond the
        // block's allocation: ask whether it is interior before reading its flag.
        if (!b.isInterior(g[0] - L.c[q][0], g[1] - L.c[q][1], g[2] - L.c[q][2])) continue;
        if (flags[i - b.offset(L.c[q])] == lbm::CellType::Fluid) mask |= 1u << q;
      }
    linkMask_[std::size_t(j)] = mask;
  }
  linkStart_.resize(std::size_t(m) + 1);
  linkStart_[0] = 0;
  for (long j = 0; j < m; ++j) linkStart_[std::size_t(j) + 1] = linkStart_[std::size_t(j)] + std::size_t(std::popcount(linkMask_[std::size_t(j)]));
  links_.resize(linkStart_.back());
  linkSphere_.resize(linkStart_.back());
}

}  // namespace ballast::coupling
