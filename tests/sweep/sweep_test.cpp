// The sweep: samplers, statistics with known answers, determinism across thread counts, and
// diverged runs recorded as results.
#include <algorithm>
#include <cmath>
#include <ios>
#include <set>

#include <gtest/gtest.h>

#include "smcbench/scenario/scenario_loader.hpp"
#include "smcbench/sweep/parameter_sampler.hpp"
#include "smcbench/sweep/sobol_sequence.hpp"
#include "smcbench/sweep/statistics.hpp"
#include "smcbench/sweep/sweep_runner.hpp"

namespace smcbench {
namespace {

Scenario scenario(const std::string& sweep_yaml) {
  return load_scenario_text(
      "disturbances:\n  - {type: white_noise, std: [0.5, 0.5]}\n" + sweep_yaml, "t.yaml");
}

TEST(ParameterSampler, LatinHypercubeHasOnePointPerStratumPerDimension) {
  const Scenario s = scenario(R"(
sweep:
  runs: 50
  sampler: lhs
  parameters:
    plant.m2: {dist: uniform, low: 1.0, high: 2.0}
    plant.viscous: {dist: uniform, low: 0.0, high: 1.0}
)");
  const ParameterSampler sampler(s);
  ASSERT_EQ(sampler.columns(), (std::vector<std::string>{"plant.m2", "plant.viscous.0", "plant.viscous.1"}));
  for (int dim = 0; dim < 3; ++dim) {
    std::set<int> strata;
    for (int i = 0; i < 50; ++i) {
      const double v = sampler.sample(i)[static_cast<std::size_t>(dim)];
      const double u = dim == 0 ? v - 1.0 : v;
      strata.insert(static_cast<int>(std::floor(u * 50)));
    }
    EXPECT_EQ(strata.size(), 50u) << "dimension " << dim;
  }
}

TEST(ParameterSampler, GridCoversEveryCombination) {
  const Scenario s = scenario(R"(
sweep:
  sampler: grid
  parameters:
    plant.m2: {dist: grid, values: [1.0, 1.5, 2.0]}
    plant.viscous: {dist: grid, values: [[0, 0], [0.5, 0.5]]}
)");
  const ParameterSampler sampler(s);
  ASSERT_EQ(sampler.runs(), 6);
  std::set<std::pair<double, double>> seen;
  for (int i = 0; i < 6; ++i) {
    const auto v = sampler.sample(i);
    seen.insert({v[0], v[1]});
    EXPECT_EQ(v[1], v[2]);
  }
  EXPECT_EQ(seen.size(), 6u);
}

TEST(ParameterSampler, DistributionsRespectTheirSupportAndMoments) {
  const Scenario s = scenario(R"(
sweep:
  runs: 4000
  parameters:
    plant.m1: {dist: normal, mean: 0.5, std: 0.2, min: 0.1, max: 0.9}
    plant.J1: {dist: uniform, rel: 0.3}
    plant.l2: {dist: lognormal, median: 0.8, sigma: 0.2}
)");
  const ParameterSampler sampler(s);
  std::vector<double> logs;
  for (int i = 0; i < 4000; ++i) {
    const auto v = sampler.sample(i);
    EXPECT_GE(v[0], 0.1);
    EXPECT_LE(v[0], 0.9);
    EXPECT_GE(v[1], 3.5);
    EXPECT_LE(v[1], 6.5);
    logs.push_back(std::log(v[2]));
  }
  std::sort(logs.begin(), logs.end());
  EXPECT_NEAR(std::exp(quantile_sorted(logs, 0.5)), 0.8, 0.02);
  EXPECT_EQ(sampler.apply(sampler.sample(7)).plant.m1, sampler.sample(7)[0]);
}

TEST(Statistics, ClopperPearsonAtTheEdgesAndAKnownCase) {
  const auto none = clopper_pearson(0, 10);
  EXPECT_EQ(none.first, 0.0);
  EXPECT_NEAR(none.second, 1.0 - std::pow(0.025, 0.1), 1e-9);  // (α/2)^{1/n}
  const auto all = clopper_pearson(10, 10);
  EXPECT_NEAR(all.first, std::pow(0.025, 0.1), 1e-9);
  EXPECT_EQ(all.second, 1.0);
  const auto half = clopper_pearson(5, 10);  // published: [0.187086, 0.812914]
  EXPECT_NEAR(half.first, 0.187086, 1e-6);
  EXPECT_NEAR(half.second, 0.812914, 1e-6);
}

TEST(Statistics, BootstrapIntervalCoversTheKnownMean) {
  std::vector<double> v;
  for (int i = 0; i < 400; ++i) v.push_back(3.0 + std::sin(1.7 * i));  // mean ≈ 3
  const auto ci = bootstrap_intervals(v, 1, 2);
  double mean = 0;
  for (double x : v) mean += x / v.size();
  EXPECT_LT(ci[0], mean);
  EXPECT_GT(ci[1], mean);
  EXPECT_LT(ci[1] - ci[0], 0.3);
  EXPECT_EQ(bootstrap_intervals(v, 1, 2), ci);  // seeded: reproducible
}

TEST(Sweep, ResultsAreIdenticalForAnyThreadCount) {
  const Scenario s = scenario(R"(
sweep:
  runs: 12
  parameters:
    plant.m2: {dist: uniform, rel: 0.3}
    plant.J2: {dist: uniform, low: 2.0, high: 6.0}
)");
  SweepOptions one, two;
  two.threads = 2;
  const SweepResult a = run_sweep(s, one), b = run_sweep(s, two);
  EXPECT_EQ(sweep_runs_csv(a), sweep_runs_csv(b));
  EXPECT_EQ(summarise_sweep(a, 1).dump(), summarise_sweep(b, 1).dump());
  // Common random numbers: controllers differ, but every controller saw run i's plant.
  EXPECT_NE(a.runs[3].outcomes[0].metrics[0], a.runs[3].outcomes[1].metrics[0]);
}

TEST(Sweep, DivergingRunsAreRecordedAndTheSummaryStaysValid) {
  const Scenario s = scenario(R"(
sweep:
  runs: 20
  parameters:
    plant.J1: {dist: uniform, low: 0.05, high: 5.0}
)");
  const SweepResult r = run_sweep(s, SweepOptions{});
  int diverged = 0;
  for (const auto& run : r.runs) diverged += run.outcomes[0].status == RunStatus::kDiverged;
  EXPECT_GT(diverged, 0);
  const auto summary = summarise_sweep(r, 1);
  EXPECT_EQ(summary["controllers"]["csmc"]["diverged"].get<int>(), diverged);
  const auto& rmse = summary["controllers"]["csmc"]["metrics"]["rmse_q1"];
  EXPECT_EQ(rmse["n"].get<int>(), 20 - diverged);
  EXPECT_TRUE(std::isfinite(rmse["p50"].get<double>()));
  EXPECT_NE(sweep_runs_csv(r).find(",diverged,"), std::string::npos);
}

TEST(Sweep, AControllerThatCannotBeDesignedAtASampleIsARecordedFailure) {
  // Q = 0 has no stabilising DARE solution: OSMC fails at that grid point, CSMC still runs,
  // and the other point is designed normally.
  const Scenario s = scenario(R"(
sweep:
  sampler: grid
  parameters:
    controllers.1.Q: {dist: grid, values: [[0, 0, 0, 0], [60, 60, 60, 60]]}
)");
  const SweepResult r = run_sweep(s, SweepOptions{});
  ASSERT_EQ(r.runs.size(), 2u);
  EXPECT_EQ(r.runs[0].outcomes[1].status, RunStatus::kFailed);
  EXPECT_TRUE(std::isnan(r.runs[0].outcomes[1].metrics[0]));
  EXPECT_EQ(r.runs[0].outcomes[0].status, RunStatus::kOk);
  EXPECT_EQ(r.runs[1].outcomes[1].status, RunStatus::kOk);
  const auto summary = summarise_sweep(r, 1);
  const auto& osmc = summary["controllers"]["osmc"];
  EXPECT_EQ(osmc["failed"].get<int>(), 1);
  EXPECT_EQ(osmc["diverged"].get<int>(), 0);
  EXPECT_DOUBLE_EQ(osmc["failure_rate"].get<double>(), 0.5);
  EXPECT_EQ(osmc["metrics"]["rmse_q1"]["n"].get<int>(), 1);
  EXPECT_EQ(osmc["diverged_runs"][0]["status"].get<std::string>(), "failed");
  EXPECT_NE(sweep_runs_csv(r).find("0,osmc,failed,"), std::string::npos);
}

TEST(Sweep, AThrowingCheckpointEndsTheSweepWithItsOwnError) {
  // The disk filling up mid-sweep: the checkpoint writer throws inside the parallel loop. The
  // error must come out of run_sweep (not std::terminate), as the writer's exception.
  const Scenario s = scenario("sweep: {runs: 40}\n");
  SweepOptions options;
  options.threads = 2;
  options.checkpoint_interval = 0.0;
  int calls = 0;
  options.checkpoint = [&](const SweepResult&) {
    if (++calls == 3) throw std::ios_base::failure("No space left on device");
  };
  EXPECT_THROW(run_sweep(s, options), std::ios_base::failure);
  EXPECT_EQ(calls, 3);
}

}  // namespace
}  // namespace smcbench

