#include "Texture.h"
#include "core/ErrorId.h"

#include <algorithm>
#include <cstring>

#include "assets/DdsFlip.h"
#include "core/Log.h"
#include "platform/gl.h"

namespace td {

namespace {

bool endsWithIgnoreCase(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i])
      return false;
  return true;
}

GLint wrapEnum(TextureWrap w) {
  switch (w) {
    case TextureWrap::ClampToEdge: return GL_CLAMP_TO_EDGE;
    case TextureWrap::MirroredRepeat: return GL_MIRRORED_REPEAT;
    default: return GL_REPEAT;
  }
}

void setFiltering(int levels, const TextureSampling& s) {
  const bool mips = levels > 1 && s.mipmaps;
  const GLint min = s.nearestMinification ? (mips ? GL_NEAREST_MIPMAP_NEAREST : GL_NEAREST)
                                          : (mips ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, s.nearestMagnification ? GL_NEAREST : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrapEnum(s.wrapS));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrapEnum(s.wrapT));
  // A file with fewer levels than the full chain must not sample missing ones.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels - 1);
}

GLenum bcFormat(DdsFormat f, bool srgb) {
  switch (f) {
    case DdsFormat::BC1: return srgb ? GL_COMPRESSED_SRGB_S3TC_DXT1_EXT : GL_COMPRESSED_RGB_S3TC_DXT1_EXT;
    case DdsFormat::BC1A:
      return srgb ? GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT : GL_COMPRESSED_RGBA_S3TC_DXT1_EXT;
    case DdsFormat::BC2:
      return srgb ? GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT : GL_COMPRESSED_RGBA_S3TC_DXT3_EXT;
    default:
      return srgb ? GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT : GL_COMPRESSED_RGBA_S3TC_DXT5_EXT;
  }
}

}  // namespace

Texture::Texture(Image image, std::string name, ColorSpace space)
    : image_(std::move(image)), name_(std::move(name)), space_(space) {}

Texture::Texture(DdsImage image, std::string name, ColorSpace space)
    : dds_(std::move(image)), isDds_(true), name_(std::move(name)), space_(space) {}

Texture::~Texture() { release(); }

int Texture::width() const { return isDds_ ? dds_.width : image_.width; }
int Texture::height() const { return isDds_ ? dds_.height : image_.height; }

int64_t Texture::decodedBytes() const {
  if (!isDds_) return int64_t(image_.pixels.size());
  int64_t bytes = 0;
  for (const DdsLevel& l : dds_.levels) bytes += int64_t(l.data.size());
  return bytes;
}

void Texture::fitTo(int maxSize) {
  const int w = width(), h = height();
  if (maxSize <= 0 || (w <= maxSize && h <= maxSize)) return;
  auto warning = log::warning();
  warning << name_ << ": " << w << "x" << h << " pixels is past this context's maximum texture size of "
          << maxSize << " (GL_MAX_TEXTURE_SIZE); ";
  if (!isDds_) {
    // The longer side becomes the limit, the other keeps the proportion.
    const double scale = double(maxSize) / double(std::max(w, h));
    const int fw = std::clamp(int(double(w) * scale), 1, maxSize);
    const int fh = std::clamp(int(double(h) * scale), 1, maxSize);
    image_ = downscaled(image_, fw, fh);
    warning << "downscaled to " << fw << "x" << fh;
    return;
  }
  // A DDS carries its own smaller levels: the first that fits becomes the base.
  size_t first = 0;
  while (first < dds_.levels.size() &&
         (dds_.levels[first].width > maxSize || dds_.levels[first].height > maxSize))
    ++first;
  if (first < dds_.levels.size()) {
    dds_.levels.erase(dds_.levels.begin(), dds_.levels.begin() + long(first));
    dds_.width = dds_.levels[0].width;
    dds_.height = dds_.levels[0].height;
    warning << "its level " << first << " (" << dds_.width << "x" << dds_.height
            << ") is the base now";
    return;
  }
  warning << "it has no level that fits, the placeholder is shown";
  auto stand = placeholder();
  image_ = stand->image_;
  dds_ = DdsImage{};
  isDds_ = false;
}

void Texture::release() {
  // Only while the renderer that made it lives: after it, its context is gone too, and the
  // name means nothing (deleting it could delete another context's texture).
  if (const std::shared_ptr<GpuMemory> owner = memory_.lock()) {
    if (id_) glDeleteTextures(1, &id_);
    owner->textureBytes -= bytes_;
  }
  id_ = 0;
  bytes_ = 0;
  memory_.reset();
}

std::shared_ptr<Texture> Texture::fromFile(const std::string& path, std::string& error,
                                           ColorSpace space) {
  if (endsWithIgnoreCase(path, ".dds")) {
    DdsImage dds;
    if (!loadDds(path, dds, error)) return nullptr;
    return std::make_shared<Texture>(std::move(dds), path, space);
  }
  Image img;
  if (!loadImage(path, img, error)) return nullptr;
  return std::make_shared<Texture>(std::move(img), path, space);
}

