// The padded x-rows of a block (lbm/grid/Block.h) and the kernel's split of each run where its
// cells start a cache line (lbm/kernel/StreamCollide.h).
// References:
//   - layout: interior cell x = 0 of every row starts a line and every y and z neighbour offset
//     is a whole number of lines; the padding cells are Wall and hold no fluid, so nothing
//     streams into or out of them;
//   - translation invariance: a fully periodic box has no preferred cell, so a flow shifted by s
//     cells along x is, after any number of steps, the unshifted flow shifted by s. A row of 13
//     cells is one vector of 8 and a scalar tail of 5, so the shift moves cells between the two
//     paths: equal results show that neither the padding nor the split changes the arithmetic.
//     Tolerance 1e-14 relative: the same operations in the same order on every path; only a
//     contraction into FMA that differs between the scalar and the vector code could change the
//     last bit of a step (single precision: each stored population is rounded to float, so 1e-6).
//   - A run that starts inside a line (its head) is covered by StreamCollide.* (a wall at x = 17
//     splits each row; the second run starts 2 cells past a line).
// Negative controls (2026-12-24): the layout before that day (Block::rowPad 1, lead 0) fails the
// first test; without the padding rule in voxelize() a periodic box makes its padding cells Fluid
// and the first test fails (checked on the layout without `lead`); the head's run left out fails
// both StreamCollide.* tests, while this file's second test passes (its rows are whole runs).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "lbm/Fluid.h"
#include "lbm/geometry/Box.h"

using namespace ballast::lbm;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kLineCells = 64 / sizeof(double);  // a 64-byte cache line of doubles

void initShifted(Fluid& f, int nx, int shift) {
  f.initialize([nx, shift](std::array<int, 3> g, double& rho, std::array<double, 3>& u) {
    const double x = 2.0 * kPi * (g[0] - shift) / nx;
    rho = 1.0 + 0.01 * std::sin(x + 0.4 * g[2]);
    u = {0.02 * std::sin(0.5 * g[2] + 0.3 * g[1]), 0.03 * std::cos(x), 0.015 * std::sin(x + 0.6 * g[1])};
  });
}

}  // namespace

TEST(RowPadding, RowsAreWholeLinesAndThePaddingIsWallWithoutFluid) {
  for (int nx : {5, 6, 7, 13, 22, 128}) {
    const Block b({nx, 4, 3});
    EXPECT_EQ(b.sx() % kLineCells, 0) << nx;
    EXPECT_GE(b.sx(), nx + 2 * Block::ghost) << nx;
    EXPECT_LT(b.sx(), nx + 2 * Block::ghost + Block::rowPad) << nx;
    const int c[3] = {0, 1, 1};
    EXPECT_EQ(b.offset(c) % kLineCells, 0) << nx;
    for (int z = -1; z <= 2; ++z)
      for (int y = -1; y <= 4; ++y) {
        EXPECT_EQ(b.index(0, y, z) % kLineCells, 0u) << nx;  // x = 0 starts a line
        for (int x = -1; x <= nx; ++x) {
          const std::size_t i = b.index(x, y, z);
          ASSERT_FALSE(b.isRowPadding(i));
          ASSERT_EQ(b.coords(i), (std::array<int, 3>{x, y, z}));
        }
      }
    // The cells of the ghosted extent are not padding; the first `lead` cells and every row's
    // cells after its +x ghost are.
    std::size_t padding = 0;
    for (std::size_t i = 0; i < b.cellCount(); ++i) padding += b.isRowPadding(i);
    EXPECT_EQ(padding, b.cellCount() - std::size_t(nx + 2) * b.sy() * b.sz()) << nx;
    EXPECT_EQ(padding, Block::lead + std::size_t(b.sx() - nx - 2) * b.sy() * b.sz()) << nx;
    // Periodic on every axis: without the padding rule, classify() would make these cells Fluid.
    FluidModel m;
    auto f = makeFluid(m, Box({nx, 4, 3}, {true, true, true}), b);
    for (std::size_t i = 0; i < b.cellCount(); ++i) {
      if (b.isRowPadding(i)) {
        ASSERT_EQ(f->flags()[i], CellType::Wall) << "nx " << nx << ", cell " << i;
      }
    }
  }
}

