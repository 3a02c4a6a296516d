#include "dem/World.h"
#include "dem/config/Parallel.h"

#include "dem/config/Validate.h"
#include "dem/contact/NormalHertz.h"
#include "dem/integrate/TimeStep.h"
#include "dem/integrate/VelocityVerlet.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace ballast::dem {

void WorldConfig::validate() const {
  requireInRange("dem.neighbor_skin_m", neighbor_skin_m, {0.0, 1.0, false, true});
  requireInRange("dem.time_step_safety", time_step_safety, {0.0, 1.0, false, true});
  requireInRange("dem.rolling.epsd_damping_ratio", rolling.epsd_damping_ratio, {0.0, 1.0});
  for (int a = 0; a < 3; ++a)
    requireInRange("dem.gravity_m_s2[" + std::to_string(a) + "]", gravity_m_s2[a], {-1e3, 1e3});
}

World::World(const WorldConfig& config, std::vector<Material> materials)
    : config_(config),
      pairs_(std::move(materials)),
      minRayleigh_s_(std::numeric_limits<double>::infinity()) {
  config_.validate();
}

void World::setPairProperties(int a, int b, const PairProperties& properties) {
  pairs_.set(a, b, properties);
}

int World::addWall(const Wall& wall) {
  wall.validate();
  pairs_.material(wall.material);  // throws on a bad index
  walls_.push_back(wall);
  contactsDirty_ = true;
  return static_cast<int>(walls_.size()) - 1;
}

std::int64_t World::addStone(const StoneSpec& s) {
  requireInRange("stone.radius_m", s.radius_m, {0.0, 10.0, false, true});
  const Material& m = pairs_.material(s.material);
  particles_.appendSphere(nextId_, s.radius_m, m.density_kg_m3, s.position_m, s.material);
  particles_.velocity.back() = s.velocity_m_s;
  particles_.angularVelocity.back() = s.angular_velocity_rad_s;
  appendGhostFlag(false);
  removal_.inserted_mass_kg += particles_.mass.back();
  minRayleigh_s_ = std::min(minRayleigh_s_, rayleighTime(particles_.size() - 1));
  contactsDirty_ = true;
  return nextId_++;
}

void World::setExternalForce(std::size_t i, const Eigen::Vector3d& force,
                             const Eigen::Vector3d& torque) {
  particles_.externalForce.at(i) = force;
  particles_.externalTorque.at(i) = torque;
}

void World::clearExternalImpulse() {
  std::fill(particles_.externalImpulse.begin(), particles_.externalImpulse.end(), Eigen::Vector3d::Zero());
}

void World::setVelocity(std::size_t i, const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  particles_.velocity.at(i) = v;
  particles_.angularVelocity.at(i) = w;
}

double World::rayleighTime(std::size_t i) const {
  const Material& m = pairs_.material(particles_.material[i]);
  return rayleighTimeStep(particles_.radius[i], m.density_kg_m3, m.shearModulus_Pa(),
                          m.poisson_ratio);
}

double World::stableTimeStep() const { return config_.time_step_safety * minRayleigh_s_; }

void World::step(double dt) {
  beginStep(dt);
  finishStep(dt);
}

void World::beginStep(double dt) {
  requireContacts("beginStep");
  requireStableTimeStep(dt, minRayleigh_s_, config_.time_step_safety);
  if (!forcesValid_) computeForces(dt);
  auto& p = particles_;
  for (std::size_t i = 0; i < p.size(); ++i) p.externalImpulse[i] += p.externalForce[i] * dt;
  verlet::kick(particles_, config_.gravity_m_s2, 0.5 * dt);
  verlet::drift(particles_, dt);
  time_ += dt;
  ++step_;
  removeOutflow();
}

void World::finishStep(double dt) {
  requireContacts("finishStep");
  computeForces(dt);
  verlet::kick(particles_, config_.gravity_m_s2, 0.5 * dt);
}

void World::removeOutflow() {
  const auto remove = removal_.collect(particles_, time_, ghost_);
  if (std::find(remove.begin(), remove.end(), 1) == remove.end()) return;
  eraseKeepingHistory(remove);
}

