#include "reference/AoValuesFile.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core/Image.h"  // writeFileAtomic

namespace td {
namespace {

static_assert(std::endian::native == std::endian::little, "the files are little-endian, as written");
constexpr char kMagic[8] = {'T', 'D', 'A', 'O', 'V', 'A', 'L', '1'};
constexpr size_t kHeader = sizeof kMagic + 2 * sizeof(uint32_t);
// A reference larger than this is not a picture anyone traces (16384 x 16384).
constexpr uint64_t kMaxPixels = uint64_t(1) << 28;

bool readAll(const std::string& path, std::string& bytes, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return error = path + ": cannot open", false;
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

}  // namespace

bool writeAoValues(const std::string& path, const AoReferenceImage& r, std::string& error) {
  const size_t n = size_t(r.width) * size_t(r.height);
  if (r.ao.size() != n || r.hit.size() != n) return error = path + ": the reference is not width x height", false;
  std::string bytes(kHeader + n * sizeof(float) + n, '\0');
  const uint32_t size[2] = {uint32_t(r.width), uint32_t(r.height)};
  std::memcpy(bytes.data(), kMagic, sizeof kMagic);
  std::memcpy(bytes.data() + sizeof kMagic, size, sizeof size);
  std::memcpy(bytes.data() + kHeader, r.ao.data(), n * sizeof(float));
  std::memcpy(bytes.data() + kHeader + n * sizeof(float), r.hit.data(), n);
  return writeFileAtomic(path, bytes, error);
}

bool readAoValues(const std::string& path, AoReferenceImage& out, std::string& error) {
  std::string bytes;
  if (!readAll(path, bytes, error)) return false;
  if (bytes.size() < kHeader || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    return error = path + ": not an AO values file (TDAOVAL1)", false;
  uint32_t size[2];
  std::memcpy(size, bytes.data() + sizeof kMagic, sizeof size);
  const uint64_t n = uint64_t(size[0]) * size[1];
  if (n == 0 || n > kMaxPixels || bytes.size() != kHeader + n * (sizeof(float) + 1))
    return error = path + ": " + std::to_string(bytes.size()) + " bytes do not hold " + std::to_string(size[0]) +
                   "x" + std::to_string(size[1]) + " values", false;
  out = AoReferenceImage{};
  out.width = int(size[0]);
  out.height = int(size[1]);
  out.ao.resize(n);
  out.hit.resize(n);
  std::memcpy(out.ao.data(), bytes.data() + kHeader, n * sizeof(float));
  std::memcpy(out.hit.data(), bytes.data() + kHeader + n * sizeof(float), n);
  return true;
}

bool readAoPicture(const std::string& path, size_t count, std::vector<float>& out, std::string& error) {
  std::string bytes;
  if (!readAll(path, bytes, error)) return false;
  if (bytes.size() != count * sizeof(float))
    return error = path + ": " + std::to_string(bytes.size()) + " bytes, expected " + std::to_string(count) +
                   " float32 AO values (" + std::to_string(count * sizeof(float)) + " bytes)", false;
  out.resize(count);
  std::memcpy(out.data(), bytes.data(), bytes.size());
  return true;
}

}  // namespace td
