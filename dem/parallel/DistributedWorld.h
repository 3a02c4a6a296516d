#pragma once
// A DEM divided into slabs along z (the pipe axis), one per rank: each rank integrates the stones
// whose centre lies in its slab and holds copies (ghosts) of its neighbours' stones within
// `halo_m` of its faces, so that every contact of its own stones is evaluated here. The scheme is
// the spatial decomposition of molecular dynamics (Plimpton 1995, J. Comput. Phys. 117, 1) with
// the contact history of granular codes (as LIGGGHTS' fix contact/history carries it):
//   - each step, between the drift and the contact forces (World::beginStep / finishStep), the
//     owners send their stones near a face to the neighbour as ghosts (position, velocity, spin,
//     orientation after the drift), and stones whose centre left the slab move to the neighbour
//     with their touching contacts and those contacts' history (Mindlin spring, rolling torque);
//   - a contact is evaluated from its lower id on every rank that holds both stones, and each
//     stone sums its contacts in the order of its partners' ids (World::rebuildContacts), so an
//     owned stone gets the same force, bit for bit, as in one World holding every stone.
// Requirements, checked: halo_m >= 2 r_max + the neighbour skin (a partner touching an owned
// stone is always held), and each inner slab at least halo_m thick (ghosts come from the two
// neighbours only).
#include "dem/World.h"
#include "dem/parallel/SlabExchange.h"

#include <cstdint>
#include <memory>

namespace ballast::dem {

struct Slab {
  double zLow_m;   // owns zLow <= z < zHigh; the lowest slab also everything below,
  double zHigh_m;  // the highest everything above
};

class DistributedWorld {
 public:
  // `world` holds the whole scene (every rank builds the same one, e.g. with insertStones); this
  // keeps the stones of `slab` and the ghosts within halo_m of it and drops the rest.
  DistributedWorld(World& world, Slab slab, double halo_m, std::shared_ptr<SlabExchange> neighbours);

  // One step of World::step on every slab (all call it together). Between two steps the ghosts'
  // state is not their owners' (they were kicked with this slab's partial forces): read owned
  // stones only.
  void step(double dt_s);
  // After a step: every ghost takes its owner's motion (the step's last kick gave it this slab's
  // partial forces), for loads that read a neighbour's velocity between steps (the resolved
  // route's lubrication). One more exchange with both neighbours.
  void refreshGhosts();

  World& world() { return world_; }
  const World& world() const { return world_; }
  std::size_t ownedCount() const;

  struct Traffic {
    std::uint64_t moved = 0;           // stones that moved in from a neighbour
    std::uint64_t contactRecords = 0;  // touching contacts they brought (a pair moving in together counts twice)
    std::uint64_t ghostsAdded = 0;     // copies created (a step that creates some rebuilds the contact list)
  };
  const Traffic& traffic() const { return traffic_; }

  // This slab's part of the whole World, as one message: its own stones (every per-stone array),
  // with `contacts` the touching contacts whose lower id it owns and its stones' wall contacts,
  // and what it logged at the outlet and counted as started collisions since the split or its
  // last piece. The pieces of all slabs, concatenated in any order, are what joinSlabs reads.
  std::vector<double> ownedPiece(bool contacts);

 private:
  void exchange();
  bool owns(double z) const;
  void markReported();

  World& world_;
  Slab slab_;
  double halo_m_;
  std::shared_ptr<SlabExchange> neighbours_;
  Traffic traffic_;
  // Outlet log entries and started collisions already counted: at the split, or in the last piece.
  std::size_t logReported_ = 0;
  std::uint64_t collisionsReported_ = 0, windowReported_ = 0;
};

// Sets `whole`, the World the slabs were split from (as it was at the split or the last join), to
// what it would be had it made the same steps itself: the stones of every piece in id order (the
// order of a World that was never split, which joinSlabs checks), the outlet log and the
// collision counts, bit for bit (tests/dem/parallel/test_distributed_world.cpp); with the pieces'
// contacts also every contact and its history (World::importState), without them a mirror of the
// stones (World::importStones, the cheap join of a coupling between two fluid steps).
void joinSlabs(World& whole, const std::vector<double>& pieces);

}  // namespace ballast::dem
