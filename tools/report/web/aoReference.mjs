// The ray-traced reference for the browser's AO, from the native tool the native ao section's
// reference code is in (build/native/bin/teardrop-ao-reference, bench/ao_reference.cpp):
// each camera is traced once and kept as a values file (bench/reference/AoValuesFile.h),
// reused while the model, the size, the camera, the radius and the tool are the same; every
// picture is then compared against it by the tool's compareAoValues, the code the native
// section uses (mean, p95, fitted, ssim).
import { execFileSync } from "node:child_process";
import { createHash } from "node:crypto";
import { existsSync, mkdirSync, readFileSync, statSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { cameraArgument } from "./cameras.mjs";

export class AoReference {
  constructor({ tool, model, width, height, radius, cacheDir }) {
    Object.assign(this, { tool, model, width, height, radius, cacheDir });
    mkdirSync(cacheDir, { recursive: true });
    this.traceMs = 0;
    this.traced = new Set();  // camera names traced by this run
    this.reused = new Set();  // and found kept from an earlier one
  }

  // The values file of camera `c`, tracing it when no current one is kept.
  file(c) {
    const key = createHash("sha1").update(JSON.stringify([
      this.model, statSync(this.model).mtimeMs, statSync(this.tool).mtimeMs, this.width, this.height,
      this.radius, cameraArgument(c)])).digest("hex").slice(0, 16);
    const path = join(this.cacheDir, `${c.name}-${this.width}x${this.height}-${key}.bin`);
    if (existsSync(path)) {
      if (!this.traced.has(c.name)) this.reused.add(c.name);
      return path;
    }
    const json = path + ".json";
    execFileSync(this.tool, ["--model", this.model, "--camera", cameraArgument(c), "--size", `${this.width}x${this.height}`,
                             "--radius", String(this.radius), "--values", path, "--json", json], { stdio: ["ignore", "ignore", "inherit"] });
    this.traceMs += JSON.parse(readFileSync(json, "utf8")).reference_ms;
    this.traced.add(c.name);
    return path;
  }

  // The reference's AO and surface mask of camera `c` ({ao: Float32Array, hit: Uint8Array}).
  values(c) {
    const bytes = readFileSync(this.file(c));
    const n = this.width * this.height, header = 16;
    return {
      ao: new Float32Array(bytes.buffer.slice(bytes.byteOffset + header, bytes.byteOffset + header + 4 * n)),
      hit: new Uint8Array(bytes.buffer.slice(bytes.byteOffset + header + 4 * n, bytes.byteOffset + header + 5 * n)),
    };
  }

  // Errors of AO pictures (raw float32 files) of camera `c`: {label: {mean_abs, p95_abs,
  // fitted_mean_abs, fit_b, ssim, correlation}}.
  compare(c, pictures) {
    const json = join(this.cacheDir, `compare-${process.pid}.json`);
    const args = ["--reference", this.file(c), "--json", json];
    for (const [label, path] of Object.entries(pictures)) args.push("--compare-values", `${label}=${path}`);
    execFileSync(this.tool, args, { stdio: ["ignore", "ignore", "inherit"] });
    const out = {};
    for (const r of JSON.parse(readFileSync(json, "utf8")).compared) out[r.label] = r;
    return out;
  }
}

// Writes AO values (one float a pixel) as the raw picture the tool reads.
export function writeAoPicture(path, ao) {
  writeFileSync(path, Buffer.from(ao.buffer, ao.byteOffset, ao.byteLength));
}

// Mean |a - b| over the pixels both masks mark (AoSection.cpp meanChange): the frame-to-frame
// change along the walk, and the distance to the estimator's most-samples picture.
export function meanChange(a, b, hitA, hitB) {
  let sum = 0, n = 0;
  for (let k = 0; k < a.length; ++k) {
    if (!hitA[k] || !hitB[k]) continue;
    sum += Math.abs(a[k] - b[k]);
    ++n;
  }
  return n ? sum / n : 0;
}
