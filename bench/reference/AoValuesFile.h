#pragma once
// AO as values on disk, for measurements made outside this process (the report's browser
// AO, tools/report/web/): each camera's reference is traced once, kept, and every picture is
// compared against it with compareAoValues, the code the native ao section uses.
//   reference values file: "TDAOVAL1", uint32 width, uint32 height, float32 ao[width*height]
//                          (row 0 = top), uint8 hit[width*height]; little-endian
//   AO picture (raw):      float32 ao[width*height], row 0 = top, little-endian
#include <string>
#include <vector>

#include "reference/AoReference.h"

namespace td {

bool writeAoValues(const std::string& path, const AoReferenceImage& reference, std::string& error);
bool readAoValues(const std::string& path, AoReferenceImage& out, std::string& error);
// Exactly `count` floats, or false naming the file and what it holds.
bool readAoPicture(const std::string& path, size_t count, std::vector<float>& out, std::string& error);

}  // namespace td
