#include "RenderGraph.h"

#include <algorithm>

namespace td {

RenderGraph::Resource RenderGraph::importOutput(const std::string& name) {
  resources_.push_back({name, {platform::TextureFormat::RGBA8, 1.0f}, true});
  return Resource(resources_.size() - 1);
}

RenderGraph::Resource RenderGraph::createTexture(const std::string& name, TextureDesc desc) {
  resources_.push_back({name, std::move(desc), false});
  return Resource(resources_.size() - 1);
}

void RenderGraph::addPass(const std::string& name, const std::function<void(PassBuilder&)>& declare,
                          std::function<void()> run) {
  PassBuilder b;
  if (declare) declare(b);
  passes_.push_back({name, std::move(b.reads), std::move(b.writes), std::move(run)});
}

RenderGraph::Plan RenderGraph::compile() const {
  Plan plan;
  // What no plan can run with: a handle this graph never made (from another graph, or a
  // stale one), and two resources of one name (the passes' work finds targets by name).
  for (const Pass& p : passes_)
    for (const std::vector<Resource>* list : {&p.reads, &p.writes})
      for (Resource r : *list)
        if (r < 0 || size_t(r) >= resources_.size()) {
          plan.ok = false;
          plan.error = "pass '" + p.name + "' names resource #" + std::to_string(r) + ", which this graph does not have";
          return plan;
        }
  for (size_t a = 0; a < resources_.size(); ++a)
    for (size_t b = a + 1; b < resources_.size(); ++b)
      if (resources_[a].name == resources_[b].name) {
        plan.ok = false;
        plan.error = "two resources are named '" + resources_[a].name + "'";
        return plan;
      }
  // Walk backwards from the imported outputs: a pass is needed when it writes something a
  // needed pass (or the output) reads. A pass that reads and writes the same resource (a
  // blend onto the output) keeps the earlier writers of that resource needed too.
  std::vector<bool> needed(resources_.size(), false), live(passes_.size(), false);
  for (size_t r = 0; r < resources_.size(); ++r) needed[r] = resources_[r].imported;
  for (size_t i = passes_.size(); i-- > 0;) {
    const Pass& p = passes_[i];
    const bool writesNeeded = std::any_of(p.writes.begin(), p.writes.end(),
                                          [&](Resource r) { return needed[size_t(r)]; });
    if (!writesNeeded) continue;
    live[i] = true;
    for (Resource r : p.reads) needed[size_t(r)] = true;
  }
  std::vector<bool> written(resources_.size(), false), touched(resources_.size(), false);
  for (size_t i = 0; i < passes_.size(); ++i) {
    const Pass& p = passes_[i];
    if (!live[i]) {
      plan.culledNames.push_back(p.name);
      continue;
    }
    for (Resource r : p.reads) {
      if (!written[size_t(r)] && !resources_[size_t(r)].imported && plan.ok) {
        plan.ok = false;
        plan.error = "pass '" + p.name + "' reads '" + resources_[size_t(r)].name +
                     "', which no earlier pass writes";
      }
      touched[size_t(r)] = true;
    }
    for (Resource r : p.writes) {
      written[size_t(r)] = true;
      touched[size_t(r)] = true;
    }
    plan.passes.push_back(int(i));
    plan.passNames.push_back(p.name);
  }
  for (size_t r = 0; r < resources_.size(); ++r)
    if (touched[r] && !resources_[r].imported) plan.textures.push_back(Resource(r));
  return plan;
}

std::vector<std::string> RenderGraph::declaredNames(const std::string& pass) const {
  std::vector<std::string> names;
  for (const Pass& p : passes_)
    if (p.name == pass) {
      for (Resource r : p.reads) names.push_back(resources_[size_t(r)].name);
      for (Resource r : p.writes) names.push_back(resources_[size_t(r)].name);
    }
  return names;
}

bool RenderGraph::declares(int pass, Resource r) const {
  if (pass < 0 || size_t(pass) >= passes_.size()) return false;
  const Pass& p = passes_[size_t(pass)];
  return std::find(p.reads.begin(), p.reads.end(), r) != p.reads.end() ||
         std::find(p.writes.begin(), p.writes.end(), r) != p.writes.end();
}

void RenderGraph::execute(const Plan& plan, const std::function<void(int, bool)>& around) const {
  for (int i : plan.passes) {
    const Pass& p = passes_[size_t(i)];
    if (!p.run) continue;
    if (around) around(i, true);
    p.run();
    if (around) around(i, false);
  }
}

}  // namespace td
