// The viewer under faults it cannot prevent, in headless Chromium: a model too big for its
// memory (a real WebAssembly out-of-memory abort, not a simulated one) and a server that stops
// sending halfway. Both models are made by this file's server at test time, so nothing large
// is committed and the page's memory stays bounded.
import { after, before, test } from "node:test";
import assert from "node:assert/strict";
import { existsSync, mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { startServer } from "../../tools/serve.mjs";
import { compare, launch, writePng } from "./browser.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, "..", "..");
const site = process.env.TEARDROP_WEB_SITE ?? join(root, "build", "web", "site");
const outDir = join(root, "build", "browser-test-output");
const models = join(here, "..", "data", "obj", "tinyobjloader-models");
const small = readFileSync(join(models, "cornell_box.obj"));
const smallMtl = readFileSync(join(models, "cornell_box.mtl"));

// The OOM case's memory: the viewer's maxMemory, far under the build's 4 GiB so that the
// test machine never holds gigabytes. The model is a flat grid OBJ of kHugeObjBytes: its
// text fits in that memory, but parsing it needs several times its size (positions, corners,
// vertex links, indices, then the packed vertices), so the engine's memory cannot grow enough.
const kMaxMemory = 64 * 1048576;
const kHugeObjBytes = 40 * 1048576;

// Writes the grid OBJ: vertex lines, then one quad per grid cell, until about `bytes`.
async function writeGridObj(res, bytes) {
  const side = Math.floor(Math.sqrt(bytes / 48));  // ~48 bytes of text per vertex and quad
  const send = (text) => (res.write(text) ? null : new Promise((r) => res.once("drain", r)));
  let text = "";
  for (let y = 0; y < side; ++y)
    for (let x = 0; x < side; ++x) {
      text += `v ${x} ${y} 0\n`;
      if (text.length > 65536) {
        await send(text);
        text = "";
      }
    }
  for (let y = 0; y + 1 < side; ++y)
    for (let x = 0; x + 1 < side; ++x) {
      const a = y * side + x + 1;
      text += `f ${a} ${a + 1} ${a + side + 1} ${a + side}\n`;
      if (text.length > 65536) {
        await send(text);
        text = "";
      }
    }
  res.end(text);
}

// The stalling server sends this much of the small model, then nothing, keeping the
// connection open (as a server that has hung does).
const kStallAfter = small.length >> 1;
const stalled = [];

let server, url, browser;
before(async () => {
  assert.ok(existsSync(join(site, "teardrop-core.wasm")), `no web build in ${site}: run ./teardrop build-web`);
  ({ server, url } = await startServer(site, 0, {
    "/generated/small.obj": (req, res) => {
      res.writeHead(200, { "Content-Type": "text/plain", "Content-Length": small.length });
      res.end(small);
    },
    "/generated/cornell_box.mtl": (req, res) => {
      res.writeHead(200, { "Content-Type": "text/plain", "Content-Length": smallMtl.length });
      res.end(smallMtl);
    },
    "/generated/huge.obj": (req, res) => {
      res.writeHead(200, { "Content-Type": "text/plain", "Cache-Control": "no-store" });
      writeGridObj(res, kHugeObjBytes);
    },
    "/generated/stalls.obj": (req, res) => {
      res.writeHead(200, { "Content-Type": "text/plain", "Content-Length": small.length });
      res.write(small.subarray(0, kStallAfter));
      stalled.push(res);
    },
  }));
  browser = await launch();
});
after(async () => {
  await browser?.close();
  for (const res of stalled) res.destroy();
  server?.close();
});

async function openViewerPage() {
  const page = await browser.newPage();
  const logs = [];
  page.on("console", (m) => logs.push(m.text()));
  page.on("pageerror", (e) => logs.push("pageerror: " + e.message));
  await page.goto(url + "viewer.html?scene=empty&size=32x32");
  await page.waitForFunction(() => window.teardropError || window.viewer, null, { timeout: 60000 });
  await page.evaluate(() => window.viewer.destroy());
  return { page, logs };
}

// In the page: a viewer on a new 160x90 canvas, and a capture as plain arrays.
const pageHelpers = () => {
  window.makeViewer = async (options) => {
    const { create } = await import("./teardrop.js");
    const c = document.createElement("canvas");
    c.width = 160;
    c.height = 90;
    document.body.append(c);
    return create(c, { path: "forward", ...options });
  };
  window.shot = async (v) => {
    const c = await v.capture();
    return { width: c.width, height: c.height, pixels: Array.from(c.pixels) };
  };
};

test("a model too big for the viewer's memory is a named error, and the same viewer then loads a small one", { timeout: 180000 }, async () => {
  const { page, logs } = await openViewerPage();
  try {
    await page.evaluate(pageHelpers);
    const result = await page.evaluate(async (maxMemory) => {
      const v = await window.makeViewer({ maxMemory });
      const events = [];
      v.addEventListener("error", (e) => events.push(e.detail));
      let rejection = "";
      try {
        await v.load("generated/huge.obj");
      } catch (e) {
        rejection = e.message;
      }
      const memoryAfterAbort = v.memoryBytes;
      // The same viewer, then a fresh one for comparison: the same small model and camera.
      const report = await v.load("generated/small.obj", { files: ["cornell_box.mtl"] });
      const recovered = await window.shot(v);
      const fresh = await window.makeViewer({});
      const empty = await window.shot(fresh);
      await fresh.load("generated/small.obj", { files: ["cornell_box.mtl"] });
      const reference = await window.shot(fresh);
      return { rejection, events, memoryAfterAbort, triangles: report.triangles, recovered,
               reference, empty, error: v.error, stats: v.stats() };
    }, kMaxMemory).catch((e) => assert.fail(e.message + "\n" + logs.slice(-20).join("\n")));
    // The abort was real: Emscripten's own words, and the memory had reached its limit.
    assert.match(result.rejection, /^generated\/huge\.obj: the engine stopped while loading it, most likely out of memory \(.*Aborted/,
                 logs.slice(-20).join("\n"));
    assert.match(result.rejection, /Aborted\(OOM\): its memory had grown to \d+ MiB of at most 64 MiB/);
    assert.match(result.rejection, /the viewer restarted its engine/);
    assert.deepEqual(result.events.map((e) => e.message), [result.rejection], "one error event, the same message");
    assert.equal(result.events[0].code, "memory.out", "the stable id (docs/errors.md)");
    assert.ok(result.memoryAfterAbort <= 16 * 1048576 + 65536,
              `the restarted engine starts small again (${result.memoryAfterAbort} bytes)`);
    assert.equal(result.error, "");
    assert.ok(result.triangles > 0 && result.stats.triangles > 0, JSON.stringify(result.stats));
    // The recovered viewer draws what a viewer that never failed draws, pixel for pixel, and
    // that is the model, not the empty scene's clear colour.
    mkdirSync(outDir, { recursive: true });
    writeFileSync(join(outDir, "oom_recovered_webgl2.png"), writePng(null, result.recovered));
    const d = compare(result.recovered, result.reference, 0);
    assert.ok(d.sameSize && d.fraction === 0, `${(100 * d.fraction).toFixed(2)}% of pixels differ (max ${d.max})`);
    // The framed box covers about 15 % of the view (build/browser-test-output shows it).
    const drawn = compare(result.recovered, result.empty, 4);
    assert.ok(drawn.fraction > 0.1, `only ${(100 * drawn.fraction).toFixed(1)}% of pixels differ from the empty view`);
  } finally {
    await page.close();
  }
});

test("a server that stalls mid-download is an error after the viewer's stallTimeout, and nothing half-drawn", { timeout: 120000 }, async () => {
  const { page, logs } = await openViewerPage();
  try {
    await page.evaluate(pageHelpers);
    const kTimeout = 1500;
    const result = await page.evaluate(async (stallTimeout) => {
      const v = await window.makeViewer({ stallTimeout });
      await v.load("generated/small.obj");
      const before = await window.shot(v);
      const progress = [];
      v.addEventListener("progress", (e) => progress.push(e.detail));
      const events = [];
      v.addEventListener("error", (e) => events.push(e.detail));
      const start = performance.now();
      let rejection = "";
      try {
        await v.load("generated/stalls.obj");
      } catch (e) {
        rejection = e.message;
      }
      const waited = performance.now() - start;
      const afterShot = await window.shot(v);
      return { before, afterShot, rejection, events, waited, progress, error: v.error,
               triangles: v.stats().triangles };
    }, kTimeout).catch((e) => assert.fail(e.message + "\n" + logs.slice(-20).join("\n")));
    assert.match(result.rejection, /^generated\/stalls\.obj: download stalled: nothing received for 1\.5 s/);
    assert.match(result.rejection, new RegExp(`\\(${kStallAfter} of ${small.length} bytes arrived\\)`));
    assert.deepEqual(result.events.map((e) => e.message), [result.rejection]);
    assert.equal(result.events[0].code, "net.stall", "the stable id (docs/errors.md)");
    assert.ok(result.waited >= kTimeout && result.waited < kTimeout + 5000, `failed after ${result.waited} ms`);
    // It was mid-download: part of the file had arrived.
    const last = result.progress.filter((p) => p.stage === "download").at(-1);
    assert.ok(last && last.done === kStallAfter && last.total === small.length, JSON.stringify(last));
    // The viewer still shows the model it had, exactly.
    const d = compare(result.afterShot, result.before, 0);
    assert.ok(d.sameSize && d.fraction === 0, `${(100 * d.fraction).toFixed(2)}% of pixels changed (max ${d.max})`);
    assert.equal(result.error, "");
  } finally {
    await page.close();
  }
});

test("files outside the model's folder or origin are refused by name before anything is fetched", { timeout: 120000 }, async () => {
  const { page, logs } = await openViewerPage();
  try {
    await page.evaluate(pageHelpers);
    const requested = [];
    page.on("request", (r) => requested.push(r.url()));
    const result = await page.evaluate(async () => {
      const v = await window.makeViewer({});
      const out = [];
      for (const f of ["https://example.com/x.mtl", "//example.com/x.mtl", "/etc/passwd", "../cornell_box.mtl",
                       "a/../../cornell_box.mtl", "..\\cornell_box.mtl"]) {
        const events = [];
        const listener = (e) => events.push(e.detail);
        v.addEventListener("error", listener);
        let rejection = "";
        try {
          await v.load("generated/small.obj", { files: [f] });
        } catch (e) {
          rejection = e.message;
        }
        v.removeEventListener("error", listener);
        out.push({ f, rejection, codes: events.map((e) => e.code) });
      }
      // A path inside the folder still loads.
      const ok = await v.load("generated/small.obj", { files: ["cornell_box.mtl"] });
      return { out, materials: ok.materials };
    }).catch((e) => assert.fail(e.message + "\n" + logs.slice(-20).join("\n")));
    for (const r of result.out) {
      assert.match(r.rejection, /^generated\/small\.obj: file ".*" is outside the model's folder/, r.f);
      assert.deepEqual(r.codes, ["path.outside"], r.f);
    }
    assert.ok(!requested.some((u) => u.includes("example.com") || u.includes("passwd")), requested.join("\n"));
    assert.ok(result.materials > 0, "the confined MTL was read");
  } finally {
    await page.close();
  }
});

// create()'s render settings are the engine's one option table (engine/RenderOptionTable.cpp):
// a camelCase option reaches the engine as its flag, and an option the engine does not have,
// or a value it does not allow, makes create() throw with the engine's words.
test("create() options are the engine's render settings, checked by the engine", { timeout: 120000 }, async () => {
  const { page, logs } = await openViewerPage();
  try {
    await page.evaluate(pageHelpers);
    const result = await page.evaluate(async () => {
      const attempt = async (options) => {
        try {
          const v = await window.makeViewer({ scene: "primitives", ...options });
          await v.capture();
          const passes = v.stats().passes, effects = v.stats().effects, depth = v.stats().depth;
          v.destroy();
          return { passes, effects, depth };
        } catch (e) {
          return { error: e.message };
        }
      };
      return {
        aaOff: await attempt({ aa: "off" }),
        aaOn: await attempt({ aa: "on" }),
        linear: await attempt({ hdr: "on", toneMap: "aces", exposure: 2 }),
        typo: await attempt({ shadowz: "on" }),
        badValue: await attempt({ toneMap: "filmic" }),
        badNumber: await attempt({ fxaaThreshold: 2 }),
        standardDepth: await attempt({ depth: "standard" }),
        infiniteFar: await attempt({ farPlane: "infinite" }),
      };
    }).catch((e) => assert.fail(e.message + "\n" + logs.slice(-20).join("\n")));
    assert.deepEqual(result.aaOff.passes, ["forward"], JSON.stringify(result.aaOff));
    assert.equal(result.aaOff.effects.aa.reason, "off (the setting)");
    assert.deepEqual(result.aaOn.passes, ["forward", "fxaa"], JSON.stringify(result.aaOn));
    assert.deepEqual(result.linear.passes, ["forward", "output"], JSON.stringify(result.linear));
    assert.match(result.typo.error, /unknown option --shadowz/);
    assert.match(result.badValue.error, /--tone-map filmic: expected none, neutral or aces/);
    assert.match(result.badNumber.error, /--fxaa-threshold 2: expected a number from 0 to 1/);
    assert.equal(result.aaOff.depth.mode, "reversed", JSON.stringify(result.aaOff.depth));
    assert.deepEqual(result.standardDepth.depth,
                     { mode: "standard", format: "DEPTH_COMPONENT24", reason: "standard (the setting)", far: "finite" });
    assert.equal(result.infiniteFar.depth.far, "infinite", JSON.stringify(result.infiniteFar));
    assert.equal(result.infiniteFar.depth.mode, "reversed", JSON.stringify(result.infiniteFar.depth));
  } finally {
    await page.close();
  }
});
