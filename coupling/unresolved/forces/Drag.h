#pragma once
// Drag on one stone in the unresolved route. Every law returns F = beta (u_s - u_b) with its
// coefficient beta (kg/s), so the DEM sub-steps can re-evaluate it with the stone's current
// velocity (the sub-cycling that keeps a stone stable when its response time is shorter than
// the fluid step).
#include <algorithm>
#include <cmath>

#include "coupling/unresolved/forces/LocalFluid.h"

namespace ballast::coupling {

enum class DragLaw {
  SchillerNaumann,  // paper Eqs. 6-8: single sphere, Re_b with eps (the paper's choice)
  Gidaspow,         // dense beds: Ergun (eps <= 0.8) / Wen-Yu (eps > 0.8) (Gidaspow 1994, Ch. 5), with the shape factors
  Table,            // the resolved route's calibration table (forces/DragTable.h), single sphere like Eq. 7
  Ganser,           // Eqs. 6-8 for a non-spherical stone: Eq. 7 with Ganser's (1993) shape factors
};

// Paper Eq. 7 (Schiller & Naumann 1933 with the Stokes and Newton limits).
inline double paperDragCoefficient(double re) {
  if (re <= 0.5) return 24.0 / re;
  if (re <= 1000.0) return 24.0 * (1.0 + 0.15 * std::pow(re, 0.687)) / re;
  return 0.44;
}

// Eq. 8: Re_b = eps rho d |u_rel| / mu.
inline double stoneReynolds(const LocalFluid& f, const StoneKinematics& s) {
  return f.eps * f.density_kg_m3 * s.diameter_m * (f.velocity - s.velocity).norm() / f.viscosity_Pa_s;
}

// Ganser's (1993, Powder Technol. 77, 143-152) shape factors of an isometric particle of sphericity
// psi (the paper's Table 1 "shape factor", 0.91): Stokes K1 = (1/3 + 2/3 psi^-1/2)^-1 and Newton
// K2 = 10^(1.8148 (-log10 psi)^0.5743). His scaling Cd / K2 = f(Re K1 K2), f the sphere's curve,
// collapses non-spherical data onto the sphere's; psi = 1 gives f itself.
struct ShapeFactors {
  double k1 = 1.0, k2 = 1.0;
  double sphericity = 1.0;  // psi itself: Ergun's surface-equivalent size psi d (gidaspowBeta)
};
inline ShapeFactors ganserShapeFactors(double sphericity) {
  if (!(sphericity < 1.0)) return {};
  return {1.0 / (1.0 / 3.0 + 2.0 / 3.0 / std::sqrt(sphericity)), std::pow(10.0, 1.8148 * std::pow(-std::log10(sphericity), 0.5743)),
          sphericity};
}
// Eq. 7 as Ganser's f: Cd = K2 Cd_Eq7(Re K1 K2), Re of the equal-volume sphere (Eq. 8).
inline double shapeDragCoefficient(double re, const ShapeFactors& k) {
  return k.k2 * paperDragCoefficient(re * k.k1 * k.k2);
}
// beta of Eq. 6, F_d = 0.125 pi d^2 Cd rho |u_rel| u_rel, with that Cd; the Stokes limit
// (Cd = 24 / (Re K1)) is the sphere's over K1, 3 pi mu d / (K1 eps).
inline double ganserBeta(const LocalFluid& f, const StoneKinematics& s, const ShapeFactors& k) {
  const double ur = (f.velocity - s.velocity).norm();
  const double re = stoneReynolds(f, s);
  if (re <= 0.0) return 3.0 * M_PI * f.viscosity_Pa_s * s.diameter_m / (k.k1 * f.eps);
  return 0.125 * M_PI * s.diameter_m * s.diameter_m * shapeDragCoefficient(re, k) * f.density_kg_m3 * ur;
}

// Paper Eqs. 6-8 for a sphere (K1 = K2 = 1: Eq. 7 itself).
inline double schillerNaumannBeta(const LocalFluid& f, const StoneKinematics& s) { return ganserBeta(f, s, {}); }

// Gidaspow's beta_fs (force per bed volume per relative velocity, interstitial u) divided by the
// stones per bed volume (1 - eps)/V_b:
//   eps <= 0.8 (Ergun 1952): beta_fs = 150 (1-eps)^2 mu / (eps (psi d)^2) + 1.75 (1-eps) rho |u_r| / (psi d)
//   eps >  0.8 (Wen & Yu 1966): beta_fs = 0.75 Cd eps (1-eps) rho |u_r| eps^-2.65 / d,
//                               Cd = 24/Re (1 + 0.15 Re^0.687) (Re < 1000), 0.44 above.
// In a fixed bed -eps grad p = beta_fs u (model A of Zhou et al. 2010), so Ergun's pressure
// drop follows for eps <= 0.8. A non-spherical stone of sphericity psi (Table 1's shape factor):
// Ergun with the surface-equivalent size psi d (Ergun 1952; Bird, Stewart & Lightfoot 2002, Eq.
// 6.4-12), Wen & Yu's Cd scaled as Ganser's (Cd = K2 Cd(Re K1 K2), shapeDragCoefficient); psi = 1
// and K1 = K2 = 1 give the spheres' law.
inline double gidaspowBeta(const LocalFluid& f, const StoneKinematics& s, const ShapeFactors& k = {}) {
  const double e = std::clamp(f.eps, 1e-3, 1.0 - 1e-9), d = s.diameter_m, mu = f.viscosity_Pa_s;
  const double ur = (f.velocity - s.velocity).norm();
  double betaBed;
  if (e <= 0.8) {
    const double ds = k.sphericity * d;
    betaBed = 150.0 * (1 - e) * (1 - e) * mu / (e * ds * ds) + 1.75 * (1 - e) * f.density_kg_m3 * ur / ds;
  } else {
    const double re = stoneReynolds(f, s) * k.k1 * k.k2;
    // Cd |u_r|, finite as u_r -> 0: K2 24 mu (1 + 0.15 Re'^0.687) / (K1 K2 eps rho d) below Re' = 1000.
    const double cdUr = re > 1000.0 ? k.k2 * 0.44 * ur
                                    : 24.0 * mu * (1.0 + 0.15 * std::pow(re, 0.687)) / (k.k1 * e * f.density_kg_m3 * d);
    betaBed = 0.75 * cdUr * e * (1 - e) * f.density_kg_m3 * std::pow(e, -2.65) / d;
  }
  const double Vb = M_PI * d * d * d / 6.0;
  return betaBed * Vb / (1.0 - e);
}


}  // namespace ballast::coupling
