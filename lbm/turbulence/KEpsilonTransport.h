#pragma once
// Transport of k and epsilon on the fluid's own block (same cells, same ghost layer), one update
// per lattice step, lattice units (dx = dt = 1). docs/turbulence.md gives the whole account.
//
//   - Finite volumes on the cell grid: first-order upwind advection with the face velocity (the
//     mean of the two cells' velocities), central diffusion with the face mean of
//     nu + nu_t / sigma, sources from lbm/turbulence/KEpsilon.h. Explicit in time, sub-cycled so
//     that every cell's coefficient sum stays below 0.9 per sub-step (positive, bounded update);
//     the sinks are implicit (k / (1 + dt eps/k), Patankar 1980), so k and eps stay positive.
//   - In a volume-averaged fluid (fluid fraction e, setVoidFraction) the volume-averaged form,
//     d(e k)/dt + div(e u k) = div(e (nu + nu_t/sigma_k) grad k) + e (P_k - eps), and alike for
//     eps (the continuous phase's k-eps of Euler-Lagrange models, as the ANSYS Fluent Theory
//     Guide's dispersed turbulence model, without particle source terms): a face carries the mean
//     of its cells' e and their mean superficial velocity e u; e is held over the step. The fluxes
//     conserve the sum of e k over the cells (tests/lbm/turbulence/test_k_epsilon_porous.cpp).
//   - Inputs are what the kernel recorded in the last collision (ObservedEddyViscosity::observe):
//     velocity, shear rate sqrt(2 S:S) (P_k = nu_t gammaDot^2) and the molecular (power-law) viscosity.
//   - Boundaries: inlet cells carry k_in = 3/2 (I U)^2, eps_in = C_mu^(3/4) k_in^(3/2) / l; outlet and
//     periodic or a neighbouring block: ghost copies (lbm/grid/Halo.h). Walls, standard model: zero flux of k, the log-law wall
//     function in the wall-adjacent cells (eps fixed, production tau_w du/dy) and a tangential slip
//     velocity for the bounce-back links that makes the lattice carry the log-law wall shear
//     (NoSlipWall with wall velocity; docs/turbulence.md). Walls, Lam-Bremhorst: k = 0 at the wall,
//     zero flux of eps, no-slip walls, damping with the wall distance of every cell.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "lbm/boundary/BoundaryLinks.h"
#include "lbm/boundary/NoSlipWall.h"
#include "lbm/geometry/Geometry.h"
#include "lbm/grid/Block.h"
#include "lbm/grid/CellFlags.h"
#include "lbm/grid/Halo.h"
#include "lbm/grid/PlaneExchange.h"
#include "lbm/turbulence/EddyViscosityField.h"
#include "lbm/turbulence/KEpsilon.h"

namespace ballast::lbm {

struct RansSettings {
  RansModel model = RansModel::None;
  double inletIntensity = 0.05;    // I: k_in = 3/2 (I U)^2
  double inletLengthScale = 1.0;   // l, cells: eps_in = C_mu^(3/4) k_in^(3/2) / l (pipe: 0.07 D)
  double nuTMax = 1.0;             // cap of nu_t, lattice units (tau <= 1/2 + 3 nu_t,max + ...)
  KEpsilonConstants c;
};

struct RansStatistics {
  double nuTMax = 0.0;       // largest nu_t this step
  long cellsAtCap = 0;       // cells with nu_t at RansSettings::nuTMax
  int subSteps = 0;          // transport sub-steps of the last update
  double yPlusMean = 0.0;    // mean y* of the wall-adjacent cells (standard model)
  long wallCells = 0;        // how many there are in this block
};

class KEpsilonTransport final : public EddyViscosityField {
 public:
  // c, w: the velocity set's directions and weights (WallLink::q indexes them); scheme: the wall
  // links' bounce-back, which sets where the wall function's slip acts (wallFunction).
  KEpsilonTransport(const Block& b, const BoundaryLinks& links, const int (*c)[3], const double* w, const Geometry& g,
                    const RansSettings& s, WallScheme scheme);

  // The molecular viscosity at a given stress / density (the fluid's rheology with its floor and
  // cap, e.g. PowerLawViscosity::nuAtStress). The wall function evaluates the viscosity at the
  // wall shear stress, not at the cell's resolved shear rate, which a coarse cell underestimates
  // (a shear-thinning wall layer would look laminar). Unset: the cell's viscosity (Newtonian).
  void setViscosityLaw(std::function<double(double)> nuAtStress) { nuAtStress_ = std::move(nuAtStress); }
  // The fluid volume fraction per cell of a volume-averaged fluid (null: 1 everywhere); the
  // velocities observed here are interstitial, the lattice's superficial (wallFunction).
  void setVoidFraction(const double* eps) { voidFraction_ = eps; }

