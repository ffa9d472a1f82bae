// glTF files made by other tools (tools/gltf-corpus/make.mjs: obj2gltf, gltf-transform; each
// checked by gltf-validator) render like the OBJ they came from, through the engine's CLI:
// the deferred normals and albedo views of each file against the source OBJ's, and the
// triangle count in the statistics. Files the engine cannot read (Draco, meshopt) are refused
// with an error naming the file and the extension.
//
//   node gltf_corpus_test.mjs TEARDROP_BIN API CORPUS_DIR OUT_DIR
import { spawnSync } from "node:child_process";
import { mkdirSync, readFileSync } from "node:fs";
import { basename, join } from "node:path";

const [bin, api, corpus, out] = process.argv.slice(2);
mkdirSync(out, { recursive: true });
const manifest = JSON.parse(readFileSync(join(corpus, "manifest.json"), "utf8"));

// The golden rule's channel limit, and the share of pixels allowed over it: none beyond a
// rasterised pixel or two of 160x120 (quantized positions move a silhouette by one pixel).
const kChannel = 4, kFraction = 0.001;
// gltf-transform weld merges vertices within its tolerance, so the flat faces of a box that
// share corners also share averaged normals there: the normals view differs on those faces'
// edges, the geometry (albedo view, triangle count) does not.
const kLooserNormals = { weld: 0.06 };

function run(args) {
  const r = spawnSync(bin, args, { encoding: "utf8" });
  return { code: r.status, stderr: r.stderr ?? "", stdout: r.stdout ?? "" };
}

function render(scene, view, png, stats) {
  return run(["render", "--api", api, "--scene", scene, "--path", "deferred", "--vis", view, "--size", "160x120",
              "--out", png, "--stats", stats]);
}

const failures = [];
let checked = 0;
for (const f of manifest.files) {
  const file = join(corpus, f.file);
  const tag = f.file.replace(/[/.]/g, "_");
  if (f.expect === "refuse") {
    const r = render(file, "normals", join(out, `${tag}.png`), join(out, `${tag}.json`));
    if (r.code === 0) failures.push(`${f.file}: rendered, expected a refusal naming ${f.extension}`);
    else if (!r.stderr.includes(f.extension) || !r.stderr.includes(basename(f.file)))
      failures.push(`${f.file}: the error does not name the file and ${f.extension}: ${r.stderr.trim()}`);
    ++checked;
    continue;
  }
  const transform = f.how.startsWith("gltf-transform ") ? f.how.slice("gltf-transform ".length) : "";
  // Unlit and default materials differ from the OBJ's on purpose; its geometry must not.
  const views = transform === "unlit" || !f.source.endsWith("cornell_box.obj") && !f.source.endsWith("cube.obj")
                    ? ["normals"] : ["normals", "albedo"];
  for (const view of views) {
    const src = join(out, `source-${basename(f.source)}-${view}.png`);
    const srcStats = join(out, `source-${basename(f.source)}-${view}.json`);
    const s = render(f.source, view, src, srcStats);
    const g = render(file, view, join(out, `${tag}-${view}.png`), join(out, `${tag}-${view}.json`));
    if (s.code !== 0 || g.code !== 0) {
      failures.push(`${f.file} (${view}): render failed: ${(s.code ? s.stderr : g.stderr).trim()}`);
      continue;
    }
    const fraction = view === "normals" && kLooserNormals[transform] ? kLooserNormals[transform] : kFraction;
    const c = run(["compare", src, join(out, `${tag}-${view}.png`), "--max-channel", String(kChannel),
                   "--max-fraction", String(fraction)]);
    if (c.code !== 0) failures.push(`${f.file} (${view}, ${f.how}): ${(c.stdout + c.stderr).trim()}`);
    const triangles = (p) => JSON.parse(readFileSync(p, "utf8")).triangles;
    const ts = triangles(srcStats), tg = triangles(join(out, `${tag}-${view}.json`));
    if (ts === undefined || ts !== tg) failures.push(`${f.file} (${view}): ${tg} triangles drawn, the OBJ ${ts}`);
    ++checked;
  }
}
for (const msg of failures) console.error(msg);
console.log(`${checked} checks on ${manifest.files.length} files, ${failures.length} failed`);
process.exit(failures.length ? 1 : 0);
