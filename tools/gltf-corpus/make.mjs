// glTF files made by tools written elsewhere, for the engine's glTF tests
// (tests/gl/GltfCorpusTest.cpp): each OBJ of SOURCES through obj2gltf (Cesium's converter) as
// .gltf with a separate .bin, as .gltf with data: URIs and as .glb, then the .glb through
// gltf-transform's own CLI (quantized, welded, unlit, Draco, meshopt). Every file is checked
// by Khronos' gltf-validator. manifest.json lists them, each with the OBJ it came from, what the
// engine must do with it ("render" or "refuse" naming an extension) and the validator's counts.
//
//   node tools/gltf-corpus/make.mjs OUT_DIR
import { execFileSync } from "node:child_process";
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import obj2gltf from "obj2gltf";
import validator from "gltf-validator";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "../..");
const corpus = join(root, "tests/data/obj/tinyobjloader-models");
// Closed meshes with materials (cornell_box: 8 shapes, 4 materials; cube: 6 materials) and one
// smooth surface without normals (the torus: both sides generate them).
const SOURCES = ["cornell_box", "cube", "catmark_torus_creases0"];
// gltf-transform commands on the .glb, and what the engine must do with what they write.
const TRANSFORMS = [
  { name: "quantize", expect: "render" },  // KHR_mesh_quantization: integer attributes
  { name: "weld", expect: "render" },      // shared vertices, fewer of them
  { name: "unlit", expect: "render" },     // KHR_materials_unlit
  { name: "draco", expect: "refuse", extension: "KHR_draco_mesh_compression" },
  { name: "meshopt", expect: "refuse", extension: "EXT_meshopt_compression" },
];

const out = resolve(process.argv[2] ?? "build/gltf-corpus");
mkdirSync(out, { recursive: true });
const cli = join(here, "node_modules/@gltf-transform/cli/bin/cli.js");

async function validate(file) {
  const bytes = new Uint8Array(readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: file,
    externalResourceFunction: (uri) =>
      Promise.resolve(new Uint8Array(readFileSync(join(dirname(file), decodeURIComponent(uri))))),
  });
  return { errors: report.issues.numErrors, warnings: report.issues.numWarnings };
}

const files = [];
for (const name of SOURCES) {
  const obj = join(corpus, `${name}.obj`);
  const add = async (file, how, expect = "render", extension = undefined) =>
    files.push({ file, source: obj, how, expect, extension, validator: await validate(join(out, file)) });

  // Separate .bin (and textures), as most exporters write.
  mkdirSync(join(out, `${name}-separate`), { recursive: true });
  const separate = await obj2gltf(obj, { separate: true, outputDirectory: join(out, `${name}-separate`) });
  writeFileSync(join(out, `${name}-separate`, `${name}.gltf`), JSON.stringify(separate));
  await add(`${name}-separate/${name}.gltf`, "obj2gltf --separate");

  const embedded = await obj2gltf(obj, {});
  writeFileSync(join(out, `${name}-embedded.gltf`), JSON.stringify(embedded));
  await add(`${name}-embedded.gltf`, "obj2gltf (data: URIs)");

  const glb = await obj2gltf(obj, { binary: true });
  writeFileSync(join(out, `${name}.glb`), glb);
  await add(`${name}.glb`, "obj2gltf --binary");

  for (const t of TRANSFORMS) {
    const file = `${name}-${t.name}.glb`;
    execFileSync(process.execPath, [cli, t.name, join(out, `${name}.glb`), join(out, file)], { stdio: "pipe" });
    await add(file, `gltf-transform ${t.name}`, t.expect, t.extension);
  }
}
writeFileSync(join(out, "manifest.json"), JSON.stringify({ files }, null, 1));
const invalid = files.filter((f) => f.validator.errors > 0);
for (const f of files)
  console.log(`${f.file}: ${f.how}; validator ${f.validator.errors} errors, ${f.validator.warnings} warnings`);
if (invalid.length) {
  console.error(`gltf-validator found errors in ${invalid.map((f) => f.file).join(", ")}`);
  process.exit(1);
}
