#include "ForwardRenderer.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "GpuMesh.h"
#include "Renderer.h"
#include "platform/gl.h"
#include "scene/Camera.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "scene/Scene.h"

namespace td {

namespace {
float linearToSrgb(float c) {
  c = std::clamp(std::isfinite(c) ? c : 0.0f, 0.0f, 1.0f);
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}
}  // namespace

ForwardRenderer::ForwardRenderer(const platform::Capabilities& caps) : caps_(caps) {
  defaultMaterial_.name = "default";
}

ForwardRenderer::~ForwardRenderer() = default;

std::vector<std::string> ForwardRenderer::programNames() const {
  std::vector<std::string> names;
  for (const auto& [key, shader] : programs_) names.push_back(key);
  return names;
}

Shader* ForwardRenderer::program(const Material& m, std::string& error) {
  std::vector<std::string> defines;
  if (m.texture) defines.push_back("TD_TEXTURED");
  std::string key = shadingModelName(m.model);
  for (const auto& d : defines) key += "+" + d;
  auto it = programs_.find(key);
  if (it != programs_.end()) return it->second.get();
  auto shader = Shader::load(caps_.api, shadingModelName(m.model), defines, error);
  if (!shader) return nullptr;
  return (programs_[key] = std::move(shader)).get();
}

bool ForwardRenderer::render(Scene& scene, const RenderTarget& target, FrameStats& stats,
                             std::string& error) {
  stats = FrameStats{};
  if (target.width <= 0 || target.height <= 0) {
    // Nothing to draw into (a minimised window, a 0x0 target): not an error.
    stats.culledPasses.push_back("forward");
    stats.memory = memory_;
    return true;
  }
  stats.passes.push_back("forward");
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  glViewport(0, 0, target.width, target.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glDisable(GL_BLEND);
  // Shaders write sRGB-encoded colour (portable: default framebuffers differ in sRGB support
  // between GL, GLES and WebGL), so the clear colour is encoded the same way.
  const glm::vec3 bg = scene.background;
  glClearColor(linearToSrgb(bg.r), linearToSrgb(bg.g), linearToSrgb(bg.b), 1.0f);
  glClearDepthf(1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  Camera* camera = scene.currentCamera();
  if (camera) {
    camera->setAspectFromSize(target.width, target.height);
    const glm::mat4 viewProj = camera->projectionMatrix() * camera->viewMatrix();
    const glm::vec3 cameraPos = camera->owner().transform().worldPosition();

    // Lights, in world space. w = 0: direction towards the light; w = 1: position.
    glm::vec4 lightVec[kMaxLights];
    glm::vec3 lightAmbient[kMaxLights], lightDiffuse[kMaxLights], lightSpecular[kMaxLights];
    float lightRange[kMaxLights];
    int lightCount = 0;
    for (Light* l : scene.lights()) {
      if (lightCount == kMaxLights) break;
      const Transform& t = l->owner().transform();
      const glm::mat4 w = t.worldMatrix();
      if (l->type == Light::Type::Directional) {
        glm::vec3 towards = -glm::vec3(w * glm::vec4(0, 0, -1, 0));
        const float len = glm::length(towards);
        lightVec[lightCount] = glm::vec4(len > 0 ? towards / len : glm::vec3(0, 1, 0), 0.0f);
      } else {
        lightVec[lightCount] = glm::vec4(glm::vec3(w[3]), 1.0f);
      }
      lightAmbient[lightCount] = l->ambient * l->intensity;
      lightDiffuse[lightCount] = l->diffuse * l->intensity;
      lightSpecular[lightCount] = l->specular * l->intensity;
      lightRange[lightCount] = std::max(l->range, 1e-4f);
      ++lightCount;
    }

    for (const auto& object : scene.objects()) {
      if (!object->active()) continue;
      Mesh* mesh = object->getComponent<Mesh>();
      Renderer* renderer = object->getComponent<Renderer>();
      if (!mesh || !renderer || !renderer->enabled() || !mesh->enabled() || !mesh->data())
        continue;
      const GpuMesh& gpu = mesh->gpu(memory_);
      const glm::mat4 model = object->transform().worldMatrix();
      // Inverse-transpose keeps normals perpendicular under non-uniform scale.
      const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(model)));
      ++stats.objectsDrawn;
      for (size_t i = 0; i < gpu.shapes().size(); ++i) {
        const auto& shape = gpu.shapes()[i];
        if (shape.indexCount == 0) continue;
        const Material* m = renderer->materialFor(i);
        if (!m) m = &defaultMaterial_;
        Shader* shader = program(*m, error);
        if (!shader) return false;
        glUseProgram(shader->program());
        glUniformMatrix4fv(shader->uniform("u_model"), 1, GL_FALSE, glm::value_ptr(model));
        glUniformMatrix4fv(shader->uniform("u_viewProj"), 1, GL_FALSE, glm::value_ptr(viewProj));
        glUniformMatrix3fv(shader->uniform("u_normalMatrix"), 1, GL_FALSE,
                           glm::value_ptr(normalMatrix));
        glUniform3fv(shader->uniform("u_color"), 1, glm::value_ptr(m->color));
        if (m->model == ShadingModel::Phong) {
          glUniform3fv(shader->uniform("u_cameraPos"), 1, glm::value_ptr(cameraPos));
          glUniform3fv(shader->uniform("u_ambient"), 1, glm::value_ptr(m->ambient));
          glUniform3fv(shader->uniform("u_specular"), 1, glm::value_ptr(m->specular));
          glUniform1f(shader->uniform("u_specularPower"), m->specularPower);
          glUniform1i(shader->uniform("u_lightCount"), lightCount);
          if (lightCount > 0) {
            glUniform4fv(shader->uniform("u_lightVector"), lightCount, &lightVec[0].x);
            glUniform3fv(shader->uniform("u_lightAmbient"), lightCount, &lightAmbient[0].x);
            glUniform3fv(shader->uniform("u_lightDiffuse"), lightCount, &lightDiffuse[0].x);
            glUniform3fv(shader->uniform("u_lightSpecular"), lightCount, &lightSpecular[0].x);
            glUniform1fv(shader->uniform("u_lightRange"), lightCount, lightRange);
          }
        }
        if (m->texture) {
          m->texture->bind(0, memory_);
          glUniform1i(shader->uniform("u_texture"), 0);
        }
        glBindVertexArray(shape.vao);
        glDrawElements(GL_TRIANGLES, shape.indexCount, GL_UNSIGNED_INT, nullptr);
        ++stats.drawCalls;
        stats.triangles += shape.indexCount / 3;
      }
    }
    glBindVertexArray(0);
    glUseProgram(0);
  }
  stats.memory = memory_;
  stats.programs = programNames();
  const GLenum glError = glGetError();
  if (glError != GL_NO_ERROR) {
    error = "forward pass: GL error 0x" + std::to_string(glError);
    return false;
  }
  return true;
}

}  // namespace td
