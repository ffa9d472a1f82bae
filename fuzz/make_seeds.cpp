// Writes candidate seeds for every fuzz target into OUT/<target>/, made with the engine's own
// code where the engine writes the format (PNG, .tdmesh, DDS), stb_image_write (the
// engine's image writer library) for BMP, TGA and JPG, and the unit tests' font writer
// (tests/unit/TinyTrueType.h) for fonts. ./teardrop fuzz --make-seeds runs it and then minimises
// the candidates with libFuzzer's -merge into fuzz/corpus/ (see its README).
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <stb/stb_image_write.h>

#include "CraftedCache.h"  // tests/unit: caches with many records naming one string
#include "TinyTrueType.h"  // tests/unit: the font seeds
#include "assets/Dds.h"
#include "assets/MeshCache.h"
#include "assets/ObjLoader.h"
#include "core/Image.h"

namespace fs = std::filesystem;

namespace {

const std::string kModels = std::string(TEARDROP_TESTDATA_DIR) + "/obj/tinyobjloader-models";

void writeBytes(const fs::path& path, const void* data, size_t size) {
  std::ofstream(path, std::ios::binary)
      .write(static_cast<const char*>(data), std::streamsize(size));
}
void writeText(const fs::path& path, const std::string& text) {
  writeBytes(path, text.data(), text.size());
}
std::vector<uint8_t> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A small test card: every channel varies, so no encoder collapses it to a constant.
std::vector<uint8_t> card(int w, int h, int comp) {
  std::vector<uint8_t> px(size_t(w) * h * comp);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < comp; ++c)
        px[(size_t(y) * w + x) * comp + c] = uint8_t(x * 60 + y * 25 + c * 90);
  return px;
}

void put32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = uint8_t(v >> (8 * i));
}
void putBe32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = uint8_t(v >> (24 - 8 * i));
}

bool objAndMtl(const fs::path& out) {
  // The OBJ and MTL files of the tinyobjloader corpus (tests/data/obj, MIT, see its NOTICE).
  fs::create_directories(out / "obj");
  fs::create_directories(out / "mtl");
  for (const auto& e : fs::directory_iterator(kModels)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".obj") fs::copy_file(e.path(), out / "obj" / e.path().filename());
    if (ext == ".mtl") fs::copy_file(e.path(), out / "mtl" / e.path().filename());
  }
  // The material the mtl target's triangle uses, with a texture of each kind and options.
  writeText(out / "mtl" / "m0-textures.mtl",
            "newmtl m0\nKa 0.1 0.1 0.1\nKd 0.8 0.7 0.6\nKs 0.5 0.5 0.5\nNs 32\nd 0.9\nillum 2\n"
            "map_Kd -s 2 2 1 -o 0.5 0 0 diffuse.png\nmap_bump -bm 0.5 normal.png\n"
            "map_d alpha.png\nnewmtl m1\nKd 1 0 0\nTr 0.2\n");
  return true;
}

bool cache(const fs::path& out) {
  fs::create_directories(out / "cache");
  // Small models only (a few KiB each, under the target's max_len): the cube with and without
  // tangents, and the Cornell box for several shapes and materials.
  const std::pair<const char*, bool> models[] = {
      {"cube", false}, {"cube", true}, {"cornell_box", false}};
  for (const auto& [model, tangents] : models) {
    for (const auto encoding : {td::VertexEncoding::Exact, td::VertexEncoding::Compact}) {
      td::ObjLoadOptions options;
      options.encoding = encoding;
      options.tangentsForAll = tangents;
      td::PackedMesh mesh;
      td::ObjLoadReport report;
      std::string error;
      const std::string name = std::string(model) + (tangents ? "-tangents" : "") +
                               (encoding == td::VertexEncoding::Compact ? "-compact" : "") +
                               ".tdmesh";
      if (!td::loadObjPacked(kModels + "/" + model + ".obj", options, mesh, error, &report) ||
          !td::writeMeshCache((out / "cache" / name).string(), mesh, report, error)) {
        std::fprintf(stderr, "fuzz_seeds: %s\n", error.c_str());
        return false;
      }
    }
  }
  return true;
}

