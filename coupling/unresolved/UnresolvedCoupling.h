#pragma once
#include <array>
#include <cstdint>
#include <memory>
// The unresolved route's CFD-DEM loop (paper Sec. 2.3), one fluid step at a time:
//   1. void fraction eps from the stones (mapping/VoidFraction.h) and the fluid they displaced
//      since the last step, for the volume-averaged fluid (lbm VolumeAveragedForce, Eqs. 3-4);
//   2. the fluid seen by each stone: velocity, vorticity, convective acceleration and apparent
//      viscosity averaged over its footprint with the same weights (forces/LocalFluid.h);
//   3. each stone's drag coefficient beta_i = |F_d| / |u_s - u_b| (Eqs. 6-8 with the self-induced
//      velocity correction, or Gidaspow) is spread over its cells: the fluid step treats the drag
//      -beta (u - u_b) implicitly (stable in dense beds of viscous slurry); the lifts (Eqs. 10-11)
//      and the deferred correction of the last step go in explicitly (Eq. 5);
//   4. one fluid step; the drag it applied is summed back per stone from the new cell velocities;
//   5. the DEM runs `subcycles` steps with drag beta_i (u_new - u_b(t)) re-evaluated from the
//      stone's current velocity (stable when the stone's response time is shorter than the fluid
//      step), lifts, buoyancy and the rotational drag torque. What the stone received beyond what
//      the fluid gave is given to the fluid next step, so the exchanged momentum cancels to
//      round-off up to that one deferred step.
// Eq. 9 models grad p from the flow, not from the lattice's own pressure: that carries the
// acoustic waves of the weakly compressible fluid (each moving stone changes eps under the
// populations), and fed back on light stones they grow. Its convective part is written with
// Euler's sign, grad p = rho (g - (u.grad)u) in steady flow (the paper prints "+ rho u du/dx");
// with stones larger than cells the sampled (u.grad)u is partly the stone's own wake, but its
// measured effect is small (docs/unresolved.md). The pressure-gradient force and buoyancy are not given
// back to the fluid: Eq. 4's -eps grad p already carries their reaction ("model A" of Zhou,
// Kuang, Chu & Yu 2010, J. Fluid Mech. 661). The fluid has no gravity (it solves for
// p - rho_f g.x), as in the resolved route.
#include <Eigen/Core>
#include <vector>

#include "coupling/resolved/mapping/LatticeSphere.h"
#include "coupling/unresolved/forces/Drag.h"
#include "coupling/unresolved/forces/DragTable.h"
#include "coupling/unresolved/forces/LocalFluid.h"
#include "coupling/unresolved/mapping/FootprintSums.h"
#include "coupling/unresolved/mapping/VoidFraction.h"
#include "dem/World.h"
#include "coupling/parallel/DemSlabs.h"
#include "lbm/Fluid.h"
#include "lbm/grid/Halo.h"

namespace ballast::coupling {

struct UnresolvedForces {
  DragLaw drag = DragLaw::SchillerNaumann;
  std::shared_ptr<const DragTable> table;  // DragLaw::Table
  ShapeFactors shape;                      // DragLaw::Ganser and ::Gidaspow (forces/Drag.h, from the sphericity)
  // Schiller-Naumann with the undisturbed velocity (forces/SelfInducedVelocity.h); the dense-bed
  // law is written for the mean interstitial velocity, which is what the sampling gives.
  bool selfInducedCorrection = true;
  bool buoyancy = true;          // Eq. 9, hydrostatic part: -V rho_f g
  bool convection = true;        // Eq. 9, convective part: +V rho_f (u.grad)u (see above)
  bool saffman = true;           // Eq. 10
  bool magnus = true;            // Eq. 11 and the rotational drag torque
  // mu_s of Eq. 8 for a power-law slurry: at the shear rate the stone itself imposes, |u_r| / d
  // (Chhabra 2007, "Bubbles, drops and particles in non-Newtonian fluids", Ch. 3: Re_PL =
  // rho U^(2-n) d^n / K), combined with the cells' shear rate as sqrt(g_cell^2 + (|u_r|/d)^2);
  // false: the cells' apparent viscosity alone (a coarse cell's shear rate is that of the pipe
  // flow, ~U/D, and overstates mu near a stone by (D/d)^(1-n)).
  bool particleShearRate = true;
  // The fluctuation of the k-epsilon field the stone sees, added to the velocity its drag sees
  // (forces/TurbulentDispersion.h); needs the fluid's k-epsilon.
  bool turbulentDispersion = false;
};

struct UnresolvedParams {
  double dx_m = 0.0, dt_s = 0.0;
  double fluidDensity_kg_m3 = 1000.0;
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d(0.0, 0.0, -9.81);  // the DEM's
  int subcycles = 0;  // DEM steps per fluid step; 0: smallest count the DEM allows
  UnresolvedForces forces;
  VoidFractionParams voidFraction;
  Rheology rheology;  // read with a power law only: Newtonian fluids use the cells' viscosity
  // coupling.dem_decomposition = "slabs": on several blocks (a pipe split along z alone, not
  // periodic along it) each block integrates the sub-steps of the stones in its slab only
  // (coupling/parallel/DemSlabs.h), and all get every stone's state back after them. The
  // results are those of one World, bit for bit. false, or one block: every block integrates
  // every stone.
  bool demSlabs = false;
  std::uint64_t seed = 1;  // of the turbulent dispersion's deviates
};

// Momentum exchanged in the last step, N (force on the stones; the fluid received minus it).
struct ExchangeBalance {
  // Over the stones still there after the sub-steps (those that left at the outlet in them are in
  // neither of the first three):
  Eigen::Vector3d toStones = Eigen::Vector3d::Zero();       // mean over the sub-steps, drag + lifts
  Eigen::Vector3d fromFluid = Eigen::Vector3d::Zero();      // explicit + implicit, as the fluid applied it
  Eigen::Vector3d pending = Eigen::Vector3d::Zero();        // deferred to the next step
  Eigen::Vector3d pressureCorrection = Eigen::Vector3d::Zero();  // (1 - eps) grad p: not an exchange
};

class UnresolvedCoupling {
 public:
  // The fluid must have model().volumeAveraged. Its halo (Fluid::halo) fills the snapshot's
  // ghosts and makes the sums over blocks. With a pipe split into blocks along its axis, every
  // block holds all the stones (a replicated DEM, docs/scaling.md): each maps them onto its own
  // cells, the per-stone sums over the cells are made over all blocks, bit for bit as on one
  // block (mapping/FootprintSums.h), and every block integrates the same stones with the same
  // loads, or with UnresolvedParams::demSlabs only those of its slab. Every call is then collective.
  UnresolvedCoupling(lbm::Fluid& fluid, dem::World& world, UnresolvedParams params);

