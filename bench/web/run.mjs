// Side-by-side: Teardrop's three web renderers vs three.js, Babylon.js, PlayCanvas and a raw
// WebGL2 single draw, on the generated city, in headless Chromium (SwiftShader). See
// docs/web-peers.md.
//
//   cd bench/web && npm ci          (once; this script installs nothing)
//   node bench/web/run.mjs [--scale S] [--runs N] [--frames N] [--warmup N] [--json OUT.json]
//                          [--engines a,b,...] [--pieces] [--shots DIR] [--ao-images]
//                          [--data DIR] [--timeout SECONDS] [--view street|detail]
//
// It generates what it needs: the city (teardrop gen-city + convert, exact floats) and the
// peers' flat arrays (flatten.mjs) under --data (default /tmp/teardrop-web-peers), and a
// site folder there of symlinks: build/web/site (./teardrop build-web makes it), the pages
// under bench/web/pages, bench/web/node_modules and the data. One fresh Chromium per page
// load; the engines interleaved run by run.
import { execFileSync } from "node:child_process";
import { existsSync, mkdirSync, readdirSync, readFileSync, rmSync, statSync, symlinkSync, writeFileSync } from "node:fs";
import { cpus, totalmem } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { PNG } from "pngjs";
import { flatten } from "./flatten.mjs";
import { startServer } from "../../tools/serve.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const repo = resolve(here, "../..");

// ---- options
const argv = process.argv.slice(2);
const opt = (name, def) => {
  const i = argv.indexOf("--" + name);
  return i >= 0 ? argv[i + 1] : def;
};
const flag = (name) => argv.includes("--" + name);
if (flag("help")) {
  console.log(readFileSync(fileURLToPath(import.meta.url), "utf8").split("\n").slice(0, 16).join("\n"));
  process.exit(0);
}
const scale = opt("scale", "0.1");
const runs = Number(opt("runs", 3));
const frames = Number(opt("frames", 10));
const warmup = Number(opt("warmup", 1));
const dataRoot = resolve(opt("data", "/tmp/teardrop-web-peers"));
const shots = opt("shots", join(dataRoot, "shots"));
const jsonOut = opt("json", null);
const timeoutS = Number(opt("timeout", 600));
// --view street (default): standing in a street (the generator's city.view.json); --view
// corner: the earlier rounds' view from the bounds (camera.mjs); --view detail: a view down
// into the streets near the centre (bench/web/pages/common.js DETAIL); the same for every engine.
const view = opt("view", "street");
if (!["street", "corner", "detail"].includes(view)) throw new Error(`--view ${view}: expected street, corner or detail`);

const CONFIGS = [
  { id: "teardrop-forward", kind: "forward", page: "teardrop.html", q: { path: "forward" }, teardrop: true },
  { id: "teardrop-deferred", kind: "deferred", page: "teardrop.html", q: { path: "deferred" }, teardrop: true },
  { id: "teardrop-ssao", kind: "ao", page: "teardrop.html", q: { path: "ssao" }, teardrop: true },
  { id: "three-forward", kind: "forward", page: "three.html", q: { mode: "forward" } },
  { id: "three-ssaopass", kind: "ao", page: "three.html", q: { mode: "ssao" } },
  { id: "three-n8ao", kind: "ao", page: "three.html", q: { mode: "n8ao" } },
  { id: "babylon-forward", kind: "forward", page: "babylon.html", q: { mode: "forward" } },
  { id: "babylon-ssao2", kind: "ao", page: "babylon.html", q: { mode: "ssao" } },
  { id: "playcanvas-forward", kind: "forward", page: "playcanvas.html", q: { mode: "forward" } },
  { id: "playcanvas-ssao", kind: "ao", page: "playcanvas.html", q: { mode: "ssao" } },
  { id: "raw-webgl2", kind: "baseline", page: "raw.html", q: {} },
  // --diagnostic: Teardrop's forward shader with the two lights indexed by constants (hot reload)
  { id: "teardrop-forward-2lights", kind: "diagnostic", page: "teardrop.html", q: { path: "forward", shader: "2lights" }, teardrop: true, diagnostic: true },
  // --diagnostic: Teardrop without occlusion culling (frustum culling only)
  { id: "teardrop-forward-noocclusion", kind: "diagnostic", page: "teardrop.html", q: { path: "forward", occlusion: "off" }, teardrop: true, diagnostic: true },
  { id: "teardrop-ssao-noocclusion", kind: "diagnostic", page: "teardrop.html", q: { path: "ssao", occlusion: "off" }, teardrop: true, diagnostic: true },
  { id: "teardrop-ssao-nogeterror", kind: "diagnostic", page: "teardrop.html", q: { path: "ssao", noerr: 1 }, teardrop: true, diagnostic: true },
  // --pieces: the peers with Teardrop's ~600 pieces (Uint16 indices, bounds, frustum culling)
  { id: "three-forward-pieces", kind: "forward-pieces", page: "three.html", q: { mode: "forward", pieces: 1 }, pieces: true },
  { id: "babylon-forward-pieces", kind: "forward-pieces", page: "babylon.html", q: { mode: "forward", pieces: 1 }, pieces: true },
  { id: "playcanvas-forward-pieces", kind: "forward-pieces", page: "playcanvas.html", q: { mode: "forward", pieces: 1 }, pieces: true },
];
let configs = CONFIGS.filter((c) => (!c.pieces || flag("pieces")) && (!c.diagnostic || flag("diagnostic")));
if (opt("engines")) {
  const want = opt("engines").split(",");
  configs = CONFIGS.filter((c) => want.includes(c.id));
  const unknown = want.filter((w) => !CONFIGS.some((c) => c.id === w));
  if (unknown.length) throw new Error(`unknown engine(s) ${unknown} (known: ${CONFIGS.map((c) => c.id)})`);
}

