#include "dem/integrate/VelocityVerlet.h"
#include "dem/config/Parallel.h"

namespace ballast::dem::verlet {

void kick(Particles& p, const Eigen::Vector3d& gravity, double h) {
  const long n = static_cast<long>(p.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallelLoop)
  for (long i = 0; i < n; ++i) {
    p.velocity[i] += h * ((p.force[i] + p.externalForce[i]) / p.mass[i] + gravity);
    p.angularVelocity[i] += h * (p.torque[i] + p.externalTorque[i]) / p.inertia[i];
  }
}

void drift(Particles& p, double dt) {
  const long n = static_cast<long>(p.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallelLoop)
  for (long i = 0; i < n; ++i) {
    p.position[i] += dt * p.velocity[i];
    const Eigen::Vector3d& w = p.angularVelocity[i];
    const double angle = w.norm() * dt;
    if (angle > 0.0)
      p.orientation[i] = (Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.normalized())) *
                          p.orientation[i]).normalized();
  }
}

}  // namespace ballast::dem::verlet
