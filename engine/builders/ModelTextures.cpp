#include "ModelTextures.h"

#include "core/ErrorId.h"
#include "core/InputLimits.h"

namespace td {

std::shared_ptr<Texture> ModelTextures::load(const std::string& path, ColorSpace space,
                                             std::string& warning) {
  return load(path, space, TextureSampling{}, warning);
}

std::shared_ptr<Texture> ModelTextures::load(const std::string& path, ColorSpace space, const TextureSampling& sampling,
                                             std::string& warning) {
  warning.clear();
  auto& slot = loaded_[{path, int(space), sampling}];
  if (slot) return slot;
  slot = admit(path, [&](std::string& error) { return Texture::fromFile(path, error, space); }, warning);
  if (slot) slot->setSampling(sampling);
  return slot ? slot : (slot = placeholder_);
}

std::shared_ptr<Texture> ModelTextures::loadEncoded(const std::string& key, const std::vector<uint8_t>& bytes,
                                                    ColorSpace space, const TextureSampling& sampling,
                                                    std::string& warning) {
  warning.clear();
  auto& slot = loaded_[{"\x01" + key, int(space), sampling}];  // never a file's path
  if (slot) return slot;
  slot = admit(key, [&](std::string& error) -> std::shared_ptr<Texture> {
    Image image;
    if (!decodeImage(bytes.data(), bytes.size(), key, image, error)) return nullptr;
    return std::make_shared<Texture>(std::move(image), key, space);
  }, warning);
  if (slot) slot->setSampling(sampling);
  return slot ? slot : (slot = placeholder_);
}

std::shared_ptr<Texture> ModelTextures::admit(const std::string& path,
                                              const std::function<std::shared_ptr<Texture>(std::string&)>& decode,
                                              std::string& warning) {
  if (!placeholder_) placeholder_ = Texture::placeholder();
  const int64_t budget = inputLimits().modelTextureBytes;
  if (spent_) {
    warning = withErrorId(ErrorId::InputLimit,
                          path + ": not loaded, the model's textures already reach " +
                              std::to_string(bytes_) + " decoded bytes, " +
                              overLimit(&InputLimits::modelTextureBytes, budget)) +
              " (showing the placeholder texture)";
    return nullptr;
  }
  std::string error;
  std::shared_ptr<Texture> texture = decode(error);
  if (!texture) {
    warning = error + " (showing the placeholder texture)";
    return nullptr;
  }
  const int64_t bytes = texture->decodedBytes();
  if (bytes > budget - bytes_) {
    // Decoded already (one image is bounded by image.pixels), but not kept, and no later file
    // of this model is decoded at all.
    spent_ = true;
    warning = withErrorId(ErrorId::InputLimit,
                          path + ": " + std::to_string(texture->width()) + "x" +
                              std::to_string(texture->height()) + " would bring the model's textures to " +
                              std::to_string(bytes_ + bytes) + " decoded bytes, " +
                              overLimit(&InputLimits::modelTextureBytes, budget)) +
              " (showing the placeholder texture)";
    return nullptr;
  }
  bytes_ += bytes;
  return texture;
}

}  // namespace td
