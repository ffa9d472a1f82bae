#include "Dds.h"
#include "core/ErrorId.h"
#include "core/MappedFile.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace td {

namespace {

// Layout and flag values from Microsoft's DDS_HEADER and DDS_PIXELFORMAT documentation.
// Every field is a little-endian uint32; offsets are from the start of the file.
constexpr size_t kMagicSize = 4;
constexpr uint32_t kHeaderSize = 124;
constexpr uint32_t kPixelFormatSize = 32;
constexpr size_t kDataOffset = kMagicSize + kHeaderSize;

constexpr size_t kOffSize = 4, kOffFlags = 8, kOffHeight = 12, kOffWidth = 16, kOffPitch = 20,
                 kOffMipCount = 28, kOffPf = 76, kOffCaps = 108, kOffCaps2 = 112;
constexpr size_t kOffPfSize = kOffPf, kOffPfFlags = kOffPf + 4, kOffPfFourCC = kOffPf + 8,
                 kOffPfBitCount = kOffPf + 12, kOffPfMasks = kOffPf + 16;

constexpr uint32_t DDSD_CAPS = 0x1, DDSD_HEIGHT = 0x2, DDSD_WIDTH = 0x4, DDSD_PITCH = 0x8,
                   DDSD_PIXELFORMAT = 0x1000, DDSD_MIPMAPCOUNT = 0x20000,
                   DDSD_LINEARSIZE = 0x80000;
constexpr uint32_t DDPF_ALPHAPIXELS = 0x1, DDPF_FOURCC = 0x4, DDPF_RGB = 0x40;
constexpr uint32_t DDSCAPS_COMPLEX = 0x8, DDSCAPS_TEXTURE = 0x1000, DDSCAPS_MIPMAP = 0x400000;
constexpr uint32_t DDSCAPS2_CUBEMAP = 0x200, DDSCAPS2_VOLUME = 0x200000;

// The largest 2D texture any target we build for is required to accept (image.side, 16384 by
// default); anything larger is far more likely a corrupt header than a real texture, and
// would cost gigabytes.
uint32_t maxDimension() { return uint32_t(std::min<int64_t>(inputLimits().imageSide, UINT32_MAX)); }

constexpr uint32_t fourCC(char a, char b, char c, char d) {
  return uint32_t(uint8_t(a)) | uint32_t(uint8_t(b)) << 8 | uint32_t(uint8_t(c)) << 16 |
         uint32_t(uint8_t(d)) << 24;
}
constexpr uint32_t kMagic = fourCC('D', 'D', 'S', ' ');
constexpr uint32_t kDXT1 = fourCC('D', 'X', 'T', '1'), kDXT3 = fourCC('D', 'X', 'T', '3'),
                   kDXT5 = fourCC('D', 'X', 'T', '5'), kDX10 = fourCC('D', 'X', '1', '0');

uint32_t readU32(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

void writeU32(std::vector<uint8_t>& out, size_t offset, uint32_t value) {
  for (int i = 0; i < 4; ++i) out[offset + i] = uint8_t(value >> (8 * i));
}

std::string hex32(uint32_t value) {
  char text[11];
  std::snprintf(text, sizeof text, "0x%08x", value);
  return text;
}

// FourCCs are usually ASCII, but legacy writers store D3DFORMAT numbers there (113 for
// RGBA16F), so unprintable bytes are escaped rather than dropped.
std::string fourCCText(uint32_t code) {
  std::string text = "'";
  for (int i = 0; i < 4; ++i) {
    const uint8_t c = uint8_t(code >> (8 * i));
    if (c >= 0x20 && c < 0x7f) {
      text += char(c);
    } else {
      char esc[5];
      std::snprintf(esc, sizeof esc, "\\x%02x", c);
      text += esc;
    }
  }
  return text + "' (" + hex32(code) + ")";
}

struct PixelFormat {
  uint32_t size, flags, fourCC, bitCount;
  uint32_t masks[4];  // R, G, B, A
};

struct Header {
  uint32_t size, flags, height, width, pitch, mipCount, caps2;
  PixelFormat pf;
};

Header readHeader(const uint8_t* file) {
  Header h{};
  h.size = readU32(file + kOffSize);
  h.flags = readU32(file + kOffFlags);
  h.height = readU32(file + kOffHeight);
  h.width = readU32(file + kOffWidth);
  h.pitch = readU32(file + kOffPitch);
  h.mipCount = readU32(file + kOffMipCount);
  h.caps2 = readU32(file + kOffCaps2);
  h.pf.size = readU32(file + kOffPfSize);
  h.pf.flags = readU32(file + kOffPfFlags);
  h.pf.fourCC = readU32(file + kOffPfFourCC);
  h.pf.bitCount = readU32(file + kOffPfBitCount);
  for (int i = 0; i < 4; ++i) h.pf.masks[i] = readU32(file + kOffPfMasks + 4 * i);
  return h;
}

// Where one channel sits in an uncompressed pixel, and how to widen or narrow it to 8 bits.
struct Channel {
  uint32_t mask = 0;
  int shift = 0;
  uint64_t maxValue = 0;  // 0: the channel is absent and reads as 255
};

// How the file stores what we hand out, fixed once per file.
struct SourceLayout {
  DdsFormat format = DdsFormat::RGBA8;
  uint32_t bytesPerPixel = 0;  // uncompressed only
  Channel channels[4];         // R, G, B, A; uncompressed only
};

uint32_t blockBytes(DdsFormat format) {
  return format == DdsFormat::BC1 || format == DdsFormat::BC1A ? 8 : 16;
}

// Bytes one level occupies in the file, in uint64 so 16384^2 * 4 cannot wrap.
uint64_t fileLevelBytes(const SourceLayout& layout, uint32_t w, uint32_t h) {
  if (layout.format == DdsFormat::RGBA8) return uint64_t(w) * h * layout.bytesPerPixel;
  const uint64_t blocksX = std::max<uint64_t>(1, (uint64_t(w) + 3) / 4);
  const uint64_t blocksY = std::max<uint64_t>(1, (uint64_t(h) + 3) / 4);
  return blocksX * blocksY * blockBytes(layout.format);
}

bool makeChannel(uint32_t mask, uint32_t bitCount, const char* name, Channel& out,
                 std::string& cause) {
  out = Channel{};
  if (mask == 0) return true;
  if (bitCount < 32 && (mask >> bitCount) != 0) {
    cause = std::string(name) + " mask " + hex32(mask) + " does not fit in " +
            std::to_string(bitCount) + " bits per pixel";
    return false;
  }
  int shift = 0;
  while (((mask >> shift) & 1) == 0) ++shift;
  const uint32_t bits = mask >> shift;
  // A gap in the mask has no meaning as a channel value; refuse rather than guess.
  if ((bits & (bits + 1)) != 0) {
    cause = std::string(name) + " mask " + hex32(mask) + " is not contiguous";
    return false;
  }
  out = Channel{mask, shift, bits};
  return true;
}

bool uncompressedLayout(const PixelFormat& pf, SourceLayout& out, std::string& cause) {
  if (pf.bitCount != 32 && pf.bitCount != 24) {
    cause = withErrorId(ErrorId::DdsUnsupported, "unsupported bit count " + std::to_string(pf.bitCount) +
            " for uncompressed RGB (supported: 24, 32)");
    return false;
  }
  const uint32_t alphaMask = (pf.flags & DDPF_ALPHAPIXELS) ? pf.masks[3] : 0;
  const uint32_t masks[4] = {pf.masks[0], pf.masks[1], pf.masks[2], alphaMask};
  if (masks[0] == 0 || masks[1] == 0 || masks[2] == 0) {
    cause = "uncompressed RGB with a zero R, G or B mask (" + hex32(masks[0]) + ", " +
            hex32(masks[1]) + ", " + hex32(masks[2]) + ")";
    return false;
  }
  const char* names[4] = {"R", "G", "B", "A"};
  uint32_t seen = 0;
  for (int i = 0; i < 4; ++i) {
    if (!makeChannel(masks[i], pf.bitCount, names[i], out.channels[i], cause)) return false;
    if (seen & masks[i]) {
      cause = std::string(names[i]) + " mask " + hex32(masks[i]) + " overlaps another channel";
      return false;
    }
    seen |= masks[i];
  }
  out.format = DdsFormat::RGBA8;
  out.bytesPerPixel = pf.bitCount / 8;
  return true;
}

bool compressedLayout(const PixelFormat& pf, SourceLayout& out, std::string& cause) {
  switch (pf.fourCC) {
    case kDXT1:
      out.format = (pf.flags & DDPF_ALPHAPIXELS) ? DdsFormat::BC1A : DdsFormat::BC1;
      return true;
    case kDXT3: out.format = DdsFormat::BC2; return true;
    case kDXT5: out.format = DdsFormat::BC3; return true;
    case kDX10:
      cause = withErrorId(ErrorId::DdsUnsupported, "the DX10 extended header (FourCC 'DX10') is not supported");
      return false;
    default:
      cause = withErrorId(ErrorId::DdsUnsupported, "unknown FourCC " + fourCCText(pf.fourCC) + " (supported: DXT1, DXT3, DXT5)");
      return false;
  }
}

bool sourceLayout(const PixelFormat& pf, SourceLayout& out, std::string& cause) {
  // DDPF_FOURCC wins when both are set: the FourCC is what says how to read the blocks.
  if (pf.flags & DDPF_FOURCC) return compressedLayout(pf, out, cause);
  if (pf.flags & DDPF_RGB) return uncompressedLayout(pf, out, cause);
  cause = withErrorId(ErrorId::DdsUnsupported, "unsupported pixel format flags " + hex32(pf.flags) +
          " (neither DDPF_FOURCC nor DDPF_RGB: luminance, alpha-only and YUV are not supported)");
  return false;
}

bool checkHeader(const Header& h, std::string& cause) {
  if (h.size != kHeaderSize) {
    cause = "bad header size " + std::to_string(h.size) + " (must be 124)";
    return false;
  }
  if (h.pf.size != kPixelFormatSize) {
    cause = "bad pixel format size " + std::to_string(h.pf.size) + " (must be 32)";
    return false;
  }
  if (h.width == 0 || h.height == 0 || h.width > maxDimension() || h.height > maxDimension()) {
    cause = "size " + std::to_string(h.width) + "x" + std::to_string(h.height) + " is outside 1.." +
            std::to_string(maxDimension()) + " (image.side)";
    return false;
  }
  if (h.caps2 & DDSCAPS2_CUBEMAP) {
    cause = withErrorId(ErrorId::DdsUnsupported, "cube maps are not supported (DDSCAPS2_CUBEMAP is set)");
    return false;
  }
  if (h.caps2 & DDSCAPS2_VOLUME) {
    cause = withErrorId(ErrorId::DdsUnsupported, "volume textures are not supported (DDSCAPS2_VOLUME is set)");
    return false;
  }
  return true;
}

int fullChainLength(uint32_t width, uint32_t height) {
  int levels = 1;
  for (uint32_t size = std::max(width, height); size > 1; size /= 2) ++levels;
  return levels;
}

bool levelCount(const Header& h, int& out, std::string& cause) {
  // Writers commonly set the flag with a count of 0 for a single level.
  const uint32_t count = (h.flags & DDSD_MIPMAPCOUNT) ? std::max<uint32_t>(1, h.mipCount) : 1;
  const int chain = fullChainLength(h.width, h.height);
  if (count > uint32_t(chain)) {
    cause = "mip count " + std::to_string(count) + " exceeds the full chain of " +
            std::to_string(chain) + " levels for " + std::to_string(h.width) + "x" +
            std::to_string(h.height);
    return false;
  }
  out = int(count);
  return true;
}

// Levels are read as tightly packed rows; a padded pitch would shift every row after the
// first, so it is refused instead of producing a sheared image.
bool checkPitch(const Header& h, const SourceLayout& layout, std::string& cause) {
  if (layout.format != DdsFormat::RGBA8 || !(h.flags & DDSD_PITCH) || h.pitch == 0) return true;
  const uint64_t rowBytes = uint64_t(h.width) * layout.bytesPerPixel;
  if (h.pitch == rowBytes) return true;
  cause = "pitch " + std::to_string(h.pitch) + " is not the tightly packed row size " +
          std::to_string(rowBytes) + " (padded rows are not supported)";
  return false;
}

uint8_t channelByte(uint32_t pixel, const Channel& c) {
  if (c.maxValue == 0) return 255;
  const uint64_t value = (pixel & c.mask) >> c.shift;
  return uint8_t((value * 255 + c.maxValue / 2) / c.maxValue);
}

void convertToRgba8(const uint8_t* src, uint64_t pixels, const SourceLayout& layout,
                    std::vector<uint8_t>& out) {
  out.resize(size_t(pixels) * 4);
  const uint32_t bpp = layout.bytesPerPixel;
  for (uint64_t i = 0; i < pixels; ++i, src += bpp) {
    uint32_t pixel = 0;
    for (uint32_t b = 0; b < bpp; ++b) pixel |= uint32_t(src[b]) << (8 * b);
    for (int c = 0; c < 4; ++c) out[size_t(i) * 4 + c] = channelByte(pixel, layout.channels[c]);
  }
}

bool readLevels(const uint8_t* bytes, size_t size, const Header& h, const SourceLayout& layout,
                int count, std::vector<DdsLevel>& levels, std::string& cause) {
  uint64_t offset = kDataOffset;
  uint32_t w = h.width, hgt = h.height;
  for (int k = 0; k < count; ++k) {
    const uint64_t levelBytes = fileLevelBytes(layout, w, hgt);
    // Checked before any allocation, so a lying header costs nothing.
    if (offset + levelBytes > size) {
      cause = "data truncated: needs " + std::to_string(offset + levelBytes) +
              " bytes for level " + std::to_string(k) + " (" + std::to_string(w) + "x" +
              std::to_string(hgt) + "), file has " + std::to_string(size);
      return false;
    }
    DdsLevel level;
    level.width = int(w);
    level.height = int(hgt);
    const uint8_t* src = bytes + offset;
    if (layout.format == DdsFormat::RGBA8) {
      convertToRgba8(src, uint64_t(w) * hgt, layout, level.data);
    } else {
      level.data.assign(src, src + levelBytes);
    }
    levels.push_back(std::move(level));
    offset += levelBytes;
    w = std::max<uint32_t>(1, w / 2);
    hgt = std::max<uint32_t>(1, hgt / 2);
  }
  return true;
}

bool parseOrExplain(const uint8_t* bytes, size_t size, DdsImage& out, std::string& cause) {
  if (size < kMagicSize) {
    cause = "file is " + std::to_string(size) + " bytes, too short for the \"DDS \" magic";
    return false;
  }
  if (readU32(bytes) != kMagic) {
    cause = "not a DDS file (wrong magic: expected \"DDS \", found " +
            fourCCText(readU32(bytes)) + ")";
    return false;
  }
  if (size < kDataOffset) {
    cause = "truncated header: file is " + std::to_string(size) + " bytes, the header needs " +
            std::to_string(kDataOffset);
    return false;
  }
  const Header h = readHeader(bytes);
  SourceLayout layout;
  int count = 0;
  if (!checkHeader(h, cause) || !sourceLayout(h.pf, layout, cause) ||
      !levelCount(h, count, cause) || !checkPitch(h, layout, cause)) {
    return false;
  }
  std::vector<DdsLevel> levels;
  if (!readLevels(bytes, size, h, layout, count, levels, cause)) return false;
  out.format = layout.format;
  out.width = int(h.width);
  out.height = int(h.height);
  out.levels = std::move(levels);
  return true;
}

}  // namespace

const char* ddsFormatName(DdsFormat format) {
  switch (format) {
    case DdsFormat::RGBA8: return "RGBA8";
    case DdsFormat::BC1: return "BC1 (DXT1)";
    case DdsFormat::BC1A: return "BC1A (DXT1 with alpha)";
    case DdsFormat::BC2: return "BC2 (DXT3)";
    case DdsFormat::BC3: return "BC3 (DXT5)";
  }
  return "unknown";
}

bool parseDds(const uint8_t* bytes, size_t size, const std::string& name, DdsImage& out,
              std::string& error) {
  std::string cause;
  if (bytes == nullptr && size != 0) {
    cause = "no data";
  } else if (parseOrExplain(bytes, size, out, cause)) {
    return true;
  }
  // Causes of formats the engine does not read carry DdsUnsupported already; the rest are
  // not DDS files, or ones whose header contradicts itself or the file's size.
  error = withErrorId(ErrorId::DdsInvalid, name + ": " + cause);
  return false;
}

bool loadDds(const std::string& path, DdsImage& out, std::string& error) {
  // Mapped, so a path naming a device or a pipe (a DDS symlinked to /dev/zero) is refused
  // at once instead of being read until memory runs out; every size the header claims is
  // then checked against the file's real size before anything is allocated.
  const std::shared_ptr<const MappedFile> file =
      MappedFile::open(path, error, true, &InputLimits::ddsFileBytes);
  if (!file) return false;
  return parseDds(file->data(), file->size(), path, out, error);
}

std::vector<uint8_t> encodeDds(const DdsImage& image) {
  size_t dataBytes = 0;
  for (const DdsLevel& level : image.levels) dataBytes += level.data.size();
  std::vector<uint8_t> out(kDataOffset, 0);
  out.reserve(kDataOffset + dataBytes);

  const bool compressed = image.compressed();
  const bool mipmapped = image.levels.size() > 1;
  const uint32_t width = uint32_t(image.width), height = uint32_t(image.height);
  uint32_t flags = DDSD_CAPS | DDSD_HEIGHT | DDSD_WIDTH | DDSD_PIXELFORMAT;
  flags |= compressed ? DDSD_LINEARSIZE : DDSD_PITCH;
  if (mipmapped) flags |= DDSD_MIPMAPCOUNT;
  const uint32_t pitchOrLinearSize =
      image.levels.empty() ? 0
      : compressed         ? uint32_t(image.levels[0].data.size())
                           : width * 4;

  writeU32(out, 0, kMagic);
  writeU32(out, kOffSize, kHeaderSize);
  writeU32(out, kOffFlags, flags);
  writeU32(out, kOffHeight, height);
  writeU32(out, kOffWidth, width);
  writeU32(out, kOffPitch, pitchOrLinearSize);
  writeU32(out, kOffMipCount, uint32_t(image.levels.size()));
  writeU32(out, kOffPfSize, kPixelFormatSize);
  if (compressed) {
    const uint32_t code = image.format == DdsFormat::BC2   ? kDXT3
                          : image.format == DdsFormat::BC3 ? kDXT5
                                                           : kDXT1;
    const uint32_t alpha = image.format == DdsFormat::BC1A ? DDPF_ALPHAPIXELS : 0;
    writeU32(out, kOffPfFlags, DDPF_FOURCC | alpha);
    writeU32(out, kOffPfFourCC, code);
  } else {
    writeU32(out, kOffPfFlags, DDPF_RGB | DDPF_ALPHAPIXELS);
    writeU32(out, kOffPfBitCount, 32);
    // Little-endian masks that put R in the first byte, so the data is stored as given.
    const uint32_t masks[4] = {0x000000ffu, 0x0000ff00u, 0x00ff0000u, 0xff000000u};
    for (int i = 0; i < 4; ++i) writeU32(out, kOffPfMasks + 4 * i, masks[i]);
  }
  writeU32(out, kOffCaps, DDSCAPS_TEXTURE | (mipmapped ? DDSCAPS_COMPLEX | DDSCAPS_MIPMAP : 0));

  for (const DdsLevel& level : image.levels) {
    out.insert(out.end(), level.data.begin(), level.data.end());
  }
  return out;
}

}  // namespace td
