// occlusion in the browser: the native section's walks (bench/CityWalk.h from the report's
// street and above views) through WebGL2, where occlusion query results come back only after
// the browser has had a frame (never within the task that issued them), so lateness can differ
// from the native contexts'. The error is the same: per frame, the share of pixels that differ
// from the same frame drawn with culling off. create() sets the mode (off, on, auto at the
// engine's threshold); the native section's other auto thresholds have no create() option.
import { cityViews, cityWalk } from "./cameras.mjs";
import { interleave, median, newPage, openCity, passMs, timingSource, webPoint } from "./measuring.mjs";

const kWarmupFrames = 3;

export function browserConfigs(points, defaultLabel) {
  const settable = [], left = [];
  for (const p of points) {
    if (p.params.mode !== "auto" || p.label === defaultLabel) settable.push(p);
    else left.push(p.label);
  }
  return { settable, left };
}

export async function measureOcclusion({ native, quick, browser, city, log }) {
  const runs = quick ? 1 : 2;
  const timedFrames = 2 * native.frames, walkFrames = timedFrames + kWarmupFrames;  // as natively
  const { settable, left } = browserConfigs(native.points, native.default);
  // The culling-off walk of each view first in the first round: the others are compared with it.
  const configs = [...settable].sort((a, b) => (a.params.mode === "off" ? 0 : 1) - (b.params.mode === "off" ? 0 : 1));
  const page = await newPage(browser, log);
  const bounds = (await openCity(page, { path: "forward", width: native.width, height: native.height })).bounds;
  const views = Object.fromEntries(cityViews(bounds, city.street).map((v) => [v.name, v]));
  const results = configs.map(() => ({ late: [], drawn: [], hidden: [], active: 0, ms: [], wall: [] }));
  await interleave(runs, configs.length, async (i, r) => {
    const p = configs[i], view = p.params.view, off = p.params.mode === "off";
    const walk = cityWalk(views[view], walkFrames);
    await openCity(page, { path: "forward", occlusion: p.params.mode, width: native.width, height: native.height });
    const frameMs = [], wallMs = [];
    for (const [k, c] of walk.entries()) {
      const f = await page.evaluate(({ c, keep, compare }) => {
        measure.setCamera(c.eye, c.target);
        return measure.frame({ read: keep || compare ? "rgba8" : "sync", keep, compare });
      }, { c, keep: r === 0 && off ? view : null, compare: r === 0 && !off ? { name: view, index: k } : null });
      // The frame's GPU time arrives with the next frame's statistics.
      if (k > kWarmupFrames) frameMs.push(passMs(f.passMs, undefined, timingSource(page)));
      if (k >= kWarmupFrames) wallMs.push(f.wallMs);
      if (r === 0) {
        const res = results[i];
        res.late.push(off ? 0 : f.differing);
        res.drawn.push(f.triangles);
        res.hidden.push(f.occlusion.chunks_hidden);
        res.active += f.occlusion.active ? 1 : 0;
      }
    }
    frameMs.push(passMs((await page.evaluate(() => measure.frame())).passMs, undefined, timingSource(page)));
    results[i].ms.push(median(frameMs));
    results[i].wall.push(median(wallMs));
  });
  const timer = page.output.timerQuery;
  await page.evaluate(() => measure.forget());
  await page.close();
  const points = [], notes = [];
  for (const [i, p] of configs.entries()) {
    const r = results[i], n = r.late.length;
    const mean = r.late.reduce((s, x) => s + x, 0) / n;
    const framesLate = r.late.filter((x) => x > 0).length;
    points.push(webPoint(p, { late_mean: mean, late_worst: Math.max(...r.late), late_frames: framesLate / n }, median(r.ms)));
    notes.push(`${p.label}: ${Math.round(r.drawn.reduce((s, x) => s + x, 0) / n)} triangles drawn a frame on average, ` +
               `${(r.hidden.reduce((s, x) => s + x, 0) / n).toFixed(1)} chunks hidden, culling ran in ${r.active} of ${n} ` +
               `frames, ${framesLate} frames with late pixels; frame wall time ${median(r.wall).toFixed(1)} ms.`);
  }
  // Configurations that drew the same triangles in every frame (auto above the threshold is
  // on): only timing noise tells their ms apart, as the native section says too.
  const grouped = new Set();
  for (const [i, p] of configs.entries()) {
    if (grouped.has(i)) continue;
    const same = configs.map((q, j) => j).filter((j) => j !== i && !grouped.has(j) &&
      configs[j].params.view === p.params.view && results[j].drawn.join() === results[i].drawn.join());
    for (const j of same) grouped.add(j);
    if (same.length) notes.push(`${[p, ...same.map((j) => configs[j])].map((q) => q.label).join(", ")} drew the same number ` +
                                `of triangles in every frame of the walk: their costs differ only by timing noise.`);
  }
  // Keep the native order of the points (the page's tables follow it).
  points.sort((a, b) => native.points.findIndex((p) => p.label === a.label) - native.points.findIndex((p) => p.label === b.label));
  if (left.length) notes.push(`Not measured in the browser (no create() option for the auto threshold): ${left.join(", ")}.`);
  return {
    workload: `the generated city (gen-city --scale 0.1, seed 1), forward, ${native.width}x${native.height}, WebGL2 in ` +
              `headless Chromium ${browser.version} (SwiftShader); the native section's walks of ${walkFrames} frames from the ` +
              `street and above views, one frame per animation frame (query results come back between them)`,
    cost: `GPU time of the frame's passes (${timer ? "EXT_disjoint_timer_query_webgl2" : "CPU submission, no timer queries"}) ` +
          `along the walk (the first ${kWarmupFrames} frames untimed), median over ${runs} interleaved run${runs > 1 ? "s" : ""}, ms`,
    runs, frames: native.frames, points, notes,
  };
}
