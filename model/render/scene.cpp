#include "scene.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "brdf/format.h"

namespace brdf::render {
namespace {

// ordered_json keeps the keys in the file's order, so that the first unknown
// key reported is the first in the file.
using Json = nlohmann::ordered_json;

// A bad field: where (a path such as "objects[2].radius") and what was wrong.
struct BadField {
  std::string path;
  std::string what;
};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw BadField{path, what};
}

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

std::string list_of(std::initializer_list<const char*> keys) {
  std::string s;
  for (const char* k : keys) s += std::string(s.empty() ? "" : ", ") + k;
  return s;
}

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

const char* type_name(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return "a boolean";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::object:
      return "an object";
    default:
      return "a number";
  }
}

void expect_object(const Json& j, const std::string& path) {
  if (!j.is_object()) fail(path, std::string("expected an object, got ") + type_name(j));
}

// Unknown keys are errors: a misspelt optional key must not be ignored.
void check_keys(const Json& j, const std::string& path, std::initializer_list<const char*> allowed,
                const std::string& what = "") {
  for (const auto& item : j.items()) {
    bool known = false;
    for (const char* k : allowed) known |= item.key() == k;
    if (!known)
      fail(join(path, item.key()), "unknown key" + (what.empty() ? "" : " for " + what) +
                                       " (expected " + list_of(allowed) + ")");
  }
}

const Json& require(const Json& j, const std::string& path, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) fail(join(path, key), "missing (required)");
  return *it;
}