void World::eraseKeepingHistory(const std::vector<char>& remove) {
  const History stones = stoneHistory(), walls = wallHistory();  // keyed by id, not index
  particles_.eraseMarked(remove);
  eraseMarkedEntries(ghost_, remove);
  rebuildContacts(stones, walls);
}

void World::appendGhostFlag(bool ghost) { ghost_.push_back(ghost ? 1 : 0); }

// ---------------------------------------------------------------- decomposition

std::size_t World::addCopy(const StoneCopy& c, bool ghost) {
  requireInRange("stone.radius_m", c.radius_m, {0.0, 10.0, false, true});
  const Material& m = pairs_.material(c.material);  // throws on a bad index
  particles_.appendSphere(c.id, c.radius_m, m.density_kg_m3, c.position_m, c.material);
  const std::size_t i = particles_.size() - 1;
  particles_.mass[i] = c.mass_kg;  // the owner's values, bit for bit
  particles_.inertia[i] = c.inertia_kg_m2;
  overwriteMotion(i, c);
  adoptLoads(i, c);
  appendGhostFlag(ghost);
  minRayleigh_s_ = std::min(minRayleigh_s_, rayleighTime(i));
  contactsDirty_ = true;
  return i;
}

StoneCopy World::copyOf(std::size_t i) const {
  const auto& p = particles_;
  return {p.id[i],       p.radius[i],         p.mass[i],          p.inertia[i],        p.position[i], p.velocity[i],
          p.angularVelocity[i], p.orientation[i], p.material[i], p.externalForce[i], p.externalTorque[i],
          p.externalImpulse[i]};
}

void World::overwriteMotion(std::size_t i, const StoneCopy& owner) {
  particles_.position[i] = owner.position_m;
  particles_.velocity[i] = owner.velocity_m_s;
  particles_.angularVelocity[i] = owner.angular_velocity_rad_s;
  particles_.orientation[i] = owner.orientation;
}

void World::adoptLoads(std::size_t i, const StoneCopy& owner) {
  setExternalForce(i, owner.external_force_N, owner.external_torque_Nm);
  particles_.externalImpulse[i] = owner.external_impulse_Ns;
}

void World::eraseStones(const std::vector<char>& remove) {
  requireContacts("eraseStones");
  if (remove.size() != particles_.size()) throw std::invalid_argument("World::eraseStones: one mark per stone");
  if (std::find(remove.begin(), remove.end(), 1) != remove.end()) eraseKeepingHistory(remove);
}

void World::splitBookkeeping(double insertedMass_kg, bool keepsPast) {
  removal_.inserted_mass_kg = insertedMass_kg;
  if (keepsPast) return;
  removal_.log.clear();
  collisions_.total = collisions_.in_window = 0;
}

std::vector<StoneContactRecord> World::touchingStoneContacts() const {
  requireContacts("touchingStoneContacts");
  std::vector<StoneContactRecord> r;
  for (const auto& s : stonePairs_)
    if (s.touching) r.push_back({key(s).first, key(s).second, s.state});
  return r;
}

std::vector<WallContactRecord> World::touchingWallContacts() const {
  requireContacts("touchingWallContacts");
  std::vector<WallContactRecord> r;
  for (const auto& s : wallSlots_)
    if (s.touching) r.push_back({particles_.id[s.stone], s.wall, s.state});
  return r;
}

std::vector<StoneContactRecord> World::stoneContactsOf(std::int64_t id) const {
  auto r = touchingStoneContacts();
  std::erase_if(r, [id](const StoneContactRecord& c) { return c.idA != id && c.idB != id; });
  return r;
}

std::vector<WallContactRecord> World::wallContactsOf(std::int64_t id) const {
  auto r = touchingWallContacts();
  std::erase_if(r, [id](const WallContactRecord& c) { return c.id != id; });
  return r;
}

