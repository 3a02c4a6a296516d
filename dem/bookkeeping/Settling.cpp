#include "dem/bookkeeping/Settling.h"

#include <algorithm>

namespace ballast::dem {

SettleReport settle(World& world, const SettleOptions& o) {
  const double start = world.time_s();
  double peak = 0.0, ke = 0.0;
  while (world.time_s() - start < o.max_time_s) {
    world.step(o.dt_s);
    ke = world.kineticEnergy();
    peak = std::max(peak, ke);
    if (ke < o.kinetic_fraction * peak) return {true, world.time_s() - start, peak, ke};
  }
  return {false, world.time_s() - start, peak, ke};
}

}  // namespace ballast::dem