double number(const Json& j, const std::string& path) {
  if (!j.is_number()) fail(path, std::string("expected a number, got ") + type_name(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(path, "expected a finite number");
  return v;
}

int64_t integer(const Json& j, const std::string& path) {
  if (!j.is_number_integer())
    fail(path, std::string("expected an integer, got ") + type_name(j) +
                   (j.is_number() ? " " + j.dump() : ""));
  if (j.is_number_unsigned()) {
    const uint64_t u = j.get<uint64_t>();
    return u > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())
               ? std::numeric_limits<int64_t>::max()
               : static_cast<int64_t>(u);
  }
  return j.get<int64_t>();
}

std::string text(const Json& j, const std::string& path) {
  if (!j.is_string()) fail(path, std::string("expected a string, got ") + type_name(j));
  return j.get<std::string>();
}

Vec3 vec3(const Json& j, const std::string& path, double lo, double hi, const char* range) {
  if (!j.is_array() || j.size() != 3)
    fail(path, std::string("expected an array of 3 numbers, got ") +
                   (j.is_array() ? std::to_string(j.size()) + " elements" : type_name(j)));
  Vec3 v;
  for (size_t i = 0; i < 3; ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    v[i] = number(j[i], p);
    if (!(v[i] >= lo && v[i] <= hi))
      fail(p, std::string("expected ") + range + ", got " + num(v[i]));
  }
  return v;
}

Vec3 point(const Json& j, const std::string& path) {
  return vec3(j, path, -kMaxCoord, kMaxCoord, "a coordinate within +-1e6");
}

Vec3 direction(const Json& j, const std::string& path) {
  const Vec3 v = point(j, path);
  if (v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0) fail(path, "expected a non-zero vector");
  return v;
}

Rgb unit_color(const Json& j, const std::string& path) {
  return vec3(j, path, 0.0, 1.0, "a colour component in [0, 1]");
}

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Camera parse_camera(const Json& j, const std::string& path) {
  expect_object(j, path);
  check_keys(j, path, {"position", "look_at", "up", "fov_deg"});
  Camera c;
  c.position = point(require(j, path, "position"), join(path, "position"));
  c.look_at = point(require(j, path, "look_at"), join(path, "look_at"));
  c.up = direction(require(j, path, "up"), join(path, "up"));
  c.fov_deg = number(require(j, path, "fov_deg"), join(path, "fov_deg"));
  if (!(c.fov_deg > 0.0 && c.fov_deg < 180.0))
    fail(join(path, "fov_deg"), "expected degrees in (0, 180), got " + num(c.fov_deg));
  const Vec3 forward = sub(c.look_at, c.position);
  const double f = norm(forward);
  if (!(f > 0.0)) fail(join(path, "look_at"), "expected a point other than camera.position");
  if (!(norm(cross(forward, c.up)) > 1e-9 * f * norm(c.up)))
    fail(join(path, "up"), "expected a vector not parallel to look_at - position");
  return c;
}

Light parse_light(const Json& j, const std::string& path) {
  expect_object(j, path);
  const std::string type = text(require(j, path, "type"), join(path, "type"));
  Light l{};
  if (type == "directional") {
    check_keys(j, path, {"type", "direction", "color"}, "a directional light");
    l.type = Light::Type::kDirectional;
    l.direction = direction(require(j, path, "direction"), join(path, "direction"));
  } else if (type == "point") {
    check_keys(j, path, {"type", "position", "color"}, "a point light");
    l.type = Light::Type::kPoint;
    l.position = point(require(j, path, "position"), join(path, "position"));
  } else {
    fail(join(path, "type"), "expected \"directional\" or \"point\", got " + quoted(type));
  }
  l.color = vec3(require(j, path, "color"), join(path, "color"), 0.0, kMaxLightColor,
                 "a colour component in [0, 1000]");
  return l;
}

CosModel cos_model(const Json& j, const std::string& path) {
  const std::string model = text(j, path);
  if (model == "phong") return CosModel::kPhong;
  if (model == "blinn") return CosModel::kBlinn;
  fail(path, "expected \"phong\" or \"blinn\", got " + quoted(model));
}

Material parse_material(const std::string& name, const Json& j, const std::string& path) {
  expect_object(j, path);
  check_keys(j, path, {"diffuse", "specular", "n", "model"});
  Material m;
  m.name = name;
  m.diffuse = unit_color(require(j, path, "diffuse"), join(path, "diffuse"));
  m.specular = unit_color(require(j, path, "specular"), join(path, "specular"));
  const int64_t n = integer(require(j, path, "n"), join(path, "n"));
  if (n < fmt::kNMin || n > fmt::kNMax)
    fail(join(path, "n"), "expected an integer " + std::to_string(fmt::kNMin) + ".." +
                              std::to_string(fmt::kNMax) + ", got " + std::to_string(n));
  m.n = static_cast<int>(n);
  m.model = cos_model(require(j, path, "model"), join(path, "model"));
  m.specular_term = !(m.specular[0] == 0.0 && m.specular[1] == 0.0 && m.specular[2] == 0.0);
  return m;
}

Transform parse_transform(const Json& j, const std::string& path) {
  expect_object(j, path);
  check_keys(j, path, {"translate", "scale", "rotate_deg"});
  Transform t;
  if (j.contains("translate")) t.translate = point(j["translate"], join(path, "translate"));
  if (j.contains("rotate_deg"))
    t.rotate_deg =
        vec3(j["rotate_deg"], join(path, "rotate_deg"), -360.0, 360.0, "degrees in [-360, 360]");
  if (j.contains("scale")) {
    const std::string p = join(path, "scale");
    if (j["scale"].is_number()) {
      const double k = number(j["scale"], p);
      t.scale = {k, k, k};
    } else {
      t.scale = vec3(j["scale"], p, 0.0, kMaxCoord, "a factor in (0, 1e6]");
    }
    for (double k : t.scale)
      if (!(k > 0.0 && k <= kMaxCoord)) fail(p, "expected a factor in (0, 1e6], got " + num(k));
  }
  return t;
}

// Where the scene's meshes are read from, and how many triangles they hold.
struct MeshContext {
  std::string folder;  // of the scene file
  int64_t max_triangles;
  int64_t triangles = 0;
  std::vector<std::string> warnings;
};

// The mesh's materials appended to the scene's (unless overridden), each
// with the model "models" gives it (Phong by default).
void add_mesh_materials(const Json& j, const std::string& path, Mesh& mesh, Scene& s) {
  std::map<std::string, CosModel> models;
  if (j.contains("models")) {
    const std::string mp = join(path, "models");
    expect_object(j["models"], mp);
    for (const auto& item : j["models"].items()) {
      const bool known = std::any_of(mesh.materials.begin(), mesh.materials.end(),
                                     [&](const MeshMaterial& m) { return m.name == item.key(); });
      if (!known) fail(join(mp, item.key()), "no such material in " + mesh.file);
      models[item.key()] = cos_model(item.value(), join(mp, item.key()));
    }
  }
  if (s.materials.size() + mesh.materials.size() > static_cast<size_t>(kMaxMaterials))
    fail(join(path, "file"), "expected at most " + std::to_string(kMaxMaterials) +
                                 " materials in the scene, meshes' included");
  const int32_t base = static_cast<int32_t>(s.materials.size());
  const size_t slash = mesh.file.rfind('/');
  const std::string stem = slash == std::string::npos ? mesh.file : mesh.file.substr(slash + 1);
  for (const MeshMaterial& m : mesh.materials) {
    const auto it = models.find(m.name);
    s.materials.push_back(Material{stem + "/" + m.name, m.diffuse, m.specular, m.n,
                                   it == models.end() ? CosModel::kPhong : it->second,
                                   m.specular_term});
  }
  for (int32_t& m : mesh.material) m += base;
}

Object parse_mesh_object(const Json& j, const std::string& path,
                         const std::map<std::string, int>& material_index, MeshContext& ctx,
                         Scene& s) {
  check_keys(j, path, {"type", "file", "transform", "material", "models"}, "a mesh");
  const std::string file = text(require(j, path, "file"), join(path, "file"));
  if (file.empty()) fail(join(path, "file"), "expected a file name");
  const Transform t = j.contains("transform")
                          ? parse_transform(j["transform"], join(path, "transform"))
                          : Transform{};
  LoadedMesh loaded = load_mesh(file[0] == '/' ? file : ctx.folder + file, t);
  if (!loaded.mesh) fail(join(path, "file"), loaded.error);
  Mesh& mesh = *loaded.mesh;
  for (float x : mesh.positions)
    if (!(std::fabs(x) <= kMaxCoord)) fail(join(path, "transform"), "puts a vertex outside +-1e6");
  ctx.triangles += static_cast<int64_t>(mesh.triangles());
  if (ctx.triangles > ctx.max_triangles)
    fail(join(path, "file"), "the scene's meshes hold " + std::to_string(ctx.triangles) +
                                 " triangles; expected at most " +
                                 std::to_string(ctx.max_triangles));
  Object o{};
  o.type = Object::Type::kMesh;
  if (j.contains("material")) {
    if (j.contains("models"))
      fail(join(path, "models"), "not with \"material\" (the override has its own model)");
    const std::string mat = text(j["material"], join(path, "material"));
    const auto it = material_index.find(mat);
    if (it == material_index.end()) fail(join(path, "material"), "unknown material " + quoted(mat));
    std::fill(mesh.material.begin(), mesh.material.end(), it->second);
  } else {
    for (std::string& w : loaded.warnings) ctx.warnings.push_back(std::move(w));
    add_mesh_materials(j, path, mesh, s);
  }
  o.material = mesh.material.empty() ? 0 : mesh.material[0];
  o.mesh = static_cast<int>(s.meshes.size());
  s.meshes.push_back(std::move(mesh));
  return o;
}

Object parse_object(const Json& j, const std::string& path,
                    const std::map<std::string, int>& material_index, MeshContext& ctx,
                    Scene& scene) {
  expect_object(j, path);
  const std::string type = text(require(j, path, "type"), join(path, "type"));
  if (type == "mesh") return parse_mesh_object(j, path, material_index, ctx, scene);
  Object o{};
  if (type == "sphere") {
    check_keys(j, path, {"type", "center", "radius", "material"}, "a sphere");
    o.type = Object::Type::kSphere;
    o.center = point(require(j, path, "center"), join(path, "center"));
    o.radius = number(require(j, path, "radius"), join(path, "radius"));
    if (!(o.radius > 0.0 && o.radius <= kMaxCoord))
      fail(join(path, "radius"), "expected a length in (0, 1e6], got " + num(o.radius));
  } else if (type == "plane") {
    check_keys(j, path, {"type", "point", "normal", "material"}, "a plane");
    o.type = Object::Type::kPlane;
    o.point = point(require(j, path, "point"), join(path, "point"));
    o.normal = direction(require(j, path, "normal"), join(path, "normal"));
  } else {
    fail(join(path, "type"), "expected \"sphere\", \"plane\" or \"mesh\", got " + quoted(type));
  }
  const std::string mat = text(require(j, path, "material"), join(path, "material"));
  const auto it = material_index.find(mat);
  if (it == material_index.end()) fail(join(path, "material"), "unknown material " + quoted(mat));
  o.material = it->second;
  return o;
}

Scene parse_root(const Json& root, MeshContext& meshes) {
  expect_object(root, "");
  check_keys(root, "",
             {"image", "camera", "lights", "materials", "objects", "ambient", "background"});
  Scene s;
  const Json& image = require(root, "", "image");
  expect_object(image, "image");
  check_keys(image, "image", {"width", "height"});
  const int64_t w = integer(require(image, "image", "width"), "image.width");
  const int64_t h = integer(require(image, "image", "height"), "image.height");
  s.camera = parse_camera(require(root, "", "camera"), "camera");

  const Json& lights = require(root, "", "lights");
  if (!lights.is_array())
    fail("lights", std::string("expected an array, got ") + type_name(lights));
  if (lights.size() > static_cast<size_t>(kMaxLights))
    fail("lights", "expected at most " + std::to_string(kMaxLights) + " lights, got " +
                       std::to_string(lights.size()));
  for (size_t i = 0; i < lights.size(); ++i)
    s.lights.push_back(parse_light(lights[i], "lights[" + std::to_string(i) + "]"));

  const Json& materials = require(root, "", "materials");
  if (!materials.is_object())
    fail("materials",
         std::string("expected an object (name -> material), got ") + type_name(materials));
  if (materials.size() > static_cast<size_t>(kMaxMaterials))
    fail("materials", "expected at most " + std::to_string(kMaxMaterials) + " materials");
  std::map<std::string, int> material_index;
  for (const auto& item : materials.items()) {
    if (item.key().empty()) fail("materials", "expected non-empty material names");
    material_index[item.key()] = static_cast<int>(s.materials.size());
    s.materials.push_back(parse_material(item.key(), item.value(), join("materials", item.key())));
  }

  const Json& objects = require(root, "", "objects");
  if (!objects.is_array())
    fail("objects", std::string("expected an array, got ") + type_name(objects));
  if (objects.size() > static_cast<size_t>(kMaxObjects))
    fail("objects", "expected at most " + std::to_string(kMaxObjects) + " objects");
  for (size_t i = 0; i < objects.size(); ++i)
    s.objects.push_back(
        parse_object(objects[i], "objects[" + std::to_string(i) + "]", material_index, meshes, s));

  s.ambient = root.contains("ambient") ? unit_color(root["ambient"], "ambient") : kDefaultAmbient;
  s.background = root.contains("background") ? unit_color(root["background"], "background")
                                             : kDefaultBackground;

  if (const std::string why = check_image_size(w, h, s.lights.size()); !why.empty())
    fail(w < 1 || w > kMaxImageSide ? "image.width" : "image.height", why);
  s.width = static_cast<int>(w);
  s.height = static_cast<int>(h);
  return s;
}

// Where the parser is, as a field path, for the message of a syntax error:
// one frame per open object (its current key) or array (its element index).
class PathTracker {
 public:
  bool event(nlohmann::json::parse_event_t ev, const Json& parsed) {
    using E = nlohmann::json::parse_event_t;
    switch (ev) {
      case E::object_start:
      case E::array_start:
        frames_.push_back(Frame{ev == E::array_start, {}, 0, {}});
        break;
      case E::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        // The standard leaves duplicates open and the library keeps the last:
        // a scene with two values for one field is ambiguous.
        if (!f.keys.insert(f.key).second) fail(path(), "duplicate key");
        break;
      }
      case E::value:
        value_done();
        break;
      case E::object_end:
      case E::array_end:
        frames_.pop_back();
        value_done();
        break;
    }
    return true;
  }

  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.array)
        p += "[" + std::to_string(f.count) + "]";
      else if (!f.key.empty())
        p = join(p, f.key);
    }
    return p;
  }

 private:
  // A value of the innermost frame is complete: an array moves on to its
  // next element; an object's key is no longer where the parser is, so an
  // error before the next key (a missing comma, the end of the input) is
  // not placed at it.
  void value_done() {
    if (frames_.empty()) return;
    Frame& f = frames_.back();
    if (f.array)
      ++f.count;
    else
      f.key.clear();
  }

  struct Frame {
    bool array;
    std::string key;
    size_t count;
    std::set<std::string> keys;
  };
  std::vector<Frame> frames_;
};

