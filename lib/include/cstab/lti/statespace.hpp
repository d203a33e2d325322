// Linear time-invariant systems in state-space form (A, B, C, D).
#pragma once

#include <Eigen/Core>

#include <complex>
#include <string>
#include <vector>

namespace cstab {

struct StateSpace {
  Eigen::MatrixXd A;  //!< n x n
  Eigen::MatrixXd B;  //!< n x m
  Eigen::MatrixXd C;  //!< p x n
  Eigen::MatrixXd D;  //!< p x m (feedthrough)

  StateSpace() = default;
  // Checks dimensions and finiteness; throws InputError naming the offending matrix.
  StateSpace(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C, Eigen::MatrixXd D);

  Eigen::Index states() const { return A.rows(); }
  Eigen::Index inputs() const { return B.cols(); }
  Eigen::Index outputs() const { return C.rows(); }
};

// A SISO transfer function num(s)/den(s), coefficients in descending powers of s, in
// controllable canonical form. An improper one (deg num > deg den) or a zero leading
// denominator coefficient is an InputError.
StateSpace transferFunction(const std::vector<double>& num, const std::vector<double>& den);

// Eigenvalues of A (floating point).
Eigen::VectorXcd eigenvalues(const StateSpace& G);

// Throws UnstableSystem naming the first eigenvalue with a non-negative real part.
void requireStable(const StateSpace& G, const std::string& what = "system");

// The A-hat norm needs an asymptotically stable system.
class UnstableSystem;

std::string formatComplex(std::complex<double> z);

}  // namespace cstab

#include "cstab/errors.hpp"

namespace cstab {
class UnstableSystem : public InputError {
 public:
  UnstableSystem(const std::string& msg, std::complex<double> eig) : InputError(msg), eigenvalue(eig) {}
  std::complex<double> eigenvalue;
};
}  // namespace cstab
