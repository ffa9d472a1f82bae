// Shared helpers for the browser tests: Debian's Chromium through playwright-core.
import { execFileSync } from "node:child_process";
import { existsSync, readFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { PNG } from "pngjs";

export function chromiumPath() {
  if (process.env.TEARDROP_CHROMIUM) return process.env.TEARDROP_CHROMIUM;
  return execFileSync("sh", ["-c", "command -v chromium || command -v chromium-browser"])
    .toString().trim();
}

// Flags: no sandbox (root in CI), no background traffic (the network is closed), and
// SwiftShader for WebGL2 with no GPU.
export async function launch() {
  return chromium.launch({
    executablePath: chromiumPath(),
    headless: true,
    args: ["--no-sandbox", "--disable-background-networking", "--disable-component-update",
           "--disable-sync", "--no-first-run", "--disable-quic", "--use-angle=swiftshader",
           "--enable-unsafe-swiftshader"],
  });
}

// The golden the native GLES context is held to (tests/gl/GlTestSupport.cpp): its own
// tests/goldens/NAME_gles.png where it has one, else the shared NAME.png. WebGL2 runs the same
// GLSL ES source as GLES, so that is the picture to compare it with.
const goldenDir = join(dirname(fileURLToPath(import.meta.url)), "..", "goldens");
export function readGolden(name) {
  const own = join(goldenDir, `${name}_gles.png`);
  return readPng(existsSync(own) ? own : join(goldenDir, `${name}.png`));
}

export function readPng(path) {
  const png = PNG.sync.read(readFileSync(path));
  return { width: png.width, height: png.height, pixels: png.data };
}

export function decodePng(buffer) {
  const png = PNG.sync.read(buffer);
  return { width: png.width, height: png.height, pixels: png.data };
}

// Same rule as the engine's ImageCompare: a pixel differs when a channel differs by more than
// maxChannel; returns the fraction of differing pixels and the largest difference.
export function compare(a, b, maxChannel) {
  if (a.width !== b.width || a.height !== b.height) return { sameSize: false, fraction: 1, max: 255 };
  let differing = 0, max = 0;
  for (let i = 0; i < a.pixels.length; i += 4) {
    let d = 0;
    for (let c = 0; c < 3; ++c) d = Math.max(d, Math.abs(a.pixels[i + c] - b.pixels[i + c]));
    max = Math.max(max, d);
    if (d > maxChannel) ++differing;
  }
  return { sameSize: true, fraction: differing / (a.width * a.height), max };
}

export function writePng(path, image) {
  const png = new PNG({ width: image.width, height: image.height });
  png.data = Buffer.from(image.pixels);
  return PNG.sync.write(png);
}
