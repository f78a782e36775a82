#include "smcbench/analysis/period_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace smcbench {

PeriodMap::PeriodMap(const Scenario& scenario, const Controller& prototype,
                     PerturbedEntries entries)
    : loop_(scenario, scenario.sweep.seed, 0), controller_(prototype.clone()) {
  controller_->reset();
  base_ = save_controller_state(*controller_);
  for (std::size_t i = 0; i < base_.values.size(); ++i) {
    if (base_.dynamic[i] || (entries == PerturbedEntries::kDynamicAndConstant && base_.constant[i]))
      entries_.push_back(i);
  }
}

void PeriodMap::hold(int k, const ControllerState& base, double step_hint) {
  step_ = k;
  step_hint_ = step_hint;
  base_ = base;
}

std::vector<std::string> PeriodMap::names() const {
  std::vector<std::string> n{"q1", "q2", "dq1", "dq2", "tau_c1", "tau_c2", "tau_a1", "tau_a2"};
  for (std::size_t i : entries_) n.push_back(base_.names[i]);
  return n;
}

Eigen::VectorXd PeriodMap::pack(const PeriodState& loop_state,
                                const ControllerState& controller) const {
  Eigen::VectorXd z(size());
  z.head<4>() = loop_state.y;
  z.segment<2>(4) = loop_state.command;
  z.segment<2>(6) = loop_state.lag;
  for (std::size_t j = 0; j < entries_.size(); ++j)
    z[kLoopStates + static_cast<Eigen::Index>(j)] = controller.values[entries_[j]];
  return z;
}

PeriodState PeriodMap::loop_state(const Eigen::VectorXd& z) {
  PeriodState s;
  s.y = z.head<4>();
  s.command = z.segment<2>(4);
  s.lag = z.segment<2>(6);
  return s;
}

Eigen::VectorXd PeriodMap::operator()(const Eigen::VectorXd& z, bool adopt) {
  ++evaluations_;
  std::vector<double> c = base_.values;
  for (std::size_t j = 0; j < entries_.size(); ++j)
    c[entries_[j]] = z[kLoopStates + static_cast<Eigen::Index>(j)];
  restore_controller_state(*controller_, c);
  PeriodState s = loop_state(z);
  s.step_hint = step_hint_;
  Eigen::VectorXd out(z.size());
  if (!loop_.period(*controller_, step_, s, step_ == 0)) {
    out.setConstant(std::numeric_limits<double>::quiet_NaN());
    return out;
  }
  const ControllerState after = save_controller_state(*controller_);
  out = pack(s, after);
  if (adopt) {
    for (std::size_t i = 0; i < base_.values.size(); ++i) {
      if (!base_.dynamic[i]) base_.values[i] = after.values[i];
    }
  }
  return out;
}

Eigen::MatrixXd PeriodMap::jacobian(const Eigen::VectorXd& z) {
  Eigen::MatrixXd J(z.size(), z.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    const double h = 1e-6 * std::max(1.0, std::fabs(z[i]));
    Eigen::VectorXd plus = z, minus = z;
    plus[i] += h;
    minus[i] -= h;
    J.col(i) = ((*this)(plus) - (*this)(minus)) / (2.0 * h);
  }
  return J;
}

}  // namespace smcbench
