// brdf-vectors (vectors.cpp) for one build: brdf-vectors and
// brdf-vectors-k<K> differ only in these.
#pragma once

#include <string>

namespace brdf::vectors {

struct Build {
  int squarings = 0;      // the Verilated block's Squarings, 0..3
  const char* tool = "";  // the name in messages
  std::string prom;       // its committed image
};

int main(int argc, char** argv, const Build& build);

}  // namespace brdf::vectors
