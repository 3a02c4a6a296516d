#include "dem/bookkeeping/Concentration.h"

#include <algorithm>
#include <numbers>

namespace ballast::dem {

namespace {

// Volume of the sphere (centre zc, radius r) between the planes z0 and z1:
// integral of pi (r^2 - u^2) du over the overlap, u = z - zc.
double sphereSliceVolume(double zc, double r, double z0, double z1) {
  const double a = std::max(z0 - zc, -r), b = std::min(z1 - zc, r);
  if (b <= a) return 0.0;
  auto primitive = [r](double u) { return r * r * u - u * u * u / 3.0; };
  return std::numbers::pi * (primitive(b) - primitive(a));
}

}  // namespace

double volumeConcentration(const Particles& p, double pipeRadius, double height) {
  double stones = 0.0;
  for (double r : p.radius) stones += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return stones / (std::numbers::pi * pipeRadius * pipeRadius * height);
}

double slabPorosity(const Particles& p, double pipeRadius, double z0, double z1) {
  double solid = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    solid += sphereSliceVolume(p.position[i].z(), p.radius[i], z0, z1);
  return 1.0 - solid / (std::numbers::pi * pipeRadius * pipeRadius * (z1 - z0));
}

}  // namespace ballast::dem
