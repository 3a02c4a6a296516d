// In-place (AA) streaming against steps that keep their input in a second lattice, which is what
// two-lattice streaming computes (lbm/grid/PopulationView.h, Fluid::observeNextStep).
// Reference: streaming only moves values, and both ways run the same collision on the same
// values, so every post-collision population and every derived quantity must be equal bit for
// bit after every step, odd and even. That covers the two layouts' addressing in the kernel, the
// walls (staircase and Bouzidi, with the latter's mass correction), the inlet and outlet, the
// k-epsilon wall function's moving wall, the forward and the reversed (adjoint) halo exchange
// across faces, edges and corners (D3Q27), the deferred power-law cells and single precision.
// Negative control (2026-12-18): without the reversed halo exchange after in-place steps from the
// Collided layout (exchangePopulations always forward), the periodic boxes differ after the second
// step and these tests fail.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "lbm/Fluid.h"
#include "lbm/geometry/Box.h"
#include "lbm/geometry/Pipe.h"

using namespace ballast::lbm;

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void init(Fluid& f) {
  f.initialize([](std::array<int, 3> g, double& rho, std::array<double, 3>& u) {
    rho = 1.0 + 0.01 * std::sin(0.7 * g[0] + 0.3 * g[2]);
    u = {0.02 * std::sin(0.5 * g[2] + 0.2 * g[1]), 0.01 * std::cos(0.4 * g[0]), 0.015 * std::sin(0.6 * g[1])};
  });
}

// Runs `steps` steps of the geometry twice, one fluid keeping every step's input, one in place,
// and compares all fluid cells' populations after every step and their cell() after the last.
void expectInPlaceEqualsKept(const FluidModel& m, const Geometry& g, const Block& b, int steps, double inlet = 0.0) {
  auto kept = makeFluid(m, g, b), inPlace = makeFluid(m, g, b);
  init(*kept), init(*inPlace);
  kept->setInletVelocity({0.0, 0.0, inlet}), inPlace->setInletVelocity({0.0, 0.0, inlet});
  const int Q = kept->lattice().Q;
  std::size_t fluidCells = 0;
  for (int s = 1; s <= steps; ++s) {
    kept->observeNextStep();
    if (s == steps) inPlace->observeNextStep();
    kept->step(), inPlace->step();
    std::size_t differ = 0;
    fluidCells = 0;
    for (std::size_t i = 0; i < b.cellCount(); ++i) {
      if (kept->flags()[i] != CellType::Fluid) continue;
      ++fluidCells;
      for (int q = 0; q < Q; ++q) differ += !sameBits(kept->population(q, i), inPlace->population(q, i));
    }
    ASSERT_EQ(differ, 0u) << m.describe() << ": populations differ after step " << s;
    ASSERT_TRUE(sameBits(kept->massFluxZ(1), inPlace->massFluxZ(1))) << "step " << s;
  }
  ASSERT_GT(fluidCells, 0u);
  for (std::size_t i = 0; i < b.cellCount(); ++i) {
    if (kept->flags()[i] != CellType::Fluid) continue;
    const CellState a = kept->cell(i), c = inPlace->cell(i);
    ASSERT_TRUE(sameBits(a.rho, c.rho) && sameBits(a.u[0], c.u[0]) && sameBits(a.u[2], c.u[2]) &&
                sameBits(a.tau, c.tau) && sameBits(a.gammaDot, c.gammaDot))
        << "cell " << i;
  }
}

FluidModel slurry(FluidModel m) {  // the default scene's lattice slurry, power-law branch at this shear
  m.powerLaw = true, m.powerLawK = 2.1e-5, m.powerLawN = 0.22, m.nuMin = 2.9e-5, m.nuMax = 0.029;
  m.les = true;
  return m;
}

// Fluid::viscosity after an in-place step against cell().nu of a fluid that kept the same step's
// input. Reference: both are (tau - 1/2) / 3 of the same collision: equal bit for bit where tau is
// given (Newtonian, k-epsilon's nu_t), and for a power law within `rel`, the Newton tolerance of
// the shear rate (1e-12 relative, lbm/rheology/LocalRelaxation.h) that cell() solves again from.
// Returns the spread max/min of the viscosities (a power law must not sit on one branch).
double expectViscosityInPlace(const FluidModel& m, const Geometry& g, const Block& b, int steps, double inlet, double rel) {
  auto kept = makeFluid(m, g, b), inPlace = makeFluid(m, g, b);
  init(*kept), init(*inPlace);
  kept->setInletVelocity({0.0, 0.0, inlet}), inPlace->setInletVelocity({0.0, 0.0, inlet});
  EXPECT_FALSE(inPlace->viscosityNeedsObservation()) << m.describe();
  for (int s = 1; s <= steps; ++s) kept->observeNextStep(), kept->step(), inPlace->step();
  EXPECT_THROW(inPlace->cell(b.index(3, 3, 3)), std::logic_error);  // the step really ran in place
  double lo = 1e300, hi = 0.0;
  for (std::size_t i = 0; i < b.cellCount(); ++i) {
    if (kept->flags()[i] != CellType::Fluid) continue;
    const double nu = kept->cell(i).nu, v = inPlace->viscosity(i);
    if (rel == 0.0) EXPECT_TRUE(sameBits(v, nu)) << m.describe() << ", cell " << i << ": " << v << " vs " << nu;
    else EXPECT_NEAR(v, nu, rel * nu) << m.describe() << ", cell " << i;
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  return hi / lo;
}

}  // namespace

