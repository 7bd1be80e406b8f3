#pragma once
// Numbers as the tool's tables and summaries print them.
#include <ios>
#include <sstream>
#include <string>

namespace csef::cli {

/// v in fixed notation with `precision` digits after the point ("0.3600").
inline std::string num(double v, int precision = 4) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(precision);
  o << v;
  return o.str();
}

}  // namespace csef::cli
