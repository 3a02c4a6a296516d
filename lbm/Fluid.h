#pragma once
// Public API of the lattice Boltzmann library. Everything here is in lattice units (dx = dt = 1);
// converting from a scene's physical units is the caller's job (see lbm/units/UnitConverter.h).
//
// A Fluid owns one block: populations (updated in place, plus a second lattice for steps that keep
// their input: lbm/grid/PopulationView.h), cell flags, boundary links, and the
// per-cell shear-rate state of a power-law fluid. The model (lattice, collision operator,
// rheology, turbulence closure, forcing, precision) is chosen at run time once, in makeFluid,
// which instantiates the matching compile-time kernel: physics a scene switches off is absent.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "lbm/boundary/BoundaryLinks.h"
#include "lbm/boundary/NoSlipWall.h"
#include "lbm/geometry/Geometry.h"
#include "lbm/grid/Block.h"
#include "lbm/grid/CellFlags.h"
#include "lbm/grid/PlaneExchange.h"
#include "lbm/rheology/PowerLawViscosity.h"
#include "lbm/turbulence/KEpsilonTransport.h"
#include "lbm/turbulence/Wale.h"

namespace ballast::lbm {

enum class LatticeKind { D3Q19, D3Q27 };
enum class CollisionKind { BGK, TRT, Regularized };
enum class Precision { Double, Single };
enum class LesModel { Smagorinsky, Wale };

struct FluidModel {
  LatticeKind lattice = LatticeKind::D3Q19;
  CollisionKind collision = CollisionKind::TRT;
  Precision precision = Precision::Double;
  double trtMagic = 3.0 / 16.0;
  // Rheology, lattice units. Newtonian unless powerLaw is set.
  double nu = 1.0 / 6.0;
  bool powerLaw = false;
  double powerLawK = 0.0;   // K / rho * dt^(2-n) / dx^2
  double powerLawN = 1.0;
  double nuMin = 0.0;       // floor
  double nuMax = 0.0;       // cap
  // LES: Smagorinsky (the eddy viscosity solved with the local shear rate) or WALE (from the
  // velocity gradient of the last step, lbm/turbulence/WaleClosure.h).
  bool les = false;
  LesModel lesModel = LesModel::Smagorinsky;
  double smagorinsky = 0.17;
  double wale = kWaleConstant;
  // RANS: standard k-epsilon with wall functions, or Lam-Bremhorst low-Reynolds (exclusive with LES).
  RansSettings rans;
  // Boundaries.
  WallScheme wallScheme = WallScheme::Staircase;
  double rhoOutlet = 1.0;
  double rhoInlet = 1.0;
  bool absorbingOutlet = false;  // the outlet matches the plane mode's impedance (boundary/PressureOutlet.h)
  // Forcing: uniform body force density (lattice units).
  std::array<double, 3> bodyForce{0.0, 0.0, 0.0};
  // The unresolved route's volume-averaged equations (lbm/forcing/GuoForcing.h,
  // VolumeAveragedForce): per-cell momentum source and void-fraction gradient fields.
  bool volumeAveraged = false;

  std::string describe() const;  // e.g. "D3Q19 trt double, power-law + Smagorinsky, Guo forcing"
};

// The model's power law with its floor and cap (a default law when the fluid is Newtonian). Built
// once per use, not per cell: the law precomputes its branch ends with pow.
inline PowerLawViscosity powerLawOf(const FluidModel& m) {
  return m.powerLaw ? PowerLawViscosity(m.powerLawK, m.powerLawN, m.nuMin, m.nuMax) : PowerLawViscosity();
}

// Macroscopic state of one cell as the last step's collision saw it.
struct CellState {
  double rho = 0.0;
  std::array<double, 3> u{0.0, 0.0, 0.0};
  double gammaDot = 0.0;  // shear rate
  double nu = 0.0;        // apparent + eddy viscosity
  double tau = 0.0;
};

// The velocity set at run time, for code outside the kernels that walks links (moving boundaries).
struct LatticeInfo {
  int Q = 0;
  const int (*c)[3] = nullptr;
  const double* w = nullptr;
  const int* opp = nullptr;
};

struct Instability {
  std::array<int, 3> cell;  // global coordinates
  std::string quantity;     // "density" or "velocity"
  double value;
};

// The exchange that fills a block's ghost layer from the blocks beyond its faces (lbm/grid/PlaneExchange.h).
using HaloPtr = std::shared_ptr<PlaneExchange>;

class Fluid {
 public:
  virtual ~Fluid() = default;

  virtual const FluidModel& model() const = 0;
  virtual const Block& block() const = 0;
  virtual const CellFlags& flags() const = 0;
  virtual const BoundaryLinks& links() const = 0;
  // The fluid's halo: the one makeFluid got, or for one block its PeriodicSelf. Code that keeps
  // fields of its own on the block (the unresolved coupling's snapshot) fills their ghosts with it.
  virtual const HaloPtr& halo() const = 0;

  // Equilibrium initial state from a function of global cell coordinates.
  using InitialState = std::function<void(std::array<int, 3> g, double& rho, std::array<double, 3>& u)>;
  virtual void initialize(const InitialState& init) = 0;

