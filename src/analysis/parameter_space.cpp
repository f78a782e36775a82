#include "smcbench/analysis/parameter_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "smcbench/io/errors.hpp"
#include "smcbench/io/number_format.hpp"
#include "smcbench/io/text.hpp"
#include "smcbench/scenario/scenario_schema.hpp"
#include "smcbench/sim/closed_loop.hpp"
#include "smcbench/sweep/distribution_quantile.hpp"
#include "smcbench/sweep/parameter_sampler.hpp"

namespace smcbench {
namespace {

constexpr double kTailProbability = 1e-9;  // SPEC §12: the range of an unbounded distribution

// Φ(z), the standard normal CDF, accurate in both tails.
double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

}  // namespace

ParameterSpace::ParameterSpace(const Scenario& base) : base_(base) {
  if (base_.sweep.parameters.empty()) {
    throw InputError("sweep.parameters: the analysis needs at least one swept parameter");
  }
  try {
    const ParameterSampler sampler(base_);
    columns_ = sampler.columns();
    changes_design_ = sampler.changes_design();
    changes_twin_ = sampler.changes_twin();
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("sweep: ") + e.what());
  }
  for (std::size_t p = 0; p < base_.sweep.parameters.size(); ++p) {
    const ParameterDistribution& d = base_.sweep.parameters[p];
    const NumericField field = find_numeric_field(base_, d.path);
    field_sizes_.push_back(field.size);
    for (int i = 0; i < field.size; ++i) {
      const std::string& column = columns_[nominal_.size()];
      parameter_of_.push_back(p);
      element_of_.push_back(i);
      nominal_.push_back(field.values[i]);
      const bool grid = std::holds_alternative<GridValues>(d.distribution);
      if (grid && !has_grid_) {
        has_grid_ = true;
        grid_column_ = column;
      }
      auto [lo, hi] = distribution_support(d.distribution, i, field.values[i]);
      if (!grid && !std::isfinite(lo)) {
        lo = distribution_quantile(d.distribution, i, field.values[i], kTailProbability);
      }
      if (!grid && !std::isfinite(hi)) {
        hi = distribution_quantile(d.distribution, i, field.values[i], 1.0 - kTailProbability);
      }
      if (field.bound == Bound::kNonNegative) lo = std::max(lo, 0.0);
      if (field.bound == Bound::kPositive || field.bound == Bound::kPositiveOrInf) {
        lo = std::max(lo, 1e-6 * hi);
      }
      if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi)) {
        throw InputError("sweep.parameters: " + column + " has no range to search (" +
                         format_number(lo) + " to " + format_number(hi) +
                         "): give it a distribution with a non-empty support");
      }
      range_.lower.push_back(lo);
      range_.upper.push_back(hi);
    }
  }
}

void ParameterSpace::from_standard_normal(const double* z, std::vector<double>& x) const {
  if (has_grid_) throw std::logic_error("from_standard_normal: a grid distribution has no CDF");
  x.resize(nominal_.size());
  for (std::size_t k = 0; k < nominal_.size(); ++k) {
    const Distribution& d = base_.sweep.parameters[parameter_of_[k]].distribution;
    // Φ(z) in (0, 1): clamp away from the ends so that the quantile stays finite.
    const double u = std::clamp(normal_cdf(z[k]), std::numeric_limits<double>::min(),
                                1.0 - std::numeric_limits<double>::epsilon() / 2);
    x[k] = distribution_quantile(d, element_of_[k], nominal_[k], u);
  }
}

Scenario ParameterSpace::apply(const std::vector<double>& x) const {
  Scenario s = base_;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const NumericField field = find_numeric_field(s, s.sweep.parameters[parameter_of_[k]].path);
    field.values[element_of_[k]] = x[k];
  }
  return s;
}

std::string ParameterSpace::set_arguments(const std::vector<double>& x) const {
  std::string out;
  std::size_t k = 0;
  for (std::size_t p = 0; p < field_sizes_.size(); ++p) {
    std::string value;
    if (field_sizes_[p] == 1) {
      value = format_number(x[k++]);
    } else {
      value = "[";
      for (int i = 0; i < field_sizes_[p]; ++i) value += (i ? ", " : "") + format_number(x[k++]);
      value += "]";
    }
    if (!out.empty()) out += ' ';
    out += "--set '" + base_.sweep.parameters[p].path + "=" + value + "'";
  }
  return out;
}

