#pragma once
#include <string>

namespace td {

// How the renderer decides an effect that the scene's content may or may not need (occlusion
// culling, sun shadows, ambient occlusion): Auto runs it when the frame's content calls for it,
// by the effect's stated rule, and the frame statistics' `effects` say why; On and Off force
// it. Every such setting is spelled "auto", "on" or "off" in options, scene files and create().
enum class EffectMode { Auto, On, Off };
const char* effectModeName(EffectMode m);  // "auto", "on", "off"
bool parseEffectMode(const std::string& name, EffectMode& out);

}  // namespace td
