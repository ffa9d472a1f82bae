#pragma once
#include <string>
#include <vector>

#include "FrameGraph.h"

namespace td {

// The output pass (shaders_es/output.frag): the linear scene colour through the output
// transform (exposure, tone map, sRGB encode) into `picture`. `defines` choose the tone map
// and the encode (TD_TONE_MAP, TD_SRGB_EXACT); the exposure comes from the frame block.
void addOutputPass(FrameGraph& frame, RenderGraph::Resource sceneColor, RenderGraph::Resource picture,
                   std::vector<std::string> defines);

}  // namespace td
