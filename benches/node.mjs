// Node/wasm micro-benchmarks, run by `make bench` after the native ones.
// Each figure is the median of 7 batches of at least 50 ms each.
import * as fl from "../pkg/node.js";

function time(f) {
  let reps = 1;
  for (;;) {
    const t = performance.now();
    for (let i = 0; i < reps; i++) f();
    if (performance.now() - t > 50) break;
    reps *= 2;
  }
  const v = [];
  for (let b = 0; b < 7; b++) {
    const t = performance.now();
    for (let i = 0; i < reps; i++) f();
    v.push((performance.now() - t) / reps / 1000);
  }
  v.sort((a, b) => a - b);
  return v[3];
}

function report(name, s) {
  const [x, unit] = s < 1e-6 ? [s * 1e9, "ns"] : s < 1e-3 ? [s * 1e6, "µs"] : [s * 1e3, "ms"];
  console.log(`wasm    ${name.padEnd(44)} ${x.toFixed(3).padStart(10)} ${unit}`);
}

const state = { aspectRatio: 8, rootTwist: 0.05, twistGradient: -0.02, flapAngle: 0.1, flapRate: 0.2, heaveRate: 0.01, sweep: 0.02 };
const bird = { massKg: 0.355, wingSpanM: 0.67, wingAreaM2: 0.065 };
const wingbeat = { frequencyHz: 6, twistRatio: 0.5 };

report("wingLoads (Wing::new(A) + loads)", time(() => fl.wingLoads(state)));
report("flightPerformance, 1000 speeds + envelope", time(() => fl.flightPerformance({ bird, wingbeat, speeds: { min: 4, max: 25, count: 1000 } })));
const kappas = Array.from({ length: 50 }, (_, k) => 0.018 * k);
report("twistStudy, 50 twist ratios (envelopes)", time(() => fl.twistStudy({ bird, wingbeat, twistRatios: kappas })));
report("free-flight trim, one speed (with setup)", time(() => fl.trim({ bird, wingbeat, speed: 12, mode: "free" })));
// The same 1000 speeds in the paper's model: the difference is the cost of
// the real-bird parts (Reynolds drag, chemical power, flyable flags).
const paper = { ...bird, profileDragCoefficient: 0.02, profileDragLiftFactor: 0, powerAvailableW: 6.035 };
report("flightPerformance, 1000 speeds, paper's bird", time(() => fl.flightPerformance({ bird: paper, wingbeat, speeds: { min: 4, max: 25, count: 1000 } })));
report("range on 50 g of fat (81 best-speed solves)", time(() => fl.range({ bird: { ...bird, massKg: 0.405, fatMassKg: 0.05 }, wingbeat })));
report("comparePowerCurves, 3 models x 200 speeds", time(() => fl.comparePowerCurves({ bird, wingbeat })));
if (fl.vlmWingbeat) {
  const input = { aspectRatio: 8, omega: 0.5, flapAmplitude: 0.2, twistRatio: 0, meanRootTwist: 0.05, chordwisePanels: 8, spanwisePanels: 40, stepsPerCycle: 40, cycles: 4 };
  report("vlmWingbeat 8x40 panels, 4 cycles x 40 steps", time(() => fl.vlmWingbeat(input)));
  // Time per step with a long wake: steps 161 to 200 of a 5-cycle run.
  const run = new fl.VlmRun({ ...input, cycles: 5 });
  run.advance(161);
  const t = performance.now();
  run.advance(40);
  report("VLM step with a 160- to 200-step wake", (performance.now() - t) / 40 / 1000);
  run.free();
  // The PteraSoftware case (tests/validation/pterasoftware_case.md) in
  // exact geometry, once (a few seconds); includes vlmWingbeat's steady
  // glide run and closed form.
  const ptera = { aspectRatio: 8, omega: 0.5, flapAmplitude: (20 * Math.PI) / 180, meanPitch: (4 * Math.PI) / 180, chordwisePanels: 6, spanwisePanels: 33, stepsPerCycle: 40, cycles: 4, geometry: "exact" };
  const t0 = performance.now();
  const r = fl.vlmWingbeat(ptera);
  const s = (performance.now() - t0) / 1000;
  report("vlmWingbeat PteraSoftware case, exact (once)", s);
  console.log(`wasm    PteraSoftware case: C_L ${(2 * r.vlm.lift).toFixed(5)}, ${(65.7 / s).toFixed(0)} x PteraSoftware 5.1.0 (65.7 s, this machine, 2026-12-16)`);
}
