// 30 kg of 30 mm stones poured into the 300 mm pipe settle into a bed (validation).
#include "../Scenarios.h"
#include "dem/bookkeeping/Concentration.h"
#include "dem/bookkeeping/Settling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace ballast::dem::test {
namespace {

// Bed porosity. References for randomly packed monosized spheres at D/d = 10:
//  - Benyahia & O'Neill, Part. Sci. Technol. 23 (2005) 169: eps = 0.1504 + 0.2024/phi +
//    1.0814/(D/d + 0.1226)^2 = 0.363 for phi = 1 (dense packing, low friction);
//  - Dixon, Chem. Eng. Commun. 71 (1988) 217: eps = 0.4 + 0.05 (d/D) + 0.412 (d/D)^2 = 0.409;
//  - random loose packing of very frictional spheres, Silbert, Soft Matter 6 (2010) 2918:
//    phi_RLP = 0.55 (eps 0.45), plus the wall increment at D/d = 10 (de Klerk, AIChE J. 49 (2003)
//    2022: about +0.02 over the bulk).
// Table 3's friction (mu_s = 1, mu_r = 0.05) gives a loose packing, so we accept [0.36, 0.48]:
// dense random packing to frictional loose packing plus wall effect. Measured in the slab from
// two diameters above the screen to two below the bed top (flat boundaries order the packing).
// The pour starts from a loose lattice (gap 0.5 d) so that stones arrive one after another.
TEST(BedSettling, PaperGroupPorosityAndRest) {
  World w = makeWorld();
  w.addWall(floorWall());
  w.addWall(pipeWall(0.15));
  InsertionConfig c;
  c.total_mass_kg = 30.0;
  c.z_top_m = 3.0;
  c.gap_fraction = 0.5;
  insertStones(w, c);
  const SettleReport r = settle(w, {1.0e-4, 1e-6, 3.0});
  const auto& p = w.particles();
  double zTop = 0.0;
  for (const auto& x : p.position) zTop = std::max(zTop, x.z());
  const double d = 0.03;
  const double porosity = slabPorosity(p, 0.15, 2 * d, zTop - 2 * d);
  const double screen = -w.wallForce(0).z();  // the stones push the screen down
  double weight = 0.0;
  for (double m : p.mass) weight += 9.81 * m;
  std::printf("[figure] bed: %zu stones settled=%d in %.2f s, KE %.2e of peak %.2f J, top %.3f m, "
              "porosity %.4f, screen/weight %.3f\n", p.size(), r.settled, r.time_s,
              r.final_kinetic_J / r.peak_kinetic_J, r.peak_kinetic_J, zTop, porosity, screen / weight);
  EXPECT_TRUE(r.settled);
  EXPECT_LT(r.final_kinetic_J, 1e-6 * r.peak_kinetic_J);
  EXPECT_GE(porosity, 0.36);
  EXPECT_LE(porosity, 0.48);
}

}  // namespace
}  // namespace ballast::dem::test
