#pragma once
#include <string>

#include "EffectMode.h"

namespace td {

// How the scene becomes a picture. Forward shades each object as it is drawn; deferred writes
// a G-buffer first and lights every pixel once in a full-screen pass.
enum class RenderPath { Forward, Deferred, DeferredSsao };
const char* renderPathName(RenderPath p);  // "forward", "deferred", "ssao"
bool parseRenderPath(const std::string& name, RenderPath& out);

// How the G-buffer stores a surface. Wide: the packed RGBA32UI (half albedo and normal) plus
// a position target (RGBA32F, or a fallback); 36 bytes a pixel with RGBA32F. Compact: the same
// packed target with an octahedral 16-bit normal, positions rebuilt from the depth buffer;
// 20 bytes a pixel. Their errors against float32 are stated in docs/gbuffer.md and tested.
// (Wide was first called "thesis", after the document Teardrop began as, docs/history.md;
// the parsers still accept that name.)
enum class GBufferLayout { Wide, Compact };
const char* gbufferLayoutName(GBufferLayout l);  // "wide", "compact"
bool parseGBufferLayout(const std::string& name, GBufferLayout& out);

// What the deferred lighting pass shows: the lit image, or one G-buffer channel.
enum class VisMode { Lit = 0, Normals = 1, Positions = 2, Albedo = 3, Material = 4, Ao = 5 };
const char* visModeName(VisMode v);
bool parseVisMode(const std::string& name, VisMode& out);

// Occlusion culling of mesh chunks (OcclusionCuller): chunks hidden behind nearer ones in the
// last frame's queries are skipped. Auto turns it on for frames with at least
// EngineOptions::occlusionAutoChunks (default kAutoOcclusionChunks) chunks in the frustum (a
// model big enough to hide much of itself). Its cost and its error while the camera moves
// (one frame late) are in docs/occlusion.md; the threshold's sweep in `teardrop report`.
using OcclusionMode = EffectMode;
inline constexpr int kAutoOcclusionChunks = 64;
inline constexpr int kMaxAutoOcclusionChunks = 1 << 20;  // a bound for the option's parsers
inline const char* occlusionModeName(OcclusionMode m) { return effectModeName(m); }
inline bool parseOcclusionMode(const std::string& name, OcclusionMode& out) { return parseEffectMode(name, out); }

}  // namespace td
