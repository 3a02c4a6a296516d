// The unresolved route against published references (longer runs, label validation): terminal
// settling against paper Eqs. 6-8, and a fixed packed bed against Ergun (1952).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <tuple>

#include "UnresolvedBox.h"

using namespace ballast;
using namespace ballast::coupling;
using ballast::coupling::test::makeBox;

namespace {
// Terminal speed of Eqs. 6-8 (with Ganser's shape factors k: forces/Drag.h): (rho_s - rho_f) V g =
// beta(U) U, by bisection.
double terminalSlip(double d, double rhoS, double rhoF, double mu, double eps, double g, const ShapeFactors& k) {
  const double W = (rhoS - rhoF) * M_PI / 6.0 * d * d * d * g;
  double lo = 0.0, hi = 100.0;
  for (int it = 0; it < 200; ++it) {
    const double U = 0.5 * (lo + hi);
    LocalFluid f;
    f.velocity = Eigen::Vector3d(0, 0, U);
    f.viscosity_Pa_s = mu, f.density_kg_m3 = rhoF, f.eps = eps;
    StoneKinematics s;
    s.diameter_m = d;
    (ganserBeta(f, s, k) * U < W ? lo : hi) = U;
  }
  return 0.5 * (lo + hi);
}

struct Settled {
  double velocity, predicted, eps;
};

// A 30 mm stone (2 cells) of rho 2650 settling from rest in a closed 0.36 x 0.36 x 0.96 m box of a
// Newtonian slurry-like fluid (rho 1100, mu): its velocity, averaged over the last 0.2 s of 1 s,
// against the terminal velocity of Eqs. 6-8 with the eps the stone sees (Eq. 8 has it).
Settled settle(double mu, double dt, double sphericity = 1.0) {
  const double dx = 0.015, d = 0.03, rhoS = 2650.0, rhoF = 1100.0, g = 9.81;
  dem::StoneSpec st;
  st.radius_m = 0.5 * d;
  st.position_m = Eigen::Vector3d(8.0, 8.0, 58.0) * dx;
  const int W = 24;
  st.position_m = Eigen::Vector3d(W / 2.0, W / 2.0, 58.0) * dx;
  UnresolvedParams p;
  p.forces.drag = sphericity < 1.0 ? DragLaw::Ganser : DragLaw::SchillerNaumann;
  p.forces.shape = ganserShapeFactors(sphericity);
  auto s = makeBox({W, W, 64}, {false, false, false}, false, dx, dt, rhoF, mu, rhoS, Eigen::Vector3d(0, 0, -g), {st}, p);
  const int steps = int(std::lround(1.0 / dt)), tail = int(std::lround(0.2 / dt));
  Settled r{0.0, 0.0, 0.0};
  for (int k = 0; k < steps; ++k) {
    s.coupling->step();
    if (k < steps - tail) continue;
    r.velocity -= s.world->particles().velocity[0].z() / tail;
    r.eps += s.coupling->localFluid()[0].eps / tail;
  }
  r.predicted = terminalSlip(d, rhoS, rhoF, mu, r.eps, g, p.forces.shape);
  return r;
}
}  // namespace

// The self-induced velocity correction (forces/SelfInducedVelocity.h) is what makes this pass:
// without it the stone drags its kernel's fluid along and falls 70 % too fast at mu = 1 Pa s.
// Measured with the default kernel (3 R): mu 1.0 Pa s (Re_b 12) -0.05 %, 0.3 (Re_b 60) -0.7 %;
// with a 2 R kernel +5.1 % and -0.3 % (docs/unresolved.md has the table).
// The same with coupling.drag = "ganser" at the paper's sphericity 0.91 (mu 0.3 Pa s): measured
// -0.5 % (2026-12-17).
TEST(UnresolvedCoupling, SettlingStoneReachesTheTerminalVelocityOfEqs6to8) {
  for (auto [mu, dt, psi] : {std::tuple{1.0, 1e-3, 1.0}, std::tuple{0.3, 1.5e-3, 1.0}, std::tuple{0.3, 1.5e-3, 0.91}}) {
    const Settled r = settle(mu, dt, psi);
    RecordProperty("mu_" + std::to_string(mu) + "_psi_" + std::to_string(psi) + "_ratio", std::to_string(r.velocity / r.predicted));
    EXPECT_NEAR(r.velocity / r.predicted, 1.0, 0.02) << "mu " << mu << ", sphericity " << psi << ": " << r.velocity
                                                     << " m/s vs " << r.predicted;
  }
}

