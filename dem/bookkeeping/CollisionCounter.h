#pragma once
// Stone-stone contacts *started* (a pair that did not touch in the previous step and touches now),
// in total and per unit time over a window (paper Fig. 11, "collision frequency").
#include <cstdint>

namespace ballast::dem {

struct CollisionCounter {
  std::uint64_t total = 0;
  std::uint64_t in_window = 0;
  double window_start_s = 0.0;

  void record(std::uint64_t started) {
    total += started;
    in_window += started;
  }
  void restartWindow(double now_s) {
    in_window = 0;
    window_start_s = now_s;
  }
  // Started contacts per second since the window start (0 for an empty window).
  double rate(double now_s) const {
    return now_s > window_start_s ? static_cast<double>(in_window) / (now_s - window_start_s) : 0.0;
  }
};

}  // namespace ballast::dem