// The line of text's last byte (1 for an empty text): where a file cut short
// ends.
size_t last_line(const std::string& text) {
  if (text.empty()) return 1;
  return 1 + static_cast<size_t>(std::count(text.begin(), text.end() - 1, '\n'));
}

std::string where(const std::string& file, const std::string& path) {
  return path.empty() ? file + ": " : file + ": " + path + ": ";
}

// A message on one line: keys and names in it come from the file, where a
// JSON string may hold "\n"; control characters become \xNN.
std::string one_line(const std::string& message) {
  std::string out;
  for (const char c : message) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      out += c;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    }
  }
  return out;
}

}  // namespace

std::string check_image_size(int64_t width, int64_t height, size_t lights) {
  const std::string range = "1.." + std::to_string(kMaxImageSide);
  if (width < 1 || width > kMaxImageSide)
    return "expected a width of " + range + " pixels, got " + std::to_string(width);
  if (height < 1 || height > kMaxImageSide)
    return "expected a height of " + range + " pixels, got " + std::to_string(height);
  const int64_t fragments = width * height * static_cast<int64_t>(lights);
  if (fragments > kMaxFragments)
    return "width x height x lights = " + std::to_string(fragments) +
           " fragments; expected at most " + std::to_string(kMaxFragments);
  return {};
}

