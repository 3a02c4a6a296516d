#pragma once
// Lets inserted stones fall and settle into a bed: steps until the kinetic energy has dropped
// below a fraction of its peak.
#include "dem/World.h"

namespace ballast::dem {

struct SettleOptions {
  double dt_s = 1e-4;
  double kinetic_fraction = 1e-6;  // stop when KE < fraction x peak KE
  double max_time_s = 10.0;
};

struct SettleReport {
  bool settled;
  double time_s;            // simulated settling time
  double peak_kinetic_J;
  double final_kinetic_J;
};

SettleReport settle(World& world, const SettleOptions& options);

}  // namespace ballast::dem
