// ao in the browser: Teardrop's AO through WebGL2 on the native ao section's cameras and size,
// for the native section's points whose settings create() can set (same labels, same params),
// against the same ray-traced reference; then the browser peers' AO (peers.mjs).
import { rmSync, mkdirSync } from "node:fs";
import { join } from "node:path";
import { aoCameras } from "./cameras.mjs";
import { AoReference, meanChange, writeAoPicture } from "./aoReference.mjs";
import { measurePeers } from "./peers.mjs";
import { median, interleave, passMs, newPage, openCity, timingSource, webPoint } from "./measuring.mjs";

// The native points' params that create() sets, and how (teardrop.js create options).
const KNOBS = {
  estimator: (v) => ({ aoEstimator: v }),
  samples: (v) => ({ aoSamples: v }),
  slices: (v) => ({ aoSlices: v }),
  steps: (v) => ({ aoSteps: v }),
  radius: (v) => ({ aoRadius: v }),
  intensity: (v) => ({ aoIntensity: v }),
  blur: (v) => ({ aoBlur: v === 1 }),
  target: (v) => ({ aoTarget: v.toLowerCase() }),
  resolution: (v) => ({ aoResolution: v === 1 ? "full" : "half" }),  // 1 or 0.5 of the output's size
};
const DERIVED = new Set(["depth_reads"]);  // follows from the others
// In SwiftShader a frame of 128 or 256 kernel points at 640x360 takes seconds: the browser
// measures up to this many depth reads a pixel.
export const kMaxDepthReads = 64;

// Which native points the browser can render as they are: [points], [{label, why}].
export function browserPoints(points, defaultLabel) {
  const def = points.find((p) => p.label === defaultLabel);
  if (!def) throw new Error(`the native section's default ${defaultLabel} is not among its points`);
  const settable = [], left = [], seen = new Set();
  for (const p of points) {
    if (seen.has(p.label)) continue;  // a label the native section repeats is one setting here
    seen.add(p.label);
    const unset = Object.entries(p.params).filter(([k, v]) => !KNOBS[k] && !DERIVED.has(k) && def.params[k] !== v);
    if (unset.length) left.push({ label: p.label, why: unset.map(([k, v]) => `${k} ${v}`).join(", ") + ": no create() option" });
    else settable.push(p);
  }
  return { settable, left };
}

export function createOptions(p) {
  const o = { path: "ssao", vis: "ao" };
  for (const [k, v] of Object.entries(p.params)) if (KNOBS[k]) Object.assign(o, KNOBS[k](v));
  return o;
}

// Knobs that change what the passes compute but not which passes run or how many reads they
// make: the browser leaves their sweep to the native section and measures the estimators' own.
const SAME_PASSES = ["radius", "intensity"];

// The points measured: quick, the default, the cheapest point and the costliest blurred point
// of the other estimator; otherwise every settable point up to kMaxDepthReads whose radius and
// intensity are the default's.
export function chosenPoints(settable, defaultLabel, quick) {
  const def = settable.find((p) => p.label === defaultLabel);
  if (!quick)
    return settable.filter((p) => p === def || ((p.params.depth_reads ?? 0) <= kMaxDepthReads &&
                                                SAME_PASSES.every((k) => p.params[k] === def.params[k])));
  const byReads = [...settable].sort((a, b) => a.params.depth_reads - b.params.depth_reads);
  const other = byReads.filter((p) => p.params.estimator !== def.params.estimator && p.params.blur === 1).at(-1);
  const picked = [def, byReads[0], other].filter(Boolean);
  return picked.filter((p, i) => picked.indexOf(p) === i);
}


// One setting through the walk: warm-up frames at the first camera, then one frame a camera.
const spent = { opening: 0, frames: 0 };  // where the walks' time goes (stderr)

async function walk(page, options, cameras, keep) {
  let t = performance.now();
  await openCity(page, options, { floatOutput: true });
  spent.opening += performance.now() - t;
  t = performance.now();
  for (let i = 0; i < 3; ++i)  // kWarmupFrames: shader compiles, uploads
    await page.evaluate((c) => { measure.setCamera(c.eye, c.target); return measure.frame(); }, cameras[0]);
  const times = [], pictures = [];
  for (const c of cameras) {
    const r = await page.evaluate(async ({ c, keep }) => {
      measure.setCamera(c.eye, c.target);
      const f = await measure.frame({ read: keep ? "ao" : "sync" });
      return { passMs: f.passMs, ao: keep ? measure.takeAo() : null };
    }, { c, keep });
    times.push(r.passMs);
    if (keep) pictures.push(new Float32Array(new Uint8Array(Buffer.from(r.ao, "base64")).buffer));
  }
  // Timer results arrive a frame late: each frame's statistics hold the frame before it, so
  // one more frame brings the last camera's, and the first camera's entry is the warm-up's.
  times.push((await page.evaluate(() => measure.frame())).passMs);
  spent.frames += performance.now() - t;
  const stats = await page.evaluate(() => measure.stats());
  const raw = stats.render_targets.find((t) => t.name === "ao.raw");
  const source = timingSource(page);
  const aoMs = (entries) => passMs(entries, (pass) => pass.startsWith("ssao"), source);
  return { times: times.slice(1).map(aoMs), pictures, target: raw?.format ?? "?", rawWidth: raw?.width ?? 0 };
}

