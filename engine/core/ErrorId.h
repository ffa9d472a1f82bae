#pragma once
// Stable ids for the errors a user of the engine can meet. A message is written for people and
// may be reworded at any time; its id is for programs and tests and keeps its meaning. Every
// message that has one ends with it in brackets, e.g.
//   "cannot decode image 'big.png': 100000x100000 pixels is over the limit of 16384 per side
//    [image.too-large]"
// so a program (or the web viewer's `error` event, as `code`) reads the cause with errorIdOf
// and never by matching words. docs/errors.md lists every id; a unit test keeps the two equal.
#include <string>
#include <string_view>
#include <vector>

namespace td {

// The one list of ids: X(enumerator, name, when it happens).
#define TEARDROP_ERROR_IDS(X)                                                                      \
  X(FileNotFound, "file.not-found", "the file does not exist or cannot be opened")                 \
  X(FileNotRegular, "file.not-regular", "the path is a directory, a device or a pipe")             \
  X(FileRead, "file.read", "reading or mapping an opened file failed")                             \
  X(FileWrite, "file.write", "writing a file failed; what was there before is kept")               \
  X(FileChanged, "file.changed", "the file grew or shrank while it was being read")                \
  X(InputLimit, "input.limit", "an input over one of the limits in docs/limits.md (InputLimits)")  \
  X(PathOutside, "path.outside", "a model's file outside its folder, without --allow-outside-paths")\
  X(ImageDecode, "image.decode", "the bytes are not a PNG, JPEG, BMP or TGA the decoder reads")    \
  X(ImageTooLarge, "image.too-large", "an image header claims more than ImageLimits allow")        \
  X(DdsInvalid, "dds.invalid", "not a DDS file, or its header contradicts itself or the file")     \
  X(DdsUnsupported, "dds.unsupported", "a DDS pixel format the engine does not read")              \
  X(DdsNeedsExtension, "dds.needs-extension", "a compressed DDS on a context without S3TC")        \
  X(CacheInvalid, "cache.invalid", "a mesh cache that is truncated, corrupt or of another version")\
  X(ObjInvalid, "obj.invalid", "an OBJ the loader cannot use (bad indices, no triangles)")          \
  X(ObjLineTooLong, "obj.line-too-long", "an OBJ line longer than ObjLoadOptions::maxLineBytes")   \
  X(GltfInvalid, "gltf.invalid", "a glTF file the loader cannot use (types, indices, ranges, cycles)") \
  X(GltfUnsupported, "gltf.unsupported", "a glTF file requiring an extension this build does not read")\
  X(JsonSyntax, "json.syntax", "text that is not JSON, or nested deeper than the limit")           \
  X(SceneInvalid, "scene.invalid", "a scene file value of the wrong type, range or name")          \
  X(SceneOverBudget, "scene.over-budget", "a scene file asking for more than SceneFileLimits")     \
  X(SceneParent, "scene.parent", "a parent that is missing, a cycle, or a chain over the limit")   \
  X(FontInvalid, "font.invalid", "a font file that is not one the text renderer accepts")          \
  X(ShaderCompile, "shader.compile", "a shader that does not compile or link")                     \
  X(MaterialMismatch, "material.mismatch", "a material and its shader disagree on a uniform")      \
  X(OptionInvalid, "option.invalid", "a command-line option or environment variable is invalid")   \
  X(GlError, "gl.error", "the GL reported an error after a frame")                                \
  X(NetFetch, "net.fetch", "web viewer: a download failed (network error or HTTP status)")         \
  X(NetStall, "net.stall", "web viewer: a download received nothing for stallTimeout ms")          \
  X(OutOfMemory, "memory.out", "the engine ran out of memory loading a model (web: WASM heap)")

enum class ErrorId {
  None,  // no id: a message from before ids, or not an error
#define TEARDROP_ERROR_ENUM(name, id, when) name,
  TEARDROP_ERROR_IDS(TEARDROP_ERROR_ENUM)
#undef TEARDROP_ERROR_ENUM
};

struct ErrorIdInfo {
  ErrorId id;
  std::string_view name;  // "image.too-large"
  std::string_view when;  // one line for docs/errors.md
};
const std::vector<ErrorIdInfo>& allErrorIds();

std::string_view errorIdName(ErrorId id);  // "" for None

// `message` with " [name]" appended: the form every engine error with an id has.
std::string withErrorId(ErrorId id, std::string message);

// The id a message carries: the last "[name]" in it that names a known id (a caller may have
// appended a note after it); None where there is none.
ErrorId errorIdOf(std::string_view message);

}  // namespace td
