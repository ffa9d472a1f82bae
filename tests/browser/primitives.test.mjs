// The web build in headless Chromium: the page renders the primitives scene, and its real
// canvas pixels match the native GLES context's golden (same GLSL ES source, another rasteriser).
import { after, before, test } from "node:test";
import assert from "node:assert/strict";
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { startServer } from "../../tools/serve.mjs";
import { compare, decodePng, launch, readGolden, writePng } from "./browser.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, "..", "..");
const site = process.env.TEARDROP_WEB_SITE ?? join(root, "build", "web", "site");
const outDir = join(root, "build", "browser-test-output");

let server, url, browser;
before(async () => {
  ({ server, url } = await startServer(site));
  browser = await launch();
});
after(async () => {
  await browser?.close();
  server?.close();
});

async function openPage(query) {
  const page = await browser.newPage({ viewport: { width: 800, height: 600 } });
  const logs = [];
  page.on("console", (m) => logs.push(m.text()));
  page.on("pageerror", (e) => logs.push("pageerror: " + e.message));
  await page.goto(url + "viewer.html" + query);
  return { page, logs };
}

// The frame the engine captured (the WebGL drawing buffer read back right after rendering).
function readCapture(page) {
  return page.evaluate(() => {
    const c = window.viewer.heldCapture();
    return { width: c.width, height: c.height, pixels: Array.from(c.pixels) };
  });
}

// Tolerances against the native GLES context's golden (llvmpipe), each with its reason (measured on
// Chromium 156 / SwiftShader vs Mesa 22.3 llvmpipe: 28% of pixels differ by 1-2, 0.075% by more
// than 4, all on silhouettes):
// - channel limit 4/255: the two rasterisers round the sRGB encode and interpolants
//   differently by a step or two; a shading change moves colours by far more;
// - 0.5% of pixels (~7x the measured 0.075%): silhouette pixels covered by one rasteriser and
//   not the other. A missing object or a wrong material changes several percent.
const kMaxChannel = 4;
const kMaxFraction = 0.005;

test("the page renders the primitives scene and its pixels match the GLES golden", async () => {
  const { page, logs } = await openPage("?size=320x180&capture=3");
  try {
    await page.waitForFunction(() => window.teardropError || window.teardropFrames >= 4,
                               null, { timeout: 60000 });
    const error = await page.evaluate(() => window.teardropError);
    assert.equal(error, undefined, `page error: ${error}\n${logs.join("\n")}`);

    const stats = await page.evaluate(() => window.viewer.stats());
    assert.equal(stats.api, "webgl2");
    assert.deepEqual(stats.passes, ["forward"]);
    assert.equal(stats.draw_calls, 6);
    assert.equal(stats.width, 320);
    assert.equal(stats.height, 180);

    // Frame 3 as the engine read it back from the WebGL drawing buffer.
    const captured = await readCapture(page);
    const golden = readGolden("primitives");
    const vsGolden = compare(captured, golden, kMaxChannel);
    mkdirSync(outDir, { recursive: true });
    writeFileSync(join(outDir, "primitives_webgl2.png"), writePng(join(outDir, "x"), captured));
    assert.ok(vsGolden.sameSize, "capture size differs from the golden");
    assert.ok(vsGolden.fraction <= kMaxFraction,
              `WebGL2 frame vs GLES golden: ${(vsGolden.fraction * 100).toFixed(2)}% of pixels ` +
              `differ by more than ${kMaxChannel} (max ${vsGolden.max}); see ${outDir}`);

    // What the page shows: a screenshot of the canvas element, composited by the browser.
    const shot = decodePng(await page.locator("#canvas").screenshot());
    writeFileSync(join(outDir, "primitives_screenshot.png"), writePng(join(outDir, "y"), shot));
    const vsCapture = compare(shot, captured, 2);
    assert.ok(vsCapture.sameSize, `screenshot ${shot.width}x${shot.height} vs canvas 320x180`);
    assert.ok(vsCapture.fraction <= 0.001,
              `the displayed canvas differs from the rendered frame (${vsCapture.fraction})`);
  } finally {
    await page.close();
  }
});

// The shading set (uniform block, 64-light loop, matcap, rim, normal map, sRGB textures) in
// WebGL2 against the native GLES context's golden, same tolerance as above.
test("the materials scene matches the GLES golden in WebGL2", async () => {
  const { page, logs } = await openPage("?scene=materials&size=480x270&capture=1");
  try {
    await page.waitForFunction(() => window.teardropError || window.teardropFrames >= 2, null, { timeout: 60000 });
    assert.equal(await page.evaluate(() => window.teardropError), undefined, logs.join("\n"));
    const captured = await readCapture(page);
    mkdirSync(outDir, { recursive: true });
    writeFileSync(join(outDir, "materials_webgl2.png"), writePng(join(outDir, "m"), captured));
    const golden = readGolden("materials");
    const cmp = compare(captured, golden, kMaxChannel);
    assert.ok(cmp.sameSize, "capture size differs from the golden");
    assert.ok(cmp.fraction <= kMaxFraction,
              `WebGL2 materials vs GLES golden: ${(cmp.fraction * 100).toFixed(2)}% of pixels differ ` +
              `by more than ${kMaxChannel} (max ${cmp.max}); see ${outDir}`);
  } finally {
    await page.close();
  }
});

