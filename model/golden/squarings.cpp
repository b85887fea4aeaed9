#include "brdf/squarings.h"

#include <cmath>
#include <stdexcept>

#include "brdf/coeff.h"
#include "brdf/error_sweep.h"
#include "brdf/shading.h"

namespace brdf {

double squared_quadratic(double t, double a, int j) {
  double y = quadratic_clamped(t, a);
  for (int i = 0; i < j; ++i) y *= y;
  return y;
}

namespace {

// Points of the fit: evenly spaced in ln t^n over [ln ordinate, 0].
constexpr int kFitGrid = 1024;
constexpr int kFitIterations = 64;

// The fits of one n after another. Its storage is reused from one n to the
// next: allocated per n, the heap shrank and grew back a thousand times,
// which cost more than the arithmetic.
class Fitter {
 public:
  void set_n(int n) {
    n_ = n;
    t_.clear(), x_.clear();
    const double ln_o = std::log(kPaperOrdinate);
    for (int i = 0; i <= kFitGrid; ++i) {
      const double t = std::exp(ln_o * i / kFitGrid / n);
      t_.push_back(t);
      x_.push_back(ideal_spec(t, n));
    }
    sweep_.set_n(n);
  }

  SquaringsFit fit(int j) {
    // above(a) falls and below(a) rises with a (the curve drops at every t
    // as a grows): bisect for where they meet. When the model is already
    // below t^n everywhere at a = 0 (2^j > n), a = 0 is best.
    j_ = j;
    double a = 0.0, lo = 0.0, hi = n_ + 1.0;
    errors_at(lo, at_lo_), errors_at(hi, at_hi_);
    if (const auto [above0, below0] = maxima(at_lo_); above0 > below0) {
      for (int it = 0; it < kFitIterations && hi - lo > 1e-13 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        (step(mid) ? lo : hi) = mid;
      }
      a = 0.5 * (lo + hi);
    }
    SquaringsFit f;
    f.n = n_, f.j = j, f.a = a;
    f.errors = sweep_.errors([&](double t) { return squared_quadratic(t, a, j); });
    return f;
  }

 private:
  double error(size_t i, double a) const {
    return (squared_quadratic(t_[i], a, j_) - x_[i]) / x_[i];
  }

  void errors_at(double a, std::vector<double>& d) const {
    d.resize(t_.size());
    for (size_t i = 0; i < d.size(); ++i) d[i] = error(i, a);
  }

  // The largest error above t^n, and the largest below.
  static std::pair<double, double> maxima(const std::vector<double>& d) {
    double above = 0.0, below = 0.0;
    for (const double e : d) above = std::max(above, e), below = std::max(below, -e);
    return {above, below};
  }

  // One bisection step at mid: true when the error above t^n still exceeds
  // the one below (mid becomes the low end), false otherwise (the high end).
  //
  // The error d_i(a) at each point falls with a, and so does its rounded
  // value (every operation of squared_quadratic and of the error is monotone
  // in its one operand that depends on a). So d_i at the bracket's low end
  // bounds d_i(mid) from above, and at the high end from below: a point
  // whose bounds can reach neither running maximum is skipped. The maxima,
  // hence every step and the fitted a, are those of evaluating all points,
  // bit for bit; most points drop out once the bracket is narrow.
  bool step(double mid) {
    double above = 0.0, below = 0.0;
    d_.resize(t_.size());
    evaluated_.clear();
    const auto take = [&](size_t i) {
      const double d = d_[i] = error(i, mid);
      evaluated_.push_back(i);
      if (d > above) above = d, worst_above_ = i;
      if (-d > below) below = -d, worst_below_ = i;
    };
    // The extremes of the last step first: the running maxima then prune.
    for (const size_t i : {worst_above_, worst_below_}) take(i);
    for (size_t i = 0; i < t_.size(); ++i)
      if (at_lo_[i] >= above || -at_hi_[i] >= below) take(i);
    const bool low = above > below;
    for (const size_t i : evaluated_) (low ? at_lo_ : at_hi_)[i] = d_[i];
    return low;
  }

