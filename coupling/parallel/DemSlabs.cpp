#include "coupling/parallel/DemSlabs.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "coupling/parallel/StoneSlabsOverPlanes.h"

namespace ballast::coupling {

DemSlabs::DemSlabs(dem::World& world, std::shared_ptr<lbm::PlaneExchange> blocks, int blockLowZ, double extraReach_m,
                   bool refreshGhosts)
    : world_(world), blocks_(std::move(blocks)), extraReach_m_(extraReach_m), refreshGhosts_(refreshGhosts) {
  if (!blocks_ || blocks_->blockCount() < 2) throw std::invalid_argument("DEM slabs: need more than one block");
  if (blocks_->linked(0, 0) || blocks_->linked(0, 1) || blocks_->linked(1, 0) || blocks_->linked(1, 1))
    throw std::invalid_argument("DEM slabs need the fluid split along the pipe axis (z) alone");
  neighbours_ = std::make_shared<StoneSlabsOverPlanes>(blocks_);
  for (double z : blocks_->gatherOverBlocks({double(blockLowZ)})) index_ += z < double(blockLowZ) ? 1 : 0;
}

// The reach of a stone's neighbours (contacts, and the coupling's own loads) beyond its slab.
double DemSlabs::halo_m() const {
  double rMax = 0.0;
  for (double r : world_.particles().radius) rMax = std::max(rMax, r);
  return 2.0 * rMax + std::max(world_.config().neighbor_skin_m, extraReach_m_);
}

// The faces from below (-inf) to above (+inf): about equal stone counts by height (a bed at the
// pipe bottom lies in the lowest blocks' cells, so slabs following the fluid blocks would leave the
// DEM to one rank), midway across the widest gap within n / (16 slabs) stones of each quantile
// (between the layers of a bed, so that stones do not cross back and forth), each inner slab at
// least `halo_m` thick (+1 %, above the round-off).
std::vector<double> DemSlabs::faces(double halo_m) const {
  std::vector<double> z;
  for (const Eigen::Vector3d& x : world_.particles().position) z.push_back(x.z());
  std::sort(z.begin(), z.end());
  const std::size_t n = z.size(), slabs = std::size_t(blocks_->blockCount());
  std::vector<double> face(slabs + 1);
  face[0] = -std::numeric_limits<double>::infinity();  // the lowest and the highest slab own all beyond
  face[slabs] = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < slabs; ++k) {
    face[k] = 0.0;
    if (n > 1) {
      const std::size_t q = n * k / slabs, w = std::max<std::size_t>(1, n / (16 * slabs));
      std::size_t best = std::clamp<std::size_t>(q, 1, n - 1);
      for (std::size_t i = std::max<std::size_t>(1, q > w ? q - w : 1); i <= std::min(n - 1, q + w); ++i)
        if (z[i] - z[i - 1] > z[best] - z[best - 1]) best = i;
      face[k] = 0.5 * (z[best - 1] + z[best]);
    }
    if (k >= 2) face[k] = std::max(face[k], face[k - 1] + 1.01 * halo_m);
  }
  return face;
}

// A slab holding over 1.25 x its share of the stones, + 8 for small groups (a lifted group
// rises into the upper slabs).
bool DemSlabs::unbalanced() const {
  std::vector<std::size_t> count(faces_.size() - 1, 0);
  const auto inner = faces_.begin() + 1, end = faces_.end() - 1;
  for (const Eigen::Vector3d& x : world_.particles().position)
    ++count[std::size_t(std::upper_bound(inner, end, x.z()) - inner)];
  const double share = double(world_.particles().size()) / double(count.size());
  return double(*std::max_element(count.begin(), count.end())) > 1.25 * share + 8.0;
}

void DemSlabs::split() {
  if (slab_) {
    join(true);
    movedBefore_ += slab_->traffic().moved;
    slab_.reset();
  }
  part_ = std::make_unique<dem::World>(world_);
  const double halo = halo_m();
  faces_ = faces(halo);
  slab_ = std::make_unique<dem::DistributedWorld>(*part_, dem::Slab{faces_[index_], faces_[index_ + 1]}, halo, neighbours_);
}

dem::World& DemSlabs::slabWorld() {
  if (!slab_ || unbalanced()) split();
  return slab_->world();
}

void DemSlabs::step(double dt_s) {
  slab_->step(dt_s);
  if (refreshGhosts_) slab_->refreshGhosts();
}

void DemSlabs::join(bool contacts) { dem::joinSlabs(world_, blocks_->gatherOverBlocks(slab_->ownedPiece(contacts))); }

void DemSlabs::mirror() { join(false); }

const dem::World& DemSlabs::wholeWorld() {
  if (!world_.contactsKnown()) join(true);
  return world_;
}

}  // namespace ballast::coupling
