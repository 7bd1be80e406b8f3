// Numbers as the study's tables and summaries print them.
#pragma once

#include <ios>
#include <sstream>
#include <string>

namespace csef::study {

/// v in fixed notation with `precision` digits after the point ("0.3600").
inline std::string num(double v, int precision = 4) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(precision);
  o << v;
  return o.str();
}

/// v with `digits` significant digits in the stream's default notation ("0.00123",
/// "1.2e-05"); 17 digits give the double back exactly when read ("full precision").
inline std::string sci(double v, int digits = 3) {
  std::ostringstream o;
  o.precision(digits);
  o << v;
  return o.str();
}

}  // namespace csef::study