// ---- data and site
function newer(a, b) {
  return existsSync(a) && existsSync(b) && statSync(a).mtimeMs >= statSync(b).mtimeMs;
}
function prepare() {
  const site = join(repo, "build/web/site");
  if (!existsSync(join(site, "teardrop.js")) || !existsSync(join(site, "teardrop-core.wasm")))
    throw new Error(`${site} has no web build: run ./teardrop build-web first`);
  for (const pkg of ["three", "babylonjs", "playcanvas", "n8ao", "postprocessing"])
    if (!existsSync(join(here, "node_modules", pkg)))
      throw new Error(`bench/web/node_modules/${pkg} missing: run (cd bench/web && npm ci) first`);
  const tool = join(repo, "build/native/bin/teardrop");
  const dir = join(dataRoot, "s" + scale);
  const tdmesh = join(dir, "city.tdmesh");
  if (!existsSync(tdmesh)) {
    if (!existsSync(tool)) throw new Error(`${tool} missing: run ./teardrop info (it builds the native target) first`);
    console.log(`generating the city at scale ${scale} into ${dir}`);
    execFileSync(tool, ["gen-city", "--quiet", "--scale", scale, "--out", dir], { stdio: "inherit" });
    execFileSync(tool, ["convert", "--quiet", join(dir, "city.obj"), tdmesh], { stdio: "inherit" });
  }
  const flat = join(dir, "flat");
  if (!newer(join(flat, "meta.json"), tdmesh)) {
    console.log(`flattening ${tdmesh} for the peers`);
    flatten(tdmesh, flat);
  }
  const root = join(dataRoot, "site");
  rmSync(root, { recursive: true, force: true });
  mkdirSync(root, { recursive: true });
  for (const name of readdirSync(site)) symlinkSync(join(site, name), join(root, name));
  symlinkSync(join(here, "pages"), join(root, "bench"));
  symlinkSync(join(here, "node_modules"), join(root, "node_modules"));
  symlinkSync(dataRoot, join(root, "data"));
  return { root, meta: JSON.parse(readFileSync(join(flat, "meta.json"), "utf8")), tdmeshBytes: statSync(tdmesh).size };
}

// ---- browser (the flags of tests/browser/browser.mjs)
function chromiumPath() {
  if (process.env.TEARDROP_CHROMIUM) return process.env.TEARDROP_CHROMIUM;
  return execFileSync("sh", ["-c", "command -v chromium || command -v chromium-browser"]).toString().trim();
}
const FLAGS = ["--no-sandbox", "--disable-background-networking", "--disable-component-update",
               "--disable-sync", "--no-first-run", "--disable-quic", "--use-angle=swiftshader",
               "--enable-unsafe-swiftshader"];
const launch = () => chromium.launch({ executablePath: chromiumPath(), headless: true, args: FLAGS });

