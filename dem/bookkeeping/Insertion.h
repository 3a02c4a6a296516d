#pragma once
// Insertion of a stone group without overlap: a jittered cubic lattice (spacing d_max (1 + gap))
// inside a vertical cylindrical region, filled from the bottom, sizes shuffled; deterministic for
// a seed. The bed is then formed by settling under gravity (Settling.h).
#include "dem/World.h"

#include <cstdint>
#include <vector>

namespace ballast::dem {

struct SizeClass {
  double diameter_m;
  double mass_fraction;  // fractions of all classes sum to 1
};

struct InsertionConfig {
  double centre_x_m = 0.0;
  double centre_y_m = 0.0;
  double radius_m = 0.15;     // region radius (the pipe's inner radius)
  double z_bottom_m = 0.0;    // region bottom (the screen)
  double z_top_m = 2.0;       // region top
  long count = 0;             // number of stones, or
  double total_mass_kg = 0.0; // total mass (exactly one of the two > 0)
  std::vector<SizeClass> sizes{{0.030, 1.0}};
  int material = 0;
  double gap_fraction = 0.05; // lattice spacing = d_max (1 + gap), [0, 1]
  std::uint64_t seed = 1;

  void validate() const;
};

// Diameters of the stones to insert (classes by mass fraction, largest-remainder rounding),
// shuffled with the seed.
std::vector<double> stoneDiameters(const InsertionConfig& config, double density_kg_m3);

// Adds the stones to the world; returns their ids. Throws std::invalid_argument when the region
// holds fewer lattice sites than stones.
std::vector<std::int64_t> insertStones(World& world, const InsertionConfig& config);

}  // namespace ballast::dem