nlohmann::ordered_json ParameterSpace::point_json(const std::vector<double>& x) const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < columns_.size(); ++k) j[columns_[k]] = x[k];
  return j;
}

PointEvaluator::PointEvaluator(const ParameterSpace& space, const std::string& controller)
    : space_(space), controller_(controller) {
  const Scenario nominal = space_.apply(space_.nominal());
  bool found = false;
  for (std::size_t c = 0; c < nominal.controllers.size(); ++c) {
    if (nominal.controllers[c].name == controller) {
      index_ = c;
      found = true;
    }
  }
  if (!found) throw InputError("no controller '" + controller + "' in the scenario");
  if (!space_.changes_design()) {
    try {
      nominal_set_ = std::make_shared<const ControllerSet>(design_controllers(nominal));
    } catch (const std::runtime_error& e) {
      throw InputError(std::string("cannot design the controllers: ") + e.what());
    }
    if (!space_.changes_twin()) {
      auto twin = std::make_shared<Trajectory>();
      const ClosedLoop twin_loop(twin_scenario(nominal), nominal.sweep.seed, 0);
      auto c = nominal_set_->prototypes[index_]->clone();
      twin_loop.run(*c, *twin);
      nominal_twin_ = twin;
    }
  }
}

PointOutcome PointEvaluator::evaluate(const std::vector<double>& x) const {
  Trajectory trajectory;
  return evaluate(x, trajectory);
}

PointOutcome PointEvaluator::evaluate(const std::vector<double>& x, Trajectory& trajectory) const {
  const Scenario s = space_.apply(x);
  PointOutcome out;
  std::shared_ptr<const ControllerSet> set = nominal_set_;
  if (set == nullptr) {
    set = std::make_shared<const ControllerSet>(design_controllers(s, DesignFailures::kRecord));
  }
  const Controller* prototype = set->prototypes[index_].get();
  if (prototype == nullptr) {
    out.status = RunStatus::kFailed;
    out.metrics.fill(std::numeric_limits<double>::quiet_NaN());
    out.robustness = judge_run(s.requirements, out.metrics, RunStatus::kFailed).robustness;
    return out;
  }
  auto controller = prototype->clone();
  const ClosedLoop loop(s, s.sweep.seed, 0);
  loop.run(*controller, trajectory);
  return judge(s, *prototype, trajectory);
}

PointOutcome PointEvaluator::judge(const Scenario& s, const Controller& prototype,
                                   const Trajectory& trajectory) const {
  Trajectory twin_storage;
  const Trajectory* twin = nominal_twin_.get();
  if (twin == nullptr) {
    auto controller = prototype.clone();
    const ClosedLoop twin_loop(twin_scenario(s), s.sweep.seed, 0);
    twin_loop.run(*controller, twin_storage);
    twin = &twin_storage;
  }
  PointOutcome out;
  out.metrics = compute_metrics(trajectory, s.simulation, twin);
  const RunVerdict verdict = judge_run(s.requirements, out.metrics, trajectory.status);
  out.status = verdict.status;
  out.robustness = verdict.robustness;
  return out;
}

std::vector<std::string> selected_controllers(const Scenario& scenario, const std::string& only) {
  std::vector<std::string> all;
  for (const auto& c : scenario.controllers) all.push_back(c.name);
  if (only.empty()) return all;
  std::vector<std::string> chosen;
  std::size_t start = 0;
  while (start <= only.size()) {
    const std::size_t end = std::min(only.find(',', start), only.size());
    const std::string name = only.substr(start, end - start);
    if (std::find(all.begin(), all.end(), name) == all.end()) {
      throw InputError("--controllers: no controller '" + name + "' in the scenario (it has " +
                       join(all) + ")" + did_you_mean(name, all));
    }
    chosen.push_back(name);
    start = end + 1;
  }
  return chosen;
}

}  // namespace smcbench
