#include "dem/config/Validate.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ballast::dem {

void failField(const std::string& field, double value, const std::string& reason) {
  std::ostringstream msg;
  msg << field << " = " << value << ' ' << reason;
  throw std::invalid_argument(msg.str());
}

void requireInRange(const std::string& field, double value, const Range& range) {
  const bool aboveLow = range.lowClosed ? value >= range.low : value > range.low;
  const bool belowHigh = range.highClosed ? value <= range.high : value < range.high;
  if (aboveLow && belowHigh) return;
  std::ostringstream bounds;
  bounds << "is out of range " << (range.lowClosed ? '[' : '(') << range.low << ", " << range.high
         << (range.highClosed ? ']' : ')');
  failField(field, value, bounds.str());
}

}  // namespace ballast::dem
