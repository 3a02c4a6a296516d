#pragma once
// Reference drag laws for the calibration runs: a single sphere in an unbounded stream, and the
// Stokes drag of a periodic sphere array.
#include <cmath>

namespace ballast::coupling {

// Stokes drag of a simple cubic array of spheres at solid fraction c relative to one sphere,
// F = 6 pi mu a U K(c), U the superficial velocity (Sangani & Acrivos 1982 fit to Hasimoto 1959).
inline double sphereArrayStokesFactor(double c) {
  return 1.0 / (1.0 - 1.7601 * std::cbrt(c) + c - 1.5593 * c * c + 3.9799 * std::pow(c, 8.0 / 3.0) -
                3.0734 * std::pow(c, 10.0 / 3.0));
}

// Schiller & Naumann (1933): Cd = 24/Re (1 + 0.15 Re^0.687), within +5/-4 % of the standard drag
// curve for Re < 800 (Clift, Grace & Weber 1978, Table 5.2).
inline double schillerNaumannCd(double re) { return 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687)); }

// The standard drag curve beyond Schiller-Naumann's range: Clift & Gauvin (1970), Proc. Chemeca 1,
// 14 (as in Clift, Grace & Weber 1978, Table 5.2): Schiller-Naumann plus 0.42 / (1 + 4.25e4 Re^-1.16),
// within +-6 % of the standard curve for Re < 3e5 (0.466 at Re 1000, the curve's 0.47).
inline double cliftGauvinCd(double re) { return schillerNaumannCd(re) + 0.42 / (1.0 + 4.25e4 * std::pow(re, -1.16)); }

// Creeping-flow drag correction of a sphere in a power-law fluid, Cd = 24/Re_PL X(n), Re_PL =
// rho U^(2-n) d^n / K (Kawase & Ulbrecht, Chem. Eng. Commun. 8 (1981) 213, as quoted by Chhabra,
// "Bubbles, drops and particles in non-Newtonian fluids", 2nd ed. 2007, Ch. 3):
//   X(n) = 3^((3n-3)/2) (33n^5 - 64n^4 - 11n^3 + 97n^2 + 16n) / (4 n^2 (n+1)(n+2)(2n+1)).
// It is an approximate (variational) solution: X(1) = 71/72, and it overestimates X for n < 0.5.
inline double kawaseUlbrechtX(double n) {
  const double poly = 33 * std::pow(n, 5) - 64 * std::pow(n, 4) - 11 * std::pow(n, 3) + 97 * n * n + 16 * n;
  return std::pow(3.0, 1.5 * (n - 1.0)) * poly / (4.0 * n * n * (n + 1.0) * (n + 2.0) * (2.0 * n + 1.0));
}

// Reference used in the table: for n = 1 Schiller-Naumann in its range (Re <= 800), Clift & Gauvin
// above (a step of 4.6 % at Re 800, where the two references part); for n < 1 the creeping-flow factor X(n)
// times the Newtonian inertial factor (1 + 0.15 Re^0.687) with Re = Re_PL -- an engineering
// combination (as in Kawase & Moo-Young's approach of superposing creeping and inertial terms),
// not a fitted correlation: docs/resolved.md states its uncertainty.
inline double referenceCd(double re, double n) {
  if (n == 1.0) return re <= 800.0 ? schillerNaumannCd(re) : cliftGauvinCd(re);
  return 24.0 / re * kawaseUlbrechtX(n) * (1.0 + 0.15 * std::pow(re, 0.687));
}

}  // namespace ballast::coupling
