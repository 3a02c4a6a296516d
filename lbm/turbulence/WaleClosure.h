#pragma once
// The WALE large-eddy closure on a fluid block (lbm/turbulence/Wale.h): after each step the
// velocity gradient of every fluid cell from the velocities the kernel recorded, by central
// differences over the neighbouring fluid cells (one-sided beside a wall, a stone, an inlet or an
// outlet; ghosts filled from the neighbouring blocks first), then nu_t for the next step.
// Lattice units. The eddy viscosity lags the flow by one step, as the k-epsilon one does.
#include <array>
#include <cstddef>
#include <vector>

#include "lbm/grid/Block.h"
#include "lbm/grid/Halo.h"
#include "lbm/turbulence/EddyViscosityField.h"

namespace ballast::lbm {

class WaleClosure final : public EddyViscosityField {
 public:
  // cw: the WALE constant; nuTMax: the cap of nu_t (tau <= 1/2 + 3 nuTMax + ...).
  WaleClosure(const Block& b, double cw, double nuTMax);

  void initialize(double u) override;
  void setInletVelocity(double /*u*/) override {}
  void update(const CellFlags& flags, PlaneExchange& halo) override;

  const double* eddyViscosity() const override { return nuT_.data(); }
  double* velocity(int a) override { return u_[a].data(); }
  // WALE needs only the velocity: the kernel records no shear rate or viscosity for it.
  double* shearRate() override { return nullptr; }
  double* nuMolecular() override { return nullptr; }
  // nu_t: the next step's collision reads it before the next update writes it.
  std::vector<std::vector<double>*> state() override { return {&nuT_}; }

  // The velocity gradient g[i][j] = du_i/dx_j of fluid cell i (the recorded velocities, ghosts filled).
  void gradient(const CellFlags& flags, std::size_t i, double (&g)[3][3]) const;

 private:
  Block block_;
  std::array<std::ptrdiff_t, 6> neighbour_;  // index offsets of the face neighbours (Block::axisSteps)
  double cw_, nuTMax_;
  std::vector<double> u_[3], nuT_;
  HaloBuffers haloBuffers_;
};

}  // namespace ballast::lbm