  // Fluid at rest, eps from the stones' current positions.
  void initializeFluidAtRest();
  void step();

  const VoidFraction& voidFraction() const { return eps_; }
  // Per stone, as sampled before the last fluid step.
  const std::vector<LocalFluid>& localFluid() const { return local_; }
  const UnresolvedForces& forces() const { return p_.forces; }
  const ExchangeBalance& balance() const { return balance_; }  // over all blocks

  // Checkpoint: the footprint anchors, the deferred exchange and the seen fluctuations (the
  // fluid's fields are in its own state, the stones' in the DEM's). import after the World and
  // the fluid are restored.
  std::vector<double> exportState() const;
  void importState(const std::vector<double>& state);
  int subcycles() const { return subcycles_; }
  // With DEM slabs: the stones that moved into this block's slab during the sub-steps, so far.
  std::uint64_t stonesMoved() const { return slabs_ ? slabs_->stonesMoved() : 0; }
  // The World with its contacts (for a checkpoint). With DEM slabs the World the coupling was
  // given is, between fluid steps, a mirror of the slabs' stones without contacts
  // (dem::World::importStones); this joins the slabs' contacts into it (collective).
  const dem::World& wholeWorld();

 private:
  void mapVoidFraction(bool placing);
  void sampleFluid();
  void writeFluidFields();
  void implicitDragOnStones();
  void subcycle();
  void setSubstepLoads(dem::World& dem, const std::vector<std::int64_t>& idsAtStart) const;
  // Values fluidAt gives per cell: 12, and k and eps with turbulent dispersion.
  std::size_t sampled() const { return p_.forces.turbulentDispersion ? 14 : 12; }
  void localFluidOfCells();
  void fluidAt(std::size_t cell, double* out) const;
  LocalFluid localFluid(const double* sums) const;
  bool known(const lbm::CellFlags& flags, std::size_t neighbour) const;
  Eigen::Vector3d velocity(std::size_t cell) const;
  void markNeededCells(bool neighbours);
  void snapshot(bool neighbours);
  double dragCoefficient(const LocalFluid& f, const StoneKinematics& s, double kernelRadius_m) const;
  LocalFluid atSlip(const LocalFluid& f, const StoneKinematics& s, const Eigen::Vector3d& relative) const;
  Eigen::Vector3d lifts(const LocalFluid& f, const StoneKinematics& s, Eigen::Vector3d* torque) const;
  void disperse(std::size_t k, const StoneKinematics& s);
  double forceScale() const;  // N per lattice force

  lbm::Fluid& fluid_;
  dem::World& world_;
  UnresolvedParams p_;
  lbm::HaloPtr blocks_;
  VoidFraction eps_;
  FootprintSums sums_;
  std::vector<std::size_t> all_;  // 0 .. stones - 1
  std::vector<double> summed_;
  lbm::HaloBuffers haloBuffers_;
  std::vector<LatticeSphere> spheres_;
  std::vector<LocalFluid> local_;
  // Per stone, in the order of the step's start: drag coefficient (kg/s), explicit force whose
  // reaction the fluid got, drag the fluid applied, new footprint-mean fluid velocity.
  std::vector<double> beta_;
  std::vector<Eigen::Vector3d> explicit_, implicit_, uNew_, liftsAtStart_;
  std::vector<Eigen::Vector3d> body_;     // buoyancy + convection of each stone, constant over the sub-steps
  std::vector<Eigen::Vector3d> pending_;  // per stone, in the order after the last step
  std::vector<Eigen::Vector3d> seen_;     // turbulent dispersion's u' (m/s), in the same order
  // Per cell, where need_: the interstitial velocity, density, shear rate and apparent viscosity
  // (lattice units) of the fluid; velocity and density also in the ghosts of linked faces.
  std::vector<char> need_;
  std::array<std::vector<double>, 3> velocity_;
  std::vector<double> rho_, gammaDot_, nu_;
  std::vector<std::size_t> needed_, footprintCells_;  // the Fluid cells with need_, and those of footprints
  std::vector<std::uint32_t> slot_;  // per footprint cell: its place in footprintCells_ and cellFluid_
  std::vector<double> cellFluid_;    // fluidAt of each footprint cell
  ExchangeBalance balance_;
  int subcycles_ = 1;
  std::unique_ptr<DemSlabs> slabs_;  // UnresolvedParams::demSlabs on several blocks; else null
};

}  // namespace ballast::coupling