  int n_ = 0, j_ = 0;
  std::vector<double> t_, x_;  // x = t^n
  ErrorSweep sweep_{1.0};      // the figures of every j's fit at this n
  std::vector<double> at_lo_, at_hi_;  // d_i at the bracket's ends
  std::vector<double> d_;              // d_i(mid) where evaluated this step
  std::vector<size_t> evaluated_;
  size_t worst_above_ = 0, worst_below_ = 0;
};

}  // namespace

SquaringsFit fit_squarings(int n, int j) {
  Fitter f;
  f.set_n(n);
  return f.fit(j);
}

SquaringsFits fit_all_squarings(int k_max) {
  SquaringsFits fits(fmt::kNMax + 1);
  Fitter fitter;
  for (int n = fmt::kNMin; n <= fmt::kNMax; ++n) {
    fitter.set_n(n);
    for (int j = 0; j <= k_max; ++j) fits[n][j] = fitter.fit(j);
  }
  return fits;
}

SquaringsPlan plan_squarings(int k, const SquaringsFits& fits) {
  SquaringsPlan p;
  p.k = k;
  p.per_n.resize(fmt::kNMax + 1);
  for (int n = fmt::kNMin; n <= fmt::kNMax; ++n) {
    if (fits.at(n).at(0).n != n) continue;  // not fitted: left empty
    SquaringsFit& best = p.per_n[n];
    if (k == 0) {
      best.n = n, best.j = 0, best.a = a_of_n(n), best.errors = double_model_errors(n);
      continue;
    }
    best = fits.at(n).at(0);
    for (int j = 1; j <= k; ++j) {
      const SquaringsFit& f = fits.at(n).at(j);
      if (f.n != n) throw std::invalid_argument("plan_squarings: no fit for n, j");
      // A clear gain only: where two j are both exact (n = 2^j with a = 0 and
      // n = 2^(j+1) with a = 1 give the same outputs bit for bit), or differ
      // by the noise of the maxima, the fewer stages win.
      if (f.errors.worst_rel < best.errors.worst_rel * (1.0 - 1e-9) - 1e-9) best = f;
    }
  }
  return p;
}

std::string check_squarings_format(int k, const PromFormat& f) {
  if (k < 0 || k > kMaxSquarings)
    return "squarings: expected 0.." + std::to_string(kMaxSquarings) + ", got " + std::to_string(k);
  if (std::string why = check_prom_format(f); !why.empty()) return why;
  // The word must fit a uint32_t and leave the product of fixed.h in 64 bits.
  constexpr int kMaxWordBits = 31;
  if (squarings_word_bits(k, f) > kMaxWordBits)
    return "word_bits: " + std::to_string(f.word_bits) + " bits of a and " +
           std::to_string(squarings_j_bits(k)) + " of j exceed " + std::to_string(kMaxWordBits);
  return {};
}

uint32_t squarings_word(int k, const SquaringsFit& fit, const PromFormat& f) {
  const uint64_t a = quantize_a(fit.a, f.frac_bits);
  // A plan's a stays below a(kNMax) (j = 0 only for n <= 2 once k > 0),
  // which check_prom_format proved fits.
  if (a >> f.word_bits != 0)
    throw std::logic_error("squarings_word: a(" + std::to_string(fit.n) +
                           ") = " + std::to_string(fit.a) + " does not fit " +
                           std::to_string(f.word_bits) + " bits");
  return static_cast<uint32_t>(a) | (k == 0 ? 0u : static_cast<uint32_t>(fit.j) << f.word_bits);
}

std::vector<uint32_t> prom_table_squarings(const SquaringsPlan& plan, const PromFormat& f) {
  if (plan.k == 0) return prom_table(f);
  std::vector<uint32_t> words(fmt::kPromDepth);
  for (int addr = 0; addr < fmt::kPromDepth; ++addr) {
    const int n = prom_n_of_address(addr);
    const SquaringsFit& fit = plan.per_n.at(n);
    if (fit.n != n)
      throw std::invalid_argument("prom_table_squarings: the plan holds no fit for n = " +
                                  std::to_string(n));
    words[addr] = squarings_word(plan.k, fit, f);
  }
  return words;
}

std::vector<uint32_t> prom_table_squarings(int k, const PromFormat& f) {
  if (std::string why = check_squarings_format(k, f); !why.empty())
    throw std::invalid_argument(why);
  if (k == 0) return prom_table(f);
  return prom_table_squarings(plan_squarings(k, fit_all_squarings(k)), f);
}

}  // namespace brdf
