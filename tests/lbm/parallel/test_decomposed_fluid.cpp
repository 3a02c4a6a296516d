// Domain decomposition (issue 8): a fluid split over the MPI ranks of a Cartesian decomposition
// (lbm/parallel/MpiPlaneExchange.h) must step exactly like the same fluid on one block. Rank 0
// runs the undivided domain as well and compares every fluid cell's populations, bit for bit.
//
// Reference: the single-block run (a conservation statement, not an approximation). Each cell's
// update reads only its own and its neighbours' populations; the halo brings exactly the values a
// single block holds there, and the per-cell arithmetic is the same, so the results must agree
// to the last bit (tolerance 0). Where an order of summation changes (the mass sum over blocks,
// the inlet-profile normalisation), the comparison is to round-off: 1e-13 relative for a sum of
// ~1e4 terms of ~1 (accumulated error ~1e4 * 1e-16 = 1e-12 in the worst case, ~1e-14 typical).
//
// Run: mpirun -np 2 (or 4) test_decomposed_fluid; ctest runs both, oversubscribed on 2 cores.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "lbm/Fluid.h"
#include "lbm/geometry/Pipe.h"
#include "lbm/parallel/MpiPlaneExchange.h"

using namespace ballast::lbm;

namespace {

int worldRank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int worldSize() {
  int s = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

// The power-law slurry of the paper in lattice units of a coarse pipe (tau near 1/2 at high shear).
FluidModel slurry(CollisionKind c, LatticeKind l, Precision p) {
  FluidModel m;
  m.collision = c, m.lattice = l, m.precision = p;
  m.powerLaw = true, m.powerLawK = 0.02, m.powerLawN = 0.22, m.nuMin = 0.002, m.nuMax = 0.3;
  m.les = true;
  m.wallScheme = WallScheme::Bouzidi;
  return m;
}

struct Scene {
  FluidModel model;
  Pipe pipe;
  std::array<int, 3> dims;  // ranks per axis
  std::array<double, 3> inlet{0.0, 0.0, 0.04};
  int steps = 120;
};

// Interior populations of every fluid cell of this rank, as (global linear index, Q values).
struct Snapshot {
  std::vector<long> cell;
  std::vector<double> f;
};

Snapshot snapshot(const Fluid& fluid, std::array<int, 3> n) {
  Snapshot s;
  const Block& b = fluid.block();
  const int Q = fluid.lattice().Q;
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) {
        const std::size_t i = b.index(x, y, z);
        if (fluid.flags()[i] != CellType::Fluid) continue;
        const long g = (long(z + b.origin[2]) * n[1] + (y + b.origin[1])) * n[0] + (x + b.origin[0]);
        s.cell.push_back(g);
        for (int q = 0; q < Q; ++q) s.f.push_back(fluid.population(q, i));
      }
  return s;
}

std::unique_ptr<Fluid> run(const Scene& sc, const Block& block, const HaloPtr& halo) {
  auto fluid = makeFluid(sc.model, sc.pipe, block, halo);
  fluid->initialize([](std::array<int, 3>, double& rho, std::array<double, 3>& u) { rho = 1.0, u = {0.0, 0.0, 0.0}; });
  fluid->setInletVelocity(sc.inlet);
  for (int s = 0; s < sc.steps; ++s) fluid->step();
  return fluid;
}

// A halo that loses what arrives from below (every value of the low ghost planes zero): the
// comparison must see it (the test of the test).
class LosingExchange final : public PlaneExchange {
 public:
  explicit LosingExchange(std::shared_ptr<MpiPlaneExchange> mpi) : mpi_(std::move(mpi)) {}
  bool linked(int axis, int side) const override { return mpi_->linked(axis, side); }
  void exchange(int axis, const std::vector<double>& toLow, const std::vector<double>& toHigh,
                std::vector<double>& fromLow, std::vector<double>& fromHigh) override {
    mpi_->exchange(axis, toLow, toHigh, fromLow, fromHigh);
    std::fill(fromLow.begin(), fromLow.end(), 0.0);
  }
  double sumOverBlocks(double v) const override { return mpi_->sumOverBlocks(v); }

