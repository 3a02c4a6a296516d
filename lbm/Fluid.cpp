#include "lbm/Fluid.h"

#include <stdexcept>

namespace ballast::lbm {

std::unique_ptr<Fluid> makeFluidD3Q19_double(const FluidModel&, const Geometry&, const Block&, const HaloPtr&);
std::unique_ptr<Fluid> makeFluidD3Q27_double(const FluidModel&, const Geometry&, const Block&, const HaloPtr&);
#if BALLAST_SINGLE_PRECISION
std::unique_ptr<Fluid> makeFluidD3Q19_float(const FluidModel&, const Geometry&, const Block&, const HaloPtr&);
std::unique_ptr<Fluid> makeFluidD3Q27_float(const FluidModel&, const Geometry&, const Block&, const HaloPtr&);
#endif

bool singlePrecisionBuilt() { return BALLAST_SINGLE_PRECISION; }

std::unique_ptr<Fluid> makeFluid(const FluidModel& m, const Geometry& g, const Block& b, const HaloPtr& h) {
  const bool single = m.precision == Precision::Single;
  const bool q19 = m.lattice == LatticeKind::D3Q19;
#if BALLAST_SINGLE_PRECISION
  if (single) return q19 ? makeFluidD3Q19_float(m, g, b, h) : makeFluidD3Q27_float(m, g, b, h);
#else
  if (single)
    throw std::invalid_argument("lattice.precision = \"single\": this build has no single-precision kernels "
                                "(configured with -DBALLAST_SINGLE_PRECISION=OFF); allowed here: \"double\"");
#endif
  return q19 ? makeFluidD3Q19_double(m, g, b, h) : makeFluidD3Q27_double(m, g, b, h);
}

std::string FluidModel::describe() const {
  std::string s = lattice == LatticeKind::D3Q19 ? "D3Q19" : "D3Q27";
  s += collision == CollisionKind::BGK ? " BGK" : collision == CollisionKind::TRT ? " TRT" : " regularized";
  s += precision == Precision::Double ? " double" : " single";
  s += powerLaw ? ", power-law viscosity" : ", Newtonian";
  if (les) s += lesModel == LesModel::Wale ? " + WALE LES" : " + Smagorinsky LES";
  if (rans.model == RansModel::KEpsilon) s += " + k-epsilon (log-law wall functions)";
  if (rans.model == RansModel::LamBremhorst) s += " + low-Re k-epsilon (Lam-Bremhorst)";
  if (volumeAveraged) s += ", volume-averaged (void fraction, momentum and mass sources)";
  else if (bodyForce[0] != 0.0 || bodyForce[1] != 0.0 || bodyForce[2] != 0.0) s += ", uniform Guo forcing";
  s += wallScheme == WallScheme::Bouzidi ? ", Bouzidi curved walls" : ", staircase walls";
  if (absorbingOutlet) s += ", absorbing outlet";
  return s;
}

}  // namespace ballast::lbm
