#pragma once
// Range checks for configuration structs. Every failure names the field, the bad value and the
// allowed range, e.g. "materials.ballast.poisson_ratio = 0.7 is out of range [0, 0.5)".
#include <string>

namespace ballast::dem {

struct Range {
  double low;
  double high;
  bool lowClosed = true;
  bool highClosed = true;
};

// Throws std::invalid_argument unless value lies in range (NaN always fails).
void requireInRange(const std::string& field, double value, const Range& range);

// Throws std::invalid_argument with "field = value <reason>".
[[noreturn]] void failField(const std::string& field, double value, const std::string& reason);

}  // namespace ballast::dem
