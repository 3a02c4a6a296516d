#pragma once
// Damping ratio zeta of the Hertz-Mindlin dashpots, gamma = 2 sqrt(5/6) zeta sqrt(S m*)
// (EDEM manual; Tsuji et al. 1992 form), from a coefficient of restitution e.
//
// EDEM maps zeta = -ln e / sqrt(ln^2 e + pi^2). That formula is exact only for a linear spring
// with a dashpot that may pull. This code cuts attractive total normal force, so it measures less
// damping per impact than EDEM's mapping assumes. Because Hertz contact with this dashpot is
// self-similar (scale delta by (m* v^2 / K)^(2/5)), the restitution depends on zeta only, not on
// impact speed or stiffness: we integrate the dimensionless impact once and invert it by
// bisection. See docs/dem.md "Restitution mapping".

namespace ballast::dem {

// zeta = -ln e / sqrt(ln^2 e + pi^2)   (EDEM manual, linear-spring mapping; zeta in [0, 1))
double edemDampingRatio(double restitution);

// Restitution of a Hertz impact with dashpot ratio zeta and no tensile normal force, from the
// dimensionless equation x'' = -max(0, x^(3/2) + sqrt(5) zeta x^(1/4) x'), x(0) = 0, x'(0) = 1
// (RK4, step 2e-4 of the contact time scale).
double hertzNoTensionRestitution(double dampingRatio);

// Inverse of hertzNoTensionRestitution: the zeta that gives restitution e in (0, 1].
double dampingRatioForRestitution(double restitution);

}  // namespace ballast::dem
