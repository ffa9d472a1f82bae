#include "RenderSettings.h"
#include "OutputSettings.h"

namespace td {

const char* renderPathName(RenderPath p) {
  switch (p) {
    case RenderPath::Forward: return "forward";
    case RenderPath::Deferred: return "deferred";
    case RenderPath::DeferredSsao: return "ssao";
  }
  return "forward";
}

bool parseRenderPath(const std::string& name, RenderPath& out) {
  for (RenderPath p : {RenderPath::Forward, RenderPath::Deferred, RenderPath::DeferredSsao})
    if (name == renderPathName(p)) {
      out = p;
      return true;
    }
  return false;
}

const char* visModeName(VisMode v) {
  switch (v) {
    case VisMode::Lit: return "lit";
    case VisMode::Normals: return "normals";
    case VisMode::Positions: return "positions";
    case VisMode::Albedo: return "albedo";
    case VisMode::Material: return "material";
    case VisMode::Ao: return "ao";
  }
  return "lit";
}

bool parseVisMode(const std::string& name, VisMode& out) {
  for (VisMode v : {VisMode::Lit, VisMode::Normals, VisMode::Positions, VisMode::Albedo,
                    VisMode::Material, VisMode::Ao})
    if (name == visModeName(v)) {
      out = v;
      return true;
    }
  return false;
}

const char* gbufferLayoutName(GBufferLayout l) { return l == GBufferLayout::Wide ? "wide" : "compact"; }

bool parseGBufferLayout(const std::string& name, GBufferLayout& out) {
  // "thesis" is wide's first name (docs/history.md), still accepted.
  if (name == "wide" || name == "thesis") out = GBufferLayout::Wide;
  else if (name == "compact") out = GBufferLayout::Compact;
  else return false;
  return true;
}

const char* toneMapName(ToneMap t) {
  switch (t) {
    case ToneMap::None: return "none";
    case ToneMap::Neutral: return "neutral";
    case ToneMap::Aces: return "aces";
  }
  return "none";
}

bool parseToneMap(const std::string& name, ToneMap& out) {
  for (ToneMap t : {ToneMap::None, ToneMap::Neutral, ToneMap::Aces})
    if (name == toneMapName(t)) {
      out = t;
      return true;
    }
  return false;
}

}  // namespace td
