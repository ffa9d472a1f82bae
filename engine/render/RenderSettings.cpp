#include "RenderSettings.h"

#include "OutputSettings.h"
#include "core/NameTable.h"

namespace td {

namespace {
const NamedValue<RenderPath> kPaths[] = {
    {RenderPath::Forward, "forward"}, {RenderPath::Deferred, "deferred"}, {RenderPath::DeferredSsao, "ssao"}};
const NamedValue<VisMode> kViews[] = {{VisMode::Lit, "lit"},           {VisMode::Normals, "normals"},
                                      {VisMode::Positions, "positions"}, {VisMode::Albedo, "albedo"},
                                      {VisMode::Material, "material"},   {VisMode::Ao, "ao"}};
// "thesis" is wide's first name (docs/history.md), still accepted.
const NamedValue<GBufferLayout> kLayouts[] = {
    {GBufferLayout::Wide, "wide"}, {GBufferLayout::Compact, "compact"}, {GBufferLayout::Wide, "thesis"}};
const NamedValue<ToneMap> kToneMaps[] = {{ToneMap::None, "none"}, {ToneMap::Neutral, "neutral"}, {ToneMap::Aces, "aces"}};
}  // namespace

const char* renderPathName(RenderPath p) { return nameIn(kPaths, p); }
bool parseRenderPath(const std::string& name, RenderPath& out) { return parseIn(kPaths, name, out); }
const char* visModeName(VisMode v) { return nameIn(kViews, v); }
bool parseVisMode(const std::string& name, VisMode& out) { return parseIn(kViews, name, out); }
const char* gbufferLayoutName(GBufferLayout l) { return nameIn(kLayouts, l); }
bool parseGBufferLayout(const std::string& name, GBufferLayout& out) { return parseIn(kLayouts, name, out); }
const char* toneMapName(ToneMap t) { return nameIn(kToneMaps, t); }
bool parseToneMap(const std::string& name, ToneMap& out) { return parseIn(kToneMaps, name, out); }

}  // namespace td