// Sun shadows in WebGL2 (a depth atlas read through sampler2DShadow, PCF) against the native
// GLES context's goldens, forward and deferred; and off when asked.
for (const renderer of ["forward", "deferred"]) {
  test(`sun shadows (${renderer}) match the GLES golden in WebGL2`, async () => {
    const { page, logs } = await openPage(`?scene=shadows&size=480x270&capture=1&renderer=${renderer}`);
    try {
      await page.waitForFunction(() => window.teardropError || window.teardropFrames >= 2, null, { timeout: 60000 });
      assert.equal(await page.evaluate(() => window.teardropError), undefined, logs.join("\n"));
      const stats = await page.evaluate(() => window.viewer.stats());
      assert.equal(stats.passes[0], "shadows");
      assert.equal(stats.shadows.active, true);
      assert.equal(stats.effects.shadows.ran, true, stats.effects.shadows.reason);
      const captured = await readCapture(page);
      mkdirSync(outDir, { recursive: true });
      writeFileSync(join(outDir, `shadows_${renderer}_webgl2.png`), writePng(join(outDir, "s"), captured));
      const cmp = compare(captured, readGolden(`shadows_${renderer}`), kMaxChannel);
      assert.ok(cmp.sameSize, "capture size differs from the golden");
      assert.ok(cmp.fraction <= kMaxFraction,
                `WebGL2 shadows vs GLES golden: ${(cmp.fraction * 100).toFixed(2)}% of pixels differ ` +
                `by more than ${kMaxChannel} (max ${cmp.max}); see ${outDir}`);
      // Off: no shadow pass, and the stats say why.
      await page.evaluate(() => window.viewer.setShadows("off"));
      await page.waitForFunction(() => !window.viewer.stats().passes.includes("shadows"), null, { timeout: 30000 });
      assert.equal((await page.evaluate(() => window.viewer.stats())).effects.shadows.reason, "off (the setting)");
    } finally {
      await page.close();
    }
  });
}

// Deferred + SSAO in WebGL2 (integer G-buffer, packHalf2x16, texelFetch, the TdSsao block)
// against the native GLES context's goldens: lit and AO-only.
for (const vis of ["lit", "ao"]) {
  test(`deferred + SSAO (${vis}) matches the GLES golden in WebGL2`, async () => {
    const { page, logs } = await openPage(`?size=320x180&capture=3&renderer=ssao&vis=${vis}`);
    try {
      await page.waitForFunction(() => window.teardropError || window.teardropFrames >= 4, null, { timeout: 60000 });
      assert.equal(await page.evaluate(() => window.teardropError), undefined, logs.join("\n"));
      const stats = await page.evaluate(() => window.viewer.stats());
      assert.deepEqual(stats.passes, ["gbuffer", "ssao", "ssao-blur-x", "ssao-blur-y", "ssao-upsample", "lighting"]);
      const captured = await readCapture(page);
      mkdirSync(outDir, { recursive: true });
      writeFileSync(join(outDir, `ssao_${vis}_webgl2.png`), writePng(join(outDir, "s"), captured));
      const golden = readGolden(`ssao_${vis}`);
      const cmp = compare(captured, golden, kMaxChannel);
      assert.ok(cmp.sameSize);
      // The AO view shows the raw estimate of 4 kernel points (the default), each worth half the
      // AO at intensity 2: where the rasterisers disagree on a silhouette, a neighbour's sample
      // flips and moves its AO by a large step. Measured at 4 points: 0.67% of pixels by more
      // than 4 (max 66); 1% leaves room, and a missing occluder changes several percent.
      const maxFraction = vis === "ao" ? 0.01 : kMaxFraction;
      assert.ok(cmp.fraction <= maxFraction,
                `WebGL2 ssao ${vis} vs GLES golden: ${(cmp.fraction * 100).toFixed(2)}% differ by more ` +
                `than ${kMaxChannel} (max ${cmp.max}); see ${outDir}`);
    } finally {
      await page.close();
    }
  });
}

test("an unknown scene shows a readable error in the page", async () => {
  const { page } = await openPage("?scene=no-such-scene");
  try {
    await page.waitForFunction(() => window.teardropError, null, { timeout: 60000 });
    const text = await page.locator("#status").textContent();
    assert.match(text, /unknown scene 'no-such-scene'/);
  } finally {
    await page.close();
  }
});

