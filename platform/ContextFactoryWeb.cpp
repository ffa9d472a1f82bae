#include "ContextFactory.h"

namespace td::platform {

// The browser has one surface, the page's canvas, and one API, WebGL2.
std::unique_ptr<Context> createContext(const ContextOptions& options, std::string& error) {
  return createWindowContext(options, Api::WebGL2, error);
}

}  // namespace td::platform
