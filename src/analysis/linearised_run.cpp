#include "smcbench/analysis/linearised_run.hpp"

#include <cstddef>
#include <limits>
#include <memory>
#include <stdexcept>

#include "smcbench/analysis/period_map.hpp"
#include "smcbench/sim/closed_loop.hpp"

namespace smcbench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Scenario without_sensor_noise(Scenario s) {
  s.sensor_noise = SensorNoiseConfig{};
  return s;
}

PeriodState initial_state(const Scenario& s) {
  PeriodState p;
  p.y << s.initial.q[0], s.initial.q[1], s.initial.dq[0], s.initial.dq[1];
  return p;
}

// Sample k of a run from the loop's states z(k) and z(k+1) (ClosedLoop::control's record).
void record(int k, const Eigen::VectorXd& z, const Eigen::VectorXd& next,
            const ErrorModelStep& step, TrajectorySample& s) {
  s.t = step.t;
  s.q = z.head<2>();
  s.dq = z.segment<2>(2);
  s.qd = step.qd;
  s.dqd = step.dqd;
  s.x << step.qd - s.q, step.dqd - s.dq;
  s.tau = next.segment<2>(4);  // τc(k), the command applied over the period
  s.u = step.tau_d - s.tau;
  s.sigma.setConstant(kNaN);
  s.tau_act = k == 0 ? s.tau : Eigen::Vector2d(z.segment<2>(6));
}

}  // namespace

LinearisedRun::LinearisedRun(const Scenario& nominal, const Controller& prototype) {
  const Scenario s = without_sensor_noise(nominal);
  PeriodMap layout(s, prototype, PerturbedEntries::kDynamicAndConstant);
  const auto c = prototype.clone();
  c->reset();
  const int N = s.steps();
  const auto& steps = c->error_model().steps;
  nominal_.samples.resize(static_cast<std::size_t>(N) + 1);
  PeriodState state = initial_state(s);
  // Periods 0 … N: z(N + 1) carries τc(N), the command of the last sample.
  for (int k = 0; k <= N; ++k) {
    before_.push_back(save_controller_state(*c));
    hints_.push_back(state.step_hint);
    r_.push_back(layout.pack(state, before_.back()));
    if (!layout.loop().period(*c, k, state, k == 0)) return;
    const double limit = s.simulation.divergence_limit;
    if (k < N && (!state.y.allFinite() || state.y.head<2>().cwiseAbs().maxCoeff() > limit ||
                  state.y.tail<2>().cwiseAbs().maxCoeff() > limit))
      return;
  }
  r_.push_back(layout.pack(state, save_controller_state(*c)));
  for (int k = 0; k <= N; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    record(k, r_[kk], r_[kk + 1], steps[kk], nominal_.samples[kk]);
  }
  nominal_.size = N + 1;
  sample_time_ = s.simulation.sample_time;
  defined_ = true;
}

bool LinearisedRun::shares_time_grid(const Scenario& perturbed) const {
  return perturbed.steps() + 2 == static_cast<int>(r_.size()) &&
         perturbed.simulation.sample_time == sample_time_;
}

int LinearisedRun::predict(const Scenario& perturbed, const Controller& prototype,
                           Trajectory& trajectory) const {
  if (!defined_) throw std::logic_error("LinearisedRun: the nominal run did not reach the end");
  if (!shares_time_grid(perturbed)) {
    throw std::logic_error("LinearisedRun: the perturbed scenario has another time grid");
  }
  const Scenario s = without_sensor_noise(perturbed);
  PeriodMap F(s, prototype, PerturbedEntries::kDynamicAndConstant);
  if (F.base().values.size() != before_.front().values.size()) {
    throw std::logic_error("LinearisedRun: the controller's state differs from the nominal one");
  }
  const int N = static_cast<int>(r_.size()) - 2;
  const auto& steps = F.controller().error_model().steps;
  const double limit = s.simulation.divergence_limit;
  trajectory.samples.resize(static_cast<std::size_t>(N) + 1);
  trajectory.status = RunStatus::kOk;
  trajectory.diverged_at = 0.0;
  trajectory.lagged = s.actuator.time_constant > 0.0;
  // e(0): the perturbed loop's initial state (its controller reset) against the nominal one's.
  Eigen::VectorXd z = F.pack(initial_state(s), F.base());
  Eigen::VectorXd e = z - r_.front();
  for (int k = 0; k <= N; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    F.hold(k, before_[kk], hints_[kk]);
    const Eigen::MatrixXd J = F.jacobian(r_[kk]);
    e = J * e + (F(r_[kk]) - r_[kk + 1]);
    const Eigen::VectorXd next = r_[kk + 1] + e;
    record(k, z, next, steps[kk], trajectory.samples[kk]);
    trajectory.size = k + 1;
    if (k == N) break;
    const Eigen::Vector4d y = next.head<4>();
    if (!next.allFinite() || y.head<2>().cwiseAbs().maxCoeff() > limit ||
        y.tail<2>().cwiseAbs().maxCoeff() > limit) {
      trajectory.status = RunStatus::kDiverged;
      trajectory.diverged_at = (k + 1) * s.simulation.sample_time;
      break;
    }
    z = next;
  }
  return F.evaluations();
}

}  // namespace smcbench
