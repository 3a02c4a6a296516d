#pragma once
// The fluid of one block as VTK image data, in physical units: point data at cell centres
// (extent: the block's global cell indices, origin at the centre of global cell 0, spacing dx) with arrays
//   velocity [m/s], pressure [Pa, relative to the outlet/reference], apparent_viscosity [Pa s],
//   shear_rate [1/s], cell_type (0 fluid, 1 wall, 2 inlet, 3 outlet, 4 ghost, 5 solid), and for
//   the volume-averaged fluid void_fraction [-] (velocity is then the superficial eps u).
// Non-fluid cells carry zero velocity, pressure and viscosity.
#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <array>

#include "lbm/Fluid.h"
#include "lbm/grid/PlaneExchange.h"
#include "lbm/units/UnitConverter.h"

namespace ballast::lbm {

// With a halo (a decomposed fluid, collective: every block calls it), a block with a neighbour
// above inside wholeCells also writes that neighbour's first plane: structured pieces share their
// boundary points, and ParaView then reads the pieces as one gapless image.
vtkSmartPointer<vtkImageData> fluidToVtk(const Fluid& fluid, const UnitConverter& units, PlaneExchange* halo = nullptr,
                                         std::array<int, 3> wholeCells = {0, 0, 0});

// One pass over the fluid cells: their count, the largest speed (lattice units), and how many sit
// with their apparent viscosity at the floor or at the cap (power-law fluids).
struct FluidStatistics {
  std::size_t fluidCells = 0, atFloor = 0, atCap = 0;
  double maxSpeed = 0.0;
};
FluidStatistics fluidStatistics(const Fluid& fluid);

}  // namespace ballast::lbm