  // Uniform k, eps from the inlet intensity and length scale at the velocity u (lattice units).
  void initialize(double u) override;
  // The inflow's k and eps follow the mean inlet velocity.
  void setInletVelocity(double u) override;
  // One lattice step: transport k and eps with the flow the kernel recorded, then nu_t and the
  // wall slip velocities for the next step. flags: the current cell types (moving stones).
  void update(const CellFlags& flags, PlaneExchange& halo) override;

  // Fields (cell index as Block::index) the kernel reads (nu_t) and writes (the rest).
  const double* eddyViscosity() const override { return nuT_.data(); }
  double* velocity(int a) override { return u_[a].data(); }
  double* shearRate() override { return g_.data(); }
  double* nuMolecular() override { return nuMol_.data(); }
  const std::vector<double>& k() const { return k_; }
  const std::vector<double>& epsilon() const { return eps_; }
  const std::vector<double>& nuT() const { return nuT_; }

  // Wall velocity (lattice units) of each wall link, in the order of BoundaryLinks::wall; null
  // unless the standard model's wall function is on. The links keep the scene's wall scheme.
  const std::array<double, 3>* linkWallVelocity() const override {
    static_assert(sizeof(std::array<double, 3>) == 3 * sizeof(double));
    return settings_.model == RansModel::KEpsilon ? reinterpret_cast<const std::array<double, 3>*>(linkSlip_.data())
                                                  : nullptr;
  }
  const RansStatistics& statistics() const { return stats_; }
  const RansSettings& settings() const { return settings_; }

  // Checkpoint state: k, eps, nu_t, the wall slip and wall viscosity the next step uses (the
  // recorded flow is rewritten by the next collision before it is read).
  std::vector<std::vector<double>*> state() override { return {&k_, &eps_, &nuT_, &linkSlip_, &nuWall_}; }

 private:
  struct WallCell {
    std::uint32_t cell;
    double y;                   // wall distance of the cell centre, cells
    double yLaw;                // where the log law is evaluated: max(y, minimumLawDistance)
    std::array<double, 3> n;    // unit normal into the fluid (geometry)
    std::array<double, 3> m;    // unit sum of w_q c_q over the cell's wall links (lattice normal, into the wall)
    std::array<double, 6> axisDelta;  // wall distance along -x, +x, -y, +y, -z, +z (0: no wall there)
    double slipDistance;        // d of wallFunction, fixed by the wall links' scheme
  };
  // A cell centre closer to the wall than this still carries the velocity of the first half cell
  // (the grid cannot resolve the layer in between): its log law is evaluated here instead.
  static constexpr double minimumLawDistance = 0.5;
  static constexpr double halfLink = 0.5;  // node-to-wall distance of a halfway bounce-back face
  void subStep(const CellFlags& flags, double dt);
  void wallFunction();
  void eddyViscosityFromKEpsilon();
  void fillGhosts(PlaneExchange& halo);
  double maxCoefficient(const CellFlags& flags) const;
  double fraction(std::size_t i) const { return voidFraction_ ? e_[i] : 1.0; }  // fluid fraction, ghosts filled
  double wallViscosity(const WallCell& w, double uTangential) const;
  std::array<double, 3> tangentialVelocity(const WallCell& w, double* magnitude) const;

  Block block_;
  RansSettings settings_;
  std::vector<double> k_, eps_, nuT_, kNew_, epsNew_, u_[3], g_, nuMol_, wallY_;
  std::vector<double> e_;  // the fluid fraction of this update, with ghosts (volume-averaged fluid)
  HaloBuffers haloBuffers_;
  std::vector<WallCell> wallCells_;
  std::vector<std::int32_t> wallCellOf_;       // per cell: index into wallCells_, -1 if none
  std::vector<std::int32_t> linkCell_;         // per wall link: index into wallCells_, -1 if none
  std::vector<double> linkSlip_;               // per wall link, x y z
  std::vector<double> nuWall_;                 // per wall cell: viscosity at the wall stress (last update; 0: none yet)
  double kIn_ = 0.0, epsIn_ = 0.0;
  const double* voidFraction_ = nullptr;
  std::function<double(double)> nuAtStress_;
  RansStatistics stats_;
};

}  // namespace ballast::lbm