function urlFor(base, c, extra = {}) {
  const q = new URLSearchParams({ size: "1280x720", frames: String(frames), warmup: String(warmup), ...c.q, ...extra });
  if (c.teardrop) q.set("model", `../data/s${scale}/city.tdmesh`);
  else q.set("data", `../data/s${scale}/flat/`);
  return `${base}bench/${c.page}?${q}`;
}

function savePng(path, { width, height, rgba }) {
  const png = new PNG({ width, height });
  const src = Buffer.from(rgba, "base64");
  for (let y = 0; y < height; ++y)  // readPixels rows are bottom-up
    src.copy(png.data, y * width * 4, (height - 1 - y) * width * 4, (height - y) * width * 4);
  writeFileSync(path, PNG.sync.write(png));
}

// One page load in a fresh browser: the harness's numbers, the engine's own report and,
// when asked, the last frame.
async function measure(base, c, { shot = null, extra = {} } = {}) {
  const browser = await launch();
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
    const log = [];
    page.on("console", (m) => { if (m.type() === "error" || m.type() === "warning") log.push(m.text().slice(0, 300)); });
    page.on("pageerror", (e) => log.push("pageerror: " + e.message.slice(0, 300)));
    const url = urlFor(base, c, shot ? { ...extra, shot: "1" } : extra);
    const wall0 = Date.now();
    await page.goto(url, { waitUntil: "commit", timeout: timeoutS * 1000 });
    // A missing file (a module, the data) fails the load at once instead of at the timeout.
    const missing = new Promise((_, fail) => page.on("response", (res) => {
      if (res.status() >= 400 && !res.url().endsWith("/favicon.ico")) fail(new Error(`HTTP ${res.status()} ${res.url()}`));
    }));
    missing.catch(() => {});
    await Promise.race([missing, page.waitForFunction(() => window.bench && (window.bench.done || window.bench.failed),
                                                      null, { timeout: timeoutS * 1000, polling: 250 })]);
    const r = await page.evaluate(() => {
      const out = window.bench.result();
      try { out.info = window.bench.info?.(); } catch (e) { out.info = { error: String(e) }; }
      return out;
    });
    if (shot && !r.failed) {
      const img = await page.evaluate(() => window.bench.shot());
      if (img) savePng(shot, img);
    }
    r.wallS = (Date.now() - wall0) / 1000;
    r.console = log.slice(0, 20);
    return r;
  } finally {
    await browser.close();
  }
}

const median = (a) => {
  if (!a.length) return null;
  const s = [...a].sort((x, y) => x - y), m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};
const quantile = (a, q) => {  // nearest-rank
  if (!a.length) return null;
  const s = [...a].sort((x, y) => x - y);
  return s[Math.min(s.length - 1, Math.max(0, Math.ceil(q * s.length) - 1))];
};
const fmt = (x, d = 0) => (x === null || x === undefined || Number.isNaN(x) ? "-" : x.toFixed(d));

// ---- main
const { root, meta, tdmeshBytes } = prepare();
const { server, url: base } = await startServer(root);
mkdirSync(shots, { recursive: true });
const browserProbe = await launch();
const chromiumVersion = browserProbe.version();
await browserProbe.close();
const lock = JSON.parse(readFileSync(join(here, "package-lock.json"), "utf8"));
const versions = Object.fromEntries(["three", "n8ao", "postprocessing", "babylonjs", "playcanvas", "playwright-core"]
  .map((p) => [p, lock.packages?.["node_modules/" + p]?.version]));
const cpuModel = (readFileSync("/proc/cpuinfo", "utf8").match(/model name\s*:\s*(.*)/) ?? [, "?"])[1];
console.log(`scale ${scale}, ${view} view: ${meta.triangles} triangles, ${meta.vertexCount} vertices, ${meta.pieces.length} pieces; ` +
            `${runs} runs x ${configs.length} engines, ${frames} frames (+${warmup} warm-up) each; Chromium ${chromiumVersion}`);