TEST(InPlaceStreaming, ViscosityOfAPowerLawWithLesNeedsNoObservedStep) {
  FluidModel m = slurry(FluidModel{});
  m.wallScheme = WallScheme::Bouzidi;
  const double spread = expectViscosityInPlace(m, Pipe(12, 16, 5.3, false), Block({12, 12, 16}), 9, 0.03, 1e-10);
  EXPECT_GT(spread, 1.5);  // cells on the power-law branch, not all at the cap
}

TEST(InPlaceStreaming, ViscosityOfNewtonianAndKEpsilonNeedsNoObservedStep) {
  FluidModel m;
  m.collision = CollisionKind::TRT, m.nu = 0.05, m.bodyForce = {1e-6, 0.0, 2e-6};
  EXPECT_EQ(expectViscosityInPlace(m, Box({10, 9, 8}, {true, true, true}), Block({10, 9, 8}), 5, 0.0, 0.0), 1.0);
  FluidModel k;
  k.collision = CollisionKind::Regularized, k.nu = 4.3e-6, k.wallScheme = WallScheme::Bouzidi;
  k.rans.model = RansModel::KEpsilon, k.rans.inletLengthScale = 0.14 * 5.0, k.rans.nuTMax = 0.05;
  EXPECT_GT(expectViscosityInPlace(k, Pipe(12, 14, 5.0, false), Block({12, 12, 14}), 6, 0.05, 0.0), 1.0);
}

// Newtonian + Smagorinsky keeps no shear rate per cell: its viscosity re-collides the cell, says
// so, and is refused after an in-place step like cell().
TEST(InPlaceStreaming, ViscosityOfNewtonianLesNeedsAnObservedStep) {
  FluidModel m;
  m.nu = 0.01, m.les = true;
  const Block b({6, 6, 6});
  auto f = makeFluid(m, Box({6, 6, 6}, {true, true, true}), b);
  init(*f);
  EXPECT_TRUE(f->viscosityNeedsObservation());
  f->step();
  EXPECT_THROW(f->viscosity(b.index(2, 2, 2)), std::logic_error);
  f->observeNextStep();
  f->step();
  EXPECT_DOUBLE_EQ(f->viscosity(b.index(2, 2, 2)), f->cell(b.index(2, 2, 2)).nu);
  EXPECT_GT(f->viscosity(b.index(2, 2, 2)), m.nu);  // the eddy viscosity of the sheared start
}

TEST(InPlaceStreaming, PeriodicBoxD3Q19TrtWithBodyForce) {
  FluidModel m;
  m.collision = CollisionKind::TRT, m.nu = 0.05, m.bodyForce = {1e-6, 0.0, 2e-6};
  const Block b({10, 9, 8});
  expectInPlaceEqualsKept(m, Box({10, 9, 8}, {true, true, true}), b, 7);
}

TEST(InPlaceStreaming, PeriodicBoxD3Q27RegularizedCorners) {
  FluidModel m;
  m.lattice = LatticeKind::D3Q27, m.collision = CollisionKind::Regularized, m.nu = 0.02;
  const Block b({8, 7, 9});
  expectInPlaceEqualsKept(m, Box({8, 7, 9}, {true, true, true}), b, 6);
}

TEST(InPlaceStreaming, PipeWithInletOutletBouzidiPowerLawLes) {
  FluidModel m = slurry(FluidModel{});
  m.wallScheme = WallScheme::Bouzidi;
  const Pipe pipe(12, 16, 5.3, false);
  expectInPlaceEqualsKept(m, pipe, Block({12, 12, 16}), 9, 0.03);
}

TEST(InPlaceStreaming, PeriodicPipeD3Q27StaircaseSinglePrecision) {
  if (!singlePrecisionBuilt()) GTEST_SKIP() << "built with -DBALLAST_SINGLE_PRECISION=OFF (the sanitizer pass of tools/test.sh)";
  FluidModel m;
  m.lattice = LatticeKind::D3Q27, m.precision = Precision::Single, m.nu = 0.08, m.bodyForce = {0.0, 0.0, 1e-5};
  const Pipe pipe(11, 10, 4.6, true);
  expectInPlaceEqualsKept(m, pipe, Block({11, 11, 10}), 8);
}

TEST(InPlaceStreaming, PipeWithKEpsilonWallFunctions) {
  FluidModel m;
  m.collision = CollisionKind::Regularized, m.nu = 4.3e-6, m.wallScheme = WallScheme::Bouzidi;
  m.rans.model = RansModel::KEpsilon, m.rans.inletLengthScale = 0.14 * 5.0, m.rans.nuTMax = 0.05;
  const Pipe pipe(12, 14, 5.0, false);
  expectInPlaceEqualsKept(m, pipe, Block({12, 12, 14}), 6, 0.05);
}

// A cell asked for after an in-place step names the call that was missing instead of reading
// populations the step has overwritten.
TEST(InPlaceStreaming, CellAfterAnInPlaceStepIsRefused) {
  FluidModel m;
  const Block b({6, 6, 6});
  auto f = makeFluid(m, Box({6, 6, 6}, {true, true, true}), b);
  init(*f);
  EXPECT_NO_THROW(f->cell(b.index(2, 2, 2)));  // the initial state
  f->step();
  EXPECT_THROW(f->cell(b.index(2, 2, 2)), std::logic_error);
  f->observeNextStep();
  f->step();
  EXPECT_NO_THROW(f->cell(b.index(2, 2, 2)));
}
