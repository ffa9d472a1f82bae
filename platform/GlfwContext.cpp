// A GLFW window: natively GL 4.2 core or GLES 3.0; in the browser Emscripten's GLFW port,
// whose "GLES 3" is WebGL2 on the page's canvas.
#include <GLFW/glfw3.h>

#include "Context.h"
#include "gl.h"

namespace td::platform {

namespace {

// GLFW reports failures through a callback (glfwGetError is missing from Emscripten's port).
std::string& lastGlfwErrorText() {
  static std::string text = "no description";
  return text;
}
void onGlfwError(int code, const char* description) {
  lastGlfwErrorText() = std::string(description ? description : "?") + " (GLFW error 0x" +
                        std::to_string(code) + ")";
}
std::string lastGlfwError() { return lastGlfwErrorText(); }

class GlfwContext final : public Context {
 public:
  ~GlfwContext() override {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
  }

  bool create(const ContextOptions& o, Api api, std::string& error) {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) {
      error = "cannot initialise GLFW: " + lastGlfwError();
      return false;
    }
    if (api == Api::GL) {
      glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
      glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 2);
      glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
      glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    } else {
      glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
      glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
      glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
    }
    window_ = glfwCreateWindow(o.width, o.height, o.title.c_str(), nullptr, nullptr);
    if (!window_) {
      error = std::string("cannot open a ") + apiName(api) + " window: " + lastGlfwError();
      return false;
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
    caps_ = queryCapabilities(api, o.disabledExtensions);
    return true;
  }

  int width() const override { return size().first; }
  int height() const override { return size().second; }
  unsigned outputFramebuffer() const override { return 0; }
  bool pollEvents() override {
    glfwPollEvents();
    if (glfwGetKey(window_, GLFW_KEY_ESCAPE) == GLFW_PRESS) glfwSetWindowShouldClose(window_, 1);
    return !glfwWindowShouldClose(window_);
  }
  void present() override { glfwSwapBuffers(window_); }

 private:
  std::pair<int, int> size() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {w, h};
  }
  GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<Context> createWindowContext(const ContextOptions& options, Api api,
                                             std::string& error) {
  auto ctx = std::make_unique<GlfwContext>();
  if (!ctx->create(options, api, error)) return nullptr;
  return ctx;
}

}  // namespace td::platform