bool image(const fs::path& out) {
  const fs::path dir = out / "image";
  fs::create_directories(dir);
  td::Image rgba;
  rgba.width = rgba.height = 4;
  rgba.pixels = card(4, 4, 4);
  std::string error;
  if (!td::writePng((dir / "rgba-4x4.png").string(), rgba, error)) {
    std::fprintf(stderr, "fuzz_seeds: %s\n", error.c_str());
    return false;
  }
  for (int comp = 1; comp <= 3; ++comp) {
    const std::vector<uint8_t> px = card(3, 2, comp);
    stbi_write_png((dir / ("comp" + std::to_string(comp) + "-3x2.png")).string().c_str(), 3, 2,
                   comp, px.data(), 3 * comp);
  }
  const std::vector<uint8_t> rgb = card(4, 4, 3), rgba8 = card(8, 8, 4);
  stbi_write_bmp((dir / "rgb-4x4.bmp").string().c_str(), 4, 4, 3, rgb.data());
  stbi_write_bmp((dir / "rgba-4x4.bmp").string().c_str(), 4, 4, 4, rgba.pixels.data());
  stbi_write_tga_with_rle = 0;
  stbi_write_tga((dir / "raw-4x4.tga").string().c_str(), 4, 4, 4, rgba.pixels.data());
  stbi_write_tga_with_rle = 1;
  stbi_write_tga((dir / "rle-4x4.tga").string().c_str(), 4, 4, 3, rgb.data());
  stbi_write_jpg((dir / "q50-8x8.jpg").string().c_str(), 8, 8, 4, rgba8.data(), 50);
  // A dimension bomb: the 4x4 PNG's header claiming 100000 x 100000 (refused from the header).
  std::vector<uint8_t> bomb = readBytes(dir / "rgba-4x4.png");
  putBe32(bomb, 16, 100000);  // IHDR width, after the 8-byte signature and the chunk head
  putBe32(bomb, 20, 100000);
  writeBytes(dir / "bomb-100000x100000.png", bomb.data(), bomb.size());
  return true;
}

bool dds(const fs::path& out) {
  const fs::path dir = out / "dds";
  fs::create_directories(dir);
  const auto save = [&](const std::string& name, const std::vector<uint8_t>& bytes) {
    writeBytes(dir / name, bytes.data(), bytes.size());
  };
  td::DdsImage rgba;
  rgba.format = td::DdsFormat::RGBA8;
  rgba.width = rgba.height = 4;
  for (int s = 4; s >= 1; s /= 2) rgba.levels.push_back({s, s, card(s, s, 4)});
  save("rgba8-4x4-mips.dds", td::encodeDds(rgba));
  const std::pair<td::DdsFormat, const char*> bcs[] = {{td::DdsFormat::BC1, "bc1"},
                                                       {td::DdsFormat::BC1A, "bc1a"},
                                                       {td::DdsFormat::BC2, "bc2"},
                                                       {td::DdsFormat::BC3, "bc3"}};
  for (const auto& [format, name] : bcs) {
    td::DdsImage bc;
    bc.format = format;
    bc.width = bc.height = 8;
    const size_t block = format == td::DdsFormat::BC1 || format == td::DdsFormat::BC1A ? 8 : 16;
    bc.levels.push_back({8, 8, card(int(block), 4, 1)});  // 2 x 2 blocks
    for (int s = 4; s >= 1; s /= 2) bc.levels.push_back({s, s, card(int(block), 1, 1)});
    save(std::string(name) + "-8x8-mips.dds", td::encodeDds(bc));
  }
  // 24-bit BGR with masks: the encoder writes 32-bit only, so its header is patched.
  td::DdsImage one = rgba;
  one.levels.resize(1);
  one.levels[0].data.clear();
  std::vector<uint8_t> bgr = td::encodeDds(one);
  put32(bgr, 8, 0x1 | 0x2 | 0x4 | 0x8 | 0x1000);  // caps, height, width, pitch, pixel format
  put32(bgr, 20, 4 * 3);
  put32(bgr, 28, 0);
  put32(bgr, 80, 0x40);  // DDPF_RGB, no alpha
  put32(bgr, 88, 24);
  put32(bgr, 92, 0x00ff0000);
  put32(bgr, 96, 0x0000ff00);
  put32(bgr, 100, 0x000000ff);
  put32(bgr, 104, 0);
  const std::vector<uint8_t> px = card(4, 4, 3);
  bgr.insert(bgr.end(), px.begin(), px.end());
  save("bgr24-4x4.dds", bgr);
  // A header claiming 2^31 mip levels (refused: more than the full chain).
  std::vector<uint8_t> mips = td::encodeDds(rgba);
  put32(mips, 8, 0x1 | 0x2 | 0x4 | 0x1000 | 0x20000);
  put32(mips, 28, 0x80000000u);
  save("bomb-2e31-mips.dds", mips);
  return true;
}

