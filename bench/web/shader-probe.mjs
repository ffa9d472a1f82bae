// What a piece of a shader costs in the browser: loads the Teardrop bench page once, then for
// each variant swaps shader sources through the engine's hot reload (and optionally runs a
// line of page JavaScript, e.g. to force a GL state), waits 2 frames and takes the median of
// the next 4 frame times from the page's harness. One page load for every variant, so the
// drift between page loads does not enter; alternate variants (a, b, a, b) to see the noise.
//
//   node bench/web/shader-probe.mjs VARIANTS.json [--query "path=forward"] [--model city]
//
// VARIANTS.json: [{ "name": "...", "edits": { "file.glsl": [["find", "replace"], ...] },
// "js": "optional page code" }, ...]; edits apply to the original sources, and files a variant
// does not edit go back to their original. bench/web/probes/ has the ones docs/web-peers.md
// quotes. Needs what run.mjs needs, and its data and site folder (run it once first).
import { readFileSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { execFileSync } from "node:child_process";
import { chromium } from "playwright-core";
import { startServer } from "../../tools/serve.mjs";

const argv = process.argv.slice(2);
const opt = (name, def) => { const i = argv.indexOf("--" + name); return i >= 0 ? argv[i + 1] : def; };
const variants = JSON.parse(readFileSync(argv[0], "utf8"));
const query = opt("query", "path=forward");
const model = opt("model", "city");
const scale = opt("scale", "0.1");
const dataRoot = resolve(opt("data", "/tmp/teardrop-web-peers"));
const chromiumPath = process.env.TEARDROP_CHROMIUM ??
  execFileSync("sh", ["-c", "command -v chromium || command -v chromium-browser"]).toString().trim();

const { server, url } = await startServer(join(dataRoot, "site"));
const browser = await chromium.launch({
  executablePath: chromiumPath, headless: true,
  args: ["--no-sandbox", "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--no-first-run", "--disable-quic", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"] });
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  page.on("console", (m) => { if (m.type() === "error" && !m.text().includes("404")) console.log("page:", m.text().slice(0, 300)); });
  await page.goto(`${url}bench/teardrop.html?size=1280x720&frames=100000&warmup=0&model=../data/s${scale}/${model}.tdmesh&${query}`);
  await page.waitForFunction(() => window.bench && (bench.failed || bench.frames.length >= 2), null, { timeout: 300000, polling: 250 });
  for (const v of variants) {
    const r = await page.evaluate(async (v) => {
      const core = viewer._core;
      window.__orig = window.__orig || {};
      const files = {};
      for (const [f, edits] of Object.entries(v.edits)) {
        window.__orig[f] ??= core.FS.readFile("/shaders_es/" + f, { encoding: "utf8" });
        let src = window.__orig[f];
        for (const [a, b] of edits) {
          if (!src.includes(a)) return { name: v.name, error: `${f}: not found: ${a}` };
          src = src.split(a).join(b);
        }
        files[f] = src;
      }
      for (const f of Object.keys(window.__orig)) files[f] ??= window.__orig[f];
      const reload = viewer.reloadShaders(files);
      if (v.js) (0, eval)(v.js);
      const wait = (n) => new Promise((res) => { const k = bench.frames.length + n; const f = () => (bench.frames.length >= k ? res() : setTimeout(f, 20)); f(); });
      await wait(2);
      const k0 = bench.frames.length;
      await wait(4);
      const ms = bench.frames.slice(k0, k0 + 4).map((f) => f.ms).sort((a, b) => a - b);
      return { name: v.name, medianMs: Math.round((ms[1] + ms[2]) / 2), framesMs: ms.map(Math.round), reload, error: viewer.error,
               passMs: viewer.stats().pass_ms.map((p) => `${p.pass} ${Math.round(p.ms)}`).join(", ") };
    }, v);
    console.log(JSON.stringify(r));
  }
} finally {
  await browser.close();
  server.close();
}
