// Doubling Young's modulus leaves pick-up-relevant results unchanged (validation).
#include "../Scenarios.h"
#include "dem/bookkeeping/Concentration.h"
#include "dem/bookkeeping/Settling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace ballast::dem::test {
namespace {

struct BedFigures {
  double meanHeight;   // m, mean centre height of the stones
  double porosity;     // slab from 2 d above the screen to 2 d below the top
  double pickupTime;   // s, for the top stone to rise one diameter under F_ext = 3 m g upward
  bool settled;        // KE fell below 1e-6 of its peak
};

// 300 stones of 30 mm poured into the 300 mm pipe and settled, then the highest stone is pulled.
BedFigures bedWithModulus(double youngs) {
  Scenario s;
  s.youngs_modulus_Pa = youngs;
  World w = makeWorld(s);
  w.addWall(floorWall());
  w.addWall(pipeWall(0.15));
  InsertionConfig c;
  c.count = 300;
  c.z_top_m = 1.0;
  c.gap_fraction = 0.3;
  insertStones(w, c);
  const double dt = 0.9 * w.stableTimeStep();
  const bool settled = settle(w, {dt, 1e-6, 3.0}).settled;
  const auto& p = w.particles();
  double mean = 0.0, top = 0.0;
  std::size_t highest = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mean += p.position[i].z() / static_cast<double>(p.size());
    if (p.position[i].z() > top) top = p.position[highest = i].z();
  }
  const double porosity = slabPorosity(p, 0.15, 0.06, top - 0.06);
  w.setExternalForce(highest, Eigen::Vector3d(0, 0, 3.0 * 9.81 * p.mass[highest]));
  const double start = w.time_s();
  while (w.particles().position[highest].z() < top + 0.03) w.step(dt);
  return {mean, porosity, w.time_s() - start, settled};
}

// Reference: the brief's requirement (< 2 % change when E doubles). The free rise of one diameter
// under a net 2 g takes sqrt(2 d / 2g) = 55 ms, against a release from the contact in ~t_c/2 <
// 1 ms, and static overlaps are < 0.3 % of d, so stiffness-induced changes should be well below
// 2 %; the packing itself differs between the two runs (chaotic pour), which the 2 % also covers.
TEST(StiffnessSensitivity, DoublingYoungsModulusChangesBedAndPickupByLessThanTwoPercent) {
  const BedFigures soft = bedWithModulus(5e7), stiff = bedWithModulus(1e8);
  std::printf("[figure] E=5e7: mean height %.4f m, porosity %.4f, pick-up %.4f s; "
              "E=1e8: %.4f m, %.4f, %.4f s\n", soft.meanHeight, soft.porosity, soft.pickupTime,
              stiff.meanHeight, stiff.porosity, stiff.pickupTime);
  EXPECT_TRUE(soft.settled && stiff.settled);
  EXPECT_NEAR(stiff.meanHeight / soft.meanHeight, 1.0, 0.02);
  EXPECT_NEAR(stiff.porosity / soft.porosity, 1.0, 0.02);
  EXPECT_NEAR(stiff.pickupTime / soft.pickupTime, 1.0, 0.02);
  EXPECT_NEAR(soft.pickupTime, std::sqrt(2 * 0.03 / (2 * 9.81)), 0.002);  // free rise, 2 ms slack
}

}  // namespace
}  // namespace ballast::dem::test
