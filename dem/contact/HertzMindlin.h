#pragma once
// Hertz-Mindlin no-slip contact as defined in the EDEM manual, with a choice of rolling law.
// Assembles NormalHertz, TangentialMindlin, DampingFromRestitution and a rolling model for one
// contact; the caller supplies the kinematics (stone-stone or stone-wall).
#include "dem/contact/ContactHistory.h"
#include "dem/material/PairTable.h"

namespace ballast::dem {

enum class RollingModel { ConstantTorque, Epsd };

struct RollingLaw {
  RollingModel model = RollingModel::Epsd;
  double epsd_damping_ratio = 0.3;  // eta_r, Ai et al. 2011 recommend 0.3; [0, 1]
};

struct ContactKinematics {
  Eigen::Vector3d normal;       // unit, from j (or the wall) towards the centre of i
  double overlap;               // m, > 0
  double effectiveRadius;       // R*, m
  double effectiveMass;         // m*, kg
  double leverArmI;             // m, centre of i to the contact point
  double leverArmJ;             // m, 0 for a wall
  Eigen::Vector3d velocityRel;  // v_i - v_j, m/s
  Eigen::Vector3d omegaI;       // rad/s
  Eigen::Vector3d omegaJ;       // rad/s, 0 for a wall
  double rollingInertia;        // I_r for the EPSD dashpot, kg m^2
};

struct ContactResult {
  Eigen::Vector3d forceOnI = Eigen::Vector3d::Zero();  // j feels -forceOnI
  Eigen::Vector3d torqueOnI = Eigen::Vector3d::Zero();
  Eigen::Vector3d torqueOnJ = Eigen::Vector3d::Zero();
};

// Updates the history in `state` and returns forces and torques of one touching contact.
ContactResult evaluateHertzMindlin(const ContactKinematics& k, const PairCoefficients& c,
                                   const RollingLaw& rolling, ContactState& state, double dt);

}  // namespace ballast::dem
