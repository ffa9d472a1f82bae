// srgb in the browser: the fast curve against pow() where pow is expensive (SwiftShader). The
// curve's own error is the shader's arithmetic, the same in every API: computed here from the
// constants in shaders_es/common.glsl (read from the file, so it is the shader that is judged).
// On the GPU: the materials scene, forward, both curves, the share of 8-bit channels they
// make differ; cost: the frame's GPU time (every pass, timer queries).
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { repo } from "./browser.mjs";
import { interleave, median, newPage, openScene, passMs, timingSource, webPoint } from "./measuring.mjs";

// td_outputColor's fast branch: hi = a*s1 + b*s2 - c*s3 - d*c (common.glsl).
export function fastCurveConstants(source) {
  const m = source.match(/hi = ([\d.]+) \* s1 \+ ([\d.]+) \* s2 - ([\d.]+) \* s3 - ([\d.]+) \* c;/);
  if (!m) throw new Error("shaders_es/common.glsl: the fast sRGB curve (hi = a * s1 + b * s2 - c * s3 - d * c) is not there");
  return m.slice(1).map(Number);
}

// The sweep of SrgbSection.cpp: `samples + 1` evenly spaced inputs in [0, 1], in double precision.
export function curveErrors([a, b, c, d], samples = 2000000) {
  const exact = (x) => (x <= 0.0031308 ? 12.92 * x : 1.055 * Math.pow(x, 1 / 2.4) - 0.055);
  const fast = (x) => {
    if (x <= 0.0031308) return 12.92 * x;
    const s1 = Math.sqrt(x), s2 = Math.sqrt(s1), s3 = Math.sqrt(s2);
    return a * s1 + b * s2 - c * s3 - d * x;
  };
  const to8 = (v) => Math.round(Math.min(Math.max(v, 0), 1) * 255);
  let worst = 0, differing = 0, worst8 = 0;
  for (let i = 0; i <= samples; ++i) {
    const x = i / samples, e = exact(x), f = fast(x);
    worst = Math.max(worst, Math.abs(f - e) * 255);
    const d8 = Math.abs(to8(e) - to8(f));
    if (d8) ++differing;
    worst8 = Math.max(worst8, d8);
  }
  return { max: worst, differing_8bit: differing / (samples + 1), max_8bit: worst8 };
}

export async function measureSrgb({ native, quick, browser, log }) {
  const runs = quick ? 1 : 3, frames = native.frames;
  const curve = curveErrors(fastCurveConstants(readFileSync(join(repo, "shaders_es/common.glsl"), "utf8")));
  const cases = ["fast", "exact"];
  for (const c of cases)
    if (!native.points.some((p) => p.label === c)) throw new Error(`the native srgb section has no point ${c}`);
  const page = await newPage(browser, log);
  const times = { fast: [], exact: [] }, walls = { fast: [], exact: [] };
  await interleave(runs, cases.length, async (i, r) => {
    const name = cases[i];
    await openScene(page, { scene: "materials", path: "forward", srgb: name, width: native.width, height: native.height });
    for (let k = 0; k < 3; ++k) await page.evaluate(() => measure.frame());  // warm-up
    for (let k = 0; k <= frames; ++k) {  // one more: timer results arrive a frame late
      const last = k === frames;
      const f = await page.evaluate((keep) => measure.frame({ read: "rgba8", keep }), last && r === 0 ? name : null);
      if (k > 0) times[name].push(passMs(f.passMs, undefined, timingSource(page)));
      if (!last) walls[name].push(f.wallMs);
    }
  });
  const diff = await page.evaluate(() => measure.channelDifference("fast", "exact"));
  const timer = page.output.timerQuery;
  await page.close();
  const byLabel = Object.fromEntries(native.points.map((p) => [p.label, p]));
  const points = [
    webPoint(byLabel.fast, { ...curve, gpu_differing: diff.channels ? diff.differing / diff.channels : 0, gpu_max_8bit: diff.max },
             median(times.fast)),
    webPoint(byLabel.exact, { max: 0, differing_8bit: 0, max_8bit: 0, gpu_differing: 0, gpu_max_8bit: 0 }, median(times.exact)),
  ];
  const wall = (n) => median(walls[n]);
  const saved = 1 - wall("fast") / wall("exact");
  return {
    workload: `error: ${(2000001).toLocaleString("en-US")} evenly spaced linear values in [0, 1] (double precision, the ` +
              `constants read from shaders_es/common.glsl); GPU check and cost: the materials scene, forward, ` +
              `${native.width}x${native.height}, WebGL2 in headless Chromium ${browser.version} (SwiftShader)`,
    cost: `GPU time of the frame's passes (${timer ? "EXT_disjoint_timer_query_webgl2" : "CPU submission, no timer queries"}), ` +
          `median over ${frames} frames and ${runs} interleaved run${runs > 1 ? "s" : ""}, ms`,
    runs, frames, points,
    notes: [`In the browser the frame's wall time (the engine's callbacks and a full readPixels, median) was ` +
            `${wall("fast").toFixed(1)} ms with the fast curve and ${wall("exact").toFixed(1)} ms with pow(): the fast ` +
            `curve ${saved >= 0 ? "saved" : "cost"} ${Math.abs(100 * saved).toFixed(0)} % of it.`],
  };
}
