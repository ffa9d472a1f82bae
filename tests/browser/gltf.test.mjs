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
