// VLM sizes are bounded by the memory the run needs: a run above 512 MiB is
// refused by the constructor with its need and the limit (in wasm a failed
// allocation would abort the instance), and one just under it runs.
import { test } from "node:test";
import assert from "node:assert/strict";
import { VlmRun, vlmWingbeat, wingLoads } from "flapline";

const beat = { aspectRatio: 8, omega: 0.5, flapAmplitude: 0.2, meanRootTwist: 0.05 };
// 2 × 200 panels: the small-amplitude wake table holds 1.22 MiB per step.
const wide = { chordwisePanels: 2, spanwisePanels: 200, cycles: 4 };

test("a run needing more than 512 MiB is refused with its need and the limit", () => {
  for (const [input, need] of [
    [{ ...beat, ...wide, stepsPerCycle: 110 }, /needs 5\d\d\.\d MiB of memory/],
    // The largest lattice at the default steps: 1.84 GiB.
    [{ ...beat, chordwisePanels: 16, spanwisePanels: 200 }, /needs 1\.84 GiB of memory/],
    // Exact geometry at 8000 steps: 721.3 MiB for the direct wake sum, plus
    // 49.7 MiB for the far-wake treecode's multipoles (16 per wake row).
    [{ ...beat, chordwisePanels: 16, spanwisePanels: 200, geometry: "exact", stepsPerCycle: 400, cycles: 20 }, /needs 771\.0 MiB of memory/],
  ]) {
    for (const f of [() => new VlmRun(input), () => vlmWingbeat(input)]) {
      assert.throws(f, (e) => e instanceof Error && need.test(e.message) && /\(influence matrices .*, wake .*\), which exceeds the limit of 512\.0 MiB/.test(e.message), JSON.stringify(input));
    }
  }
  assert.equal(wingLoads({ aspectRatio: 8 }).lift, 0);
});

test("a run needing 400 MiB allocates and steps in wasm", () => {
  // 320 steps of 1.22 MiB: the table is reserved whole when the run is made.
  const run = new VlmRun({ ...beat, ...wide, stepsPerCycle: 80 });
  assert.ok(run.advance(8) > 0);
  run.free();
  const small = vlmWingbeat({ ...beat, chordwisePanels: 2, spanwisePanels: 6, stepsPerCycle: 8, cycles: 2 });
  assert.ok(small.vlm.lift > 0);
});
