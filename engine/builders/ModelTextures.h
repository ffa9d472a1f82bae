#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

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
  // The same with a sampler (glTF): one texture per file, space and sampling.
  std::shared_ptr<Texture> load(const std::string& path, ColorSpace space, const TextureSampling& sampling,
                                std::string& warning);
  // An image embedded in a model (a glTF bufferView or data: URI), its encoded bytes; `key`
  // names it in warnings and tells one image from another ("model.glb: /images/2").
  std::shared_ptr<Texture> loadEncoded(const std::string& key, const std::vector<uint8_t>& bytes, ColorSpace space,
                                       const TextureSampling& sampling, std::string& warning);

  // Decoded bytes of the textures loaded so far (what the budget counts).
  int64_t bytes() const { return bytes_; }

 private:
  // Decoded within the budget, or null with `warning` set (the caller shows the placeholder).
  std::shared_ptr<Texture> admit(const std::string& name, const std::function<std::shared_ptr<Texture>(std::string&)>& decode,
                                 std::string& warning);
  struct Key {
    std::string path;
    int space;
    TextureSampling sampling;
    bool operator<(const Key& o) const {
      if (path != o.path) return path < o.path;
      if (space != o.space) return space < o.space;
      const auto bits = [](const TextureSampling& s) {
        return int(s.wrapS) | int(s.wrapT) << 2 | int(s.nearestMagnification) << 4 | int(s.nearestMinification) << 5 |
               int(s.mipmaps) << 6;
      };
      return bits(sampling) < bits(o.sampling);
    }
  };
  std::map<Key, std::shared_ptr<Texture>> loaded_;
  std::shared_ptr<Texture> placeholder_;
  int64_t bytes_ = 0;
  bool spent_ = false;
};

}  // namespace td
