// Image quality against a reference: PSNR and SSIM (docs/render.md).
//
// SSIM is Wang, Bovik, Sheikh and Simoncelli (2004) as scikit-image's
// structural_similarity computes it with
//   gaussian_weights=True, sigma=1.5, use_sample_covariance=False,
//   K1=0.01, K2=0.03, data_range=R, channel_axis=2 (colour images):
// local means, variances and the covariance under an 11x11 Gaussian window
// (sigma 1.5, truncated at 3.5 sigma: radius 5, weights normalized to sum
// 1), population (not sample) covariance, C1 = (K1 R)^2, C2 = (K2 R)^2,
//   SSIM = (2 ux uy + C1)(2 vxy + C2) / ((ux^2 + uy^2 + C1)(vx + vy + C2)),
// averaged over the pixels at least 5 from every edge (where the window
// lies inside the image), then over the channels. ctest checks it against
// scikit-image to 1e-4.
#pragma once

#include <vector>

#include "image.h"

namespace brdf::render {

// Values of an image, row-major, channels interleaved.
struct Plane {
  int width = 0, height = 0, channels = 1;
  std::vector<double> v;
};

// The 8-bit image as values 0..255.
Plane plane_of(const Image8& image);

// 10 log10(peak^2 / MSE), the MSE over every value of every channel;
// +infinity when the planes are equal. Planes of the same shape.
double psnr(const Plane& a, const Plane& b, double peak);

// The mean SSIM above; planes of the same shape, at least 11x11.
double ssim(const Plane& a, const Plane& b, double data_range);

}  // namespace brdf::render