export async function measureAo(ctx) {
  const { native, quick, browser, city, tool, work, log } = ctx;
  let t0 = performance.now();
  const stage = (what) => {  // where the time goes, on stderr
    console.error(`web ao: ${what} ${((performance.now() - t0) / 1000).toFixed(1)} s`);
    t0 = performance.now();
  };
  const runs = quick ? 1 : 2;
  const { settable, left } = browserPoints(native.points, native.default);
  const points = chosenPoints(settable, native.default, quick);
  const def = points.find((p) => p.label === native.default);
  const streetFrames = quick ? 2 : 6;  // AoSection.cpp: the walk's frames
  const page = await newPage(browser, log);
  const bounds = (await openCity(page, { path: "ssao", vis: "ao", width: native.width, height: native.height })).bounds;
  const cameras = aoCameras(bounds, city.street, streetFrames);
  const reference = new AoReference({ tool, model: city.obj, width: native.width, height: native.height,
                                      radius: def.params.radius, cacheDir: join(ctx.data, "web", "ao-reference") });
  for (const c of cameras) reference.file(c);  // traced once per camera, kept
  stage(`reference for ${cameras.length} cameras`);

  // Every setting, and the default on the R8 targets the engine ships (a note, as natively).
  const shipped = { label: def.label + " R8", params: { ...def.params, target: "R8" } };
  const cases = [...points, shipped];
  const measured = cases.map(() => []);
  await interleave(runs, cases.length, async (i, r) => {
    if (cases[i] === shipped && r > 0) return;  // a note: its first run is enough
    const options = { ...createOptions(cases[i]), width: native.width, height: native.height };
    measured[i].push(await walk(page, options, cameras, r === 0));
  });
  const output = page.output;
  await page.close();
  stage(`${cases.length} settings x ${runs} run(s) (opening viewers ${(spent.opening / 1000).toFixed(0)} s, ` +
        `frames ${(spent.frames / 1000).toFixed(0)} s)`);
  // The settings are what the engine made (a web build without an option would ignore it).
  for (const [i, c] of cases.entries()) {
    const want = c.params.target, got = measured[i][0].target;
    if (want !== got) throw new Error(`${c.label}: asked for ${want} AO targets, the browser made ${got} (a web build without aoTarget? ./teardrop build-web)`);
    const width = Math.round(native.width * (c.params.resolution ?? 1));
    if (Math.abs(measured[i][0].rawWidth - width) > 1)
      throw new Error(`${c.label}: asked for AO ${width} pixels wide, the browser made ${measured[i][0].rawWidth}`);
  }

  // Errors against the reference, per camera, by the tool (the native section's code).
  mkdirSync(work, { recursive: true });
  const errors = cases.map(() => []);
  for (const [k, c] of cameras.entries()) {
    const files = {};
    for (const [i] of cases.entries()) {
      files[`p${i}`] = join(work, `ao-${i}-${k}.f32`);
      writeAoPicture(files[`p${i}`], measured[i][0].pictures[k]);
    }
    const e = reference.compare(c, files);
    for (const [i] of cases.entries()) errors[i].push(e[`p${i}`]);
  }
  const refs = cameras.map((c) => reference.values(c));
  // Per estimator, its costliest blurred full-resolution R16F setting: its noise-free limit.
  const most = (estimator) => points.reduce((best, p, i) =>
    p.params.estimator === estimator && p.params.blur === 1 && p.params.target === "R16F" && (p.params.resolution ?? 1) === 1 &&
    (best < 0 || p.params.depth_reads > points[best].params.depth_reads) ? i : best, -1);
  const result = cases.map((c, i) => {
    const pics = measured[i][0].pictures, n = cameras.length, m = most(c.params.estimator);
    let mean = 0, p95 = 0, fitted = 0, ssim = 0, fitB = 0, noise = 0, temporal = 0;
    for (let k = 0; k < n; ++k) {
      const e = errors[i][k];
      mean += e.mean_abs / n, p95 += e.p95_abs / n, fitted += e.fitted_mean_abs / n, fitB += e.fit_b / n;
      ssim += (1 - e.ssim) / n;
      if (m >= 0) noise += meanChange(pics[k], measured[m][0].pictures[k], refs[k].hit, refs[k].hit) / n;
    }
    for (let k = 1; k < streetFrames; ++k) {
      const mine = meanChange(pics[k], pics[k - 1], refs[k].hit, refs[k - 1].hit);
      const ref = meanChange(refs[k].ao, refs[k - 1].ao, refs[k].hit, refs[k - 1].hit);
      temporal += Math.abs(mine - ref) / (streetFrames - 1);
    }
    const error = { mean, p95, fitted, ssim, temporal, noise, fit_strength: fitB };
    return webPoint(c, error, median(measured[i].flatMap((m) => m.times)));
  });
  stage("errors");
  const shippedPoint = result.pop();
  const defPoint = result.find((p) => p.label === def.label);

  const peers = ctx.peers
    ? await measurePeers({ ...ctx, cameras, reference, streetFrames, refs })
    : { peers: [], notes: [], skipped: ctx.peersSkipped };
  stage(`${peers.peers.length} peers`);
  rmSync(work, { recursive: true, force: true });

  const notes = [];
  notes.push(`AO read back as ${output.output === "RGBA32F" ? "floats: the engine's output framebuffer replaced by an RGBA32F one " +
             "(EXT_color_buffer_float), so R16F AO targets are read at their precision" : "8-bit values (" + output.outputReason + ")"}; ` +
             `GPU pass times from ${output.timerQuery ? "EXT_disjoint_timer_query_webgl2" : "the CPU (no timer queries)"}.`);
  notes.push(`With the R8 targets the engine ships, the default's mean error in the browser is ${shippedPoint.error.mean.toFixed(4)} ` +
             `and its fitted error ${shippedPoint.error.fitted.toFixed(4)} (${defPoint.error.mean.toFixed(4)} and ` +
             `${defPoint.error.fitted.toFixed(4)} on R16F); its AO passes took ${shippedPoint.ms.toFixed(1)} ms in one run ` +
             `(${defPoint.ms.toFixed(1)} ms on R16F).`);
  const notMeasured = settable.filter((p) => !points.includes(p));
  const costly = notMeasured.filter((p) => p.params.depth_reads > kMaxDepthReads).map((p) => p.label);
  const same = notMeasured.filter((p) => !costly.includes(p.label)).map((p) => p.label);
  if (quick && notMeasured.length)
    notes.push(`Not measured in the browser: ${notMeasured.map((p) => p.label).join(", ")} (the quick run measures three settings).`);
  if (!quick && costly.length)
    notes.push(`Not measured in the browser: ${costly.join(", ")} (more than ${kMaxDepthReads} depth reads a pixel: seconds a frame in SwiftShader).`);
  if (!quick && same.length)
    notes.push(`Not measured in the browser: ${same.join(", ")} (another radius or intensity runs the default's passes ` +
               `with the default's reads; the browser measures the estimators' own knobs, the native section sweeps these).`);
  if (left.length) notes.push(`No create() option for: ${left.map((l) => `${l.label} (${l.why.replace(": no create() option", "")})`).join(", ")}.`);
  notes.push(`The reference: ${cameras.length} cameras, ${reference.traced.size} traced by this run ` +
             `(${(reference.traceMs / 1000).toFixed(1)} s), ${reference.reused.size} kept from an earlier one (same model, size, ` +
             `camera, radius and tool).`);
  notes.push(...peers.notes);
  return {
    workload: `the generated city at scale 0.1 (seed 1), ${native.width}x${native.height}, WebGL2 in headless Chromium ` +
              `${browser.version} (SwiftShader): the native section's cameras (${streetFrames} frames walking down the street, ` +
              `the view from above the roofs and the far view), one frame a camera after 3 warm-up frames; the same Embree reference`,
    cost: `GPU time of the AO passes (ssao, blur x, blur y, the upsample at half resolution; ${output.timerQuery ? "EXT_disjoint_timer_query_webgl2" : "CPU submission, no timer queries"}), ` +
          `median over frames and ${runs} interleaved run${runs > 1 ? "s" : ""}, ms`,
    runs, frames: cameras.length, points: result, notes, peers: peers.peers, peers_skipped: peers.skipped ?? "",
    ao_readback: output.output,
  };
}
