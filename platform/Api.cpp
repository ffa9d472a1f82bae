#include "Api.h"

namespace td::platform {

const char* apiName(Api api) {
  switch (api) {
    case Api::GL: return "gl";
    case Api::GLES: return "gles";
    case Api::WebGL2: return "webgl2";
  }
  return "?";
}

std::optional<Api> parseApi(std::string_view name) {
  if (name == "gl") return Api::GL;
  if (name == "gles") return Api::GLES;
  if (name == "webgl2") return Api::WebGL2;
  return std::nullopt;
}

}  // namespace td::platform
