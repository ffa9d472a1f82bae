#pragma once
#include <string>

#include "EffectMode.h"

namespace td {

// How linear scene light becomes the picture (shaders_es/common.glsl td_outputColor, the same
// on the CPU in OutputTransform.h): exposure, then the tone map, then the sRGB encode.
// None clips at 1 (the engine's look before tone maps existed); Neutral is Khronos PBR
// Neutral (colours below 0.76 kept, highlights rolled off), Aces Narkowicz's ACES fit.
enum class ToneMap { None, Neutral, Aces };
const char* toneMapName(ToneMap t);  // "none", "neutral", "aces"
bool parseToneMap(const std::string& name, ToneMap& out);

inline constexpr float kMaxExposure = 65504.0f;  // a bound for the option's parsers

struct OutputSettings {
  float exposure = 1.0f;  // scale of linear light before the tone map, in [0, kMaxExposure]
  ToneMap toneMap = ToneMap::None;
  // The scene colour kept linear in an RGBA16F target, converted by the output pass. Auto: when
  // a pass reads linear colour between the scene and the output (none does yet); otherwise the
  // output transform runs in the passes that write the picture, which is exact (float, no
  // half-float rounding) and costs no target or pass. Where RGBA16F does not render, on folds too.
  EffectMode hdr = EffectMode::Auto;
  // Post anti-aliasing (FXAA, passes/FxaaPass.h). Auto: on for a lit picture; never for the
  // deferred data views (normals, positions...) or a linear output (references, tests).
  // Off by default, as measured by the report's aa section (bench/report/AaSection.cpp): on the
  // city's far view FXAA removes under a tenth of the error against a 16-sample supersampled
  // picture for about 30% more frame time at 640x360 (2.3 times at 1280x720, llvmpipe), so the
  // knee is off. `--aa auto` or `on` asks for it (docs/adding-a-pass.md).
  EffectMode aa = EffectMode::Off;
  // FXAA's knobs: the relative luma contrast below which a pixel is left alone, and how much
  // of a small detail's contrast with its 3x3 neighbourhood is blended away (0: edges only).
  // The defaults are the lowest mean error against a 16-sample supersampled picture of the
  // city's far view among those the aa section tries.
  float fxaaThreshold = 0.125f;
  float fxaaSubpixel = 0.75f;
};

}  // namespace td