void World::replaceContactsOf(const std::vector<std::int64_t>& ids, const std::vector<StoneContactRecord>& stones,
                              const std::vector<WallContactRecord>& walls) {
  requireContacts("replaceContactsOf");
  const auto listed = [&](std::int64_t id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); };
  History pairHistory = stoneHistory(), wallHist = wallHistory();
  std::erase_if(pairHistory, [&](const auto& e) { return listed(e.first.first) || listed(e.first.second); });
  std::erase_if(wallHist, [&](const auto& e) { return listed(e.first.first); });
  for (const auto& c : stones) pairHistory[ContactKey{c.idA, c.idB}] = c.state;
  for (const auto& c : walls) wallHist[ContactKey{c.id, c.wall}] = c.state;
  requirePairsSet();
  rebuildContacts(pairHistory, wallHist);
}

// ---------------------------------------------------------------- contacts

ContactKey World::key(const StonePairSlot& s) const {
  return {particles_.id[s.pair.i], particles_.id[s.pair.j]};  // i has the lower id (rebuildContacts)
}

ContactKey World::key(const WallSlot& s) const { return {particles_.id[s.stone], s.wall}; }

World::History World::stoneHistory() const {
  History h;
  for (const auto& s : stonePairs_)
    if (s.touching) h.emplace(key(s), s.state);
  return h;
}

World::History World::wallHistory() const {
  History h;
  for (const auto& s : wallSlots_)
    if (s.touching) h.emplace(key(s), s.state);
  return h;
}

bool World::neighborsStale() const {
  if (contactsDirty_) return true;
  const double limit = 0.25 * config_.neighbor_skin_m * config_.neighbor_skin_m;
  const long n = static_cast<long>(particles_.size());
  double worst = 0.0;
#pragma omp parallel for reduction(max : worst) if (n >= kMinParallelLoop)
  for (long i = 0; i < n; ++i)
    worst = std::max(worst, (particles_.position[i] - positionsAtRebuild_[i]).squaredNorm());
  return worst > limit;
}

void World::rebuildContacts(const History& history, const History& wallHistory) {
  const auto& p = particles_;
  // Each pair is evaluated from its lower id and the slots are in the order of their ids, so that
  // every stone sums its contacts in the order of its partners' ids, whatever the stones' indices:
  // the same sums on any rank of a decomposition (and, since ids grow with index in one World,
  // the same order findCandidatePairs gives).
  std::vector<ParticlePair> candidates = findCandidatePairs(p.position, p.radius, config_.neighbor_skin_m);
  for (auto& c : candidates)
    if (p.id[c.i] > p.id[c.j]) std::swap(c.i, c.j);
  std::sort(candidates.begin(), candidates.end(), [&](const ParticlePair& a, const ParticlePair& b) {
    return std::pair(p.id[a.i], p.id[a.j]) < std::pair(p.id[b.i], p.id[b.j]);
  });
  std::vector<StonePairSlot> pairs;
  for (const auto& pair : candidates) {
    StonePairSlot slot{pair, {}, false, false, {}};
    if (auto it = history.find(key(slot)); it != history.end()) {
      slot.state = it->second;
      slot.touching = true;
    }
    pairs.push_back(slot);
  }
  std::vector<WallSlot> walls;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      if (walls_[w].distance(p.position[i]) - p.radius[i] >= config_.neighbor_skin_m) continue;
      WallSlot slot{static_cast<int>(i), static_cast<int>(w), {}, false, {}};
      if (auto it = wallHistory.find(key(slot)); it != wallHistory.end()) {
        slot.state = it->second;
        slot.touching = true;
      }
      walls.push_back(slot);
    }
  stonePairs_ = std::move(pairs);
  wallSlots_ = std::move(walls);
  positionsAtRebuild_ = p.position;
  contactsDirty_ = false;
}

World::Touch World::touch(const StonePairSlot& s) const {
  const Eigen::Vector3d d = particles_.position[s.pair.i] - particles_.position[s.pair.j];
  const double distance = d.norm();
  const double overlap = particles_.radius[s.pair.i] + particles_.radius[s.pair.j] - distance;
  return {overlap > 0.0 ? Eigen::Vector3d(d / distance) : Eigen::Vector3d::Zero(), overlap};
}

World::Touch World::touch(const WallSlot& s) const {
  const Eigen::Vector3d& x = particles_.position[s.stone];
  const Wall& wall = walls_[s.wall];
  return {wall.normalTowards(x), particles_.radius[s.stone] - wall.distance(x)};
}

