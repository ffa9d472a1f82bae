// The browser under load: a long walk through the city with the renderer switched every
// segment, WebGL context loss/restore cycles, then viewer create/destroy cycles, in headless
// Chromium (SwiftShader), sampling the JS heap, the viewer's WebAssembly memory and its GPU
// bytes. Method and results: docs/browser-soak.md.
//
//   node bench/web/soak.mjs [--minutes 10] [--scale 1] [--size 640x360] [--losses 20]
//                           [--cycles 100] [--segment-seconds 10] [--warmup-seconds 30]
//                           [--site DIR] [--out FILE.json] [--short]
//
// --short: the browser tests' version (tests/browser/soak.test.mjs): scale 0.02, a 60 s walk
// in 5 s segments (30 s of warm-up), 3 losses, 20 create/destroy cycles (10 of warm-up);
// about 90 s.
// The site is a web build's site folder (default build/web/site, or TEARDROP_WEB_SITE) with
// the city generated at --scale (tools/make-demo-cities.sh). Served on 127.0.0.1 only.
// Exit code 1 when a target is missed: memory growth after warm-up above 5 %, or any error.
import { cpus, totalmem } from "node:os";
import { existsSync, writeFileSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { startServer } from "../../tools/serve.mjs";
import { launch } from "../../tests/browser/browser.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const repo = resolve(here, "../..");

export const kTargets = { growth: 0.05, errors: 0 };
const RENDERERS = ["forward", "deferred", "ssao"];

export const kShort = { minutes: 1, scale: "0.02", size: "320x180", losses: 3, cycles: 20,
                        segmentSeconds: 5, warmupSeconds: 30 };
export const kFull = { minutes: 10, scale: "1", size: "640x360", losses: 20, cycles: 100,
                       segmentSeconds: 10, warmupSeconds: 30 };

// Growth of each metric from `first` to `last` sample (fractions; 0.05 is 5 %).
function growth(first, last) {
  const g = (k) => (first[k] > 0 ? last[k] / first[k] - 1 : 0);
  return { jsHeap: g("jsHeap"), wasm: g("wasm"), gpu: g("gpu") };
}
const worst = (list) => ({
  jsHeap: Math.max(0, ...list.map((g) => g.jsHeap)),
  wasm: Math.max(0, ...list.map((g) => g.wasm)),
  gpu: Math.max(0, ...list.map((g) => g.gpu)),
});

export async function runSoak(options = {}) {
  const o = { ...(options.short ? kShort : kFull), ...options };
  const site = resolve(o.site ?? process.env.TEARDROP_WEB_SITE ?? join(repo, "build", "web", "site"));
  const log = o.log ?? (() => {});
  if (!existsSync(join(site, "city", o.scale, "city.tdmesh")))
    throw new Error(`no city at scale ${o.scale} in ${site}: tools/make-demo-cities.sh ` +
                    `build/native/bin/teardrop ${site} ${o.scale}`);
  const { server, url } = await startServer(site);
  const browser = await launch();
  const started = Date.now();
  const elapsed = () => (Date.now() - started) / 1000;
  const errors = [], warnings = [], samples = [];
  const error = (source, message) => {
    errors.push({ t: elapsed(), source, message });
    log(`error (${source}): ${message}`);
  };
  let page;
  try {
    const [w, h] = o.size.split("x").map(Number);
    page = await browser.newPage({ viewport: { width: w + 40, height: h + 40 } });
    page.on("console", (m) => {
      const text = m.text();
      // A failed request is counted below, with its address (this line has none).
      if (text.startsWith("Failed to load resource")) return;
      // The engine's log reaches the console through Emscripten's print/printErr; its
      // errors start with "error: " (engine/core/Log.cpp).
      if (m.type() === "error" || text.startsWith("error: ")) error("console", text);
      else if (m.type() === "warning") warnings.push({ t: elapsed(), message: text });
    });
    page.on("pageerror", (e) => error("pageerror", e.message));
    page.on("response", (r) => {
      // The browser asks for /favicon.ico by itself; the site has none.
      if (r.status() >= 400 && new URL(r.url()).pathname !== "/favicon.ico")
        error("http", `${r.status()} ${r.url()}`);
    });
    // Chromium reports the demo's scene.json fetch as net::ERR_ABORTED after its 200 answer
    // was read in full (with the teardrop.js before the stall timeout too); the page has its
    // bytes, so that is a warning. A request with no good answer is an error.
    page.on("requestfailed", async (r) => {
      const message = `${r.url()}: ${r.failure()?.errorText}`;
      const answer = await r.response().catch(() => null);
      if (answer?.ok()) warnings.push({ t: elapsed(), message: "request after a good answer: " + message });
      else error("request", message);
    });
    const cdp = await page.context().newCDPSession(page);
    await page.goto(`${url}index.html?scale=${o.scale}&size=${o.size}&path=forward`);
    await page.waitForFunction(() => window.teardropError || window.teardropDemo, null,
                               { timeout: 15 * 60000, polling: 500 });
    const loadSeconds = elapsed();
    const startError = await page.evaluate(() => window.teardropError);
    if (startError) throw new Error(`the demo page failed: ${startError}`);
    const city = await page.evaluate(() => {
      const v = window.teardropDemo;
      window.soakErrors = [];
      v.addEventListener("error", (e) => window.soakErrors.push(e.detail.message));
      v.setRenderer("forward");
      return { triangles: v.lastLoad?.triangles ?? v.stats().triangles, stats: v.stats() };
    });
    log(`scale ${o.scale}: loaded in ${loadSeconds.toFixed(1)} s, ${city.triangles} triangles`);

    // One sample: the page's JS heap after a full collection (CDP), and the walking viewer's
    // WebAssembly memory and GPU bytes (its frame statistics' gpu_bytes). The inspector keeps
    // every console message's arguments in the page's heap (about 1.3 KiB per line; each new
    // viewer logs ten), which a page without DevTools does not: they are dropped first. The
    // page keeps allocating between a collection and the reading (frame statistics, the
    // demo's panel), so the least of three readings is taken as the heap that stays.
    const sample = async (phase) => {
      await cdp.send("Runtime.discardConsoleEntries");
      let heap = null;
      for (let k = 0; k < 3; ++k) {
        await cdp.send("HeapProfiler.collectGarbage");
        const u = await cdp.send("Runtime.getHeapUsage");
        if (!heap || u.usedSize < heap.usedSize) heap = u;
      }
      const v = await page.evaluate(() => {
        const v = window.teardropDemo, s = v.stats();
        const pending = window.soakErrors.splice(0);
        return { wasm: v.memoryBytes, gpu: s.gpu_bytes, renderer: s.path, frames: v.frames,
                 position: s.camera.position, forward: s.camera.forward,
                 engineError: v.error || window.teardropError || "", pending };
      });
      for (const m of v.pending) error("viewer error event", m);
      if (v.engineError) error("viewer.error", v.engineError);
      const s = { t: elapsed(), phase, jsHeap: heap.usedSize, jsHeapTotal: heap.totalSize,
                  wasm: v.wasm, gpu: v.gpu, renderer: v.renderer, frames: v.frames,
                  position: v.position, forward: v.forward };
      samples.push(s);
      log(`${s.t.toFixed(0).padStart(5)} s  ${phase.padEnd(6)} ${s.renderer.padEnd(8)} ` +
          `js ${(s.jsHeap / 1048576).toFixed(2)} MiB  wasm ${(s.wasm / 1048576).toFixed(0)} MiB  ` +
          `gpu ${(s.gpu / 1048576).toFixed(1)} MiB  frames ${s.frames}`);
      return s;
    };

    // ---- the walk: per segment a quarter turn to the right (setCamera from where it stands:
    // the FPS controller takes the new orientation), then W, S, A, D held for 1/2, 1/4, 1/8
    // and 1/8 of it, so each segment ends a quarter segment's walk further on and four make a
    // square that comes back near the start, in the streets. The renderer changes at each
    // segment's start and the sample is taken at its end.
    await page.focus("#canvas");
    const hold = async (key, seconds) => {
      await page.keyboard.down(key);
      await page.waitForTimeout(seconds * 1000);
      await page.keyboard.up(key);
    };
    const segments = Math.max(1, Math.round((o.minutes * 60) / o.segmentSeconds));
    for (let i = 0; i < segments; ++i) {
      const renderer = RENDERERS[i % RENDERERS.length];
      await page.evaluate((r) => {
        const v = window.teardropDemo;
        v.setPath(r);
        const { position: p, forward: f } = v.stats().camera;
        v.setCamera(p, [p[0] - f[2], p[1] + f[1], p[2] + f[0]]);  // forward turned -90° about +Y
      }, renderer);
      const T = o.segmentSeconds;
      for (const [key, share] of [["w", 0.5], ["s", 0.25], ["a", 0.125], ["d", 0.125]]) await hold(key, share * T);
      await sample(elapsed() - loadSeconds < o.warmupSeconds ? "warmup" : "walk");
    }

    // ---- context loss and restore on the walking viewer.
    const lossBefore = await sample("loss");
    const lossCycles = await page.evaluate(async (count) => {
      const v = window.teardropDemo;
      const gl = v.canvas.getContext("webgl2");
      const ext = gl.getExtension("WEBGL_lose_context");
      const frame = () => new Promise((r) => requestAnimationFrame(r));
      const out = [];
      for (let i = 0; i < count; ++i) {
        const lost = new Promise((r) => v.addEventListener("contextlost", r, { once: true }));
        ext.loseContext();
        await lost;
        await new Promise((r) => setTimeout(r, 100));
        const restored = new Promise((r) => v.addEventListener("contextrestored", r, { once: true }));
        ext.restoreContext();
        await restored;
        const frames = v.frames;
        while (v.frames < frames + 2) await frame();
        out.push({ gpu: v.stats().gpu_bytes, error: v.error });
      }
      return out;
    }, o.losses);
    for (const c of lossCycles) if (c.error) error("after restore", c.error);
    const lossAfter = await sample("loss");
    // A restore remakes what the next frames need: objects made lazily (occlusion queries for
    // chunks in view) may come back fewer; more than before by over the target is a leak.
    const gpuChanged = lossCycles.filter((c) => c.gpu !== lossBefore.gpu).length;
    const gpuGrown = lossCycles.filter((c) => c.gpu > lossBefore.gpu * (1 + kTargets.growth)).length;

    // ---- create/destroy cycles beside the walking viewer: each a new canvas and viewer
    // (the primitives scene), one frame, destroy. A WeakRef to each destroyed engine tells
    // whether anything still holds it after a collection.
    await page.evaluate(() => { window.soakDestroyed = []; });
    const cycle = (count) => page.evaluate(async (n) => {
      const { create } = await import("./teardrop.js");
      for (let i = 0; i < n; ++i) {
        const c = document.createElement("canvas");
        c.width = c.height = 64;
        document.body.append(c);
        const v = await create(c, { scene: "primitives" });
        while (v.frames < 1) await new Promise((r) => requestAnimationFrame(r));
        window.soakDestroyed.push({ core: new WeakRef(v._core), bytes: v.memoryBytes });
        v.destroy();
        c.remove();
      }
    }, count);
    // The first ten cycles grow the heap once, by about 10 % (compiled code and inline caches;
    // it levels off after them with or without more cycles): measured from the tenth.
    const warmCycles = Math.min(10, o.cycles - 1);
    await cycle(warmCycles);
    const cyclesBefore = await sample("cycles");
    let done = warmCycles, lastSample = Date.now();
    while (done < o.cycles) {
      const n = Math.min(5, o.cycles - done);
      await cycle(n);
      done += n;
      if (Date.now() - lastSample >= o.segmentSeconds * 1000 && done < o.cycles) {
        await sample("cycles");
        lastSample = Date.now();
      }
    }
    const cyclesAfter = await sample("cycles");
    const alive = await page.evaluate(() => {
      const live = window.soakDestroyed.filter((d) => d.core.deref());
      return { count: live.length, bytes: live.reduce((s, d) => s + d.bytes, 0),
               of: window.soakDestroyed.length };
    });
    const framesAtEnd = await page.evaluate(async () => {
      const v = window.teardropDemo, f = v.frames;
      while (v.frames < f + 2) await new Promise((r) => requestAnimationFrame(r));
      return v.frames;
    });

    // ---- growth after warm-up. The walk: per renderer (each renderer holds its own
    // targets), its last sample against its first after warm-up. Loss: after the last
    // restore against before the first. Cycles: after all against after the warm-up cycles.
    const walk = samples.filter((s) => s.phase === "walk");
    const perRenderer = RENDERERS.map((r) => walk.filter((s) => s.renderer === r)).filter((l) => l.length >= 2);
    const walkGrowth = worst(perRenderer.map((l) => growth(l[0], l.at(-1))));
    const lossGrowth = growth(lossBefore, lossAfter);
    const cyclesGrowth = growth(cyclesBefore, cyclesAfter);
    // How far the last sample stood from the start, and how far the camera went between
    // samples in all (the walk is out and back each segment, so this is a lower bound).
    const start = city.stats.camera.position;
    const away = (s) => Math.hypot(...s.position.map((v, i) => v - start[i]));
    const walkSamples = samples.filter((s) => s.phase === "warmup" || s.phase === "walk");
    let path = 0;
    for (let i = 1; i < walkSamples.length; ++i)
      path += Math.hypot(...walkSamples[i].position.map((v, k) => v - walkSamples[i - 1].position[k]));
    const turned = walkSamples.length >= 2 &&
                   walkSamples[0].forward.some((v, k) => Math.abs(v - walkSamples[1].forward[k]) > 1e-3);
    const phases = {
      walk: { samples: walk.length, comparedPerRenderer: perRenderer.map((l) => l[0].renderer),
              growth: walkGrowth, fps: walk.length >= 2 ? (walk.at(-1).frames - walk[0].frames) / (walk.at(-1).t - walk[0].t) : 0,
              distanceFromStart: walk.length ? away(walk.at(-1)) : 0, pathBetweenSamples: path,
              lookTurned: turned },
      loss: { cycles: lossCycles.length, growth: lossGrowth, gpuBytes: lossBefore.gpu,
              cyclesWithOtherGpuBytes: gpuChanged, cyclesWithMoreGpuBytes: gpuGrown },
      cycles: { cycles: done, warmupCycles: warmCycles, growth: cyclesGrowth,
                destroyedEnginesStillAlive: alive.count, theirWasmBytes: alive.bytes,
                walkingViewerFramesAfter: framesAtEnd },
    };
    const failures = [];
    for (const [name, p] of Object.entries(phases))
      for (const [metric, g] of Object.entries(p.growth))
        if (g > kTargets.growth) failures.push(`${name}: ${metric} grew ${(100 * g).toFixed(1)} % (target ${100 * kTargets.growth} %)`);
    if (perRenderer.length < RENDERERS.length)
      failures.push(`walk: only ${perRenderer.length} renderers had two samples after warm-up (a longer --minutes)`);
    if (gpuGrown) failures.push(`loss: ${gpuGrown} restores gave more than ${lossBefore.gpu} GPU bytes by over 5 %`);
    // One destroyed engine may still be referenced by the last cycle's pending callbacks.
    if (alive.count > 1) failures.push(`cycles: ${alive.count} of ${alive.of} destroyed engines still alive after GC`);
    if (errors.length > kTargets.errors) failures.push(`${errors.length} errors (target ${kTargets.errors})`);
    const browserVersion = browser.version();
    return {
      date: new Date().toISOString(),
      machine: { cpus: cpus().length, cpu: cpus()[0]?.model, memoryBytes: totalmem(),
                 browser: `Chromium ${browserVersion} headless, SwiftShader WebGL2` },
      options: { short: !!options.short, minutes: o.minutes, scale: o.scale, size: o.size,
                 losses: o.losses, cycles: o.cycles, segmentSeconds: o.segmentSeconds,
                 warmupSeconds: o.warmupSeconds },
      city: { scale: o.scale, triangles: city.triangles, loadSeconds },
      method: "each sample: CDP Runtime.discardConsoleEntries, then the least usedSize of three " +
              "HeapProfiler.collectGarbage + Runtime.getHeapUsage; the walking viewer's " +
              "memoryBytes (its WebAssembly memory) and stats().gpu_bytes",
      targets: kTargets, phases, errors, warnings: warnings.length, warningSamples: warnings.slice(0, 10),
      samples, seconds: elapsed(), failures, pass: failures.length === 0,
    };
  } finally {
    await page?.close().catch(() => {});
    await browser.close();
    server.close();
  }
}

export function summarize(r) {
  const pct = (g) => `js heap ${(100 * g.jsHeap).toFixed(2)} %, wasm ${(100 * g.wasm).toFixed(2)} %, gpu ${(100 * g.gpu).toFixed(2)} %`;
  const p = r.phases;
  return [
    `soak: scale ${r.city.scale} (${r.city.triangles} triangles, loaded in ${r.city.loadSeconds.toFixed(1)} s), ` +
      `${r.options.size}, ${r.seconds.toFixed(0)} s in all`,
    `  walk   ${p.walk.samples} samples after warm-up, ${p.walk.fps.toFixed(1)} fps; growth ${pct(p.walk.growth)}`,
    `  loss   ${p.loss.cycles} loss/restore cycles; growth ${pct(p.loss.growth)}; ` +
      `${p.loss.cyclesWithOtherGpuBytes} restores with other GPU bytes`,
    `  cycles ${p.cycles.cycles} create/destroy; growth ${pct(p.cycles.growth)}; ` +
      `${p.cycles.destroyedEnginesStillAlive} destroyed engines alive after GC`,
    `  errors ${r.errors.length} (warnings ${r.warnings})`,
    r.pass ? "  all targets met" : "  MISSED: " + r.failures.join("; "),
  ].join("\n");
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const argv = process.argv.slice(2);
  const opt = (name) => {
    const i = argv.indexOf("--" + name);
    return i >= 0 ? argv[i + 1] : undefined;
  };
  const options = { short: argv.includes("--short"), log: (t) => console.log(t) };
  for (const [key, name, parse] of [["minutes", "minutes", Number], ["scale", "scale", String],
                                    ["size", "size", String], ["losses", "losses", Number],
                                    ["cycles", "cycles", Number], ["segmentSeconds", "segment-seconds", Number],
                                    ["warmupSeconds", "warmup-seconds", Number], ["site", "site", String]])
    if (opt(name) !== undefined) options[key] = parse(opt(name));
  const report = await runSoak(options);
  const out = opt("out");
  if (out) writeFileSync(out, JSON.stringify(report, null, 1) + "\n");
  console.log(summarize(report));
  process.exit(report.pass ? 0 : 1);
}
