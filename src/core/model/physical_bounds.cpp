#include "legik/model/physical_bounds.hpp"

#include <cstdio>

namespace legik::bounds {

std::string beyond(const std::string& what, double value, double bound, const char* unit) {
  char v[32], b[32];
  std::snprintf(v, sizeof v, "%g", value);
  std::snprintf(b, sizeof b, "%.0e", bound);
  return what + " " + v + " " + unit + " is beyond the " + b + " " + unit + " any robot has";
}

}  // namespace legik::bounds
