// The first scene of Teardrop's history (docs/history.md), as Teardrop writes it today: a model, a material, a camera,
// and a rotation that is independent of the frame rate.
//   build/native/bin/teardrop-hello            (a window; Escape quits)
//   build/native/bin/teardrop-hello --headless --frames 3 --api gles
#include "Engine.h"
#include "assets/Primitives.h"
#include "render/Material.h"
#include "scene/MeshRenderer.h"
#include "scene/Camera.h"
#include "scene/Light.h"
#include "scene/Mesh.h"

class OurScene : public td::Engine {
 protected:
  void setup() override {
    td::GameObject& ball = createObject("ball");
    ball.addComponent<td::Mesh>()->setData(td::primitives::single(td::primitives::torus(1, 0.4f, 64, 32)));
    ball.addComponent<td::MeshRenderer>()->setMaterial(td::Material::phong(td::srgb(1.0f, 0.08f, 0.58f)));
    ball.transform().translate(0, 0, -5);
    ball_ = &ball;

    createObject("sun").addComponent<td::Light>();
    createObject("camera").addComponent<td::Camera>();
  }

  void update() override {
    // 50 degrees per second, whatever the frame rate.
    ball_->transform().rotate(0, float(50 * deltaTime()), 0);
  }

 private:
  td::GameObject* ball_ = nullptr;
};

TEARDROP_MAIN(OurScene)
