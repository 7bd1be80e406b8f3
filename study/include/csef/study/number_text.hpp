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

/// v with 3 significant digits in the stream's default notation ("0.00123", "1.2e-05").
inline std::string sci(double v) {
  std::ostringstream o;
  o.precision(3);
  o << v;
  return o.str();
}

}  // namespace csef::study
