// The simulated arm: the plant's dynamics (model plus overrides, friction, payload) integrated by
// RK4 under a zero-order-hold torque plus the disturbances (SPEC §5).
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "smcbench/model/two_link_arm.hpp"
#include "smcbench/sim/disturbance.hpp"

namespace smcbench {

/// Plant state [q; q̇].
using ArmState = Eigen::Vector4d;

class Plant {
 public:
  explicit Plant(const ArmParameters& parameters) : arm_(parameters) {}

  const TwoLinkArm& arm() const { return arm_; }

  /// ẏ = [q̇; q̈(τ + τ_dist)] at time t, with a disturbance torque already evaluated.
  ArmState derivative(const ArmState& y, const Eigen::Vector2d& tau) const;

  /// Advances y over one hold period [t0, t0 + period) with `substeps` RK4 steps under the held
  /// torque `tau`. τ_dist is evaluated at every RK4 stage time; its random part is held per
  /// substep, the substeps being numbered from `first_substep`.
  void advance(ArmState& y, double t0, double period, int substeps, const Eigen::Vector2d& tau,
               const DisturbanceSet& disturbances, std::uint64_t first_substep) const;

 private:
  TwoLinkArm arm_;
};

}  // namespace smcbench
