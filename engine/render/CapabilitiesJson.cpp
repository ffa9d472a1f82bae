#include "CapabilitiesJson.h"

#include "core/Json.h"

namespace td {

std::string capabilitiesJson(const platform::Capabilities& caps) {
  JsonWriter j;
  j.beginObject().field("api", platform::apiName(caps.api)).field("version", caps.version);
  j.field("renderer", caps.renderer).field("vendor", caps.vendor).field("glsl", caps.shadingLanguage);
  j.key("limits").beginObject();
  for (const platform::LimitEntry& l : platform::limitTable()) j.field(l.key, caps.limits.*l.value);
  j.field("max_texture_anisotropy", double(caps.limits.maxTextureAnisotropy)).endObject();
  j.key("features").beginObject();
  for (const platform::FeatureEntry& f : platform::featureTable()) {
    const platform::Capabilities::Feature& v = caps.*f.feature;
    j.key(f.key).beginObject().field("available", v.available).field("reason", v.reason).endObject();
  }
  j.endObject().key("formats").beginObject();
  for (const platform::FormatEntry& f : platform::formatTable()) j.field(f.key, platform::formatName(caps.formats.*f.format));
  j.endObject().key("extensions").beginArray();
  for (const std::string& e : caps.extensions) j.value(e);
  j.endArray().key("disabled_extensions").beginArray();
  for (const std::string& e : caps.disabledExtensions) j.value(e);
  j.endArray().endObject();
  return j.str();
}

}  // namespace td
