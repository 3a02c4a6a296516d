#include "lbm/FluidDispatch.h"
#include "lbm/lattice/D3Q27.h"

namespace ballast::lbm {
std::unique_ptr<Fluid> makeFluidD3Q27_float(const FluidModel& m, const Geometry& g, const Block& b) {
  return makeFluidFor<D3Q27, float>(m, g, b);
}
}  // namespace ballast::lbm
