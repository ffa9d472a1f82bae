// Headless native context: EGL on Mesa's surfaceless platform, no display server needed.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "Context.h"
#include "OffscreenOutput.h"
#include "gl.h"

namespace td::platform {

namespace {

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error 0x" + std::to_string(e);
  }
}

class EglContext final : public Context {
 public:
  ~EglContext() override {
    output_.reset();  // GL objects go before the context does
    if (display_ != EGL_NO_DISPLAY) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
      eglTerminate(display_);
    }
  }

  bool create(const ContextOptions& o, std::string& error) {
    const char* what = o.api == Api::GL ? "OpenGL 4.2 core" : "OpenGL ES 3.0";
    auto fail = [&](const std::string& step) {
      error = std::string("cannot create a headless ") + what + " context: " + step + " failed (" +
              eglErrorName(eglGetError()) + ")";
      return false;
    };
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (getPlatformDisplay)
      display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) display_ = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display_ == EGL_NO_DISPLAY) return fail("eglGetPlatformDisplayEXT(SURFACELESS_MESA)");
    if (!eglInitialize(display_, nullptr, nullptr)) return fail("eglInitialize");
    if (!eglBindAPI(o.api == Api::GL ? EGL_OPENGL_API : EGL_OPENGL_ES_API))
      return fail("eglBindAPI");

    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                    o.api == Api::GL ? EGL_OPENGL_BIT : EGL_OPENGL_ES3_BIT,
                                    EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                    EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display_, configAttribs, &config, 1, &count) || count == 0)
      return fail("eglChooseConfig");

    std::vector<EGLint> ctxAttribs;
    if (o.api == Api::GL) {
      ctxAttribs = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 2,
                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                    EGL_NONE};
    } else {
      ctxAttribs = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
    }
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, ctxAttribs.data());
    if (context_ == EGL_NO_CONTEXT) return fail("eglCreateContext");
    // Surfaceless: no window, no pbuffer; the output is an FBO of our own.
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      return fail("eglMakeCurrent(EGL_NO_SURFACE)");

    caps_ = queryCapabilities(o.api, o.disabledExtensions, o.errorChecks);
    caps_.formats.outputColor = TextureFormat::RGBA8;
    if (o.floatOutput) {
      caps_.formats.outputColor = firstRenderable({TextureFormat::RGBA32F, TextureFormat::RGBA16F}, caps_);
      if (!renderable(caps_.formats.outputColor, caps_)) {
        error = "a float output needs EXT_color_buffer_float or EXT_color_buffer_half_float (" +
                caps_.colorBufferFloat.reason + "; " + caps_.colorBufferHalfFloat.reason + ")";
        return false;
      }
    }
    output_ = std::make_unique<OffscreenOutput>();
    return output_->allocate(o.width, o.height, caps_.formats.outputColor, error);
  }

  bool hasFloatOutput() const override { return output_->colorFormat() != TextureFormat::RGBA8; }
  TextureFormat outputDepthFormat() const override { return OffscreenOutput::kDepthFormat; }

  int width() const override { return output_->width(); }
  int height() const override { return output_->height(); }
  unsigned outputFramebuffer() const override { return output_->framebuffer(); }
  bool resize(int w, int h, std::string& error) override { return output_->allocate(w, h, error); }
  std::vector<OwnedTarget> ownedTargets() const override { return output_->targets(); }
  void present() override { glFlush(); }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::unique_ptr<OffscreenOutput> output_;
};

}  // namespace

std::unique_ptr<Context> createHeadlessContext(const ContextOptions& options, std::string& error) {
  auto ctx = std::make_unique<EglContext>();
  if (!ctx->create(options, error)) return nullptr;
  return ctx;
}

}  // namespace td::platform
