#include "coupling/resolved/lubrication/GapViscosity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ballast::coupling {

namespace {
constexpr std::int64_t kBias = 1 << 20, kMask = (std::int64_t(1) << 21) - 1;  // cells within 10^6 of the origin
std::int64_t key(int x, int y, int z) {
  return ((std::int64_t(z) + kBias) << 42) | ((std::int64_t(y) + kBias) << 21) | (std::int64_t(x) + kBias);
}
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

GapViscosity::GapViscosity(const lbm::Fluid& fluid)
    : fluid_(fluid), blocks_(fluid.halo()->blockCount() > 1), nu_(fluid.block().cellCount(), kNaN), near_(nu_) {}

void GapViscosity::update(const std::vector<Eigen::Vector3d>& midpoints, double reach) {
  for (std::size_t i : asked_) nu_[i] = near_[i] = kNaN;
  asked_.clear();
  if (blocks_) gather(midpoints, reach);
}

// Every block lists the same cells (the midpoints are the replicated stones'), fills those it
// holds, and the lists are summed over the blocks.
void GapViscosity::gather(const std::vector<Eigen::Vector3d>& midpoints, double reach) {
  keys_.clear();
  for (const Eigen::Vector3d& m : midpoints) {  // the cells around() reads for any midpoint within reach
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) lo[a] = int(std::floor(m[a] - reach)) - 1, hi[a] = int(std::floor(m[a] + reach)) + 1;
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) keys_.push_back(key(x, y, z));
  }
  std::sort(keys_.begin(), keys_.end());
  keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
  values_.assign(2 * keys_.size(), 0.0);  // a block that does not hold a cell adds 0
  // For a cell another block holds, cell() reads values_ itself: keys_ already lists it and its
  // value is still the 0 just assigned, so this block adds 0 for it, as it should.
  for (std::size_t k = 0; k < keys_.size(); ++k) {
    const Cell c = cell(int((keys_[k] & kMask) - kBias), int((keys_[k] >> 21 & kMask) - kBias), int((keys_[k] >> 42) - kBias));
    values_[2 * k] = c.kind, values_[2 * k + 1] = c.nu;
  }
  fluid_.halo()->sumOverBlocks(values_);
  gatheredNear_.assign(keys_.size(), kNaN);
}

// The index of a gathered global cell, or -1 for a cell the last gather did not list.
long GapViscosity::gathered(int x, int y, int z) const {
  const std::int64_t k = key(x, y, z);
  const auto it = std::lower_bound(keys_.begin(), keys_.end(), k);
  return it == keys_.end() || *it != k ? -1 : long(it - keys_.begin());
}

// Global cell (x, y, z): from the fluid when this block holds it, else (several blocks) from the
// last gather, else (one block) outside the domain.
GapViscosity::Cell GapViscosity::cell(int x, int y, int z) {
  const auto& b = fluid_.block();
  const int l[3] = {x - b.origin[0], y - b.origin[1], z - b.origin[2]};
  if (b.isInterior(l[0], l[1], l[2])) {
    const std::size_t i = b.index(l[0], l[1], l[2]);
    if (fluid_.flags()[i] != lbm::CellType::Fluid) return {2.0, 0.0};
    if (std::isnan(nu_[i]) && std::isnan(near_[i])) asked_.push_back(i);
    if (std::isnan(nu_[i])) nu_[i] = fluid_.viscosity(i);
    return {1.0, nu_[i]};
  }
  if (!blocks_) return {};
  const long k = gathered(x, y, z);
  if (k < 0)
    throw std::runtime_error("lubrication: a gap reached cell (" + std::to_string(x) + ", " + std::to_string(y) + ", " +
                             std::to_string(z) + ") of another block, beyond the cells gathered after the last fluid step");
  return {values_[2 * std::size_t(k)], values_[2 * std::size_t(k) + 1]};
}

// Kept until the next fluid step: near_ for this block's cells, gatheredNear_ for the others'.
double GapViscosity::around(const std::array<int, 3>& l) {
  const auto& b = fluid_.block();
  const int c[3] = {l[0] - b.origin[0], l[1] - b.origin[1], l[2] - b.origin[2]};
  const bool own = b.isInterior(c[0], c[1], c[2]);
  const std::size_t i = own ? b.index(c[0], c[1], c[2]) : 0;
  const long g = own || !blocks_ ? -1 : gathered(l[0], l[1], l[2]);
  double* kept = own ? &near_[i] : g >= 0 ? &gatheredNear_[std::size_t(g)] : nullptr;
  if (kept && !std::isnan(*kept)) return *kept;
  double sum = 0.0;
  int count = 0;
  for (int r = 0; r <= 1 && count == 0; ++r)
    for (int dz = -r; dz <= r; ++dz)
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const Cell n = cell(l[0] + dx, l[1] + dy, l[2] + dz);
          if (n.kind != 1.0) continue;  // outside the domain, or not fluid
          sum += n.nu;
          ++count;
        }
  const double nu = count ? sum / count : kNaN;
  if (own && count && std::isnan(nu_[i])) asked_.push_back(i);  // forgotten with the cell's own value
  if (kept) *kept = nu;
  return nu;
}

}  // namespace ballast::coupling