void World::evaluateStonePairs(double dt) {
  const auto& p = particles_;
  const long n = static_cast<long>(stonePairs_.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallelLoop)
  for (long k = 0; k < n; ++k) {
    auto& s = stonePairs_[k];
    const Touch t = touch(s);
    s.started = t.overlap > 0.0 && !s.touching;
    s.touching = t.overlap > 0.0;
    if (!s.touching) {
      s.state = {};
      continue;
    }
    const int i = s.pair.i, j = s.pair.j;
    const double ri = p.radius[i], rj = p.radius[j], mi = p.mass[i], mj = p.mass[j];
    const ContactKinematics kin{
        t.normal, t.overlap, ri * rj / (ri + rj), mi * mj / (mi + mj),
        ri - 0.5 * t.overlap, rj - 0.5 * t.overlap, p.velocity[i] - p.velocity[j],
        p.angularVelocity[i], p.angularVelocity[j],
        // I_r = [1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2)]^-1   (Ai et al. 2011)
        1.0 / (1.0 / (p.inertia[i] + mi * ri * ri) + 1.0 / (p.inertia[j] + mj * rj * rj))};
    s.result = evaluateHertzMindlin(kin, pairs_.coefficients(p.material[i], p.material[j]),
                                    config_.rolling, s.state, dt);
  }
}

void World::evaluateWallContacts(double dt) {
  const auto& p = particles_;
  const long n = static_cast<long>(wallSlots_.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallelLoop)
  for (long k = 0; k < n; ++k) {
    auto& s = wallSlots_[k];
    const Touch t = touch(s);
    s.touching = t.overlap > 0.0;
    if (!s.touching) {
      s.state = {};
      continue;
    }
    const int i = s.stone;
    const double r = p.radius[i];
    const ContactKinematics kin{t.normal,        t.overlap,
                                walls_[s.wall].effectiveRadius(r),
                                p.mass[i],       r - t.overlap,
                                0.0,             p.velocity[i],
                                p.angularVelocity[i], Eigen::Vector3d::Zero(),
                                p.inertia[i] + p.mass[i] * r * r};
    s.result = evaluateHertzMindlin(kin, pairs_.coefficients(p.material[i], walls_[s.wall].material),
                                    config_.rolling, s.state, dt);
  }
}

// Serial sum in the fixed slot order: bit-identical results for any number of threads.
void World::accumulate() {
  auto& p = particles_;
  std::fill(p.force.begin(), p.force.end(), Eigen::Vector3d::Zero());
  std::fill(p.torque.begin(), p.torque.end(), Eigen::Vector3d::Zero());
  std::fill(p.contactCount.begin(), p.contactCount.end(), 0);
  std::uint64_t started = 0;
  for (const auto& s : stonePairs_) {
    if (!s.touching) continue;
    const int i = s.pair.i, j = s.pair.j;
    p.force[i] += s.result.forceOnI;
    p.force[j] -= s.result.forceOnI;
    p.torque[i] += s.result.torqueOnI;
    p.torque[j] += s.result.torqueOnJ;
    ++p.contactCount[i];
    ++p.contactCount[j];
    started += s.started && !ghost_[i] ? 1 : 0;  // counted where the lower id is owned
  }
  for (const auto& s : wallSlots_) {
    if (!s.touching) continue;
    p.force[s.stone] += s.result.forceOnI;
    p.torque[s.stone] += s.result.torqueOnI;
    ++p.contactCount[s.stone];
  }
  collisions_.record(started);
}

void World::requirePairsSet() const {
  std::vector<char> used(static_cast<std::size_t>(pairs_.materialCount()), 0);
  for (auto m : particles_.material) used[static_cast<std::size_t>(m)] = 1;
  for (int a = 0; a < pairs_.materialCount(); ++a) {
    if (!used[static_cast<std::size_t>(a)]) continue;
    for (int b = 0; b < pairs_.materialCount(); ++b)
      if (used[static_cast<std::size_t>(b)]) pairs_.coefficients(a, b);
    for (const auto& w : walls_) pairs_.coefficients(a, w.material);
  }
}

