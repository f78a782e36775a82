#include "smcbench/metrics/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace smcbench {
namespace {

constexpr double kNull = std::numeric_limits<double>::quiet_NaN();

// Offset in doubles of a field inside a TrajectorySample (its members are all doubles).
std::size_t doubles_between(const TrajectorySample& s, const double* field) {
  return static_cast<std::size_t>(field - reinterpret_cast<const double*>(&s));
}

}  // namespace

const std::array<std::string, kMetricCount>& metric_names() {
  static const std::array<std::string, kMetricCount> names = [] {
    std::array<std::string, kMetricCount> n;
    std::size_t i = 0;
    for (const char* base : {"rmse", "iae", "ise", "itae", "max_err", "final_err", "ss_max_err",
                             "settling_time"}) {
      for (const char* joint : {"_q1", "_q2"}) n[i++] = std::string(base) + joint;
    }
    for (const char* base : {"tv", "ss_tv", "hf_ratio", "sign_changes", "rms", "max_abs"}) {
      for (const char* joint : {"_tau1", "_tau2"}) n[i++] = std::string(base) + joint;
    }
    return n;
  }();
  return names;
}

std::size_t metric_index(const std::string& name) {
  const auto& names = metric_names();
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

double total_variation(const Series& v) {
  double sum = 0.0;
  for (std::size_t k = 1; k < v.size; ++k) sum += std::fabs(v[k] - v[k - 1]);
  return sum;
}

double high_frequency_ratio(const Series& v, double dt, double cutoff) {
  const std::size_t n = v.size;
  if (n < 2) return kNull;
  double mean = 0.0;
  for (std::size_t k = 0; k < n; ++k) mean += v[k];
  mean /= static_cast<double>(n);
  double total = 0.0;
  double high = 0.0;
  // One-sided periodogram: bins j = 1 … ⌊n/2⌋ at f_j = j / (n dt); the Nyquist bin of an even n
  // counts once, the others twice. Goertzel gives |X_j|² in O(n) per bin.
  for (std::size_t j = 1; j <= n / 2; ++j) {
    const double w = 2.0 * M_PI * static_cast<double>(j) / static_cast<double>(n);
    const double coeff = 2.0 * std::cos(w);
    double s1 = 0.0, s2 = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double s = (v[k] - mean) + coeff * s1 - s2;
      s2 = s1;
      s1 = s;
    }
    const double power = std::max(0.0, s1 * s1 + s2 * s2 - coeff * s1 * s2);
    const double weight = (2 * j == n) ? 1.0 : 2.0;
    total += weight * power;
    const double frequency = static_cast<double>(j) / (static_cast<double>(n) * dt);
    if (frequency > cutoff) high += weight * power;
  }
  // A constant signal (up to rounding) has no chattering.
  double scale = 0.0;
  for (std::size_t k = 0; k < n; ++k) scale = std::max(scale, std::fabs(v[k]));
  if (total <= 1e-24 * std::max(1.0, scale * scale) * static_cast<double>(n * n)) return 0.0;
  return high / total;
}

int increment_sign_changes(const Series& v) {
  int changes = 0;
  int last_sign = 0;
  for (std::size_t k = 1; k < v.size; ++k) {
    const double d = v[k] - v[k - 1];
    const int sign = d > 0.0 ? 1 : (d < 0.0 ? -1 : 0);
    if (sign == 0) continue;
    if (last_sign != 0 && sign != last_sign) ++changes;
    last_sign = sign;
  }
  return changes;
}

double settling_time(const Series& v, double dt, double tol) {
  if (v.size == 0 || !(std::fabs(v[v.size - 1]) <= tol)) return kNull;
  std::size_t k = v.size - 1;
  while (k > 0 && std::fabs(v[k - 1]) <= tol) --k;
  return static_cast<double>(k) * dt;
}

MetricValues compute_metrics(const Trajectory& trajectory, const SimulationConfig& simulation) {
  MetricValues m;
  m.fill(kNull);
  const std::size_t n = static_cast<std::size_t>(trajectory.size);
  if (n == 0) return m;
  const double Te = simulation.sample_time;
  const TrajectorySample& first = trajectory.samples.front();
  const double* base = reinterpret_cast<const double*>(&first);
  const std::size_t stride = sizeof(TrajectorySample) / sizeof(double);
  // The steady-state window: the first sample with t_k ≥ steady_state_from.
  std::size_t ss = 0;
  while (ss < n && trajectory.samples[ss].t < simulation.steady_state_from - 1e-9 * Te) ++ss;
  const std::size_t ss_count = n - ss;
  // Time covered: T for a complete run, the recorded span for a diverged one.
  const double covered = trajectory.status == RunStatus::kOk
                             ? simulation.horizon
                             : trajectory.samples[n - 1].t;
  const double window = covered - simulation.steady_state_from;

  for (int joint = 0; joint < 2; ++joint) {
    const Series e{base + doubles_between(first, first.x.data() + joint), n, stride};
    double sum_sq = 0.0, iae = 0.0, itae = 0.0, max_abs = 0.0, ss_max = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double a = std::fabs(e[k]);
      sum_sq += e[k] * e[k];
      iae += Te * a;
      itae += Te * trajectory.samples[k].t * a;
      max_abs = std::max(max_abs, a);
      if (k >= ss) ss_max = std::max(ss_max, a);
    }
    const std::size_t j = static_cast<std::size_t>(joint);
    m[0 + j] = std::sqrt(sum_sq / static_cast<double>(n));
    m[2 + j] = iae;
    m[4 + j] = Te * sum_sq;
    m[6 + j] = itae;
    m[8 + j] = max_abs;
    m[10 + j] = std::fabs(e[n - 1]);
    m[12 + j] = ss_count > 0 ? ss_max : kNull;
    m[14 + j] = settling_time(e, Te, simulation.settle_tol);

    const Series tau{base + doubles_between(first, first.tau.data() + joint), n, stride};
    const Series tau_ss{base + doubles_between(first, first.tau.data() + joint) + ss * stride, ss_count, stride};
    double tau_sq = 0.0, tau_max = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      tau_sq += tau[k] * tau[k];
      tau_max = std::max(tau_max, std::fabs(tau[k]));
    }
    m[16 + j] = covered > 0.0 ? total_variation(tau) / covered : kNull;
    const bool has_window = ss_count >= 2 && window > 0.0;
    m[18 + j] = has_window ? total_variation(tau_ss) / window : kNull;
    m[20 + j] = has_window ? high_frequency_ratio(tau_ss, Te, simulation.hf_cutoff) : kNull;
    m[22 + j] = has_window ? increment_sign_changes(tau_ss) / window : kNull;
    m[24 + j] = std::sqrt(tau_sq / static_cast<double>(n));
    m[26 + j] = tau_max;
  }
  // Non-finite values (a run that blew up inside a period) are null, never NaN-as-number.
  for (double& v : m) {
    if (!std::isfinite(v)) v = kNull;
  }
  return m;
}

nlohmann::ordered_json metrics_to_json(const MetricValues& metrics, const Trajectory& trajectory) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["status"] = run_status_name(trajectory.status);
  j["diverged_at"] = trajectory.status != RunStatus::kDiverged ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(trajectory.diverged_at);
  for (std::size_t i = 0; i < kMetricCount; ++i) {
    j[metric_names()[i]] = std::isnan(metrics[i]) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(metrics[i]);
  }
  return j;
}

}  // namespace smcbench
