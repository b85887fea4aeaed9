#include "mesh.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string_view>

#include "brdf/format.h"

namespace brdf::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxCoord = 1e6;

// A bad line: thrown by the checks, caught where the file name is known.
struct BadLine {
  size_t line;
  std::string what;
};

[[noreturn]] void fail(size_t line, const std::string& what) { throw BadLine{line, what}; }

// Blanks as tinyobjloader sees them, so that both split a line alike.
bool blank(char c) { return c == ' ' || c == '\t'; }

// Splits a line at blanks into t, reused from line to line (a million-line
// file is read at the speed of its text, not of a stream per line).
void split(std::string_view line, std::vector<std::string>& t) {
  size_t n = 0, i = 0;
  for (;;) {
    while (i < line.size() && blank(line[i])) ++i;
    if (i == line.size()) break;
    const size_t from = i;
    while (i < line.size() && !blank(line[i])) ++i;
    if (n == t.size()) t.emplace_back();
    t[n++].assign(line.data() + from, i - from);
  }
  t.resize(n);
}

// A decimal number: [+-] digits [. digits] [e [+-] digits], at least one
// digit before the exponent; no "nan", "inf" or hexadecimal.
bool decimal_syntax(const std::string& s) {
  size_t i = s[0] == '+' || s[0] == '-' ? 1 : 0, digits = 0;
  for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i) ++digits;
  if (i < s.size() && s[i] == '.')
    for (++i; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i) ++digits;
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    const size_t e0 = i;
    for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i) {
    }
    if (i == e0) return false;
  }
  return i == s.size();
}

double number(const std::string& s, size_t line, const std::string& what) {
  if (!decimal_syntax(s)) fail(line, "expected a number for " + what + ", got '" + s + "'");
  const double v = std::strtod(s.c_str(), nullptr);
  if (!std::isfinite(v)) fail(line, "expected a finite number for " + what + ", got '" + s + "'");
  return v;
}

// The numbers after the keyword: one of the counts allowed.
std::vector<double> numbers(const std::vector<std::string>& t, size_t line,
                            std::initializer_list<size_t> counts, const std::string& what) {
  const size_t k = t.size() - 1;
  if (std::find(counts.begin(), counts.end(), k) == counts.end()) {
    std::string c;
    for (size_t n : counts) c += (c.empty() ? "" : " or ") + std::to_string(n);
    fail(line, "expected " + c + " numbers after '" + t[0] + "', got " + std::to_string(k));
  }
  std::vector<double> v;
  for (size_t i = 1; i < t.size(); ++i) v.push_back(number(t[i], line, what));
  return v;
}

// Calls each(line number, tokens) for every line with a statement.
template <class F>
void for_each_statement(const std::string& text, F each) {
  std::vector<std::string> t;
  size_t n = 0;
  for (size_t pos = 0; pos < text.size();) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    ++n;
    std::string_view line = std::string_view(text).substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // CRLF
    split(line, t);
    pos = end + 1;
    if (t.empty() || t[0][0] == '#') continue;
    each(n, t);
  }
}

// A message of tinyobjloader's on one line.
std::string one_line_of(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '.')) text.pop_back();
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text.empty() ? "cannot be read" : text;
}

// What the MTL check keeps of each material beyond what tinyobjloader reads.
struct MtlEntry {
  std::string ns_text = "1";  // Ns as written (tinyobjloader's default 1)
  int illum = -1;             // -1: not given
};

// Statements ignored: textures and optics the renderer does not model.
bool ignored_mtl(const std::string& k) {
  static const std::set<std::string> ignored{
      "Ka", "Ke",  "Tf",    "d",      "Tr",   "Ni",   "sharpness", "Pr",   "Pm",  "Ps",
      "Pc", "Pcr", "aniso", "anisor", "bump", "disp", "decal",     "refl", "norm"};
  return ignored.count(k) != 0 || k.rfind("map_", 0) == 0;
}

