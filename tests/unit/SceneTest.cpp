#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scene/MeshRenderer.h"
#include "scene/Camera.h"
#include "scene/Light.h"
#include "scene/Mesh.h"
#include "scene/Scene.h"
#include "scene/Script.h"

namespace td {
namespace {

TEST(GameObject, HasATransformFromBirth) {
  GameObject o("thing");
  EXPECT_EQ(o.getComponent<Transform>(), &o.transform());
  EXPECT_EQ(&o.transform().owner(), &o);
  EXPECT_EQ(o.addComponent<Transform>(), &o.transform());  // never a second one
}

TEST(GameObject, AddAndGetComponents) {
  GameObject o;
  EXPECT_EQ(o.getComponent<Camera>(), nullptr);
  Camera* c = o.addComponent<Camera>();
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(&c->owner(), &o);
  EXPECT_EQ(o.getComponent<Camera>(), c);
  EXPECT_EQ(o.addComponent<Camera>(), c);  // one Camera per object
  EXPECT_EQ(o.getComponents<Camera>().size(), 1u);
  Mesh* m = o.addComponent<Mesh>();
  MeshRenderer* r = o.addComponent<MeshRenderer>();
  EXPECT_EQ(o.getComponent<Mesh>(), m);
  EXPECT_EQ(o.getComponent<MeshRenderer>(), r);
  EXPECT_EQ(o.getComponent<Light>(), nullptr);
}

// Records every lifecycle call into a shared log.
class Recorder : public Script {
 public:
  Recorder(GameObject& o, std::vector<std::string>& log, std::string tag)
      : Script(o), log_(log), tag_(std::move(tag)) {}
  void setup() override { log_.push_back(tag_ + ".setup"); }
  void update() override { log_.push_back(tag_ + ".update"); }
  void clean() override { log_.push_back(tag_ + ".clean"); }

 private:
  std::vector<std::string>& log_;
  std::string tag_;
};

TEST(Script, AnyNumberPerObjectRunInOrderWithFullLifecycle) {
  Scene scene;
  std::vector<std::string> log;
  GameObject& o = scene.createObject("o");
  o.addComponent<Recorder>(log, "a");
  o.addComponent<Recorder>(log, "b");
  EXPECT_EQ(o.scripts().size(), 2u);
  scene.updateScripts(0.016);
  scene.updateScripts(0.016);
  scene.cleanScripts();
  scene.cleanScripts();  // clean runs once
  const std::vector<std::string> expected = {"a.setup", "a.update", "b.setup", "b.update",
                                             "a.update", "b.update", "a.clean", "b.clean"};
  EXPECT_EQ(log, expected);
}

TEST(Script, DisabledScriptsAndInactiveObjectsDoNotRun) {
  Scene scene;
  std::vector<std::string> log;
  GameObject& o = scene.createObject("o");
  Recorder* a = o.addComponent<Recorder>(log, "a");
  a->setEnabled(false);
  GameObject& p = scene.createObject("p");
  p.addComponent<Recorder>(log, "p");
  p.setActive(false);
  scene.updateScripts(0.016);
  scene.cleanScripts();  // never set up, so never cleaned
  EXPECT_TRUE(log.empty());
}

// A script that adds another script to its object the first time it runs.
class Spawner : public Script {
 public:
  Spawner(GameObject& o, std::vector<std::string>& log) : Script(o), log_(log) {}
  void update() override {
    if (!spawned_) owner().addComponent<Recorder>(log_, "late");
    spawned_ = true;
  }

 private:
  std::vector<std::string>& log_;
  bool spawned_ = false;
};

TEST(Script, ScriptsAddedWhileRunningAreSetUpBeforeTheirFirstUpdate) {
  Scene scene;
  std::vector<std::string> log;
  scene.createObject("o").addComponent<Spawner>(log);
  scene.updateScripts(0.016);
  scene.updateScripts(0.016);
  const std::vector<std::string> expected = {"late.setup", "late.update", "late.update"};
  EXPECT_EQ(log, expected);
}

class DeltaProbe : public Script {
 public:
  using Script::Script;
  void update() override { seen = deltaTime(); }
  double seen = -1;
};

TEST(Script, SeesTheFrameDeltaTime) {
  Scene scene;
  DeltaProbe* p = scene.createObject("o").addComponent<DeltaProbe>();
  scene.updateScripts(0.025);
  EXPECT_DOUBLE_EQ(p->seen, 0.025);
  GameObject loose;  // outside a scene: no clock
  EXPECT_EQ(loose.addComponent<DeltaProbe>()->deltaTime(), 0.0);
}

TEST(Scene, CurrentCameraIsTheFirstEnabledOne) {
  Scene scene;
  EXPECT_EQ(scene.currentCamera(), nullptr);
  Camera* a = scene.createObject("a").addComponent<Camera>();
  Camera* b = scene.createObject("b").addComponent<Camera>();
  EXPECT_EQ(scene.currentCamera(), a);
  a->setEnabled(false);
  EXPECT_EQ(scene.currentCamera(), b);
  a->setEnabled(true);
  a->owner().setActive(false);
  EXPECT_EQ(scene.currentCamera(), b);
}

TEST(Scene, FindsObjectsAndLights) {
  Scene scene;
  scene.createObject("x");
  GameObject& l = scene.createObject("lamp");
  l.addComponent<Light>();
  EXPECT_EQ(scene.find("lamp"), &l);
  EXPECT_EQ(scene.find("nope"), nullptr);
  EXPECT_EQ(scene.lights().size(), 1u);
  l.getComponent<Light>()->setEnabled(false);
  EXPECT_TRUE(scene.lights().empty());
}

TEST(MeshRenderer, OneMaterialForAllShapesOrOnePerShape) {
  GameObject o;
  MeshRenderer* r = o.addComponent<MeshRenderer>();
  EXPECT_EQ(r->materialFor(0), nullptr);
  auto a = Material::basic({1, 0, 0}), b = Material::phong({0, 1, 0});
  r->setMaterial(a);
  EXPECT_EQ(r->materialFor(3), a.get());
  r->setMaterials({a, b});
  EXPECT_EQ(r->materialFor(0), a.get());
  EXPECT_EQ(r->materialFor(1), b.get());
}

}  // namespace
}  // namespace td
