#include "dem/contact/HertzMindlin.h"

#include "dem/contact/NormalHertz.h"
#include "dem/contact/RollingConstantTorque.h"
#include "dem/contact/RollingEpsd.h"
#include "dem/contact/TangentialMindlin.h"

#include <algorithm>
#include <cmath>

namespace ballast::dem {

namespace {

// gamma = 2 sqrt(5/6) zeta sqrt(S m*)   (EDEM manual, Hertz-Mindlin damping)
double dashpot(double zeta, double stiffness, double effectiveMass) {
  return 2.0 * std::sqrt(5.0 / 6.0) * zeta * std::sqrt(stiffness * effectiveMass);
}

Eigen::Vector3d rollingTorque(const ContactKinematics& k, const PairCoefficients& c,
                              const RollingLaw& law, double normalStiffness, double normalForce,
                              ContactState& state, double dt) {
  // The full relative angular velocity, twist about the normal included, as EDEM's CDT uses the
  // full omega: without it a stone spinning about the contact normal on the screen never stops.
  const Eigen::Vector3d omegaRoll = k.omegaI - k.omegaJ;
  if (law.model == RollingModel::ConstantTorque)
    return rolling::constantTorque(omegaRoll, c.rollingFriction, k.effectiveRadius, normalForce);
  const rolling::EpsdInput in{omegaRoll,         normalStiffness,   normalForce,
                              c.rollingFriction, k.effectiveRadius, k.rollingInertia,
                              law.epsd_damping_ratio};
  return rolling::epsdTorque(state.rollingTorque, in, dt);
}

}  // namespace

ContactResult evaluateHertzMindlin(const ContactKinematics& k, const PairCoefficients& c,
                                   const RollingLaw& law, ContactState& state, double dt) {
  const Eigen::Vector3d& n = k.normal;
  const double sn = hertz::stiffness(c.effectiveYoungs_Pa, k.effectiveRadius, k.overlap);
  const double st = mindlin::stiffness(c.effectiveShear_Pa, k.effectiveRadius, k.overlap);

  const Eigen::Vector3d contactVelocity =
      k.velocityRel - (k.leverArmI * k.omegaI + k.leverArmJ * k.omegaJ).cross(n);
  const double vn = contactVelocity.dot(n);
  const Eigen::Vector3d vt = contactVelocity - vn * n;

  // Total normal force, never attractive (the restitution mapping accounts for the cut).
  const double fn = std::max(0.0, hertz::force(c.effectiveYoungs_Pa, k.effectiveRadius, k.overlap) -
                                      dashpot(c.dampingRatio, sn, k.effectiveMass) * vn);
  const Eigen::Vector3d ft =
      mindlin::force(state.tangentialSpring, n, vt, st, dashpot(c.dampingRatio, st, k.effectiveMass),
                     c.slidingFriction * fn, dt);
  const Eigen::Vector3d mr = rollingTorque(k, c, law, sn, fn, state, dt);

  ContactResult r;
  r.forceOnI = fn * n + ft;
  r.torqueOnI = -k.leverArmI * n.cross(ft) + mr;
  r.torqueOnJ = -k.leverArmJ * n.cross(ft) - mr;
  return r;
}

}  // namespace ballast::dem
