#pragma once
// The DEM system: stones, walls, materials and the contact model, advanced by step(dt).
// This is the API the fluid coupling uses; see docs/dem.md "Public API".
#include "dem/contact/HertzMindlin.h"
#include "dem/geometry/Wall.h"
#include "dem/io/WorldState.h"
#include "dem/material/PairTable.h"
#include "dem/neighbor/LinkedCells.h"

#include <unordered_map>
#include <vector>

namespace ballast::dem {

struct WorldConfig {
  Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d(0.0, 0.0, -9.81);
  double neighbor_skin_m = 0.003;  // Verlet skin of the pair list, (0, 1]
  double time_step_safety = 0.2;   // largest dt as a fraction of the Rayleigh time, (0, 1]
  RollingLaw rolling;              // EPSD by default (does not chatter at rest)

  void validate() const;
};

// One stone's whole state as another rank holds it (dem/parallel/DistributedWorld.h): what a
// copy or a stone moving between ranks carries.
struct StoneCopy {
  std::int64_t id = 0;
  double radius_m = 0.0, mass_kg = 0.0, inertia_kg_m2 = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  std::int32_t material = 0;
  Eigen::Vector3d external_force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d external_torque_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d external_impulse_Ns = Eigen::Vector3d::Zero();
};

struct StoneSpec {
  double radius_m = 0.015;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();
  int material = 0;
};

class World {
 public:
  World(const WorldConfig& config, std::vector<Material> materials);

  // --- set-up ---
  void setPairProperties(int materialA, int materialB, const PairProperties& properties);
  int addWall(const Wall& wall);                 // returns the wall index
  std::int64_t addStone(const StoneSpec& stone); // returns the persistent id
  void setOutletHeight(double z_m) { removal_.outlet_height_m = z_m; }

  // --- coupling ---
  // One velocity-Verlet step. Throws std::invalid_argument if dt exceeds stableTimeStep().
  // step = beginStep (kick, drift, outlet removal) + finishStep (contact forces, kick); a
  // decomposed world refreshes its copies of other ranks' stones between the two.
  void step(double dt_s);
  void beginStep(double dt_s);
  void finishStep(double dt_s);
  // Force and torque on stone `index`, added in every step until overwritten. Fluid forces
  // (drag, pressure gradient, buoyancy) belong here; gravity is added by the DEM itself.
  void setExternalForce(std::size_t index, const Eigen::Vector3d& force_N,
                        const Eigen::Vector3d& torque_Nm = Eigen::Vector3d::Zero());
  // Particles::externalImpulse: every step adds externalForce x dt (before the outlet removes
  // stones); this sets it to zero (the coupling: at the start of its sub-steps).
  void clearExternalImpulse();
  void setVelocity(std::size_t index, const Eigen::Vector3d& velocity_m_s,
                   const Eigen::Vector3d& angularVelocity_rad_s);
  const Particles& particles() const { return particles_; }
  const WorldConfig& config() const { return config_; }
  double time_s() const { return time_; }
  std::uint64_t stepCount() const { return step_; }
  std::int64_t nextId() const { return nextId_; }  // the id the next stone added will get
  double stableTimeStep() const;  // time_step_safety x smallest Rayleigh time

  // --- bookkeeping ---
  const Removal& removal() const { return removal_; }
  CollisionCounter& collisions() { return collisions_; }
  const CollisionCounter& collisions() const { return collisions_; }
  const Material& material(int index) const { return pairs_.material(index); }
  const PairCoefficients& pair(int materialA, int materialB) const { return pairs_.coefficients(materialA, materialB); }
  // Sums over this World's own stones (ghosts left out: their owners count them).
  double kineticEnergy() const;  // J, translation + rotation
  double elasticEnergy() const;  // J, Hertz normal energy of touching contacts
  Eigen::Vector3d wallForce(int wall) const;  // N, force the stones exert on a wall
  struct ContactCounts {  // of this World's own stones (a pair: where its lower id is owned)
    std::size_t candidatePairs;  // stone pairs in the Verlet list (evaluated every step)
    std::size_t touchingPairs;
    std::size_t candidateWall;   // stone-wall slots evaluated every step
    std::size_t touchingWall;
  };
  ContactCounts contactCounts() const;

