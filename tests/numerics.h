#ifndef ljcz_tests_numerics_h
#define ljcz_tests_numerics_h

/**
 * Independent numerical tools for the law tests: nothing here uses the law's
 * own potentials or root finders.
 *
 *   integrate(f, a, b, tol)    globally adaptive Gauss-Kronrod (G7/K15, QUADPACK nodes)
 *   golden_max(f, lo, hi)      golden-section search for the maximum of a unimodal f
 *   bisect(f, lo, hi)          root of a sign change, to the last bit
 *   evaluate_fresh(law, jump)  one evaluation with a virgin history
 */

#include <ljcz/laws/cohesive_law.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <stdexcept>
#include <vector>

namespace ljcz::test
{
struct Integral
{
  double       value     = 0.;
  double       error     = 0.; ///< sum of |K15 - G7| over the final intervals (a pessimistic bound)
  unsigned int intervals = 0;
};

namespace internal
{
struct Piece
{
  double a, b, value, error, magnitude; ///< magnitude: K15 of |f|, the round-off scale
  bool
  operator<(const Piece &other) const
  {
    return error < other.error;
  }
};

inline Piece
kronrod15(const std::function<double(double)> &f, const double a, const double b)
{
  // QUADPACK qk15: Kronrod nodes x_k (k = 0..7, x_7 = 0), weights; Gauss nodes are x_1, x_3, x_5,
  // x_7.
  static const double x[8]  = {0.991455371120812639206854697526329,
                               0.949107912342758524526189684047851,
                               0.864864423359769072789712788640926,
                               0.741531185599394439863864773280788,
                               0.586087235467691130294144845693013,
                               0.405845151377397166906606412076961,
                               0.207784955007898467600689403773245,
                               0.};
  static const double wk[8] = {0.022935322010529224963732008058970,
                               0.063092092629978553290700663189204,
                               0.104790010322250183839876322541518,
                               0.140653259715525918745189590510238,
                               0.169004726639267902826583426598550,
                               0.190350578064785409913256402421014,
                               0.204432940075298892414161999234649,
                               0.209482141084727828012999174891714};
  static const double wg[4] = {0.129484966168869693270611432679082,
                               0.279705391489276667901467771423780,
                               0.381830050505118944950369775488975,
                               0.417959183673469387755102040816327};
  const double        c = 0.5 * (a + b), h = 0.5 * (b - a);
  const double        fc = f(c);
  double              k = wk[7] * fc, g = wg[3] * fc, m = wk[7] * std::abs(fc);
  for (unsigned int i = 0; i < 7; ++i)
    {
      const double f1 = f(c - h * x[i]), f2 = f(c + h * x[i]);
      k += wk[i] * (f1 + f2);
      m += wk[i] * (std::abs(f1) + std::abs(f2));
      if (i % 2 == 1)
        g += wg[i / 2] * (f1 + f2);
    }
  return {a, b, k * h, std::abs((k - g) * h), m * std::abs(h)};
}
} // namespace internal

/**
 * Globally adaptive quadrature: bisect the interval with the largest error estimate
 * until the summed estimate is below `tolerance` (absolute), or until the largest
 * estimate is at round-off level (50 eps of the interval's |f| integral).
 *
 * Adaptive quadrature cannot see a feature that falls between the nodes of its initial
 * intervals (e.g. a rising branch of 1e-3 of the range next to an end: the interval then
 * looks linear and reports zero error). So the start is a uniform grid of 256 intervals,
 * each end interval graded geometrically down to 2^-50 of its width: a kink near an end is
 * resolved at any scale, elsewhere one hidden between an end and the first node of an
 * interval (0.43 % of its width) costs at most |slope jump| (1.7e-5 (b - a))^2 / 2.
 * Kinks and jumps then converge by bisection. Throws if `max_intervals` is not enough.
 */
inline Integral
integrate(const std::function<double(double)> &f,
          const double                         a,
          const double                         b,
          const double                         tolerance,
          const unsigned int                   max_intervals = 400000)
{
  std::vector<double> points;
  const unsigned int  n = 256;
  const double        w = (b - a) / n;
  for (int k = 50; k >= 1; --k)
    points.push_back(a + w * std::ldexp(1., -k));
  for (unsigned int i = 1; i < n; ++i)
    points.push_back(a + i * w);
  for (int k = 1; k <= 50; ++k)
    points.push_back(b - w * std::ldexp(1., -k));
  points.insert(points.begin(), a);
  points.push_back(b);

  std::priority_queue<internal::Piece> pieces;
  double                               total_error = 0.;
  for (unsigned int i = 0; i + 1 < points.size(); ++i)
    if (points[i + 1] != points[i])
      {
        const internal::Piece piece = internal::kronrod15(f, points[i], points[i + 1]);
        total_error += piece.error;
        pieces.push(piece);
      }
  while (total_error > tolerance)
    {
      if (pieces.size() >= max_intervals)
        throw std::runtime_error("integrate: no convergence within max_intervals");
      const internal::Piece worst = pieces.top();
      if (worst.error <= 50. * 2.2e-16 * worst.magnitude)
        break; // everything left is round-off
      const double middle = 0.5 * (worst.a + worst.b);
      if (!(middle > worst.a && middle < worst.b)) // interval at machine resolution
        break;
      pieces.pop();
      const internal::Piece left  = internal::kronrod15(f, worst.a, middle);
      const internal::Piece right = internal::kronrod15(f, middle, worst.b);
      total_error += left.error + right.error - worst.error;
      pieces.push(left);
      pieces.push(right);
    }
  Integral result;
  result.intervals = pieces.size();
  while (!pieces.empty())
    {
      result.value += pieces.top().value;
      result.error += pieces.top().error;
      pieces.pop();
    }
  return result;
}

/// Location of the maximum of a unimodal f on [lo, hi], to machine resolution of x.
inline double
golden_max(const std::function<double(double)> &f, double lo, double hi)
{
  const double ratio = 0.5 * (std::sqrt(5.) - 1.);
  double       x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
  double       f1 = f(x1), f2 = f(x2);
  for (unsigned int i = 0; i < 200 && x1 < x2; ++i)
    if (f1 < f2)
      {
        lo = x1;
        x1 = x2;
        f1 = f2;
        x2 = lo + ratio * (hi - lo);
        f2 = f(x2);
      }
    else
      {
        hi = x2;
        x2 = x1;
        f2 = f1;
        x1 = hi - ratio * (hi - lo);
        f1 = f(x1);
      }
  return f1 > f2 ? x1 : x2;
}

/// Sample f at n + 1 points, then refine the best bracket by golden section: the maximum value.
inline double
sampled_max(const std::function<double(double)> &f,
            const double                         lo,
            const double                         hi,
            const unsigned int                   n)
{
  unsigned int best       = 0;
  double       best_value = -HUGE_VAL;
  for (unsigned int i = 0; i <= n; ++i)
    {
      const double v = f(lo + (hi - lo) * i / n);
      if (v > best_value)
        {
          best_value = v;
          best       = i;
        }
    }
  const double a = lo + (hi - lo) * (best == 0 ? 0. : best - 1.) / n;
  const double b = lo + (hi - lo) * std::min<double>(best + 1., n) / n;
  return std::max(best_value, f(golden_max(f, a, b)));
}

/// Root of f on [lo, hi] where f(lo), f(hi) differ in sign, bisected until the bracket cannot
/// shrink.
inline double
bisect(const std::function<double(double)> &f, double lo, double hi)
{
  const double f_lo = f(lo), f_hi = f(hi);
  if (!(f_lo * f_hi <= 0.))
    throw std::runtime_error("bisect: no sign change in the bracket");
  const bool lo_negative = f_lo < 0.;
  while (true)
    {
      const double middle = 0.5 * (lo + hi);
      if (middle <= std::min(lo, hi) || middle >= std::max(lo, hi))
        break;
      ((f(middle) < 0.) == lo_negative ? lo : hi) = middle;
    }
  return 0.5 * (lo + hi);
}

/// One evaluation from a virgin history.
template <int dim>
inline CohesiveLaws::Response<dim>
evaluate_fresh(const CohesiveLaws::CohesiveLaw<dim> &law, const dealii::Tensor<1, dim> &jump)
{
  CohesiveLaws::PointState<dim> old, trial;
  CohesiveLaws::Response<dim>   response;
  law.evaluate(jump, old, trial, response);
  return response;
}

/// A jump with opening dn and slip magnitude s along the unit tangent direction (cos t, sin t) (3D)
/// or +1 (2D).
template <int dim>
inline dealii::Tensor<1, dim>
make_jump(const double dn, const double s, const double angle = 0.)
{
  dealii::Tensor<1, dim> jump;
  jump[0] = dn;
  if (dim == 2)
    jump[1] = s;
  else
    {
      jump[1]       = s * std::cos(angle);
      jump[dim - 1] = s * std::sin(angle);
    }
  return jump;
}
} // namespace ljcz::test

#endif