void check_mtl(const std::string& text, std::map<std::string, MtlEntry>& out) {
  MtlEntry* cur = nullptr;
  for_each_statement(text, [&](size_t line, const std::vector<std::string>& t) {
    const std::string& k = t[0];
    if (k == "newmtl") {
      if (t.size() != 2) fail(line, "expected one material name after 'newmtl'");
      if (out.count(t[1])) fail(line, "material '" + t[1] + "' defined twice");
      if (out.size() >= static_cast<size_t>(kMaxMeshMaterials))
        fail(line, "expected at most " + std::to_string(kMaxMeshMaterials) + " materials");
      cur = &out[t[1]];
      return;
    }
    if (!cur) fail(line, "expected 'newmtl' before '" + k + "'");
    if (k == "Kd" || k == "Ks") {
      for (double v : numbers(t, line, {3}, k))
        if (!(v >= 0.0 && v <= 1.0))
          fail(line, "expected colour components in [0, 1] for " + k + ", got " + t[1] + " " +
                         t[2] + " " + t[3]);
    } else if (k == "Ns") {
      numbers(t, line, {1}, "Ns");
      cur->ns_text = t[1];
    } else if (k == "illum") {
      const double v = numbers(t, line, {1}, "illum")[0];
      if (!(v >= 0 && v <= 10 && v == std::floor(v)))
        fail(line, "expected an integer 0..10 for illum, got '" + t[1] + "'");
      cur->illum = static_cast<int>(v);
    } else if (!ignored_mtl(k)) {
      fail(line, "unknown MTL statement '" + k + "'");
    }
  });
}

// What the OBJ check found: the counts, and the MTL files read.
struct ObjInfo {
  MeshLimits limits;
  int64_t v = 0, vt = 0, vn = 0, triangles = 0;
  // The coordinates as the check read them, in double: tinyobjloader's own
  // number parser is laxer (0e9999 gives it NaN), so these are the ones used.
  std::vector<double> positions, normals;
  std::map<std::string, std::string> mtl_text;  // by the name mtllib gave
  std::map<std::string, MtlEntry> materials;    // of every MTL file
};

// One index of a face corner: 1..count, or -count..-1 from the end.
void check_index(std::string_view s, int64_t count, size_t line, const char* what,
                 const char* plural) {
  const std::string_view digits = !s.empty() && s[0] == '-' ? s.substr(1) : s;
  int64_t i = 0;
  bool ok = !digits.empty() && digits.size() <= 10;
  for (size_t k = 0; ok && k < digits.size(); ++k) {
    ok = digits[k] >= '0' && digits[k] <= '9';
    i = 10 * i + (digits[k] - '0');  // at most 10 digits: no overflow
  }
  if (!ok)
    fail(line, std::string("expected an integer ") + what + " index, got '" + std::string(s) + "'");
  if (i == 0 || i > count)
    fail(line, std::string("bad ") + what + " index " + std::string(s) + ": " +
                   std::to_string(count) + " " + (count == 1 ? what : plural) + " defined so far");
}

// The corners of a face (or of a line or point, which are not drawn but
// must be as readable): v, v/vt, v//vn or v/vt/vn.
void check_corners(const std::vector<std::string>& t, size_t line, ObjInfo& info) {
  for (size_t i = 1; i < t.size(); ++i) {
    const std::string_view c = t[i];
    const size_t s1 = c.find('/');
    const size_t s2 = s1 == std::string_view::npos ? s1 : c.find('/', s1 + 1);
    check_index(c.substr(0, s1), info.v, line, "vertex", "vertices");
    if (s1 == std::string_view::npos) continue;
    const std::string_view vt = c.substr(s1 + 1, s2 == std::string_view::npos ? s2 : s2 - s1 - 1);
    if (!vt.empty()) check_index(vt, info.vt, line, "texture coordinate", "texture coordinates");
    if (s2 != std::string_view::npos)
      check_index(c.substr(s2 + 1), info.vn, line, "normal", "normals");
  }
}

void check_face(const std::vector<std::string>& t, size_t line, ObjInfo& info) {
  if (t.size() < 4)
    fail(line, "expected a face of at least 3 vertices, got " + std::to_string(t.size() - 1));
  if (t.size() - 1 > static_cast<size_t>(kMaxFaceCorners))
    fail(line, "expected a face of at most " + std::to_string(kMaxFaceCorners) +
                   " vertices (the limit), got " + std::to_string(t.size() - 1));
  check_corners(t, line, info);
  info.triangles += static_cast<int64_t>(t.size()) - 3;
  if (info.triangles > info.limits.triangles)
    fail(line, "more than " + std::to_string(info.limits.triangles) + " triangles (the limit)");
}

