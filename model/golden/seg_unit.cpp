#include "brdf/seg_unit.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace brdf::seg {

namespace {

// The fit's grid on each segment and its exchange limit.
constexpr int kGrid = 1024;
constexpr int kMaxExchanges = 64;

// A set's representative n: itself below kExactSets, else the harmonic
// middle of its group, where t^n = (1 - u/n)^n is nearest, in u, to both
// of the group's ends.
double representative_n(int set) {
  const NRange r = n_range(set);
  return set < kExactSets ? r.lo : 2.0 / (1.0 / r.lo + 1.0 / r.hi);
}
double target(double n, double u) { return u >= n ? 0.0 : std::pow(1.0 - u / n, n); }

// Solves m x = rhs in place, Gaussian elimination with partial pivoting.
template <int N>
std::array<double, N> solve(std::array<std::array<double, N>, N> m, std::array<double, N> rhs) {
  for (int col = 0; col < N; ++col) {
    int pivot = col;
    for (int r = col + 1; r < N; ++r)
      if (std::fabs(m[r][col]) > std::fabs(m[pivot][col])) pivot = r;
    std::swap(m[col], m[pivot]);
    std::swap(rhs[col], rhs[pivot]);
    for (int r = col + 1; r < N; ++r) {
      const double f = m[r][col] / m[col][col];
      for (int c = col; c < N; ++c) m[r][c] -= f * m[col][c];
      rhs[r] -= f * rhs[col];
    }
  }
  std::array<double, N> x{};
  for (int r = N - 1; r >= 0; --r) {
    double acc = rhs[r];
    for (int c = r + 1; c < N; ++c) acc -= m[r][c] * x[c];
    x[r] = acc / m[r][r];
  }
  return x;
}

// Remez's exchange on a grid: the M basis functions' combination nearest,
// in weighted minimax, to g on [0, h]. Returns the M coefficients and |E|.
// pinned: every basis function is 0 at v = 0, and so is the error there,
// which then is no reference point.
template <int M, class Basis, class G, class W>
std::pair<std::array<double, M>, double> remez(double h, bool pinned, Basis basis, G g, W w) {
  constexpr int R = M + 1;  // reference points
  auto at = [h](int i) { return h * i / kGrid; };
  std::array<int, R> ref{};
  for (int k = 0; k < R; ++k) {  // Chebyshev extrema on [0, h], or on (0, h]
    const double angle = pinned ? M_PI * (k + 1) / R : M_PI * k / M;
    ref[k] = static_cast<int>(std::lround(kGrid * (1 - std::cos(angle)) / 2));
  }
  std::array<double, M> coef{};
  double e = 0;
  for (int iter = 0; iter < kMaxExchanges; ++iter) {
    std::array<std::array<double, R>, R> m{};
    std::array<double, R> rhs{};
    for (int k = 0; k < R; ++k) {
      const double v = at(ref[k]);
      const std::array<double, M> b = basis(v);
      for (int j = 0; j < M; ++j) m[k][j] = b[j];
      m[k][M] = (k % 2 ? -1.0 : 1.0) / w(v);
      rhs[k] = g(v);
    }
    const std::array<double, R> x = solve<R>(m, rhs);
    for (int j = 0; j < M; ++j) coef[j] = x[j];
    e = std::fabs(x[M]);
    auto err = [&](int i) {
      const double v = at(i);
      const std::array<double, M> b = basis(v);
      double p = 0;
      for (int j = 0; j < M; ++j) p += coef[j] * b[j];
      return w(v) * (g(v) - p);
    };
    int worst = 0;
    for (int i = 1; i <= kGrid; ++i)
      if (std::fabs(err(i)) > std::fabs(err(worst))) worst = i;
    const double ew = err(worst);
    if (std::fabs(ew) <= e * (1 + 1e-9) + 1e-15) break;
    auto same = [&](int k) { return (err(ref[k]) >= 0) == (ew >= 0); };
    if (worst < ref[0]) {
      if (same(0)) {
        ref[0] = worst;
      } else {
        for (int k = R - 1; k > 0; --k) ref[k] = ref[k - 1];
        ref[0] = worst;
      }
    } else if (worst > ref[R - 1]) {
      if (same(R - 1)) {
        ref[R - 1] = worst;
      } else {
        for (int k = 0; k < R - 1; ++k) ref[k] = ref[k + 1];
        ref[R - 1] = worst;
      }
    } else {
      int k = 0;
      while (!(ref[k] <= worst && worst <= ref[k + 1])) ++k;
      if (same(k))
        ref[k] = worst;
      else
        ref[k + 1] = worst;
    }
  }
  return {coef, e};
}

// The largest v that segment seg of set reaches: the segment's own end, or
// below it where the set's largest n ends (u <= n).
uint32_t v_max(int set, int seg) {
  const uint32_t lo = kBoundaries[seg] << kBoundaryShift;
  const uint32_t end = (kBoundaries[seg + 1] << kBoundaryShift) - 1;
  const uint32_t x_max = static_cast<uint32_t>(n_range(set).hi) * (fmt::kCosOne - 1);
  return (std::min(end, x_max) - lo) >> kVShift;
}
bool reached(int set, int seg) {
  return set > 0 && static_cast<uint64_t>(n_range(set).hi) * (fmt::kCosOne - 1) >=
                        uint64_t{kBoundaries[seg]} << kBoundaryShift;
}
// P(v) of mul2_stage before its rounding, in units of 2^-46.
int64_t p_at(const Coeffs& k, uint32_t v) {
  const int64_t qm = (int64_t{k.bm} << kBShift) - int64_t{k.a} * v;
  return (int64_t{k.c} << kCShift) - qm * v;
}
uint32_t quantize(double value, int frac, int bits) {
  const double q = std::nearbyint(std::ldexp(value, frac));
  return static_cast<uint32_t>(std::clamp(q, 0.0, static_cast<double>(mask(bits))));
}

}  // namespace

