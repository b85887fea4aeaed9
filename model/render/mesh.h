// Triangle meshes from Wavefront OBJ files and their MTL materials
// (docs/render.md, "Meshes"): a strict line-by-line check that places every
// error at its file and line, then tinyobjloader reads what the check passed.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "brdf/shading.h"

namespace brdf::render {

// Limits on one OBJ file, so that a typo cannot ask for gigabytes; the scene
// as a whole holds at most kMaxSceneTriangles.
inline constexpr int64_t kMaxMeshVertices = int64_t{1} << 22;
inline constexpr int64_t kMaxMeshTriangles = int64_t{1} << 22;
inline constexpr int64_t kMaxSceneTriangles = int64_t{1} << 22;
inline constexpr int kMaxMeshMaterials = 256;
// Corners of one face: tinyobjloader splits a polygon by ear clipping, whose
// time grows with the square of its corners.
inline constexpr int kMaxFaceCorners = 64;
inline constexpr uint64_t kMaxMeshFileBytes = uint64_t{1} << 30;  // an OBJ or MTL file

// Where a mesh goes: x' = translate + Rz Ry Rx (scale * x), rotations in
// degrees about the axes (x first); normals by the inverse transpose.
struct Transform {
  Vec3 translate{0.0, 0.0, 0.0};
  Vec3 scale{1.0, 1.0, 1.0};  // each in (0, 1e6]
  Vec3 rotate_deg{0.0, 0.0, 0.0};
};

// A material of an MTL file as the renderer uses it.
struct MeshMaterial {
  std::string name;  // newmtl's name
  Vec3 diffuse, specular;
  int n;               // Ns rounded, clamped to 1..1000
  bool specular_term;  // false: illum 0 or 1, or Ks = 0
};

struct Mesh {
  std::string file;
  std::vector<float> positions;         // x, y, z per vertex, transformed
  std::vector<float> normals;           // x, y, z per normal, transformed, unit length
  std::vector<uint32_t> indices;        // 3 per triangle, into positions
  std::vector<int32_t> normal_index;    // 3 per triangle, into normals; -1: the face normal
  std::vector<int32_t> material;        // per triangle, into materials
  std::vector<MeshMaterial> materials;  // those of the MTL files; the last is kDefaultMaterial
                                        // when a face has none
  size_t triangles() const { return material.size(); }
};

// The material of faces after no usemtl (and of an OBJ without MTL).
MeshMaterial default_mesh_material();

struct LoadedMesh {
  std::optional<Mesh> mesh;
  std::string error;                  // one line "FILE: line L: what was expected", when !mesh
  std::vector<std::string> warnings;  // one line each (Ns clamped)
};

// Gives the text of a file named by mtllib (relative to the OBJ's folder);
// false and why not when it cannot.
using TextReader =
    std::function<bool(const std::string& name, std::string& text, std::string& why)>;

// The limits of one file (the tests lower them).
struct MeshLimits {
  int64_t vertices = kMaxMeshVertices;  // and as many normals
  int64_t triangles = kMaxMeshTriangles;
};

// Checks and reads OBJ text; obj_file names it in messages.
LoadedMesh parse_mesh(const std::string& obj_text, const std::string& obj_file,
                      const TextReader& read_mtl, const Transform& transform,
                      const MeshLimits& limits = {});
// The folder of a path, with its trailing '/' ("" for a bare name).
std::string folder_of(const std::string& path);

// Reads the file and its MTL files from its folder.
LoadedMesh load_mesh(const std::string& path, const Transform& transform);

}  // namespace brdf::render
