#pragma once
// Structure-of-arrays storage of spherical stones. Index i addresses the same stone in every
// array; `id` is the persistent identity (indices change when stones are removed).
#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace ballast::dem {

// Removes the entries with remove[i] != 0 from a per-stone array, keeping the order of the others.
template <class T, class A>
void eraseMarkedEntries(std::vector<T, A>& array, const std::vector<char>& remove) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < array.size(); ++i)
    if (!remove[i]) array[kept++] = array[i];
  array.resize(kept);
}

struct Particles {
  std::vector<std::int64_t> id;
  std::vector<double> radius;                      // m
  std::vector<double> mass;                        // kg
  std::vector<double> inertia;                     // kg m^2, solid sphere 2/5 m r^2
  std::vector<Eigen::Vector3d> position;           // m
  std::vector<Eigen::Vector3d> velocity;           // m/s
  std::vector<Eigen::Vector3d> angularVelocity;    // rad/s
  std::vector<Eigen::Quaterniond> orientation;     // body to world
  std::vector<std::int32_t> material;              // index into the World's materials
  std::vector<Eigen::Vector3d> force;              // N, sum of contact forces (last evaluation)
  std::vector<Eigen::Vector3d> torque;             // N m, sum of contact torques
  std::vector<Eigen::Vector3d> externalForce;      // N, set by the fluid coupling, persists
  std::vector<Eigen::Vector3d> externalTorque;     // N m, set by the fluid coupling, persists
  std::vector<Eigen::Vector3d> externalImpulse;    // N s, sum of externalForce x dt since World::clearExternalImpulse
  std::vector<std::int32_t> contactCount;          // touching neighbours and walls

  std::size_t size() const { return id.size(); }

  // Calls f(name, array) for every array, in a fixed order (used by I/O and compaction).
  template <class Self, class F>
  static void forEachArray(Self& p, F&& f) {
    f("id", p.id);
    f("radius", p.radius);
    f("mass", p.mass);
    f("inertia", p.inertia);
    f("position", p.position);
    f("velocity", p.velocity);
    f("angular_velocity", p.angularVelocity);
    f("orientation", p.orientation);
    f("material", p.material);
    f("force", p.force);
    f("torque", p.torque);
    f("external_force", p.externalForce);
    f("external_torque", p.externalTorque);
    f("external_impulse", p.externalImpulse);
    f("contact_count", p.contactCount);
  }

  // Appends a solid sphere at rest in orientation identity.
  void appendSphere(std::int64_t newId, double radius_m, double density_kg_m3,
                    const Eigen::Vector3d& position_m, std::int32_t materialIndex);

  // Removes every stone with remove[i] != 0, keeping the order of the others.
  void eraseMarked(const std::vector<char>& remove);
};

// The index of stone `id` in `ids`, which lists ids in ascending order (as a World that was never
// split holds them: stones come with rising ids and removals keep the order). A coupling finds
// there the per-step data of a stone it meets in a slab of the DEM, where the order is another.
inline std::size_t indexInAscendingIds(const std::vector<std::int64_t>& ids, std::int64_t id) {
  return std::size_t(std::lower_bound(ids.begin(), ids.end(), id) - ids.begin());
}

// Each stone's index at the start of a coupling step, followed by id across the removals of its
// DEM sub-steps (eraseMarked keeps the order of the stones left, so one forward scan finds them):
// loads computed per stone at the step's start stay with their stones.
class IndexAtStart {
 public:
  explicit IndexAtStart(const Particles& start);
  // After a sub-step: re-reads the indices if stones were removed; says whether they were.
  bool follow(const Particles& now);
  std::size_t operator[](std::size_t i) const { return index_[i]; }

 private:
  std::vector<std::int64_t> ids_;  // at the start
  std::vector<std::size_t> index_;  // current index -> index at the start
};

}  // namespace ballast::dem