bool scene(const fs::path& out) {
  const fs::path dir = out / "scene";
  fs::create_directories(dir);
  const fs::path scenes = fs::path(TEARDROP_TESTDATA_DIR) / ".." / ".." / "scenes";
  fs::copy_file(scenes / "primitives.json", dir / "primitives.json");
  // Each section the reader knows, small, so mutations reach every branch.
  writeText(dir / "renderer.json",
            R"({"version": 1, "background": "#102030", "renderer": {"path": "ssao", "vis": "ao",
"gbuffer": "compact", "occlusion": "auto", "ssao": {"estimator": "horizon", "samples": 8,
"slices": 2, "steps": 4, "radius": 0.5, "bias": 0.02, "intensity": 1}},
"objects": [{"name": "cam", "camera": {"fov": 60, "near": 0.1, "far": 100,
"renderer": {"path": "deferred", "vis": "normals"}}}]})");
  writeText(dir / "materials.json",
            R"({"objects": [
{"name": "a", "mesh": {"primitive": "cube"},
 "material": {"type": "matcap", "matcap": {"matcap": "clay"}}},
{"name": "b", "parent": "a", "mesh": {"primitive": "plane"}, "material": {"type": "normal_mapped",
 "normal_map": {"normal_studs": {"size": 16, "cells": 2}}, "normal_scale": 1,
 "texture": {"file": "t.png", "color_space": "linear"}}},
{"name": "c", "parent": "b",
 "mesh": {"primitive": "torus", "major_segments": 6, "minor_segments": 3},
 "material": {"type": "rim", "diffuse": {"linear": [1, 0.5, 0]}, "rim_color": [1, 1, 1, 0.5],
 "rim_power": 2}},
{"name": "d", "mesh": {"model": "m.obj", "compact": true}, "active": false},
{"name": "e", "mesh": {"primitive": "cylinder", "segments": 5}, "material": {"type": "basic",
 "texture": {"checker": {"size": 8, "cells": 2, "colors": ["#ff000080", [0, 1, 0, 1]]}}}}]})");
  writeText(dir / "objects.json",
            R"({"objects": [
{"name": "l", "transform": {"quaternion": [0, 0, 0, 1], "scale": [1, 2, 3]},
 "light": {"type": "point", "color": "#ffffff", "intensity": 2, "range": 5}},
{"name": "s", "transform": {"look_at": [0, -1, 0], "up": [0, 0, 1], "scale": 2},
 "light": {"type": "directional", "diffuse": [1, 1, 1], "specular": {"linear": 0.5}}},
{"name": "t", "gui_text": {"text": "hi", "position": [8, 8], "size": 16, "color": [1, 1, 1, 1]},
 "scripts": [{"type": "frame_time"},
 {"type": "spin", "axis": [1, 0, 0], "degrees_per_second": 90}]},
{"name": "w", "scripts": [{"type": "fps_controller", "max_speed": 4}]}]})");
  // Parents that loop, and nesting past the reader's depth limit: both refused with a message.
  writeText(dir / "cycle.json",
            R"({"objects": [{"name": "a", "parent": "c"}, {"name": "b", "parent": "a"},
{"name": "c", "parent": "b"}]})");
  writeText(dir / "deep.json", std::string(300, '[') + std::string(300, ']'));
  return true;
}

bool font(const fs::path& out) {
  // The small TrueType font of the unit tests (written from scratch, no third-party bytes) in
  // each cmap format stb_truetype reads, with each kind of kerning, as a .ttf and a .ttc, and
  // with composites nested to the depth limit.
  const fs::path dir = out / "font";
  fs::create_directories(dir);
  const std::pair<td::tinyfont::Kerning, const char*> kernings[] = {
      {td::tinyfont::Kerning::None, "none"}, {td::tinyfont::Kerning::Kern, "kern"},
      {td::tinyfont::Kerning::GposPairs, "gpos-pairs"},
      {td::tinyfont::Kerning::GposClasses, "gpos-classes"}};
  for (const int format : {0, 4, 6, 12, 13})
    for (const auto& [kerning, name] : kernings)
      for (const bool collection : {false, true}) {
        td::tinyfont::Options o;
        o.cmapFormat = format, o.kerning = kerning, o.collection = collection;
        o.longLoca = format == 12;
        const std::vector<uint8_t> f = td::tinyfont::font(o);
        writeBytes(dir / ("cmap" + std::to_string(format) + "-" + name + (collection ? ".ttc" : ".ttf")),
                   f.data(), f.size());
      }
  td::tinyfont::Options deep;
  deep.compositeChain = 14;
  const std::vector<uint8_t> f = td::tinyfont::font(deep);
  writeBytes(dir / "composites-16-deep.ttf", f.data(), f.size());
  return true;
}

