#include "lbm/FluidDispatch.h"
#include "lbm/lattice/D3Q27.h"

namespace ballast::lbm {
std::unique_ptr<Fluid> makeFluidD3Q27_double(const FluidModel& m, const Geometry& g, const Block& b, const HaloPtr& h) {
  return makeFluidFor<D3Q27, double>(m, g, b, h);
}
}  // namespace ballast::lbm
