// The vectorised stream-collide loop (lbm/kernel/StreamCollide.h) against the same collision done
// one cell at a time. With a power law the loop settles the cells on the cap and floor branches
// in closed form, those on the power law by a few Newton steps, and defers the cells that did not
// converge to a scalar pass; the bookkeeping of that deferral (which cells, their shear-rate
// state) must leave every cell as the cell-by-cell solve does.
// Reference: StreamCollide::cell() without deferral, fed by the pull f_q(x) = src_q(x - c_q).
// Tolerance 1e-13 on populations of order 0.01-0.3: the vector and the scalar code differ only in
// how the compiler contracts multiply-adds (round-off, ~1e-16 relative per operation), and the
// Newton iterations start from the same state and stop at the same 1e-12 relative tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lbm/collision/TRT.h"
#include "lbm/kernel/StreamCollide.h"
#include "lbm/lattice/D3Q19.h"

using namespace ballast::lbm;

namespace {

template <int VectorIterations>
using PowerLawKernel =
    StreamCollide<D3Q19, double, TRT<D3Q19>, LocalRelaxation<PowerLawViscosity, Smagorinsky, VectorIterations>, NoForce>;

// A shear layer whose velocity varies on every scale from one cell to the block, so its shear
// rates span the cap, the power law and the floor.
void fillShearLayers(const Block& b, PdfField<D3Q19, double>& f) {
  for (int z = -1; z <= b.size[2]; ++z)
    for (int y = -1; y <= b.size[1]; ++y)
      for (int x = -1; x <= b.size[0]; ++x) {
        const double a = 1e-4 * std::pow(1.5, x % 16);  // |u| up to 0.05
        const double u[3] = {a * std::sin(1.3 * y + 0.7 * z), 0.3 * a * std::cos(0.9 * y), 0.2 * a * std::sin(0.5 * x + z)};
        double feq[D3Q19::Q];
        equilibria<D3Q19>(1.0 + 0.01 * std::sin(x + 2.0 * y), u, 1.0, feq);
        for (int q = 0; q < D3Q19::Q; ++q) f(q, b.index(x, y, z)) = feq[q];
      }
}

}  // namespace

// With the default Newton steps in the vectorised loop most power-law cells settle there; with one
// step most are deferred: both must give the cell-by-cell result.
template <int VectorIterations>
void compareWithCellByCell() {
  const Block b({40, 5, 4});
  CellFlags flags(b, CellType::Ghost);
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) flags[b.index(x, y, z)] = (x == 17) ? CellType::Wall : CellType::Fluid;
  PdfField<D3Q19, double> src(b), dst(b);
  fillShearLayers(b, src);
  PowerLawKernel<VectorIterations> kernel{};
  kernel.relaxation.viscosity = PowerLawViscosity(1e-3, 0.22, 2.56e-3, 0.0627);  // power law for g in 5e-3..0.3
  kernel.relaxation.turbulence.cs = 0.17;
  std::vector<double> shear(b.cellCount(), 0.0);
  // Step 1 gives each cell a shear rate; step 2 starts from it, as a run does.
  kernel(b, flags, src, dst, shear.data());
  std::swap(src, dst);
  std::vector<double> reference = shear;
  kernel(b, flags, src, dst, shear.data());

  const Offsets<D3Q19> off(b);
  const PowerLawViscosity& v = kernel.relaxation.viscosity;
  int below = 0, between = 0, above = 0;
  for (std::size_t i = 0; i < b.cellCount(); ++i) {
    if (flags[i] != CellType::Fluid) continue;
    double f[D3Q19::Q];
    for (int q = 0; q < D3Q19::Q; ++q) f[q] = src(q, i - off.d[q]);
    kernel.cell(i, f, reference.data());
    for (int q = 0; q < D3Q19::Q; ++q) ASSERT_NEAR(dst(q, i), f[q], 1e-13) << "cell " << i << " q " << q;
    ASSERT_NEAR(shear[i], reference[i], 1e-12 * reference[i]) << "cell " << i;
    below += reference[i] < v.gLow, above += reference[i] > v.gHigh;
    between += reference[i] >= v.gLow && reference[i] <= v.gHigh;
  }
  // The scene must reach all three branches, or the deferral is not exercised.
  EXPECT_GT(below, 20);
  EXPECT_GT(between, 20);
  EXPECT_GT(above, 20);
}

TEST(StreamCollide, PowerLawCellsMatchTheCellByCellSolve) { compareWithCellByCell<4>(); }
TEST(StreamCollide, DeferredPowerLawCellsMatchTheCellByCellSolve) { compareWithCellByCell<1>(); }
