#include "EffectMode.h"

#include "core/NameTable.h"

namespace td {

namespace {
const NamedValue<EffectMode> kNames[] = {{EffectMode::Auto, "auto"}, {EffectMode::On, "on"}, {EffectMode::Off, "off"}};
}

const char* effectModeName(EffectMode m) { return nameIn(kNames, m); }
bool parseEffectMode(const std::string& name, EffectMode& out) { return parseIn(kNames, name, out); }

}  // namespace td
