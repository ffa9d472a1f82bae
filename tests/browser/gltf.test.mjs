// glTF in the browser: viewer.load() of a .glb and of a .gltf with its external .bin, both
// made by obj2gltf from the Cornell box OBJ (tools/gltf-corpus, generated here at test time),
// drawn like the OBJ itself in the same page: the deferred normals and albedo views, the
// pixels a person would see, within the golden rule's 4/255. A Draco file is refused naming
// the extension, and the viewer then still loads.
import { after, before, test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { existsSync, readFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { startServer } from "../../tools/serve.mjs";
import { compare, launch } from "./browser.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, "..", "..");
const site = process.env.TEARDROP_WEB_SITE ?? join(root, "build", "web", "site");
const corpus = join(root, "build", "gltf-corpus-browser");
const models = join(here, "..", "data", "obj", "tinyobjloader-models");

// A red unlit quad whose node slides from x = -1 to x = 1 and back over 2 s (LINEAR), before a
// still green one that frames the view; the buffer a data: URI. The glTF animation as the page
// plays it.
function animatedQuad() {
  const f32 = (a) => Buffer.from(new Float32Array(a).buffer);
  const positions = f32([-0.5, -0.5, 0, 0.5, -0.5, 0, 0.5, 0.5, 0, -0.5, 0.5, 0]);
  const indices = Buffer.from(new Uint16Array([0, 1, 2, 0, 2, 3]).buffer);
  const times = f32([0, 1, 2]);
  const moves = f32([-1, 0, 0, 1, 0, 0, -1, 0, 0]);
  const bin = Buffer.concat([positions, indices, times, moves]);
  const views = [[0, 48], [48, 12], [60, 12], [72, 36]].map(([byteOffset, byteLength]) => ({ buffer: 0, byteOffset, byteLength }));
  return JSON.stringify({
    asset: { version: "2.0" }, scene: 0, scenes: [{ nodes: [0, 1] }],
    nodes: [{ name: "slider", mesh: 0 }, { name: "still", mesh: 1, translation: [0, 0, -3], scale: [4, 3, 1] }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, indices: 1, material: 0 }] },
             { primitives: [{ attributes: { POSITION: 0 }, indices: 1, material: 1 }] }],
    materials: [{ pbrMetallicRoughness: { baseColorFactor: [1, 0, 0, 1] }, extensions: { KHR_materials_unlit: {} } },
                { pbrMetallicRoughness: { baseColorFactor: [0, 0.5, 0, 1] }, extensions: { KHR_materials_unlit: {} } }],
    extensionsUsed: ["KHR_materials_unlit"],
    accessors: [
      { bufferView: 0, componentType: 5126, count: 4, type: "VEC3", min: [-0.5, -0.5, 0], max: [0.5, 0.5, 0] },
      { bufferView: 1, componentType: 5123, count: 6, type: "SCALAR" },
      { bufferView: 2, componentType: 5126, count: 3, type: "SCALAR", min: [0], max: [2] },
      { bufferView: 3, componentType: 5126, count: 3, type: "VEC3" },
    ],
    bufferViews: views,
    buffers: [{ byteLength: bin.length, uri: "data:application/octet-stream;base64," + bin.toString("base64") }],
    animations: [{ samplers: [{ input: 2, output: 3, interpolation: "LINEAR" }],
                   channels: [{ sampler: 0, target: { node: 0, path: "translation" } }] }],
  });
}

let server, url, browser;
before(async () => {
  assert.ok(existsSync(join(site, "teardrop-core.wasm")), `no web build in ${site}: run ./teardrop build-web`);
  execFileSync(join(root, "tools", "gltf-corpus", "make.sh"), [corpus], { stdio: ["ignore", "ignore", "inherit"] });
  const serve = (file, type) => (req, res) => {
    const bytes = readFileSync(file);
    res.writeHead(200, { "Content-Type": type, "Content-Length": bytes.length });
    res.end(bytes);
  };
  ({ server, url } = await startServer(site, 0, {
    "/generated/cornell_box.obj": serve(join(models, "cornell_box.obj"), "text/plain"),
    "/generated/cornell_box.mtl": serve(join(models, "cornell_box.mtl"), "text/plain"),
    "/generated/cornell_box.glb": serve(join(corpus, "cornell_box.glb"), "model/gltf-binary"),
    "/generated/cornell_box.gltf": serve(join(corpus, "cornell_box-separate", "cornell_box.gltf"), "model/gltf+json"),
    "/generated/cornell_box.bin": serve(join(corpus, "cornell_box-separate", "cornell_box.bin"), "application/octet-stream"),
    "/generated/cornell_box-draco.glb": serve(join(corpus, "cornell_box-draco.glb"), "model/gltf-binary"),
    "/generated/animated.gltf": (req, res) => {
      const text = animatedQuad();
      res.writeHead(200, { "Content-Type": "model/gltf+json", "Content-Length": Buffer.byteLength(text) });
      res.end(text);
    },
  }));
  browser = await launch();
});
after(async () => {
  await browser?.close();
  server?.close();
});

