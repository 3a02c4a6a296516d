#pragma once
// A rectangular box: every non-periodic face is a no-slip wall, except that the z faces may be a
// velocity inlet (bottom) and a pressure outlet (top).
#include <algorithm>

#include "lbm/geometry/Geometry.h"

namespace ballast::lbm {

class Box : public Geometry {
 public:
  Box(std::array<int, 3> n, std::array<bool, 3> periodic, bool inletOutletZ = false)
      : n_(n), periodic_(periodic), flowZ_(inletOutletZ) {}
  std::array<int, 3> cells() const override { return n_; }
  std::array<bool, 3> periodic() const override { return periodic_; }
  CellType classify(std::array<int, 3> g) const override {
    if (flowZ_ && g[2] < 0) return CellType::Inlet;
    if (flowZ_ && g[2] >= n_[2]) return CellType::Outlet;
    for (int a = 0; a < 3; ++a)
      if (g[a] < 0 || g[a] >= n_[a]) return CellType::Wall;
    return CellType::Fluid;
  }
  // The wall faces sit at 0 and n on every axis that is neither periodic nor the inlet/outlet axis.
  double wallDistance(std::array<double, 3> p) const override {
    double d = Geometry::wallDistance(p);
    for (int a = 0; a < 3; ++a)
      if (!periodic_[a] && !(flowZ_ && a == 2)) d = std::min({d, p[a], n_[a] - p[a]});
    return d;
  }

 private:
  std::array<int, 3> n_;
  std::array<bool, 3> periodic_;
  bool flowZ_;
};

}  // namespace ballast::lbm