namespace {
struct BedResult {
  double pressureDrop_Pa, ergun_Pa, eps;
};

// A fixed bed of 19 mm stones on a simple cubic lattice of pitch 20 mm (eps = 1 - pi/6 0.95^3 =
// 0.551 in every bed cell), 6 layers, in a column of 8 x 8 x 40 cells of 10 mm with periodic
// sides (no wall friction), a velocity inlet below and a pressure outlet above. The pressure
// drop between the free planes below and above the bed against Ergun (1952).
BedResult packedBed(DragLaw law, bool selfInduced) {
  const double dx = 0.01, rhoF = 1000.0, mu = 0.1, nuLattice = 1.0 / 60.0;
  const double dt = nuLattice * dx * dx / (mu / rhoF), uSuperficial = 5e-4 * dx / dt;
  const int layers = 6, z0 = 12;
  std::vector<dem::StoneSpec> stones;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        dem::StoneSpec s;
        s.radius_m = 0.0095;
        s.position_m = Eigen::Vector3d(2 * i + 1, 2 * j + 1, z0 + 2 * k + 1) * dx;
        stones.push_back(s);
      }
  UnresolvedParams p;
  p.forces.drag = law;
  p.forces.selfInducedCorrection = selfInduced;
  p.voidFraction.smoothing = 1.0;  // the exact overlap: a uniform eps in the bed
  auto s = makeBox({8, 8, 40}, {true, true, false}, true, dx, dt, rhoF, mu, 1e12, Eigen::Vector3d::Zero(), stones, p);
  s.fluid->setInletVelocity({0.0, 0.0, uSuperficial * dt / dx});
  auto planeDensity = [&](int z) {
    double sum = 0.0;
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) sum += s.fluid->cell(s.fluid->block().index(x, y, z)).rho;
    return sum / 64.0;
  };
  // The weakly compressible column fills like an RC circuit: time constant ~ dp_lattice V_up /
  // (cs2 Q) ~ 300 steps here; 4000 steps leave e^-13 of it; the last 500 are averaged.
  const double u0 = dx / dt;
  double dp = 0.0;
  const int steps = 4000, tail = 500;
  for (int k = 0; k < steps; ++k) {
    s.coupling->step();
    if (k >= steps - tail)
      dp += (planeDensity(z0 - 4) - planeDensity(z0 + 2 * layers + 4)) / 3.0 * rhoF * u0 * u0 / tail;
  }
  const double eps = 1.0 - M_PI / 6.0 * std::pow(0.95, 3), d = 0.019, L = 2 * layers * dx, U = uSuperficial;
  const double ergun = (150.0 * mu * (1 - eps) * (1 - eps) * U / (std::pow(eps, 3) * d * d) +
                        1.75 * rhoF * (1 - eps) * U * U / (std::pow(eps, 3) * d)) * L;
  return {dp, ergun, s.coupling->localFluid()[0].eps};
}
}  // namespace

// Reference: Ergun (1952), -dp/dz = 150 mu (1-eps)^2 U / (eps^3 d^2) + 1.75 rho (1-eps) U^2 /
// (eps^3 d). Gidaspow's law reduces to it for eps <= 0.8, so what is tested is the volume-averaged
// fluid: the pressure drop the lattice builds across the bed (its -eps grad p, the sharp eps
// steps at the bed's ends, the spread reaction) must carry the drag: 15 % (the band).
// Measured: Gidaspow 0.964 of Ergun (the eps steps at the bed's ends cost a few %). Paper Eqs.
// 6-8 (Schiller-Naumann, a single-sphere law) give 0.259, close to 18 / (150 (1 - eps)) = 0.267:
// recorded, not asserted.
TEST(UnresolvedCoupling, PackedBedPressureDropFollowsErgun) {
  const BedResult g = packedBed(DragLaw::Gidaspow, false);
  EXPECT_NEAR(g.eps, 1.0 - M_PI / 6.0 * std::pow(0.95, 3), 1e-9);
  EXPECT_NEAR(g.pressureDrop_Pa / g.ergun_Pa, 1.0, 0.15) << g.pressureDrop_Pa << " Pa vs Ergun " << g.ergun_Pa;
  const BedResult sn = packedBed(DragLaw::SchillerNaumann, false);
  RecordProperty("gidaspow_over_ergun", std::to_string(g.pressureDrop_Pa / g.ergun_Pa));
  RecordProperty("schiller_naumann_over_ergun", std::to_string(sn.pressureDrop_Pa / sn.ergun_Pa));
  std::printf("packed bed: Gidaspow %.4f, Schiller-Naumann %.4f of Ergun (%.3g Pa)\n", g.pressureDrop_Pa / g.ergun_Pa,
              sn.pressureDrop_Pa / sn.ergun_Pa, g.ergun_Pa);
}