const results = [];
const bg = meta.lights.backgroundSrgb.map((c) => Math.round(c * 255));
try {
  for (let run = 1; run <= runs; ++run) {
    for (const c of configs) {
      const shot = run === 1 ? join(shots, `s${scale}-${c.id}.png`) : null;
      let r;
      try {
        r = await measure(base, c, { shot, extra: { view } });
      } catch (e) {
        r = { failed: String(e.message ?? e).split("\n")[0] };
      }
      const steady = r.steadyMs ?? [];
      const row = { run, engine: c.id, kind: c.kind, ttffMs: r.firstFrameMs ?? null, loadedMs: r.loadedMs ?? null,
                    firstFrameOnlyMs: r.firstFrameOnlyMs ?? null, medianMs: median(steady), p90Ms: quantile(steady, 0.9),
                    steadyMs: steady, warmupMs: r.warmupMs, marks: r.marks, beforeReady: r.beforeReady, notes: r.notes, info: r.info,
                    failed: r.failed ?? null, console: r.console, wallS: r.wallS, shot };
      const px = r.firstPixel;
      row.firstFrameBlank = px ? px.slice(0, 3).every((v, i) => Math.abs(v - bg[i]) <= 3) : null;
      results.push(row);
      console.log(`run ${run} ${c.id.padEnd(26)} ` + (row.failed ? `FAILED: ${row.failed.slice(0, 200)}` :
        `ttff ${fmt(row.ttffMs)} ms (loaded ${fmt(row.loadedMs)}, first frame ${fmt(row.firstFrameOnlyMs)})  ` +
        `median ${fmt(row.medianMs, 1)} p90 ${fmt(row.p90Ms, 1)} ms  [${r.wallS?.toFixed(0)} s]` +
        (row.firstFrameBlank ? "  (probe pixel = background in the first frame)" : "")));
    }
  }
  if (flag("ao-images")) {
    // Pictures for the AO comparison (not timed): a view down into the streets (?view=detail),
    // lit with AO and the AO term alone, per engine.
    const ao = [
      { id: "teardrop-forward", page: "teardrop.html", q: { path: "forward" }, teardrop: true },
      { id: "teardrop-ssao", page: "teardrop.html", q: { path: "ssao" }, teardrop: true, vis: { vis: "ao" } },
      { id: "three-ssaopass", page: "three.html", q: { mode: "ssao" }, vis: { vis: "ao" } },
      { id: "three-n8ao", page: "three.html", q: { mode: "n8ao" }, vis: { vis: "ao" } },
      { id: "babylon-ssao2", page: "babylon.html", q: { mode: "ssao" }, vis: { vis: "ao" } },
      { id: "playcanvas-ssao", page: "playcanvas.html", q: { mode: "ssao" }, vis: { vis: "ao" } },
    ];
    for (const c of ao) {
      for (const [suffix, extra] of [["detail", {}], ["detail-ao-only", c.vis]]) {
        if (!extra) continue;
        const shot = join(shots, `s${scale}-${c.id}-${suffix}.png`);
        const r = await measure(base, c, { shot, extra: { frames: "1", warmup: "1", view: "detail", ...extra } })
          .catch((e) => ({ failed: e.message }));
        console.log(`picture ${c.id} ${suffix}: ${r.failed ? "FAILED " + r.failed : shot}`);
      }
    }
  }
} finally {
  server.close();
}

// ---- summary
const byEngine = {};
for (const c of configs) {
  const rows = results.filter((r) => r.engine === c.id && !r.failed);
  byEngine[c.id] = { kind: c.kind, runs: rows.length, ttffMs: median(rows.map((r) => r.ttffMs)),
                     medianMs: median(rows.map((r) => r.medianMs)), p90Ms: median(rows.map((r) => r.p90Ms)),
                     firstFrameOnlyMs: median(rows.map((r) => r.firstFrameOnlyMs)), loadedMs: median(rows.map((r) => r.loadedMs)) };
}
// Per run: Teardrop / the fastest peer of the category, then the median over the runs.
function ratio(td, kinds, metric) {
  const per = [];
  for (let run = 1; run <= runs; ++run) {
    const t = results.find((r) => r.run === run && r.engine === td && !r.failed);
    const peers = results.filter((r) => r.run === run && kinds.includes(r.kind) && !r.engine.startsWith("teardrop") && !r.failed && r[metric] !== null);
    if (!t || !peers.length) continue;
    const best = peers.reduce((a, b) => (b[metric] < a[metric] ? b : a));
    per.push({ run, ratio: t[metric] / best[metric], fastest: best.engine });
  }
  return { median: median(per.map((p) => p.ratio)), perRun: per };
}
const ratios = {
  forward: { target: 0.8, steady: ratio("teardrop-forward", ["forward"], "medianMs"), ttff: ratio("teardrop-forward", ["forward"], "ttffMs") },
  forwardVsPieces: { steady: ratio("teardrop-forward", ["forward-pieces"], "medianMs"), ttff: ratio("teardrop-forward", ["forward-pieces"], "ttffMs") },
  forwardVsRaw: { steady: ratio("teardrop-forward", ["baseline"], "medianMs"), ttff: ratio("teardrop-forward", ["baseline"], "ttffMs") },
  deferredVsForward: { steady: ratio("teardrop-deferred", ["forward"], "medianMs") },
  ssao: { target: 0.8, steady: ratio("teardrop-ssao", ["ao"], "medianMs"), ttff: ratio("teardrop-ssao", ["ao"], "ttffMs") },
  diagnostic2Lights: { steady: ratio("teardrop-forward-2lights", ["forward"], "medianMs") },
  diagnosticSsaoNoGetError: { steady: ratio("teardrop-ssao-nogeterror", ["ao"], "medianMs"), ttff: ratio("teardrop-ssao-nogeterror", ["ao"], "ttffMs") },
};

