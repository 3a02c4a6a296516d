#pragma once
// Mean inlet velocity against time, physical units (m/s against s).
//   Constant:  u = U
//   Ramp:      paper Eq. 13, u = 0 for t <= t0, u = a (t - t0) after (paper: t0 = 0.5 s, a = 0.2 m/s^2),
//              optionally held at u_max once reached (the constant-velocity runs of the paper's Table 2)
//   Staircase: paper Eq. 14, u = du * floor((t + 1) / T)  (paper: du = 0.05 m/s, T = 3 s, 0 <= t <= 60 s)
//   Table:     piecewise-linear through (t, u) rows of a CSV file, held constant outside its range
#include <limits>
#include <string>
#include <vector>

namespace ballast::lbm {

struct InletLaw {
  enum class Kind { Constant, Ramp, Staircase, Table };
  Kind kind = Kind::Constant;
  double velocity = 0.0;    // Constant [m/s]
  double rampStart = 0.5;   // Ramp t0 [s]
  double rampRate = 0.2;    // Ramp a [m/s^2]
  double rampMax = std::numeric_limits<double>::infinity();  // Ramp u_max [m/s]
  double stepSize = 0.05;   // Staircase du [m/s]
  double stepPeriod = 3.0;  // Staircase T [s]
  double stepOffset = 1.0;  // Staircase: the "+1" of Eq. 14 [s]
  std::vector<double> tableTime, tableVelocity;

  double operator()(double t) const;
  // Largest velocity reached on [0, tEnd] (all laws here are non-decreasing or tabulated).
  double maximum(double tEnd) const;
  std::string describe() const;
};

// Reads "time_s,velocity_m_s" rows (a header line is allowed); throws std::runtime_error naming
// the file, the line and the problem (non-numeric, non-increasing time).
void loadInletTable(const std::string& path, InletLaw& law);

}  // namespace ballast::lbm
