#include "cstab/lti/statespace.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>

namespace cstab {

namespace {
void requireFinite(const Eigen::MatrixXd& M, const char* name) {
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      if (!std::isfinite(M(i, j))) {
        std::ostringstream os;
        os << "state-space matrix " << name << "(" << i << "," << j << ") is not a finite number";
        throw InputError(os.str());
      }
}
}  // namespace

StateSpace::StateSpace(Eigen::MatrixXd A_, Eigen::MatrixXd B_, Eigen::MatrixXd C_, Eigen::MatrixXd D_)
    : A(std::move(A_)), B(std::move(B_)), C(std::move(C_)), D(std::move(D_)) {
  std::ostringstream os;
  if (A.rows() != A.cols()) os << "A must be square, got " << A.rows() << "x" << A.cols();
  else if (B.rows() != A.rows()) os << "B must have " << A.rows() << " rows (one per state), got " << B.rows();
  else if (C.cols() != A.rows()) os << "C must have " << A.rows() << " columns (one per state), got " << C.cols();
  else if (D.rows() != C.rows() || D.cols() != B.cols())
    os << "D must be " << C.rows() << "x" << B.cols() << " (outputs x inputs), got " << D.rows() << "x" << D.cols();
  if (!os.str().empty()) throw InputError("state-space system: " + os.str());
  requireFinite(A, "A");
  requireFinite(B, "B");
  requireFinite(C, "C");
  requireFinite(D, "D");
}

StateSpace transferFunction(const std::vector<double>& num_in, const std::vector<double>& den_in) {
  // strip leading zeros of the numerator
  std::vector<double> num = num_in, den = den_in;
  while (num.size() > 1 && num.front() == 0.0) num.erase(num.begin());
  if (den.empty() || den.front() == 0.0)
    throw InputError("transfer function: the denominator's leading coefficient must be non-zero");
  for (double v : num) if (!std::isfinite(v)) throw InputError("transfer function: numerator coefficient is not finite");
  for (double v : den) if (!std::isfinite(v)) throw InputError("transfer function: denominator coefficient is not finite");
  const int n = static_cast<int>(den.size()) - 1;
  const int nn = static_cast<int>(num.size()) - 1;
  if (nn > n) {
    std::ostringstream os;
    os << "transfer function is improper: numerator degree " << nn << " exceeds denominator degree " << n
       << " (the A-hat norm needs a proper system)";
    throw InputError(os.str());
  }
  const double a0 = den.front();
  std::vector<double> a(n + 1), b(n + 1, 0.0);
  for (int i = 0; i <= n; ++i) a[i] = den[i] / a0;
  for (int i = 0; i <= nn; ++i) b[n - nn + i] = num[i] / a0;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B = Eigen::MatrixXd::Zero(n, 1), C(1, n), D(1, 1);
  // controllable canonical form: x1' = x2, ..., xn' = -a_n x1 - ... - a_1 xn + u
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1.0;
  for (int j = 0; j < n; ++j) A(n - 1, j) = -a[n - j];
  if (n > 0) B(n - 1, 0) = 1.0;
  D(0, 0) = b[0];
  for (int j = 0; j < n; ++j) C(0, j) = b[n - j] - a[n - j] * b[0];
  return StateSpace(A, B, C, D);
}

Eigen::VectorXcd eigenvalues(const StateSpace& G) {
  if (G.states() == 0) return Eigen::VectorXcd();
  Eigen::EigenSolver<Eigen::MatrixXd> es(G.A, false);
  return es.eigenvalues();
}

std::string formatComplex(std::complex<double> z) {
  std::ostringstream os;
  os.precision(6);
  os << z.real();
  if (z.imag() != 0.0) os << (z.imag() < 0 ? " - " : " + ") << std::fabs(z.imag()) << "i";
  return os.str();
}

void requireStable(const StateSpace& G, const std::string& what) {
  const Eigen::VectorXcd ev = eigenvalues(G);
  for (Eigen::Index i = 0; i < ev.size(); ++i)
    if (!(ev(i).real() < 0.0)) {
      std::ostringstream os;
      os << what << " is not stable: eigenvalue " << formatComplex(ev(i))
         << " of A is not in the open left half-plane (the A-hat norm is infinite)";
      throw UnstableSystem(os.str(), ev(i));
    }
}

}  // namespace cstab
