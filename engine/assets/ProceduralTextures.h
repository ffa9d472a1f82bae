#pragma once
#include <memory>
#include <string>
#include <vector>

#include "render/Texture.h"

namespace td::procedural {

// Matcaps generated in code (licence-clean): images of a lit sphere, shaded on the CPU.
// Names: "clay" (warm diffuse), "porcelain" (white, sharp highlight), "bronze" (metallic,
// coloured highlight and dark rim), "toon" (three flat bands).
std::vector<std::string> matcapNames();
constexpr int kMatcapSize = 256;  // texels per side
std::shared_ptr<Texture> matcap(const std::string& name, int size = kMatcapSize);

// A tangent-space normal map (Linear): `cells` x `cells` rounded studs on a flat plate, the
// height field differentiated into normals. Also its height field as an image, for checks.
std::shared_ptr<Texture> studNormalMap(int size = 256, int cells = 4);

}  // namespace td::procedural
