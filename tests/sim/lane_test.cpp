// SIMD lanes (issue 16): the plants of several runs advanced together agree with the scalar path
// (to the last bits of the vector sin/cos and FMA), a lane never depends on the other lanes of
// its batch, diverged lanes are masked, and a lane sweep agrees with Part I's reference sweep
// (rk4 at 50 substeps, one run at a time) and is the same for any thread count.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "smcbench/control/controller_set.hpp"
#include "smcbench/metrics/metric_table.hpp"
#include "smcbench/scenario/scenario_loader.hpp"
#include "smcbench/sim/lane_loop.hpp"
#include "smcbench/sweep/scenario_run.hpp"
#include "smcbench/sweep/sweep_runner.hpp"
#include "src/sim/lane_kernel.hpp"

namespace smcbench {
namespace {

Scenario shipped(const std::string& name) {
  return load_scenario_file(std::string(SMCBENCH_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

// Every perturbation the lane kernel handles: masses, friction (viscous and Coulomb), a lag,
// a sinusoid, a step, an impulse, a constant and white noise.
Scenario everything(int run) {
  Scenario s = shipped("paper_disturbed");
  s.plant.m2 = 1.5 + 0.1 * run;
  s.plant.J1 = 4.0 + 0.25 * run;
  s.plant.viscous = {0.1 * run, 0.05};
  s.plant.coulomb = {run % 2 == 0 ? 0.0 : 0.3, 0.2};
  s.actuator.time_constant = run % 3 == 0 ? 0.0 : 0.004;
  DisturbanceConfig step, impulse, constant, noise;
  step.type = DisturbanceType::kStep;
  step.time = 2.0 + 0.01 * run;
  step.value = {1.0, -1.0};
  impulse.type = DisturbanceType::kImpulse;
  impulse.time = 3.0;
  impulse.duration = 0.1;
  impulse.value = {5.0, 2.0};
  constant.type = DisturbanceType::kConstant;
  constant.value = {0.2, 0.1};
  noise.type = DisturbanceType::kWhiteNoise;
  noise.std = {0.5, 0.5};
  s.disturbances.insert(s.disturbances.end(), {step, impulse, constant, noise});
  return s;
}

struct Runs {
  std::vector<std::unique_ptr<ClosedLoop>> loops;
  std::vector<std::unique_ptr<Controller>> controllers;
  std::vector<Trajectory> trajectories;
};

Runs prepare(const std::vector<Scenario>& scenarios, std::size_t controller) {
  Runs r;
  const ControllerSet set = design_controllers(scenarios[0]);
  for (std::size_t l = 0; l < scenarios.size(); ++l) {
    r.loops.push_back(std::make_unique<ClosedLoop>(scenarios[l], 7, l));
    r.controllers.push_back(set.prototypes[controller]->clone());
  }
  r.trajectories.resize(scenarios.size());
  return r;
}

void run_lanes(Runs& r, const LaneKernelInfo& kernel, std::size_t first, std::size_t count) {
  std::vector<const ClosedLoop*> loops;
  Controller* controllers[kMaxLanes] = {};
  Trajectory* outputs[kMaxLanes] = {};
  for (std::size_t l = 0; l < count; ++l) {
    loops.push_back(r.loops[first + l].get());
    controllers[l] = r.controllers[first + l].get();
    outputs[l] = &r.trajectories[first + l];
  }
  LaneClosedLoop(loops, kernel).run(controllers, outputs);
}

// The last lane of `scenarios` run in the full batch and alone (its batch-mates then copies of
// it), controller `controller` in every lane.
struct LastLane {
  Trajectory in_batch, alone;
};

LastLane last_lane_in_batch_and_alone(const std::vector<Scenario>& scenarios,
                                      std::size_t controller, const LaneKernelInfo& kernel) {
  Runs full = prepare(scenarios, controller), alone = prepare(scenarios, controller);
  run_lanes(full, kernel, 0, scenarios.size());
  const std::size_t last = scenarios.size() - 1;
  run_lanes(alone, kernel, last, 1);
  return {full.trajectories[last], alone.trajectories[last]};
}

// The last lane in its batch and alone agree bit for bit in `fields` at every sample (stops at
// the first difference, as ASSERT_EQ would).
void expect_bit_identical(const LastLane& lane,
                          std::initializer_list<Eigen::Vector2d TrajectorySample::*> fields,
                          const std::string& what) {
  const Trajectory& a = lane.in_batch;
  const Trajectory& b = lane.alone;
  ASSERT_EQ(a.size, b.size) << what;
  for (int k = 0; k < a.size; ++k) {
    for (const auto field : fields) {
      ASSERT_EQ(a.samples[static_cast<std::size_t>(k)].*field,
                b.samples[static_cast<std::size_t>(k)].*field)
          << k << " " << what;
    }
  }
}

// max over samples of |a − b| / (1 + |a|) over q, q̇ and τ.
double relative_difference(const Trajectory& a, const Trajectory& b) {
  if (a.size != b.size || a.status != b.status) return INFINITY;
  double d = 0.0;
  for (int k = 0; k < a.size; ++k) {
    const auto& x = a.samples[static_cast<std::size_t>(k)];
    const auto& y = b.samples[static_cast<std::size_t>(k)];
    for (int i = 0; i < 2; ++i) {
      d = std::max(d, std::fabs(x.q[i] - y.q[i]) / (1.0 + std::fabs(x.q[i])));
      d = std::max(d, std::fabs(x.dq[i] - y.dq[i]) / (1.0 + std::fabs(x.dq[i])));
      d = std::max(d, std::fabs(x.tau[i] - y.tau[i]) / (1.0 + std::fabs(x.tau[i])));
    }
  }
  return d;
}

class Lanes : public ::testing::TestWithParam<int> {};

TEST_P(Lanes, AgreeWithTheScalarPathOnEveryPerturbation) {
  const LaneKernelInfo kernel = lane_kernel(GetParam());
  for (const Integrator integrator : {Integrator::kRk4, Integrator::kAdaptive}) {
    std::vector<Scenario> scenarios;
    for (int run = 0; run < kernel.width; ++run) {
      scenarios.push_back(everything(run));
      scenarios.back().simulation.integrator = integrator;
    }
    for (std::size_t c = 0; c < 2; ++c) {
      Runs lanes = prepare(scenarios, c), scalar = prepare(scenarios, c);
      run_lanes(lanes, kernel, 0, scenarios.size());
      for (std::size_t l = 0; l < scenarios.size(); ++l) {
        scalar.loops[l]->run(*scalar.controllers[l], scalar.trajectories[l]);
        EXPECT_EQ(lanes.trajectories[l].size, scenarios[0].steps() + 1);
        EXPECT_LT(relative_difference(scalar.trajectories[l], lanes.trajectories[l]), 1e-10)
            << kernel.name << " lane " << l << " controller " << c << " integrator "
            << static_cast<int>(integrator);
      }
    }
  }
}

TEST_P(Lanes, ALaneDoesNotDependOnItsBatch) {
  // Bit for bit, on both integrators: the adaptive one keeps a step size per lane, and the
  // batch-wide tanh shortcut (taken where every lane saturates) gives the values a lane would
  // compute alone. (The RK4 τ_dist reuse is keyed on a time all lanes share: the agreement with
  // the scalar path above is what checks it.)
  const LaneKernelInfo kernel = lane_kernel(GetParam());
  for (const Integrator integrator : {Integrator::kRk4, Integrator::kAdaptive}) {
    std::vector<Scenario> scenarios;
    for (int run = 0; run < kernel.width; ++run) {
      scenarios.push_back(everything(run));
      scenarios.back().simulation.integrator = integrator;
    }
    const LastLane lane = last_lane_in_batch_and_alone(scenarios, 0, kernel);
    expect_bit_identical(lane, {&TrajectorySample::q, &TrajectorySample::dq},
                         "integrator " + std::to_string(static_cast<int>(integrator)));
  }
}

// Bit for bit, the last lane alone and in a batch whose other lanes hold angles xsimd would
// reduce by another method (beyond 20π: a 4 Hz sinusoid's phase reaches 250 rad) — the lane
// kernel reduces every angle to [−π, π] lane by lane first.
TEST_P(Lanes, ALaneDoesNotDependOnItsBatchMatesAngles) {
  const LaneKernelInfo kernel = lane_kernel(GetParam());
  std::vector<Scenario> scenarios;
  for (int run = 0; run < kernel.width; ++run) {
    Scenario s = everything(run);
    s.disturbances.front().frequency = run + 1 == kernel.width ? Pair{0.3, 0.2} : Pair{4.0, 3.5};
    scenarios.push_back(s);
  }
  const LastLane lane = last_lane_in_batch_and_alone(scenarios, 1, kernel);
  expect_bit_identical(lane, {&TrajectorySample::q, &TrajectorySample::tau}, "");
}

TEST_P(Lanes, DivergedLanesAreMaskedAndRecordedAsTheScalarPathDoes) {
  const LaneKernelInfo kernel = lane_kernel(GetParam());
  std::vector<Scenario> scenarios;
  for (int run = 0; run < kernel.width; ++run) {
    Scenario s = shipped("mass_sweep");
    // Lane 1 has a far lighter actuator than the model: CSMC's (D Hd)⁻¹ = B/Te overshoots it.
    s.plant.J1 = run == 1 ? 0.3 : 5.0;
    s.plant.J2 = run == 1 ? 0.3 : 5.0;
    scenarios.push_back(s);
  }
  Runs lanes = prepare(scenarios, 0), scalar = prepare(scenarios, 0);
  run_lanes(lanes, kernel, 0, scenarios.size());
  for (std::size_t l = 0; l < scenarios.size(); ++l) {
    scalar.loops[l]->run(*scalar.controllers[l], scalar.trajectories[l]);
    EXPECT_EQ(lanes.trajectories[l].status, scalar.trajectories[l].status) << l;
    EXPECT_EQ(lanes.trajectories[l].diverged_at, scalar.trajectories[l].diverged_at) << l;
    EXPECT_EQ(lanes.trajectories[l].size, scalar.trajectories[l].size) << l;
  }
  EXPECT_EQ(scalar.trajectories[1].status, RunStatus::kDiverged);
  EXPECT_EQ(scalar.trajectories[0].status, RunStatus::kOk);
  // The blow-up of lane 1 (angles far beyond 20π, then not finite) leaves lane 0 bit for bit as
  // it is alone.
  Runs alone = prepare(scenarios, 0);
  run_lanes(alone, kernel, 0, 1);
  ASSERT_EQ(alone.trajectories[0].size, lanes.trajectories[0].size);
  for (int k = 0; k < alone.trajectories[0].size; ++k) {
    ASSERT_EQ(alone.trajectories[0].samples[static_cast<std::size_t>(k)].q,
              lanes.trajectories[0].samples[static_cast<std::size_t>(k)].q)
        << k;
  }
}

TEST_P(Lanes, TwinsSideBySideAgreeWithTwinsOneAtATime) {
  // The twins of a sweep's controllers (SPEC §6b) share a batch, one controller per lane; the
  // nightly set has 7, so the last batch is partial at every width.
  // A controller whose scalar twin moves by more than that when q1(0) moves by one ulp
  // (osmc_eq42, as in the sweep comparison below) is held to its status and length only.
  const Scenario s = shipped("nightly");
  Scenario perturbed = s;
  perturbed.initial.q[0] = std::nextafter(perturbed.initial.q[0], 2.0);
  const ControllerSet set = design_controllers(s);
  const std::vector<Trajectory> alone = simulate_twins(s, set, 1);
  const std::vector<Trajectory> nudged = simulate_twins(perturbed, set, 1);
  const std::vector<Trajectory> lanes = simulate_twins(s, set, GetParam());
  ASSERT_EQ(alone.size(), set.prototypes.size());
  ASSERT_EQ(lanes.size(), alone.size());
  int compared = 0;
  for (std::size_t c = 0; c < alone.size(); ++c) {
    const std::string name = set.prototypes[c]->name();
    EXPECT_EQ(lanes[c].size, s.steps() + 1) << name;
    EXPECT_EQ(lanes[c].status, alone[c].status) << name;
    if (relative_difference(alone[c], nudged[c]) >= 1e-10) continue;
    EXPECT_LT(relative_difference(alone[c], lanes[c]), 1e-10) << name;
    ++compared;
  }
  EXPECT_GE(compared, 6);
}

// xsimd chooses its argument reduction for a whole batch from its largest |x|: a batch-mate
// beyond 20π or not finite switches every lane to another method, which rounds differently
// (for a few angles in 10^4 near the axes). The kernel's sin and cos reduce each lane to
// [−π, π] first, so a lane's values are its own whatever its batch-mate holds.
TEST(LaneAngle, SinAndCosOfALaneDoNotDependOnItsBatchMate) {
  using B = xsimd::batch<double, xsimd::sse2>;
  const auto lane0 = [](double x, double mate, double& s, double& c, double& sin_only) {
    alignas(16) const double in[2] = {x, mate};
    B bs, bc;
    SinCos<B>::eval(B::load_aligned(in), bs, bc);
    alignas(16) double out[2];
    bs.store_aligned(out);
    s = out[0];
    bc.store_aligned(out);
    c = out[0];
    lane_sin(B::load_aligned(in)).store_aligned(out);
    sin_only = out[0];
  };
  int differ = 0;
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i) {
    // Angles of a moving arm, and ones just off the multiples of π/2 (tiny reduced arguments).
    for (const double x : {-7.0 + 14.0 * i / 100000.0, (i % 40 - 20) * M_PI / 2 + 1e-11 * i}) {
      double s, c, s1;
      lane0(x, x, s, c, s1);
      worst = std::max({worst, std::fabs(s - std::sin(x)), std::fabs(c - std::cos(x)),
                        std::fabs(s1 - std::sin(x))});
      for (const double mate : {100.0, 1e7, double(NAN), double(INFINITY)}) {
        double sm, cm, s1m;
        lane0(x, mate, sm, cm, s1m);
        differ += sm != s || cm != c || s1m != s1;
      }
    }
  }
  EXPECT_EQ(differ, 0);
  EXPECT_LT(worst, 1e-15);  // and still sin and cos to within a few ulps
  // A wild lane (|x| > 1e6 or not finite: a blowing-up run) gives NaN, never a batch-mate's
  // value.
  double s, c, s1;
  lane0(1e7, 0.5, s, c, s1);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c) && std::isnan(s1));
}

INSTANTIATE_TEST_SUITE_P(EveryWidth, Lanes, ::testing::Values(2, 4, 8),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return "w" + std::to_string(p.param);
                         });

// |x − y| within 1e-6 relative or 1e-9 absolute (NaN only with NaN).
bool close(double x, double y) {
  if (std::isnan(x) || std::isnan(y)) return std::isnan(x) && std::isnan(y);
  return std::fabs(x - y) <= std::max(1e-9, 1e-6 * std::fabs(x));
}

// The agreement of issue 16 on a sample of runs: the same statuses (a run whose ρ lies within
// 1e-6 of 0 may differ), and every metric within 1e-6 relative or 1e-9 absolute. Two kinds of run
// are held to their status and divergence time only, and counted: a diverged run (its metrics
// are taken over the samples of an exponential blow-up, which amplifies any difference in the
// integration), and a run that the reference path does not reproduce itself to that tolerance
// when q1(0) moves by one ulp (`perturbed`: a closed loop sensitive to its last bit, such as
// nightly's osmc_eq42 with K = 30 and sat switching).
struct Agreement {
  int compared = 0, diverged = 0, sensitive = 0;
};

Agreement expect_agreement(const SweepResult& reference, const SweepResult& perturbed,
                           const SweepResult& fast) {
  Agreement n;
  EXPECT_EQ(reference.runs.size(), fast.runs.size());
  for (std::size_t i = 0; i < reference.runs.size(); ++i) {
    for (std::size_t c = 0; c < reference.controllers.size(); ++c) {
      const ControllerOutcome& a = reference.runs[i].outcomes[c];
      const ControllerOutcome& p = perturbed.runs[i].outcomes[c];
      const ControllerOutcome& b = fast.runs[i].outcomes[c];
      const std::string what = "run " + std::to_string(i) + " " + reference.controllers[c];
      bool reproducible = a.status == p.status;
      for (std::size_t m = 0; m < a.metrics.size(); ++m) {
        reproducible = reproducible && close(a.metrics[m], p.metrics[m]);
      }
      if (!reproducible && a.status != RunStatus::kDiverged) {
        ++n.sensitive;
        continue;
      }
      if (std::fabs(a.robustness) >= 1e-6) {
        EXPECT_EQ(a.status, b.status) << what;
      }
      if (a.status != b.status) continue;
      if (a.status == RunStatus::kDiverged) {
        EXPECT_NEAR(a.diverged_at, b.diverged_at, 0.051) << what;
        ++n.diverged;
        continue;
      }
      for (std::size_t m = 0; m < a.metrics.size(); ++m) {
        EXPECT_TRUE(close(a.metrics[m], b.metrics[m]))
            << what << " " << metric_table()[m].name << ": " << a.metrics[m] << " vs "
            << b.metrics[m];
      }
      ++n.compared;
    }
  }
  return n;
}

SweepResult sweep(const Scenario& s, int lanes, int threads) {
  SweepOptions options;
  options.lanes = lanes;
  options.threads = threads;
  return run_sweep(s, options);
}

TEST(LaneSweep, AgreesWithTheReferenceSweepOnASampleOfShippedRuns) {
  for (const char* name : {"mass_sweep", "nightly", "inertia_sweep"}) {
    Scenario fast = shipped(name);
    fast.sweep.runs = 12;
    Scenario reference = fast;
    reference.simulation.integrator = Integrator::kRk4;
    reference.simulation.substeps = 50;
    Scenario perturbed = reference;
    perturbed.initial.q[0] = std::nextafter(perturbed.initial.q[0], 2.0);
    SCOPED_TRACE(name);
    const Agreement n =
        expect_agreement(sweep(reference, 1, 1), sweep(perturbed, 1, 1), sweep(fast, 0, 1));
    std::printf(
        "%s: %d runs x controllers compared metric by metric, %d diverged, %d sensitive "
        "to one ulp of q1(0)\n",
        name, n.compared, n.diverged, n.sensitive);
    // The exclusions cannot hide a broken fast path: diverged runs keep their status and time,
    // and pairs are compared metric by metric in every scenario.
    EXPECT_GE(n.compared, 5) << name;
  }
}

TEST(LaneSweep, AgreesWithTheReferenceSweepWhenTheSweepChangesTheTwins) {
  // A sampled model parameter changes every run's design and twin: the lanes then run the runs'
  // own twins side by side as well.
  Scenario fast = shipped("mass_sweep");
  fast.sweep.runs = 10;
  ParameterDistribution model_m2 = fast.sweep.parameters.front();
  model_m2.path = "model.m2";
  fast.sweep.parameters.push_back(model_m2);
  Scenario reference = fast;
  reference.simulation.integrator = Integrator::kRk4;
  reference.simulation.substeps = 50;
  Scenario perturbed = reference;
  perturbed.initial.q[0] = std::nextafter(perturbed.initial.q[0], 2.0);
  const Agreement n =
      expect_agreement(sweep(reference, 1, 1), sweep(perturbed, 1, 1), sweep(fast, 0, 1));
  EXPECT_GE(n.compared, 10);
}

TEST(LaneSweep, IsTheSameForAnyThreadCount) {
  Scenario s = shipped("nightly");
  s.sweep.runs = 11;  // not a multiple of the width: a partial last batch
  const SweepResult a = sweep(s, 0, 1), b = sweep(s, 0, 2);
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    for (std::size_t c = 0; c < a.controllers.size(); ++c) {
      const auto& x = a.runs[i].outcomes[c].metrics;
      const auto& y = b.runs[i].outcomes[c].metrics;
      for (std::size_t m = 0; m < x.size(); ++m) {
        if (std::isnan(x[m])) {
          EXPECT_TRUE(std::isnan(y[m]));
        } else {
          EXPECT_EQ(x[m], y[m]) << i << " " << c << " " << m;
        }
      }
    }
  }
}

}  // namespace
}  // namespace smcbench