  // --- decomposition (dem/parallel/DistributedWorld.h) ---
  // A ghost is a copy of a stone another rank owns: it takes part in the contacts of this rank's
  // stones, its state is overwritten by the owner's (its state between two steps is not the
  // owner's: read owned stones only), and it is not counted here (outlet log, started
  // collisions, energies, wall forces, contact counts).
  std::size_t addCopy(const StoneCopy& stone, bool ghost);  // returns its index
  StoneCopy copyOf(std::size_t index) const;
  bool isGhost(std::size_t index) const { return ghost_[index] != 0; }
  void setGhost(std::size_t index, bool ghost) { ghost_[index] = ghost; }
  // Position, velocity, spin and orientation from the owner (the rest of a stone does not change).
  void overwriteMotion(std::size_t index, const StoneCopy& owner);
  // External force, torque and impulse from the owner (a stone moving in, or a new copy).
  void adoptLoads(std::size_t index, const StoneCopy& owner);
  // Removes the marked stones; the contacts of the others keep their history.
  void eraseStones(const std::vector<char>& remove);
  // When a whole World is split over ranks: this part counts `insertedMass_kg` as inserted, and
  // keeps the outlet log and the collision counts of the steps before the split only if
  // `keepsPast` (one part of the split does, so that the parts add up to the whole).
  void splitBookkeeping(double insertedMass_kg, bool keepsPast);
  // The touching contacts with their history (ghosts' included), those of stone `id`, and the
  // replacement of all contacts of the stones `ids` by the ones their owner kept (stones moving
  // in bring them).
  std::vector<StoneContactRecord> touchingStoneContacts() const;
  std::vector<WallContactRecord> touchingWallContacts() const;
  std::vector<StoneContactRecord> stoneContactsOf(std::int64_t id) const;
  std::vector<WallContactRecord> wallContactsOf(std::int64_t id) const;
  void replaceContactsOf(const std::vector<std::int64_t>& ids, const std::vector<StoneContactRecord>& stones,
                         const std::vector<WallContactRecord>& walls);

  // --- checkpoint ---
  // Of a World without ghosts (a decomposed DEM is not checkpointed yet: throws std::logic_error).
  WorldState exportState() const;
  void importState(const WorldState& state);
  // The stones and the bookkeeping of `state` without its contacts: a coupling whose DEM slabs
  // integrate the stones on several ranks keeps its whole World as their mirror between joins
  // (coupling/parallel/DemSlabs.h). Until the next importState, whatever steps this
  // World or reads its contacts (energies, wall forces, counts, records, checkpoint) throws
  // std::logic_error.
  void importStones(const WorldState& state);
  bool contactsKnown() const { return contactsKnown_; }

 private:
  struct StonePairSlot {
    ParticlePair pair;
    ContactState state;
    bool touching = false;
    bool started = false;
    ContactResult result;
  };
  struct WallSlot {
    int stone;
    int wall;
    ContactState state;
    bool touching = false;
    ContactResult result;
  };
  struct Touch {
    Eigen::Vector3d normal;
    double overlap;  // > 0 when touching
  };
  using History = std::unordered_map<ContactKey, ContactState, ContactKeyHash>;

  void computeForces(double dt);
  bool neighborsStale() const;
  History stoneHistory() const;
  History wallHistory() const;
  double rayleighTime(std::size_t index) const;
  void rebuildContacts(const History& history, const History& wallHistory);
  void eraseKeepingHistory(const std::vector<char>& remove);
  void appendGhostFlag(bool ghost);
  void evaluateStonePairs(double dt);
  void evaluateWallContacts(double dt);
  void accumulate();
  void removeOutflow();
  void requirePairsSet() const;
  void requireContacts(const char* what) const;
  Touch touch(const StonePairSlot& s) const;
  Touch touch(const WallSlot& s) const;
  ContactKey key(const StonePairSlot& s) const;
  ContactKey key(const WallSlot& s) const;

  WorldConfig config_;
  PairTable pairs_;
  std::vector<Wall> walls_;
  Particles particles_;
  std::vector<char> ghost_;  // per stone: a copy of another rank's (decomposition)
  std::vector<StonePairSlot> stonePairs_;
  std::vector<WallSlot> wallSlots_;
  std::vector<Eigen::Vector3d> positionsAtRebuild_;
  bool contactsDirty_ = true;
  bool contactsKnown_ = true;  // false: a mirror (importStones)
  bool forcesValid_ = false;
  double minRayleigh_s_;
  double time_ = 0.0;
  std::uint64_t step_ = 0;
  std::int64_t nextId_ = 0;
  Removal removal_;
  CollisionCounter collisions_;
};

}  // namespace ballast::dem
