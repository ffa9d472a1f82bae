// The demo page and the embedding API in headless Chromium: the generated city (the smallest
// scale ./teardrop test generated into the site) against native goldens per renderer, the FPS
// camera under simulated frame rates, renderer switching, several viewers, create/destroy
// cycles, WebGL context loss, and broken inputs.
import { after, before, test } from "node:test";
import assert from "node:assert/strict";
import { existsSync, mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { startServer } from "../../tools/serve.mjs";
import { compare, launch, readGolden, writePng } from "./browser.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, "..", "..");
const site = process.env.TEARDROP_WEB_SITE ?? join(root, "build", "web", "site");
const outDir = join(root, "build", "browser-test-output");
// The city the tests use: ./teardrop test generates it (tools/make-demo-cities.sh).
const kScale = "0.02";

let server, url, browser;
before(async () => {
  assert.ok(existsSync(join(site, "city", kScale, "city.tdmesh")),
            `no city at scale ${kScale} in ${site}: run ./teardrop test (it generates one)`);
  ({ server, url } = await startServer(site));
  browser = await launch();
});
after(async () => {
  await browser?.close();
  server?.close();
});

async function openPage(path) {
  const page = await browser.newPage({ viewport: { width: 1000, height: 700 } });
  const logs = [];
  page.on("console", (m) => logs.push(m.text()));
  page.on("pageerror", (e) => logs.push("pageerror: " + e.message));
  await page.goto(url + path);
  return { page, logs };
}

// Waits for the demo's first frame of the loaded city (window.teardropDemo) and its held
// capture, or an error.
async function waitForDemo(page, logs) {
  await page.waitForFunction(() => window.teardropError ||
                                   (window.teardropDemo && window.teardropDemo.heldCapture().width > 0),
                             null, { timeout: 120000 });
  const error = await page.evaluate(() => window.teardropError);
  assert.equal(error, undefined, `${error}\n${logs.join("\n")}`);
}

function heldCapture(page) {
  return page.evaluate(() => {
    const c = window.teardropDemo.heldCapture();
    return { width: c.width, height: c.height, pixels: Array.from(c.pixels) };
  });
}

// Tolerances against the native GLES context's goldens (llvmpipe), with reasons: channel 4/255 as for
// the other browser tests (the rasterisers round the sRGB encode and interpolants a step or
// two apart); 1.5% of pixels because the city at 320x180 is mostly edges (block outlines,
// atlas texels), where the two rasterisers' coverage rules pick different texels. A missing
// chunk, wrong material or wrong camera changes far more.
const kMaxChannel = 4;
const kMaxFraction = 0.015;

for (const renderer of ["forward", "deferred", "ssao"]) {
  test(`the demo renders the city with ${renderer} and matches the GLES golden`, { timeout: 180000 }, async () => {
    const { page, logs } = await openPage(
        `index.html?scale=${kScale}&size=320x180&capture=3&path=${renderer}`);
    try {
      await waitForDemo(page, logs);
      const progress = await page.evaluate(() => window.teardropProgress ?? []);
      assert.ok(progress.some((p) => p.stage.startsWith("download") && p.done === p.total && p.total > 0),
                "a download progress event reached 100%");
      const stats = await page.evaluate(() => window.teardropDemo.stats());
      assert.equal(stats.path, renderer);
      // Headless Chromium's WebGL2 has EXT_clip_control: reversed depth, into the canvas's own
      // 24-bit depth when forward draws straight into it, else the graph's float depth.
      assert.equal(stats.depth.mode, "reversed", JSON.stringify(stats.depth));
      assert.equal(stats.depth.format, renderer === "forward" ? "DEPTH_COMPONENT24" : "DEPTH_COMPONENT32F",
                   JSON.stringify(stats.depth));
      assert.ok(stats.triangles > 0 && stats.chunks_drawn > 0, JSON.stringify(stats));
      assert.ok(Array.isArray(stats.camera.position), "stats() reports the camera");
      const actual = await heldCapture(page);
      const golden = readGolden(`city_${renderer}`);
      const d = compare(actual, golden, kMaxChannel);
      mkdirSync(outDir, { recursive: true });
      writeFileSync(join(outDir, `city_${renderer}_webgl2.png`), writePng(null, actual));
      assert.ok(d.sameSize, "capture size differs from the golden");
      assert.ok(d.fraction <= kMaxFraction,
                `city ${renderer}: ${(100 * d.fraction).toFixed(2)}% of pixels differ by more than ` +
                `${kMaxChannel} (max ${d.max}); see ${outDir}`);
      // The panel shows what ran.
      await page.waitForFunction(() => document.getElementById("stats").textContent.includes("passes"));
    } finally {
      await page.close();
    }
  });
}

// Holds W for exactly one simulated second at `fps` and returns how far the camera went and
// how much of that was along its view.
async function walk(fps) {
  const { page, logs } = await openPage(
      `index.html?scale=${kScale}&size=160x90&capture=1&dt=${1 / fps}`);
  try {
    await waitForDemo(page, logs);
    const before = await page.evaluate(() => window.teardropDemo.stats().camera);
    await page.focus("#canvas");
    await page.keyboard.down("w");
    await page.evaluate((n) => window.teardropDemo.advance(n), fps);
    await page.keyboard.up("w");
    const shotAfter = await heldCapture(page).catch(() => null);
    const after = await page.evaluate(() => window.teardropDemo.stats().camera);
    const d = after.position.map((v, i) => v - before.position[i]);
    const distance = Math.hypot(...d);
    const along = d.reduce((s, v, i) => s + v * before.forward[i], 0);
    return { distance, along, shotAfter };
  } finally {
    await page.close();
  }
}

test("holding W walks forward the same distance at 30 and 144 fps", { timeout: 240000 }, async () => {
  const slow = await walk(30);
  const fast = await walk(144);
  assert.ok(slow.distance > 0.5, `the camera moved ${slow.distance}`);
  assert.ok(slow.along > 0.99 * slow.distance, "it moved along its view");
  assert.ok(Math.abs(fast.distance - slow.distance) <= 0.01 * slow.distance,
            `30 fps: ${slow.distance.toFixed(4)}, 144 fps: ${fast.distance.toFixed(4)}`);
});

test("switching renderer changes the passes the viewer reports", { timeout: 120000 }, async () => {
  const { page, logs } = await openPage(`index.html?scale=${kScale}&size=160x90`);
  try {
    await page.waitForFunction(() => window.teardropError || window.teardropDemo, null, { timeout: 120000 });
    assert.equal(await page.evaluate(() => window.teardropError), undefined, logs.join("\n"));
    const passesAfter = (name) => page.evaluate(async (n) => {
      const v = window.teardropDemo;
      v.setRenderer(n);
      await v.capture();  // two frames later
      return v.stats().passes;
    }, name);
    // The city's sun casts (scenes/demo-city.json): every path starts with its shadow pass.
    assert.deepEqual(await passesAfter("deferred"), ["shadows", "gbuffer", "lighting"]);
    assert.deepEqual(await passesAfter("ssao"),
                     ["shadows", "gbuffer", "ssao", "ssao-blur-x", "ssao-blur-y", "ssao-upsample", "lighting"]);
    assert.deepEqual(await passesAfter("forward"), ["shadows", "forward"]);
    // The panel drives the same calls: the path, and the shadows off.
    await page.selectOption("#path", "deferred");
    await page.waitForFunction(async () => {
      await window.teardropDemo.capture();
      return window.teardropDemo.stats().passes.includes("gbuffer");
    }, null, { timeout: 30000 });
    await page.selectOption("#shadows", "off");
    await page.waitForFunction(async () => {
      await window.teardropDemo.capture();
      return !window.teardropDemo.stats().passes.includes("shadows");
    }, null, { timeout: 30000 });
  } finally {
    await page.close();
  }
});

test("two viewers on one page render independently, and one's destroy leaves the other", { timeout: 120000 }, async () => {
  const { page, logs } = await openPage("viewer.html?scene=empty&size=32x32");
  try {
    await page.waitForFunction(() => window.teardropError || window.viewer, null, { timeout: 60000 });
    const result = await page.evaluate(async () => {
      const { create } = await import("./teardrop.js");
      const make = (w, h) => {
        const c = document.createElement("canvas");
        c.width = w;
        c.height = h;
        document.body.append(c);
        return c;
      };
      const a = await create(make(320, 180), { scene: "primitives", capture: 3 });
      const b = await create(make(480, 270), { scene: "materials", capture: 1 });
      const held = async (v) => {
        while (v.heldCapture().width === 0) await new Promise((r) => setTimeout(r, 20));
        const c = v.heldCapture();
        return { width: c.width, height: c.height, pixels: Array.from(c.pixels) };
      };
      const shotA = await held(a), shotB = await held(b);
      const passesA = a.stats().passes, drawsB = b.stats().draw_calls;
      a.destroy();
      const framesB = b.frames;
      await new Promise((r) => setTimeout(r, 500));
      const framesLater = b.frames;
      b.destroy();
      return { shotA, shotB, passesA, drawsB, framesB, framesLater };
    });
    const golden = (n) => readGolden(n);
    const dA = compare(result.shotA, golden("primitives"), 4);
    const dB = compare(result.shotB, golden("materials"), 4);
    assert.ok(dA.sameSize && dA.fraction <= 0.005, `viewer A: ${dA.fraction}`);
    assert.ok(dB.sameSize && dB.fraction <= 0.005, `viewer B: ${dB.fraction}`);
    assert.deepEqual(result.passesA, ["forward"]);
    assert.ok(result.framesLater > result.framesB, "B kept rendering after A was destroyed");
  } finally {
    await page.close();
  }
});

// Occlusion queries through WebGL2: standing in the city's street (city.view.json, written by
// gen-city), most chunks in the frustum are behind the street's walls. With culling on they are
// skipped, and the picture is the one without culling, bit for bit, on both paths.
test("occlusion culling in WebGL2 hides the chunks behind the street's walls and keeps the picture", { timeout: 180000 }, async () => {
  const { page, logs } = await openPage("viewer.html?scene=empty&size=32x32");
  try {
    await page.waitForFunction(() => window.teardropError || window.viewer, null, { timeout: 60000 });
    const result = await page.evaluate(async (scale) => {
      const { create } = await import("./teardrop.js");
      const view = await (await fetch(`city/${scale}/city.view.json`)).json();
      const shoot = async (renderer, occlusion, more = {}) => {
        const c = document.createElement("canvas");
        c.width = 320;
        c.height = 180;
        document.body.append(c);
        const v = await create(c, { path: renderer, occlusion, ...more });
        await v.load(`city/${scale}/city.tdmesh`, { files: ["city_atlas.png"] });
        v.setCamera(view.eye, view.target);
        // A frame's query results arrive a frame or more later: let a few go by.
        for (let i = 0; i < 8; ++i) await new Promise((r) => requestAnimationFrame(r));
        const shot = await v.capture();
        const stats = v.stats();
        v.destroy();
        c.remove();
        return { width: shot.width, height: shot.height, pixels: Array.from(shot.pixels), stats };
      };
      const out = {};
      for (const renderer of ["forward", "ssao"])
        out[renderer] = { off: await shoot(renderer, "off"), on: await shoot(renderer, "on") };
      // auto's threshold through create(): above the chunks in view it stays off, at 1 it runs.
      const autoOff = await shoot("forward", "auto", { occlusionAutoChunks: 1000000 });
      const autoOn = await shoot("forward", "auto", { occlusionAutoChunks: 1 });
      // AO through create(): forced off on the ssao path, and auto (the city's ambient is visible).
      const aoOff = await shoot("ssao", "auto", { ao: "off" });
      return { out, auto: { off: autoOff.stats, on: autoOn.stats }, aoOff: aoOff.stats };
    }, kScale);
    const auto = result.auto;
    assert.deepEqual(result.aoOff.effects.ssao, { ran: false, reason: "off (the setting)" });
    assert.ok(!result.aoOff.passes.includes("ssao"), JSON.stringify(result.aoOff.passes));
    assert.equal(result.out.ssao.on.stats.effects.ssao.ran, true, result.out.ssao.on.stats.effects.ssao.reason);
    assert.match(result.out.ssao.on.stats.effects.ssao.reason, /^auto: AO can change an output value by at most/);
    assert.equal(auto.off.occlusion.active, false, JSON.stringify(auto.off.effects?.occlusion));
    assert.equal(auto.on.occlusion.active, true, JSON.stringify(auto.on.effects?.occlusion));
    assert.match(auto.off.effects.occlusion.reason, /< 1000000/);
    assert.match(auto.on.effects.occlusion.reason, />= 1\b/);
    for (const [renderer, { off, on }] of Object.entries(result.out)) {
      assert.equal(off.stats.occlusion.active, false, renderer);
      assert.equal(on.stats.occlusion.active, true, renderer);
      assert.ok(on.stats.occlusion.results > 0, `${renderer}: no query answered: ${JSON.stringify(on.stats.occlusion)}`);
      assert.ok(on.stats.occlusion.chunks_hidden > 0, `${renderer}: nothing hidden: ${JSON.stringify(on.stats.occlusion)}`);
      assert.ok(on.stats.triangles < off.stats.triangles, `${renderer}: ${on.stats.triangles} vs ${off.stats.triangles} triangles`);
      const d = compare(on, off, 0);
      assert.ok(d.sameSize && d.fraction === 0,
                `${renderer}: ${(100 * d.fraction).toFixed(3)}% of pixels differ (max ${d.max})\n${logs.join("\n")}`);
    }
  } finally {
    await page.close();
  }
});

test("50 create/destroy cycles neither run out of contexts nor grow memory without bound", { timeout: 240000 }, async () => {
  const { page, logs } = await openPage("viewer.html?scene=empty&size=32x32");
  const cdp = await page.context().newCDPSession(page);
  const usage = async () => {
    await cdp.send("HeapProfiler.collectGarbage");
    const u = await cdp.send("Runtime.getHeapUsage");
    return u.usedSize + (u.backingStorageSize ?? 0);
  };
  try {
    await page.waitForFunction(() => window.teardropError || window.viewer, null, { timeout: 60000 });
    await page.evaluate(() => window.viewer.destroy());
    const cycle = (n) => page.evaluate(async (count) => {
      const { create } = await import("./teardrop.js");
      for (let i = 0; i < count; ++i) {
        const c = document.createElement("canvas");
        c.width = c.height = 64;
        document.body.append(c);
        const v = await create(c, { scene: "primitives" });
        while (v.frames < 1) await new Promise((r) => requestAnimationFrame(r));
        v.destroy();
        c.remove();
      }
    }, n);
    await cycle(10);
    const after10 = await usage();
    await cycle(40);
    const after50 = await usage();
    // A leak of one engine per cycle (its WebAssembly memory is 16+ MiB) would add 600+ MiB.
    assert.ok(after50 < after10 + 64 * 1048576,
              `memory after 10 cycles ${(after10 / 1048576).toFixed(0)} MiB, after 50 ` +
              `${(after50 / 1048576).toFixed(0)} MiB`);
    // And a viewer still gets a context and draws.
    const frames = await page.evaluate(async () => {
      const { create } = await import("./teardrop.js");
      const c = document.createElement("canvas");
      document.body.append(c);
      const v = await create(c, { scene: "primitives", width: 64, height: 64 });
      while (v.frames < 2) await new Promise((r) => requestAnimationFrame(r));
      return v.frames;
    });
    assert.ok(frames >= 2, logs.join("\n"));
  } finally {
    await page.close();
  }
});

test("a lost WebGL context is restored with every GPU resource and the same picture", { timeout: 180000 }, async () => {
  const { page, logs } = await openPage(`index.html?scale=${kScale}&size=320x180&capture=2&renderer=ssao`);
  try {
    await waitForDemo(page, logs);
    const result = await page.evaluate(async () => {
      const v = window.teardropDemo;
      window.onerror = null;
      const snap = async () => {
        const c = await v.capture();
        return { width: c.width, height: c.height, pixels: Array.from(c.pixels) };
      };
      const before = await snap();
      const gl = v.canvas.getContext("webgl2");
      const ext = gl.getExtension("WEBGL_lose_context");
      const lost = new Promise((r) => v.addEventListener("contextlost", r, { once: true }));
      ext.loseContext();
      await lost;
      const framesWhileLost = v.frames;
      await new Promise((r) => setTimeout(r, 300));
      const stillLost = v.frames;
      const restored = new Promise((r) => v.addEventListener("contextrestored", r, { once: true }));
      ext.restoreContext();
      await restored;
      const afterShot = await snap();
      return { before, afterShot, framesWhileLost, stillLost, error: v.error };
    }).catch((e) => assert.fail(e.message + "\n" + logs.slice(-30).join("\n")));
    assert.equal(result.error, "");
    assert.equal(result.stillLost, result.framesWhileLost, "no frames are drawn into a lost context");
    const d = compare(result.afterShot, result.before, 0);
    assert.ok(d.sameSize && d.fraction === 0,
              `after restore ${(100 * d.fraction).toFixed(3)}% of pixels differ (max ${d.max})`);
  } finally {
    await page.close();
  }
});

test("a missing or truncated model shows an error naming it in the demo page", { timeout: 120000 }, async () => {
  const models = join(site, "test-models");
  mkdirSync(models, { recursive: true });
  const good = readFileSync(join(site, "city", kScale, "city.tdmesh"));
  writeFileSync(join(models, "cut.tdmesh"), good.subarray(0, good.length >> 1));
  for (const [model, pattern] of [["test-models/nothing-here.tdmesh", /nothing-here\.tdmesh: HTTP 404/],
                                  ["test-models/cut.tdmesh", /cut\.tdmesh: truncated/]]) {
    const { page } = await openPage(`index.html?model=${model}&size=160x90`);
    try {
      await page.waitForFunction(() => window.teardropError, null, { timeout: 60000 });
      const shown = await page.locator("#loading-text").textContent();
      assert.match(shown, pattern);
    } finally {
      await page.close();
    }
  }
  const { page } = await openPage("index.html?scale=123&size=160x90");
  try {
    await page.waitForFunction(() => window.teardropError, null, { timeout: 60000 });
    assert.match(await page.evaluate(() => window.teardropError), /was not generated: run \.\/teardrop demo --scales 123/);
  } finally {
    await page.close();
  }
});

test("<teardrop-view> loads its src, draws, and removing it destroys the viewer", { timeout: 120000 }, async () => {
  const { page, logs } = await openPage("viewer.html?scene=empty&size=32x32");
  try {
    await page.waitForFunction(() => window.teardropError || window.viewer, null, { timeout: 60000 });
    const result = await page.evaluate(async (scale) => {
      await import("./teardrop.js");  // defines the element
      const el = document.createElement("teardrop-view");
      el.setAttribute("src", `city/${scale}/city.tdmesh`);
      el.setAttribute("files", "city_atlas.png");
      el.setAttribute("path", "deferred");
      el.setAttribute("width", "160");
      el.setAttribute("height", "90");
      const loaded = new Promise((resolve, reject) => {
        el.addEventListener("load", (e) => resolve(e.detail));
        el.addEventListener("error", (e) => reject(new Error(e.detail.message)));
      });
      document.body.append(el);
      const report = await loaded;
      const viewer = el.viewer;
      // Frames drawn since the model arrived (before it, the empty scene is a single clear).
      const first = viewer.frames;
      while (viewer.frames < first + 2) await new Promise((r) => requestAnimationFrame(r));
      const passes = viewer.stats().passes;
      el.setAttribute("path", "forward");  // attributes stay live
      await viewer.capture();
      const after = viewer.stats().passes;
      let destroyed = false;
      viewer.addEventListener("destroyed", () => { destroyed = true; });
      el.remove();
      return { triangles: report.triangles, passes, after, destroyed, nulled: el.viewer === null };
    }, kScale);
    assert.ok(result.triangles > 0);
    assert.deepEqual(result.passes, ["gbuffer", "lighting"]);
    assert.deepEqual(result.after, ["forward"]);
    assert.ok(result.destroyed && result.nulled, "removing the element destroyed its viewer");
  } catch (e) {
    throw new Error(e.message + "\n" + logs.join("\n"));
  } finally {
    await page.close();
  }
});

// A real out-of-memory abort while loading, and a stalled download: faults.test.mjs.
