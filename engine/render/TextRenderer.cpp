#include "TextRenderer.h"

#include <cstddef>
#include <vector>

#include "SceneRenderer.h"
#include "platform/gl.h"
#include "scene/GuiText.h"
#include "scene/Scene.h"

namespace td {

namespace {
struct TextVertex {
  float x, y, u, v;
  float r, g, b, a;
};
}  // namespace

TextRenderer::TextRenderer(ShaderLibrary& shaders, GpuMemory& memory, std::string defaultFont)
    : shaders_(shaders), memory_(memory), defaultFont_(std::move(defaultFont)) {}

TextRenderer::~TextRenderer() {
  for (auto& [path, f] : fonts_) {
    if (f.texture) glDeleteTextures(1, &f.texture);
    memory_.textureBytes -= f.bytes;
  }
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  memory_.bufferBytes -= vboBytes_;
}

TextRenderer::Font* TextRenderer::font(const std::string& requested, std::string& error) {
  const std::string path = requested.empty() ? defaultFont_ : requested;
  auto it = fonts_.find(path);
  if (it != fonts_.end()) return &it->second;
  Font f;
  f.atlas = FontAtlas::load(path, error);
  if (!f.atlas) return nullptr;
  return &(fonts_[path] = std::move(f));
}

bool TextRenderer::hasText(const Scene& scene) {
  for (const auto& object : scene.objects()) {
    if (!object->active()) continue;
    const GuiText* t = object->getComponent<GuiText>();
    if (t && t->enabled() && !t->text.empty()) return true;
  }
  return false;
}

bool TextRenderer::render(Scene& scene, const RenderTarget& target, FrameStats& stats,
                          std::string& error) {
  std::map<Font*, std::vector<TextVertex>> batches;
  for (const auto& object : scene.objects()) {
    if (!object->active()) continue;
    GuiText* t = object->getComponent<GuiText>();
    if (!t || !t->enabled() || t->text.empty()) continue;
    Font* f = font(t->font, error);
    if (!f) return false;
    const TextLayout layout = f->atlas->layout(t->text, t->size, t->position.x, t->position.y);
    auto& vertices = batches[f];
    for (const GlyphQuad& q : layout.quads) {
      const TextVertex c[4] = {{q.x0, q.y0, q.u0, q.v0, t->color.r, t->color.g, t->color.b, t->color.a},
                               {q.x1, q.y0, q.u1, q.v0, t->color.r, t->color.g, t->color.b, t->color.a},
                               {q.x1, q.y1, q.u1, q.v1, t->color.r, t->color.g, t->color.b, t->color.a},
                               {q.x0, q.y1, q.u0, q.v1, t->color.r, t->color.g, t->color.b, t->color.a}};
      // Two triangles, counter-clockwise on screen (y down flips the winding: no culling).
      for (int i : {0, 2, 1, 0, 3, 2}) vertices.push_back(c[i]);
    }
  }
  if (batches.empty()) return true;
  Shader* program = shaders_.get("text", {}, error);
  if (!program) return false;
  if (!vao_) {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(TextVertex), nullptr);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(TextVertex),
                          reinterpret_cast<void*>(offsetof(TextVertex, u)));
    glEnableVertexAttribArray(4);
    glVertexAttribPointer(4, 4, GL_FLOAT, GL_FALSE, sizeof(TextVertex),
                          reinterpret_cast<void*>(offsetof(TextVertex, r)));
  }
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  glViewport(0, 0, target.width, target.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(program->program());
  glUniform2f(program->uniform("td_viewportSize"), float(target.width), float(target.height));
  glUniform1i(program->uniform("td_atlas"), 0);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  for (auto& [f, vertices] : batches) {
    if (vertices.empty()) continue;
    glActiveTexture(GL_TEXTURE0);
    if (!f->texture) {
      glGenTextures(1, &f->texture);
      glBindTexture(GL_TEXTURE_2D, f->texture);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      f->bytes = int64_t(f->atlas->size()) * f->atlas->size();
      memory_.textureBytes += f->bytes;
    }
    glBindTexture(GL_TEXTURE_2D, f->texture);
    if (f->uploadedVersion != f->atlas->version()) {
      // R8 is core in GL 3.0 and GLES 3.0: one byte of coverage per texel.
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, f->atlas->size(), f->atlas->size(), 0, GL_RED,
                   GL_UNSIGNED_BYTE, f->atlas->pixels().data());
      f->uploadedVersion = f->atlas->version();
    }
    const auto bytes = GLsizeiptr(vertices.size() * sizeof(TextVertex));
    if (bytes > vboBytes_) {
      memory_.bufferBytes += bytes - vboBytes_;
      vboBytes_ = bytes;
      glBufferData(GL_ARRAY_BUFFER, bytes, nullptr, GL_DYNAMIC_DRAW);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, vertices.data());
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size()));
    ++stats.drawCalls;
    stats.triangles += int64_t(vertices.size() / 3);
  }
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glUseProgram(0);
  return true;
}

}  // namespace td
