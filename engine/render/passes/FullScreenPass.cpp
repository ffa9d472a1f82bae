#include "FullScreenPass.h"

#include "platform/gl.h"
#include "render/SceneRenderer.h"
#include "render/ShaderLibrary.h"
#include "render/graph/GraphTargets.h"

namespace td {

FullScreenPass::FullScreenPass(std::string name, std::string shader, std::vector<std::string> defines,
                               std::vector<Input> inputs, RenderGraph::Resource output)
    : RenderPass(std::move(name)),
      shader_(std::move(shader)),
      defines_(std::move(defines)),
      inputs_(std::move(inputs)),
      output_(output) {}

void FullScreenPass::declare(RenderGraph::PassBuilder& b) const {
  for (const Input& in : inputs_) b.read(in.resource);
  b.write(output_);
}

bool FullScreenPass::execute(PassContext& ctx) {
  Shader* program = ctx.shaders.get(shader_, defines_, ctx.error);
  if (!program) return false;
  // Every input and the output first: a failure leaves the GL state as it was.
  unsigned textures[16];
  if (inputs_.size() > 16) return ctx.error = "pass '" + name() + "' has more than 16 inputs", false;
  for (size_t i = 0; i < inputs_.size(); ++i)
    if (!(textures[i] = ctx.targets.texture(inputs_[i].resource, ctx.error))) return false;
  RenderTarget into;
  if (!ctx.drawTarget(output_, into)) return false;
  glBindFramebuffer(GL_FRAMEBUFFER, into.framebuffer);
  glViewport(0, 0, into.width, into.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glUseProgram(program->program());
  for (size_t i = 0; i < inputs_.size(); ++i) {
    glActiveTexture(GLenum(GL_TEXTURE0 + i));
    glBindTexture(GL_TEXTURE_2D, textures[i]);
    glUniform1i(program->uniform(inputs_[i].sampler), int(i));
  }
  glActiveTexture(GL_TEXTURE0);
  if (uniforms) uniforms(ctx, *program);
  glBindVertexArray(ctx.emptyVao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glEnable(GL_DEPTH_TEST);
  glUseProgram(0);
  return true;
}

}  // namespace td
