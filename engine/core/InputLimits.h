#pragma once
// Every bound an input file is checked against, in one list: what a file may claim before the
// engine allocates, decodes or copies for it. A file over one is refused (or, where the text
// says so, cut down) by a message that names the file, the value, the limit's name and the
// error id in the table. docs/limits.md lists them with their defaults; the unit test
// InputLimits.DocsListEveryLimitAndNoOther keeps the two equal.
//
// The defaults fit the machine the engine is tested on (24 GiB, 2 cores): no single input
// below its limits costs more than a few hundred megabytes or a few seconds. Raise one for a
// bigger model with EngineOptions::inputLimits, `--input-limit NAME=VALUE` on the command line,
// or setInputLimits() before loading.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ErrorId.h"

namespace td {

// X(field, name, default, error id, what is bounded). Sizes are bytes; counts are counts.
#define TEARDROP_INPUT_LIMITS(X)                                                                   \
  X(sceneFileBytes, "file.scene-bytes", int64_t(64) << 20, InputLimit,                             \
    "bytes of a scene or view file (JSON): the parsed tree costs several times the text")          \
  X(objFileBytes, "file.obj-bytes", int64_t(4) << 30, InputLimit,                                  \
    "bytes of an OBJ model")                                                                       \
  X(mtlFileBytes, "file.mtl-bytes", int64_t(64) << 20, InputLimit,                                 \
    "bytes of one MTL material library")                                                           \
  X(cacheFileBytes, "file.cache-bytes", int64_t(4) << 30, InputLimit,                              \
    "bytes of a mesh cache (.tdmesh)")                                                             \
  X(gltfFileBytes, "file.gltf-bytes", int64_t(1) << 30, InputLimit,                                \
    "bytes of a glTF or GLB file, and of each buffer file (.bin) it names")                        \
  X(imageFileBytes, "file.image-bytes", int64_t(256) << 20, ImageTooLarge,                         \
    "bytes of a PNG, JPEG, BMP or TGA texture file")                                               \
  X(ddsFileBytes, "file.dds-bytes", int64_t(2) << 30, InputLimit,                                  \
    "bytes of a DDS texture file (16384 x 16384 RGBA8 with its mips is 1.33 GiB)")                 \
  X(fontFileBytes, "file.font-bytes", int64_t(32) << 20, FontInvalid,                              \
    "bytes of a TrueType font (DejaVu Sans is 0.7 MiB)")                                           \
  X(shaderFileBytes, "file.shader-bytes", int64_t(4) << 20, InputLimit,                            \
    "bytes of one shader source file")                                                             \
  X(imageSide, "image.side", 16384, ImageTooLarge,                                                 \
    "pixels per side of a decoded image (GL_MAX_TEXTURE_SIZE of the drivers tested)")              \
  X(imagePixels, "image.pixels", int64_t(1) << 26, ImageTooLarge,                                  \
    "pixels of one decoded image: 64 Mpx is 256 MiB of RGBA8, an 8192 x 8192 texture")             \
  X(imageExpansion, "image.expansion", int64_t(1) << 16, ImageTooLarge,                            \
    "decoded RGBA8 bytes per byte of an image file: deflate reaches 1032:1, and a 1-bit PNG "      \
    "decodes to 32 RGBA bytes per bit, so no real image comes near; a 54-byte header claiming "    \
    "8000 x 8000 does")                                                                            \
  X(modelTextureBytes, "model.texture-bytes", int64_t(1) << 30, InputLimit,                        \
    "decoded bytes of all the textures of one model or scene file (each file counted once)")       \
  X(materialLibraries, "obj.material-libraries", 256, InputLimit,                                  \
    "MTL files one OBJ may read (each read once, however often `mtllib` names it)")                \
  X(objLineBytes, "obj.line-bytes", int64_t(1) << 20, ObjLineTooLong,                              \
    "bytes of one OBJ or MTL line (the parser holds a whole line in memory)")                      \
  X(cacheRecords, "cache.records", int64_t(1) << 22, InputLimit,                                   \
    "materials, shapes and chunks of a mesh cache together")                                       \
  X(cacheStringBytes, "cache.string-bytes", int64_t(1) << 16, InputLimit,                          \
    "bytes of one name or texture path in a mesh cache")                                           \
  X(cacheStringTotalBytes, "cache.strings-total-bytes", int64_t(64) << 20, InputLimit,            \
    "bytes of all a mesh cache's names and paths as read, every reference counted: many "          \
    "records naming one big string cost their total")                                              \
  X(textChars, "text.chars", int64_t(1) << 16, InputLimit,                                         \
    "characters of one gui_text (longer text is cut there, with a warning)")                       \
  X(jsonDepth, "json.depth", 256, JsonSyntax,                                                      \
    "arrays and objects nested in a JSON file (the parser recurses)")                              \
  X(parentDepth, "scene.parent-depth", 1024, SceneParent,                                          \
    "ancestors of one object in a scene file")                                                     \
  X(generatedVertices, "scene.generated-vertices", int64_t(1) << 23, SceneOverBudget,              \
    "vertices of all the primitives a scene file generates (twice the largest single one)")        \
  X(generatedTexels, "scene.generated-texels", int64_t(1) << 26, SceneOverBudget,                  \
    "texels of all the textures a scene file generates (four 4096 x 4096)")

struct InputLimits {
#define TEARDROP_INPUT_LIMIT_FIELD(field, name, value, id, what) int64_t field = value;
  TEARDROP_INPUT_LIMITS(TEARDROP_INPUT_LIMIT_FIELD)
#undef TEARDROP_INPUT_LIMIT_FIELD
};

using InputLimitField = int64_t InputLimits::*;

struct InputLimitInfo {
  InputLimitField field;
  std::string_view name;  // "image.pixels"
  int64_t defaultValue;
  ErrorId id;             // the id of the error a file over it gets
  std::string_view what;  // one line for docs/limits.md
};
const std::vector<InputLimitInfo>& allInputLimits();
const InputLimitInfo& inputLimitInfo(InputLimitField field);

// The limits loaders check now. Process-wide: a load deep inside a scene file reads the same
// limits as the command line set. Engine::run() installs EngineOptions::inputLimits.
const InputLimits& inputLimits();
void setInputLimits(const InputLimits& limits);

// Sets one limit from "NAME=VALUE" (a positive integer; K, M and G suffixes are binary).
// False with `error` naming the assignment and the known names.
bool parseInputLimit(std::string_view assignment, InputLimits& limits, std::string& error);

// "over the limit of 67108864 (image.pixels)": the tail of a refusal, naming the limit so the
// user can find it in docs/limits.md and raise it.
std::string overLimit(InputLimitField field, int64_t limit);
inline std::string overLimit(InputLimitField field) {
  return overLimit(field, inputLimits().*field);
}

// For tests: these limits until the scope ends, then the previous ones again.
class ScopedInputLimits {
 public:
  explicit ScopedInputLimits(const InputLimits& limits) : saved_(inputLimits()) {
    setInputLimits(limits);
  }
  ~ScopedInputLimits() { setInputLimits(saved_); }
  ScopedInputLimits(const ScopedInputLimits&) = delete;
  ScopedInputLimits& operator=(const ScopedInputLimits&) = delete;

 private:
  InputLimits saved_;
};

}  // namespace td
