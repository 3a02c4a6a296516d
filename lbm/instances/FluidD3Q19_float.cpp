#include "lbm/FluidDispatch.h"
#include "lbm/lattice/D3Q19.h"

namespace ballast::lbm {
std::unique_ptr<Fluid> makeFluidD3Q19_float(const FluidModel& m, const Geometry& g, const Block& b, const HaloPtr& h) {
  return makeFluidFor<D3Q19, float>(m, g, b, h);
}
}  // namespace ballast::lbm
