#include "ContextFactory.h"

namespace td::platform {

std::unique_ptr<Context> createContext(const ContextOptions& options, std::string& error) {
  if (options.surface == Surface::Headless) return createHeadlessContext(options, error);
  return createWindowContext(options, options.api, error);
}

}  // namespace td::platform
