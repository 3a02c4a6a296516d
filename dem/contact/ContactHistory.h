#pragma once
// State a contact carries from step to step while it touches (reset when it opens).
#include <Eigen/Geometry>

#include <cstdint>

namespace ballast::dem {

struct ContactState {
  Eigen::Vector3d tangentialSpring = Eigen::Vector3d::Zero();  // m, Mindlin spring elongation
  Eigen::Vector3d rollingTorque = Eigen::Vector3d::Zero();     // N m, EPSD spring torque
};

// Identity of a contact independent of array indices: (lower id, higher id) for stone pairs,
// (stone id, wall index) for stone-wall contacts.
struct ContactKey {
  std::int64_t first;
  std::int64_t second;
  bool operator==(const ContactKey&) const = default;
};

struct ContactKeyHash {
  std::size_t operator()(const ContactKey& k) const {
    return static_cast<std::size_t>(k.first) * 0x9E3779B97F4A7C15ULL ^
           static_cast<std::size_t>(k.second);
  }
};

// Turns a history vector into the current tangent plane (normal n) keeping its length, so that a
// rotating contact carries its spring along (as in LIGGGHTS' tangential_history).
inline void rotateIntoTangentPlane(Eigen::Vector3d& v, const Eigen::Vector3d& n) {
  const double before = v.norm();
  if (before == 0.0) return;
  v -= v.dot(n) * n;
  const double after = v.norm();
  v = after > 0.0 ? Eigen::Vector3d(v * (before / after)) : Eigen::Vector3d::Zero();
}

}  // namespace ballast::dem
