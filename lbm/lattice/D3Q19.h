#pragma once
#include "lbm/lattice/Lattice.h"

namespace ballast::lbm {

// D3Q19: rest, 6 faces, 12 edges. Weights 1/3, 1/18, 1/36 (Qian, d'Humieres & Lallemand 1992).
struct D3Q19 {
  static constexpr int D = 3;
  static constexpr int Q = 19;
  static constexpr const char* name = "D3Q19";
  static constexpr int c[Q][3] = {
      {0, 0, 0},  {1, 0, 0},   {-1, 0, 0}, {0, 1, 0},  {0, -1, 0}, {0, 0, 1},   {0, 0, -1},
      {1, 1, 0},  {-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}, {1, 0, 1},  {-1, 0, -1}, {1, 0, -1},
      {-1, 0, 1}, {0, 1, 1},   {0, -1, -1}, {0, 1, -1}, {0, -1, 1}};
  static constexpr double w[Q] = {1.0 / 3,  1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18,
                                  1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36,
                                  1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36};
  static constexpr auto opp = oppositeTable<D3Q19>();
};

}  // namespace ballast::lbm
