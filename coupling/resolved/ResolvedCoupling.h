#pragma once
// Four-way coupling of resolved stones (dem::World) with the lattice fluid (lbm::Fluid), one
// fluid step at a time (the waLBerla "PSM/MEM coupling loop"):
//   1. map every stone onto the lattice (cells covered / uncovered, refill, links);
//   2. one fluid step; the boundary hook bounces back on the stone links and sums the Galilean-
//      invariant momentum exchange (momentum_exchange/);
//   3. hydrodynamic force and torque in SI, optionally averaged over the last two fluid steps
//      (damps the explicit-coupling oscillation of light stones, Ladd & Verberg 2001 Sec. 5);
//   4. plus buoyancy F_b = -rho_f V g (the fluid has no gravity: it solves for p - rho_f g.x, so
//      the hydrostatic part of the pressure force is added here), plus the lubrication correction
//      for gaps below one cell (lubrication/), evaluated in every DEM sub-step;
//   5. the DEM runs `subcycles` steps of dt_fluid / subcycles with the hydrodynamic load held.
// Units: positions in m, the lattice's global cell (0,0,0) has its lower corner at `origin_m`.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "coupling/parallel/DemSlabs.h"
#include "coupling/resolved/lubrication/GapViscosity.h"
#include "coupling/resolved/lubrication/Lubrication.h"
#include "coupling/resolved/mapping/SphereMapping.h"
#include "coupling/resolved/momentum_exchange/MomentumExchange.h"
#include "dem/World.h"
#include "lbm/Fluid.h"

namespace ballast::coupling {

struct ResolvedParams {
  double dx_m = 0.0, dt_s = 0.0;
  double fluidDensity_kg_m3 = 1000.0;
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d(0.0, 0.0, -9.81);  // same vector the DEM uses
  SphereBoundary boundary = SphereBoundary::Bouzidi;
  int subcycles = 0;              // DEM steps per fluid step; 0: smallest count the DEM allows
  bool averageTwoSteps = false;   // hold the mean of the last two fluid steps' loads
  bool lubrication = true;
  double lubricationMinGap = 0.01;  // h_min as a fraction of the reduced radius
  std::vector<dem::Wall> walls;     // the walls the DEM has, for stone-wall lubrication
  // coupling.dem_decomposition = "slabs": on several blocks each integrates the sub-steps of the
  // stones in its slab only (coupling/parallel/DemSlabs.h); the same results, bit for bit.
  bool demSlabs = false;
};

// Mass bookkeeping of the covered / uncovered cells (lattice mass units, rho = 1 per cell).
struct MappingMassReport {
  std::size_t covered = 0, uncovered = 0;
  double massRemoved = 0.0, massAdded = 0.0;  // since the first mapping
  double initialSolidMass = 0.0;                // fluid mass the first mapping took (placement)
  double net() const { return massAdded - massRemoved; }
};

class ResolvedCoupling {
 public:
  ResolvedCoupling(lbm::Fluid& fluid, dem::World& world, ResolvedParams params);

  void step();  // one fluid step + its DEM sub-cycles

  // Hydrodynamic load (momentum exchange only, SI; buoyancy and the lubrication force, re-evaluated
  // in each DEM sub-step, come on top).
  const std::vector<Eigen::Vector3d>& hydroForce() const { return hydroForce_; }
  const MappingMassReport& massReport() const { return mass_; }
  int subcycles() const { return subcycles_; }
  const SphereMapping& mapping() const { return mapping_; }
  std::vector<LatticeSphere> latticeSpheres() const;

  // Checkpoint (Simulation): the last mapping's owners, the previous step's loads (averaging) and
  // the mass bookkeeping, as doubles; importState() needs the fluid and DEM state restored first.
  std::vector<double> exportState() const;
  void importState(const std::vector<double>& state);
  // With DEM slabs: the World with its contacts (collective; coupling/parallel/DemSlabs.h), and
  // the stones that moved into this block's slab so far.
  const dem::World& wholeWorld();
  std::uint64_t stonesMoved() const { return slabs_ ? slabs_->stonesMoved() : 0; }

 private:
  Eigen::Vector3d lubricationOn(const dem::Particles& P, std::size_t i, const std::vector<int>& near);
  double viscosityNear(const Eigen::Vector3d& x_m);
  template <class Gap>
  void forEachGap(const dem::Particles& P, std::size_t i, const std::vector<int>& near, double cutoff_m, Gap gap) const;
  void subcycleInSlabs(const std::vector<Eigen::Vector3d>& torque, double dt);
  void prepareLubrication();
  void findNearStones();

  lbm::Fluid& fluid_;
  dem::World& world_;
  ResolvedParams p_;
  SphereMapping mapping_;
  MomentumExchange exchange_;
  std::vector<LatticeSphere> spheres_;
  std::vector<HydroLoad> load_, previousLoad_;
  std::vector<Eigen::Vector3d> hydroForce_, totalForce_;
  MappingMassReport mass_;
  int subcycles_ = 1;
  bool mapped_ = false;
  GapViscosity gaps_;                      // the gaps' viscosities after the last fluid step
  std::vector<std::vector<int>> nearStones_;  // per stone: the stones its gaps may reach this fluid step
  double nearRange_m_ = 0.0;                  // ... the gap below which they are listed
  std::vector<Eigen::Vector3d> midpoints_;    // scratch of prepareLubrication
  std::unique_ptr<DemSlabs> slabs_;           // ResolvedParams::demSlabs on several blocks; else null
};

}  // namespace ballast::coupling
