#include "dem/parallel/DistributedWorld.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace ballast::dem {
namespace {

// A message to one neighbour, doubles only (ids, counts and wall indices are exact below 2^53):
//   [ghost count, ghosts..., moving count, (stone, pair count, pairs..., wall count, walls...)...]
// a stone 27 values (StoneCopy in declaration order, the quaternion as w x y z), a contact 8.
constexpr std::size_t kStoneValues = 27, kContactValues = 8;

struct Message {
  std::vector<double> ghosts, moving;
  std::size_t ghostCount = 0, movingCount = 0;
  std::vector<double> joined() const {
    std::vector<double> m{double(ghostCount)};
    m.insert(m.end(), ghosts.begin(), ghosts.end());
    m.push_back(double(movingCount));
    m.insert(m.end(), moving.begin(), moving.end());
    return m;
  }
};

void put(std::vector<double>& m, const Eigen::Vector3d& v) { m.insert(m.end(), {v.x(), v.y(), v.z()}); }

void put(std::vector<double>& m, double v) { m.push_back(v); }
void put(std::vector<double>& m, std::int64_t v) { m.push_back(double(v)); }
void put(std::vector<double>& m, std::int32_t v) { m.push_back(double(v)); }
void put(std::vector<double>& m, const Eigen::Quaterniond& q) { m.insert(m.end(), {q.w(), q.x(), q.y(), q.z()}); }

void put(std::vector<double>& m, const StoneCopy& s) {
  m.insert(m.end(), {double(s.id), s.radius_m, s.mass_kg, s.inertia_kg_m2});
  put(m, s.position_m);
  put(m, s.velocity_m_s);
  put(m, s.angular_velocity_rad_s);
  put(m, s.orientation);
  m.push_back(double(s.material));
  put(m, s.external_force_N);
  put(m, s.external_torque_Nm);
  put(m, s.external_impulse_Ns);
}

void put(std::vector<double>& m, std::int64_t a, std::int64_t b, const ContactState& c) {
  m.insert(m.end(), {double(a), double(b)});
  put(m, c.tangentialSpring);
  put(m, c.rollingTorque);
}

// A list of contact records: its count, then (the two keys, the history) each.
void put(std::vector<double>& m, const std::vector<StoneContactRecord>& records) {
  m.push_back(double(records.size()));
  for (const auto& c : records) put(m, c.idA, c.idB, c.state);
}

void put(std::vector<double>& m, const std::vector<WallContactRecord>& records) {
  m.push_back(double(records.size()));
  for (const auto& c : records) put(m, c.id, c.wall, c.state);
}

class Reader {
 public:
  explicit Reader(const std::vector<double>& m, std::size_t at = 0) : m_(m), k_(at) {}
  double next() {
    if (k_ >= m_.size()) throw std::runtime_error("DistributedWorld: a slab's message ended early");
    return m_[k_++];
  }
  // A count of items of at least `itemSize` values each, checked against what is left.
  std::size_t count(std::size_t itemSize) {
    const double n = next();
    if (!(n >= 0.0 && n == std::floor(n) && n * double(itemSize) <= double(m_.size() - k_)))
      throw std::runtime_error("DistributedWorld: a slab's message holds a bad count " + std::to_string(n));
    return std::size_t(n);
  }
  Eigen::Vector3d vector() {
    const double x = next(), y = next(), z = next();
    return {x, y, z};
  }
  StoneCopy stone() {
    StoneCopy s;
    s.id = std::int64_t(next());
    s.radius_m = next(), s.mass_kg = next(), s.inertia_kg_m2 = next();
    s.position_m = vector(), s.velocity_m_s = vector(), s.angular_velocity_rad_s = vector();
    read(s.orientation);
    s.material = std::int32_t(next());
    s.external_force_N = vector(), s.external_torque_Nm = vector(), s.external_impulse_Ns = vector();
    return s;
  }
  ContactState contact() {
    ContactState c;
    c.tangentialSpring = vector();
    c.rollingTorque = vector();
    return c;
  }
  // A list put(m, records) wrote, appended to `out`.
  void read(std::vector<StoneContactRecord>& out) {
    for (std::size_t n = count(kContactValues); n > 0; --n) {
      const auto a = std::int64_t(next()), b = std::int64_t(next());
      out.push_back({a, b, contact()});
    }
  }
  void read(std::vector<WallContactRecord>& out) {
    for (std::size_t n = count(kContactValues); n > 0; --n) {
      const auto id = std::int64_t(next());
      const auto wall = std::int32_t(next());
      out.push_back({id, wall, contact()});
    }
  }
  bool done() const { return k_ == m_.size(); }
  // Passes over n values (checked) and returns where they start.
  std::size_t skip(std::size_t n) {
    if (n > m_.size() - k_) throw std::runtime_error("DistributedWorld: a slab's message ended early");
    k_ += n;
    return k_ - n;
  }
  void read(double& v) { v = next(); }
  void read(std::int64_t& v) { v = std::int64_t(next()); }
  void read(std::int32_t& v) { v = std::int32_t(next()); }
  void read(Eigen::Vector3d& v) { v = vector(); }
  void read(Eigen::Quaterniond& q) {
    const double w = next(), x = next(), y = next(), z = next();
    q = Eigen::Quaterniond(w, x, y, z);
  }

