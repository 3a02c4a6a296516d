#pragma once
// O(N) linked-cell search for candidate stone pairs (Allen & Tildesley, Computer Simulation of
// Liquids, Sec. 5.3): cells of edge >= the largest interaction range, 27-cell stencil.
#include <Eigen/Core>

#include <vector>

namespace ballast::dem {

struct ParticlePair {
  int i;  // i < j
  int j;
};

// All pairs with |x_i - x_j| < r_i + r_j + skin, sorted by (i, j). Deterministic for any number
// of OpenMP threads.
std::vector<ParticlePair> findCandidatePairs(const std::vector<Eigen::Vector3d>& position,
                                             const std::vector<double>& radius, double skin);

}  // namespace ballast::dem