// The cases of the untrusted-files battery (tests/unit/UntrustedInputTest.cpp), small enough
// for each target's -max_len: the targets run with smaller limits than the engine's, so these
// reach the same refusals. Committed as regression-untrusted-* (fuzz/corpus/README.md).
bool untrusted(const fs::path& out) {
  const auto save = [&](const char* target, const std::string& name, const std::string& bytes) {
    fs::create_directories(out / target);
    writeText(out / target / ("untrusted-" + name), bytes);
  };
  const auto text = [](const std::vector<uint8_t>& b) { return std::string(b.begin(), b.end()); };
  // Records naming one string: over cache.string-bytes, over the total, and materials too.
  save("cache", "records-naming-one-long-string", text(td::test::craftCache({12, 0, 2500})));
  save("cache", "records-over-the-strings-total", text(td::test::craftCache({12, 0, 900})));
  save("cache", "materials-naming-one-long-string", text(td::test::craftCache({1, 4, 2000})));
  // Headers claiming 16000 x 16000 (TGA, BMP), 4000 x 4000 from 18 bytes (image.expansion), and
  // a PNG IHDR of 16384 x 16384 (the zlib bomb's header).
  std::vector<uint8_t> tga(18, 0);
  tga[2] = 2, tga[16] = 32;
  const auto tgaSize = [&](int w, int h) {
    tga[12] = uint8_t(w), tga[13] = uint8_t(w >> 8), tga[14] = uint8_t(h), tga[15] = uint8_t(h >> 8);
    return text(tga);
  };
  save("image", "tga-header-16000x16000", tgaSize(16000, 16000));
  save("image", "tga-header-4000x4000-in-18-bytes", tgaSize(4000, 4000));
  std::vector<uint8_t> bmp(54, 0);
  bmp[0] = 'B', bmp[1] = 'M', bmp[2] = 54, bmp[10] = 54, bmp[14] = 40, bmp[26] = 1, bmp[28] = 24;
  put32(bmp, 18, 16000);
  put32(bmp, 22, 16000);
  save("image", "bmp-header-16000x16000", text(bmp));
  std::vector<uint8_t> png = readBytes(out / "image" / "rgba-4x4.png");
  putBe32(png, 16, 16384);
  putBe32(png, 20, 16384);
  save("image", "png-header-16384x16384", text(png));
  // Scene files: text past the target's text.chars, a long unknown key, a rate past a float,
  // a model outside the folder (and the file's own allowance), a chain past the depth.
  save("scene", "long-gui-text",
       R"({"objects": [{"name": "t", "gui_text": {"text": ")" + std::string(3000, 'w') + R"("}}]})");
  save("scene", "long-unknown-key",
       R"({"objects": [{"name": "o", ")" + std::string(3000, 'k') + R"(": 1}]})");
  save("scene", "rate-past-a-float",
       R"({"objects": [{"name": "s", "scripts": [{"type": "spin", "degrees_per_second": 1e308}]}]})");
  save("scene", "model-outside-its-folder",
       R"({"objects": [{"name": "m", "mesh": {"model": "../secret/m.obj"}},
{"name": "n", "gui_text": {"font": "/etc/passwd"}}]})");
  save("scene", "outside-paths-allowed",
       R"({"allow_outside_paths": true, "objects": [{"name": "m", "mesh": {"model": "/etc/passwd"}}]})");
  std::string chain = R"({"objects": [{"name": "o0"})";
  for (int i = 1; i < 40; ++i)
    chain += R"(, {"name": "o)" + std::to_string(i) + R"(", "parent": "o)" + std::to_string(i - 1) + "\"}";
  save("scene", "parent-chain-past-the-depth", chain + "]}");
  // OBJ: a face of words, libraries outside the folder and named again and again; the part
  // after the NUL is the MTL every `mtllib` reads, with maps outside the folder.
  save("obj", "face-of-words", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf a b c\n");
  std::string libraries;
  for (int i = 0; i < 60; ++i) libraries += i % 3 ? "mtllib ./m.mtl\n" : "mtllib ../secret/outside.mtl\n";
  save("obj", "material-libraries-outside-and-repeated",
       libraries + "mtllib /etc/passwd\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m0\nf 1 2 3\n" +
           std::string(1, '\0') + "newmtl m0\nmap_Kd ../../secret/key.png\nmap_bump /etc/passwd\n");
  save("mtl", "maps-outside-the-folder",
       "newmtl m0\nKd 1 1 1\nmap_Kd ../../../secret/key.png\nmap_bump /etc/passwd\n"
       "newmtl m1\nmap_Kd ./inside/../../outside.png\n");
  return true;
}

