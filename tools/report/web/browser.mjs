// What the browser half needs and where it runs: Debian's Chromium through playwright-core
// (from bench/web's npm packages, which hold the peers too), the web build, a folder served on
// 127.0.0.1 that joins them, and the city prepared for the browser and for the peers.
import { execFileSync } from "node:child_process";
import { copyFileSync, existsSync, mkdirSync, readdirSync, readFileSync, rmSync, statSync, symlinkSync } from "node:fs";
import { createRequire } from "node:module";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

export const repo = resolve(dirname(fileURLToPath(import.meta.url)), "../../..");
const benchWeb = join(repo, "bench/web");
const requireFromBench = createRequire(join(benchWeb, "package.json"));

// The flags of tests/browser/browser.mjs: no sandbox (root in CI), no background traffic,
// SwiftShader for WebGL2 without a GPU.
export const CHROMIUM_FLAGS = ["--no-sandbox", "--disable-background-networking", "--disable-component-update",
                               "--disable-sync", "--no-first-run", "--disable-quic", "--use-angle=swiftshader",
                               "--enable-unsafe-swiftshader"];

function chromiumPath() {
  if (process.env.TEARDROP_CHROMIUM) return process.env.TEARDROP_CHROMIUM;
  try {
    return execFileSync("sh", ["-c", "command -v chromium || command -v chromium-browser"]).toString().trim();
  } catch {
    return "";
  }
}

// The newest file under `dir` (recursively) that `want` accepts, as [mtimeMs, path].
function newest(dir, want = () => true) {
  let best = [0, ""];
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    const p = join(dir, e.name);
    const cand = e.isDirectory() ? newest(p, want) : want(p) ? [statSync(p).mtimeMs, p] : [0, ""];
    if (cand[0] > best[0]) best = cand;
  }
  return best;
}

// Why the browser half cannot run here ("" when it can): Chromium, the npm packages, the web
// build (and whether it is older than what it is built from), the native tools it calls.
export function missing(site, tools) {
  if (!chromiumPath()) return "Chromium is missing (apt-get install chromium; ./teardrop setup)";
  try {
    requireFromBench.resolve("playwright-core");
  } catch {
    return "bench/web/node_modules has no playwright-core: run (cd bench/web && npm ci)";
  }
  for (const f of ["teardrop.js", "teardrop-core.js", "teardrop-core.wasm"])
    if (!existsSync(join(site, f))) return `${site} has no ${f}: run ./teardrop build-web`;
  // The core is linked from the C++ and the shaders; teardrop.js is copied as it is.
  const linked = statSync(join(site, "teardrop-core.wasm")).mtimeMs;
  for (const [dir, want] of [["engine"], ["platform"], ["shaders_es"], ["web", (p) => /\.(cpp|h)$|CMakeLists\.txt$/.test(p)]]) {
    const [at, path] = newest(join(repo, dir), want);
    if (at > linked) return `the web build in ${site} is older than ${path.slice(repo.length + 1)}: run ./teardrop build-web`;
  }
  if (!readFileSync(join(site, "teardrop.js")).equals(readFileSync(join(repo, "web/teardrop.js"))))
    return `${site}/teardrop.js is not web/teardrop.js: run ./teardrop build-web`;
  for (const t of tools) if (!existsSync(t)) return `${t} is missing: build the native target`;
  return "";
}

// The peers' packages (bench/web/package.json), or why they cannot be measured.
export function peersMissing() {
  for (const pkg of ["three", "n8ao", "postprocessing", "babylonjs", "playcanvas"])
    if (!existsSync(join(benchWeb, "node_modules", pkg))) return `bench/web/node_modules/${pkg} is missing: run (cd bench/web && npm ci)`;
  return "";
}

export function versions() {
  const lock = JSON.parse(readFileSync(join(benchWeb, "package-lock.json"), "utf8"));
  return Object.fromEntries(["three", "n8ao", "babylonjs", "playcanvas", "playwright-core"]
    .map((p) => [p, lock.packages?.["node_modules/" + p]?.version]));
}

// The city for the browser: the exact .tdmesh of the native sections' city.obj (teardrop
// convert), its atlas and street camera, and the peers' flat arrays (bench/web/flatten.mjs).
export async function prepareCity(data, nativeCityDir, teardrop, { peers }) {
  const dir = join(data, "web", "city-0.1");
  mkdirSync(dir, { recursive: true });
  const obj = join(nativeCityDir, "city.obj");
  if (!existsSync(obj)) throw new Error(`${obj} is missing (the native section generates it)`);
  const tdmesh = join(dir, "city.tdmesh");
  const stale = (out, src) => !existsSync(out) || statSync(out).mtimeMs < statSync(src).mtimeMs;
  if (stale(tdmesh, obj)) execFileSync(teardrop, ["convert", "--quiet", obj, tdmesh], { stdio: "inherit" });
  for (const f of ["city_atlas.png", "city.view.json"])
    if (stale(join(dir, f), join(nativeCityDir, f))) copyFileSync(join(nativeCityDir, f), join(dir, f));
  if (peers && stale(join(dir, "flat", "meta.json"), tdmesh)) {
    const { flatten } = await import(join(benchWeb, "flatten.mjs"));
    flatten(tdmesh, join(dir, "flat"));
  }
  return { dir, obj, tdmesh, street: JSON.parse(readFileSync(join(dir, "city.view.json"), "utf8")) };
}

// A folder of links served as the site root: the web build at the top, the measuring page
// under report/, the peers' pages under bench/ with node_modules beside them, the data.
export function prepareSite(data, site) {
  const root = join(data, "web", "site");
  rmSync(root, { recursive: true, force: true });
  mkdirSync(root, { recursive: true });
  for (const name of readdirSync(site)) symlinkSync(resolve(site, name), join(root, name));
  symlinkSync(join(repo, "tools/report/web/page"), join(root, "report"));
  symlinkSync(join(benchWeb, "pages"), join(root, "bench"));
  if (existsSync(join(benchWeb, "node_modules"))) symlinkSync(join(benchWeb, "node_modules"), join(root, "node_modules"));
  symlinkSync(join(data, "web"), join(root, "data"));
  return root;
}

export async function startBrowser(root) {
  const { chromium } = requireFromBench("playwright-core");
  const { startServer } = await import(join(repo, "tools/serve.mjs"));
  const { server, url } = await startServer(root);
  let browser;
  try {
    browser = await chromium.launch({ executablePath: chromiumPath(), headless: true, args: CHROMIUM_FLAGS });
  } catch (e) {
    server.close();
    throw e;
  }
  return {
    url, version: browser.version(),
    async page(path, { log = [] } = {}) {
      const page = await browser.newPage();
      await page.route("**/favicon.ico", (r) => r.fulfill({ status: 204, body: "" }));  // not a failure
      page.on("console", (m) => { if (m.type() === "error") log.push(m.text().slice(0, 300)); });
      page.on("pageerror", (e) => log.push("pageerror: " + e.message.slice(0, 300)));
      page.on("response", (r) => { if (r.status() >= 400 && !r.url().endsWith("/favicon.ico")) log.push(`HTTP ${r.status()} ${r.url()}`); });
      await page.goto(url + path, { waitUntil: "load" });
      return page;
    },
    async close() {
      await browser.close();
      server.close();
    },
  };
}
