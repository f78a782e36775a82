// The lane kernel, instantiated once per instruction set by lane_kernel_<arch>.cpp: the plant of
// a LaneBlock (sim/lane_block.hpp) on xsimd batches of doubles. The physics and the integrators
// are the templates the scalar path uses (model/arm_dynamics.hpp, sim/rk4.hpp,
// sim/dormand_prince.hpp) at T = xsimd::batch<double, Arch>; only the loads, the stores and the
// disturbance terms are written here.
#pragma once

#include <cmath>
#include <cstddef>

#include <xsimd/xsimd.hpp>

#include "smcbench/sim/dormand_prince.hpp"
#include "smcbench/sim/lane_block.hpp"
#include "smcbench/sim/rk4.hpp"

namespace smcbench {

/// Lane operations on a batch (the double ones are in sim/dormand_prince.hpp).
template <typename Arch>
struct LaneOps<xsimd::batch<double, Arch>> {
  using T = xsimd::batch<double, Arch>;
  using Mask = xsimd::batch_bool<double, Arch>;
  static bool any(const Mask& m) { return xsimd::any(m); }
  static T select(const Mask& m, const T& a, const T& b) { return xsimd::select(m, a, b); }
  static T abs(const T& x) { return xsimd::abs(x); }
  static T max(const T& a, const T& b) { return xsimd::max(a, b); }
  static T min(const T& a, const T& b) { return xsimd::min(a, b); }
  static T sqrt(const T& x) { return xsimd::sqrt(x); }
  static T pow(const T& x, double e) { return xsimd::pow(x, T(e)); }
  static Mask not_finite(const T& x) { return !xsimd::isfinite(x); }
  static Mask land(const Mask& a, const Mask& b) { return a && b; }
  static Mask lor(const Mask& a, const Mask& b) { return a || b; }
  static Mask lnot(const Mask& a) { return !a; }
};

/// The angle of a batch brought into [−π, π], lane by lane: x − 2πk with k the integer nearest
/// x/2π, 2π split in three parts (Cody–Waite: 2π = C1 + C2 + C3, C1 and C2 of 32 significant
/// bits, so k·C1 and k·C2 are exact for |k| < 2^20). xsimd chooses its own argument reduction
/// for the whole batch from the largest |x| in it (a lane beyond 20π, or one that is not finite,
/// switches every lane to another method, which rounds differently); within [−π, π] its methods
/// agree bit for bit, so after this a lane's sin and cos depend on its own angle only, whatever
/// its batch-mates hold. Lanes with |x| > 1e6 or not finite (a blowing-up run, diverged by the
/// end of the period) are `wild`: they are reduced as 0 and their results set to NaN.
template <typename Arch>
struct LaneAngle {
  using T = xsimd::batch<double, Arch>;
  xsimd::batch_bool<double, Arch> wild;
  T reduced;
  explicit LaneAngle(const T& x)
      : wild(!(xsimd::abs(x) <= T(1e6))),  // true for NaN as well
        reduced(reduce(xsimd::select(wild, T(0.0), x))) {}
  T finish(const T& value) const { return xsimd::select(wild, T(NAN), value); }