TEST(RowPadding, PeriodicFlowShiftedAlongXGivesTheShiftedResult) {
  const int nx = 13, ny = 5, nz = 4;  // rows 16 cells apart: 13 interior, 2 ghosts, 1 padding
  FluidModel trt, regularized, slurry, single;
  trt.nu = regularized.nu = single.nu = 0.02;
  regularized.collision = CollisionKind::Regularized;
  single.precision = Precision::Single;
  // The default scene's lattice slurry with LES: its deferred power-law cells take the scalar path too.
  slurry.collision = CollisionKind::Regularized;
  slurry.powerLaw = true, slurry.powerLawK = 2.1e-5, slurry.powerLawN = 0.22, slurry.nuMin = 2.9e-5, slurry.nuMax = 0.029;
  slurry.les = true;
  for (const FluidModel& m : {trt, regularized, slurry, single}) {
    if (m.precision == Precision::Single && !singlePrecisionBuilt()) continue;  // -DBALLAST_SINGLE_PRECISION=OFF
    // Single precision stores each population rounded to float: 1e-6 relative per step.
    const double tolerance = m.precision == Precision::Single ? 1e-6 : 1e-14;
    const Box box({nx, ny, nz}, {true, true, true});
    const Block b({nx, ny, nz});
    auto ref = makeFluid(m, box, b);
    initShifted(*ref, nx, 0);
    for (int s = 0; s < 5; ++s) ref->step();  // odd and even steps: both layouts
    for (int shift : {1, 3, 6}) {
      auto f = makeFluid(m, box, b);
      initShifted(*f, nx, shift);
      for (int s = 0; s < 5; ++s) f->step();
      double worst = 0.0;
      for (int z = 0; z < nz; ++z)
        for (int y = 0; y < ny; ++y)
          for (int x = 0; x < nx; ++x) {
            const std::size_t i = b.index((x + shift) % nx, y, z), j = b.index(x, y, z);
            for (int q = 0; q < ref->lattice().Q; ++q) {
              const double a = f->population(q, i), r = ref->population(q, j);
              worst = std::max(worst, std::abs(a - r) / std::abs(r));
            }
          }
      EXPECT_LT(worst, tolerance) << m.describe() << ", shift " << shift;
    }
  }
}

// A checkpoint of the layout before the padded rows (2 lattices of Q (nx+2)(ny+2)(nz+2) values,
// the per-cell fields, 4 flags) or of another grid cannot be read into this one: loadState must
// refuse it with both counts and the reason, and leave the fluid as it was. Reference: the sizes
// of both layouts, computed here from the block's extents.
TEST(RowPadding, ACheckpointOfTheOldLayoutIsRefusedWithItsCounts) {
  const Block b({13, 4, 3});
  FluidModel m;
  auto f = makeFluid(m, Box({13, 4, 3}, {true, true, true}), b);
  initShifted(*f, 13, 0);
  const std::vector<double> current = f->saveState();
  const std::size_t fields = current.size() - 4 - 2 * std::size_t(f->lattice().Q) * b.cellCount();
  const std::size_t unpadded = std::size_t(13 + 2) * (4 + 2) * (3 + 2);
  const std::vector<double> old(2 * std::size_t(f->lattice().Q) * unpadded + fields + 4, 0.0);
  try {
    f->loadState(old, 5);
    FAIL() << "a checkpoint of the unpadded layout was loaded";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(std::to_string(old.size()) + " values, expected " + std::to_string(current.size())), std::string::npos) << what;
    EXPECT_NE(what.find("padded rows"), std::string::npos) << what;
  }
  EXPECT_EQ(f->saveState(), current);
  EXPECT_EQ(f->steps(), 0);
}
