#pragma once
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "render/Texture.h"

namespace td {

// The texture files of one model or one scene file: each decoded once, however many materials
// name it, and all of them together within model.texture-bytes (InputLimits). A file that
// cannot be read, or would pass the budget, is the placeholder: a model of a thousand
// materials naming one 8192 x 8192 image costs one image, and one naming a thousand images
// costs at most the budget and one image more (nothing is decoded once it is spent).
class ModelTextures {
 public:
  // The texture at `path` as `space`, or the placeholder. `warning` is set, naming the file and
  // the cause, the first time a path gives the placeholder; it is left empty otherwise.
  std::shared_ptr<Texture> load(const std::string& path, ColorSpace space, std::string& warning);

  // Decoded bytes of the textures loaded so far (what the budget counts).
  int64_t bytes() const { return bytes_; }

 private:
  std::map<std::pair<std::string, int>, std::shared_ptr<Texture>> loaded_;
  std::shared_ptr<Texture> placeholder_;
  int64_t bytes_ = 0;
  bool spent_ = false;
};

}  // namespace td