void check_vertex(const std::vector<std::string>& t, size_t line, ObjInfo& info) {
  const std::vector<double> x = numbers(t, line, {3, 4, 6, 7}, "a vertex");
  for (size_t i = 0; i < 3; ++i)
    if (std::fabs(x[i]) > kMaxCoord)
      fail(line, "expected a coordinate within +-1e6, got " + t[i + 1]);
  info.positions.insert(info.positions.end(), x.begin(), x.begin() + 3);
  if (++info.v > info.limits.vertices)
    fail(line, "more than " + std::to_string(info.limits.vertices) + " vertices (the limit)");
}

void check_normal(const std::vector<std::string>& t, size_t line, ObjInfo& info) {
  const std::vector<double> n = numbers(t, line, {3}, "a normal");
  for (size_t i = 0; i < 3; ++i)
    if (!(std::fabs(n[i]) <= 1e30))
      fail(line, "expected a normal component within +-1e30, got " + t[i + 1]);
  if (n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0) fail(line, "expected a non-zero normal");
  info.normals.insert(info.normals.end(), n.begin(), n.end());
  if (++info.vn > info.limits.vertices)
    fail(line, "more than " + std::to_string(info.limits.vertices) + " normals (the limit)");
}

// The MTL file named by mtllib: read and checked; its errors name it.
void read_mtllib(const std::vector<std::string>& t, size_t line, const TextReader& read,
                 ObjInfo& info, std::string& mtl_error) {
  if (t.size() != 2) fail(line, "expected one file name after 'mtllib'");
  if (info.mtl_text.count(t[1])) return;
  std::string text, why;
  if (!read(t[1], text, why)) fail(line, "mtllib " + t[1] + ": " + why);
  try {
    check_mtl(text, info.materials);
  } catch (const BadLine& b) {
    mtl_error = t[1] + ": line " + std::to_string(b.line) + ": " + b.what;
    fail(line, "");  // the OBJ's line of the mtllib
  }
  info.mtl_text[t[1]] = text;
}

bool ignored_obj(const std::string& k) {
  static const std::set<std::string> ignored{"o", "g", "s", "vp"};
  return ignored.count(k) != 0;
}

void check_obj(const std::string& text, const TextReader& read, ObjInfo& info,
               std::string& mtl_error) {
  for_each_statement(text, [&](size_t line, const std::vector<std::string>& t) {
    const std::string& k = t[0];
    if (k == "v") {
      check_vertex(t, line, info);
    } else if (k == "vn") {
      check_normal(t, line, info);
    } else if (k == "vt") {
      numbers(t, line, {1, 2, 3}, "a texture coordinate");
      ++info.vt;
    } else if (k == "f") {
      check_face(t, line, info);
    } else if (k == "l" || k == "p") {
      // Not drawn; checked since tinyobjloader reads them.
      const size_t least = k == "l" ? 2 : 1;
      if (t.size() < least + 1)
        fail(line, "expected at least " + std::to_string(least) + " vertices after '" + k + "'");
      check_corners(t, line, info);
    } else if (k == "mtllib") {
      read_mtllib(t, line, read, info, mtl_error);
    } else if (k == "usemtl") {
      if (t.size() != 2) fail(line, "expected one material name after 'usemtl'");
      if (!info.materials.count(t[1]))
        fail(line, "usemtl " + t[1] + ": no such material in the MTL files read so far");
    } else if (!ignored_obj(k)) {
      fail(line, "unknown OBJ statement '" + k + "'");
    }
  });
}

// tinyobjloader's MTL reader over the texts the check has read.
class CheckedMtlReader : public tinyobj::MaterialReader {
 public:
  explicit CheckedMtlReader(const std::map<std::string, std::string>& texts) : texts_(texts) {}
  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* index, std::string* warn, std::string* err) override {
    const auto it = texts_.find(name);
    if (it == texts_.end()) return false;
    std::istringstream in(it->second);
    tinyobj::LoadMtl(index, materials, &in, warn, err);
    return true;
  }

 private:
  const std::map<std::string, std::string>& texts_;
};

