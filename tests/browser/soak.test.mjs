// The short soak (bench/web/soak.mjs --short): a 60 s walk through the tests' city switching
// renderer every 5 s, 3 context loss/restore cycles and 20 viewer create/destroy cycles, with
// the JS heap, WebAssembly memory and GPU bytes growing at most 5 % after warm-up, every
// destroyed engine collected, and no error. The full run and its numbers: docs/browser-soak.md.
import { test } from "node:test";
import assert from "node:assert/strict";
import { runSoak, summarize } from "../../bench/web/soak.mjs";

test("the short soak: no memory growth after warm-up, no destroyed engine left alive, no error", { timeout: 240000 }, async () => {
  const report = await runSoak({ short: true });
  const summary = summarize(report);
  console.log(summary);
  // Each phase really ran: the camera walked and turned, every renderer was compared, the
  // context came back each time and the walking viewer kept drawing through the cycles.
  assert.ok(report.phases.walk.pathBetweenSamples > 10 && report.phases.walk.lookTurned, summary);
  assert.deepEqual(report.phases.walk.comparedPerRenderer, ["forward", "deferred", "ssao"]);
  assert.equal(report.phases.loss.cycles, 3);
  assert.equal(report.phases.cycles.cycles, 20);
  assert.ok(report.samples.length >= 12, `${report.samples.length} samples`);
  assert.ok(report.pass, `${summary}\n${JSON.stringify(report.errors, null, 1)}`);
});