 private:
  const std::vector<double>& m_;
  std::size_t k_;
};

// What both neighbours sent this step.
struct Arrivals {
  std::vector<StoneCopy> ghosts, moving;
  std::vector<StoneContactRecord> pairs;
  std::vector<WallContactRecord> walls;

  void read(const std::vector<double>& message) {
    if (message.empty()) return;  // no neighbour on that side
    Reader r(message);
    for (std::size_t n = r.count(kStoneValues); n > 0; --n) ghosts.push_back(r.stone());
    for (std::size_t n = r.count(kStoneValues); n > 0; --n) {
      moving.push_back(r.stone());
      r.read(pairs);
      r.read(walls);
    }
    if (!r.done()) throw std::runtime_error("DistributedWorld: a neighbour's message is longer than its counts");
  }
};

// Stone i as a ghost for each neighbour within the halo of whose face it lies.
void copyNearFaces(const World& w, std::size_t i, const Slab& slab, double halo_m, bool below, bool above, Message (&to)[2]) {
  const double z = w.particles().position[i].z();
  for (int side : {0, 1}) {
    const bool near = side == 0 ? below && z < slab.zLow_m + halo_m : above && z >= slab.zHigh_m - halo_m;
    if (!near) continue;
    put(to[side].ghosts, w.copyOf(i));
    ++to[side].ghostCount;
  }
}

// Sends both messages and reads what the neighbours sent.
Arrivals swap(SlabExchange& neighbours, const Message (&to)[2]) {
  std::vector<double> fromBelow, fromAbove;
  neighbours.exchange(to[0].joined(), to[1].joined(), fromBelow, fromAbove);
  Arrivals in;
  in.read(fromBelow);
  in.read(fromAbove);
  return in;
}

// Values of one stone's row in a piece: every per-stone array of Particles, in forEachArray's order.
template <class T>
constexpr std::size_t valuesOf() {
  if constexpr (std::is_same_v<T, Eigen::Vector3d>) return 3;
  else if constexpr (std::is_same_v<T, Eigen::Quaterniond>) return 4;
  else return 1;
}

std::size_t rowValues() {
  Particles none;
  std::size_t n = 0;
  Particles::forEachArray(none, [&](const char*, const auto& a) { n += valuesOf<typename std::decay_t<decltype(a)>::value_type>(); });
  return n;
}

}  // namespace

