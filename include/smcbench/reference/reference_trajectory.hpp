// Desired joint trajectories qd(t) with analytic q̇d and q̈d (SPEC §2).
//
// seed_exponential (seed §IV): qd1 = 1.25 − (7/5) e^−t + (7/20) e^−4t,
//                              qd2 = 1.25 − e^−t + (1/4) e^−4t;  qd(0) = [0.2, 0.5], q̇d(0) = 0.
// sinusoid:  qd = offset + amplitude ⊙ sin(2π f t + phase).
// step:      qd = offset for t < time, offset + amplitude from then on (q̇d = q̈d = 0).
#pragma once

#include <Eigen/Core>

#include "smcbench/scenario/scenario.hpp"

namespace smcbench {

struct ReferenceSample {
  Eigen::Vector2d q;    ///< qd [rad]
  Eigen::Vector2d dq;   ///< q̇d [rad/s]
  Eigen::Vector2d ddq;  ///< q̈d [rad/s²]
};

class ReferenceTrajectory {
 public:
  explicit ReferenceTrajectory(const ReferenceConfig& config = {});
  ReferenceSample at(double t) const;
  /// The limit of qd as t → ∞ when it exists (seed_exponential: [1.25, 1.25]; step: the final
  /// value); for a sinusoid, its offset.
  Eigen::Vector2d final_position() const;

 private:
  ReferenceConfig config_;
};

}  // namespace smcbench
