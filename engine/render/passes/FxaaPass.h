#pragma once
#include "FrameGraph.h"
#include "render/OutputSettings.h"

namespace td {

// Post anti-aliasing (shaders_es/fxaa.frag): `picture`, sampled bilinearly (its target must
// be created `filtered`), smoothed along its edges into `into`, sRGB-encoded on the way out
// (`exactSrgb`: by pow()). `linearInput`: the picture holds light (RGBA16F); else it is
// encoded (RGBA8, where half floats do not render) and decoded as it is read. The worked
// example of docs/adding-a-pass.md.
void addFxaaPass(FrameGraph& frame, RenderGraph::Resource picture, RenderGraph::Resource into,
                 const OutputSettings& settings, bool linearInput, bool exactSrgb);

}  // namespace td
