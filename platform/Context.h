#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "Capabilities.h"
#include "ContextOptions.h"

namespace td::platform {

// A render target owned by the platform (the offscreen output of a headless context).
struct OwnedTarget {
  std::string name, format;
  int width = 0, height = 0;
  uint64_t bytes = 0;
};

// One interface over EGL-headless, a native GLFW window and the browser's canvas. Contexts
// override only what differs; the engine sees nothing else of the platform.
class Context {
 public:
  virtual ~Context() = default;
  const Capabilities& capabilities() const { return caps_; }

  virtual int width() const = 0;
  virtual int height() const = 0;
  // The framebuffer that receives the final image: 0 for a window, an FBO when headless.
  virtual unsigned outputFramebuffer() const = 0;
  // Processes window events. False once the user asked to close.
  virtual bool pollEvents() { return true; }
  virtual void present() {}
  // Headless contexts reallocate their output; windows follow the user instead.
  virtual bool resize(int width, int height, std::string& error) { return true; }
  virtual std::vector<OwnedTarget> ownedTargets() const { return {}; }
  // Reads the output as tightly packed RGBA8, top row first.
  bool readOutput(std::vector<uint8_t>& rgba) const;
  // Reads a float output as RGBA floats, top row first (false for 8-bit outputs).
  bool readOutputFloat(std::vector<float>& rgba) const;
  virtual bool hasFloatOutput() const { return false; }

 protected:
  Capabilities caps_;
};

// Creates the context `options` asks for and makes it current. Returns null and sets `error`
// (naming the API and the EGL/GLFW cause) when that is impossible.
std::unique_ptr<Context> createContext(const ContextOptions& options, std::string& error);

}  // namespace td::platform
