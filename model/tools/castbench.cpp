// brdf-castbench: the renderer's ray casting against a bare Embree loop over
// the same rays, in one run (scripts/render --bench; docs/render.md).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "bare_cast.h"
#include "brdf/cli.h"
#include "brdf/stopwatch.h"
#include "scene.h"
#include "trace.h"

namespace {

constexpr const char* kProg = "brdf-castbench";

}  // namespace

int main(int argc, char** argv) {
  std::string path;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  brdf::cli::App app{
      "Times the renderer's ray casting (Embree scene built, primary and shadow rays, the "
      "fragments) against a bare Embree loop over the same rays; the scene holds only meshes."};
  app.exit_codes("0 timed, 2 bad usage or scene.");
  app.add_option("scene", path, "scene file (JSON) or OBJ file")->required();
  brdf::cli::add_threads(app, threads, "threads for ray casting, both ways");
  if (const auto rc = brdf::cli::parse(app, argc, argv, kProg)) return *rc;
  brdf::render::ParsedScene parsed = brdf::render::load_scene(path);
  if (!parsed.scene) {
    std::fprintf(stderr, "%s: %s\n", kProg, parsed.error.c_str());
    return 2;
  }
  const brdf::render::Scene& s = *parsed.scene;
  try {
    // Best of three, the two alternating, so that neither gains from going second.
    brdf::render::BareCast bare;
    brdf::render::Casting c;
    double renderer = 1e30, yardstick = 1e30;
    for (int run = 0; run < 3; ++run) {
      const brdf::render::BareCast b = brdf::render::bare_cast(s, threads);
      if (b.build_seconds + b.ray_seconds < yardstick)
        bare = b, yardstick = b.build_seconds + b.ray_seconds;
      const auto t0 = std::chrono::steady_clock::now();
      c = brdf::render::cast(s, false, threads);
      renderer = std::min(renderer, brdf::seconds_since(t0));
    }
    std::printf(
        "bare Embree: build %.3f s, rays %.3f s (%lld primary, %lld hits, %lld shadow, "
        "%lld occluded)\n",
        bare.build_seconds, bare.ray_seconds, static_cast<long long>(bare.primary),
        static_cast<long long>(bare.hits), static_cast<long long>(bare.shadow),
        static_cast<long long>(bare.occluded));
    std::printf("renderer: ray casting %.3f s (%lld hits, %zu fragments, %lld shadowed)\n",
                renderer, static_cast<long long>(c.pixels_hit), c.fragments.size(),
                static_cast<long long>(c.shadowed));
    std::printf("ratio: %.2f x the bare loop (%.3f s); best of 3 runs each\n", renderer / yardstick,
                yardstick);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", kProg, e.what());
    return 2;
  }
  return 0;
}
