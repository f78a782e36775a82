#include "smcbench/control/lqr.hpp"

#include <cassert>

#include <Eigen/Cholesky>

namespace smcbench {

Matrix24 lqr_gain(const Eigen::Matrix4d& Gd, const Matrix42& Hd, const Eigen::Matrix2d& R,
                  const Eigen::Matrix4d& P) {
  const Matrix24 HtP = Hd.transpose() * P;
  const Eigen::Matrix2d S = R + HtP * Hd;
  return S.llt().solve(HtP * Gd);  // seed eq. (34)
}

Eigen::Matrix4d riccati_step(const Eigen::Matrix4d& Gd, const Matrix42& Hd,
                             const Eigen::Matrix4d& Q, const Eigen::Matrix2d& R,
                             const Eigen::Matrix4d& P_next) {
  const Matrix24 E = lqr_gain(Gd, Hd, R, P_next);
  // Gdᵀ P Gd − Gdᵀ P Hd E, symmetrised against rounding drift over long horizons.
  const Eigen::Matrix4d PG = P_next * Gd;
  const Eigen::Matrix4d P = Q + Gd.transpose() * PG - (Gd.transpose() * P_next * Hd) * E;
  return 0.5 * (P + P.transpose());
}

std::vector<Matrix24> finite_horizon_gains(const std::vector<Eigen::Matrix4d>& Gd,
                                           const std::vector<Matrix42>& Hd,
                                           const Eigen::Matrix4d& Q, const Eigen::Matrix2d& R,
                                           const Eigen::Matrix4d& P_terminal) {
  assert(Gd.size() == Hd.size());
  std::vector<Matrix24> E(Gd.size());
  Eigen::Matrix4d P = P_terminal;
  for (std::size_t i = Gd.size(); i-- > 0;) {
    E[i] = lqr_gain(Gd[i], Hd[i], R, P);
    P = riccati_step(Gd[i], Hd[i], Q, R, P);
  }
  return E;
}

}  // namespace smcbench
