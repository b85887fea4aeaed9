// brdf-image-metrics: PSNR and SSIM of one PNG image against a reference,
// as the contact sheet computes them (model/render/metrics.h,
// docs/render.md); ctest checks its figures against scikit-image.
#include <cstdio>
#include <string>

#include "brdf/cli.h"
#include "metrics.h"

namespace {

constexpr const char* kProg = "brdf-image-metrics";

// Channel 0 of the 8-bit image as values in [0, 1]: the one-channel path
// the sheet's specular term takes, data range 1.
brdf::render::Plane unit_channel(const brdf::render::Plane& p) {
  brdf::render::Plane u{p.width, p.height, 1, {}};
  for (size_t i = 0; i < p.v.size(); i += 3) u.v.push_back(p.v[i] / 255.0);
  return u;
}

int run(int argc, char** argv) {
  std::string reference, image;
  double ssim_offset = 0.0;
  brdf::cli::App app{
      "Prints the PSNR (dB) and SSIM of IMAGE against REFERENCE, both 8-bit PNG images of the "
      "same size, at least 11x11: over the RGB values (data range 255) and over the red channel "
      "as values in [0, 1] (data range 1)."};
  app.exit_codes("0 done, 2 bad usage or input.");
  app.add_option("reference", reference, "the reference PNG image")->required();
  app.add_option("image", image, "the PNG image compared with it")->required();
  app.add_option("--test-ssim-offset", ssim_offset,
                 "test only: add X to every SSIM printed (a wrong SSIM the check must catch)");
  if (const auto rc = brdf::cli::parse(app, argc, argv, kProg)) return *rc;
  std::string error;
  const brdf::render::Image8 a = brdf::render::decode_png_file(reference, error);
  const brdf::render::Image8 b = error.empty() ? brdf::render::decode_png_file(image, error) : a;
  if (!error.empty()) return brdf::cli::fail(kProg, 2, error);
  if (a.width != b.width || a.height != b.height)
    return brdf::cli::fail(kProg, 2,
                           image + ": " + std::to_string(b.width) + "x" + std::to_string(b.height) +
                               "; expected the reference's size " + std::to_string(a.width) + "x" +
                               std::to_string(a.height));
  if (a.width < 11 || a.height < 11)
    return brdf::cli::fail(kProg, 2, reference + ": expected an image of at least 11x11 pixels");
  const brdf::render::Plane pa = brdf::render::plane_of(a), pb = brdf::render::plane_of(b);
  const brdf::render::Plane ua = unit_channel(pa), ub = unit_channel(pb);
  std::printf("psnr_rgb %.10g\n", brdf::render::psnr(pa, pb, 255.0));
  std::printf("ssim_rgb %.10g\n", brdf::render::ssim(pa, pb, 255.0) + ssim_offset);
  std::printf("psnr_unit %.10g\n", brdf::render::psnr(ua, ub, 1.0));
  std::printf("ssim_unit %.10g\n", brdf::render::ssim(ua, ub, 1.0) + ssim_offset);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", kProg, e.what());
    return 2;
  }
}
