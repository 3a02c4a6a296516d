// Void fraction of stones larger than cells (coupling/unresolved/mapping/). References:
// elementary geometry (disk segment and spherical cap areas/volumes, sphere volume) and the
// bound on how much volume a translated sphere sweeps (pi R^2 delta for a shift delta), and the
// one-block mapping as the reference of a mapping split into blocks.
#include <gtest/gtest.h>

#include <barrier>
#include <cmath>
#include <cstring>
#include <memory>
#include <thread>

#include "coupling/unresolved/mapping/SphereCellOverlap.h"
#include "coupling/unresolved/mapping/VoidFraction.h"
#include "lbm/geometry/Box.h"
#include "lbm/geometry/Pipe.h"
#include "lbm/geometry/Voxelize.h"

using namespace ballast;
using namespace ballast::coupling;

TEST(DiskRectangle, ClosedFormCases) {
  const double r = 1.3;
  EXPECT_NEAR(diskRectangleArea(r, -2, 2, -2, 2), M_PI * r * r, 1e-14);
  EXPECT_NEAR(diskRectangleArea(r, 0, 2, -2, 2), 0.5 * M_PI * r * r, 1e-14);
  EXPECT_NEAR(diskRectangleArea(r, 0, 2, 0, 2), 0.25 * M_PI * r * r, 1e-14);
  EXPECT_NEAR(diskRectangleArea(r, -0.5, 0.5, -0.5, 0.5), 1.0, 1e-14);  // square inside the disk
  // Circular segment beyond the chord x = a: r^2 acos(a/r) - a sqrt(r^2 - a^2).
  const double a = 0.4;
  EXPECT_NEAR(diskRectangleArea(r, a, 5, -5, 5), r * r * std::acos(a / r) - a * std::sqrt(r * r - a * a), 1e-13);
}

TEST(SphereBox, CapOctantAndWholeSphere) {
  const double R = 1.7;
  const std::array<double, 3> c{0.2, -0.3, 0.4};
  const double V = 4.0 / 3.0 * M_PI * R * R * R;
  // Octant and quarter through the centre.
  EXPECT_NEAR(sphereBoxVolume(c, R, c, {9, 9, 9}), V / 8.0, 1e-12 * V);
  EXPECT_NEAR(sphereBoxVolume(c, R, {c[0], c[1], -9}, {9, 9, 9}), V / 4.0, 1e-12 * V);
  // Spherical caps cut by x = const (x is the hard axis: the integral runs over z).
  for (double a : {-1.2, 0.3, 1.1, 1.69}) {
    const double h = R - a;
    EXPECT_NEAR(sphereBoxVolume(c, R, {c[0] + a, -9, -9}, {9, 9, 9}), M_PI * h * h * (3 * R - h) / 3.0, 1e-9 * V) << a;
  }
  // Summed over unit cells the sphere's volume is recovered.
  for (double Rs : {0.5, 1.0, 2.5, 3.7}) {
    double sum = 0.0;
    const int n = int(Rs) + 2;
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j)
        for (int k = -n; k <= n; ++k)
          sum += sphereBoxVolume({0.31, 0.77, 0.12}, Rs, {double(i), double(j), double(k)}, {i + 1.0, j + 1.0, k + 1.0});
    EXPECT_NEAR(sum / (4.0 / 3.0 * M_PI * Rs * Rs * Rs), 1.0, 1e-10) << Rs;
  }
}

TEST(SphereBox, KernelRuleAgreesWithTheExactOverlap) {
  // The shared-node rule of the smoothing kernel against the exact cell volumes: the sum is the
  // ball's volume to round-off (the corner areas telescope at every node), a cell within 2e-3.
  for (double R : {1.5, 3.0, 7.5}) {
    const std::array<double, 3> c{0.37, 0.81, 0.23};
    const int n = int(R) + 2;
    std::vector<double> v;
    ballCellVolumes(c, R, {-n, -n, -n}, {n, n, n}, v);
    double sum = 0.0, worst = 0.0;
    for (int k = -n; k <= n; ++k)
      for (int j = -n; j <= n; ++j)
        for (int i = -n; i <= n; ++i) {
          const double a = v[(std::size_t(k + n) * (2 * n + 1) + (j + n)) * (2 * n + 1) + (i + n)];
          sum += a;
          worst = std::max(worst, std::abs(a - sphereBoxVolume(c, R, {double(i), double(j), double(k)}, {i + 1.0, j + 1.0, k + 1.0})));
        }
    EXPECT_NEAR(sum / (4.0 / 3.0 * M_PI * R * R * R), 1.0, 1e-12) << R;
    EXPECT_LT(worst, 2e-3) << R;
  }
}

