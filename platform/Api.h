#pragma once
#include <optional>
#include <string>
#include <string_view>

namespace td::platform {

// The GL flavour a context speaks. WebGL2 is the GLES 3.0 flavour behind a browser.
enum class Api { GL, GLES, WebGL2 };

const char* apiName(Api api);                      // "gl", "gles", "webgl2"
std::optional<Api> parseApi(std::string_view name);  // accepts gl|gles (and webgl2)
inline bool isEs(Api api) { return api != Api::GL; }

}  // namespace td::platform