std::string base64(const std::string& in) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < in.size(); i += 3) {
    const uint32_t v = uint32_t(uint8_t(in[i])) << 16 |
                       (i + 1 < in.size() ? uint32_t(uint8_t(in[i + 1])) << 8 : 0) |
                       (i + 2 < in.size() ? uint32_t(uint8_t(in[i + 2])) : 0);
    out += abc[v >> 18 & 63];
    out += abc[v >> 12 & 63];
    out += i + 1 < in.size() ? abc[v >> 6 & 63] : '=';
    out += i + 2 < in.size() ? abc[v & 63] : '=';
  }
  return out;
}

// Two nodes animated by every interpolation and output type the loader reads: a LINEAR
// translation, a STEP rotation of normalized shorts, a CUBICSPLINE scale, and a weights channel
// (skipped with a warning). Bytes: times {0, 0.5, 1} (12), 3 translations (36), times {0, 1} (8),
// 2 rotations as i16 (16), 2 cubic keys of 3 vec3 (72), 2 weights (8): 152.
bool animatedGltf(const fs::path& out) {
  std::vector<uint8_t> bin;
  const auto append = [&](const void* data, size_t size) {
    const auto* p = static_cast<const uint8_t*>(data);
    bin.insert(bin.end(), p, p + size);
  };
  const float times3[3] = {0, 0.5f, 1}, translations[9] = {0, 0, 0, 1, 2, 3, -4, 0.25f, 8}, times2[2] = {0, 1};
  const int16_t rotations[8] = {0, 0, 0, 32767, 0, 23170, 0, 23170};
  const float scales[18] = {0, 0, 0, 1, 1, 1, 0.5f, 0, 0, -0.5f, 0, 0, 2, 3, 4, 0, 0, 0}, weights[2] = {0, 1};
  append(times3, 12);
  append(translations, 36);
  append(times2, 8);
  append(rotations, 16);
  append(scales, 72);
  append(weights, 8);
  const std::string bytes(bin.begin(), bin.end());
  writeText(out / "gltf" / "animated.gltf", R"({"asset": {"version": "2.0"},
"scene": 0, "scenes": [{"nodes": [0]}],
"nodes": [{"name": "mover", "children": [1]}, {"name": "spinner"}],
"animations": [{"name": "dance",
  "samplers": [{"input": 0, "output": 1}, {"input": 2, "output": 3, "interpolation": "STEP"},
               {"input": 2, "output": 4, "interpolation": "CUBICSPLINE"}, {"input": 2, "output": 5}],
  "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}},
               {"sampler": 1, "target": {"node": 1, "path": "rotation"}},
               {"sampler": 2, "target": {"node": 0, "path": "scale"}},
               {"sampler": 3, "target": {"node": 1, "path": "weights"}}]}],
"buffers": [{"byteLength": 152, "uri": "data:application/octet-stream;base64,)" + base64(bytes) + R"("}],
"bufferViews": [{"buffer": 0, "byteLength": 12}, {"buffer": 0, "byteOffset": 12, "byteLength": 36},
                {"buffer": 0, "byteOffset": 48, "byteLength": 8}, {"buffer": 0, "byteOffset": 56, "byteLength": 16},
                {"buffer": 0, "byteOffset": 72, "byteLength": 72}, {"buffer": 0, "byteOffset": 144, "byteLength": 8}],
"accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "SCALAR", "min": [0], "max": [1]},
              {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
              {"bufferView": 2, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
              {"bufferView": 3, "componentType": 5122, "normalized": true, "count": 2, "type": "VEC4"},
              {"bufferView": 4, "componentType": 5126, "count": 6, "type": "VEC3"},
              {"bufferView": 5, "componentType": 5126, "count": 2, "type": "SCALAR"}]})");
  return true;
}