ParsedScene parse_scene(const std::string& text, const std::string& file, int64_t max_triangles) {
  PathTracker tracker;
  Json root;
  try {
    root = Json::parse(text, [&tracker](int, nlohmann::json::parse_event_t ev, Json& parsed) {
      return tracker.event(ev, parsed);
    });
  } catch (const BadField& b) {
    return {std::nullopt, one_line(where(file, b.path) + b.what), {}};
  } catch (const nlohmann::json::exception& e) {
    // Drop the library's "[json.exception.parse_error.101] " tag.
    std::string what = e.what();
    if (const size_t close = what.find("] ");
        what.rfind("[json.exception.", 0) == 0 && close != std::string::npos)
      what = what.substr(close + 2);
    if (e.id == 406) what += " (NaN and Inf are not numbers)";
    // Input that ends inside a value (a file cut short): the library reads
    // one byte past the end; it is placed at the file's last line, not at
    // the last key the parser saw.
    if (const auto* pe = dynamic_cast<const nlohmann::json::parse_error*>(&e);
        pe != nullptr && pe->byte > text.size())
      return {
          std::nullopt,
          one_line(file + ": line " + std::to_string(last_line(text)) +
                   ": malformed JSON: unexpected end of input" +
                   (text.empty() ? " (an empty file)" : " (cut short: a value is not complete)")),
          {}};
    return {std::nullopt, one_line(where(file, tracker.path()) + "malformed JSON: " + what), {}};
  }
  try {
    MeshContext meshes{folder_of(file), max_triangles, 0, {}};
    Scene scene = parse_root(root, meshes);
    return {std::move(scene), {}, std::move(meshes.warnings)};
  } catch (const BadField& b) {
    return {std::nullopt, one_line(where(file, b.path) + b.what), {}};
  }
}

