#include "smcbench/control/csmc.hpp"

namespace smcbench {

Csmc::Csmc(const ControllerConfig& config, std::shared_ptr<const ErrorModel> error_model)
    : SlidingModeController(
          config, error_model,
          std::make_shared<const std::vector<SurfaceStep>>(
              build_surface_steps(*error_model, config.surface_lambda))) {}

std::unique_ptr<Controller> Csmc::clone() const {
  auto copy = std::make_unique<Csmc>(*this);
  copy->reset();
  return copy;
}

Eigen::Vector2d Csmc::compute(int k, const Eigen::Vector4d& x) {
  const SurfaceStep& s = (*surface_)[static_cast<std::size_t>(k)];
  const Eigen::Vector2d Dx = apply_surface(lambda_, x);
  const Eigen::Vector2d DGdx = s.DGd * x;
  const Eigen::Vector2d Dd = estimate_disturbance(k, Dx, DGdx);
  sigma_ = Dx;                                                          // eq. (20)
  const Eigen::Vector2d u = -s.DHd_inv * (DGdx + Dd) - switching_term(sigma_);  // eq. (24)
  u_prev_ = u;
  return u;
}

}  // namespace smcbench