DistributedWorld::DistributedWorld(World& world, Slab slab, double halo_m, std::shared_ptr<SlabExchange> neighbours)
    : world_(world), slab_(slab), halo_m_(halo_m), neighbours_(std::move(neighbours)) {
  if (!(slab.zLow_m < slab.zHigh_m))
    throw std::invalid_argument("DistributedWorld: slab [" + std::to_string(slab.zLow_m) + ", " +
                                std::to_string(slab.zHigh_m) + ") m is empty");
  const Particles& p = world_.particles();
  double rMax = 0.0;
  for (double r : p.radius) rMax = std::max(rMax, r);
  const double reach = 2.0 * rMax + world_.config().neighbor_skin_m;
  if (!(halo_m >= reach))
    throw std::invalid_argument("DistributedWorld: halo " + std::to_string(halo_m) +
                                " m is below 2 r_max + dem.neighbor_skin_m = " + std::to_string(reach) + " m");
  const bool inner = neighbours_->linked(SlabExchange::Below) && neighbours_->linked(SlabExchange::Above);
  if (inner && slab.zHigh_m - slab.zLow_m < halo_m)
    throw std::invalid_argument("DistributedWorld: slab " + std::to_string(slab.zHigh_m - slab.zLow_m) +
                                " m thick, below the halo " + std::to_string(halo_m) + " m");
  std::vector<char> drop(p.size(), 0);
  double owned_kg = 0.0, present_kg = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double z = p.position[i].z();
    const bool nearBelow = neighbours_->linked(SlabExchange::Below) && z < slab_.zLow_m && z >= slab_.zLow_m - halo_m_;
    const bool nearAbove = neighbours_->linked(SlabExchange::Above) && z >= slab_.zHigh_m && z < slab_.zHigh_m + halo_m_;
    world_.setGhost(i, !owns(z));
    drop[i] = !owns(z) && !nearBelow && !nearAbove;
    present_kg += p.mass[i];
    owned_kg += owns(z) ? p.mass[i] : 0.0;
  }
  // The lowest slab keeps what the whole World logged before the split (and the inserted mass of
  // the stones that left by then), so that the slabs add up to it.
  const bool lowest = !neighbours_->linked(SlabExchange::Below);
  world_.splitBookkeeping(owned_kg + (lowest ? world_.removal().inserted_mass_kg - present_kg : 0.0), lowest);
  world_.eraseStones(drop);
  markReported();
}

void DistributedWorld::markReported() {
  logReported_ = world_.removal().log.size();
  collisionsReported_ = world_.collisions().total;
  windowReported_ = world_.collisions().in_window;
}

bool DistributedWorld::owns(double z) const {
  return (z >= slab_.zLow_m || !neighbours_->linked(SlabExchange::Below)) &&
         (z < slab_.zHigh_m || !neighbours_->linked(SlabExchange::Above));
}

std::size_t DistributedWorld::ownedCount() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < world_.particles().size(); ++i) n += world_.isGhost(i) ? 0 : 1;
  return n;
}

void DistributedWorld::step(double dt_s) {
  world_.beginStep(dt_s);
  exchange();
  world_.finishStep(dt_s);
}

