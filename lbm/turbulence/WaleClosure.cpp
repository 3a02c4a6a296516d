#include "lbm/turbulence/WaleClosure.h"

#include <algorithm>

#include "lbm/turbulence/Wale.h"

namespace ballast::lbm {

WaleClosure::WaleClosure(const Block& b, double cw, double nuTMax)
    : block_(b), neighbour_(b.axisOffsets()), cw_(cw), nuTMax_(nuTMax) {
  for (auto& v : u_) v.assign(b.cellCount(), 0.0);
  nuT_.assign(b.cellCount(), 0.0);
}

// A uniform flow has no gradient: nu_t = 0 until the first step has been observed.
void WaleClosure::initialize(double /*u*/) { std::fill(nuT_.begin(), nuT_.end(), 0.0); }

void WaleClosure::gradient(const CellFlags& flags, std::size_t i, double (&g)[3][3]) const {
  for (int j = 0; j < 3; ++j) {
    const std::size_t down = std::size_t(std::ptrdiff_t(i) + neighbour_[std::size_t(2 * j)]);
    const std::size_t up = std::size_t(std::ptrdiff_t(i) + neighbour_[std::size_t(2 * j + 1)]);
    const bool hasUp = flowing(flags[up]), hasDown = flowing(flags[down]);
    const std::size_t hi = hasUp ? up : i, lo = hasDown ? down : i;
    const double span = double(hasUp) + double(hasDown);
    for (int a = 0; a < 3; ++a) g[a][j] = span > 0.0 ? (u_[a][hi] - u_[a][lo]) / span : 0.0;
  }
}

void WaleClosure::update(const CellFlags& flags, PlaneExchange& halo) {
  exchangeFields(block_, halo, {&u_[0], &u_[1], &u_[2]}, haloBuffers_);
  const Block& b = block_;
#pragma omp parallel for collapse(2) schedule(static)
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) {
        const std::size_t i = b.index(x, y, z);
        if (flags[i] != CellType::Fluid) {
          nuT_[i] = 0.0;
          continue;
        }
        double g[3][3];
        gradient(flags, i, g);
        nuT_[i] = std::min(waleEddyViscosity(g, cw_), nuTMax_);
      }
}

}  // namespace ballast::lbm
