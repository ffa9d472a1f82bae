#pragma once
#include <string>
#include <vector>

namespace td::cli {

// `teardrop gen-city --scale S --out DIR [--seed N] [--quiet]`: writes the generated city as
// DIR/city.obj + city.mtl + city_atlas.png. Returns the process exit code.
int genCityCommand(const std::vector<std::string>& args);

}  // namespace td::cli