 private:
  static T reduce(const T& tame) {
    constexpr double kC1 = 6.2831853069365025;      // 2π to 32 bits
    constexpr double kC2 = 2.4308402025215864e-10;  // the next 32 bits
    constexpr double kC3 = 8.089064995183803e-21;   // the rest
    constexpr double kInverse = 0.15915494309189535;
    // The nearest integer by the 1.5 · 2^52 shift (exact in round-to-nearest for |k| < 2^51;
    // xsimd::nearbyint's AVX-512 intrinsic trips GCC 12's -Wuninitialized in its own header).
    const T shift(6755399441055744.0);
    const T k = (tame * T(kInverse) + shift) - shift;
    return ((tame - k * T(kC1)) - k * T(kC2)) - k * T(kC3);
  }
};

/// sin and cos of a batch with one argument reduction (model/arm_dynamics.hpp's SinCos), lane by
/// lane (LaneAngle).
template <typename Arch>
struct SinCos<xsimd::batch<double, Arch>> {
  using T = xsimd::batch<double, Arch>;
  static void eval(const T& x, T& s, T& c) {
    const LaneAngle<Arch> a(x);
    const auto sc = xsimd::sincos(a.reduced);
    s = a.finish(sc.first);
    c = a.finish(sc.second);
  }
};

/// sin of a batch, lane by lane (LaneAngle): the sinusoidal disturbances.
template <typename Arch>
xsimd::batch<double, Arch> lane_sin(const xsimd::batch<double, Arch>& x) {
  const LaneAngle<Arch> a(x);
  return a.finish(xsimd::sin(a.reduced));
}

/// tanh of a batch. Where |x| ≥ 22, tanh x rounds to ±1 (xsimd's 1 − 2/(1 + e^{2x}) gives
/// exactly that, as does glibc's tanh), and at the joint speeds of a moving arm (|q̇| ≥ 0.022
/// rad/s) that holds in every lane: the exponential is skipped then. A lane's value never
/// depends on the others: the shortcut returns what the full evaluation would. A NaN lane (a
/// blowing-up run) is evaluated as 0 and stays NaN: NaN would reach the float-to-integer
/// conversion inside xsimd's exp, which is undefined for NaN.
template <typename Arch>
struct Tanh<xsimd::batch<double, Arch>> {
  using T = xsimd::batch<double, Arch>;
  static T eval(const T& x) {
    if (xsimd::all(xsimd::abs(x) >= T(22.0))) return xsimd::copysign(T(1.0), x);
    const auto nan = xsimd::isnan(x);
    return xsimd::select(nan, x, xsimd::tanh(xsimd::select(nan, T(0.0), x)));
  }
};

template <typename Arch>
void advance_lane_block(LaneBlock& blk, double t0, double period) {
  using T = xsimd::batch<double, Arch>;
  using Ops = LaneOps<T>;
  const auto load = [](const double* p) { return T::load_unaligned(p); };
  ArmCoefficients<T> p{load(blk.a),
                       load(blk.b),
                       load(blk.b21),
                       load(blk.d),
                       load(blk.e),
                       load(blk.g1),
                       load(blk.g2),
                       {load(blk.viscous[0]), load(blk.viscous[1])},
                       {load(blk.coulomb[0]), load(blk.coulomb[1])}};
  const ArmForm form = blk.form;
  Vec4<T> y{{load(blk.y[0]), load(blk.y[1]), load(blk.y[2]), load(blk.y[3])}};
  const T command1 = load(blk.command[0]), command2 = load(blk.command[1]);
  const T start1 = load(blk.start[0]), start2 = load(blk.start[1]);
  const T time_constant = load(blk.time_constant);
  const auto lagged_lanes = time_constant > T(0.0);
  // The lanes without a lag divide by 1, not by 0: their decay is discarded by the select below,
  // but exp(0/0) = exp(NaN) would reach xsimd's float-to-integer conversion (undefined for NaN;
  // UBSan stops there). The lagged lanes' values are unchanged.
  const T lag_divisor = Ops::select(lagged_lanes, time_constant, T(1.0));
  T noise1(0.0), noise2(0.0);
  const T tau0(t0);
  const T two_pi(2.0 * M_PI);
  // τ_a(t): the held command, or its first-order lag (SPEC §10).
  const auto actuator = [&](const T& t, T& a1, T& a2) {
    a1 = command1;
    a2 = command2;
    if (blk.lagged) {
      // SPEC §10: τ_a(t) = τc + (τ_a(t0) − τc) e^{−(t − t0)/T_a} on the lanes that have a lag.
      const T decay = xsimd::exp(-(t - tau0) / lag_divisor);
      a1 = Ops::select(lagged_lanes, command1 + (start1 - command1) * decay, command1);
      a2 = Ops::select(lagged_lanes, command2 + (start2 - command2) * decay, command2);
    }
  };
  // τ_dist(t): the deterministic disturbance terms (white noise is held per cell, below).
  const auto disturbance = [&](const T& t, T& d1, T& d2) {
    d1 = T(0.0);
    d2 = T(0.0);
    for (int i = 0; i < blk.terms; ++i) {
      const LaneTerm& c = blk.term[i];
      switch (c.type) {
        case DisturbanceType::kConstant:
          d1 += load(c.value[0]);
          d2 += load(c.value[1]);
          break;
        case DisturbanceType::kStep: {
          const auto on = t >= load(c.time);
          d1 += xsimd::select(on, load(c.value[0]), T(0.0));
          d2 += xsimd::select(on, load(c.value[1]), T(0.0));
          break;
        }
        case DisturbanceType::kSinusoid:
          // A ⊙ sin(2π f t + φ) (SPEC §5).
          d1 +=
              load(c.amplitude[0]) * lane_sin(two_pi * load(c.frequency[0]) * t + load(c.phase[0]));
          d2 +=
              load(c.amplitude[1]) * lane_sin(two_pi * load(c.frequency[1]) * t + load(c.phase[1]));
          break;
        case DisturbanceType::kImpulse: {
          const T begin = load(c.time);
          const auto on = (t >= begin) && (t < begin + load(c.duration));
          d1 += xsimd::select(on, load(c.value[0]), T(0.0));
          d2 += xsimd::select(on, load(c.value[1]), T(0.0));
          break;
        }
        case DisturbanceType::kWhiteNoise: break;
      }
    }
  };
  // τ_a(t) + noise + τ_dist, in the order of the scalar path (plant.cpp), for given τ_dist.
  const auto torque = [&](const T& t, const T& d1, const T& d2, T& tau1, T& tau2) {
    T a1, a2;
    actuator(t, a1, a2);
    tau1 = a1 + noise1 + d1;
    tau2 = a2 + noise2 + d2;
  };
  constexpr int W = static_cast<int>(T::size);
  const auto load_noise = [&](int m) {
    if (!blk.noisy) return;
    alignas(64) double n1[W], n2[W];
    const std::ptrdiff_t cell = 2 * static_cast<std::ptrdiff_t>(m);
    for (int l = 0; l < W; ++l) {
      n1[l] = blk.noise[l][cell];
      n2[l] = blk.noise[l][cell + 1];
    }
    noise1 = T::load_aligned(n1);
    noise2 = T::load_aligned(n2);
  };
  if (blk.method == Integrator::kRk4) {
    // RK4's stage times are the same in every lane, and a step evaluates τ_dist at three of
    // them (t, t + h/2 twice, t + h, which may equal the next step's t): τ_dist is kept for the
    // last stage time and reused while it repeats exactly (the same values, so the same bits).
    double cached_time = NAN;
    T cached1(0.0), cached2(0.0);
    const auto cached_force = [&](const T& t, T& tau1, T& tau2) {
      torque(t, cached1, cached2, tau1, tau2);
    };
    for_each_rk4_step(t0, period, blk.substeps, blk.cells, blk.noisy,
                      [&](double t, double h, int m) {
                        load_noise(m);
                        const auto f = [&](double stage_time, const Vec4<T>& s) {
                          const T stage(stage_time);
                          // NaN never compares equal, so the first stage computes it.
                          if (!(stage_time == cached_time)) {
                            disturbance(stage, cached1, cached2);
                            cached_time = stage_time;
                          }
                          return arm_derivative(p, form, stage, s, cached_force);
                        };
                        y = rk4_step(f, t, y, h);
                      });
  } else {
    // Per-lane stage times: τ_dist is evaluated at each.
    const auto force = [&](const T& t, T& tau1, T& tau2) {
      T d1, d2;
      disturbance(t, d1, d2);
      torque(t, d1, d2, tau1, tau2);
    };
    AdaptiveTolerances tol;
    tol.rtol = blk.rtol;
    tol.atol = blk.atol;
    const int segments = blk.noisy ? blk.cells : 1;
    const double hc = period / segments;
    T h = load(blk.hint);
    T t(t0);
    for (int m = 0; m < segments; ++m) {
      load_noise(m);
      const double t_end = m + 1 == segments ? t0 + period : t0 + (m + 1) * hc;
      dp45_segment(p, form, y, t, t_end, h, force, tol);
    }
    h.store_unaligned(blk.hint);
  }
  for (int i = 0; i < 4; ++i) y.v[i].store_unaligned(blk.y[i]);
}

}  // namespace smcbench
