#pragma once
#include <string>
#include <vector>

namespace td::cli {

// `teardrop convert IN.obj OUT.tdmesh [--compact]`: the binary mesh cache of an OBJ.
int convertCommand(const std::vector<std::string>& args);

}  // namespace td::cli
