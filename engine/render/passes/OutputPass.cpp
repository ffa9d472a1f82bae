#include "OutputPass.h"

#include "FullScreenPass.h"

namespace td {

void addOutputPass(FrameGraph& frame, RenderGraph::Resource sceneColor, RenderGraph::Resource picture,
                   std::vector<std::string> defines) {
  frame.add(std::make_unique<FullScreenPass>("output", "output", std::move(defines),
                                             std::vector<FullScreenPass::Input>{{"td_sceneColor", sceneColor}}, picture));
}

}  // namespace td
