// The run predicted by the loop linearised along the nominal run (analysis/linearised_run.hpp):
// the simulation at the nominal point, exact on a loop that is linear in its state, with an error
// second order in the deviation on the arm, each against the simulation (ClosedLoop::run); and
// it refuses a scenario on another time grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "smcbench/analysis/linearised_run.hpp"
#include "smcbench/control/controller_set.hpp"
#include "smcbench/scenario/scenario_loader.hpp"
#include "smcbench/scenario/scenario_schema.hpp"
#include "smcbench/sim/closed_loop.hpp"

namespace smcbench {
namespace {

Trajectory simulated(const Scenario& s, const Controller& prototype) {
  Trajectory t;
  const auto c = prototype.clone();
  ClosedLoop(s, s.sweep.seed, 0).run(*c, t);
  return t;
}

// max over the run of |q_a − q_b| (both joints), the runs of equal length.
double largest_difference(const Trajectory& a, const Trajectory& b) {
  EXPECT_EQ(a.size, b.size);
  double d = 0.0;
  for (int k = 0; k < std::min(a.size, b.size); ++k) {
    const auto kk = static_cast<std::size_t>(k);
    d = std::max(d, (a.samples[kk].q - b.samples[kk].q).cwiseAbs().maxCoeff());
  }
  return d;
}

Scenario with(const Scenario& base, const std::string& path, double value) {
  Scenario s = base;
  *find_numeric_field(s, path).values = value;
  return s;
}

// Torque limit 40 N·m and rate limit 800 N·m/s (both reached), a 5 ms lag.
Scenario limited_and_lagged(Scenario s) {
  s.actuator.torque_limit = {40.0, 40.0};
  s.actuator.rate_limit = {800.0, 800.0};
  s.actuator.time_constant = 0.005;
  return s;
}

Scenario inertia_sweep() {
  return load_scenario_file(std::string(SMCBENCH_SOURCE_DIR) + "/scenarios/inertia_sweep.yaml");
}

// At the nominal scenario the deviation stays zero: the prediction is the simulation for every
// controller of the scenario, bit for bit without an actuator lag (ClosedLoop::period reproduces
// run()); and with the torque and rate limits active and a 5 ms lag (the limiter's flag held
// from the right step, step 0 run as run()'s first) within 1e-11, the lag's start times
// differing in the last bit (linearised_run.hpp).
TEST(LinearisedRun, IsTheSimulationAtTheNominalScenario) {
  const Scenario plain = inertia_sweep();
  const Scenario limited = limited_and_lagged(plain);
  for (const Scenario* s : {&plain, &limited}) {
    const double tol = s == &plain ? 0.0 : 1e-11;
    const ControllerSet set = design_controllers(*s);
    for (std::size_t c = 0; c < set.prototypes.size(); ++c) {
      const LinearisedRun along(*s, *set.prototypes[c]);
      ASSERT_TRUE(along.defined());
      Trajectory predicted;
      along.predict(*s, *set.prototypes[c], predicted);
      const Trajectory sim = simulated(*s, *set.prototypes[c]);
      ASSERT_EQ(predicted.size, sim.size);
      EXPECT_EQ(predicted.status, RunStatus::kOk);
      int at_limit = 0;
      for (int k = 0; k < sim.size; ++k) {
        const auto& p = predicted.samples[static_cast<std::size_t>(k)];
        const auto& q = sim.samples[static_cast<std::size_t>(k)];
        const std::string where = s->controllers[c].name + " k = " + std::to_string(k);
        ASSERT_LE((p.q - q.q).cwiseAbs().maxCoeff(), tol) << where;
        ASSERT_LE((p.dq - q.dq).cwiseAbs().maxCoeff(), tol) << where;
        ASSERT_LE((p.tau - q.tau).cwiseAbs().maxCoeff(), tol) << where;
        ASSERT_LE((p.u - q.u).cwiseAbs().maxCoeff(), tol) << where;
        ASSERT_LE((p.tau_act - q.tau_act).cwiseAbs().maxCoeff(), tol) << where;
        at_limit += q.tau.cwiseAbs().maxCoeff() == 40.0;
      }
      if (s == &limited) {
        EXPECT_GT(at_limit, 0) << s->controllers[c].name;
      }
    }
  }
}

// Two decoupled double integrators (point masses of 1e-6 kg, no gravity, no friction) under
// CSMC and OSMC: the loop is linear in its state up to the 1e-6 masses, so the first-order
// prediction of a change of plant.J1 or of the initial state is the simulation, however large
// the deviation.
TEST(LinearisedRun, IsTheSimulationOnALoopLinearInItsState) {
  const Scenario s = load_scenario_text(
      "name: decoupled\n"
      "model: {m1: 1.0e-6, m2: 1.0e-6, g: 0.0}\n"
      "controllers:\n"
      "  - {name: csmc, type: csmc}\n"
      "  - {name: osmc, type: osmc}\n",
      "decoupled");
  const ControllerSet set = design_controllers(s);
  for (std::size_t c = 0; c < set.prototypes.size(); ++c) {
    const LinearisedRun along(s, *set.prototypes[c]);
    // initial.dq reaches OSMC's constant D x(0) (D = [0, I]); initial.q only the loop.
    for (const Scenario& p :
         {with(s, "plant.J1", 4.6), with(s, "plant.J1", 9.0),
          with(with(s, "initial.q", 0.0), "plant.J2", 6.0), with(s, "initial.dq", 0.3)}) {
      Trajectory predicted;
      along.predict(p, *set.prototypes[c], predicted);
      const Trajectory sim = simulated(p, *set.prototypes[c]);
      const double deviation = largest_difference(sim, along.nominal());
      EXPECT_GT(deviation, 1e-4) << s.controllers[c].name;  // the change moves the run
      EXPECT_LE(largest_difference(predicted, sim), 1e-6 * deviation) << s.controllers[c].name;
    }
  }
}

// On the arm the prediction's error is second order in the deviation: halving the change of
// plant.J1 divides it by about four (while the deviation itself halves).
TEST(LinearisedRun, ErrorIsSecondOrderInTheDeviationOnTheArm) {
  const Scenario s = inertia_sweep();
  const ControllerSet set = design_controllers(s);
  for (std::size_t c = 0; c < set.prototypes.size(); ++c) {
    const LinearisedRun along(s, *set.prototypes[c]);
    double error[2], deviation[2];
    for (int i = 0; i < 2; ++i) {
      const Scenario p = with(s, "plant.J1", 5.0 - 0.08 / (1 << i));
      Trajectory predicted;
      along.predict(p, *set.prototypes[c], predicted);
      const Trajectory sim = simulated(p, *set.prototypes[c]);
      error[i] = largest_difference(predicted, sim);
      deviation[i] = largest_difference(sim, along.nominal());
    }
    const std::string name = s.controllers[c].name;
    std::printf("%s: deviation %.3g, %.3g; error %.3g, %.3g\n", name.c_str(), deviation[0],
                deviation[1], error[0], error[1]);
    EXPECT_NEAR(deviation[0] / deviation[1], 2.0, 0.3) << name;
    EXPECT_NEAR(error[0] / error[1], 4.0, 0.8) << name;  // first order: 2, third: 8
    EXPECT_LT(error[0], 0.02 * deviation[0]) << name;    // measured: 0.7 % and 0.08 %
  }
}

// The expansion is step by step: a change of the horizon (or of the sample time) is refused.
TEST(LinearisedRun, RefusesAnotherTimeGrid) {
  const Scenario s = inertia_sweep();
  const ControllerSet set = design_controllers(s);
  const LinearisedRun along(s, *set.prototypes[0]);
  for (const Scenario& p :
       {with(s, "simulation.horizon", 9.8), with(s, "simulation.horizon", 10.2)}) {
    EXPECT_FALSE(along.shares_time_grid(p));
    const ControllerSet other = design_controllers(p);
    Trajectory t;
    EXPECT_THROW(along.predict(p, *other.prototypes[0], t), std::logic_error);
  }
  EXPECT_TRUE(along.shares_time_grid(with(s, "plant.J1", 4.0)));
}

}  // namespace
}  // namespace smcbench
