// The DEM divided into slabs along z (dem/parallel/DistributedWorld.h) against one World holding
// every stone. Reference: the one World itself, exactly. Each owned stone's force is the same sum,
// in the same order (its partners' ids), of the same pair forces, computed from the same states
// (ghosts are exact copies) and the same contact history (moved with the stone), so positions,
// velocities and spins must be bit-identical at every check, and the outlet log, the started
// collisions, the energies, the wall forces and the stone count must add up over the slabs. The
// scenes (SlabScenes.h) make the decomposition work: stones move between slabs while touching;
// the sticking pairs fail without the moved contact history (their Mindlin springs), the stirred
// bed would not (its contacts start and end within the halo).
#include "SlabScenes.h"
#include "ThreadSlabs.h"

#include "dem/parallel/DistributedWorld.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <thread>

namespace ballast::dem::test {
namespace {

struct Motion {
  Eigen::Vector3d x, v, w;
};

void compareOwned(const World& whole, const std::vector<DistributedWorld>& slabs, int step) {
  std::map<std::int64_t, Motion> owned;
  for (const auto& s : slabs) {
    const Particles& p = s.world().particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (s.world().isGhost(i)) continue;
      ASSERT_TRUE(owned.emplace(p.id[i], Motion{p.position[i], p.velocity[i], p.angularVelocity[i]}).second)
          << "stone " << p.id[i] << " owned twice at step " << step;
    }
  }
  const Particles& p = whole.particles();
  ASSERT_EQ(owned.size(), p.size()) << "step " << step;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto it = owned.find(p.id[i]);
    ASSERT_NE(it, owned.end()) << "stone " << p.id[i] << " held by no slab at step " << step;
    ASSERT_EQ(it->second.x, p.position[i]) << "stone " << p.id[i] << " at step " << step;
    ASSERT_EQ(it->second.v, p.velocity[i]) << "stone " << p.id[i] << " at step " << step;
    ASSERT_EQ(it->second.w, p.angularVelocity[i]) << "stone " << p.id[i] << " at step " << step;
  }
}

struct Traffic {
  std::size_t moved = 0, records = 0, removed = 0, removedBeforeSplit = 0;
};

// Runs the scene in one World and in slabs with faces at `faces` (m), comparing every 100 steps;
// the split comes after `before` steps of the whole scene (its outlet log and collisions so far
// must then be counted once).
Traffic runAgainstOneWorld(World (*scene)(), const std::vector<double>& faces, int steps, int before = 0) {
  World whole = scene();
  for (int s = 0; s < before; ++s) whole.step(kDt);
  const std::size_t removedBeforeSplit = whole.removal().log.size();
  const int n = int(faces.size()) + 1;
  ThreadSlabs links(n);
  std::vector<World> worlds(std::size_t(n), whole);
  std::vector<DistributedWorld> slabs;
  slabs.reserve(std::size_t(n));
  for (int k = 0; k < n; ++k) {
    const Slab slab{k == 0 ? -1.0 : faces[std::size_t(k) - 1], k + 1 == n ? 1.0 : faces[std::size_t(k)]};
    slabs.emplace_back(worlds[std::size_t(k)], slab, 0.025, links.end(k));
  }
  compareOwned(whole, slabs, 0);
  for (int done = 0; done < steps; done += 100) {
    for (int s = 0; s < 100; ++s) whole.step(kDt);
    std::vector<std::thread> ranks;
    for (auto& slab : slabs)
      ranks.emplace_back([&slab] {
        omp_set_num_threads(1);
        for (int s = 0; s < 100; ++s) slab.step(kDt);
      });
    for (auto& t : ranks) t.join();
    compareOwned(whole, slabs, done + 100);
    if (::testing::Test::HasFatalFailure()) return {};
  }
  std::size_t removed = 0, moved = 0, records = 0;
  std::uint64_t collisions = 0;
  double kinetic = 0.0, elastic = 0.0, inserted = 0.0;
  Eigen::Vector3d onFloor = Eigen::Vector3d::Zero();
  for (const auto& s : slabs) {
    removed += s.world().removal().log.size();
    collisions += s.world().collisions().total;
    kinetic += s.world().kineticEnergy();
    elastic += s.world().elasticEnergy();
    inserted += s.world().removal().inserted_mass_kg;
    onFloor += s.world().wallForce(0);
    moved += s.traffic().moved;
    records += s.traffic().contactRecords;
  }
  EXPECT_EQ(removed, whole.removal().log.size());
  EXPECT_EQ(collisions, whole.collisions().total);
  // Sums over the slabs in another order than one World's: to round-off (n eps for n ~ 600 terms).
  EXPECT_NEAR(kinetic, whole.kineticEnergy(), 1e-12 * whole.kineticEnergy());
  EXPECT_NEAR(elastic, whole.elasticEnergy(), 1e-12 * whole.elasticEnergy() + 1e-300);
  EXPECT_NEAR(inserted, whole.removal().inserted_mass_kg, 1e-12 * whole.removal().inserted_mass_kg);
  EXPECT_LE((onFloor - whole.wallForce(0)).norm(), 1e-12 * whole.wallForce(0).norm() + 1e-300);
  ::testing::Test::RecordProperty("stones_moved", std::to_string(moved));
  ::testing::Test::RecordProperty("contacts_moved", std::to_string(records));
  return {moved, records, removed, removedBeforeSplit};
}

