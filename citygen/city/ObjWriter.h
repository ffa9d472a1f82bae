#pragma once
#include <cstdint>
#include <string>

#include "citygen/city/Mesher.h"
#include "core/Progress.h"

// The city's text files. Numbers are formatted by hand from integers (sixteenths of a block,
// texcoords in 512ths), so the files are exact and byte-identical everywhere.

namespace td::city {

// Writes the mesh as PATH (through an AtomicFileWriter): positions, texcoords, normals, then
// one `o` group per object with a `usemtl` per material it uses. `bytes` gets the file's size.
// False with `error` from the commit.
bool writeObj(const std::string& path, const CityMesh& mesh, int width, int depth, uint32_t seed,
              ProgressThrottle& progress, uint64_t& bytes, std::string& error);

// The MTL that city.obj names: one material per CityMaterial, all on city_atlas.png.
std::string mtlText();

}  // namespace td::city
