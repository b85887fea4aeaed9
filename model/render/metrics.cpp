#include "metrics.h"

#include <array>
#include <cmath>
#include <limits>

namespace brdf::render {
namespace {

constexpr double kSigma = 1.5;
constexpr int kRadius = 5;  // int(3.5 sigma + 0.5), as scipy's truncate = 3.5
constexpr double kK1 = 0.01, kK2 = 0.03;

std::array<double, 2 * kRadius + 1> gaussian_weights() {
  std::array<double, 2 * kRadius + 1> w{};
  double sum = 0.0;
  for (int i = -kRadius; i <= kRadius; ++i) {
    w[i + kRadius] = std::exp(-0.5 * i * i / (kSigma * kSigma));
    sum += w[i + kRadius];
  }
  for (double& x : w) x /= sum;
  return w;
}

// The window's weighted mean of f(a, b) at every pixel at least kRadius from
// each edge, of channel c; row-major over that interior.
template <typename F>
std::vector<double> windowed(const Plane& a, const Plane& b, int c, F f) {
  static const auto w = gaussian_weights();
  const int iw = a.width - 2 * kRadius, ih = a.height - 2 * kRadius;
  auto at = [&](const Plane& p, int x, int y) {
    return p.v[(static_cast<size_t>(y) * p.width + x) * p.channels + c];
  };
  // Rows first, over every row; then columns, over the interior rows.
  std::vector<double> rows(static_cast<size_t>(a.height) * iw);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < iw; ++x) {
      double s = 0.0;
      for (int k = 0; k <= 2 * kRadius; ++k) s += w[k] * f(at(a, x + k, y), at(b, x + k, y));
      rows[static_cast<size_t>(y) * iw + x] = s;
    }
  std::vector<double> out(static_cast<size_t>(ih) * iw);
  for (int y = 0; y < ih; ++y)
    for (int x = 0; x < iw; ++x) {
      double s = 0.0;
      for (int k = 0; k <= 2 * kRadius; ++k) s += w[k] * rows[static_cast<size_t>(y + k) * iw + x];
      out[static_cast<size_t>(y) * iw + x] = s;
    }
  return out;
}

double ssim_channel(const Plane& a, const Plane& b, int c, double data_range) {
  const auto ux = windowed(a, b, c, [](double x, double) { return x; });
  const auto uy = windowed(a, b, c, [](double, double y) { return y; });
  const auto uxx = windowed(a, b, c, [](double x, double) { return x * x; });
  const auto uyy = windowed(a, b, c, [](double, double y) { return y * y; });
  const auto uxy = windowed(a, b, c, [](double x, double y) { return x * y; });
  const double c1 = (kK1 * data_range) * (kK1 * data_range);
  const double c2 = (kK2 * data_range) * (kK2 * data_range);
  double sum = 0.0;
  for (size_t i = 0; i < ux.size(); ++i) {
    const double vx = uxx[i] - ux[i] * ux[i], vy = uyy[i] - uy[i] * uy[i];
    const double vxy = uxy[i] - ux[i] * uy[i];
    sum += (2 * ux[i] * uy[i] + c1) * (2 * vxy + c2) /
           ((ux[i] * ux[i] + uy[i] * uy[i] + c1) * (vx + vy + c2));
  }
  return sum / static_cast<double>(ux.size());
}

}  // namespace

Plane plane_of(const Image8& image) {
  Plane p{image.width, image.height, 3, std::vector<double>(image.rgb.begin(), image.rgb.end())};
  return p;
}

double psnr(const Plane& a, const Plane& b, double peak) {
  double se = 0.0;
  for (size_t i = 0; i < a.v.size(); ++i) se += (a.v[i] - b.v[i]) * (a.v[i] - b.v[i]);
  if (se == 0.0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(peak * peak / (se / static_cast<double>(a.v.size())));
}

double ssim(const Plane& a, const Plane& b, double data_range) {
  double sum = 0.0;
  for (int c = 0; c < a.channels; ++c) sum += ssim_channel(a, b, c, data_range);
  return sum / a.channels;
}

}  // namespace brdf::render
