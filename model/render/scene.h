// A scene for the renderer: camera, lights, materials and objects, read from
// JSON by a strict parser (docs/render.md gives the format).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "brdf/shading.h"
#include "mesh.h"

namespace brdf::render {

// Limits on what a scene may ask for, so that a typo cannot ask for
// gigabytes: every coordinate and length lies within +-kMaxCoord.
inline constexpr int kMaxImageSide = 4096;
inline constexpr int64_t kMaxFragments = int64_t{1} << 24;  // pixels x lights
inline constexpr int kMaxLights = 16;
inline constexpr int kMaxObjects = 1024;
inline constexpr int kMaxMaterials = 1024;
inline constexpr double kMaxCoord = 1e6;
inline constexpr double kMaxLightColor = 1e3;

using Rgb = Vec3;

struct Camera {
  Vec3 position, look_at, up;
  double fov_deg;  // vertical field of view
};

struct Light {
  enum class Type { kDirectional, kPoint } type;
  Vec3 direction;  // directional: the direction the light travels
  Vec3 position;   // point
  Rgb color;
};

enum class CosModel { kPhong, kBlinn };

struct Material {
  std::string name;
  Rgb diffuse, specular;
  int n;  // specular exponent, fmt::kNMin .. fmt::kNMax
  CosModel model;
  // false: no specular term (specular colour 0, or an MTL illum of 0 or 1);
  // the block is never run for this material's fragments.
  bool specular_term = true;
};

struct Object {
  enum class Type { kSphere, kPlane, kMesh } type;
  Vec3 center;  // sphere
  double radius;
  Vec3 point, normal;  // plane
  int material;        // index into Scene::materials; a mesh's first
  int mesh = -1;       // index into Scene::meshes, whose triangles name their materials
};

struct Scene {
  int width, height;
  Camera camera;
  std::vector<Light> lights;
  std::vector<Material> materials;  // in the order of their names
  std::vector<Object> objects;
  // Triangle materials index Scene::materials.
  std::vector<Mesh> meshes;
  Rgb ambient;     // optional key, multiplies each material's diffuse colour
  Rgb background;  // optional key, the colour of pixels that hit nothing
};

// The default of the optional keys.
inline constexpr Rgb kDefaultAmbient{0.05, 0.05, 0.05};
inline constexpr Rgb kDefaultBackground{0.0, 0.0, 0.0};

struct ParsedScene {
  std::optional<Scene> scene;
  std::string error;  // one line: "FILE: FIELD: what was expected", when !scene
  std::vector<std::string> warnings;  // one line each (an MTL's Ns clamped)
};

// Parses JSON text; file names the source in messages. Rejects malformed JSON,
// duplicate, unknown and missing keys, values of the wrong type or out of
// range, an unknown material or model and degenerate geometry.
// max_triangles: of all meshes together (the tests lower it).
ParsedScene parse_scene(const std::string& text, const std::string& file,
                        int64_t max_triangles = kMaxSceneTriangles);
// Reads and parses the file; mesh files are relative to its folder. A file
// ending in .obj is one mesh under an automatic camera and two lights
// (mesh_scene).
ParsedScene load_scene(const std::string& path);
// The scene of a lone OBJ file: the camera frames its bounding box, two
// default lights, 512x512.
ParsedScene mesh_scene(const std::string& obj_path);
// The same scene around a mesh already read.
Scene scene_of_mesh(Mesh mesh);

// Checks an image size (from the scene or the command line) against the
// limits with the scene's light count; empty when it is fine, else why.
std::string check_image_size(int64_t width, int64_t height, size_t lights);

}  // namespace brdf::render
