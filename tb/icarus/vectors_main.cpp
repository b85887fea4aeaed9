// One brdf-vectors executable: CMake defines its k, name and image.
#include "vectors.h"

int main(int argc, char** argv) {
  return brdf::vectors::main(argc, argv,
                             {BRDF_VECTORS_SQUARINGS, BRDF_VECTORS_TOOL, BRDF_VECTORS_PROM});
}
