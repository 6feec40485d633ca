#pragma once
// Numbers in messages, one way each: short_number as a person reads it (%g: 600, 0.05, 1e-09),
// exact_number with every bit (%.17g), for a value someone will paste back into a command.
#include <cstdio>
#include <string>

namespace spinfin {

inline std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

inline std::string exact_number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

}  // namespace spinfin
