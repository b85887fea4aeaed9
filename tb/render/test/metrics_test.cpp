// The sheet's metrics (model/render/metrics.h) on cases worked by hand;
// render.ssim_agrees_with_skimage checks SSIM on real images.
#include "metrics.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

namespace br = brdf::render;

TEST_CASE("PSNR of a case computed by hand", "[metrics]") {
  // One value of four off by 16: MSE = 16^2 / 4 = 64, so
  // PSNR = 10 log10(255^2 / 64) = 10 log10(1016.015625) = 30.069004 dB.
  const br::Plane a{2, 2, 1, {0, 0, 0, 0}}, b{2, 2, 1, {0, 0, 0, 16}};
  CHECK(br::psnr(a, b, 255.0) == Approx(30.069004).margin(1e-6));
  // Peak 1, every value 0.1 off: MSE 0.01, PSNR 20 dB.
  const br::Plane c{1, 2, 3, {0, 0, 0, 0, 0, 0}}, d{1, 2, 3, {0.1, 0.1, 0.1, 0.1, 0.1, 0.1}};
  CHECK(br::psnr(c, d, 1.0) == Approx(20.0).margin(1e-9));
  CHECK(std::isinf(br::psnr(a, a, 255.0)));
}

TEST_CASE("SSIM of constant images, computed by hand", "[metrics]") {
  // Constant planes: every variance and covariance is 0, so the contrast and
  // structure factor is C2 / C2 = 1 and SSIM = (2 x y + C1) / (x^2 + y^2 + C1)
  // with C1 = (0.01 * 255)^2 = 6.5025: 24006.5025 / 24406.5025 = 0.983611.
  const br::Plane x{12, 11, 1, std::vector<double>(12 * 11, 100.0)};
  const br::Plane y{12, 11, 1, std::vector<double>(12 * 11, 120.0)};
  CHECK(br::ssim(x, y, 255.0) == Approx(0.983611).margin(1e-6));
  CHECK(br::ssim(x, x, 255.0) == 1.0);
  // A ramp against its mirror image (data range 15): the covariance is
  // negative, and so is SSIM.
  br::Plane ramp{16, 16, 1, {}}, neg = ramp;
  for (int i = 0; i < 256; ++i) {
    ramp.v.push_back(i % 16);
    neg.v.push_back(15 - i % 16);
  }
  CHECK(br::ssim(ramp, neg, 15.0) < 0.0);
}
