#pragma once
// A scene is data: what a case file says, in physical SI units, after validation. The keys and
// their units are listed in docs/case-files.md; each field below names its key.
#include <array>
#include <string>

#include "coupling/scene/CaseReader.h"
#include "lbm/Fluid.h"
#include "lbm/inlet/InletLaw.h"

namespace ballast::coupling {

struct FluidProperties {
  double density_kg_m3 = 1000.0;          // fluid.density_kg_m3
  bool powerLaw = false;                  // fluid.rheology = "newtonian" | "power_law"
  double viscosity_Pa_s = 1e-3;           // fluid.viscosity_Pa_s (Newtonian)
  double K_Pa_sn = 2.1;                   // fluid.consistency_K_Pa_sn
  double n = 0.22;                        // fluid.flow_index_n
  double floor_Pa_s = 0.01;               // fluid.viscosity_floor_Pa_s
  double cap_Pa_s = 10.0;                 // fluid.viscosity_cap_Pa_s
};

struct Domain {
  bool pipe = true;                       // domain.shape = "pipe" | "box"
  double diameter_m = 0.3;                // domain.pipe_diameter_m
  double height_m = 2.0;                  // domain.height_m
  std::array<double, 3> box_m{0, 0, 0};   // domain.box_size_m
  std::array<bool, 3> periodic{false, false, false};  // domain.periodic (box), domain.periodic_z (pipe)
  bool flowZ = true;                      // inlet at z = 0 and outlet at the top (else closed/periodic)
  lbm::WallScheme wall = lbm::WallScheme::Bouzidi;   // domain.wall = "staircase" | "bouzidi"
  std::array<double, 3> bodyForce_N_m3{0, 0, 0};      // domain.body_force_N_m3
  std::array<double, 3> gravity_m_s2{0, 0, 0};        // domain.fluid_gravity_m_s2 (rho g on the fluid)
};

struct OutputSettings {
  double vtkEvery_s = 0.0;                // output.vtk_every_s (0: none)
  double seriesEvery_s = 0.0;             // output.series_every_s (0: every step's multiple below)
  double checkpointEvery_s = 0.0;         // checkpoint.every_s (0: none)
  long long healthEvery = 50;             // run.health_check_every_steps
};

struct Scene {
  std::string name;                       // run.name
  double endTime_s = 1.0;                 // run.end_time_s
  // lattice
  lbm::FluidModel model;                  // lattice.velocity_set, lattice.collision, lattice.precision, ...
  double dx_m = 0.01;                     // lattice.dx_m
  double dt_s = 0.0;                      // lattice.dt_s (or derived from lattice.target_mach)
  double targetMach = 0.0;                // lattice.target_mach (used when dt_s is absent)
  double maxMach = 0.3;                   // lattice.max_mach: refuse scenes above
  FluidProperties fluid;
  Domain domain;
  lbm::InletLaw inlet;                    // inlet.law, ...
  lbm::InletProfile profile = lbm::InletProfile::Plug;  // inlet.profile
  double outletPressure_Pa = 0.0;         // outlet.pressure_Pa (relative)
  OutputSettings output;
  std::string resolvedToml;               // the case after overrides and defaults
};

// Reads and validates a whole scene; throws CaseError (key, value, allowed range).
Scene readScene(CaseReader& reader);

}  // namespace ballast::coupling
