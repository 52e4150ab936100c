// Number formatting shared by the command line, the report and its sections: one printf-style
// conversion of a double, and the 17 significant digits that print a double exactly.
#pragma once

#include <cstdio>
#include <string>

namespace schlickbrdf_cli {

// x through the printf format f (one double conversion; the longest result here is a %.17g).
inline std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

// 17 significant digits: enough to read the same double back.
inline std::string format17(double x) { return fmt("%.17g", x); }

}  // namespace schlickbrdf_cli