// Between the drift and the forces: stones that left the slab go to their new owner with their
// contacts; the others near a face go to that neighbour as ghosts; then this slab's ghosts become
// what its neighbours sent (plus the stones that just left, which stay here as ghosts until their
// new owner sends them).
void DistributedWorld::exchange() {
  const Particles& p = world_.particles();
  const bool below = neighbours_->linked(SlabExchange::Below), above = neighbours_->linked(SlabExchange::Above);
  Message to[2];
  std::unordered_set<std::int64_t> keep;  // ghosts to keep after this exchange
  std::vector<std::size_t> leaving;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (world_.isGhost(i)) continue;
    const double z = p.position[i].z();
    const int moveTo = below && z < slab_.zLow_m ? 0 : above && z >= slab_.zHigh_m ? 1 : -1;
    if (moveTo >= 0) {
      Message& m = to[moveTo];
      put(m.moving, world_.copyOf(i));
      put(m.moving, world_.stoneContactsOf(p.id[i]));
      put(m.moving, world_.wallContactsOf(p.id[i]));
      ++m.movingCount;
      leaving.push_back(i);
      keep.insert(p.id[i]);
      continue;
    }
    copyNearFaces(world_, i, slab_, halo_m_, below, above, to);
  }
  const Arrivals in = swap(*neighbours_, to);

  for (std::size_t i : leaving) world_.setGhost(i, true);
  for (const auto& s : in.ghosts) keep.insert(s.id);
  for (const auto& s : in.moving) keep.insert(s.id);
  std::vector<char> drop(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) drop[i] = world_.isGhost(i) && !keep.count(p.id[i]);
  world_.eraseStones(drop);

  std::unordered_map<std::int64_t, std::size_t> index;
  for (std::size_t i = 0; i < p.size(); ++i) index.emplace(p.id[i], i);
  // The index of this slab's ghost of a stone a neighbour sent, or none; a neighbour's stone is
  // never owned here too.
  const auto ghostOf = [&](const StoneCopy& s) -> std::optional<std::size_t> {
    const auto it = index.find(s.id);
    if (it == index.end()) return std::nullopt;
    if (!world_.isGhost(it->second))
      throw std::logic_error("DistributedWorld: stone " + std::to_string(s.id) + " is owned by two slabs");
    return it->second;
  };
  for (const auto& s : in.ghosts) {
    if (const auto i = ghostOf(s)) {
      world_.overwriteMotion(*i, s);
    } else {
      index.emplace(s.id, world_.addCopy(s, true));
      ++traffic_.ghostsAdded;
    }
  }
  if (in.moving.empty()) return;
  std::vector<std::int64_t> ids;
  for (const auto& s : in.moving) {
    // A stone moves at most a fraction of a cell per step: one that arrives without having been a
    // ghost here crossed the whole halo in one step.
    const auto i = ghostOf(s);
    if (!i)
      throw std::logic_error("DistributedWorld: stone " + std::to_string(s.id) + " moved in without being a ghost here "
                             "(it crossed the halo of " + std::to_string(halo_m_) + " m in one step)");
    world_.overwriteMotion(*i, s);
    world_.adoptLoads(*i, s);
    world_.setGhost(*i, false);
    ids.push_back(s.id);
  }
  world_.replaceContactsOf(ids, in.pairs, in.walls);
  traffic_.moved += in.moving.size();
  traffic_.contactRecords += in.pairs.size() + in.walls.size();
}

void DistributedWorld::refreshGhosts() {
  const Particles& p = world_.particles();
  const bool below = neighbours_->linked(SlabExchange::Below), above = neighbours_->linked(SlabExchange::Above);
  Message to[2];
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!world_.isGhost(i)) copyNearFaces(world_, i, slab_, halo_m_, below, above, to);
  const Arrivals in = swap(*neighbours_, to);
  std::unordered_map<std::int64_t, std::size_t> index;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (world_.isGhost(i)) index.emplace(p.id[i], i);
  // A stone sent but not held here moved into the neighbour from its far side in this step: it is
  // at least an inner slab (>= the halo) away from this slab's stones, and nothing here reads it.
  for (const auto& s : in.ghosts)
    if (const auto it = index.find(s.id); it != index.end()) world_.overwriteMotion(it->second, s);
}

