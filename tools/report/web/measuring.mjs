// What the browser sections share: medians, interleaved runs, GPU pass times from the
// engine's statistics, and opening a viewer on the measuring page (page/measure.js).

export function median(values) {
  const v = values.filter((x) => x !== null && Number.isFinite(x)).sort((a, b) => a - b);
  if (!v.length) return null;
  const m = v.length >> 1;
  return v.length % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
}

// `rounds` rounds over `cases`, the order rotated by one each round (bench/report/ReportRender.h
// interleave): no case always runs first or after the same neighbour, and drift on a shared
// machine falls on all alike.
export async function interleave(rounds, cases, measure) {
  for (let r = 0; r < rounds; ++r)
    for (let i = 0; i < cases; ++i) await measure((i + r) % cases, r);
}

// The summed time of a frame's passes that `want` names, from the statistics' pass_ms, of one
// source: "gpu" (timer queries) where the context has them, else "cpu" (submission time).
// null when the frame has none of that source (GPU results arrive a frame or more late; until
// then, and after a disjoint frame, the statistics hold CPU times).
export function passMs(entries, want = () => true, source = "gpu") {
  const mine = entries.filter((p) => p.source === source && want(p.pass));
  if (!mine.length) return null;
  return mine.reduce((s, p) => s + p.ms, 0);
}
export const timingSource = (page) => (page.output.timerQuery ? "gpu" : "cpu");

export async function newPage(browser, log) {
  const page = await browser.page("report/measure.html", { log });
  await page.waitForFunction(() => window.measureReady === true, null, { timeout: 60000 });
  return page;
}

const kCity = "../data/city-0.1/city.tdmesh";

// A fresh viewer with `options` (create()'s) on the city; resolves with the load report and
// the city's bounds {min, max} (the named views are framed by them). page.output says how AO
// is read back and whether timer queries are there.
export async function openCity(page, options, { floatOutput = false } = {}) {
  page.output = await page.evaluate(({ options, floatOutput }) => measure.open(options, { floatOutput }), { options, floatOutput });
  const report = await page.evaluate((url) => measure.load(url, ["city_atlas.png"]), kCity);
  return { report, bounds: { min: report.bounds[0], max: report.bounds[1] } };
}

// A fresh viewer on a built-in scene (options.scene).
export async function openScene(page, options) {
  page.output = await page.evaluate((options) => measure.open(options), options);
}

// A browser point beside its native one: the same label and params, the browser's numbers.
export function webPoint(native, error, ms) {
  return { label: native.label, params: { ...native.params }, error, ms };
}
