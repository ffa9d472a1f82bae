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

// GLFW's key codes (the browser port uses the same ones) to the engine's.
Key toKey(int key) {
  if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) return Key(int(Key::A) + key - GLFW_KEY_A);
  if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) return Key(int(Key::Num0) + key - GLFW_KEY_0);
  if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) return Key(int(Key::F1) + key - GLFW_KEY_F1);
  switch (key) {
    case GLFW_KEY_SPACE: return Key::Space;
    case GLFW_KEY_ENTER: return Key::Enter;
    case GLFW_KEY_KP_ENTER: return Key::Enter;
    case GLFW_KEY_TAB: return Key::Tab;
    case GLFW_KEY_BACKSPACE: return Key::Backspace;
    case GLFW_KEY_ESCAPE: return Key::Escape;
    case GLFW_KEY_LEFT_SHIFT: return Key::LeftShift;
    case GLFW_KEY_RIGHT_SHIFT: return Key::RightShift;
    case GLFW_KEY_LEFT_CONTROL: return Key::LeftCtrl;
    case GLFW_KEY_RIGHT_CONTROL: return Key::RightCtrl;
    case GLFW_KEY_LEFT_ALT: return Key::LeftAlt;
    case GLFW_KEY_RIGHT_ALT: return Key::RightAlt;
    case GLFW_KEY_UP: return Key::Up;
    case GLFW_KEY_DOWN: return Key::Down;
    case GLFW_KEY_LEFT: return Key::Left;
    case GLFW_KEY_RIGHT: return Key::Right;
    case GLFW_KEY_PAGE_UP: return Key::PageUp;
    case GLFW_KEY_PAGE_DOWN: return Key::PageDown;
    case GLFW_KEY_HOME: return Key::Home;
    case GLFW_KEY_END: return Key::End;
    case GLFW_KEY_INSERT: return Key::Insert;
    case GLFW_KEY_DELETE: return Key::Delete;
    default: return Key::Unknown;
  }
}

bool toButton(int button, MouseButton& out) {
  switch (button) {
    case GLFW_MOUSE_BUTTON_LEFT: out = MouseButton::Left; return true;
    case GLFW_MOUSE_BUTTON_RIGHT: out = MouseButton::Right; return true;
    case GLFW_MOUSE_BUTTON_MIDDLE: out = MouseButton::Middle; return true;
    default: return false;
  }
}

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
    listenForInput();
    caps_ = queryCapabilities(api, o.disabledExtensions, o.errorChecks);
    return true;
  }

  int width() const override { return size().first; }
  int height() const override { return size().second; }
  unsigned outputFramebuffer() const override { return 0; }
  bool pollEvents() override {
    // Before the callbacks: GLFW may warp the cursor when it locks, and that jump must arrive
    // after the lock event so Input does not read it as mouse motion.
    reportCursorLock();
    glfwPollEvents();
    return !glfwWindowShouldClose(window_);
  }
  void drainInputEvents(std::vector<InputEvent>& out) override {
    out.insert(out.end(), events_.begin(), events_.end());
    events_.clear();
  }
  // Emscripten's port maps GLFW_CURSOR_DISABLED to the canvas' pointer lock (requested now,
  // and again on the next click if the browser wants a gesture).
  void setCursorLocked(bool locked) override {
    glfwSetInputMode(window_, GLFW_CURSOR, locked ? GLFW_CURSOR_DISABLED : GLFW_CURSOR_NORMAL);
  }
  void present() override { glfwSwapBuffers(window_); }

 private:
  std::pair<int, int> size() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {w, h};
  }
  static GlfwContext& of(GLFWwindow* w) {
    return *static_cast<GlfwContext*>(glfwGetWindowUserPointer(w));
  }

  void listenForInput() {
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
      if (action == GLFW_REPEAT) return;  // held is held: repeats are for text entry
      GlfwContext& self = of(w);
      // Escape closes the window only while the cursor is free: locked, Escape is how the user
      // gets it back. The lock as last reported, not as now: a browser has already ended the
      // lock by the time its Escape keydown arrives.
      if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS && !self.cursorLocked_)
        glfwSetWindowShouldClose(w, GLFW_TRUE);
      const Key k = toKey(key);
      if (k == Key::Unknown) return;
      self.events_.push_back(action == GLFW_PRESS ? InputEvent::keyDown(k) : InputEvent::keyUp(k));
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
      MouseButton b;
      if (!toButton(button, b)) return;
      of(w).events_.push_back(action == GLFW_PRESS ? InputEvent::buttonDown(b)
                                                   : InputEvent::buttonUp(b));
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
      of(w).events_.push_back(InputEvent::cursorMoved(x, y));
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double dx, double dy) {
      of(w).events_.push_back(InputEvent::scrolled(dx, dy));
    });
    glfwSetWindowFocusCallback(window_, [](GLFWwindow* w, int focused) {
      if (!focused) of(w).events_.push_back(InputEvent::focusLost());
    });
  }

  // Reports the lock as the platform has it, which is not always what was asked: a browser
  // grants pointer lock later, may refuse it, and ends it on Escape without telling GLFW's
  // callbacks (the port's glfwGetInputMode reads the page's pointer-lock state).
  void reportCursorLock() {
    const bool locked = glfwGetInputMode(window_, GLFW_CURSOR) == GLFW_CURSOR_DISABLED;
    if (locked == cursorLocked_) return;
    cursorLocked_ = locked;
    events_.push_back(InputEvent::cursorLockChanged(locked));
  }

  GLFWwindow* window_ = nullptr;
  std::vector<InputEvent> events_;  // since the last drain; callbacks append
  bool cursorLocked_ = false;       // as last reported
};

}  // namespace

std::unique_ptr<Context> createWindowContext(const ContextOptions& options, Api api,
                                             std::string& error) {
  auto ctx = std::make_unique<GlfwContext>();
  if (!ctx->create(options, api, error)) return nullptr;
  return ctx;
}

}  // namespace td::platform