// Ns to n: rounded, clamped to 1..1000 with a warning.
int exponent(const std::string& file, const std::string& material, const std::string& ns_text,
             std::vector<std::string>& warnings) {
  const double ns = std::strtod(ns_text.c_str(), nullptr);
  const double r = std::nearbyint(ns);
  if (r >= fmt::kNMin && r <= fmt::kNMax) return static_cast<int>(r);
  const int n = r < fmt::kNMin ? fmt::kNMin : fmt::kNMax;
  warnings.push_back(file + ": material " + material + ": Ns " + ns_text + " outside " +
                     std::to_string(fmt::kNMin) + ".." + std::to_string(fmt::kNMax) +
                     ", clamped to " + std::to_string(n));
  return n;
}

std::vector<MeshMaterial> map_materials(const std::string& file,
                                        const std::vector<tinyobj::material_t>& in,
                                        const ObjInfo& info, std::vector<std::string>& warnings) {
  std::vector<MeshMaterial> out;
  for (const tinyobj::material_t& m : in) {
    // tinyobjloader adds a nameless material for an MTL file without
    // newmtl; no face can use it (usemtl names are checked).
    static const MtlEntry kNone;
    const auto it = info.materials.find(m.name);
    const MtlEntry& e = it == info.materials.end() ? kNone : it->second;
    MeshMaterial mm;
    mm.name = m.name;
    mm.diffuse = {m.diffuse[0], m.diffuse[1], m.diffuse[2]};
    mm.specular = {m.specular[0], m.specular[1], m.specular[2]};
    mm.n = exponent(file, m.name, e.ns_text, warnings);
    const bool ks_zero = mm.specular[0] == 0.0 && mm.specular[1] == 0.0 && mm.specular[2] == 0.0;
    mm.specular_term = !(e.illum == 0 || e.illum == 1 || ks_zero);
    out.push_back(mm);
  }
  return out;
}

// 3x3 matrices, row-major.
using Mat3 = std::array<double, 9>;
Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return c;
}
Vec3 apply(const Mat3& m, const Vec3& v) {
  return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
          m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
}
Mat3 rotation(const Vec3& deg) {
  const double x = deg[0] * kPi / 180, y = deg[1] * kPi / 180, z = deg[2] * kPi / 180;
  const Mat3 rx{1, 0, 0, 0, std::cos(x), -std::sin(x), 0, std::sin(x), std::cos(x)};
  const Mat3 ry{std::cos(y), 0, std::sin(y), 0, 1, 0, -std::sin(y), 0, std::cos(y)};
  const Mat3 rz{std::cos(z), -std::sin(z), 0, std::sin(z), std::cos(z), 0, 0, 0, 1};
  return mul(rz, mul(ry, rx));
}

// Positions and normals through the transform, in double, then stored as float.
void transform_into(const ObjInfo& a, const Transform& t, Mesh& m) {
  const Mat3 r = rotation(t.rotate_deg);
  m.positions.resize(a.positions.size());
  for (size_t i = 0; i + 2 < a.positions.size(); i += 3) {
    const Vec3 p = apply(r, {a.positions[i] * t.scale[0], a.positions[i + 1] * t.scale[1],
                             a.positions[i + 2] * t.scale[2]});
    for (int k = 0; k < 3; ++k) m.positions[i + k] = static_cast<float>(p[k] + t.translate[k]);
  }
  m.normals.resize(a.normals.size());
  for (size_t i = 0; i + 2 < a.normals.size(); i += 3) {
    Vec3 n = apply(r, {a.normals[i] / t.scale[0], a.normals[i + 1] / t.scale[1],
                       a.normals[i + 2] / t.scale[2]});
    // By the largest component first: a tiny normal's squares would underflow.
    const double big = std::max({std::fabs(n[0]), std::fabs(n[1]), std::fabs(n[2])});
    for (double& x : n) x /= big;
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3; ++k) m.normals[i + k] = static_cast<float>(n[k] / len);
  }
}