ParsedScene load_scene(const std::string& path) {
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".obj") == 0) return mesh_scene(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) return {std::nullopt, path + ": cannot read (" + std::strerror(errno) + ")", {}};
  std::ostringstream os;
  os << in.rdbuf();
  if (in.bad()) return {std::nullopt, path + ": cannot read (" + std::strerror(errno) + ")", {}};
  return parse_scene(os.str(), path);
}

}  // namespace brdf::render

namespace brdf::render {
namespace {

// The camera on the bounding sphere of the mesh's vertices, looking at its
// centre from the front right, above; the whole sphere in view.
Camera framing_camera(const Mesh& m) {
  Vec3 lo{kMaxCoord, kMaxCoord, kMaxCoord}, hi{-kMaxCoord, -kMaxCoord, -kMaxCoord};
  for (size_t i = 0; i + 2 < m.positions.size(); i += 3)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], static_cast<double>(m.positions[i + k]));
      hi[k] = std::max(hi[k], static_cast<double>(m.positions[i + k]));
    }
  if (m.positions.empty()) lo = hi = Vec3{0.0, 0.0, 0.0};
  const Vec3 c{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  const double r = std::max(1e-3, norm(sub(hi, lo)) / 2);
  constexpr double kFov = 40.0;
  const double dist = 1.1 * r / std::sin(kFov / 2 * 3.14159265358979323846 / 180);
  const Vec3 dir{0.45, 0.35, 0.82};  // unit length within 1e-3
  const double d = dist / norm(dir);
  return Camera{{c[0] + d * dir[0], c[1] + d * dir[1], c[2] + d * dir[2]}, c, {0, 1, 0}, kFov};
}

}  // namespace