console.log(`\nscale ${scale} (${meta.triangles} triangles), medians over ${runs} run(s); frame = rAF start to a 1x1 readPixels sync`);
console.log("engine".padEnd(27) + "TTFF ms".padStart(9) + "load ms".padStart(9) + "1st fr ms".padStart(10) + "median ms".padStart(11) + "p90 ms".padStart(9));
for (const [id, s] of Object.entries(byEngine))
  console.log(id.padEnd(27) + fmt(s.ttffMs).padStart(9) + fmt(s.loadedMs).padStart(9) + fmt(s.firstFrameOnlyMs).padStart(10) +
              fmt(s.medianMs, 1).padStart(11) + fmt(s.p90Ms, 1).padStart(9) + (s.runs < runs ? `  (${s.runs}/${runs} runs ok)` : ""));
const show = (name, r, target) => r?.median != null &&
  console.log(`${name.padEnd(44)} ${r.median.toFixed(2)}x` + (target ? `  target <= ${target}: ${r.median <= target ? "MET" : "NOT MET"}` : "") +
              `  (per run: ${r.perRun.map((p) => p.ratio.toFixed(2) + " vs " + p.fastest).join(", ")})`);
console.log("");
show("teardrop-forward / fastest peer forward", ratios.forward.steady, 0.8);
show("  time to first frame", ratios.forward.ttff);
show("teardrop-forward / fastest peer with pieces", ratios.forwardVsPieces.steady);
show("teardrop-forward / raw WebGL2", ratios.forwardVsRaw.steady);
show("teardrop-deferred / fastest peer forward", ratios.deferredVsForward.steady);
show("teardrop-ssao / fastest peer AO", ratios.ssao.steady, 0.8);
show("  time to first frame", ratios.ssao.ttff);
show("diagnostic: forward, 2 constant lights / peer", ratios.diagnostic2Lights.steady);
show("diagnostic: ssao without getError / peer AO", ratios.diagnosticSsaoNoGetError.steady);
show("  time to first frame", ratios.diagnosticSsaoNoGetError.ttff);

if (jsonOut) {
  const out = {
    date: new Date().toISOString(), scale: Number(scale), view, runs, frames, warmup,
    model: { triangles: meta.triangles, vertices: meta.vertexCount, pieces: meta.pieces.length, groups: meta.groups.length,
             tdmeshBytes, camera: meta.camera },
    machine: { cpu: cpuModel, cores: cpus().length, memoryGiB: +(totalmem() / 2 ** 30).toFixed(1) },
    browser: { chromium: chromiumVersion, flags: FLAGS, canvas: "1280x720" }, versions,
    method: "frame = requestAnimationFrame start to the end of a 1x1 readPixels of the default framebuffer after the engine's callbacks; TTFF = that end for the first frame with the model, from navigation start; one fresh Chromium per page load",
    summary: byEngine, ratios, results,
  };
  mkdirSync(dirname(resolve(jsonOut)), { recursive: true });
  writeFileSync(jsonOut, JSON.stringify(out, null, 1));
  console.log(`\nwrote ${jsonOut}; frames of run 1 in ${shots}`);
}
