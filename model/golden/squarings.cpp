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

struct FitGrid {
  std::vector<double> t, x;  // x = t^n
};

FitGrid fit_grid(int n) {
  FitGrid g;
  const double ln_o = std::log(kPaperOrdinate);
  for (int i = 0; i <= kFitGrid; ++i) {
    const double t = std::exp(ln_o * i / kFitGrid / n);
    g.t.push_back(t);
    g.x.push_back(ideal_spec(t, n));
  }
  return g;
}

// The largest relative error of the model above t^n, and below it.
std::pair<double, double> above_below(const FitGrid& g, double a, int j) {
  double above = 0.0, below = 0.0;
  for (size_t i = 0; i < g.t.size(); ++i) {
    const double d = (squared_quadratic(g.t[i], a, j) - g.x[i]) / g.x[i];
    above = std::max(above, d);
    below = std::max(below, -d);
  }
  return {above, below};
}

SquaringsFit fit_on(const FitGrid& g, int n, int j) {
  // above(a) falls and below(a) rises with a (the curve drops at every t as
  // a grows): bisect for where they meet. When the model is already below
  // t^n everywhere at a = 0 (2^j > n), a = 0 is best.
  double a = 0.0;
  if (const auto [above0, below0] = above_below(g, 0.0, j); above0 > below0) {
    double lo = 0.0, hi = n + 1.0;
    for (int it = 0; it < kFitIterations && hi - lo > 1e-13 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      const auto [above, below] = above_below(g, mid, j);
      (above > below ? lo : hi) = mid;
    }
    a = 0.5 * (lo + hi);
  }
  SquaringsFit f;
  f.n = n, f.j = j, f.a = a;
  f.errors = approximation_errors([&](double t) { return squared_quadratic(t, a, j); }, n);
  return f;
}

}  // namespace

SquaringsFit fit_squarings(int n, int j) { return fit_on(fit_grid(n), n, j); }

SquaringsFits fit_all_squarings(int k_max) {
  SquaringsFits fits(fmt::kNMax + 1);
  for (int n = fmt::kNMin; n <= fmt::kNMax; ++n) {
    const FitGrid g = fit_grid(n);
    for (int j = 0; j <= k_max; ++j) fits[n][j] = fit_on(g, n, j);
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