bool gltf(const fs::path& out) {
  fs::create_directories(out / "gltf");
  writeText(out / "gltf" / "minimal.gltf", R"({"asset": {"version": "2.0"}})");
  // One quad's bytes: positions (48), u16 indices (12), u8 normalized uvs (8), a sparse
  // part's u8 index (padded to 4) and its vec3 value (12): 84 bytes.
  std::vector<uint8_t> bin(84, 0);
  const float quad[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  std::memcpy(bin.data(), quad, 48);
  const uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  std::memcpy(bin.data() + 48, indices, 12);
  const uint8_t uvs[8] = {0, 0, 255, 0, 255, 255, 0, 255};
  std::memcpy(bin.data() + 60, uvs, 8);
  bin[68] = 2;
  const float moved[3] = {2, 2, 0};
  std::memcpy(bin.data() + 72, moved, 12);
  // Every part of the format the loader reads, in one small file.
  const auto document = [](const std::string& buffer, int mode) {
    return R"({"asset": {"version": "2.0"},
"extensionsUsed": ["KHR_texture_transform", "KHR_materials_emissive_strength", "KHR_materials_unlit"],
"scene": 0, "scenes": [{"nodes": [0]}],
"nodes": [{"name": "root", "translation": [1, 2, 3], "rotation": [0, 0, 0.7071068, 0.7071068],
           "scale": [2, 2, 2], "children": [1, 2]},
          {"mesh": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1]},
          {"camera": 0}],
"cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 100}}],
"meshes": [{"name": "quad", "primitives": [
  {"attributes": {"POSITION": 0, "TEXCOORD_0": 2}, "indices": 1, "material": 0, "mode": )" +
           std::to_string(mode) + R"(},
  {"attributes": {"POSITION": 3}, "mode": 0}]}],
"materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.25, 1],
  "baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform":
    {"offset": [0.5, 0], "scale": [2, 2], "rotation": 0.5}}}},
  "normalTexture": {"index": 0, "scale": 0.5}, "alphaMode": "MASK", "doubleSided": true,
  "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 2},
                 "KHR_materials_unlit": {}}}],
"textures": [{"source": 0, "sampler": 0}],
"samplers": [{"magFilter": 9729, "minFilter": 9987, "wrapS": 33071, "wrapT": 10497}],
"images": [{"bufferView": 2, "mimeType": "image/png"}],
"buffers": [{"byteLength": 84)" + buffer + R"(}],
"bufferViews": [{"buffer": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 12},
                {"buffer": 0, "byteOffset": 60, "byteLength": 8},
                {"buffer": 0, "byteOffset": 68, "byteLength": 4},
                {"buffer": 0, "byteOffset": 72, "byteLength": 12}],
"accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
              {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"},
              {"bufferView": 2, "componentType": 5121, "normalized": true, "count": 4, "type": "VEC2"},
              {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
               "sparse": {"count": 1, "indices": {"bufferView": 3, "componentType": 5121},
                          "values": {"bufferView": 4}}}]})";
  };
  const std::string bytes(bin.begin(), bin.end());
  writeText(out / "gltf" / "quad-embedded.gltf",
            document(R"(, "uri": "data:application/octet-stream;base64,)" + base64(bytes) + "\"", 4));
  // The same as a GLB with its BIN chunk, drawn as a strip.
  std::string json = document("", 5);
  while (json.size() % 4) json += ' ';
  std::vector<uint8_t> glb(28 + json.size() + bin.size());
  put32(glb, 0, 0x46546C67);
  put32(glb, 4, 2);
  put32(glb, 8, uint32_t(glb.size()));
  put32(glb, 12, uint32_t(json.size()));
  put32(glb, 16, 0x4E4F534A);
  std::memcpy(glb.data() + 20, json.data(), json.size());
  put32(glb, 20 + json.size(), uint32_t(bin.size()));
  put32(glb, 24 + json.size(), 0x004E4942);
  std::memcpy(glb.data() + 28 + json.size(), bin.data(), bin.size());
  writeBytes(out / "gltf" / "quad-strip.glb", glb.data(), glb.size());
  return animatedGltf(out);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seeds OUT_DIR (an empty or absent folder)\n");
    return 2;
  }
  const fs::path out = argv[1];
  fs::create_directories(out);
  const bool ok = objAndMtl(out) && cache(out) && image(out) && dds(out) && scene(out) &&
                  font(out) && gltf(out) && untrusted(out);
  return ok ? 0 : 1;
}
