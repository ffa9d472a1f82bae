#pragma once
// Context constructors, one per kind; createContext() (one source file per target) picks one.
#include "Context.h"

namespace td::platform {
std::unique_ptr<Context> createHeadlessContext(const ContextOptions& options, std::string& error);
std::unique_ptr<Context> createWindowContext(const ContextOptions& options, Api api,
                                             std::string& error);
}  // namespace td::platform
