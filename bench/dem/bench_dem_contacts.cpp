// Contact throughput of the DEM: 10^4 stones of 30 mm settled in a 1 m pipe, then timed steps
// with 1 and 2 OpenMP threads. Prints stone pairs evaluated per second (Verlet-list pairs incl.
// those not touching) and touching contacts per second.
// Run: build-dem/bench/dem/bench_dem_contacts [stones=10000] [timed steps=200]
#include "dem/World.h"
#include "dem/bookkeeping/Insertion.h"
#include "dem/bookkeeping/Settling.h"
#include "dem/geometry/SupportScreen.h"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

using namespace ballast::dem;

namespace {

World settledBed(long stones) {
  World w(WorldConfig{}, {Material{}, defaultWallMaterial()});
  w.setPairProperties(0, 0, table3BallastBallast());
  w.setPairProperties(0, 1, table3BallastWall());
  w.addWall({"screen", supportScreen(0.0), 1});
  InnerCylinder pipe;
  pipe.radius_m = 0.5;
  w.addWall({"pipe", pipe, 1});
  InsertionConfig c;
  c.radius_m = 0.5;
  c.count = stones;
  c.z_top_m = 5.0;
  insertStones(w, c);
  const SettleReport r = settle(w, {w.stableTimeStep(), 1e-3, 0.6});
  std::printf("settled %zu stones for %.2f s (KE %.1e of peak)\n", w.particles().size(), r.time_s,
              r.final_kinetic_J / r.peak_kinetic_J);
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  const long stones = argc > 1 ? std::atol(argv[1]) : 10000;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 200;
  const World bed = settledBed(stones);
  std::printf("%8s %14s %14s %18s %18s\n", "threads", "pairs/step", "touching/step",
              "pairs/s", "contacts/s");
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    World w = bed;
    const double dt = w.stableTimeStep();
    w.step(dt);  // warm up
    const auto counts = w.contactCounts();
    const auto start = std::chrono::steady_clock::now();
    for (int n = 0; n < steps; ++n) w.step(dt);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double perStep = seconds / steps;
    std::printf("%8d %14zu %14zu %18.3e %18.3e\n", threads, counts.candidatePairs,
                counts.touchingPairs, static_cast<double>(counts.candidatePairs) / perStep,
                static_cast<double>(counts.touchingPairs) / perStep);
  }
}
