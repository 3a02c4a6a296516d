#include "coupling/unresolved/mapping/VoidFraction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "coupling/unresolved/mapping/SphereCellOverlap.h"

namespace ballast::coupling {

VoidFraction::VoidFraction(const lbm::Block& block, const lbm::CellFlags& flags, VoidFractionParams params,
                           const lbm::PlaneExchange* blocks)
    : block_(block), flags_(flags), p_(params), sums_(blocks), solid_(block.cellCount(), 0.0), eps_(block.cellCount(), 1.0) {
  if (!(p_.smoothing >= 1.0 && p_.smoothing <= 4.0))
    throw std::invalid_argument("void fraction smoothing = " + std::to_string(p_.smoothing) + ", allowed [1, 4]");
  if (!(p_.minimum > 0.0 && p_.minimum < 1.0))
    throw std::invalid_argument("void fraction minimum = " + std::to_string(p_.minimum) + ", allowed (0, 1)");
}

// The cells of the stone's kernel in this block, weighted by their volumes (normalised in map()).
Footprint VoidFraction::footprintOf(const LatticeSphere& s) const {
  const double R = s.radius * p_.smoothing;
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max(0, int(std::floor(s.centre[a] - R)) - block_.origin[a]);
    hi[a] = std::min(block_.size[a] - 1, int(std::floor(s.centre[a] + R)) - block_.origin[a]);
  }
  Footprint f;
  const std::array<double, 3> c{s.centre[0], s.centre[1], s.centre[2]};
  // A smoothing kernel takes all its cells at once (ballCellVolumes); the stone itself (smoothing
  // 1) takes the exact overlap cell by cell.
  std::vector<double> layerVolumes;
  const bool kernel = p_.smoothing > 1.0 && hi[0] >= lo[0] && hi[1] >= lo[1] && hi[2] >= lo[2];
  const std::array<int, 3> glo{lo[0] + block_.origin[0], lo[1] + block_.origin[1], lo[2] + block_.origin[2]};
  if (kernel) ballCellVolumes(c, R, glo, {hi[0] + block_.origin[0], hi[1] + block_.origin[1], hi[2] + block_.origin[2]}, layerVolumes);
  const int nx = hi[0] - lo[0] + 1, ny = hi[1] - lo[1] + 1;
  const int firstPlane = int(std::floor(s.centre[2] - R)), lastPlane = int(std::floor(s.centre[2] + R));
  for (int zg = firstPlane; zg <= lastPlane; ++zg) {
    const int z = zg - block_.origin[2];
    for (int y = lo[1]; z >= lo[2] && z <= hi[2] && y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x) {
        const std::size_t i = block_.index(x, y, z);
        if (flags_[i] != lbm::CellType::Fluid) continue;
        const std::array<double, 3> l{double(x + block_.origin[0]), double(y + block_.origin[1]), double(zg)};
        const double v = kernel ? layerVolumes[(std::size_t(z - lo[2]) * ny + (y - lo[1])) * nx + (x - lo[0])]
                                : sphereBoxVolume(c, R, l, {l[0] + 1.0, l[1] + 1.0, l[2] + 1.0});
        if (v <= 0.0) continue;
        f.cell.push_back(i);
        f.weight.push_back(v);
      }
    f.planeEnd.push_back(f.cell.size());
  }
  return f;
}

void VoidFraction::map(const std::vector<LatticeSphere>& spheres) {
  footprints_.resize(spheres.size());
  LatticeSphere never;
  never.centre = Eigen::Vector3d::Constant(std::nan(""));
  anchors_.resize(spheres.size(), never);
  std::vector<std::size_t> moved;
  for (std::size_t k = 0; k < spheres.size(); ++k)
    if (!((spheres[k].centre - anchors_[k].centre).norm() < p_.remapShift) || spheres[k].radius != anchors_[k].radius)
      moved.push_back(k);
  // Footprints are independent: one stone per iteration (the sums below stay serial, so the
  // field is the same for any thread count).
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t j = 0; j < moved.size(); ++j) footprints_[moved[j]] = footprintOf(spheres[moved[j]]);
  std::vector<double> total;
  sums_.sum(moved, 1, [&](std::size_t k) -> const Footprint& { return footprints_[k]; },
            [&](std::size_t k, std::size_t n, double* acc) { acc[0] += footprints_[k].weight[n]; }, total);
  for (std::size_t j = 0; j < moved.size(); ++j) {
    const LatticeSphere& s = spheres[moved[j]];
    if (!(total[j] > 0.0))
      throw std::runtime_error("void fraction: a stone at cell (" + std::to_string(s.centre[0]) + ", " +
                               std::to_string(s.centre[1]) + ", " + std::to_string(s.centre[2]) +
                               ") overlaps no fluid cell");
    for (double& w : footprints_[moved[j]].weight) w /= total[j];
    anchors_[moved[j]] = s;
  }
  accumulate(spheres);
}

void VoidFraction::restore(const std::vector<LatticeSphere>& anchors) {
  anchors_.clear();
  map(anchors);
}

void VoidFraction::accumulate(const std::vector<LatticeSphere>& spheres) {
  std::fill(solid_.begin(), solid_.end(), 0.0);
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const double V = 4.0 / 3.0 * M_PI * std::pow(spheres[k].radius, 3);
    const Footprint& f = footprints_[k];
    for (std::size_t n = 0; n < f.cell.size(); ++n) solid_[f.cell[n]] += V * f.weight[n];
  }
  clamped_ = 0;
  for (std::size_t i = 0; i < eps_.size(); ++i) {
    const double e = 1.0 - solid_[i];
    if (e < p_.minimum) ++clamped_;
    eps_[i] = std::max(e, p_.minimum);
  }
}

double VoidFraction::solidVolume() const {
  double s = 0.0;
  for (double v : solid_) s += v;
  return s;
}

}  // namespace ballast::coupling