// [time, step, next id, contacts (0/1), started collisions since the last piece (total, in the
//  window), stone count, rows..., (pair count, (idA, idB, contact)..., wall count,
//  (id, wall, contact)...: with contacts), log count, (time, id, mass)...]
std::vector<double> DistributedWorld::ownedPiece(bool contacts) {
  const Particles& p = world_.particles();
  std::vector<double> m{world_.time_s(), double(world_.stepCount()), double(world_.nextId()), contacts ? 1.0 : 0.0,
                        double(world_.collisions().total - collisionsReported_),
                        double(world_.collisions().in_window - windowReported_), double(ownedCount())};
  std::unordered_set<std::int64_t> owned;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (world_.isGhost(i)) continue;
    owned.insert(p.id[i]);
    Particles::forEachArray(p, [&](const char*, const auto& a) { put(m, a[i]); });
  }
  if (contacts) {
    std::vector<StoneContactRecord> pairs = world_.touchingStoneContacts();
    std::erase_if(pairs, [&](const StoneContactRecord& c) { return !owned.count(c.idA); });  // evaluated from the lower id
    put(m, pairs);
    std::vector<WallContactRecord> walls = world_.touchingWallContacts();
    std::erase_if(walls, [&](const WallContactRecord& c) { return !owned.count(c.id); });
    put(m, walls);
  }
  const auto& log = world_.removal().log;
  m.push_back(double(log.size() - logReported_));
  for (std::size_t k = logReported_; k < log.size(); ++k) m.insert(m.end(), {log[k].time_s, double(log[k].id), log[k].mass_kg});
  markReported();
  return m;
}

void joinSlabs(World& whole, const std::vector<double>& pieces) {
  if (pieces.empty()) throw std::invalid_argument("joinSlabs: no piece to join");
  const std::vector<std::int64_t>& ids = whole.particles().id;
  if (!std::is_sorted(ids.begin(), ids.end()))
    throw std::logic_error("joinSlabs: the whole World's stones are not in id order");
  WorldState st;
  st.collisions = whole.collisions();
  st.removal = whole.removal();
  st.forces_valid = true;
  const std::size_t row = rowValues();
  std::vector<std::size_t> rows;  // where each stone's row starts in `pieces`
  std::vector<RemovalRecord> logged;
  Reader r(pieces);
  bool contacts = true;
  for (bool first = true; !r.done(); first = false) {
    const double time = r.next(), step = r.next(), nextId = r.next();
    const bool withContacts = r.next() != 0.0;
    if (first) st.time_s = time, st.step = std::uint64_t(step), st.next_id = std::int64_t(nextId), contacts = withContacts;
    else if (time != st.time_s || std::uint64_t(step) != st.step || withContacts != contacts)
      throw std::runtime_error("joinSlabs: the slabs' pieces are of different steps or kinds");
    st.collisions.total += std::uint64_t(r.next());
    st.collisions.in_window += std::uint64_t(r.next());
    for (std::size_t n = r.count(row); n > 0; --n) rows.push_back(r.skip(row));
    if (contacts) r.read(st.stoneContacts), r.read(st.wallContacts);
    for (std::size_t n = r.count(3); n > 0; --n) {
      const double t = r.next();
      const auto id = std::int64_t(r.next());
      logged.push_back({t, id, r.next()});
    }
  }
  // A row starts with the id (forEachArray's first array).
  std::sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) { return pieces[a] < pieces[b]; });
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k > 0 && pieces[rows[k]] == pieces[rows[k - 1]])
      throw std::logic_error("joinSlabs: stone " + std::to_string(std::int64_t(pieces[rows[k]])) + " is in two pieces");
    Reader row(pieces, rows[k]);
    Particles::forEachArray(st.particles, [&](const char*, auto& a) { row.read(a.emplace_back()); });
  }
  // One World logs the stones of one step in index order, which is id order.
  std::stable_sort(logged.begin(), logged.end(), [](const RemovalRecord& a, const RemovalRecord& b) {
    return a.time_s < b.time_s || (a.time_s == b.time_s && a.id < b.id);
  });
  st.removal.log.insert(st.removal.log.end(), logged.begin(), logged.end());
  if (contacts) whole.importState(st);
  else whole.importStones(st);
}

}  // namespace ballast::dem
