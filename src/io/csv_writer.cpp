#include "smcbench/io/csv_writer.hpp"

#include <cmath>
#include <cstdio>

namespace smcbench {

std::string format_csv_number(double value) {
  if (std::isnan(value)) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

}  // namespace smcbench