// Reads the frame the engine captures next (after `teardrop_capture_next`).
async function captureNext(page) {
  return page.evaluate(async () => {
    const c = await window.viewer.capture();
    return { width: c.width, height: c.height, pixels: Array.from(c.pixels) };
  });
}

function countPureGreen(image) {
  let n = 0;
  for (let i = 0; i < image.pixels.length; i += 4)
    if (image.pixels[i] === 0 && image.pixels[i + 1] === 255 && image.pixels[i + 2] === 0) ++n;
  return n;
}

test("shader hot reload in the page: an edit is used, a broken edit keeps the last good program", { timeout: 90000 }, async () => {
  const { page, logs } = await openPage("?size=160x90&capture=2");
  try {
    await page.waitForFunction(() => window.teardropError || window.teardropFrames >= 3, null, { timeout: 60000 });
    assert.equal(await page.evaluate(() => window.teardropError), undefined, logs.join("\n"));
    assert.equal(countPureGreen(await captureNext(page)), 0);

    // Declares what the materials set (color, and diffuseMap for the textured variant).
    const green = "layout(location = 0) out vec4 o_color;\nuniform vec3 color;\n" +
                  "#ifdef TD_DIFFUSE_MAP\nuniform sampler2D diffuseMap;\n#endif\n" +
                  "void main() { o_color = vec4(0.0, 1.0, 0.0, 1.0); }\n";
    const ok = await page.evaluate((src) => window.viewer.reloadShaders({ "basic.frag": src }), green);
    assert.ok(ok.replaced >= 2, `reloaded ${ok.replaced} programs`);  // basic and basic+TD_DIFFUSE_MAP
    assert.deepEqual(ok.errors, []);
    const afterEdit = countPureGreen(await captureNext(page));
    assert.ok(afterEdit > 200, `the cube and cylinder (basic material) turn green: ${afterEdit} pixels`);

    const broken = "layout(location = 0) out vec4 o_color;\nvoid main() {\n  o_color = vec4(colour, 1.0);\n}\n";
    const bad = await page.evaluate((src) => window.viewer.reloadShaders({ "basic.frag": src }), broken);
    assert.ok(bad.errors.length >= 1);
    assert.match(bad.errors[0], /shader 'basic[^']*': fragment stage failed/);
    assert.match(bad.errors[0], /colour/);
    assert.equal(countPureGreen(await captureNext(page)), afterEdit, "the last good program stays");
  } finally {
    await page.close();
  }
});

test("a model fetched by the page loads with progress events and matches the GLES golden", { timeout: 90000 }, async () => {
  // The page fetches the OBJ and its MTL into the engine's file system (one fetch each), the
  // engine reports its loading stages back, and the picture is the native Cornell box golden.
  const models = join(site, "test-models");
  mkdirSync(models, { recursive: true });
  const corpus = join(root, "tests", "data", "obj", "tinyobjloader-models");
  for (const f of ["cornell_box.obj", "cornell_box.mtl"])
    writeFileSync(join(models, f), readFileSync(join(corpus, f)));
  const { page, logs } = await openPage(
      "?model=test-models/cornell_box.obj&files=cornell_box.mtl&size=200x200&capture=2");
  try {
    await page.waitForFunction(() => window.teardropError ||
                                     (window.viewer?.lastLoad && window.viewer.heldCapture().width > 0),
                               null, { timeout: 60000 });
    assert.equal(await page.evaluate(() => window.teardropError), undefined, logs.join("\n"));
    const progress = await page.evaluate(() => window.teardropProgress);
    const stages = new Set(progress.map((e) => e.stage));
    assert.ok(stages.has("download"), JSON.stringify([...stages]));
    assert.ok(stages.has("parse"), JSON.stringify([...stages]));
    const last = progress.filter((e) => e.stage === "parse").pop();
    assert.equal(last.done, last.total);
    const load = await page.evaluate(() => window.viewer.lastLoad);
    assert.equal(load.source, "obj");
    assert.ok(load.triangles > 0);
    assert.equal(load.materials, 5);
    const actual = await readCapture(page);
    const golden = readGolden("cornell_box");
    const d = compare(actual, golden, kMaxChannel);
    if (d.fraction > kMaxFraction) {
      mkdirSync(outDir, { recursive: true });
      writeFileSync(join(outDir, "cornell_box_web.png"), writePng(null, actual));
    }
    assert.ok(d.sameSize && d.fraction <= kMaxFraction,
              `differs from the GLES golden in ${(100 * d.fraction).toFixed(3)}% of pixels`);
  } finally {
    await page.close();
  }
});

test("a model that cannot be fetched is a readable error naming it", async () => {
  const { page } = await openPage("?model=test-models/missing.tdmesh");
  try {
    await page.waitForFunction(() => window.teardropError, null, { timeout: 60000 });
    assert.match(await page.evaluate(() => window.teardropError), /missing\.tdmesh: HTTP 404/);
  } finally {
    await page.close();
  }
});
