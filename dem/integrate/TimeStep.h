#pragma once
// Time-step limits for Hertzian DEM.

namespace ballast::dem {

// Rayleigh time: dt_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766)   (EDEM manual; Li, Xu &
// Thornton, Powder Technol. 160 (2005) 219)
double rayleighTimeStep(double radius_m, double density_kg_m3, double shearModulus_Pa,
                        double poissonRatio);

// Hertz impact duration t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5)   (Johnson 1985, Eq. 11.24)
double hertzContactTime(double effectiveMass_kg, double effectiveRadius_m,
                        double effectiveYoungs_Pa, double impactSpeed_m_s);

// Hertz maximum overlap delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)   (Johnson 1985, 11.23)
double hertzMaxOverlap(double effectiveMass_kg, double effectiveRadius_m,
                       double effectiveYoungs_Pa, double impactSpeed_m_s);

// Throws std::invalid_argument, quoting the limit, if dt > safetyFraction * rayleigh.
void requireStableTimeStep(double dt_s, double rayleigh_s, double safetyFraction);

}  // namespace ballast::dem
