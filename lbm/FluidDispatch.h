#pragma once
// Run-time model -> compile-time kernel. Each (lattice, precision) pair is instantiated in its own
// translation unit (lbm/instances/) so the build parallelises.
#include <memory>

#include "lbm/FluidImpl.h"
#include "lbm/collision/BGK.h"
#include "lbm/collision/Regularized.h"
#include "lbm/collision/TRT.h"
#include "lbm/rheology/LocalRelaxation.h"

namespace ballast::lbm {

template <class L, class T, class Collision, class Relaxation, class Forcing>
std::unique_ptr<Fluid> build(const FluidModel& m, const Geometry& g, const Block& b, const HaloPtr& h, Collision c, Relaxation r,
                             Forcing f) {
  return std::make_unique<FluidImpl<L, T, Collision, Relaxation, Forcing>>(
      m, g, b, h, StreamCollide<L, T, Collision, Relaxation, Forcing>{c, r, f});
}

template <class L, class T, class Collision, class Relaxation>
std::unique_ptr<Fluid> withForcing(const FluidModel& m, const Geometry& g, const Block& b, const HaloPtr& h, Collision c, Relaxation r) {
  const auto& F = m.bodyForce;
  if (m.volumeAveraged) {
    VolumeAveragedForce f;
    for (int a = 0; a < 3; ++a) f.uniform[a] = F[a];
    return build<L, T>(m, g, b, h, c, r, f);
  }
  if (F[0] != 0.0 || F[1] != 0.0 || F[2] != 0.0) return build<L, T>(m, g, b, h, c, r, UniformForce{{F[0], F[1], F[2]}});
  return build<L, T>(m, g, b, h, c, r, NoForce{});
}

template <class L, class T, class Collision, class Viscosity>
std::unique_ptr<Fluid> withTurbulence(const FluidModel& m, const Geometry& g, const Block& b, const HaloPtr& h, Collision c,
                                      Viscosity v) {
  if (m.les && m.lesModel == LesModel::Smagorinsky)
    return withForcing<L, T>(m, g, b, h, c, LocalRelaxation<Viscosity, Smagorinsky>{v, {m.smagorinsky}});
  if (m.les || m.rans.model != RansModel::None)  // WALE or k-epsilon: a per-cell nu_t field
    return withForcing<L, T>(m, g, b, h, c, LocalRelaxation<Viscosity, ObservedEddyViscosity>{v, {}});
  return withForcing<L, T>(m, g, b, h, c, LocalRelaxation<Viscosity, NoTurbulence>{v, {}});
}

template <class L, class T, class Collision>
std::unique_ptr<Fluid> withRheology(const FluidModel& m, const Geometry& g, const Block& b, const HaloPtr& h, Collision c) {
  if (m.powerLaw)
    return withTurbulence<L, T>(m, g, b, h, c, powerLawOf(m));
  return withTurbulence<L, T>(m, g, b, h, c, NewtonianViscosity{m.nu});
}

template <class L, class T>
std::unique_ptr<Fluid> makeFluidFor(const FluidModel& m, const Geometry& g, const Block& b, const HaloPtr& h) {
  switch (m.collision) {
    case CollisionKind::BGK: return withRheology<L, T>(m, g, b, h, BGK<L>{});
    case CollisionKind::TRT: return withRheology<L, T>(m, g, b, h, TRT<L>{m.trtMagic});
    case CollisionKind::Regularized: return withRheology<L, T>(m, g, b, h, Regularized<L>{});
  }
  return nullptr;
}

}  // namespace ballast::lbm