test("a .glb and a .gltf with its .bin draw like their OBJ; a Draco file is refused by name", { timeout: 180000 }, async () => {
  const page = await browser.newPage();
  const logs = [];
  page.on("console", (m) => logs.push(m.text()));
  page.on("pageerror", (e) => logs.push("pageerror: " + e.message));
  try {
    await page.goto(url + "viewer.html?scene=empty&size=32x32");
    await page.waitForFunction(() => window.teardropError || window.viewer, null, { timeout: 60000 });
    const result = await page.evaluate(async () => {
      window.viewer.destroy();
      const { create } = await import("./teardrop.js");
      const shots = {};
      const reports = {};
      for (const vis of ["normals", "albedo"]) {
        const c = document.createElement("canvas");
        c.width = 160;
        c.height = 120;
        document.body.append(c);
        const v = await create(c, { path: "deferred", vis });
        for (const [name, file, files] of [["obj", "generated/cornell_box.obj", ["cornell_box.mtl"]],
                                           ["glb", "generated/cornell_box.glb", []],
                                           ["gltf", "generated/cornell_box.gltf", ["cornell_box.bin"]]]) {
          reports[name] = await v.load(file, { files });
          await new Promise((r) => setTimeout(r, 300));
          const s = await v.capture();
          shots[`${name}-${vis}`] = { width: s.width, height: s.height, pixels: Array.from(s.pixels) };
        }
        if (vis === "albedo") {
          try {
            await v.load("generated/cornell_box-draco.glb");
            reports.draco = "loaded";
          } catch (e) {
            reports.draco = String(e.message);
          }
          reports.after = await v.load("generated/cornell_box.glb");
        }
        v.destroy();
      }
      return { shots, reports };
    });
    const { shots, reports } = result;
    assert.equal(reports.glb.source, "gltf", JSON.stringify(reports.glb));
    assert.equal(reports.glb.triangles, 36);
    assert.equal(reports.gltf.triangles, 36);
    for (const vis of ["normals", "albedo"]) {
      for (const name of ["glb", "gltf"]) {
        const d = compare(shots[`obj-${vis}`], shots[`${name}-${vis}`], 4);
        assert.ok(d.fraction <= 0.001, `${name} ${vis}: ${JSON.stringify(d)}`);
      }
      // Something is drawn: the box covers a good part of the view (a fifth of it, some dark).
      const px = shots[`glb-${vis}`].pixels;
      let lit = 0;
      for (let i = 0; i < px.length; i += 4) lit += px[i] + px[i + 1] + px[i + 2] > 90 ? 1 : 0;
      assert.ok(lit > px.length / 4 / 10, `${vis}: only ${lit} pixels drawn`);
    }
    assert.match(reports.draco, /KHR_draco_mesh_compression/);
    assert.match(reports.draco, /cornell_box-draco\.glb/);
    assert.equal(reports.after.triangles, 36);
  } finally {
    await page.close();
  }
  assert.ok(!logs.some((l) => l.startsWith("pageerror")), logs.join("\n"));
});

test("a glTF animation plays in the page: the sliding quad moves between frames", { timeout: 120000 }, async () => {
  const page = await browser.newPage();
  const logs = [];
  page.on("pageerror", (e) => logs.push("pageerror: " + e.message));
  try {
    await page.goto(url + "viewer.html?scene=empty&size=32x32");
    await page.waitForFunction(() => window.teardropError || window.viewer, null, { timeout: 60000 });
    const result = await page.evaluate(async () => {
      window.viewer.destroy();
      const { create } = await import("./teardrop.js");
      const c = document.createElement("canvas");
      c.width = 160;
      c.height = 90;
      document.body.append(c);
      const v = await create(c, { path: "forward" });
      const report = await v.load("generated/animated.gltf");
      // The red pixels' mean column in a capture: where the sliding quad is.
      const column = async () => {
        const s = await v.capture();
        let sum = 0, n = 0;
        for (let y = 0; y < s.height; ++y)
          for (let x = 0; x < s.width; ++x) {
            const i = (y * s.width + x) * 4;
            if (s.pixels[i] > 200 && s.pixels[i + 1] < 60) sum += x, ++n;
          }
        return n ? sum / n : -1;
      };
      const columns = [];
      for (let k = 0; k < 4; ++k) {
        columns.push(await column());
        await new Promise((r) => setTimeout(r, 450));
      }
      v.destroy();
      return { report, columns };
    });
    assert.equal(result.report.animations, 1, JSON.stringify(result.report));
    const spread = Math.max(...result.columns) - Math.min(...result.columns);
    assert.ok(result.columns.every((c) => c >= 0), JSON.stringify(result.columns));
    assert.ok(spread > 3, `the quad did not move: mean red columns ${JSON.stringify(result.columns)}`);
  } finally {
    await page.close();
  }
  assert.ok(!logs.length, logs.join("\n"));
});