// The triangles of every shape; faces without a material get the default,
// appended to the materials when used.
void collect_triangles(const std::vector<tinyobj::shape_t>& shapes, Mesh& m) {
  const int32_t fallback = static_cast<int32_t>(m.materials.size());
  bool uses_fallback = false;
  for (const tinyobj::shape_t& s : shapes) {
    size_t at = 0;
    for (size_t f = 0; f < s.mesh.num_face_vertices.size(); ++f) {
      const size_t k = s.mesh.num_face_vertices[f];
      if (k == 3) {
        bool all_normals = true;
        for (size_t c = 0; c < 3; ++c) all_normals &= s.mesh.indices[at + c].normal_index >= 0;
        for (size_t c = 0; c < 3; ++c) {
          const tinyobj::index_t& i = s.mesh.indices[at + c];
          m.indices.push_back(static_cast<uint32_t>(i.vertex_index));
          m.normal_index.push_back(all_normals ? i.normal_index : -1);
        }
        const int id = f < s.mesh.material_ids.size() ? s.mesh.material_ids[f] : -1;
        uses_fallback |= id < 0;
        m.material.push_back(id < 0 ? fallback : id);
      }
      at += k;
    }
  }
  if (uses_fallback) m.materials.push_back(default_mesh_material());
}

}  // namespace

std::string folder_of(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

MeshMaterial default_mesh_material() {
  return MeshMaterial{"default", {0.7, 0.7, 0.7}, {0.3, 0.3, 0.3}, 32, true};
}

LoadedMesh parse_mesh(const std::string& obj_text, const std::string& obj_file,
                      const TextReader& read_mtl, const Transform& transform,
                      const MeshLimits& limits) {
  ObjInfo info;
  info.limits = limits;
  std::string mtl_error;
  const std::string folder = folder_of(obj_file);
  try {
    check_obj(obj_text, read_mtl, info, mtl_error);
  } catch (const BadLine& b) {
    return {std::nullopt,
            mtl_error.empty() ? obj_file + ": line " + std::to_string(b.line) + ": " + b.what
                              : folder + mtl_error + " (mtllib of " + obj_file + " line " +
                                    std::to_string(b.line) + ")",
            {}};
  }
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  std::istringstream in(obj_text);
  CheckedMtlReader reader(info.mtl_text);
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &reader, true))
    return {std::nullopt, obj_file + ": tinyobjloader: " + one_line_of(err), {}};
  LoadedMesh out;
  Mesh m;
  m.file = obj_file;
  m.materials = map_materials(obj_file, materials, info, out.warnings);
  if (attrib.vertices.size() != info.positions.size() ||
      attrib.normals.size() != info.normals.size())
    return {std::nullopt,
            obj_file + ": tinyobjloader read " + std::to_string(attrib.vertices.size() / 3) +
                " vertices and " + std::to_string(attrib.normals.size() / 3) +
                " normals, the line check " + std::to_string(info.v) + " and " +
                std::to_string(info.vn),
            {}};
  transform_into(info, transform, m);
  collect_triangles(shapes, m);
  out.mesh = std::move(m);
  return out;
}

LoadedMesh load_mesh(const std::string& path, const Transform& transform) {
  const std::string folder = folder_of(path);
  auto read = [](const std::string& file, std::string& text, std::string& why) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
      why = std::string("cannot read (") + std::strerror(errno) + ")";
      return false;
    }
    // Not a device or a pipe that never ends, nor more than the limit.
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
      why = "not a regular file";
      return false;
    }
    if (const auto bytes = std::filesystem::file_size(file, ec); !ec && bytes > kMaxMeshFileBytes) {
      why = std::to_string(bytes) + " bytes; expected at most " + std::to_string(kMaxMeshFileBytes);
      return false;
    }
    std::ostringstream os;
    os << in.rdbuf();
    text = os.str();
    return true;
  };
  std::string text, why;
  if (!read(path, text, why)) return {std::nullopt, path + ": " + why, {}};
  return parse_mesh(
      text, path,
      [&](const std::string& name, std::string& t, std::string& w) {
        return read(folder + name, t, w);
      },
      transform);
}

}  // namespace brdf::render
