// Certified A-hat norm. See lti/ahat.hpp for the outline and docs/ahat.md for the proofs.
#include "cstab/lti/ahat.hpp"

#include "cstab/errors.hpp"
#include "cstab/numeric/interval.hpp"
#include "cstab/numeric/linalg_bounds.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <queue>
#include <sstream>
#include <vector>

namespace cstab {

using rnd::down;
using rnd::up;
using Eigen::Index;
using Eigen::MatrixXd;

namespace {

constexpr int kDeg = 24;          // Taylor degree of e^{A h0} for the propagation (remainder ~1e-18)
constexpr double kTheta = 2.0;    // ||A||_F * h0 (bounds the Taylor remainder)
constexpr int kQuad = 8;          // 2N: order of the Taylor integration of vector norms
constexpr long kMaxGridSteps = 4000000;

using IPoly = std::vector<Interval>;  // interval coefficients of s^0 .. s^d, s in [0, 1]

// A polynomial with double coefficients c and a bound rad on sup_{s in [0,1]} of its distance
// to the exact polynomial it stands for (rounding of derived coefficients).
struct Poly {
  std::vector<double> c;
  double rad = 0.0;
  int degree() const { return static_cast<int>(c.size()) - 1; }
};

constexpr double kU = 0x1p-53;  // unit roundoff
double gammaUp(int k) { return rnd::div_up(rnd::mul_up(k, kU), rnd::down(1.0 - k * kU)); }
// gamma_k for the Horner degrees used here, computed once
double gammaCached(int k) {
  static const std::vector<double> table = [] {
    std::vector<double> t(160);
    for (int i = 0; i < 160; ++i) t[i] = gammaUp(i);
    return t;
  }();
  return k < 160 ? table[k] : gammaUp(k);
}

// out = fl(L R) for column-major L (rows x inner) and R (inner x cols). Returns an upper bound
// on || |L| |R| ||_F (including the rounding of that bound itself); the caller multiplies it by
// gamma_{inner+1} to bound || fl(L R) - L R ||_F (Higham, eq. (3.13)).
double productAbsBound(const double* L, Eigen::Index rows, Eigen::Index inner, const double* R, Eigen::Index cols,
                       double* out) {
  double w2 = 0.0;
  for (Eigen::Index c = 0; c < cols; ++c)
    for (Eigen::Index r = 0; r < rows; ++r) {
      double v = 0.0, w = 0.0;
      for (Eigen::Index k = 0; k < inner; ++k) {
        v += L[r + rows * k] * R[k + inner * c];
        w += std::fabs(L[r + rows * k]) * std::fabs(R[k + inner * c]);
      }
      out[r + rows * c] = v;
      w2 += w * w;
    }
  const double gw = rnd::up(1.0 + gammaCached(static_cast<int>(inner) + 2));
  return rnd::up(rnd::sqrt_up(rnd::up(w2 * gw)) * gw);
}

// Encloses p(x), x in [0, 1], with Higham's bound |fl(p(x)) - p(x)| <= gamma_2d sum |c_j| x^j
// (Accuracy and Stability of Numerical Algorithms, 2nd ed., eq. (5.3)) plus underflow.
Interval evalPoint(const Poly& p, double x) {
  const int d = p.degree();
  double v = p.c[d], a = std::fabs(p.c[d]);
  for (int j = d - 1; j >= 0; --j) {
    v = v * x + p.c[j];
    a = a * x + std::fabs(p.c[j]);
  }
  const double g = gammaCached(2 * d + 2);
  double err = rnd::mul_up(g, rnd::mul_up(a, rnd::add_up(1.0, rnd::mul_up(2.0, g))));
  err = rnd::add_up(err, rnd::add_up(p.rad, 4.0 * (d + 1) * std::numeric_limits<double>::denorm_min()));
  return Interval::raw(rnd::down(v - err), rnd::up(v + err));
}

// Encloses p over [xa, xb], 0 <= xa <= xb <= 1 (interval Horner, non-negative argument).
Interval evalCell(const Poly& p, double xa, double xb) {
  const int d = p.degree();
  double lo = p.c[d], hi = p.c[d];
  for (int j = d - 1; j >= 0; --j) {
    double l, h;
    if (lo >= 0.0) { l = lo * xa; h = hi * xb; }
    else if (hi <= 0.0) { l = lo * xb; h = hi * xa; }
    else { l = lo * xb; h = hi * xb; }
    lo = rnd::down(rnd::down(l) + p.c[j]);
    hi = rnd::up(rnd::up(h) + p.c[j]);
  }
  return Interval::raw(rnd::down(lo - p.rad), rnd::up(hi + p.rad));
}

// Coefficients k * c_k etc. are rounded: each rounding error is at most one ulp of the result.
double roundingRad(const std::vector<double>& c) {
  double r = 0.0;
  for (double v : c) r = rnd::add_up(r, rnd::mul_up(std::fabs(v), 0x1p-51));
  return r;
}
Poly derivative(const Poly& p) {
  Poly d;
  if (p.degree() < 1) { d.c = {0.0}; return d; }
  d.c.resize(p.c.size() - 1);
  for (size_t j = 1; j < p.c.size(); ++j) d.c[j - 1] = p.c[j] * static_cast<double>(j);
  d.rad = roundingRad(d.c);  // the derivative of the exact p (p.rad must be 0 here)
  return d;
}
Poly antiderivative(const Poly& p) {
  Poly a;
  a.c.resize(p.c.size() + 1);
  a.c[0] = 0.0;
  for (size_t j = 0; j < p.c.size(); ++j) a.c[j + 1] = p.c[j] / static_cast<double>(j + 1);
  a.rad = roundingRad(a.c);
  return a;
}

struct RangeData {
  Poly p, d1, d2, anti;  // the exact polynomial, its first two derivatives and antiderivative
  // taylor[k] = p^(k) / k! as a polynomial (k <= kQuad), for vector terms only:
  // the k-th Taylor coefficient of p at x is taylor[k](x).
  std::vector<Poly> taylor;
};
void addTaylorPolys(RangeData& r) {
  const int d = r.p.degree();
  r.taylor.assign(kQuad + 1, Poly{});
  for (int k = 0; k <= kQuad; ++k) {
    Poly t;
    if (k > d) { t.c = {0.0}; r.taylor[k] = t; continue; }
    t.c.resize(d - k + 1);
    for (int j = 0; j + k <= d; ++j) {
      double binom = 1.0;  // C(j+k, k), exact in binary64 for these sizes
      for (int i = 1; i <= k; ++i) binom = binom * (j + i) / i;
      t.c[j] = r.p.c[j + k] * binom;
    }
    t.rad = roundingRad(t.c);
    r.taylor[k] = std::move(t);
  }
}
RangeData makeRangeData(Poly p) {
  RangeData r;
  r.p = std::move(p);
  r.d1 = derivative(r.p);
  r.d2 = derivative(r.d1);  // two roundings per coefficient: covered by roundingRad's 4u
  r.anti = antiderivative(r.p);
  return r;
}
Interval derivativeRange(const RangeData& q, double a, double b) {
  const double c = Interval(a, b).mid();
  return evalPoint(q.d1, c) + evalCell(q.d2, a, b) * (Interval(a, b) - Interval(c));
}
Interval polyRange(const RangeData& q, double a, double b, const Interval& d1range) {
  const Interval pa = evalPoint(q.p, a), pb = evalPoint(q.p, b);
  if (!d1range.contains_zero()) return hull(pa, pb);  // monotone on the cell
  const double c = Interval(a, b).mid();
  return evalPoint(q.p, c) + d1range * (Interval(a, b) - Interval(c));  // mean-value form
}
Interval polyIntegral(const RangeData& q, double a, double b) {
  return evalPoint(q.anti, b) - evalPoint(q.anti, a);
}

// ---------- the terms whose norms make up sigma_max on one block ----------
enum class BlockKind { Scalar, Vector, TwoByTwo, General };

struct TermData {              // one vector v(s) with polynomial entries
  std::vector<RangeData> entries;
};

struct CellEval {
  Interval range;               // encloses f(s) over the cell
  Interval integral;            // encloses the integral of f over the cell (s units)
  double split = -1.0;          // suggested split point (a root of a scalar term), or -1
  int sign = 0;                 // scalar blocks: the sign of g on the cell when it keeps one
};

// Bracket of the integral of ||v(s)|| over [a, b], v a polynomial vector, plus its range.
CellEval vectorNormCell(const TermData& t, double a, double b) {
  CellEval out;
  const double w = up(b - a);
  const Interval cell(a, b);
  if (t.entries.size() == 1) {
    const RangeData& q = t.entries[0];
    const Interval d1 = derivativeRange(q, a, b);
    const Interval pr = polyRange(q, a, b, d1);
    const Interval I = polyIntegral(q, a, b);
    out.range = abs(pr);
    out.sign = pr.positive() ? 1 : (pr.negative() ? -1 : 0);
    if (!pr.contains_zero()) {
      out.integral = abs(I);  // g keeps its sign: integral of |g| = |integral of g|
    } else {
      out.integral = Interval(abs(I).lo(), std::max(abs(I).lo(), up(w * pr.mag())));
      // locate the sign change in floating point (only a hint for where to split)
      auto pv = [&](double x) {
        double v = q.p.c.back();
        for (int j = q.p.degree() - 1; j >= 0; --j) v = v * x + q.p.c[j];
        return v;
      };
      double lo = a, hi = b, flo = pv(a), fhi = pv(b);
      if ((flo < 0.0) != (fhi < 0.0)) {
        // Illinois (modified regula falsi): superlinear, always bracketed
        int side = 0;
        double x = 0.5 * (lo + hi);
        for (int it = 0; it < 40 && hi - lo > 1e-15 * (b - a); ++it) {
          x = (lo * fhi - hi * flo) / (fhi - flo);
          if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
          const double fx = pv(x);
          if (fx == 0.0) break;
          if ((fx < 0.0) == (flo < 0.0)) {
            lo = x; flo = fx;
            if (side == -1) fhi *= 0.5;
            side = -1;
          } else {
            hi = x; fhi = fx;
            if (side == 1) flo *= 0.5;
            side = 1;
          }
        }
        out.split = x;
      }
    }
    return out;
  }
  // ranges of the entries, for the crude bounds and the range of the norm
  Interval sumsq(0.0), ints2(0.0);
  std::vector<Interval> ranges;
  ranges.reserve(t.entries.size());
  for (const RangeData& q : t.entries) {
    const Interval d1 = derivativeRange(q, a, b);
    const Interval pr = polyRange(q, a, b, d1);
    ranges.push_back(pr);
    sumsq += sqr(pr);
    ints2 += sqr(polyIntegral(q, a, b));
  }
  out.range = sqrt_nonneg(sumsq);
  const Interval crude(sqrt_nonneg(ints2).lo(), std::max(sqrt_nonneg(ints2).lo(), up(w * out.range.hi())));
  out.integral = crude;
  if (!(sumsq.lo() > 0.0)) return out;
  // Taylor integration of f = sqrt(q), q = sum_i p_i^2, about the centre c.
  const double c = cell.mid();
  const Interval r = Interval(0.5) * (Interval(b) - Interval(a));
  auto series = [&](const Interval& x, std::vector<Interval>& F) -> bool {
    std::vector<Interval> Q(kQuad + 1, Interval(0.0));
    std::vector<Interval> ts(kQuad + 1);
    for (const RangeData& q : t.entries) {
      for (int k = 0; k <= kQuad; ++k)
        ts[k] = x.lo() == x.hi() ? evalPoint(q.taylor[k], x.lo()) : evalCell(q.taylor[k], x.lo(), x.hi());
      for (int k = 0; k <= kQuad; ++k)
        for (int j = 0; j <= k; ++j) Q[k] += ts[j] * ts[k - j];
    }
    if (!(Q[0].lo() > 0.0)) return false;
    F.assign(kQuad + 1, Interval(0.0));
    F[0] = sqrt(Q[0]);
    const Interval twoF0 = Interval(2.0) * F[0];
    for (int k = 1; k <= kQuad; ++k) {
      Interval s = Q[k];
      for (int j = 1; j < k; ++j) s -= F[j] * F[k - j];
      F[k] = s / twoF0;
    }
    return true;
  };
  std::vector<Interval> Fc, Fr;
  if (!series(Interval(c), Fc) || !series(cell, Fr)) return out;
  Interval I(0.0);
  Interval rp = r;  // r^(k+1)
  for (int k = 0; k < kQuad; ++k) {
    if (k % 2 == 0) I += Interval(2.0) * Fc[k] * rp / Interval(static_cast<double>(k + 1));
    rp = rp * r;
  }
  // rp = r^(kQuad+1): remainder f_{2N}(xi) u^{2N}, integrated over [-r, r]
  I += Fr[kQuad] * Interval(2.0) * rp / Interval(static_cast<double>(kQuad + 1));
  // intersect with the crude bracket (both are enclosures)
  const double lo = std::max(I.lo(), crude.lo()), hi = std::min(I.hi(), crude.hi());
  if (lo <= hi) out.integral = Interval(std::max(0.0, lo), hi);
  return out;
}

// ---------- one decoupled block ----------
struct Block {
  MatrixXd A, B, C;
  BlockKind kind = BlockKind::General;
  // Lyapunov certificate
  double pmin = 0, pmax = 0, mu = 0, kappa = 0;
  double aF = 0;       // >= ||A||_F
  double cF = 0;       // >= ||C||_F
};

struct GridData {  // one block on one grid interval [t_k, t_k + h0]
  std::vector<TermData> terms;   // Scalar/Vector: 1, TwoByTwo: 2, General: 0
  std::vector<std::vector<RangeData>> matrix;  // General: entry polynomials (row-major)
  double rho = 0.0;              // |sigma_max(g) - f_poly(s)| <= rho on the interval
};

MatrixXd kron(const MatrixXd& X, const MatrixXd& Y) {
  MatrixXd K(X.rows() * Y.rows(), X.cols() * Y.cols());
  for (Index i = 0; i < X.rows(); ++i)
    for (Index j = 0; j < X.cols(); ++j) K.block(i * Y.rows(), j * Y.cols(), Y.rows(), Y.cols()) = X(i, j) * Y;
  return K;
}

void certifyDecay(Block& b) {
  const Index n = b.A.rows();
  if (n > 40) {
    std::ostringstream os;
    os << "A-hat norm: a coupled block of " << n << " states exceeds the supported 40";
    throw NumericalError(os.str());
  }
  const MatrixXd I = MatrixXd::Identity(n, n);
  const MatrixXd K = kron(I, b.A.transpose()) + kron(b.A.transpose(), I);
  Eigen::VectorXd rhs = -Eigen::Map<const Eigen::VectorXd>(I.data(), n * n);
  Eigen::VectorXd x = K.fullPivLu().solve(rhs);
  MatrixXd P = Eigen::Map<MatrixXd>(x.data(), n, n);
  P = (0.5 * (P + P.transpose())).eval();
  const IMatrix Pi = toInterval(P), Ai = toInterval(b.A);
  const IMatrix Q = -(mul(toInterval(b.A.transpose()), Pi) + mul(Pi, Ai));
  const EigenvalueBounds qb = symmetricEigenvalueBounds(Q);
  const EigenvalueBounds pb = symmetricEigenvalueBounds(Pi);
  if (!(qb.min_lower > 0.0) || !(pb.min_lower > 0.0)) {
    throw NumericalError(
        "A-hat norm: could not certify the decay of e^{At} (Lyapunov certificate failed; the system is "
        "stable in floating point but too close to the imaginary axis or too ill-conditioned)");
  }
  b.pmin = pb.min_lower;
  b.pmax = pb.max_upper;
  // A^T P + P A = -Q <= -qmin I <= -(qmin / pmax) P  =>  ||e^{At}||_P <= e^{-mu t}
  b.mu = down(qb.min_lower / up(2.0 * b.pmax));
  b.kappa = rnd::sqrt_up(up(b.pmax / b.pmin));
  if (!(b.mu > 0.0)) throw NumericalError("A-hat norm: certified decay rate underflowed");
}

// Exact power-of-two balancing of (A, B, C): the impulse response is unchanged exactly.
void balance(MatrixXd& A, MatrixXd& B, MatrixXd& C) {
  const Index n = A.rows();
  for (int sweep = 0; sweep < 64; ++sweep) {
    bool done = true;
    for (Index i = 0; i < n; ++i) {
      double c = 0.0, r = 0.0;
      for (Index j = 0; j < n; ++j)
        if (j != i) { c += std::fabs(A(j, i)); r += std::fabs(A(i, j)); }
      if (c == 0.0 || r == 0.0) continue;
      const double s = c + r;
      double f = 1.0;
      double g = r / 2.0;
      while (c < g && f < 0x1p60) { f *= 2.0; c *= 4.0; }
      g = r * 2.0;
      while (c >= g && f > 0x1p-60) { f /= 2.0; c /= 4.0; }
      if ((c + r) / f < 0.95 * s && f != 1.0) {
        done = false;
        A.row(i) /= f;
        A.col(i) *= f;
        B.row(i) /= f;
        C.col(i) *= f;
      }
    }
    if (done) break;
  }
}

struct Decomposition {
  std::vector<Block> blocks;  // distinct
  int found = 0;
};

Decomposition decompose(const StateSpace& G) {
  const Index n = G.states(), m = G.inputs(), p = G.outputs();
  std::vector<Index> parent(n + m + p);
  std::iota(parent.begin(), parent.end(), Index(0));
  std::function<Index(Index)> find = [&](Index x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  auto unite = [&](Index x, Index y) { parent[find(x)] = find(y); };
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < n; ++j)
      if (G.A(i, j) != 0.0) unite(i, j);
  for (Index i = 0; i < n; ++i)
    for (Index k = 0; k < m; ++k)
      if (G.B(i, k) != 0.0) unite(i, n + k);
  for (Index r = 0; r < p; ++r)
    for (Index i = 0; i < n; ++i)
      if (G.C(r, i) != 0.0) unite(i, n + m + r);
  Decomposition d;
  std::vector<bool> seen(n + m + p, false);
  for (Index i = 0; i < n; ++i) {
    const Index root = find(i);
    if (seen[root]) continue;
    seen[root] = true;
    std::vector<Index> S, In, Out;
    for (Index j = 0; j < n; ++j) if (find(j) == root) S.push_back(j);
    for (Index k = 0; k < m; ++k) if (find(n + k) == root) In.push_back(k);
    for (Index r = 0; r < p; ++r) if (find(n + m + r) == root) Out.push_back(r);
    if (In.empty() || Out.empty()) continue;  // contributes nothing to g
    Block b;
    b.A.resize(S.size(), S.size());
    b.B.resize(S.size(), In.size());
    b.C.resize(Out.size(), S.size());
    for (size_t a = 0; a < S.size(); ++a) {
      for (size_t c = 0; c < S.size(); ++c) b.A(a, c) = G.A(S[a], S[c]);
      for (size_t k = 0; k < In.size(); ++k) b.B(a, k) = G.B(S[a], In[k]);
      for (size_t r = 0; r < Out.size(); ++r) b.C(r, a) = G.C(Out[r], S[a]);
    }
    ++d.found;
    bool dup = false;
    for (const Block& o : d.blocks)
      if (o.A.rows() == b.A.rows() && o.B.cols() == b.B.cols() && o.C.rows() == b.C.rows() && o.A == b.A &&
          o.B == b.B && o.C == b.C) { dup = true; break; }
    if (dup) continue;
    const Index pr = b.C.rows(), mc = b.B.cols();
    b.kind = (pr == 1 && mc == 1) ? BlockKind::Scalar
             : (pr == 1 || mc == 1) ? BlockKind::Vector
             : (pr == 2 && mc == 2) ? BlockKind::TwoByTwo
                                    : BlockKind::General;
    d.blocks.push_back(std::move(b));
  }
  return d;
}

// Folds interval coefficients into the exact midpoint polynomial; returns sum_j rad_j, a
// bound on the distance between the two over s in [0, 1].
double foldPoly(const IPoly& c, Poly& mid) {
  mid.c.resize(c.size());
  mid.rad = 0.0;
  double r = 0.0;
  for (size_t j = 0; j < c.size(); ++j) {
    const double m = c[j].mid();
    mid.c[j] = m;
    r = up(r + std::max(up(c[j].hi() - m), up(m - c[j].lo())));
  }
  return r;
}

TermData makeTerm(const std::vector<IPoly>& polys, double& rad) {
  TermData t;
  double s2 = 0.0;
  for (const IPoly& p : polys) {
    Poly mid;
    const double r = foldPoly(p, mid);
    s2 = up(s2 + up(r * r));
    t.entries.push_back(makeRangeData(mid));
    if (polys.size() > 1) addTaylorPolys(t.entries.back());
  }
  rad = rnd::sqrt_up(s2);
  return t;
}

struct Propagator {
  const Block* b = nullptr;
  double h0 = 0, theta = 0, remE = 0, remTM = 0, rho = 0, eE = 0;
  double sqrtPmax = 0, invSqrtPmin = 0;
  MatrixXd Emid;
  IMatrix Ah;       // A h0
  IMatrix Ci;
  MatrixXd X;       // midpoint state e^{A t_k} B
  double rP = 0.0;  // ||X_k - X||_P <= rP

