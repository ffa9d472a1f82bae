// The browser peers' AO on the same cameras, size and reference as Teardrop's (ao.mjs): each
// peer's bench page (bench/web/pages; each at 16 samples and radius 0.5 where it has those
// knobs) showing its AO term alone (vis=ao), the camera moved between frames (placeCamera),
// the canvas read back in 8 bits (red channel = AO), the errors with the same keys.
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { cameraAt } from "../../../bench/web/camera.mjs";
import { meanChange, writeAoPicture } from "./aoReference.mjs";
import { median } from "./measuring.mjs";

export const PEERS = [
  { id: "three-ssaopass", label: "three.js SSAOPass", page: "three.html", mode: "ssao" },
  { id: "three-n8ao", label: "three.js N8AO", page: "three.html", mode: "n8ao" },
  { id: "babylon-ssao2", label: "Babylon.js SSAO2", page: "babylon.html", mode: "ssao" },
  { id: "playcanvas-ssao", label: "PlayCanvas SSAO", page: "playcanvas.html", mode: "ssao" },
];
// Frames drawn at each camera before its picture is taken: the second, so that an engine that
// applies a camera change a frame late is not judged on the old view.
const kSettle = 2;

async function peerWalk(browser, peer, cameras, meta, size, log) {
  const view = (c) => cameraAt(meta.bounds, c.eye, c.target);
  const [w, h] = size.split("x").map(Number);
  // probe: the harness's 1x1 sync readback, inside the canvas at any size.
  // seed: the engines' random kernels and noise the same on every run (harness.js).
  const q = new URLSearchParams({ size, mode: peer.mode, vis: "ao", frames: "1000000", warmup: "0", seed: "1",
                                  probe: `${w >> 1},${Math.floor(h / 3)}`,
                                  data: "../data/city-0.1/flat/", camera: JSON.stringify(view(cameras[0])) });
  const page = await browser.page(`bench/${peer.page}?${q}`, { log });
  try {
    await page.waitForFunction(() => window.bench && (window.bench.failed || window.bench.frames.length >= 3), null,
                               { timeout: 600000, polling: 100 });
    const failed = await page.evaluate(() => window.bench.failed);
    if (failed) throw new Error(`${peer.id}: ${failed.split("\n")[0]}`);
    const pictures = [], frameMs = [];
    for (const c of cameras) {
      const shot = await page.evaluate(async ({ cam, settle }) => {
        bench.placeCamera(cam);
        const at = bench.frames.length;
        const s = await bench.grabAfter(settle);
        return { ...s, ms: bench.frames.slice(at).map((f) => f.ms) };
      }, { cam: view(c), settle: kSettle });
      frameMs.push(...shot.ms);
      const rgba = Buffer.from(shot.rgba, "base64"), w = shot.width, h = shot.height;
      const ao = new Float32Array(w * h);
      for (let y = 0; y < h; ++y)  // readPixels rows run bottom-up
        for (let x = 0; x < w; ++x) ao[y * w + x] = rgba[4 * ((h - 1 - y) * w + x)] / 255;
      pictures.push(ao);
    }
    const notes = await page.evaluate(() => window.bench.notes.ao);
    return { pictures, frameMs: median(frameMs), settings: notes };
  } finally {
    await page.close();
  }
}

export async function measurePeers({ browser, city, cameras, reference, streetFrames, refs, native, work, log }) {
  const meta = JSON.parse(readFileSync(join(city.dir, "flat", "meta.json"), "utf8"));
  const size = `${native.width}x${native.height}`;
  const peers = [], notes = [];
  for (const peer of PEERS) {
    const walked = await peerWalk(browser, peer, cameras, meta, size, log);
    const n = cameras.length;
    let mean = 0, p95 = 0, fitted = 0, ssim = 0, fitB = 0, temporal = 0;
    for (const [k, c] of cameras.entries()) {
      const file = join(work, `${peer.id}-${k}.f32`);
      writeAoPicture(file, walked.pictures[k]);
      const e = reference.compare(c, { peer: file }).peer;
      mean += e.mean_abs / n, p95 += e.p95_abs / n, fitted += e.fitted_mean_abs / n, fitB += e.fit_b / n;
      ssim += (1 - e.ssim) / n;
    }
    for (let k = 1; k < streetFrames; ++k) {
      const mine = meanChange(walked.pictures[k], walked.pictures[k - 1], refs[k].hit, refs[k - 1].hit);
      const ref = meanChange(refs[k].ao, refs[k - 1].ao, refs[k].hit, refs[k - 1].hit);
      temporal += Math.abs(mine - ref) / (streetFrames - 1);
    }
    peers.push({ label: peer.label, engine: peer.id, settings: walked.settings ?? {},
                 error: { mean, p95, fitted, ssim, temporal, fit_strength: fitB },
                 frame_ms: walked.frameMs });
  }
  notes.push(`The peers' AO (${PEERS.map((p) => p.label).join(", ")}): each engine's AO term alone from its bench page ` +
             `(bench/web/pages, 16 samples and radius 0.5 where it has those knobs), on the same ${cameras.length} cameras, ` +
             `read from the 8-bit canvas (red = AO, whatever space the engine writes it in), the picture taken on the ` +
             `${kSettle === 2 ? "second" : kSettle} frame at each camera; errors against the same reference with the same keys. ` +
             `Their cost is not on the plot's axis (their AO passes cannot be timed apart from their frames): each ` +
             `peer's frame_ms is its whole frame (rAF to a 1x1 readPixels), for context only.`);
  return { peers, notes };
}
