#include "dem/neighbor/LinkedCells.h"
#include "dem/config/Parallel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ballast::dem {

namespace {

struct Grid {
  Eigen::Vector3d origin;
  double cell;
  std::array<long, 3> dims;

  std::array<long, 3> cellOf(const Eigen::Vector3d& x) const {
    std::array<long, 3> c{};
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(static_cast<long>((x[a] - origin[a]) / cell), 0L, dims[a] - 1);
    return c;
  }
  long flat(const std::array<long, 3>& c) const { return (c[2] * dims[1] + c[1]) * dims[0] + c[0]; }
  long count() const { return dims[0] * dims[1] * dims[2]; }
};

// Bounding box of the stones, cells no smaller than `minCell`, at most ~8 cells per stone.
Grid makeGrid(const std::vector<Eigen::Vector3d>& position, double minCell) {
  Eigen::Vector3d lo = position.front(), hi = position.front();
  for (const auto& x : position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double maxCells = 8.0 * static_cast<double>(position.size()) + 64.0;
  const Eigen::Vector3d extent = (hi - lo).array() + minCell;
  const double cell = std::max(minCell, std::cbrt(extent.prod() / maxCells));
  Grid g{lo, cell, {}};
  for (int a = 0; a < 3; ++a) g.dims[a] = static_cast<long>(extent[a] / cell) + 1;
  return g;
}

}  // namespace

std::vector<ParticlePair> findCandidatePairs(const std::vector<Eigen::Vector3d>& position,
                                             const std::vector<double>& radius, double skin) {
  const long n = static_cast<long>(position.size());
  if (n < 2) return {};
  for (long i = 0; i < n; ++i)  // a blown-up stone would make the grid's cell count meaningless
    if (!position[i].allFinite())
      throw std::runtime_error("DEM: stone " + std::to_string(i) + " has a non-finite position");
  const double rMax = *std::max_element(radius.begin(), radius.end());
  const Grid grid = makeGrid(position, 2.0 * rMax + skin);

  // Counting sort of stones into cells; within a cell stones keep increasing index.
  std::vector<long> cellOf(static_cast<std::size_t>(n));
  std::vector<long> start(static_cast<std::size_t>(grid.count() + 1), 0);
  for (long i = 0; i < n; ++i) {
    cellOf[i] = grid.flat(grid.cellOf(position[i]));
    ++start[cellOf[i] + 1];
  }
  for (long c = 0; c < grid.count(); ++c) start[c + 1] += start[c];
  std::vector<int> members(static_cast<std::size_t>(n));
  std::vector<long> fill(start.begin(), start.end() - 1);
  for (long i = 0; i < n; ++i) members[fill[cellOf[i]]++] = static_cast<int>(i);

  std::vector<std::vector<int>> partners(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(dynamic, 64) if (n >= kMinParallelLoop)
  for (long i = 0; i < n; ++i) {
    const auto c = grid.cellOf(position[i]);
    auto& mine = partners[i];
    for (long dz = -1; dz <= 1; ++dz)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dx = -1; dx <= 1; ++dx) {
          const std::array<long, 3> nc{c[0] + dx, c[1] + dy, c[2] + dz};
          if (nc[0] < 0 || nc[1] < 0 || nc[2] < 0 || nc[0] >= grid.dims[0] ||
              nc[1] >= grid.dims[1] || nc[2] >= grid.dims[2])
            continue;
          const long f = grid.flat(nc);
          for (long m = start[f]; m < start[f + 1]; ++m) {
            const int j = members[m];
            const double reach = radius[i] + radius[j] + skin;
            if (j > i && (position[i] - position[j]).squaredNorm() < reach * reach)
              mine.push_back(j);
          }
        }
    std::sort(mine.begin(), mine.end());
  }

  std::vector<ParticlePair> pairs;
  for (long i = 0; i < n; ++i)
    for (int j : partners[i]) pairs.push_back({static_cast<int>(i), j});
  return pairs;
}

}  // namespace ballast::dem
