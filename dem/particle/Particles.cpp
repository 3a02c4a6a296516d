#include "dem/particle/Particles.h"

#include <numbers>
#include <stdexcept>
#include <string>

namespace ballast::dem {

void Particles::appendSphere(std::int64_t newId, double radius_m, double density_kg_m3,
                             const Eigen::Vector3d& position_m, std::int32_t materialIndex) {
  const double m = density_kg_m3 * 4.0 / 3.0 * std::numbers::pi * radius_m * radius_m * radius_m;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  id.push_back(newId);
  radius.push_back(radius_m);
  mass.push_back(m);
  inertia.push_back(0.4 * m * radius_m * radius_m);
  position.push_back(position_m);
  velocity.push_back(zero);
  angularVelocity.push_back(zero);
  orientation.push_back(Eigen::Quaterniond::Identity());
  material.push_back(materialIndex);
  force.push_back(zero);
  torque.push_back(zero);
  externalForce.push_back(zero);
  externalTorque.push_back(zero);
  externalImpulse.push_back(zero);
  contactCount.push_back(0);
}

void Particles::eraseMarked(const std::vector<char>& remove) {
  forEachArray(*this, [&](const char*, auto& array) { eraseMarkedEntries(array, remove); });
}

IndexAtStart::IndexAtStart(const Particles& start) : ids_(start.id), index_(start.size()) {
  for (std::size_t k = 0; k < index_.size(); ++k) index_[k] = k;
}

bool IndexAtStart::follow(const Particles& now) {
  if (now.size() == index_.size()) return false;
  index_.resize(now.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < now.size(); ++i) {
    while (k < ids_.size() && ids_[k] != now.id[i]) ++k;
    if (k == ids_.size()) throw std::logic_error("IndexAtStart: stone " + std::to_string(now.id[i]) + " was not there at the start");
    index_[i] = k++;
  }
  return true;
}

}  // namespace ballast::dem
