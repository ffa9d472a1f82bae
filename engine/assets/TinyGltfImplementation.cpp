// The single translation unit that instantiates tinygltf (a header-only dependency), with the
// options of GltfTinygltf.h. The engine never calls tinygltf's writers (WriteGltfSceneTo*),
// which in 2.7 still name std::ofstream under TINYGLTF_NO_FS: hence <fstream> here.
#include <fstream>

#define TINYGLTF_IMPLEMENTATION
#include "GltfTinygltf.h"
