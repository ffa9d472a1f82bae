#pragma once
#include <functional>
#include <string>
#include <vector>

#include "RenderPass.h"

namespace td {

class Shader;

// A pass that draws one full-screen triangle with one program into one colour target, reading
// graph targets through samplers: the AO passes, the deferred lighting, the output and the
// post effects. The program is `shader` under `defines` (ShaderLibrary variants).
class FullScreenPass : public RenderPass {
 public:
  struct Input {
    std::string sampler;  // the program's sampler uniform
    RenderGraph::Resource resource;
  };
  FullScreenPass(std::string name, std::string shader, std::vector<std::string> defines,
                 std::vector<Input> inputs, RenderGraph::Resource output);

  // The pass's own uniforms, set with its program bound, before the draw (optional).
  std::function<void(PassContext&, const Shader&)> uniforms;

  void declare(RenderGraph::PassBuilder& b) const override;
  bool execute(PassContext& ctx) override;

 private:
  std::string shader_;
  std::vector<std::string> defines_;
  std::vector<Input> inputs_;
  RenderGraph::Resource output_;
};

}  // namespace td
