#include "lbm/FluidDispatch.h"
#include "lbm/lattice/D3Q19.h"

namespace ballast::lbm {
std::unique_ptr<Fluid> makeFluidD3Q19_double(const FluidModel& m, const Geometry& g, const Block& b) {
  return makeFluidFor<D3Q19, double>(m, g, b);
}
}  // namespace ballast::lbm