namespace smcbench {
namespace {

TEST(Sobol, FirstPointsMatchThePublishedSequence) {
  // Dimensions 1 and 2 of the Sobol sequence in Gray-code order (Joe–Kuo's sobol.cc, Bratley–Fox).
  const double d1[] = {0.0, 0.5, 0.75, 0.25, 0.375, 0.875, 0.625, 0.125};
  const double d2[] = {0.0, 0.5, 0.25, 0.75, 0.375, 0.875, 0.125, 0.625};
  for (std::uint32_t i = 0; i < 8; ++i) {
    EXPECT_EQ(sobol_point(i, 0), d1[i]) << i;
    EXPECT_EQ(sobol_point(i, 1), d2[i]) << i;
  }
  EXPECT_THROW(sobol_point(1, kSobolMaxDimensions), std::invalid_argument);
}

TEST(Sobol, EveryDimensionIsStratifiedOnDyadicBlocks) {
  // The first 2^m points, projected on any one coordinate, hit each interval [j/2^m, (j+1)/2^m)
  // exactly once (each one-dimensional projection is a (0, m, 1)-net).
  for (int dim = 0; dim < kSobolMaxDimensions; ++dim) {
    for (int m : {4, 8, 10}) {
      const std::uint32_t n = 1u << m;
      std::vector<int> hits(n, 0);
      for (std::uint32_t i = 0; i < n; ++i) ++hits[static_cast<std::size_t>(sobol_point(i, dim) * n)];
      EXPECT_EQ(*std::min_element(hits.begin(), hits.end()), 1) << "dim " << dim << " m " << m;
    }
  }
}

TEST(Sobol, TwoDimensionalProjectionsAreNetsForTheFirstPairs) {
  // Dimensions 1–2: the first 2^m points put one point in every elementary box of area 2^-m
  // (a (0, m, 2)-net), here checked for the 4×4 boxes of 16 points.
  std::set<std::pair<int, int>> boxes;
  for (std::uint32_t i = 0; i < 16; ++i) {
    boxes.insert({static_cast<int>(sobol_point(i, 0) * 4), static_cast<int>(sobol_point(i, 1) * 4)});
  }
  EXPECT_EQ(boxes.size(), 16u);
}

TEST(ParameterSampler, SobolSweepsAreUniformAndInsideTheUnitCube) {
  const Scenario s = load_scenario_text(R"(
sweep:
  runs: 255
  sampler: sobol
  parameters:
    plant.m2: {dist: uniform, low: 1.0, high: 2.0}
    plant.J1: {dist: normal, mean: 5.0, std: 0.5, min: 0.5}
)", "t.yaml");
  const ParameterSampler sampler(s);
  double mean = 0.0;
  for (int i = 0; i < 255; ++i) {
    const auto v = sampler.sample(i);
    EXPECT_GT(v[0], 1.0);
    EXPECT_LT(v[0], 2.0);
    EXPECT_TRUE(std::isfinite(v[1]));
    mean += v[0] / 255.0;
  }
  EXPECT_NEAR(mean, 1.5, 1e-2);
}

}  // namespace
}  // namespace smcbench

