#pragma once
#include "Capabilities.h"

namespace td::platform {

// Clip-space depth for the draws that follow: [0, 1] (glClipControl's GL_ZERO_TO_ONE, which
// reversed-Z needs) or GL's default [-1, 1]; the origin stays lower left. GL 4.5 / ARB: glClipControl; GLES:
// glClipControlEXT; WebGL2: EXT_clip_control's clipControlEXT. False, changing nothing, where the
// context has no clip control (Capabilities::clipControl).
bool setClipDepthZeroToOne(const Capabilities& caps, bool zeroToOne);

}  // namespace td::platform