Scene scene_of_mesh(Mesh mesh) {
  Scene s;
  s.width = s.height = 512;
  s.camera = framing_camera(mesh);
  const Vec3 eye = s.camera.position;
  s.lights.push_back(Light{Light::Type::kDirectional, {-0.5, -1.0, -0.7}, {}, {0.8, 0.8, 0.78}});
  const Vec3 c = s.camera.look_at;
  s.lights.push_back(Light{Light::Type::kPoint,
                           {},
                           {c[0] + 1.2 * (eye[0] - c[0]) - (eye[2] - c[2]),
                            c[1] + 2.0 * (eye[1] - c[1]), c[2] + 1.2 * (eye[2] - c[2])},
                           {0.5, 0.52, 0.6}});
  for (const MeshMaterial& m : mesh.materials)
    s.materials.push_back(
        Material{m.name, m.diffuse, m.specular, m.n, CosModel::kPhong, m.specular_term});
  Object o{};
  o.type = Object::Type::kMesh;
  o.material = mesh.material.empty() ? 0 : mesh.material[0];
  o.mesh = 0;
  s.objects.push_back(o);
  s.meshes.push_back(std::move(mesh));
  s.ambient = kDefaultAmbient;
  s.background = kDefaultBackground;
  return s;
}

ParsedScene mesh_scene(const std::string& obj_path) {
  LoadedMesh loaded = load_mesh(obj_path, Transform{});
  if (!loaded.mesh) return {std::nullopt, one_line(loaded.error), {}};
  return {scene_of_mesh(std::move(*loaded.mesh)), {}, std::move(loaded.warnings)};
}

}  // namespace brdf::render
