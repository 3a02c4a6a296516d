#pragma once
// The DEM of a coupled run divided into slabs along the pipe axis, one per fluid block
// (coupling.dem_decomposition = "slabs", issue 8). Between fluid steps every block holds every
// stone in the coupling's World (the mapping and the per-stone sums need them); for the DEM
// sub-steps each block integrates only the stones of its slab (dem/parallel/DistributedWorld.h),
// which lives on over the fluid steps, and afterwards the coupling's World becomes a mirror of
// the slabs' stones (dem::joinSlabs without contacts, World::importStones). A checkpoint asks for
// the whole World with its contacts (wholeWorld). The results are those of one World, bit for bit.
//   - The faces split the stones into about equal counts by height, midway across the widest gap
//     near each quantile (between the layers of a bed), each inner slab at least 1.01 halo thick;
//     every block finds the same faces from the same positions. A slab that comes to hold over
//     1.25 x its share (+ 8 stones) is re-split from the whole World.
//   - The slabs follow the blocks' order along z (the plane exchange's neighbours); the fluid
//     must be split along z alone. Not for a periodic z axis ([stones] scenes have none).
// Every call is collective.
#include <cstdint>
#include <memory>
#include <vector>

#include "dem/World.h"
#include "dem/parallel/DistributedWorld.h"
#include "lbm/grid/PlaneExchange.h"

namespace ballast::coupling {

class DemSlabs {
 public:
  // world: the coupling's whole World; blocks: the fluid's halo, with more than one block;
  // blockLowZ: the global index of this block's lowest plane; extraReach_m: how far beyond
  // 2 r_max the coupling's own per-sub-step loads look for a stone's neighbours (the contacts
  // need the DEM's neighbour skin; a larger value widens the halo); refreshGhosts: the loads read
  // the neighbours' velocities, so the ghosts take their owners' after every DEM step.
  DemSlabs(dem::World& world, std::shared_ptr<lbm::PlaneExchange> blocks, int blockLowZ, double extraReach_m = 0.0,
           bool refreshGhosts = false);

  // The World the sub-steps run on (this block's slab and its ghosts), split from the whole World
  // at the first call and when the slabs are out of balance. Set the loads of its own stones
  // (World::isGhost false) before each step.
  dem::World& slabWorld();
  void step(double dt_s);
  // After the sub-steps: the coupling's World holds every stone as the slabs left it.
  void mirror();
  // The coupling's World with its contacts (a checkpoint).
  const dem::World& wholeWorld();
  // Stones that moved into this block's slab in the DEM steps, so far.
  std::uint64_t stonesMoved() const { return movedBefore_ + (slab_ ? slab_->traffic().moved : 0); }

 private:
  std::vector<double> faces(double halo_m) const;
  bool unbalanced() const;
  void split();
  void join(bool contacts);
  double halo_m() const;

  dem::World& world_;
  std::shared_ptr<lbm::PlaneExchange> blocks_;
  std::shared_ptr<dem::SlabExchange> neighbours_;
  double extraReach_m_;
  bool refreshGhosts_;
  std::size_t index_ = 0;              // blocks below this one along z
  std::vector<double> faces_;          // of the last split, from -inf to +inf
  std::unique_ptr<dem::World> part_;   // declared before slab_, which refers to it
  std::unique_ptr<dem::DistributedWorld> slab_;
  std::uint64_t movedBefore_ = 0;      // by the slabs of earlier splits
};

}  // namespace ballast::coupling