NRange n_range(int set) {
  NRange r;
  if (set <= 0) return r;
  r.lo = fmt::kNMax + 1;
  r.hi = 0;
  for (int n = fmt::kNMin; n <= fmt::kNMax; ++n)
    if (static_cast<int>(set_of(static_cast<uint32_t>(n))) == set) {
      r.lo = std::min(r.lo, n);
      r.hi = std::max(r.hi, n);
    }
  return r;
}

RealFit fit_segment(int set, int seg) {
  RealFit f;
  if (!reached(set, seg)) return f;
  f.used = true;
  const double n = representative_n(set);
  const double u0 = boundary_u(seg);
  const double h = std::min(boundary_u(seg + 1), static_cast<double>(n_range(set).hi)) - u0;
  // Segment 0: p(0) = 1 exactly, and relative (weight 1 / t^n); the others
  // absolute. When the minimax quadratic turns up before the segment's end,
  // its vertex is put at the end (bm = 2 a h) and the rest fitted again.
  const bool pinned = seg == 0;
  auto g = [n, u0, pinned](double v) { return target(n, u0 + v) - (pinned ? 1.0 : 0.0); };
  auto w = [n, pinned](double v) { return pinned ? 1.0 / std::max(target(n, v), 1e-6) : 1.0; };
  if (pinned) {
    const auto [coef, e] =
        remez<2>(h, true, [](double v) { return std::array<double, 2>{-v, v * v}; }, g, w);
    f = {coef[1], coef[0], 1.0, e, true};
  } else {
    const auto [coef, e] = remez<3>(
        h, false, [](double v) { return std::array<double, 3>{1.0, -v, v * v}; }, g, w);
    f = {coef[2], coef[1], coef[0], e, true};
  }
  if (2 * f.a * h > f.bm) {
    auto vertex_at_end = [h](double v) { return v * v - 2 * h * v; };
    if (pinned) {
      const auto [coef, e] = remez<1>(
          h, true, [&](double v) { return std::array<double, 1>{vertex_at_end(v)}; }, g, w);
      f = {coef[0], 2 * coef[0] * h, 1.0, e, true};
    } else {
      const auto [coef, e] = remez<2>(
          h, false, [&](double v) { return std::array<double, 2>{1.0, vertex_at_end(v)}; }, g, w);
      f = {coef[1], 2 * coef[1] * h, coef[0], e, true};
    }
  }
  return f;
}

