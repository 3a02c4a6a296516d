#include "dem/material/PairTable.h"

#include "dem/config/Validate.h"
#include "dem/contact/DampingFromRestitution.h"

#include <stdexcept>

namespace ballast::dem {

void PairProperties::validate(const std::string& path) const {
  requireInRange(path + ".restitution", restitution, {0.0, 1.0, false, true});
  requireInRange(path + ".sliding_friction", sliding_friction, {0.0, 10.0});
  requireInRange(path + ".rolling_friction", rolling_friction, {0.0, 1.0});
}

PairTable::PairTable(std::vector<Material> materials)
    : materials_(std::move(materials)), table_(materials_.size() * materials_.size()) {
  for (const auto& m : materials_) m.validate();
}

std::size_t PairTable::slot(int a, int b) const {
  const auto n = materials_.size();
  const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
  if (ua >= n || ub >= n) throw std::out_of_range("PairTable: material index out of range");
  return std::min(ua, ub) * n + std::max(ua, ub);
}

void PairTable::set(int a, int b, const PairProperties& p) {
  const auto& mi = material(a);
  const auto& mj = material(b);
  p.validate("pairs." + mi.name + "-" + mj.name);
  auto compliance = [](const Material& m) {
    return (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus_Pa;
  };
  auto shearCompliance = [](const Material& m) {
    return 2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio) / m.youngs_modulus_Pa;
  };
  table_[slot(a, b)] = PairCoefficients{1.0 / (compliance(mi) + compliance(mj)),
                                        1.0 / (shearCompliance(mi) + shearCompliance(mj)),
                                        dampingRatioForRestitution(p.restitution),
                                        p.sliding_friction, p.rolling_friction};
}

const PairCoefficients& PairTable::coefficients(int a, int b) const {
  const auto& entry = table_[slot(a, b)];
  if (!entry)
    throw std::logic_error("PairTable: no pair properties set for materials " + material(a).name +
                           " and " + material(b).name);
  return *entry;
}

}  // namespace ballast::dem
