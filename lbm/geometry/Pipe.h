#pragma once
// A vertical circular pipe along z, inscribed in an n x n cross-section (radius in cells, may be
// fractional). Cells whose centre lies inside the circle are fluid; the wall crossing of each link
// is computed exactly for the interpolated (curved) wall scheme. The z ends are periodic, or a
// velocity inlet (bottom) and pressure outlet (top).
#include <algorithm>
#include <cmath>

#include "lbm/geometry/Geometry.h"

namespace ballast::lbm {

class Pipe : public Geometry {
 public:
  // radius in cells; the axis passes through the centre of the n x n cross-section.
  Pipe(int nxy, int nz, double radius, bool periodicZ, InletProfile profile = InletProfile::Plug, double flowIndex = 1.0)
      : n_{nxy, nxy, nz}, radius_(radius), periodicZ_(periodicZ), profile_(profile), flowIndex_(flowIndex) {}

  std::array<int, 3> cells() const override { return n_; }
  std::array<bool, 3> periodic() const override { return {false, false, periodicZ_}; }
  double radius() const { return radius_; }

  CellType classify(std::array<int, 3> g) const override {
    if (radial2(g) >= radius_ * radius_) return CellType::Wall;
    if (g[2] < 0) return CellType::Inlet;
    if (g[2] >= n_[2]) return CellType::Outlet;
    return CellType::Fluid;
  }

  // Smallest t in (0, 1] with |p + t c|_xy = R, p the fluid cell centre relative to the axis.
  double wallFraction(std::array<int, 3> g, const int c[3]) const override {
    const double px = g[0] + 0.5 - 0.5 * n_[0], py = g[1] + 0.5 - 0.5 * n_[1];
    const double a = double(c[0] * c[0] + c[1] * c[1]);
    if (a == 0.0) return 0.5;
    const double bq = px * c[0] + py * c[1];
    const double cq = px * px + py * py - radius_ * radius_;  // < 0 inside
    const double t = (-bq + std::sqrt(std::max(0.0, bq * bq - a * cq))) / a;
    return std::clamp(t, 1e-6, 1.0);
  }

  double wallDistance(std::array<double, 3> p) const override {
    const double px = p[0] - 0.5 * n_[0], py = p[1] - 0.5 * n_[1];
    return radius_ - std::sqrt(px * px + py * py);
  }

  // Developed laminar profile of a power-law fluid, u/u_mean = (3n+1)/(n+1) (1 - r^((n+1)/n))
  // (Bird, Armstrong & Hassager 1987); n = 1 is Hagen-Poiseuille, 2 (1 - r^2).
  double inletShape(std::array<int, 3> g) const override {
    if (profile_ == InletProfile::Plug) return 1.0;
    const double r = std::sqrt(radial2(g)) / radius_, n = flowIndex_;
    return (3.0 * n + 1.0) / (n + 1.0) * std::max(0.0, 1.0 - std::pow(r, (n + 1.0) / n));
  }

  // The pipe's own area, not the inlet cells' staircase: u_mean is the flow rate over pi R^2
  // (paper Sec. 4.2, 2 m/s in D = 0.3 m is 510 m^3/h), whatever the wall scheme.
  double inletArea() const override { return M_PI * radius_ * radius_; }

 private:
  double radial2(std::array<int, 3> g) const {
    const double px = g[0] + 0.5 - 0.5 * n_[0], py = g[1] + 0.5 - 0.5 * n_[1];
    return px * px + py * py;
  }
  std::array<int, 3> n_;
  double radius_;
  bool periodicZ_;
  InletProfile profile_;
  double flowIndex_;
};

}  // namespace ballast::lbm