namespace {
double totalSolid(const VoidFraction& vf) { return vf.solidVolume(); }
}  // namespace

TEST(VoidFraction, SolidVolumeEqualsStoneVolumeInsideAndAtThePipeWall) {
  // A 20-cell pipe (a 0.3 m pipe in 15 mm cells); stones of 1 to 5 cells in diameter (15-75 mm).
  const lbm::Block b({22, 22, 30});
  lbm::Pipe pipe(22, 30, 10.0, false);
  const lbm::CellFlags flags = lbm::voxelize(b, pipe);
  for (double smoothing : {1.0, 2.0}) {
    VoidFraction vf(b, flags, {smoothing, 1e-3});
    std::vector<LatticeSphere> s;
    double V = 0.0;
    const double radii[] = {0.5, 1.0, 1.5, 2.5};
    for (int k = 0; k < 4; ++k) {
      LatticeSphere l;
      l.radius = radii[k];
      l.centre = Eigen::Vector3d(11.0 + 3.1 * k - 4.0, 11.3, 5.0 + 6.0 * k);
      s.push_back(l);
      V += 4.0 / 3.0 * M_PI * std::pow(l.radius, 3);
    }
    s[3].centre[0] = 11.0 + 10.0 - 1.0;  // the 75 mm stone touches the wall: 1.5 cells of it are outside
    vf.map(s);
    EXPECT_NEAR(totalSolid(vf) / V, 1.0, 1e-12) << smoothing;
    for (std::size_t k = 0; k < s.size(); ++k) {
      double w = 0.0;
      for (double x : vf.footprint(k).weight) w += x;
      EXPECT_NEAR(w, 1.0, 1e-13);
    }
  }
}

TEST(VoidFraction, MovingStoneChangesTheFieldSmoothly) {
  // A stone moving by delta changes any cell's solid volume by at most the volume it sweeps,
  // pi R^2 delta (no jumps), and the field it leaves behind is continuous in the position.
  const lbm::Block b({12, 12, 12});
  lbm::Box box({12, 12, 12}, {false, false, false});
  const lbm::CellFlags flags = lbm::voxelize(b, box);
  VoidFraction vf(b, flags, {1.0, 1e-3, 0.0});
  LatticeSphere s;
  s.radius = 1.0;  // a 30 mm stone in 15 mm cells
  const double delta = 0.01;
  std::vector<double> last;
  double maxChange = 0.0;
  for (int k = 0; k <= 300; ++k) {
    s.centre = Eigen::Vector3d(4.2 + k * delta, 5.5 + 0.3 * k * delta, 6.1);
    vf.map({s});
    if (!last.empty())
      for (std::size_t i = 0; i < last.size(); ++i) maxChange = std::max(maxChange, std::abs(vf.epsilon()[i] - last[i]));
    last = vf.epsilon();
  }
  const double bound = M_PI * s.radius * s.radius * delta * std::sqrt(1.0 + 0.09);
  RecordProperty("max_cell_change", std::to_string(maxChange));
  EXPECT_GT(maxChange, 0.05 * bound);  // the field does move
  EXPECT_LE(maxChange, bound);
}

TEST(VoidFraction, RefusesBadParameters) {
  const lbm::Block b({4, 4, 4});
  lbm::Box box({4, 4, 4}, {false, false, false});
  const lbm::CellFlags flags = lbm::voxelize(b, box);
  EXPECT_THROW(VoidFraction(b, flags, {0.5, 0.05}), std::invalid_argument);
  EXPECT_THROW(VoidFraction(b, flags, {1.0, 0.0}), std::invalid_argument);
}

namespace {
// Two blocks in two threads that meet in one shared sum, as MPI_Allreduce makes them meet: each
// thread posts its values, both wait, both add the two posts in rank order.
struct SharedSum {
  std::barrier<> meet{2};
  std::vector<double> posted[2];
};

class TwoThreadBlocks final : public lbm::PlaneExchange {
 public:
  TwoThreadBlocks(int rank, std::shared_ptr<SharedSum> s) : rank_(rank), s_(std::move(s)) {}
  bool linked(int, int) const override { return false; }  // the mapping itself needs no ghosts
  void exchange(int, const std::vector<double>&, const std::vector<double>&, std::vector<double>&,
                std::vector<double>&) override {}
  int rank() const override { return rank_; }
  int blockCount() const override { return 2; }
  void sumOverBlocks(std::vector<double>& v) const override {
    s_->posted[rank_] = v;
    s_->meet.arrive_and_wait();
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = s_->posted[0][i] + s_->posted[1][i];
    s_->meet.arrive_and_wait();  // nobody posts again before both have read
  }