  int deg = kDeg;   // degree of the Taylor model of g on one grid interval
  static double expRemainder(double theta, int d) {  // theta^(d+1)/(d+1)! / (1 - theta/(d+2))
    Interval t(1.0);
    for (int j = 1; j <= d + 1; ++j) t = t * Interval(theta) / Interval(static_cast<double>(j));
    return (t / (Interval(1.0) - Interval(theta) / Interval(static_cast<double>(d + 2)))).hi();
  }
  void init(const Block& blk, double h, double rel_gap) {
    b = &blk;
    h0 = h;
    theta = up(blk.aF * h0);
    remE = expRemainder(theta, kDeg);
    // the model's remainder enters the gap relative to ||C|| ||X||: keep it 1e-4 below it
    deg = 8;
    while (deg < 30 && expRemainder(theta, deg) > 1e-4 * rel_gap) ++deg;
    remTM = expRemainder(theta, deg);
    const Index n = blk.A.rows();
    Ah = toInterval(blk.A) * Interval(h0);
    IMatrix S = IMatrix::Identity(n, n), term = IMatrix::Identity(n, n);
    for (int j = 1; j <= kDeg; ++j) {
      term = mul(term, Ah);
      for (Index r = 0; r < n; ++r)
        for (Index c = 0; c < n; ++c) term(r, c) = term(r, c) / Interval(static_cast<double>(j));
      S = S + term;
    }
    Emid = midpoints(S);
    eE = up(radiusNormUpper(S) + remE);
    const Interval x(down(blk.mu * h0));
    rho = (Interval(1.0) - x + sqr(x) / Interval(2.0)).hi();  // e^{-x} <= 1 - x + x^2/2
    rho = std::min(rho, 1.0);
    sqrtPmax = rnd::sqrt_up(blk.pmax);
    invSqrtPmin = rnd::div_up(1.0, rnd::sqrt_down(blk.pmin));
    Ci = toInterval(blk.C);
    X = blk.B;
    rP = 0.0;
  }
  double eps2() const { return up(rP * invSqrtPmin); }  // ||X_k - X||_2
  void step() {
    // Xn = fl(E_mid X) with |fl(E_mid X) - E_mid X| <= gamma_{n+1} |E_mid| |X| (entrywise)
    const Index n = X.rows(), m = X.cols();
    MatrixXd Xn(n, m);
    const double rounding =
        up(gammaCached(static_cast<int>(n) + 1) * productAbsBound(Emid.data(), n, n, X.data(), m, Xn.data()));
    const double local = up(sqrtPmax * up(up(eE * frobeniusUpper(X)) + rounding));
    rP = up(up(rho * rP) + local);
    X = Xn;
  }
  // integral of sigma_max(C e^{At} B) over [t_k, inf) <= ||C|| ||X_k||_2 kappa / mu
  double tailBound() const {
    const double x2 = up(frobeniusUpper(X) + eps2());
    return up(up(up(b->cF * x2) * b->kappa) / b->mu);
  }
  GridData grid() const {
    const Block& blk = *b;
    const Index p = blk.C.rows(), m = blk.B.cols();
    // Coefficients coef_j = C Z_j, Z_j = (A h0)^j X / j!, computed in floating point with a
    // running error bound (norms are Frobenius, rounded up):
    //   Y_j = fl(B_j Y_{j-1}), B_j = fl(A * fl(h0 / j)),
    //   ||Z_j - Y_j|| <= (theta/j) ||Z_{j-1} - Y_{j-1}|| + (gamma_{n+1} + 3u) || |B_j| |Y_{j-1}| ||,
    //   ||C Z_j - fl(C Y_j)|| <= ||C|| ||Z_j - Y_j|| + gamma_{n+1} || |C| |Y_j| ||.
    // delta bounds sup_{s in [0,1]} of the matrix error of the polynomial (s^j <= 1).
    const Index n = blk.A.rows();
    const double gn = up(gammaUp(static_cast<int>(n) + 1) + 3.0 * kU);
    const double gc = gammaUp(static_cast<int>(n) + 1);
    std::vector<double> Y(X.data(), X.data() + n * m), Yn(n * m), Bj(n * n), Cy(p * m);  // column-major
    std::vector<IPoly> polys(p * m, IPoly(deg + 1));  // row-major p x m, point coefficients
    double errY = 0.0, delta = 0.0;
    auto emit = [&](int j) {
      const double wF = productAbsBound(blk.C.data(), p, n, Y.data(), m, Cy.data());
      for (Index c = 0; c < m; ++c)
        for (Index r = 0; r < p; ++r) polys[r * m + c][j] = Interval(Cy[r + p * c]);
      delta = up(delta + up(up(blk.cF * errY) + up(gc * wF)));
    };
    emit(0);
    for (int j = 1; j <= deg; ++j) {
      const double hj = h0 / j;
      for (Index i = 0; i < n * n; ++i) Bj[i] = blk.A.data()[i] * hj;
      const double wF = productAbsBound(Bj.data(), n, n, Y.data(), m, Yn.data());
      errY = up(up(up(theta / j) * errY) + up(gn * wF));
      Y.swap(Yn);
      emit(j);
    }
    auto entry = [&](Index r, Index c) -> const IPoly& { return polys[r * m + c]; };
    GridData g;
    // g(t_k + h0 s) = sum_j coef_j s^j + R, ||R|| <= ||C|| (||X|| remTM + kappa eps)
    double rho = up(blk.cF * up(up(frobeniusUpper(X) * remTM) + up(blk.kappa * eps2())));
    rho = up(rho + delta);
    double rad = 0.0;
    switch (blk.kind) {
      case BlockKind::Scalar:
      case BlockKind::Vector: {
        std::vector<IPoly> v;
        for (Index r = 0; r < p; ++r)
          for (Index c = 0; c < m; ++c) v.push_back(entry(r, c));
        g.terms.push_back(makeTerm(v, rad));
        rho = up(rho + rad);
        break;
      }
      case BlockKind::TwoByTwo: {
        // sigma_max = (||(a+d, b-c)|| + ||(a-d, b+c)||) / 2
        const IPoly &a = entry(0, 0), &bb = entry(0, 1), &c = entry(1, 0), &d = entry(1, 1);
        IPoly s1(deg + 1), s2(deg + 1), s3(deg + 1), s4(deg + 1);
        for (int j = 0; j <= deg; ++j) {
          s1[j] = a[j] + d[j];
          s2[j] = bb[j] - c[j];
          s3[j] = a[j] - d[j];
          s4[j] = bb[j] + c[j];
        }
        double r1 = 0.0, r2 = 0.0;
        g.terms.push_back(makeTerm({s1, s2}, r1));
        g.terms.push_back(makeTerm({s3, s4}, r2));
        rho = up(rho + up(0.5 * up(r1 + r2)));
        break;
      }
      case BlockKind::General: {
        double s2 = 0.0;
        for (Index r = 0; r < p; ++r) {
          g.matrix.emplace_back();
          for (Index c = 0; c < m; ++c) {
            Poly mid;
            const double rr = foldPoly(entry(r, c), mid);
            s2 = up(s2 + up(rr * rr));
            g.matrix.back().push_back(makeRangeData(mid));
          }
        }
        rho = up(rho + rnd::sqrt_up(s2));
        break;
      }
    }
    g.rho = rho;
    return g;
  }
};

CellEval blockCell(const Block& blk, const GridData& g, double a, double b) {
  CellEval out;
  const double w = up(b - a);
  switch (blk.kind) {
    case BlockKind::Scalar:
    case BlockKind::Vector:
      out = vectorNormCell(g.terms[0], a, b);
      break;
    case BlockKind::TwoByTwo: {
      const CellEval e1 = vectorNormCell(g.terms[0], a, b), e2 = vectorNormCell(g.terms[1], a, b);
      out.range = Interval(0.5) * (e1.range + e2.range);
      out.integral = Interval(0.5) * (e1.integral + e2.integral);
      out.split = e1.split >= 0 ? e1.split : e2.split;
      break;
    }
    case BlockKind::General: {
      const Index p = static_cast<Index>(g.matrix.size()), m = static_cast<Index>(g.matrix[0].size());
      IMatrix R(p, m), Iq(p, m);
      for (Index r = 0; r < p; ++r)
        for (Index c = 0; c < m; ++c) {
          const RangeData& q = g.matrix[r][c];
          R(r, c) = polyRange(q, a, b, derivativeRange(q, a, b));
          Iq(r, c) = polyIntegral(q, a, b);
        }
      out.range = sigmaMaxBracket(R);
      const double lo = sigmaMaxBracket(Iq).lo();
      out.integral = Interval(lo, std::max(lo, up(w * out.range.hi())));
      break;
    }
  }
  // account for the Taylor-model remainder: |sigma_max(g) - f| <= rho
  out.range = Interval(std::max(0.0, down(out.range.lo() - g.rho)), up(out.range.hi() + g.rho));
  const double rw = up(g.rho * w);
  out.integral = Interval(std::max(0.0, down(out.integral.lo() - rw)), up(out.integral.hi() + rw));
  return out;
}

struct Cell {
  long k;
  double a, b;
  double lo, hi;
  double split;
  double gap() const { return hi - lo; }
  bool operator<(const Cell& o) const { return gap() < o.gap(); }
};

}  // namespace

AhatResult ahatNorm(const StateSpace& G_in, const AhatOptions& opt) {
  if (!(opt.rel_gap > 0.0) || !std::isfinite(opt.rel_gap))
    throw InputError("A-hat norm: rel_gap must be a positive number");
  requireStable(G_in);
  AhatResult res;
  const Interval Dn = sigmaMaxBracket(G_in.D);
  res.feedthrough_lower = Dn.lo();
  res.feedthrough_upper = Dn.hi();

  MatrixXd A = G_in.A, B = G_in.B, C = G_in.C;
  balance(A, B, C);
  Decomposition dec = decompose(StateSpace(A, B, C, G_in.D));
  res.blocks = dec.found;
  res.distinct_blocks = static_cast<int>(dec.blocks.size());
  if (dec.blocks.empty()) {
    res.lower = res.feedthrough_lower;
    res.upper = res.feedthrough_upper;
    res.rel_gap = res.upper > 0 ? (res.upper - res.lower) / res.upper : 0.0;
    res.reached = res.rel_gap <= opt.rel_gap;
    return res;
  }
  double aFmax = 0.0;
  for (Block& b : dec.blocks) {
    certifyDecay(b);
    b.aF = frobeniusUpper(b.A);
    b.cF = frobeniusUpper(b.C);
    aFmax = std::max(aFmax, b.aF);
  }
  const double h0 = kTheta / aFmax;
  const Interval h0i(h0);
  std::vector<Propagator> props(dec.blocks.size());
  for (size_t i = 0; i < dec.blocks.size(); ++i) props[i].init(dec.blocks[i], h0, opt.rel_gap);

  std::vector<std::vector<GridData>> grids(dec.blocks.size());
  std::vector<CellEval> ev(dec.blocks.size());  // reused by every evaluation
  auto evaluate = [&](long k, double a, double b) {
    Cell cell{k, a, b, 0.0, 0.0, -1.0};
    const size_t nb = dec.blocks.size();
    for (size_t i = 0; i < nb; ++i) ev[i] = blockCell(dec.blocks[i], grids[i][k], a, b);
    Interval I;
    if (nb == 1) {
      I = ev[0].integral;
      cell.split = ev[0].split;
    } else {
      double maxlo = 0.0;
      size_t best = 0;
      for (size_t i = 0; i < nb; ++i)
        if (ev[i].range.lo() > maxlo) { maxlo = ev[i].range.lo(); best = i; }
      bool dominant = true;
      for (size_t i = 0; i < nb; ++i)
        if (i != best && ev[i].range.hi() > maxlo) dominant = false;
      if (!dominant) {
        // Scalar blocks that keep their sign: compare them directly, |g_b| - |g_i| =
        // s_b p_b - s_i p_i, a polynomial (its range is much tighter than the difference of
        // the two ranges near a crossing), and split at the crossing when it is not proved.
        size_t top = 0;
        double tophi = -1.0;
        for (size_t i = 0; i < nb; ++i)
          if (ev[i].range.hi() > tophi) { tophi = ev[i].range.hi(); top = i; }
        bool scalar_ok = true;
        for (size_t i = 0; i < nb && scalar_ok; ++i)
          if (ev[i].range.hi() >= maxlo && (dec.blocks[i].kind != BlockKind::Scalar || ev[i].sign == 0))
            scalar_ok = false;
        if (scalar_ok) {
          dominant = true;
          for (size_t i = 0; i < nb && dominant; ++i) {
            if (i == top || ev[i].range.hi() < maxlo) continue;
            const Poly& pt = grids[top][k].terms[0].entries[0].p;
            const Poly& pi = grids[i][k].terms[0].entries[0].p;
            Poly d;
            d.c.assign(std::max(pt.c.size(), pi.c.size()), 0.0);
            for (size_t j = 0; j < pt.c.size(); ++j) d.c[j] += ev[top].sign * pt.c[j];
            for (size_t j = 0; j < pi.c.size(); ++j) d.c[j] -= ev[i].sign * pi.c[j];
            d.rad = roundingRad(d.c);
            const RangeData dr = makeRangeData(d);
            const Interval dd = polyRange(dr, a, b, derivativeRange(dr, a, b));
            if (!(dd.lo() > up(grids[top][k].rho + grids[i][k].rho))) {
              dominant = false;
              auto dv = [&](double x) {
                double v = d.c.back();
                for (int j = d.degree() - 1; j >= 0; --j) v = v * x + d.c[j];
                return v;
              };
              double lo = a, hi = b, flo = dv(a), fhi = dv(b);
              if ((flo < 0.0) != (fhi < 0.0)) {
                for (int it = 0; it < 60 && hi - lo > 1e-15 * (b - a); ++it) {
                  const double mm = 0.5 * (lo + hi), fm = dv(mm);
                  if ((fm < 0.0) == (flo < 0.0)) { lo = mm; flo = fm; } else { hi = mm; }
                }
                cell.split = 0.5 * (lo + hi);
              }
            }
          }
          if (dominant) { best = top; maxlo = std::max(maxlo, 1e-300); }
        }
      }
      if (dominant && maxlo > 0.0) {
        I = ev[best].integral;
        cell.split = ev[best].split;
      } else {
        double lo = 0.0, sumhi = 0.0, maxhi = 0.0;
        for (size_t i = 0; i < nb; ++i) {
          if (ev[i].range.hi() < maxlo) continue;  // never the largest on this cell
          lo = std::max(lo, ev[i].integral.lo());
          sumhi = up(sumhi + ev[i].integral.hi());
          maxhi = std::max(maxhi, ev[i].range.hi());
          if (cell.split < 0 && ev[i].split >= 0) cell.split = ev[i].split;
        }
        const double hi = std::min(sumhi, up(up(b - a) * maxhi));
        I = Interval(lo, std::max(lo, hi));
      }
    }
    const Interval It = I * h0i;
    cell.lo = It.lo();
    cell.hi = It.hi();
    return cell;
  };

  std::priority_queue<Cell> heap;
  std::vector<Cell> done;  // cells too small to split further
  double sumlo = 0.0, sumhi = 0.0, tail = 0.0;
  long K = 0;
  for (;;) {
    for (size_t i = 0; i < props.size(); ++i) grids[i].push_back(props[i].grid());
    const Cell c = evaluate(K, 0.0, 1.0);
    sumlo += c.lo;
    sumhi += c.hi;
    heap.push(c);
    for (Propagator& p : props) p.step();
    ++K;
    tail = 0.0;
    for (const Propagator& p : props) tail = up(tail + p.tailBound());
    if (tail <= 0.05 * opt.rel_gap * sumlo || tail == 0.0) break;  // the tail takes <= 5% of the gap
    if (K >= kMaxGridSteps)
      throw NumericalError("A-hat norm: the impulse response did not decay within the grid budget");
  }
  res.horizon = static_cast<double>(K) * h0;
  res.tail_upper = tail;

  auto gapOK = [&]() {
    const double upper = sumhi + tail + res.feedthrough_upper;
    const double lower = sumlo + res.feedthrough_lower;
    return upper - lower <= 0.8 * opt.rel_gap * upper;  // margin for the final rigorous sums
  };
  long cells = static_cast<long>(heap.size());
  while (!heap.empty() && !gapOK() && cells < opt.max_cells) {
    Cell c = heap.top();
    heap.pop();
    const double w = c.b - c.a;
    if (!(w > 4e-16 * std::max(1.0, std::fabs(c.b)))) {
      done.push_back(c);
      continue;
    }
    std::vector<std::pair<double, double>> parts;
    const double d = std::max(1e-9 * w, 1e-15);
    if (c.split > c.a + 2 * d && c.split < c.b - 2 * d) {
      parts = {{c.a, c.split - d}, {c.split - d, c.split + d}, {c.split + d, c.b}};
    } else {
      const double m = 0.5 * (c.a + c.b);
      parts = {{c.a, m}, {m, c.b}};
    }
    sumlo -= c.lo;
    sumhi -= c.hi;
    for (const auto& pr : parts) {
      const Cell ch = evaluate(c.k, pr.first, pr.second);
      sumlo += ch.lo;
      sumhi += ch.hi;
      heap.push(ch);
    }
    cells += static_cast<long>(parts.size()) - 1;
  }
  // rigorous final sums
  Interval lo(0.0), hi(0.0);
  auto add = [&](const Cell& c) {
    lo = lo + Interval(c.lo);
    hi = hi + Interval(c.hi);
  };
  for (const Cell& c : done) add(c);
  while (!heap.empty()) {
    add(heap.top());
    heap.pop();
  }
  res.cells = cells;
  res.lower = std::max(0.0, (lo + Interval(res.feedthrough_lower)).lo());
  res.upper = (hi + Interval(tail) + Interval(res.feedthrough_upper)).hi();
  if (opt.testing_shrink != 0.0) res.upper *= (1.0 - opt.testing_shrink);
  if (res.upper < res.lower) res.lower = res.upper;  // only reachable with testing_shrink
  res.rel_gap = res.upper > 0.0 ? up((res.upper - res.lower) / res.upper) : 0.0;
  res.reached = res.rel_gap <= opt.rel_gap;
  return res;
}

}  // namespace cstab
