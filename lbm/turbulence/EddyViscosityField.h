#pragma once
// A per-cell eddy viscosity computed after each lattice step from the flow the kernel observed in
// it (ObservedEddyViscosity::observe, lbm/turbulence/ObservedEddyViscosity.h), read by the next
// step's collision: the k-epsilon transport (RANS, lbm/turbulence/KEpsilonTransport.h) or the
// WALE closure (LES, lbm/turbulence/WaleClosure.h). The fluid owns one when its closure needs it.
#include <array>
#include <vector>

#include "lbm/boundary/NoSlipWall.h"
#include "lbm/grid/CellFlags.h"
#include "lbm/grid/PlaneExchange.h"

namespace ballast::lbm {

class EddyViscosityField {
 public:
  virtual ~EddyViscosityField() = default;
  // The state at rest or at a uniform flow of speed u (lattice units); the inflow's speed.
  virtual void initialize(double u) = 0;
  virtual void setInletVelocity(double u) = 0;
  // After a step: nu_t for the next one from what the kernel recorded. flags: the current cell
  // types (moving stones), halo: the ghost layer's neighbours.
  virtual void update(const CellFlags& flags, PlaneExchange& halo) = 0;

  // Per cell (index as Block::index): nu_t, read by the kernel; the flow, written by it.
  virtual const double* eddyViscosity() const = 0;
  virtual double* velocity(int a) = 0;   // interstitial velocity
  virtual double* shearRate() = 0;       // sqrt(2 S:S); null where the field does not need it
  virtual double* nuMolecular() = 0;     // apparent viscosity without nu_t; null with shearRate()

  // Wall velocity per wall link (null: the walls are at rest).
  virtual const std::array<double, 3>* linkWallVelocity() const { return nullptr; }
  // The per-cell state a checkpoint keeps.
  virtual std::vector<std::vector<double>*> state() = 0;
};

}  // namespace ballast::lbm
