#pragma once
// Classical 3D Taylor-Green vortex at Re = 1600 with LES (Smagorinsky or WALE), shared by the CI test
// (test_tgv1600.cpp, 32^3), the validation test (test_tgv1600_validation.cpp, 64^3) and the
// driver (validation_main.cpp, cases/validation/tgv1600.sh, 128^3).
// Initial state (Brachet et al. 1983; 1st International Workshop on High-Order CFD Methods, C3.3):
//   u = U sin x cos y cos z, v = -U cos x sin y cos z, w = 0,
//   p = p0 + rho0 U^2/16 (cos 2x + cos 2y)(cos 2z + 2),  box 2 pi L = N cells, rho = 1 + 3 p.
// Reference for the dissipation rate eps = -dE_k/dt (units U^3/L, E_k = <rho u.u/2>/(rho0 U^2)):
// DNS peak 0.0127 at t U/L ~ 9 (spectral 512^3, van Rees et al. 2011; Brachet et al. 1983).
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <vector>

#include "lbm/Fluid.h"
#include "lbm/geometry/Box.h"

namespace ballast::lbm::tgv {

// The regularized operator with an LES closure, as every run of this vortex uses.
inline FluidModel lesModel(LesModel closure, double constant) {
  FluidModel m;
  m.collision = CollisionKind::Regularized;
  m.les = true;
  m.lesModel = closure;
  (closure == LesModel::Wale ? m.wale : m.smagorinsky) = constant;
  return m;
}

struct Result {
  std::vector<double> t, ek;  // convective time, kinetic energy / U^2
  std::optional<Instability> instability;
  double peak = 0.0, tPeak = 0.0;  // max of -dE_k/dt (central differences of the samples)
};

inline double kineticEnergy(const Fluid& f, const Block& b) {
  double e = 0.0;
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) {
        const CellState s = f.cell(b.index(x, y, z));
        e += 0.5 * s.rho * (s.u[0] * s.u[0] + s.u[1] * s.u[1] + s.u[2] * s.u[2]);
      }
  return e / double(b.interiorCount());
}

// eps = -dE_k/dt at sample i by central differences (0 at the first and last sample).
inline double dissipation(const Result& r, std::size_t i) {
  if (i == 0 || i + 1 >= r.t.size()) return 0.0;
  return -(r.ek[i + 1] - r.ek[i - 1]) / (r.t[i + 1] - r.t[i - 1]);
}

// Called after every sample with (step, t*, E_k / U^2), e.g. for a progress line.
using SampleHook = std::function<void(long, double, double)>;

// U: lattice velocity; sample: convective time between samples.
inline Result run(FluidModel m, int N, double U, double Re, double tEnd, double sample,
                  const SampleHook& onSample = {}) {
  const double L = N / (2.0 * std::numbers::pi), k = 1.0 / L;
  m.nu = U * L / Re;
  Box box({N, N, N}, {true, true, true});
  Block b({N, N, N});
  auto fluid = makeFluid(m, box, b);
  fluid->initialize([&](std::array<int, 3> g, double& rho, std::array<double, 3>& u) {
    const double x = k * (g[0] + 0.5), y = k * (g[1] + 0.5), z = k * (g[2] + 0.5);
    u = {U * std::sin(x) * std::cos(y) * std::cos(z), -U * std::cos(x) * std::sin(y) * std::cos(z), 0.0};
    rho = 1.0 + 3.0 * U * U / 16.0 * (std::cos(2 * x) + std::cos(2 * y)) * (std::cos(2 * z) + 2.0);
  });
  const double tc = L / U;
  const long total = std::lround(tEnd * tc), every = std::max(1L, std::lround(sample * tc));
  // Fluid::cell() reports the state the last step's collision saw, so it is meaningful only after
  // step(): sampling starts after the first interval (before any step it would return the initial
  // populations already streamed once, with ~k^2/2 relative velocity loss).
  Result r;
  for (long s = 1; s <= total; ++s) {
    const bool sampled = s % every == 0 || s == total;
    if (sampled) fluid->observeNextStep();
    fluid->step();
    if (!sampled) continue;
    r.instability = fluid->findInstability(0.5, 1.5, 0.5);
    if (r.instability) break;
    r.t.push_back(s / tc);
    r.ek.push_back(kineticEnergy(*fluid, b) / (U * U));
    if (onSample) onSample(s, r.t.back(), r.ek.back());
  }
  for (std::size_t i = 1; i + 1 < r.t.size(); ++i) {
    const double eps = dissipation(r, i);
    if (eps > r.peak) r.peak = eps, r.tPeak = r.t[i];
  }
  return r;
}

}  // namespace ballast::lbm::tgv
