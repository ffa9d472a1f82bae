// Sanitizer builds only (TEARDROP_SANITIZE): keeps Mesa's DRI driver mapped until the process
// exits, so LeakSanitizer sees what it still points at.
//
// Why: libEGL_mesa dlopens the driver (swrast_dri.so for llvmpipe) and dlcloses it at
// eglTerminate. Allocations the driver keeps in its own static data (2 x 56 bytes per
// context here) then lose their only references, and LeakSanitizer reports them as leaks
// "in <unknown module>", in every GL test. With the driver preloaded (so never unmapped) the
// same runs report no leak at all, which is how they were attributed to Mesa (tests/sanitizer/
// README.md). Pinning the driver with RTLD_NODELETE keeps leak checking on for the engine's
// own code without a suppression that could hide a real leak.
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

struct KeepDriverLoaded {
  KeepDriverLoaded() {
    // Mesa's loader reads LIBGL_DRIVERS_PATH first, then its built-in folder.
    const char* fromEnv = std::getenv("LIBGL_DRIVERS_PATH");
    const std::string dir = fromEnv && *fromEnv ? fromEnv : TEARDROP_DRI_DIR;
    for (const char* name : {"swrast_dri.so", "kms_swrast_dri.so"}) {
      const std::string path = dir + "/" + name;
      if (!dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL | RTLD_NODELETE))
        std::fprintf(stderr, "KeepDriverLoaded: %s\n", dlerror());
    }
  }
};
const KeepDriverLoaded keep;

}  // namespace