 private:
  int rank_;
  std::shared_ptr<SharedSum> s_;
};
}  // namespace

// A pipe split along its axis into two blocks (planes 0-14 and 15-29), stones across the face and
// inside either block, the smoothing kernel of the default scenes (3 R). Reference: the same
// mapping on one block. The weights are normalised by totals over both blocks
// (mapping/FootprintSums.h), so every weight and every cell's eps must be equal bit for bit, and
// the footprints of the two blocks together must be the one-block footprint, cell for cell.
// Negative control (run once): with each block's total summed before the exchange, the weights of
// the straddling stones differ in the last bits (stone 2: 7.3460649859412531e-07 against ...573e-07).
TEST(VoidFraction, SplitAlongTheAxisMatchesOneBlockBitForBit) {
  const int n = 22, nz = 30;
  lbm::Pipe pipe(n, nz, 10.0, false);
  const lbm::Block whole({n, n, nz});
  const lbm::Block part[2] = {lbm::Block({n, n, 15}, {0, 0, 0}), lbm::Block({n, n, 15}, {0, 0, 15})};
  std::vector<LatticeSphere> s;
  const double z[] = {14.6, 15.2, 15.0, 4.0, 25.0, 13.1};
  for (int k = 0; k < 6; ++k) {
    LatticeSphere l;
    l.radius = 0.5 + 0.4 * k;
    l.centre = Eigen::Vector3d(11.0 + 1.3 * (k - 3), 10.7 + 0.5 * k, z[k]);
    s.push_back(l);
  }
  const VoidFractionParams p{3.0, 0.05};
  const lbm::CellFlags wholeFlags = lbm::voxelize(whole, pipe);
  VoidFraction one(whole, wholeFlags, p);
  one.map(s);

  auto shared = std::make_shared<SharedSum>();
  std::vector<lbm::CellFlags> flags{lbm::voxelize(part[0], pipe), lbm::voxelize(part[1], pipe)};
  std::vector<std::unique_ptr<TwoThreadBlocks>> blocks;
  std::vector<std::unique_ptr<VoidFraction>> split;
  for (int r = 0; r < 2; ++r) {
    blocks.push_back(std::make_unique<TwoThreadBlocks>(r, shared));
    split.push_back(std::make_unique<VoidFraction>(part[r], flags[std::size_t(r)], p, blocks.back().get()));
  }
  std::thread other([&] { split[1]->map(s); });
  split[0]->map(s);
  other.join();

  auto global = [](const lbm::Block& b, std::size_t i) {
    const auto c = b.coords(i);
    return std::array<int, 3>{c[0] + b.origin[0], c[1] + b.origin[1], c[2] + b.origin[2]};
  };
  int straddling = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Footprint& f = one.footprint(k);
    std::size_t m = 0;
    for (int r = 0; r < 2; ++r) {
      const Footprint& g = split[std::size_t(r)]->footprint(k);
      straddling += r == 1 && !g.cell.empty() && m > 0;
      for (std::size_t j = 0; j < g.cell.size(); ++j, ++m) {
        ASSERT_LT(m, f.cell.size()) << "stone " << k;
        EXPECT_EQ(global(part[r], g.cell[j]), global(whole, f.cell[m])) << "stone " << k;
        EXPECT_EQ(std::memcmp(&g.weight[j], &f.weight[m], sizeof(double)), 0)
            << "stone " << k << ": weight " << g.weight[j] << " against " << f.weight[m];
      }
    }
    EXPECT_EQ(m, f.cell.size()) << "stone " << k;
  }
  EXPECT_GE(straddling, 3);  // the test covers footprints cut by the face
  for (int r = 0; r < 2; ++r)
    for (int zz = 0; zz < 15; ++zz)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          const double a = split[std::size_t(r)]->epsilon()[part[r].index(x, y, zz)];
          const double b = one.epsilon()[whole.index(x, y, zz + part[r].origin[2])];
          ASSERT_EQ(std::memcmp(&a, &b, sizeof(double)), 0) << "cell " << x << ", " << y << ", " << zz + part[r].origin[2];
        }
}