namespace smcbench {
namespace {

TEST(Statistics, WilcoxonSignedRankAgainstKnownCases) {
  // Symmetric around zero: no evidence, p = 1 after the continuity correction.
  EXPECT_NEAR(wilcoxon_signed_rank_p({-3, -2, -1, 1, 2, 3}), 1.0, 1e-12);
  // All 20 differences positive and distinct: W+ = 210, mean 105, var 717.5;
  // z = (105 − 0.5) / √717.5 = 3.9013, p = erfc(z / √2) = 9.57e-5.
  std::vector<double> up;
  for (int i = 1; i <= 20; ++i) up.push_back(i * 0.1);
  EXPECT_NEAR(wilcoxon_signed_rank_p(up), std::erfc((104.5 / std::sqrt(717.5)) / std::sqrt(2.0)), 1e-12);
  EXPECT_LT(wilcoxon_signed_rank_p(up), 1e-4);
  EXPECT_EQ(wilcoxon_signed_rank_p({0.0, 0.0}), 1.0);
}

}  // namespace
}  // namespace smcbench

namespace smcbench {
namespace {

TEST(Statistics, MannWhitneyAgainstKnownCases) {
  // Fully separated samples of 10 and 10: U = 0, mean 50, var 175; z = 49.5 / √175.
  std::vector<double> a, b;
  for (int i = 0; i < 10; ++i) {
    a.push_back(i);
    b.push_back(100 + i);
  }
  EXPECT_NEAR(mann_whitney_p(a, b), std::erfc((49.5 / std::sqrt(175.0)) / std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(mann_whitney_p(a, a), 1.0, 1e-12);
  EXPECT_EQ(mann_whitney_p({}, a), 1.0);
}

}  // namespace
}  // namespace smcbench
