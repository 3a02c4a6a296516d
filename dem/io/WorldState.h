#pragma once
// Complete dynamic state of a World (not its configuration: materials, pairs and walls are
// rebuilt by the caller). Importing it into a World with the same configuration continues the
// run bit for bit.
#include "dem/bookkeeping/CollisionCounter.h"
#include "dem/bookkeeping/Removal.h"
#include "dem/contact/ContactHistory.h"
#include "dem/particle/Particles.h"

#include <cstdint>
#include <vector>

namespace ballast::dem {

struct StoneContactRecord {
  std::int64_t idA;  // lower id
  std::int64_t idB;  // higher id
  ContactState state;
};

struct WallContactRecord {
  std::int64_t id;
  std::int32_t wall;
  ContactState state;
};

struct WorldState {
  double time_s = 0.0;
  std::uint64_t step = 0;
  std::int64_t next_id = 0;
  bool forces_valid = false;  // Particles::force/torque hold the forces of the current positions
  Particles particles;
  std::vector<StoneContactRecord> stoneContacts;  // touching pairs only
  std::vector<WallContactRecord> wallContacts;    // touching stone-wall contacts only
  CollisionCounter collisions;
  Removal removal;
};

}  // namespace ballast::dem