// The scenes must make the decomposition work: stones move between slabs while touching.
TEST(DistributedWorld, StirredBedOnTwoSlabsBitIdenticalToOneWorld) {
  const Traffic t = runAgainstOneWorld(stirredBed, {0.045}, 1500);
  EXPECT_GE(t.moved, 10u);
  EXPECT_GE(t.records, 10u);
  EXPECT_GE(t.removed, 1u) << "the pushed stones should have left through the outlet";
}

// Split after 1000 steps, when pushed stones have left through the outlet and collisions have
// been counted: the slabs' logs, counts and inserted masses must still add up to one World's.
TEST(DistributedWorld, StirredBedSplitAfterItsStartAddsUp) {
  const Traffic t = runAgainstOneWorld(stirredBed, {0.03, 0.06}, 500, 1000);
  EXPECT_GE(t.removedBeforeSplit, 1u);
  EXPECT_GE(t.moved, 10u);
}

TEST(DistributedWorld, StirredBedOnThreeSlabsBitIdenticalToOneWorld) {
  const Traffic t = runAgainstOneWorld(stirredBed, {0.03, 0.06}, 1500);
  EXPECT_GE(t.moved, 10u);
  EXPECT_GE(t.records, 10u);
  EXPECT_GE(t.removed, 1u) << "the pushed stones should have left through the outlet";
}

// Without the moved contacts' history this one differs once the pairs cross a face (checked by
// leaving out World::replaceContactsOf in DistributedWorld::exchange).
TEST(DistributedWorld, StickingPairsOnThreeSlabsBitIdenticalToOneWorld) {
  const Traffic t = runAgainstOneWorld(stickingPairs, {0.03, 0.06}, 1500);
  EXPECT_EQ(t.moved, 8u);    // four stones through two faces
  EXPECT_EQ(t.records, 8u);  // each with its partner's contact
}

// A moved stone's contacts keep their history: take a touching pair's records away and bring
// them back, and the world goes on as if nothing happened; bring them back zeroed, and it does not.
TEST(DistributedWorld, ReplacedContactsCarryTheirHistory) {
  World a = stirredBed(), b = stirredBed(), c = stirredBed();
  for (int s = 0; s < 200; ++s) a.step(kDt), b.step(kDt), c.step(kDt);
  const std::int64_t id = a.particles().id[100];
  auto pairs = b.stoneContactsOf(id);
  auto walls = b.wallContactsOf(id);
  ASSERT_FALSE(pairs.empty());
  ASSERT_GT(pairs.front().state.tangentialSpring.norm(), 0.0);
  ASSERT_GT(pairs.front().state.rollingTorque.norm(), 0.0);  // the EPSD spring is history too
  b.replaceContactsOf({id}, pairs, walls);
  for (auto& r : pairs) r.state = {};
  for (auto& r : walls) r.state = {};
  c.replaceContactsOf({id}, pairs, walls);
  for (int s = 0; s < 50; ++s) a.step(kDt), b.step(kDt), c.step(kDt);
  EXPECT_EQ(a.particles().position, b.particles().position);
  EXPECT_EQ(a.particles().angularVelocity, b.particles().angularVelocity);
  EXPECT_NE(a.particles().position, c.particles().position);
}

