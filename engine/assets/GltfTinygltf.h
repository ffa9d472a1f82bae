#pragma once
// tinygltf as every engine file includes it: the options change its class's inline defaults
// (TinyGLTF's file and image callbacks), so every translation unit must see the same ones.
// Images are never decoded by it: the glTF loader keeps their encoded bytes for the engine's
// own bounded decoder (core/Image.h) and checks external image files itself. TINYGLTF_NO_FS
// takes away tinygltf's own file callbacks, so every buffer file is read through the
// loader's (regular files, the size limit, the model's folder) and its write callback refuses.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_FS
#include <tiny_gltf.h>
