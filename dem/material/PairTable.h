#pragma once
// Interaction coefficients per pair of materials (symmetric), with the effective elastic moduli
// and the damping ratio derived once when a pair is set.
#include "dem/material/Material.h"

#include <optional>
#include <string>
#include <vector>

namespace ballast::dem {

struct PairProperties {
  double restitution = 0.35;       // (0, 1]
  double sliding_friction = 1.0;   // mu_s, [0, 10]
  double rolling_friction = 0.05;  // mu_r (dimensionless, M_r = mu_r R* F_n), [0, 1]

  // Throws std::invalid_argument naming "<path>.<field>".
  void validate(const std::string& path) const;
};

// Table 3 of the paper.
inline PairProperties table3BallastBallast() { return {0.35, 1.0, 0.05}; }
inline PairProperties table3BallastWall() { return {0.55, 0.5, 0.15}; }

struct PairCoefficients {
  double effectiveYoungs_Pa;  // E* = 1 / ((1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j)      (Hertz)
  double effectiveShear_Pa;   // G* = 1 / (2(2 - nu_i)(1 + nu_i)/E_i + same for j)   (EDEM manual)
  double dampingRatio;        // zeta >= 0 reproducing the restitution (DampingFromRestitution.h)
  double slidingFriction;
  double rollingFriction;
};

class PairTable {
 public:
  explicit PairTable(std::vector<Material> materials);

  void set(int a, int b, const PairProperties& properties);
  // Throws std::logic_error if the pair was never set.
  const PairCoefficients& coefficients(int a, int b) const;
  const Material& material(int a) const { return materials_.at(static_cast<std::size_t>(a)); }
  int materialCount() const { return static_cast<int>(materials_.size()); }

 private:
  std::size_t slot(int a, int b) const;
  std::vector<Material> materials_;
  std::vector<std::optional<PairCoefficients>> table_;
};

}  // namespace ballast::dem