// The coupling's pattern (coupling/unresolved/UnresolvedCoupling.cpp with dem_decomposition =
// "slabs"): every fluid step the whole World is split into slabs, they run the sub-steps with
// loads that depend on each owned stone's state, and joinSlabs makes the whole World again.
// Reference: one World run with the same loads, exactly: every per-stone array (forces, contact
// counts and the impulse of the loads, which moves with its stone, included), the touching
// contacts with their history, the outlet log in its order and the collision counts. Each cycle
// then continues from the joined World, so an error in it would grow.
void setLoads(World& w, const std::map<std::int64_t, Eigen::Vector3d>& push) {
  const Particles& p = w.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!w.isGhost(i)) w.setExternalForce(i, push.at(p.id[i]) - 0.5 * p.mass[i] * p.velocity[i], 1e-6 * p.angularVelocity[i]);
}

std::vector<StoneContactRecord> sortedPairs(const WorldState& s) {
  auto r = s.stoneContacts;
  std::sort(r.begin(), r.end(), [](const auto& a, const auto& b) { return std::pair(a.idA, a.idB) < std::pair(b.idA, b.idB); });
  return r;
}

std::vector<WallContactRecord> sortedWalls(const WorldState& s) {
  auto r = s.wallContacts;
  std::sort(r.begin(), r.end(), [](const auto& a, const auto& b) { return std::pair(a.id, a.wall) < std::pair(b.id, b.wall); });
  return r;
}

// The stones, the outlet log and the counts: what a mirror (World::importStones) holds.
void expectSameStones(const WorldState& a, const WorldState& b, int cycle) {
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.step, b.step);
  Particles::forEachArray(a.particles, [&](const char* name, const auto& array) {
    Particles::forEachArray(b.particles, [&](const char* other, const auto& reference) {
      if constexpr (std::is_same_v<decltype(array), decltype(reference)>) {
        if (std::string(name) == other) {
          EXPECT_TRUE(array == reference) << name << " after cycle " << cycle;
        }
      }
    });
  });
  ASSERT_EQ(a.removal.log.size(), b.removal.log.size()) << "cycle " << cycle;
  for (std::size_t k = 0; k < a.removal.log.size(); ++k) {
    EXPECT_EQ(a.removal.log[k].id, b.removal.log[k].id);
    EXPECT_EQ(a.removal.log[k].time_s, b.removal.log[k].time_s);
  }
  EXPECT_EQ(a.collisions.total, b.collisions.total);
  EXPECT_EQ(a.collisions.in_window, b.collisions.in_window);
  EXPECT_EQ(a.removal.inserted_mass_kg, b.removal.inserted_mass_kg);
}

WorldState stonesOf(const World& w) {
  WorldState s;
  s.time_s = w.time_s(), s.step = w.stepCount(), s.particles = w.particles();
  s.removal = w.removal(), s.collisions = w.collisions();
  return s;
}

void expectSameState(const World& joined, const World& one, int cycle) {
  const WorldState a = joined.exportState(), b = one.exportState();
  expectSameStones(a, b, cycle);
  const auto pa = sortedPairs(a), pb = sortedPairs(b);
  ASSERT_EQ(pa.size(), pb.size()) << "cycle " << cycle;
  for (std::size_t k = 0; k < pa.size(); ++k) {
    EXPECT_EQ(std::pair(pa[k].idA, pa[k].idB), std::pair(pb[k].idA, pb[k].idB));
    EXPECT_EQ(pa[k].state.tangentialSpring, pb[k].state.tangentialSpring);
    EXPECT_EQ(pa[k].state.rollingTorque, pb[k].state.rollingTorque);
  }
  const auto wa = sortedWalls(a), wb = sortedWalls(b);
  ASSERT_EQ(wa.size(), wb.size()) << "cycle " << cycle;
  for (std::size_t k = 0; k < wa.size(); ++k) EXPECT_EQ(wa[k].state.tangentialSpring, wb[k].state.tangentialSpring);
}

