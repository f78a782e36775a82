// The Sobol low-discrepancy sequence with the Joe–Kuo direction numbers
// (S. Joe and F. Y. Kuo, "Constructing Sobol sequences with better two-dimensional projections",
// SIAM J. Sci. Comput. 30, 2635–2654, 2008; table new-joe-kuo-6.21201, first 31 dimensions).
//
// Unscrambled, in Gray-code order, 32-bit: point i, coordinate j is the XOR of the direction
// numbers V_j,b over the set bits b of gray(i) = i ⊕ (i >> 1), divided by 2³². Point i depends
// only on i, so any run of a sweep computes its point alone (no sequential state).
#pragma once

#include <cstdint>

namespace smcbench {

constexpr int kSobolMaxDimensions = 31;

/// Coordinate `dimension` (0-based, < kSobolMaxDimensions) of point `index` (point 0 is the
/// origin), in [0, 1). @throws std::invalid_argument for a dimension beyond the table.
double sobol_point(std::uint32_t index, int dimension);

}  // namespace smcbench