 private:
  std::shared_ptr<MpiPlaneExchange> mpi_;
};

struct Comparison {
  long compared = 0, differing = 0;
  double worst = 0.0;  // largest population difference
};

// Runs the scene decomposed and (on rank 0) whole; on rank 0 counts the fluid cells that differ
// in any bit and checks the mass sum to round-off. `lose`: the halo drops what comes from below.
Comparison compareWithOneBlock(const Scene& sc, bool lose = false) {
  Comparison result;
  const std::array<int, 3> n = sc.pipe.cells();
  auto mpi = std::make_shared<MpiPlaneExchange>(MPI_COMM_WORLD, sc.dims, sc.pipe.periodic());
  HaloPtr halo = mpi;
  if (lose) halo = std::make_shared<LosingExchange>(mpi);
  const auto part = run(sc, mpi->block(n), halo);
  const double mass = mpi->sumOverBlocks(part->totalMass());
  Snapshot mine = snapshot(*part, n);
  const int Q = part->lattice().Q;

  // Gather every rank's snapshot on rank 0.
  const int size = worldSize();
  int count = int(mine.cell.size());
  const std::size_t ranks = std::size_t(size);
  std::vector<int> counts(ranks), valueCounts(ranks), offs(ranks), valueOffs(ranks);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  int total = 0;
  for (int r = 0; r < size; ++r) {
    offs[std::size_t(r)] = total, valueOffs[std::size_t(r)] = total * Q;
    valueCounts[std::size_t(r)] = counts[std::size_t(r)] * Q;
    total += counts[std::size_t(r)];
  }
  std::vector<long> cells(static_cast<std::size_t>(total));
  std::vector<double> values(static_cast<std::size_t>(total) * static_cast<std::size_t>(Q));
  MPI_Gatherv(mine.cell.data(), count, MPI_LONG, cells.data(), counts.data(), offs.data(), MPI_LONG, 0, MPI_COMM_WORLD);
  MPI_Gatherv(mine.f.data(), count * Q, MPI_DOUBLE, values.data(), valueCounts.data(), valueOffs.data(), MPI_DOUBLE, 0,
              MPI_COMM_WORLD);
  if (worldRank() != 0) return result;

  const auto whole = run(sc, Block(n), nullptr);
  const Snapshot ref = snapshot(*whole, n);
  EXPECT_EQ(std::size_t(total), ref.cell.size()) << "the blocks' fluid cells must tile the domain";
  std::vector<long> where(static_cast<std::size_t>(n[0]) * n[1] * n[2], -1);
  for (std::size_t k = 0; k < ref.cell.size(); ++k) where[std::size_t(ref.cell[k])] = long(k);
  long differing = 0;
  double worst = 0.0;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const long r = where[std::size_t(cells[k])];
    EXPECT_GE(r, 0) << "cell " << cells[k] << " is fluid in a block but not in the whole domain";
    if (r < 0) continue;
    const double* a = &values[k * std::size_t(Q)];
    const double* b = &ref.f[std::size_t(r) * std::size_t(Q)];
    if (std::memcmp(a, b, sizeof(double) * std::size_t(Q)) != 0) ++differing;
    for (int q = 0; q < Q; ++q) worst = std::max(worst, std::abs(a[q] - b[q]));
  }
  result.compared = long(cells.size()), result.differing = differing, result.worst = worst;
  if (lose) return result;
  const double wholeMass = whole->totalMass();
  EXPECT_NEAR(mass, wholeMass, 1e-13 * wholeMass);
  // The flow has developed: the test compares a moving fluid, not one at rest.
  EXPECT_GT(whole->massFluxZ(n[2] / 2), 0.5 * sc.inlet[2] * 3.14159 * 25.0);
  return result;
}

void expectSameAsOneBlock(const Scene& sc) {
  const Comparison c = compareWithOneBlock(sc);
  if (worldRank() != 0) return;
  EXPECT_GT(c.compared, 1000);
  EXPECT_EQ(c.differing, 0) << "of " << c.compared << " fluid cells differ from the single block (largest "
                            << "population difference " << c.worst << ")";
}

std::array<int, 3> axial() { return {1, 1, worldSize()}; }
std::array<int, 3> acrossAndAlong() {  // 2 ranks: split across x; 4 ranks: 2 across y, 2 along z
  const int s = worldSize();
  return s == 4 ? std::array<int, 3>{1, 2, 2} : std::array<int, 3>{s, 1, 1};
}

}  // namespace

// The paper's slurry (power law + LES, Bouzidi walls), inlet and outlet, split along the axis.
TEST(DecomposedFluid, PipeSplitAlongTheAxisMatchesOneBlockBitForBit) {
  expectSameAsOneBlock({slurry(CollisionKind::TRT, LatticeKind::D3Q19, Precision::Double),
                        Pipe(14, 24, 6.0, false), axial()});
}

// A general block split (across the pipe, and with 4 ranks across and along): edges and corners
// of the ghost layer arrive in two hops. D3Q27 single precision, BGK.
TEST(DecomposedFluid, PipeSplitAcrossMatchesOneBlockBitForBit) {
  expectSameAsOneBlock({slurry(CollisionKind::BGK, LatticeKind::D3Q27, Precision::Single),
                        Pipe(14, 24, 6.0, false), acrossAndAlong()});
}

// Periodic along the axis across ranks (the top rank's planes wrap to the bottom rank), driven
// by a body force, regularized operator.
TEST(DecomposedFluid, PeriodicPipeAcrossRanksMatchesOneBlockBitForBit) {
  FluidModel m = slurry(CollisionKind::Regularized, LatticeKind::D3Q19, Precision::Double);
  m.bodyForce = {0.0, 0.0, 2e-4};
  Scene sc{m, Pipe(14, 16, 6.0, true), axial()};
  sc.inlet = {0.0, 0.0, 0.0};
  sc.steps = 200;
  expectSameAsOneBlock(sc);
}

// k-epsilon (wall functions, halo of k, eps, nu_t, the molecular viscosity and the velocity;
// every block takes the largest sub-step count).
TEST(DecomposedFluid, KEpsilonPipeMatchesOneBlockBitForBit) {
  FluidModel m = slurry(CollisionKind::TRT, LatticeKind::D3Q19, Precision::Double);
  m.les = false;
  m.wallScheme = WallScheme::Staircase;
  m.rans.model = RansModel::KEpsilon;
  m.rans.inletLengthScale = 0.84;
  expectSameAsOneBlock({m, Pipe(14, 24, 6.0, false), axial()});
}

// The comparison can fail: a halo that loses the planes from below changes the result.
TEST(DecomposedFluid, ALostHaloIsSeen) {
  Scene sc{slurry(CollisionKind::TRT, LatticeKind::D3Q19, Precision::Double), Pipe(14, 24, 6.0, false), axial()};
  sc.steps = 20;
  const Comparison c = compareWithOneBlock(sc, /*lose=*/true);
  if (worldRank() == 0) {
    EXPECT_GT(c.differing, 100);
  }
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (worldRank() != 0) {  // one report: rank 0's
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int result = RUN_ALL_TESTS();
  MPI_Finalize();
  return result;
}
