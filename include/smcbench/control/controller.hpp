// The interface every control law implements, and the sliding-surface machinery CSMC and OSMC
// share (SPEC §3–4).
//
// A controller object is a *design* (immutable schedule, shared through a shared_ptr and
// computed once per scenario) plus the *state* of one run (x(k−1), u(k−1), h(k) …). `clone()`
// gives a fresh run state on the same shared schedule, so each sweep thread owns its controllers
// and the schedule is never copied. `compute` and `record_applied` allocate nothing.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "smcbench/control/error_model.hpp"
#include "smcbench/scenario/scenario.hpp"

namespace smcbench {

class Controller {
 public:
  virtual ~Controller() = default;

  /// A controller with the same design and a fresh run state.
  virtual std::unique_ptr<Controller> clone() const = 0;

  /// Starts a new run; the next compute() is step k = 0.
  virtual void reset() = 0;
  /// u(k) from the measured error x(k); called once per step, k = 0, 1, …
  virtual Eigen::Vector2d compute(int k, const Eigen::Vector4d& x) = 0;
  /// The input actually applied at the step just computed, τd(k) − τ_applied(k) (SPEC §3): it
  /// differs from compute()'s result when the actuator saturates.
  virtual void record_applied(const Eigen::Vector2d& u) = 0;
  /// σ(k) of the last compute() (zero for laws without a surface).
  virtual Eigen::Vector2d sigma() const = 0;

  const ControllerConfig& config() const { return config_; }
  const std::string& name() const { return config_.name; }
  const ErrorModel& error_model() const { return *error_model_; }
  /// The nominal feed-forward τd(k) (seed eq. 8).
  const Eigen::Vector2d& feedforward(int k) const {
    return error_model_->steps[static_cast<std::size_t>(k)].tau_d;
  }

 protected:
  Controller(ControllerConfig config, std::shared_ptr<const ErrorModel> error_model)
      : config_(std::move(config)), error_model_(std::move(error_model)) {}

  ControllerConfig config_;
  std::shared_ptr<const ErrorModel> error_model_;
};

/// The per-step products of the sliding matrix D = [Λ, I] with the error model (SPEC §4).
struct SurfaceStep {
  Matrix24 DGd;             ///< D Gd(k)
  Eigen::Matrix2d DHd;      ///< D Hd(k) = Te B(qd)⁻¹, invertible
  Eigen::Matrix2d DHd_inv;  ///< (D Hd(k))⁻¹
  Eigen::Matrix2d DHd_inv_DHd_prev;  ///< (D Hd(k))⁻¹ D Hd(k−1) (zero at k = 0)
};

/// D x for D = [Λ, I] with Λ = diag(lambda).
inline Eigen::Vector2d apply_surface(const Eigen::Vector2d& lambda, const Eigen::Vector4d& x) {
  return lambda.cwiseProduct(x.head<2>()) + x.tail<2>();
}

/// D as a matrix.
Matrix24 surface_matrix(const Pair& lambda);

/// D Gd, D Hd, (D Hd)⁻¹ for every step of the error model.
std::vector<SurfaceStep> build_surface_steps(const ErrorModel& model, const Pair& lambda);

/// Base of the discrete sliding-mode laws: forms the disturbance estimate of seed eq. (39),
/// written with its delay (SPEC §4):
///   D d̂(k) = D x(k) − D Gd(k−1) x(k−1) − D Hd(k−1) u(k−1),  d̂(0) = 0,
/// which estimates D Hd ρ(k−1). With `disturbance_estimate: false`, d̂ ≡ 0. Of step k−1 it keeps
/// only D Gd(k−1) x(k−1) (which CSMC's law computes anyway) and u(k−1).
class SlidingModeController : public Controller {
 public:
  void reset() override;
  void record_applied(const Eigen::Vector2d& u) override { u_prev_ = u; }
  Eigen::Vector2d sigma() const override { return sigma_; }

 protected:
  SlidingModeController(ControllerConfig config, std::shared_ptr<const ErrorModel> error_model,
                        std::shared_ptr<const std::vector<SurfaceStep>> surface);

  /// D d̂(k) given D x(k) and D Gd(k) x(k); keeps the latter for step k + 1.
  Eigen::Vector2d estimate_disturbance(int k, const Eigen::Vector2d& Dx,
                                       const Eigen::Vector2d& DGdx);
  /// K sw(σ) (zero without evaluating sw when K = 0).
  Eigen::Vector2d switching_term(const Eigen::Vector2d& sigma) const;

  std::shared_ptr<const std::vector<SurfaceStep>> surface_;
  Eigen::Vector2d lambda_;  // diagonal of Λ
  Eigen::Vector2d gain_;    // diagonal of K
  bool has_switching_;      // K ≠ 0
  Eigen::Vector2d DGdx_prev_ = Eigen::Vector2d::Zero();  // D Gd(k−1) x(k−1)
  Eigen::Vector2d u_prev_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d sigma_ = Eigen::Vector2d::Zero();
};

}  // namespace smcbench
