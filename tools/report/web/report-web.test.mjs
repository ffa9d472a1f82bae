// Unit tests of the report's browser half that need no browser (node --test tools/report/web):
// which native points the browser measures, the cameras, the sRGB curve read from the shader.
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { test } from "node:test";
import { browserPoints, chosenPoints, createOptions } from "./ao.mjs";
import { repo } from "./browser.mjs";
import { aoCameras, cameraArgument, cityViews, cityWalk } from "./cameras.mjs";
import { browserConfigs } from "./occlusion.mjs";
import { curveErrors, fastCurveConstants } from "./srgb.mjs";

const hemi = (label, samples, extra = {}) => ({
  label, params: { samples, bias: 0.02, radius: 0.5, intensity: 2, blur: 1, depth_reads: samples, estimator: "hemisphere",
                   target: "R16F", ...extra } });
const horizon = (label, slices, steps, extra = {}) => ({
  label, params: { slices, steps, radius: 0.5, intensity: 2, blur: 1, depth_reads: 2 * slices * steps, estimator: "horizon",
                   target: "R16F", ...extra } });
const AO_POINTS = [hemi("s1", 1), hemi("s4", 4), hemi("s128", 128), hemi("s4 no blur", 4, { blur: 0 }),
                   hemi("s4 radius 0.7", 4, { radius: 0.7 }),
                   hemi("s4 bias 0.005", 4, { bias: 0.005 }), horizon("horizon 1x2", 1, 2), horizon("horizon 2x4", 2, 4),
                   horizon("horizon 2x4 no blur", 2, 4, { blur: 0 }), hemi("s4 half", 4, { resolution: 0.5 }),
                   hemi("s4 spiral", 4, { kernel: "spiral" }), hemi("s4", 4)];  // a repeated label: one setting

test("the browser measures the native points create() can set, by their labels", () => {
  const { settable, left } = browserPoints(AO_POINTS, "s4");
  assert.deepEqual(left.map((l) => l.label), ["s4 bias 0.005", "s4 spiral"]);
  assert.equal(settable.filter((p) => p.label === "s4").length, 1);
  assert.match(left[0].why, /bias 0.005/);
  assert.deepEqual(chosenPoints(settable, "s4", false).map((p) => p.label),
                   ["s1", "s4", "s4 no blur", "horizon 1x2", "horizon 2x4", "horizon 2x4 no blur", "s4 half"]);
  // Quick: the default, the cheapest, the costliest blurred point of the other estimator.
  assert.deepEqual(chosenPoints(settable, "s4", true).map((p) => p.label), ["s4", "s1", "horizon 2x4"]);
  assert.deepEqual(createOptions(AO_POINTS.find((p) => p.label === "horizon 2x4")), { path: "ssao", vis: "ao", aoSlices: 2, aoSteps: 4, aoRadius: 0.5,
                                                 aoIntensity: 2, aoBlur: true, aoEstimator: "horizon", aoTarget: "r16f" });
  assert.equal(createOptions(AO_POINTS.find((p) => p.label === "s4 half")).aoResolution, "half");
  assert.equal(createOptions(AO_POINTS[1]).aoResolution, undefined);
  assert.throws(() => browserPoints(AO_POINTS, "s8"), /default s8/);
});

test("occlusion: every mode, and auto only at the engine's threshold", () => {
  const p = (label, mode, view, threshold) => ({ label, params: { ...(threshold ? { threshold } : {}), mode, view } });
  const points = [p("off", "off", "street"), p("on", "on", "street"), p("auto-32", "auto", "street", 32),
                  p("auto-64", "auto", "street", 64), p("above-on", "on", "above")];
  const { settable, left } = browserConfigs(points, "auto-64");
  assert.deepEqual(settable.map((x) => x.label), ["off", "on", "auto-64", "above-on"]);
  assert.deepEqual(left, ["auto-32"]);
});

test("the cameras follow the native sections' definitions", () => {
  const bounds = { min: [0, 0, 0], max: [100, 10, 50] };
  const street = { eye: [10, 2, 10], target: [20, 2, 10] };
  const views = cityViews(bounds, street);
  assert.deepEqual(views.map((v) => v.name), ["street", "above", "far"]);
  // above: over the -x,-z edge at 1.5x the height plus a tenth of the width, looking at the far third.
  const near = (a, b) => a.every((x, i) => Math.abs(x - b[i]) < 1e-4);
  assert.ok(near(views[1].eye, [10, 25, 5]), views[1].eye);
  assert.ok(near(views[1].target, [65, 0, 32.5]), views[1].target);
  assert.ok(near(views[2].eye, [-40, 50, -65]), views[2].eye);
  const walk = aoCameras(bounds, street, 3);
  assert.deepEqual(walk.map((c) => c.name), ["street-0", "street-1", "street-2", "above", "far"]);
  assert.ok(near(walk[2].eye, [10.3, 2, 10]) && near(walk[2].target, [20.3, 2, 10]), walk[2]);
  const w = cityWalk(views[0], 61);
  assert.ok(near(w[0].target, [20, 2, 10]));
  // A quarter of the 240-frame sine at frame 60: turned 25 degrees, 10 units ahead.
  const a = (25 * Math.PI) / 180;
  assert.ok(near(w[60].target, [10 + 9 + 10 * Math.cos(a), 2, 10 + 10 * Math.sin(a)]), w[60].target);
  // Nine significant digits bring a float32 back exactly.
  assert.equal(cameraArgument({ eye: [0.1, 1, 2], target: [3, 4, 5] }).split(",")[0], "0.100000001");
});

test("the sRGB error is the shader's own curve", () => {
  const source = readFileSync(join(repo, "shaders_es/common.glsl"), "utf8");
  const constants = fastCurveConstants(source);
  assert.equal(constants.length, 4);
  const e = curveErrors(constants, 200000);
  // common.glsl states at most 0.25/255 from the exact curve, and one 8-bit step at most.
  assert.ok(e.max > 0.1 && e.max < 0.25, e.max);
  assert.equal(e.max_8bit, 1);
  assert.ok(e.differing_8bit > 0 && e.differing_8bit < 0.05, e.differing_8bit);
  // Another curve is judged as what it is, not as the shader's.
  assert.ok(curveErrors([0.6, 0.7, 0.3, 0.02], 20000).max > 1);
  assert.throws(() => fastCurveConstants("vec3 hi = pow(c, vec3(1.0 / 2.4));"), /fast sRGB curve/);
});
