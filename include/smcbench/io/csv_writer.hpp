// Number formatting shared by every CSV and JSON output.
#pragma once

#include <string>

namespace smcbench {

/// 17 significant digits (round-trips a double exactly); empty for NaN (a null field).
std::string format_csv_number(double value);

}  // namespace smcbench
