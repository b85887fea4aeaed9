// Meshes the project makes itself, as OBJ text (brdf-meshgen): the shipped
// mesh scenes and the benchmark's million triangles need no outside asset.
#pragma once

#include <string>
#include <vector>

namespace brdf::render {

struct MeshGenOptions {
  std::string mtllib;                  // written as "mtllib NAME" when not empty
  std::vector<std::string> materials;  // bands of faces, in order ("usemtl NAME"); none: no usemtl
  bool normals = true;                 // vertex normals (smooth shading); false: flat
};

// The unit icosahedron's faces split `subdivisions` times (20 * 4^s
// triangles), vertices on the unit sphere; bands of materials by latitude.
std::string icosphere_obj(int subdivisions, const MeshGenOptions& opt);

// A (p, q) torus knot tube: `segments` along the curve, `sides` around it
// (2 * segments * sides triangles, quads written as two); bands of
// materials along the curve.
std::string torus_knot_obj(int p, int q, int segments, int sides, const MeshGenOptions& opt);

}  // namespace brdf::render
