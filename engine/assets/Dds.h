#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace td {

// RGBA8 is the uncompressed case: whatever channel order the file uses, levels hold
// R,G,B,A bytes. The BC formats keep the file's blocks untouched, ready for upload.
enum class DdsFormat { RGBA8, BC1, BC1A, BC2, BC3 };

const char* ddsFormatName(DdsFormat format);

struct DdsLevel {
  int width = 0, height = 0;
  std::vector<uint8_t> data;  // RGBA8: width*height*4 bytes; BC: 4x4 blocks, rows of blocks
};

struct DdsImage {
  DdsFormat format = DdsFormat::RGBA8;
  int width = 0, height = 0;
  std::vector<DdsLevel> levels;  // levels[0] is the full size; each next one halves (min 1)
  bool compressed() const { return format != DdsFormat::RGBA8; }
};

// Parses a DDS file already in memory: FourCC DXT1/DXT3/DXT5, or 24/32-bit RGB(A) with any
// channel masks. DXT1 is BC1A when the pixel format sets DDPF_ALPHAPIXELS (as NVIDIA's
// writers do for punch-through alpha), BC1 otherwise. Cube maps, volumes and DX10 headers
// are refused. On failure returns false, leaves `out` untouched and sets `error` to
// "NAME: cause".
bool parseDds(const uint8_t* bytes, size_t size, const std::string& name, DdsImage& out,
              std::string& error);

// Reads the file, then parseDds with the path as the name.
bool loadDds(const std::string& path, DdsImage& out, std::string& error);

// For tests and tools: RGBA8 is written as 32-bit RGB with R,G,B,A byte masks, BC1/BC1A/BC2/BC3
// as FourCC DXT1/DXT1/DXT3/DXT5. Level data is written as given; parseDds checks it.
std::vector<uint8_t> encodeDds(const DdsImage& image);

}  // namespace td
