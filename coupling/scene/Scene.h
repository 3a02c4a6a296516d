#pragma once
// A scene is data: what a case file says, in physical SI units, after validation. The keys and
// their units are listed in docs/case-files.md; each field below names its key.
#include <array>
#include <string>

#include "coupling/scene/CaseReader.h"
#include "dem/material/PairTable.h"
#include "lbm/Fluid.h"
#include "lbm/inlet/InletLaw.h"

namespace ballast::coupling {

inline constexpr double kGravity_m_s2 = 9.81;  // stones fall along -z (the pipe axis) at g

struct Rheology;  // coupling/unresolved/forces/LocalFluid.h

struct FluidProperties {
  double density_kg_m3 = 1000.0;          // fluid.density_kg_m3
  bool powerLaw = false;                  // fluid.rheology = "newtonian" | "power_law"
  double viscosity_Pa_s = 1e-3;           // fluid.viscosity_Pa_s (Newtonian)
  double K_Pa_sn = 2.1;                   // fluid.consistency_K_Pa_sn
  double n = 0.22;                        // fluid.flow_index_n
  double floor_Pa_s = 0.01;               // fluid.viscosity_floor_Pa_s
  double cap_Pa_s = 10.0;                 // fluid.viscosity_cap_Pa_s
};

// The viscosity law a stone's drag sees (Eq. 12 with its floor and cap, or the constant mu).
Rheology stoneRheology(const FluidProperties& f);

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

// [stones]: a stone group resting on the support screen at the pipe bottom (paper Fig. 2).
struct StoneSettings {
  bool enabled = false;                   // the section is present
  double diameter_m = 0.03;               // stones.diameter_m (one size)
  double density_kg_m3 = 2650.0;          // stones.density_kg_m3 (Table 3; Table 1: 2140)
  double shapeFactor = 1.0;               // stones.shape_factor: sphericity [-] (Tables 1, 3: 0.91), coupling.drag = "ganser" or "gidaspow"
  long count = 0;                         // stones.count, or
  double totalMass_kg = 0.0;              // stones.total_mass_kg (exactly one of the two)
  double screenHeight_m = 0.05;           // stones.screen_height_m above the inlet
  double youngsModulus_Pa = 5e7;          // stones.youngs_modulus_Pa (docs/dem.md)
  double poisson = 0.25;                  // stones.poisson_ratio
  double settleMaxTime_s = 5.0;           // stones.settle_max_time_s: the bed forms before the flow
  long long seed = 1;                     // stones.seed (insertion lattice jitter)
  double liftHeight_m = 0.0;              // stones.lift_height_m: "lifted" above the settled bed top + this (0: one diameter)
  // Contact coefficients, Table 3 unless told: stones.restitution, stones.sliding_friction,
  // stones.rolling_friction between stones; stones.wall_restitution, ..._sliding_friction,
  // ..._rolling_friction between a stone and the pipe wall or the screen.
  dem::PairProperties stoneStone = dem::table3BallastBallast();
  dem::PairProperties stoneWall = dem::table3BallastWall();
  // One stone, not a group (its pick-up is the lift, a group's is 80 % out; tools/report/report.py
  // tells them apart the same way).
  bool single() const { return count == 1; }
};

// [coupling]: how the fluid and the stones exchange momentum.
struct CouplingSettings {
  bool resolved = false;                  // coupling.route = "unresolved" | "resolved"
  // resolved route (coupling/resolved/):
  bool bouzidi = true;                    // coupling.sphere_boundary = "bouzidi" | "simple"
  bool lubrication = true;                // coupling.lubrication
  bool averageTwoSteps = false;           // coupling.average_two_steps
  // unresolved route (coupling/unresolved/):
  std::string drag = "schiller_naumann";  // coupling.drag = "schiller_naumann" | "ganser" | "gidaspow" | "table"
  std::string dragTablePath;              // coupling.drag_table_csv (ballast drag's drag.csv), with "table"
  bool selfInducedCorrection = true;      // coupling.self_induced_correction
  bool buoyancy = true;                   // coupling.buoyancy
  bool convection = true;                 // coupling.pressure_gradient_convection
  bool saffman = true;                    // coupling.saffman
  bool magnus = true;                     // coupling.magnus
  bool turbulentDispersion = false;       // coupling.turbulent_dispersion (needs rans.model)
  bool particleShearRate = true;          // coupling.drag_viscosity = "stone_shear" | "cell"
  double kernelRadiusFactor = 3.0;        // coupling.kernel_radius_factor (x stone radius)
  double voidFractionMin = 0.05;          // coupling.void_fraction_min
  int demSubsteps = 0;                    // coupling.dem_substeps (0: as few as the DEM allows)
  // coupling.dem_decomposition = "replicated" | "slabs": under ballast-mpi, every rank integrates
  // every stone, or only those of its slab of the pipe (both routes; same results)
  bool demSlabs = false;
};

// [rans]: Reynolds-averaged turbulence (k-epsilon); exclusive with les.enabled.
struct RansInput {
  lbm::RansModel model = lbm::RansModel::None;  // rans.model = "none" | "k_epsilon" | "lam_bremhorst"
  double inletIntensity = 0.05;                 // rans.inlet_intensity: k_in = 3/2 (I U)^2
  double lengthScale_m = 0.0;                   // rans.inlet_length_scale_m (0: 0.07 x pipe diameter / box width)
  double eddyViscosityCap_m2_s = 0.0;           // rans.eddy_viscosity_cap_m2_s (0: tau <= 2, nu_t = 1/2 lattice)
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
  bool refuseBelowTauLimit = true;        // lattice.stability_limit = "refuse" | "warn" (stability maps)
  RansInput rans;                         // [rans]
  FluidProperties fluid;
  Domain domain;
  lbm::InletLaw inlet;                    // inlet.law, ...
  lbm::InletProfile profile = lbm::InletProfile::Plug;  // inlet.profile
  double outletPressure_Pa = 0.0;         // outlet.pressure_Pa (relative)
  StoneSettings stones;
  double pumpMargin = 0.2;                // analysis.pump_margin: u_min = (1 + margin) u_pick
  bool stopAtPickUp = false;              // analysis.stop_at_pickup: end the run after the pick-up
  double stopDelay_s = 0.2;               // analysis.stop_delay_s: ... this long after it
  CouplingSettings coupling;
  OutputSettings output;
  std::string resolvedToml;               // the case after overrides and defaults
};

// Reads and validates a whole scene; throws CaseError (key, value, allowed range).
Scene readScene(CaseReader& reader);

}  // namespace ballast::coupling
