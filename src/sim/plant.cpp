#include "smcbench/sim/plant.hpp"

#include "smcbench/sim/rk4.hpp"

namespace smcbench {

ArmState Plant::derivative(const ArmState& y, const Eigen::Vector2d& tau) const {
  ArmState dy;
  dy.head<2>() = y.tail<2>();
  dy.tail<2>() = arm_.forward_dynamics(y.head<2>(), y.tail<2>(), tau);
  return dy;
}

void Plant::advance(ArmState& y, double t0, double period, int substeps,
                    const Eigen::Vector2d& tau, const DisturbanceSet& disturbances,
                    std::uint64_t first_substep) const {
  const double h = period / substeps;
  if (disturbances.empty() && !disturbances.has_noise()) {
    const auto f = [&](double, const ArmState& s) { return derivative(s, tau); };
    for (int j = 0; j < substeps; ++j) y = rk4_step(f, t0 + j * h, y, h);
    return;
  }
  for (int j = 0; j < substeps; ++j) {
    const Eigen::Vector2d held = tau + disturbances.noise(first_substep + static_cast<std::uint64_t>(j));
    const auto f = [&](double t, const ArmState& s) {
      return derivative(s, held + disturbances.deterministic(t));
    };
    y = rk4_step(f, t0 + j * h, y, h);
  }
}

}  // namespace smcbench
