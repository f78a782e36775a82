// A user's program against the installed package: solve the DARE of the contract.
#include <iostream>

#include <smcbench/control/dare.hpp>

int main() {
  Eigen::MatrixXd A(2, 2), B(2, 1), Q = Eigen::MatrixXd::Identity(2, 2), R(1, 1);
  A << 1.0, 0.1, 0.0, 1.0;
  B << 0.005, 0.1;
  R << 1.0;
  const smcbench::DareResult r = smcbench::solve_dare(A, B, Q, R);
  std::cout << "residual " << r.residual << " iterations " << r.iterations << "\n";
  return r.residual < 1e-10 ? 0 : 1;
}
