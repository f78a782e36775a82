// The space the analyses beyond Monte Carlo search (SPEC §12): the scenario's sweep.parameters,
// one coordinate per element of a field (a vector field counts per element), and one controller
// of the scenario evaluated at a point of it on the random draws of run 0 — as `simulate` runs
// it, so that a point replays exactly with `smcbench simulate SCENARIO --set PATH=VALUE …`.
//
// The range of a coordinate (SPEC §12) is its distribution's support when bounded, else its
// 1e-9 and 1 − 1e-9 quantiles, intersected with the field's physical range (kPositive: > 0,
// represented by a lower bound of 1e-6 × the upper one; kNonNegative: ≥ 0). A grid
// distribution's range is its smallest and largest value of that element.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "smcbench/analysis/box_search.hpp"
#include "smcbench/control/controller_set.hpp"
#include "smcbench/metrics/requirements.hpp"
#include "smcbench/scenario/scenario.hpp"
#include "smcbench/sim/trajectory.hpp"

namespace smcbench {

class ParameterSpace {
 public:
  /// @throws InputError when the scenario has no sweep.parameters (the analyses need a space).
  explicit ParameterSpace(const Scenario& base);

  int dimensions() const { return static_cast<int>(columns_.size()); }
  /// A scalar field's path, or path.i per element of a vector field (runs.csv's columns).
  const std::vector<std::string>& columns() const { return columns_; }
  /// The base scenario's value of every coordinate.
  const std::vector<double>& nominal() const { return nominal_; }
  /// The SPEC §12 range of every coordinate (a valid Box: finite, lower < upper).
  /// @throws InputError naming the coordinate whose range is empty.
  const Box& range() const { return range_; }
  /// True when some coordinate has a grid distribution (refused by `estimate`).
  bool has_grid() const { return has_grid_; }
  /// The first coordinate with a grid distribution, or "" (for error messages).
  const std::string& grid_column() const { return grid_column_; }

  /// x_k = F_k⁻¹(Φ(z_k)): a point of standard normal space mapped through each coordinate's
  /// inverse CDF (distribution_quantile). @throws std::logic_error when has_grid().
  void from_standard_normal(const double* z, std::vector<double>& x) const;

  /// The base scenario with the coordinates set to x (every other field as in the file).
  Scenario apply(const std::vector<double>& x) const;
  /// True when a coordinate changes what the controllers are designed from, or the twin.
  bool changes_design() const { return changes_design_; }
  bool changes_twin() const { return changes_twin_; }

  /// "--set 'path=v'" (scalar) or "--set 'path=[v0, v1]'" (vector) for every swept field at x,
  /// values in the 17-digit format: the replay of a point with `simulate`.
  std::string set_arguments(const std::vector<double>& x) const;
  /// {"<column>": value} of x, in column order.
  nlohmann::ordered_json point_json(const std::vector<double>& x) const;

 private:
  Scenario base_;
  std::vector<std::string> columns_;
  std::vector<std::size_t> parameter_of_;  // per coordinate: its sweep parameter
  std::vector<int> element_of_;            // per coordinate: its element in the field
  std::vector<int> field_sizes_;           // per sweep parameter
  std::vector<double> nominal_;
  Box range_;
  bool has_grid_ = false;
  std::string grid_column_;
  bool changes_design_ = false;
  bool changes_twin_ = false;
};

/// What one evaluation of a controller at a point found.
struct PointOutcome {
  RunStatus status = RunStatus::kOk;
  double robustness = 0.0;  ///< ρ (SPEC §9); NaN with no requirements
  MetricValues metrics{};
};

/// One controller of a scenario, run at points of its parameter space on the draws of run 0.
/// Thread-safe: evaluate() may be called concurrently.
class PointEvaluator {
 public:
  /// @throws InputError when `controller` is not a controller of the scenario, or when the
  /// nominal scenario's controllers cannot be designed.
  PointEvaluator(const ParameterSpace& space, const std::string& controller);

  /// The controller at x: failed (design failed at x), diverged, violated or ok, its ρ and its
  /// metrics. Never throws for a bad plant: a diverging run is a result.
  PointOutcome evaluate(const std::vector<double>& x) const;
  /// The same outcome with its trajectory (for figures of a reported point).
  PointOutcome evaluate(const std::vector<double>& x, Trajectory& trajectory) const;
  /// The verdict on a trajectory of the controller (under `prototype`, its design at the
  /// point) in scenario `s` (the space applied at a point): its metrics against the twin
  /// (SPEC §6b), its status and ρ — what evaluate() does after its run; the margins judge a
  /// predicted run with it.
  PointOutcome judge(const Scenario& s, const Controller& prototype,
                     const Trajectory& trajectory) const;

  const std::string& controller() const { return controller_; }

 private:
  const ParameterSpace& space_;
  std::string controller_;
  std::size_t index_ = 0;
  std::shared_ptr<const ControllerSet> nominal_set_;  // when no coordinate changes the design
  std::shared_ptr<const Trajectory> nominal_twin_;    // when no coordinate changes the twin
};

/// The names of the controllers of `scenario`, in scenario order, or those of `only`
/// (comma-separated) after checking each exists. @throws InputError naming an unknown one.
std::vector<std::string> selected_controllers(const Scenario& scenario, const std::string& only);

}  // namespace smcbench
