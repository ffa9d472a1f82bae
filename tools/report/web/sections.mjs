// The report's browser half: a section measured through Teardrop's web build (WebGL2) in
// headless Chromium, on the native section's workload, cameras and size, written as the
// native bench writes a section (tools/report/README.md) with "api": "webgl2".
//
//   node tools/report/web/sections.mjs ao|srgb|occlusion --native NATIVE.json --out OUT.json
//        --data DIR --site WEB_SITE --bin NATIVE_BIN [--quick]
//
// NATIVE.json is the native section's own JSON from the same run: its points are the settings
// the browser measures (those create() can set, with the same labels), its size and rule are
// the browser's too. --data is the report's data folder (the city the native sections made;
// the browser's copies and the reference cache go under DATA/web). --site is the web build
// (build/web/site), --bin the native tools (teardrop, teardrop-ao-reference). What is missing
// here (Chromium, bench/web's npm packages, a current web build) writes the section with
// "skipped" saying so, and exits 0.
import { mkdirSync, readFileSync, renameSync, writeFileSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { measureAo } from "./ao.mjs";
import { missing, peersMissing, prepareCity, prepareSite, startBrowser, versions } from "./browser.mjs";
import { measureOcclusion } from "./occlusion.mjs";
import { measureSrgb } from "./srgb.mjs";

const SECTIONS = { ao: measureAo, srgb: measureSrgb, occlusion: measureOcclusion };

function parse(argv) {
  const out = { section: argv[0], quick: false };
  for (let i = 1; i < argv.length; ++i) {
    if (argv[i] === "--quick") out.quick = true;
    else if (argv[i].startsWith("--") && i + 1 < argv.length) out[argv[i].slice(2)] = argv[++i];
    else throw new Error(`unknown argument ${argv[i]}`);
  }
  for (const k of ["native", "out", "data", "site", "bin"]) {
    if (!out[k]) throw new Error(`--${k} is required`);
    out[k] = resolve(out[k]);  // the site's links must not depend on the working directory
  }
  if (!SECTIONS[out.section]) throw new Error(`no browser measurement for section '${out.section}' (${Object.keys(SECTIONS)})`);
  return out;
}

// The section as the native bench writes it, from the native one: the same question, metric,
// rule and default; the browser's workload, cost, points and notes.
function sectionJson(native, quick, measured, skipped) {
  const s = {
    section: native.section, title: native.title, question: native.question, api: "webgl2", quick,
    width: native.width, height: native.height, runs: measured?.runs ?? 0, frames: measured?.frames ?? 0,
    workload: measured?.workload ?? "", cost: measured?.cost ?? "", metric: native.metric, metric_text: native.metric_text,
    rule: native.rule, default: native.default, default_reason: native.default_reason, skipped,
    points: measured?.points ?? [], curves: [], checks: native.checks, notes: measured?.notes ?? [],
  };
  if (measured?.peers) Object.assign(s, { peers: measured.peers, peers_skipped: measured.peers_skipped });
  if (measured?.ao_readback) s.ao_readback = measured.ao_readback;
  if (measured) s.browser = measured.browser;
  return s;
}

function write(path, json) {
  mkdirSync(dirname(resolve(path)), { recursive: true });
  writeFileSync(path + ".tmp", JSON.stringify(json, null, 1) + "\n");
  renameSync(path + ".tmp", path);
}

async function main() {
  const a = parse(process.argv.slice(2));
  const native = JSON.parse(readFileSync(a.native, "utf8"));
  if (native.skipped) return write(a.out, sectionJson(native, a.quick, null, `the native section is skipped (${native.skipped})`));
  const teardrop = join(a.bin, "teardrop"), tool = join(a.bin, "teardrop-ao-reference");
  const why = missing(a.site, a.section === "ao" ? [teardrop, tool] : [teardrop]);
  if (why) return write(a.out, sectionJson(native, a.quick, null, why));
  const peersSkipped = a.section === "ao" ? peersMissing() : "";
  const city = await prepareCity(a.data, join(a.data, "city-0.1"), teardrop, { peers: a.section === "ao" && !peersSkipped });
  const browser = await startBrowser(prepareSite(a.data, a.site));
  const log = [];
  try {
    const measured = await SECTIONS[a.section]({
      native, quick: a.quick, browser, city, tool, data: a.data, log, peers: !peersSkipped, peersSkipped,
      work: join(a.data, "web", `work-${a.section}-${process.pid}`),
    });
    measured.browser = { chromium: browser.version, packages: versions(), console_errors: log.slice(0, 10) };
    write(a.out, sectionJson(native, a.quick, measured, ""));
  } catch (e) {
    if (log.length) console.error(`page console:\n  ${log.slice(0, 10).join("\n  ")}`);
    throw e;
  } finally {
    await browser.close();
  }
}

main().catch((e) => {
  console.error(`web section: ${e.stack ?? e}`);
  process.exit(1);
});