// 15 cycles of 100 steps of the stirred bed on 3 slabs against one World with the same loads.
// `persistent`: the slabs live on and are joined into a mirror every cycle (the coupling's
// pattern), with their contacts every fifth cycle; else the whole World is split every cycle and
// joined with the contacts. Returns the stones moved.
std::size_t joinEveryCycle(bool persistent) {
  World joined = stirredBed(), one = stirredBed();
  std::map<std::int64_t, Eigen::Vector3d> push;
  for (std::size_t i = 0; i < one.particles().size(); ++i) push[one.particles().id[i]] = one.particles().externalForce[i];
  const std::vector<double> faces{0.03, 0.06};
  const std::size_t n = faces.size() + 1;
  std::vector<World> worlds;
  std::vector<DistributedWorld> slabs;
  std::unique_ptr<ThreadSlabs> links;
  std::size_t moved = 0;
  for (int cycle = 0; cycle < 15; ++cycle) {
    one.clearExternalImpulse();
    for (int s = 0; s < 100; ++s) setLoads(one, push), one.step(kDt);
    if (!persistent || cycle == 0) {
      for (const auto& d : slabs) moved += d.traffic().moved;
      slabs.clear(), links = std::make_unique<ThreadSlabs>(int(n));
      joined.clearExternalImpulse();
      worlds.assign(n, joined);
      for (std::size_t k = 0; k < n; ++k)
        slabs.emplace_back(worlds[k], Slab{k == 0 ? -1.0 : faces[k - 1], k + 1 == n ? 1.0 : faces[k]}, 0.025,
                           links->end(int(k)));
    }
    const bool contacts = !persistent || cycle % 5 == 4;
    std::vector<std::vector<double>> pieces(n);
    std::vector<std::thread> ranks;
    for (std::size_t k = 0; k < n; ++k)
      ranks.emplace_back([&, k] {
        omp_set_num_threads(1);
        DistributedWorld& d = slabs[k];
        if (persistent) d.world().clearExternalImpulse();
        for (int s = 0; s < 100; ++s) setLoads(d.world(), push), d.step(kDt);
        pieces[n - 1 - k] = d.ownedPiece(contacts);  // any order of the pieces
      });
    for (auto& t : ranks) t.join();
    std::vector<double> all;
    for (const auto& p : pieces) all.insert(all.end(), p.begin(), p.end());
    joinSlabs(joined, all);
    EXPECT_EQ(joined.contactsKnown(), contacts);
    if (contacts) expectSameState(joined, one, cycle);
    else expectSameStones(stonesOf(joined), stonesOf(one), cycle);
    if (::testing::Test::HasFailure()) return 0;
  }
  for (const auto& d : slabs) moved += d.traffic().moved;
  EXPECT_GE(one.removal().log.size(), 1u) << "the pushed stones should have left through the outlet";
  EXPECT_GT(one.collisions().total, 0u);
  return moved;
}

TEST(DistributedWorld, SlabsSplitAndJoinedEveryCycleAreTheWholeWorld) { EXPECT_GE(joinEveryCycle(false), 10u); }

TEST(DistributedWorld, LastingSlabsMirroredEveryCycleAreTheWholeWorld) { EXPECT_GE(joinEveryCycle(true), 10u); }

// A mirror holds no contacts: stepping it or reading its contacts is refused, not wrong.
TEST(DistributedWorld, AMirrorRefusesWhatNeedsContacts) {
  World w = stirredBed();
  w.importStones(w.exportState());
  EXPECT_THROW(w.step(kDt), std::logic_error);
  EXPECT_THROW(w.exportState(), std::logic_error);
  EXPECT_THROW(w.elasticEnergy(), std::logic_error);
  EXPECT_THROW(w.contactCounts(), std::logic_error);
  World v = stirredBed();
  w.importState(v.exportState());
  EXPECT_NO_THROW(w.step(kDt));
}

TEST(DistributedWorld, RefusesAnInnerSlabThinnerThanTheHalo) {
  World w = stirredBed();
  ThreadSlabs links(3);
  try {
    DistributedWorld d(w, {0.03, 0.05}, 0.025, links.end(1));
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("below the halo"), std::string::npos) << e.what();
  }
}

TEST(DistributedWorld, ItsWorldsRefuseACheckpoint) {
  World w = stirredBed();
  ThreadSlabs links(2);
  DistributedWorld d(w, {-1.0, 0.045}, 0.025, links.end(0));
  EXPECT_THROW(d.world().exportState(), std::logic_error);
}

TEST(DistributedWorld, RefusesAHaloShorterThanTheContactReach) {
  World w = stirredBed();
  ThreadSlabs links(2);
  try {
    DistributedWorld d(w, {-1.0, 0.045}, 0.02, links.end(0));
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2 r_max + dem.neighbor_skin_m = 0.023"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ballast::dem::test