std::shared_ptr<Texture> Texture::fromFileOrPlaceholder(const std::string& path, ColorSpace space) {
  std::string error;
  if (auto t = fromFile(path, error, space)) return t;
  log::error() << error << " (showing the placeholder texture)";
  return placeholder();
}

std::shared_ptr<Texture> Texture::placeholder() {
  auto t = checker(64, 8, {255, 0, 255, 255}, {0, 0, 0, 255});
  t->name_ = "placeholder";
  return t;
}

std::shared_ptr<Texture> Texture::checker(int size, int cells, glm::u8vec4 a, glm::u8vec4 b) {
  Image img;
  img.width = img.height = size;
  img.pixels.resize(static_cast<size_t>(size) * size * 4);
  const int cell = std::max(1, size / std::max(1, cells));
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const glm::u8vec4 c = ((x / cell + y / cell) % 2) ? b : a;
      uint8_t* p = &img.pixels[(static_cast<size_t>(y) * size + x) * 4];
      p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = c.a;
    }
  return std::make_shared<Texture>(std::move(img), "checker");
}

bool Texture::uploadImage() {
  const size_t row = size_t(image_.width) * 4;
  std::vector<uint8_t> flipped(image_.pixels.size());
  for (int y = 0; y < image_.height; ++y)
    std::memcpy(&flipped[row * y], &image_.pixels[row * (image_.height - 1 - y)], row);
  // Colour images are sRGB-encoded; sampling decodes them to linear for lighting. Data
  // (normals) must not be decoded.
  const GLenum internal = space_ == ColorSpace::Srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8;
  glTexImage2D(GL_TEXTURE_2D, 0, internal, image_.width, image_.height, 0, GL_RGBA,
               GL_UNSIGNED_BYTE, flipped.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  int levels = 1;
  for (int s = std::max(image_.width, image_.height); s > 1; s /= 2) ++levels;
  setFiltering(levels, sampling_);
  // A full mip chain adds a third to the base level.
  bytes_ = static_cast<int64_t>(image_.width) * image_.height * 4 * 4 / 3;
  return true;
}

bool Texture::uploadDds(const platform::Capabilities& caps, std::string& error) {
  DdsImage flipped = dds_;
  flipVertically(flipped);
  bool srgb = space_ == ColorSpace::Srgb;
  if (flipped.compressed()) {
    if (!caps.textureS3tc.available) {
      error = withErrorId(ErrorId::DdsNeedsExtension,
                          name_ + ": " + ddsFormatName(dds_.format) +
                              " needs S3TC compressed textures, which this context lacks (" +
                              caps.textureS3tc.reason + ")");
      return false;
    }
    if (srgb && !caps.textureS3tcSrgb.available) {
      log::warning() << name_ << ": no sRGB S3TC here (" << caps.textureS3tcSrgb.reason
                     << "); sampling it as linear, so its colours come out lighter";
      srgb = false;
    }
  }
  const GLenum internal = flipped.compressed() ? bcFormat(flipped.format, srgb)
                                               : (srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8);
  bytes_ = 0;
  for (size_t i = 0; i < flipped.levels.size(); ++i) {
    const DdsLevel& l = flipped.levels[i];
    if (flipped.compressed())
      glCompressedTexImage2D(GL_TEXTURE_2D, GLint(i), internal, l.width, l.height, 0,
                             GLsizei(l.data.size()), l.data.data());
    else
      glTexImage2D(GL_TEXTURE_2D, GLint(i), GLint(internal), l.width, l.height, 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, l.data.data());
    bytes_ += int64_t(l.data.size());
  }
  setFiltering(int(flipped.levels.size()), sampling_);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    error = withErrorId(ErrorId::GlError, name_ + ": uploading " + ddsFormatName(dds_.format) +
                                              " failed (GL error " + std::to_string(e) + ")");
    return false;
  }
  return true;
}

bool Texture::upload(const platform::Capabilities& caps, const std::shared_ptr<GpuMemory>& memory,
                     std::string& error, float maxAnisotropy) {
  if (id_ && !memory_.expired()) return true;
  release();  // a name left by a renderer that is gone
  if (width() <= 0 || height() <= 0) {
    error = withErrorId(ErrorId::ImageDecode, name_ + ": empty image");
    return false;
  }
  fitTo(caps.limits.maxTextureSize);
  glGenTextures(1, &id_);
  glBindTexture(GL_TEXTURE_2D, id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const bool ok = isDds_ ? uploadDds(caps, error) : uploadImage();
  if (!ok) {
    glDeleteTextures(1, &id_);
    id_ = 0;
    bytes_ = 0;
    return false;
  }
  if (maxAnisotropy > 1.0f && caps.textureFilterAnisotropic.available)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY,
                    std::min(maxAnisotropy, caps.limits.maxTextureAnisotropy));
  memory_ = memory;
  memory->textureBytes += bytes_;
  return true;
}

void Texture::bind(unsigned unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_2D, id_);
}

}  // namespace td
