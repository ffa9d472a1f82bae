// The glTF target waits for the glTF loader: it is listed so the set of targets already
// names every format the engine will read. Once the loader exists, this fuzzes it (seeds in
// corpus/gltf/); until then a run says so and ends cleanly.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::fprintf(stderr, "gltf: waits for the glTF loader (nothing to fuzz yet)\n");
  std::exit(0);
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }
