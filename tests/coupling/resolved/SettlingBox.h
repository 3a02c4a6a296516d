#pragma once
// A sphere settling from rest in a closed box: the experiments of ten Cate, Nieuwstad, Derksen &
// Van den Akker (2002), Phys. Fluids 14, 4012 (doi 10.1063/1.1512918). Box 100 x 100 x 160 mm,
// sphere d = 15 mm, rho_s = 1120 kg/m^3 released from rest with its lower side 120 mm above the
// bottom, silicone oils E1-E4 (their Table 1). The reference is the measured maximum settling
// velocity in that box, u_max = u_inf (Table 1) x u_max/u_inf (Table 2): the walls and the finite
// fall height are in the measurement itself, so no separate wall correction is needed.
// Used by the ctest at 8 cells per diameter and by settling_box_study (8/12/16/24, docs/resolved.md).
#include <string>
#include <vector>

#include "coupling/resolved/momentum_exchange/MomentumExchange.h"
#include "lbm/Fluid.h"

namespace ballast::coupling::test {

struct TenCateFluid {
  std::string name;
  double rho_kg_m3, mu_Pa_s;
  double uInf_m_s;          // Table 1
  double uMaxOverUInf;      // Table 2 (measured in the box)
  double uMax() const { return uInf_m_s * uMaxOverUInf; }
};

// ten Cate et al. (2002), Tables 1 and 2.
inline std::vector<TenCateFluid> tenCateFluids() {
  return {{"E1", 970.0, 0.373, 0.038, 0.947},
          {"E2", 965.0, 0.212, 0.060, 0.953},
          {"E3", 962.0, 0.113, 0.091, 0.959},
          {"E4", 960.0, 0.058, 0.128, 0.955}};
}

struct SettlingBoxCase {
  TenCateFluid fluid = tenCateFluids()[1];
  double cellsPerDiameter = 8.0;
  double latticeVelocity = 0.04;   // lattice speed of the expected u_max (Ma 0.07): sets dt
  SphereBoundary boundary = SphereBoundary::Bouzidi;
  lbm::CollisionKind collision = lbm::CollisionKind::TRT;
  lbm::Precision precision = lbm::Precision::Double;
  bool averageTwoSteps = true;     // rho_s / rho_f = 1.16: the light-stone damping of the coupling
  double maxTime_s = 3.0;          // stops earlier once the sphere is within one diameter of the bottom
  // Approach tests: run on until the sphere(s) rest on the bottom (a DEM wall with the paper's
  // Table 3 stone-wall coefficients and stone-wall lubrication), and optionally release a second
  // sphere two diameters above the first, 0.1 d off axis (drafting, kissing, tumbling); the pair
  // then starts 2 d lower (gap 90 mm) so that both fit in the box.
  bool untilRest = false;
  bool secondSphere = false;
};

struct SettlingBoxResult {
  double uMax_m_s = 0.0, tAtMax_s = 0.0;  // largest downward speed and when
  double reference_m_s = 0.0, error = 0.0;
  double tau = 0.0, dt_s = 0.0;
  std::array<int, 3> cells{};
  long steps = 0;
  bool finite = true;
  double wallSeconds = 0.0;
  std::vector<std::array<double, 3>> series;  // t (s), gap above the bottom (m), v_z (m/s) of sphere 0
  double minWallGap_m = 1e9;   // smallest surface gap of any sphere to the bottom (negative: overlap)
  double minPairGap_m = 1e9;   // smallest surface gap between the two spheres
  double finalSpeed_m_s = 0.0; // largest sphere speed at the end
  double maxOverlapAllowed_m = 0.0;  // Hertz overlap of an undamped impact at the fastest speed seen
};

SettlingBoxResult settleInTenCateBox(const SettlingBoxCase& c);

}  // namespace ballast::coupling::test
