// Markdown tables from run.mjs's JSON (what docs/web-peers.md shows):
//   node bench/web/report.mjs results.json [more.json ...]
import { readFileSync } from "node:fs";

const fmt = (x, d = 0) => (x === null || x === undefined ? "–" : x.toLocaleString("en-US", { minimumFractionDigits: d, maximumFractionDigits: d }));
const LABEL = {
  "teardrop-forward": "**Teardrop forward**", "teardrop-deferred": "**Teardrop deferred**",
  "teardrop-ssao": "**Teardrop deferred + SSAO**", "three-forward": "three.js forward (Phong)",
  "three-ssaopass": "three.js + SSAOPass", "three-n8ao": "three.js + N8AOPass",
  "babylon-forward": "Babylon.js forward (Standard)", "babylon-ssao2": "Babylon.js + SSAO2RenderingPipeline",
  "playcanvas-forward": "PlayCanvas forward (Standard)", "playcanvas-ssao": "PlayCanvas + CameraFrame SSAO",
  "raw-webgl2": "raw WebGL2, one draw", "three-forward-pieces": "three.js forward, 576/72 pieces",
  "babylon-forward-pieces": "Babylon.js forward, pieces", "playcanvas-forward-pieces": "PlayCanvas forward, pieces",
  "teardrop-forward-2lights": "diagnostic: Teardrop forward, 2 constant-indexed lights",
  "teardrop-ssao-nogeterror": "diagnostic: Teardrop SSAO, getError() answered locally",
};

for (const file of process.argv.slice(2)) {
  const j = JSON.parse(readFileSync(file, "utf8"));
  const ok = (id) => j.results.filter((r) => r.engine === id && !r.failed);
  const tri = (id) => {
    const info = ok(id)[0]?.info ?? {};
    if (id.startsWith("teardrop")) return info.triangles;
    if (id.startsWith("three")) return info.triangles;
    if (id.startsWith("raw")) return j.model.triangles;
    return null;
  };
  console.log(`\n### Scale ${j.scale}, ${j.view ?? "street"} view: ${fmt(j.model.triangles)} triangles, ${fmt(j.model.vertices)} vertices, ` +
              `${j.model.pieces} pieces — ${j.runs} runs × (${j.warmup} warm-up + ${j.frames} frames)\n`);
  console.log("| engine | time to first frame (ms) | of which load (ms) | first frame (ms) | steady median (ms) | steady p90 (ms) | triangles drawn |");
  console.log("|---|---:|---:|---:|---:|---:|---:|");
  for (const [id, s] of Object.entries(j.summary)) {
    console.log(`| ${LABEL[id] ?? id} | ${fmt(s.ttffMs)} | ${fmt(s.loadedMs)} | ${fmt(s.firstFrameOnlyMs)} | ${fmt(s.medianMs)} | ${fmt(s.p90Ms)} | ${fmt(tri(id))} |` +
                (s.runs < j.runs ? ` (${s.runs}/${j.runs} runs)` : ""));
  }
  const r = j.ratios;
  const line = (name, x, target) => {
    if (!x || x.median == null) return;
    const per = x.perRun.map((p) => `${p.ratio.toFixed(2)} (${p.fastest})`).join(", ");
    console.log(`| ${name} | ${x.median.toFixed(2)} | ${target ? `≤ ${target}: **${x.median <= target ? "met" : "not met"}**` : ""} | ${per} |`);
  };
  console.log("\n| ratio (median of per-run ratios) | value | target | per run (fastest peer) |\n|---|---:|---|---|");
  line("Teardrop forward ÷ fastest peer forward, steady", r.forward.steady, r.forward.target);
  line("Teardrop forward ÷ fastest peer forward, first frame", r.forward.ttff);
  line("Teardrop forward ÷ fastest peer forward with pieces, steady", r.forwardVsPieces?.steady);
  line("Teardrop forward ÷ raw WebGL2, steady", r.forwardVsRaw.steady);
  line("Teardrop deferred ÷ fastest peer forward, steady", r.deferredVsForward.steady);
  line("Teardrop deferred+SSAO ÷ fastest peer AO, steady", r.ssao.steady, r.ssao.target);
  line("Teardrop deferred+SSAO ÷ fastest peer AO, first frame", r.ssao.ttff);
  line("diagnostic: forward with 2 constant lights ÷ fastest peer forward", r.diagnostic2Lights?.steady);
  line("diagnostic: SSAO without getError ÷ fastest peer AO, steady", r.diagnosticSsaoNoGetError?.steady);
  line("diagnostic: SSAO without getError ÷ fastest peer AO, first frame", r.diagnosticSsaoNoGetError?.ttff);
  // Teardrop's own pass timings (timer queries) and where the load time goes.
  console.log("\n| Teardrop page | GPU pass times, last frame (ms, timer queries) | frames drawn while loading (main-thread ms in them) | model download done at (ms) |\n|---|---|---|---:|");
  for (const id of Object.keys(j.summary).filter((x) => x.startsWith("teardrop"))) {
    const rows = ok(id);
    if (!rows.length) continue;
    const med = (f) => { const a = rows.map(f).filter((x) => x != null).sort((p, q) => p - q); return a.length ? a[a.length >> 1] : null; };
    const passes = (rows[0].info?.pass_ms ?? []).map((p) => `${p.pass} ${fmt(p.ms)}`).join(", ");
    console.log(`| ${id} | ${passes} | ${fmt(med((x) => x.beforeReady?.frames))} (${fmt(med((x) => x.beforeReady?.ms))}) | ${fmt(med((x) => x.marks?.download_done))} |`);
  }
}
