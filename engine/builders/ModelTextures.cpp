#include "ModelTextures.h"

#include "core/ErrorId.h"
#include "core/InputLimits.h"

namespace td {

std::shared_ptr<Texture> ModelTextures::load(const std::string& path, ColorSpace space,
                                             std::string& warning) {
  warning.clear();
  auto& slot = loaded_[{path, int(space)}];
  if (slot) return slot;
  if (!placeholder_) placeholder_ = Texture::placeholder();
  const int64_t budget = inputLimits().modelTextureBytes;
  if (spent_) {
    warning = withErrorId(ErrorId::InputLimit,
                          path + ": not loaded, the model's textures already reach " +
                              std::to_string(bytes_) + " decoded bytes, " +
                              overLimit(&InputLimits::modelTextureBytes, budget)) +
              " (showing the placeholder texture)";
    return slot = placeholder_;
  }
  std::string error;
  std::shared_ptr<Texture> texture = Texture::fromFile(path, error, space);
  if (!texture) {
    warning = error + " (showing the placeholder texture)";
    return slot = placeholder_;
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
    return slot = placeholder_;
  }
  bytes_ += bytes;
  return slot = std::move(texture);
}

}  // namespace td