void World::computeForces(double dt) {
  if (neighborsStale()) {
    requirePairsSet();  // throw here, never inside the OpenMP loops
    rebuildContacts(stoneHistory(), wallHistory());
  }
  evaluateStonePairs(dt);
  evaluateWallContacts(dt);
  accumulate();
  forcesValid_ = true;
}

// ---------------------------------------------------------------- diagnostics

double World::kineticEnergy() const {
  const auto& p = particles_;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!ghost_[i])
      e += 0.5 * p.mass[i] * p.velocity[i].squaredNorm() + 0.5 * p.inertia[i] * p.angularVelocity[i].squaredNorm();
  return e;
}

double World::elasticEnergy() const {
  requireContacts("elasticEnergy");
  const auto& p = particles_;
  double e = 0.0;
  for (const auto& s : stonePairs_) {
    const Touch t = touch(s);
    if (t.overlap <= 0.0 || ghost_[s.pair.i]) continue;  // counted where the lower id is owned
    const int i = s.pair.i, j = s.pair.j;
    const double rStar = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
    e += hertz::energy(pairs_.coefficients(p.material[i], p.material[j]).effectiveYoungs_Pa, rStar,
                       t.overlap);
  }
  for (const auto& s : wallSlots_) {
    const Touch t = touch(s);
    if (t.overlap <= 0.0 || ghost_[s.stone]) continue;
    const Wall& w = walls_[s.wall];
    e += hertz::energy(pairs_.coefficients(p.material[s.stone], w.material).effectiveYoungs_Pa,
                       w.effectiveRadius(p.radius[s.stone]), t.overlap);
  }
  return e;
}

Eigen::Vector3d World::wallForce(int wall) const {
  requireContacts("wallForce");
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const auto& s : wallSlots_)
    if (s.touching && s.wall == wall && !ghost_[s.stone]) f -= s.result.forceOnI;
  return f;
}

World::ContactCounts World::contactCounts() const {
  requireContacts("contactCounts");
  ContactCounts c{0, 0, 0, 0};
  for (const auto& s : stonePairs_)
    if (!ghost_[s.pair.i]) ++c.candidatePairs, c.touchingPairs += s.touching ? 1 : 0;
  for (const auto& s : wallSlots_)
    if (!ghost_[s.stone]) ++c.candidateWall, c.touchingWall += s.touching ? 1 : 0;
  return c;
}

// ---------------------------------------------------------------- checkpoint

WorldState World::exportState() const {
  if (std::find(ghost_.begin(), ghost_.end(), 1) != ghost_.end())
    throw std::logic_error("World::exportState: this World holds ghosts of a decomposition (dem/parallel/DistributedWorld.h), "
                           "whose checkpoint is not built");
  WorldState st;
  st.time_s = time_;
  st.step = step_;
  st.next_id = nextId_;
  st.forces_valid = forcesValid_;
  st.particles = particles_;
  st.stoneContacts = touchingStoneContacts();
  st.wallContacts = touchingWallContacts();
  st.collisions = collisions_;
  st.removal = removal_;
  return st;
}

void World::importStones(const WorldState& st) {
  time_ = st.time_s;
  step_ = st.step;
  nextId_ = st.next_id;
  forcesValid_ = st.forces_valid;
  particles_ = st.particles;
  ghost_.assign(particles_.size(), 0);
  collisions_ = st.collisions;
  removal_ = st.removal;
  minRayleigh_s_ = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < particles_.size(); ++i)
    minRayleigh_s_ = std::min(minRayleigh_s_, rayleighTime(i));
  stonePairs_.clear();
  wallSlots_.clear();
  contactsKnown_ = false;
}

void World::importState(const WorldState& st) {
  importStones(st);
  contactsKnown_ = true;
  History stones, walls;
  for (const auto& c : st.stoneContacts) stones.emplace(ContactKey{c.idA, c.idB}, c.state);
  for (const auto& c : st.wallContacts) walls.emplace(ContactKey{c.id, c.wall}, c.state);
  requirePairsSet();
  rebuildContacts(stones, walls);
}

void World::requireContacts(const char* what) const {
  if (!contactsKnown_)
    throw std::logic_error(std::string("World::") + what + ": this World mirrors stones integrated elsewhere "
                           "(importStones) and holds no contacts; importState first");
}

}  // namespace ballast::dem
