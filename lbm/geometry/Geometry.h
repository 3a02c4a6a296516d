#pragma once
// What a scene's fluid domain looks like, in global lattice coordinates (cell centres at i + 1/2).
// The grid asks a geometry to classify cells and, for curved walls, where a link meets the wall.
#include <array>
#include <limits>

#include "lbm/grid/CellFlags.h"

namespace ballast::lbm {

enum class InletProfile { Plug, Developed };

class Geometry {
 public:
  virtual ~Geometry() = default;
  // Global cell count per axis and which axes are periodic.
  virtual std::array<int, 3> cells() const = 0;
  virtual std::array<bool, 3> periodic() const = 0;
  // Type of the cell at global coordinates g (g may lie one cell outside on non-periodic axes).
  virtual CellType classify(std::array<int, 3> g) const = 0;
  // Fraction (0, 1] of the link from fluid cell g along c where the wall lies (0.5: staircase).
  virtual double wallFraction(std::array<int, 3> /*g*/, const int /*c*/[3]) const { return 0.5; }
  // Inlet velocity at the inlet cell g relative to the mean, before normalisation.
  virtual double inletShape(std::array<int, 3> /*g*/) const { return 1.0; }
  // Area (cells^2) of the cross-section the mean inlet velocity refers to: the inlet profile is
  // scaled so that the volume flux is u_mean times this area. 0: the number of inlet cells.
  virtual double inletArea() const { return 0.0; }
  // Distance (cells) from the point p (global cell units, cell centre g + 1/2) to the nearest
  // no-slip wall; used by wall functions and low-Reynolds damping. Infinite: no wall.
  virtual double wallDistance(std::array<double, 3> /*p*/) const { return std::numeric_limits<double>::infinity(); }
};

}  // namespace ballast::lbm
