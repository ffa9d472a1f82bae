#include "ClipControl.h"

#include "gl.h"

#if defined(__EMSCRIPTEN__)
#include <emscripten.h>
#else
#include <EGL/egl.h>
#endif

#ifndef GL_LOWER_LEFT
#define GL_LOWER_LEFT 0x8CA1
#endif
#ifndef GL_NEGATIVE_ONE_TO_ONE
#define GL_NEGATIVE_ONE_TO_ONE 0x935E
#define GL_ZERO_TO_ONE 0x935F
#endif

namespace td::platform {

#if defined(__EMSCRIPTEN__)
// Emscripten's GL layer predates EXT_clip_control: the extension is asked for here, at every
// call. Not cached: a restored context keeps its JavaScript object but needs its extensions
// asked for again (the old extension object no longer acts), and getExtension of an enabled one
// is a lookup.
EM_JS(int, tdWebClipControl, (int zeroToOne), {
  var gl = GL.currentContext && GL.currentContext.GLctx;
  if (!gl) return 0;
  // A lost context has no extensions, and draws nothing either: not a refusal (a frame can
  // start before the page hears of the loss; the soak's loss cycles caught one).
  if (gl.isContextLost()) return 1;
  var ext = gl.getExtension("EXT_clip_control");
  if (!ext) return 0;
  ext.clipControlEXT(ext.LOWER_LEFT_EXT, zeroToOne ? ext.ZERO_TO_ONE_EXT : ext.NEGATIVE_ONE_TO_ONE_EXT);
  return 1;
});
#endif

bool setClipDepthZeroToOne(const Capabilities& caps, bool zeroToOne) {
  if (!caps.clipControl.available) return false;
  const GLenum depth = zeroToOne ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE;
#if defined(__EMSCRIPTEN__)
  (void)depth;
  return tdWebClipControl(zeroToOne ? 1 : 0) != 0;
#else
  if (caps.api == Api::GL) {
    glClipControl(GL_LOWER_LEFT, depth);
    return true;
  }
  // GLES through EGL: the extension's entry point.
  using ClipControlFn = void (*)(GLenum, GLenum);
  static const auto clipControlExt = reinterpret_cast<ClipControlFn>(eglGetProcAddress("glClipControlEXT"));
  if (!clipControlExt) return false;
  clipControlExt(GL_LOWER_LEFT, depth);
  return true;
#endif
}

}  // namespace td::platform