  // One time step: ghosts, boundary sweeps, fused stream-collide. In place (AA pattern,
  // lbm/grid/PopulationView.h) unless observeNextStep() asked for the next step to keep its input.
  virtual void step() = 0;
  virtual std::int64_t steps() const = 0;
  // The next step keeps the populations it collides (it writes into a second lattice, at the
  // bandwidth of two-lattice streaming), so that cell(), velocity() and, without a power law,
  // shearRate() can be asked after it. Asked once per step it is wanted for; results are the same
  // bit for bit whether a step ran in place or not.
  virtual void observeNextStep() = 0;

  virtual void setInletVelocity(std::array<double, 3> u) = 0;
  // When model().volumeAveraged (else null), per-cell arrays (cell index as Block::index) the
  // coupling writes before a step (lbm/forcing/GuoForcing.h, VolumeAveragedForce): the explicit
  // force density (axis x, y, z), the implicit drag coefficient and the velocity it drags
  // towards, the fluid volume fraction eps (1 initially) and the mass source per step.
  // cell().u is then the superficial velocity eps u.
  virtual double* momentumSource(int axis) = 0;
  virtual const double* momentumSource(int axis) const = 0;
  virtual double* dragCoefficient() = 0;
  virtual double* dragVelocity(int axis) = 0;
  virtual double* volumeFraction() = 0;
  virtual const double* volumeFraction() const = 0;
  virtual double* massSource() = 0;

  // The state of the last step's collision of the cell, from the populations it pulled (valid
  // after initialize(), after a step that observeNextStep() asked for, and after loading a
  // checkpoint of such a state; otherwise throws std::logic_error).
  virtual CellState cell(std::size_t index) const = 0;
  // cell(index).u alone: the moments and the forcing's velocity, without the viscosity solve.
  virtual std::array<double, 3> velocity(std::size_t index) const = 0;
  // The shear rate the last collision of the cell settled on: with a power law the kernel's own
  // per-cell state (cell(index).gammaDot to the Newton tolerance, without solving again), else
  // cell(index).gammaDot.
  virtual double shearRate(std::size_t index) const = 0;
  // The lattice viscosity (apparent + eddy) the last collision of the cell relaxed with, cell(i).nu
  // without the re-collision where the kernel's state gives it: a power law from its shear rate
  // (to the Newton tolerance), a Newtonian fluid without a shear-dependent closure from the model
  // or the cell's nu_t (exactly). Only Newtonian + Smagorinsky re-collides, and then needs a step
  // that observeNextStep() asked for: viscosityNeedsObservation() says so.
  virtual double viscosity(std::size_t index) const = 0;
  virtual bool viscosityNeedsObservation() const = 0;
  // The k-epsilon fields and statistics when model().rans is on, else null.
  virtual const KEpsilonTransport* rans() const = 0;
  // Mass per step crossing the face between the interior planes z and z + 1 (local indices, both in
  // this block), counted link by link (FluidImpl::massFluxZ).
  virtual double massFluxZ(int z) const = 0;
  virtual double totalMass() const = 0;
  // First cell whose density leaves [rhoMin, rhoMax], or whose |u| exceeds uMax, or is NaN.
  virtual std::optional<Instability> findInstability(double rhoMin, double rhoMax, double uMax) const = 0;

  // Moving boundaries (the coupling's particles). Populations are the current post-collision ones,
  // f*_q(x) (PopulationView::post); the hook runs inside step() after the static boundary sweeps and before
  // stream-collide, so it may write the slots that fluid cells pull from particle cells.
  virtual LatticeInfo lattice() const = 0;
  virtual double population(int q, std::size_t cell) const = 0;
  virtual double density(std::size_t cell) const = 0;  // sum of the current populations
  virtual void setPopulation(int q, std::size_t cell, double value) = 0;
  virtual void setCellType(std::size_t cell, CellType type) = 0;
  // The moving particles' links, bounced back with a wall velocity per link (lbm/boundary/
  // NoSlipWall.h, applyMovingLinks); momentum[k] receives what link k took from the fluid.
  virtual void bounceBackMovingLinks(const std::vector<WallLink>& links, WallScheme scheme,
                                     const std::array<double, 3>* wallVelocity, std::array<double, 3>* momentum) = 0;
  virtual void setBoundaryHook(std::function<void(Fluid&)> hook) = 0;

  // Raw state for checkpoints: both lattices and their layouts, the shear-rate state, when
  // volume-averaged the force fields of the last step (sampling re-collides with them), and k,
  // eps, nu_t with RANS.
  virtual std::vector<double> saveState() const = 0;
  virtual void loadState(const std::vector<double>& state, std::int64_t steps) = 0;

  // Bytes crossing the memory bus per fluid cell update of an in-place step (the roofline's
  // denominator): populations read and written, the flag, the per-cell state and coupling fields.
  // A step that keeps its input adds Q sizeof(T) for the write-allocate of the second lattice.
  virtual double bytesPerCellUpdate() const = 0;
};

// `block` is this fluid's part of the geometry's global grid; `halo` fills its ghost layer from the
// blocks beyond its faces (null: one block, wrapped onto itself on the geometry's periodic axes).
std::unique_ptr<Fluid> makeFluid(const FluidModel& model, const Geometry& geometry, const Block& block,
                                 const HaloPtr& halo = nullptr);

// Whether this build has the single-precision storage kernels (CMake BALLAST_SINGLE_PRECISION, on
// by default); without them makeFluid refuses Precision::Single.
bool singlePrecisionBuilt();

}  // namespace ballast::lbm
