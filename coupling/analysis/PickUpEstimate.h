#pragma once
// A scene's pick-up guessed before it runs (`ballast check`): in a vertical pipe a resting stone
// is carried once the flow past it exceeds its settling velocity in the still fluid, so the single
// stone is expected to lift when the inlet reaches that velocity, and a group to be 80 % out once
// the flow has also carried it the height of the section above the screen. For a stopped run
// (analysis.stop_at_pickup) that sets where it ends and so its run time. The drag is the unresolved
// route's single-stone law (paper Eqs. 6-8; Ganser's shape factors with coupling.drag = "ganser"),
// the slurry's viscosity that of the power law at the stone's shear rate u_t / d (as
// coupling.drag_viscosity = "stone_shear"). Neither the wall, nor the screen, nor hindered settling
// in a bed is modelled, and a group counts as out when one stone would have risen from the screen
// to the outlet: a first estimate, checked against the default scenes' runs in
// tests/coupling/run/test_pickup_scene.cpp. Whatever coupling.drag says (Gidaspow, the resolved
// table), the estimate uses Eq. 7, and the stone's shear rate whatever coupling.drag_viscosity says.
#include <optional>

#include "coupling/scene/Scene.h"
#include "coupling/unresolved/forces/Drag.h"

namespace ballast::coupling {

struct SettlingStone {
  double diameter_m, density_kg_m3;
  ShapeFactors shape;  // {1, 1}: a sphere
};

struct Settling {
  double velocity_m_s;  // u_t: submerged weight = drag
  double viscosity_Pa_s;  // the fluid's viscosity the drag law saw
  double reynolds;        // Eq. 8 at u_t (eps = 1)
};

// u_t of one stone in the still fluid under g (m/s^2) by bisection on the monotone drag, to 1e-12
// relative. A Newtonian fluid: Rheology::newtonian(mu).
Settling settlingVelocity(const SettlingStone& stone, double fluidDensity_kg_m3, const Rheology& fluid, double g_m_s2);

struct PickUpEstimate {
  Settling settling;
  std::optional<double> pickUp_s;  // the inlet first at u_t (single stone) / the group 80 % out;
                                   // none when not by run.end_time_s
  std::optional<double> stop_s;    // pickUp_s + analysis.stop_delay_s, where before run.end_time_s
};

// The estimate of a scene with stones (stones.enabled).
PickUpEstimate estimatePickUp(const Scene& s);

}  // namespace ballast::coupling