std::vector<uint64_t> seg_table() {
  std::vector<uint64_t> table(kPromDepth, 0);
  for (int set = 1; set < kSets; ++set) {
    Coeffs prev;
    for (int seg = 0; seg < kSegments; ++seg) {
      const RealFit f = fit_segment(set, seg);
      if (!f.used) break;
      Coeffs k{quantize(f.a, kAFrac, kABits), quantize(f.bm, kBFrac, kBBits),
               quantize(f.c, kCFrac, kCBits)};
      // Non-increasing over the segment: A (2 vmax - 1) <= Bm << 13.
      const uint64_t slope = uint64_t{k.a} * (2 * uint64_t{v_max(set, seg)} - 1);
      if (slope > uint64_t{k.bm} << kBShift)
        k.bm = static_cast<uint32_t>((slope + (uint64_t{1} << kBShift) - 1) >> kBShift);
      // No higher than the previous segment's end.
      if (seg > 0) {
        const int64_t end = p_at(prev, v_max(set, seg - 1)) >> kCShift;
        k.c = static_cast<uint32_t>(std::clamp<int64_t>(end, 0, k.c));
      }
      table[static_cast<size_t>(set << kSegBits | seg)] = pack(k);
      prev = k;
    }
  }
  return table;
}

std::string check_seg_table(const std::vector<uint64_t>& table) {
  if (table.size() != static_cast<size_t>(kPromDepth))
    return "the table has " + std::to_string(table.size()) + " words; expected " +
           std::to_string(kPromDepth);
  for (int set = 1; set < kSets; ++set)
    for (int seg = 0; seg < kSegments && reached(set, seg); ++seg) {
      const std::string where = "set " + std::to_string(set) + " segment " + std::to_string(seg);
      const Coeffs k = unpack(table[static_cast<size_t>(set << kSegBits | seg)]);
      const uint32_t vm = v_max(set, seg);
      if (vm > 0 && uint64_t{k.a} * (2 * uint64_t{vm} - 1) > uint64_t{k.bm} << kBShift)
        return where + ": increases within the segment (A (2 vmax - 1) > Bm << 13)";
      if (seg > 0) {
        const Coeffs prev = unpack(table[static_cast<size_t>(set << kSegBits | (seg - 1))]);
        if ((int64_t{k.c} << kCShift) > std::max<int64_t>(p_at(prev, v_max(set, seg - 1)), 0))
          return where + ": starts above the previous segment's end";
      }
    }
  return "";
}

double seg_real(const std::vector<uint64_t>& table, int n, double t) {
  if (t >= 1.0) return 1.0;
  if (t <= 0.0) return 0.0;
  const double u = n * (1.0 - t);
  if (u >= boundary_u(kSegments)) return 0.0;
  int seg = 0;
  while (seg + 1 < kSegments && u >= boundary_u(seg + 1)) ++seg;
  const double v = u - boundary_u(seg);
  const Coeffs k =
      unpack(table[static_cast<size_t>(set_of(static_cast<uint32_t>(n)) << kSegBits | seg)]);
  const double p = std::ldexp(k.c, -kCFrac) - std::ldexp(k.bm, -kBFrac) * v +
                   std::ldexp(k.a, -kAFrac) * v * v;
  return std::clamp(p, 0.0, 1.0);
}

}  // namespace brdf::seg
