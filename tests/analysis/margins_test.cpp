// `smcbench margins` (SPEC §12): the linearisation against a closed form, the boundaries
// against brute force on a fine grid, and inertia_sweep's Done-when of issue 14.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include <Eigen/Eigenvalues>

#include "smcbench/analysis/linearised_run.hpp"
#include "smcbench/analysis/margins.hpp"
#include "smcbench/control/controller_set.hpp"
#include "smcbench/io/errors.hpp"
#include "smcbench/scenario/scenario_loader.hpp"
#include "smcbench/scenario/scenario_schema.hpp"
#include "smcbench/sweep/parameter_sampler.hpp"

namespace smcbench {
namespace {

// Two decoupled double integrators: point masses of 1e-6 kg, no gravity, so the arm is
// B = diag(J1, J2) to 1e-6 and C, G vanish; CSMC (Λ = 5, Te = 0.05) on it with the delayed
// estimate, the model's J1 = 5 against the plant's J1. Per joint, with r = J1_model / J1_plant and
// a = λ Te, the held loop [e, ė, D Gd x(k−1), u(k−1)] of margins.hpp has the characteristic
// polynomial z (2 (z − 1)³ + r ((4 + 4a) z² − (6 + 3a) z + (2 + a))) (sympy, from x(k+1) =
// [[1, Te], [0, 1]] x + [Te²/2, Te]ᵀ u / J_plant and u(k) = u(k−1) − (J_model/Te)(D Gd x(k) +
// D x(k) − D Gd x(k−1))). Jury's test: it is Schur stable exactly for
//   4a / ((3a + 2)(a + 2)) < r < 4 / (3 + 2a),
// the upper end by a root through z = −1 (p(−1) = 0), the lower one by a complex pair through the
// unit circle (a0² − 1 = a0 a2 − a1 for the monic cubic). So J1_plant's boundaries are
//   lower = 5 (3 + 2a) / 4 = 4.375,  upper = 5 (3a + 2)(a + 2) / (4a) = 30.9375.
const char* kDecoupled =
    "name: decoupled\n"
    "model: {m1: 1.0e-6, m2: 1.0e-6, g: 0.0}\n"
    "controllers:\n"
    "  - {name: csmc, type: csmc}\n"
    "sweep:\n"
    "  parameters:\n"
    "    plant.J1: {dist: uniform, low: 1.0, high: 40.0}\n";

constexpr double kA = 5.0 * 0.05;
const double kLower = 5.0 * (3.0 + 2.0 * kA) / 4.0;
const double kUpper = 5.0 * (3.0 * kA + 2.0) * (kA + 2.0) / (4.0 * kA);

// The spectral radius of the closed form at r, by the companion matrix of the monic cubic.
double closed_form_radius(double r) {
  const double a2 = (2.0 * kA * r + 2.0 * r - 3.0), a1 = (3.0 - 1.5 * kA * r - 3.0 * r),
               a0 = (0.5 * kA * r + r - 1.0);
  Eigen::Matrix3d C;
  C << -a2, -a1, -a0, 1, 0, 0, 0, 1, 0;
  return C.eigenvalues().cwiseAbs().maxCoeff();
}

double radius_at(const Scenario& base, const std::string& path, double value) {
  Scenario s = base;
  *find_numeric_field(s, path).values = value;
  const ControllerSet set = design_controllers(s);
  return linearise_final_equilibrium(s, *set.prototypes[0]).spectral_radius;
}

TEST(Margins, LinearisationMatchesTheClosedForm) {
  const Scenario s = load_scenario_text(kDecoupled, "decoupled");
  for (const double J1 : {2.0, 4.0, 4.4, 5.0, 10.0, 25.0, 35.0}) {
    // The other joint (r = 1, radius 0.776) is in the loop too: the larger of the two.
    const double expected = std::max(closed_form_radius(5.0 / J1), closed_form_radius(1.0));
    // The arm's point masses of 1e-6 kg shift it by about that much.
    EXPECT_NEAR(radius_at(s, "plant.J1", J1), expected, 1e-5 * expected) << "J1 = " << J1;
  }
}

TEST(Margins, BoundariesOfTheDecoupledArmAreTheClosedForm) {
  const Scenario s = load_scenario_text(kDecoupled, "decoupled");
  const ParameterSpace space(s);
  MarginOptions o;
  o.tol = 1e-5;
  o.threads = 2;
  const auto m = compute_margins(space, {"csmc"}, o);
  ASSERT_EQ(m.size(), 1u);
  const CoordinateMargin& c = m[0].coordinates.at(0);
  ASSERT_TRUE(c.lower.predicted && c.upper.predicted);
  EXPECT_NEAR(*c.lower.predicted, kLower, 1e-3);
  EXPECT_NEAR(*c.upper.predicted, kUpper, 1e-3);
  // The nonlinear run (the moving reference, 10 s, the requirements' 0.05 rad) fails near the
  // same lower boundary; within 5 % of the nominal value, the Done-when's measure.
  ASSERT_TRUE(c.lower.simulated);
  EXPECT_NEAR(*c.lower.simulated, kLower, 0.05 * 5.0);
  // This loop is linear in its state: the run linearised along the nominal run is the run, so
  // its boundary is the simulated one, to the bisection's width on each side.
  const double width = o.tol * (c.upper_end - c.lower_end);
  ASSERT_TRUE(c.lower.linearised);
  EXPECT_NEAR(*c.lower.linearised, *c.lower.simulated, 2.0 * width);
  EXPECT_EQ(c.upper.linearised.has_value(), c.upper.simulated.has_value());
  if (c.upper.linearised && c.upper.simulated) {
    EXPECT_NEAR(*c.upper.linearised, *c.upper.simulated, 2.0 * width);
  }
  EXPECT_EQ(c.nominal_status, RunStatus::kOk);
  EXPECT_EQ(c.nominal_linearised_status, RunStatus::kOk);
  EXPECT_NEAR(c.nominal_spectral_radius, closed_form_radius(1.0), 1e-6);
}

// Brute force: the status, the spectral radius and the linearised run's status on a fine grid of
// plant.J1 below the nominal value agree with the bisection's boundaries (every grid point between
// the boundary and the nominal value is ok, the grid point just beyond it is not).
TEST(Margins, BoundaryAgreesWithBruteForceOnAFineGrid) {
  const Scenario s =
      load_scenario_file(std::string(SMCBENCH_SOURCE_DIR) + "/scenarios/inertia_sweep.yaml");
  const ParameterSpace space(s);
  MarginOptions o;
  o.parameters = {"plant.J1"};
  o.threads = 2;
  const auto m = compute_margins(space, {"csmc"}, o);
  const CoordinateMargin& c = m[0].coordinates.at(0);
  ASSERT_TRUE(c.lower.simulated && c.lower.predicted && c.lower.linearised);
  const double width = o.tol * (c.upper_end - c.lower_end);
  const PointEvaluator e(space, "csmc");
  const Scenario nominal = space.apply(space.nominal());
  const ControllerSet set = design_controllers(nominal);
  const LinearisedRun along(nominal, *set.prototypes[0]);
  const int n = 120;
  for (int i = 0; i <= n; ++i) {
    const double J1 = c.lower_end + (c.nominal - c.lower_end) * i / n;
    std::vector<double> x = space.nominal();
    x[0] = J1;
    const bool ok = e.evaluate(x).status == RunStatus::kOk;
    const double radius = radius_at(nominal, "plant.J1", J1);
    if (J1 > *c.lower.simulated + width) {
      EXPECT_TRUE(ok) << "J1 = " << J1;
    }
    if (J1 < *c.lower.simulated - width && J1 > *c.lower.simulated - 0.1) {
      EXPECT_FALSE(ok) << "J1 = " << J1;
    }
    if (J1 > *c.lower.predicted + width) {
      EXPECT_LT(radius, 1.0) << "J1 = " << J1;
    }
    if (J1 < *c.lower.predicted - width) {
      EXPECT_GE(radius, 1.0) << "J1 = " << J1;
    }
    Trajectory predicted;
    const Scenario at = space.apply(x);
    along.predict(at, *set.prototypes[0], predicted);
    const bool linearised_ok = e.judge(at, *set.prototypes[0], predicted).status == RunStatus::kOk;
    if (J1 > *c.lower.linearised + width) {
      EXPECT_TRUE(linearised_ok) << "J1 = " << J1;
    }
    if (J1 < *c.lower.linearised - width && J1 > *c.lower.linearised - 0.1) {
      EXPECT_FALSE(linearised_ok) << "J1 = " << J1;
    }
  }
}

// Issue 14's Done-when on inertia_sweep: predicted and simulated lower boundaries of plant.J1
// within 5 % of the nominal value, and the predicted boundaries (a box: every coordinate between
// its predicted lower and upper boundary) classifying at least 95 % of the sweep's outcomes (ok
// or not). The linearised boundaries (the loop linearised along the nominal run) meet both for
// CSMC and OSMC. The final-equilibrium ones meet them for CSMC only: OSMC fails in its
// transient, before its final equilibrium loses stability (the next test shows that prediction
// right where the reference is held). The README has the table.
TEST(Margins, InertiaSweepDoneWhen) {
  const Scenario s =
      load_scenario_file(std::string(SMCBENCH_SOURCE_DIR) + "/scenarios/inertia_sweep.yaml");
  const ParameterSpace space(s);
  MarginOptions o;
  o.threads = 2;
  const auto margins = compute_margins(space, {"csmc", "osmc"}, o);
  const ParameterSampler sampler(s);
  const auto inside = [](const ControllerMargins& cm, const std::vector<double>& x,
                         std::optional<double> MarginBoundary::*which) {
    for (std::size_t k = 0; k < cm.coordinates.size(); ++k) {
      const CoordinateMargin& c = cm.coordinates[k];
      if ((c.lower.*which) && x[k] <= *(c.lower.*which)) return false;
      if ((c.upper.*which) && x[k] >= *(c.upper.*which)) return false;
    }
    return true;
  };
  for (const ControllerMargins& cm : margins) {
    const CoordinateMargin& j1 = cm.coordinates.at(0);
    ASSERT_EQ(j1.column, "plant.J1");
    ASSERT_TRUE(j1.lower.simulated && j1.lower.predicted && j1.lower.linearised) << cm.controller;
    const PointEvaluator e(space, cm.controller);
    int predicted = 0, linearised = 0;
    for (std::int64_t run = 0; run < sampler.runs(); ++run) {
      const std::vector<double> x = sampler.sample(run);
      const bool ok = e.evaluate(x).status == RunStatus::kOk;
      predicted += ok == inside(cm, x, &MarginBoundary::predicted);
      linearised += ok == inside(cm, x, &MarginBoundary::linearised);
    }
    const auto runs = static_cast<double>(sampler.runs());
    RecordProperty(cm.controller + "_classified_predicted", std::to_string(predicted / runs));
    RecordProperty(cm.controller + "_classified_linearised", std::to_string(linearised / runs));
    std::printf(
        "%s: plant.J1 lower simulated %.4f predicted %.4f linearised %.4f; classified %d/%lld "
        "(predicted), %d/%lld (linearised)\n",
        cm.controller.c_str(), *j1.lower.simulated, *j1.lower.predicted, *j1.lower.linearised,
        predicted, static_cast<long long>(sampler.runs()), linearised,
        static_cast<long long>(sampler.runs()));
    EXPECT_LE(std::fabs(*j1.lower.simulated - *j1.lower.linearised), 0.05 * j1.nominal)
        << cm.controller;
    EXPECT_GE(linearised / runs, 0.95) << cm.controller;
    if (cm.controller == "csmc") {
      EXPECT_LE(std::fabs(*j1.lower.simulated - *j1.lower.predicted), 0.05 * j1.nominal);
      EXPECT_GE(predicted / runs, 0.95);
    }
  }
}

// What "predicted" predicts: the stability of the final equilibrium. With the reference held at
// its final value [1.25, 1.25] from a start 0.01 rad off it (so that there is no transient to
// survive), the nonlinear loop's boundary in plant.J1 (a perturbation that has not decayed
// below 0.01 rad after 20 s) agrees with the predicted one within 5 % of the nominal value for
// both controllers.
TEST(Margins, PredictedBoundaryIsTheHeldLoopsBoundary) {
  const std::string path = std::string(SMCBENCH_SOURCE_DIR) + "/scenarios/inertia_sweep.yaml";
  const Scenario s = load_scenario_file(path);
  const Scenario held = load_scenario_file(
      path, {parse_override("reference={type: step, offset: [1.25, 1.25], amplitude: [0, 0], "
                            "time: 1000}"),
             parse_override("initial.q=[1.26, 1.24]"), parse_override("simulation.horizon=30"),
             parse_override("simulation.steady_state_from=20"),
             parse_override("requirements=[{metric: ss_max_err_q1, max: 0.01}, "
                            "{metric: ss_max_err_q2, max: 0.01}]")});
  const ParameterSpace space(s), held_space(held);
  MarginOptions o;
  o.parameters = {"plant.J1"};
  o.threads = 2;
  const auto margins = compute_margins(space, {"csmc", "osmc"}, o);
  for (const ControllerMargins& cm : margins) {
    const PointEvaluator e(held_space, cm.controller);
    const auto bad = [&](double J1) {
      std::vector<double> x = held_space.nominal();
      x[0] = J1;
      return e.evaluate(x).status != RunStatus::kOk;
    };
    const auto boundary = find_boundary(bad, 5.0, 0.5, 48, 1e-3);
    ASSERT_TRUE(boundary && cm.coordinates[0].lower.predicted) << cm.controller;
    std::printf("%s: held-reference boundary %.4f, predicted %.4f\n", cm.controller.c_str(),
                *boundary, *cm.coordinates[0].lower.predicted);
    EXPECT_LE(std::fabs(*boundary - *cm.coordinates[0].lower.predicted), 0.05 * 5.0)
        << cm.controller;
  }
}

TEST(Margins, ResultDoesNotDependOnThreadsAndRefusesBadOptions) {
  const Scenario s = load_scenario_text(kDecoupled, "decoupled");
  const ParameterSpace space(s);
  MarginOptions o;
  o.tol = 1e-3;
  o.threads = 1;
  const auto a = margins_json(s, o, compute_margins(space, {"csmc"}, o));
  o.threads = 2;
  const auto b = margins_json(s, o, compute_margins(space, {"csmc"}, o));
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_EQ(a["format"], "smcbench-margins-1");
  EXPECT_TRUE(a["controllers"]["csmc"]["plant.J1"]["lower"].contains("simulated"));
  o.parameters = {"plant.J3"};
  EXPECT_THROW(compute_margins(space, {"csmc"}, o), InputError);
  o.parameters = {};
  o.tol = 0.0;
  EXPECT_THROW(compute_margins(space, {"csmc"}, o), InputError);
}

TEST(Margins, FindBoundaryBracketsAStep) {
  int evaluations = 0;
  const auto bad = [](double v) { return v < 0.3; };
  const auto b = find_boundary(bad, 1.0, 0.0, 10, 1e-6, &evaluations);
  ASSERT_TRUE(b);
  EXPECT_NEAR(*b, 0.3, 1e-6);
  EXPECT_LE(evaluations, 8 + 20);
  EXPECT_FALSE(find_boundary(bad, 1.0, 2.0, 10, 1e-6));
}

}  // namespace
}  // namespace smcbench
