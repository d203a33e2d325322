// Forward-mode dual numbers over intervals: a value enclosure and enclosures of its partial
// derivatives with respect to up to kMaxDual variables.
//
// Rigour argument. Evaluating a differentiable expression with every variable x_i replaced
// by (X_i, e_i), where X_i is an interval, gives in `v` an enclosure of the expression's range
// over the box X and in `d[i]` an enclosure of the range of its i-th partial derivative over
// X: each rule below is the chain rule with the outer derivative evaluated on the inner
// value's enclosure, and every operation is an outward-rounded interval operation
// (interval.hpp). The mean-value theorem then gives, for every x in X and any centre c in X,
//   f(x) in f(c) + sum_i d[i] (X_i - c_i),
// which is the second-order enclosure that cstab's branch-and-bound uses (bounds/certify).
// Only smooth operations are provided; a non-smooth step (Coulomb friction's sign) carries a
// zero derivative and is valid only where the sign is constant, which signOf(IDual)
// checks (model/uncertainty.hpp: it throws elsewhere).
#pragma once

#include "cstab/numeric/interval.hpp"

namespace cstab {

constexpr int kMaxDual = 16;

// The derivative slots. Only the first n of an IDual are live and read (deriv() and every loop
// stop at n; code that writes a slot past n first raises n and sets the slots below), so the
// rest are left unset rather than zeroed on every construction (2-7 % of enclosure_cost's time
// per box on the PUMA's and the Panda's mass-matrix quantities).
struct DerivSlots {
  DerivSlots() {}  // NOLINT: leaves the slots unset on purpose
  Interval& operator[](int k) { return s[k]; }
  const Interval& operator[](int k) const { return s[k]; }
  union {
    Interval s[kMaxDual];
  };
};

struct IDual {
  Interval v;
  DerivSlots d;
  int n = 0;  //!< number of live derivative slots (the rest are unset; read as zero)

  IDual() : v(0.0) {}
  IDual(double x) : v(x) {}                  // NOLINT: constants have zero derivatives
  IDual(const Interval& x) : v(x) {}         // NOLINT
  static IDual variable(const Interval& x, int i, int count) {
    IDual r(x);
    r.n = count;
    for (int k = 0; k < count; ++k) r.d[k] = Interval(0.0);
    r.d[i] = Interval(1.0);
    return r;
  }
  const Interval& value() const { return v; }
  Interval deriv(int i) const { return i < n ? d[i] : Interval(0.0); }
  IDual& operator+=(const IDual& y) { return *this = *this + y; }
  IDual& operator-=(const IDual& y) { return *this = *this - y; }
  IDual& operator*=(const IDual& y) { return *this = *this * y; }
  IDual& operator/=(const IDual& y) { return *this = *this / y; }

  friend IDual operator-(const IDual& x) {
    IDual r(-x.v);
    r.n = x.n;
    for (int k = 0; k < x.n; ++k) r.d[k] = -x.d[k];
    return r;
  }
  friend IDual operator+(const IDual& x, const IDual& y) {
    IDual r(x.v + y.v);
    r.n = std::max(x.n, y.n);
    for (int k = 0; k < r.n; ++k) r.d[k] = x.deriv(k) + y.deriv(k);
    return r;
  }
  friend IDual operator-(const IDual& x, const IDual& y) {
    IDual r(x.v - y.v);
    r.n = std::max(x.n, y.n);
    for (int k = 0; k < r.n; ++k) r.d[k] = x.deriv(k) - y.deriv(k);
    return r;
  }
  friend IDual operator*(const IDual& x, const IDual& y) {
    IDual r(x.v * y.v);
    r.n = std::max(x.n, y.n);
    for (int k = 0; k < r.n; ++k) {
      const Interval a = k < x.n ? y.v * x.d[k] : Interval(0.0);
      const Interval b = k < y.n ? x.v * y.d[k] : Interval(0.0);
      r.d[k] = a + b;
    }
    return r;
  }
  friend IDual operator/(const IDual& x, const IDual& y) {  // throws if 0 is in y.v
    IDual r(x.v / y.v);
    r.n = std::max(x.n, y.n);
    for (int k = 0; k < r.n; ++k) r.d[k] = (x.deriv(k) - r.v * y.deriv(k)) / y.v;  // (x/y)' = (x' - (x/y) y') / y
    return r;
  }
  friend IDual sin(const IDual& x) {
    IDual r(sin(x.v));
    r.n = x.n;
    if (x.n) {
      const Interval c = cos(x.v);
      for (int k = 0; k < x.n; ++k) r.d[k] = c * x.d[k];
    }
    return r;
  }
  friend IDual cos(const IDual& x) {
    IDual r(cos(x.v));
    r.n = x.n;
    if (x.n) {
      const Interval s = -sin(x.v);
      for (int k = 0; k < x.n; ++k) r.d[k] = s * x.d[k];
    }
    return r;
  }
  friend IDual sqrt(const IDual& x) {  // throws unless x.v > 0 wherever a derivative is needed
    IDual r(sqrt(x.v));
    r.n = x.n;
    if (x.n) {
      const Interval twice = r.v + r.v;
      for (int k = 0; k < x.n; ++k) r.d[k] = x.d[k] / twice;
    }
    return r;
  }
  friend IDual sqr(const IDual& x) {
    IDual r(sqr(x.v));
    r.n = x.n;
    const Interval twice = x.v + x.v;
    for (int k = 0; k < x.n; ++k) r.d[k] = twice * x.d[k];
    return r;
  }
};

inline bool operator==(const IDual& a, const IDual& b) { return a.v == b.v && a.n == 0 && b.n == 0; }
inline bool operator!=(const IDual& a, const IDual& b) { return !(a == b); }

}  // namespace cstab

namespace Eigen {
template <>
struct NumTraits<cstab::IDual> : cstab::detail::WrappedDoubleNumTraits<cstab::IDual, 20, 40, 80> {};
}  // namespace Eigen
