// Node/wasm micro-benchmarks, run by `make bench` after the native ones.
// Each figure is the fastest of 15 batches of at least 50 ms each (the
// least disturbed by the other work on a shared machine), and every ratio
// printed at the end is between figures of this one run.
import { execFileSync } from "node:child_process";
import { existsSync } from "node:fs";
import * as fl from "../pkg/node.js";

function time(f) {
  let reps = 1;
  for (;;) {
    const t = performance.now();
    for (let i = 0; i < reps; i++) f();
    if (performance.now() - t > 50) break;
    reps *= 2;
  }
  let best = Infinity;
  for (let b = 0; b < 15; b++) {
    const t = performance.now();
    for (let i = 0; i < reps; i++) f();
    best = Math.min(best, (performance.now() - t) / reps / 1000);
  }
  return best;
}

function fmt(s) {
  const [x, unit] = s < 1e-6 ? [s * 1e9, "ns"] : s < 1e-3 ? [s * 1e6, "µs"] : s < 1 ? [s * 1e3, "ms"] : [s, "s"];
  return `${x.toFixed(3).padStart(10)} ${unit}`;
}

const times = {};
function report(name, s) {
  times[name] = s;
  console.log(`wasm    ${name.padEnd(50)} ${fmt(s)}`);
}

const state = { aspectRatio: 8, rootTwist: 0.05, twistGradient: -0.02, flapAngle: 0.1, flapRate: 0.2, heaveRate: 0.01, sweep: 0.02 };
const bird = { massKg: 0.355, wingSpanM: 0.67, wingAreaM2: 0.065 };
const wingbeat = { frequencyHz: 6, twistRatio: 0.5 };
const grid = (count) => ({ min: 4, max: 25, count });

report("wingLoads (Wing::new(A) + loads)", time(() => fl.wingLoads(state)));
report("flightPerformance, 1000 speeds + envelope", time(() => fl.flightPerformance({ bird, wingbeat, speeds: grid(1000) })));
report("flightPerformance, 1000 speeds, free flight", time(() => fl.flightPerformance({ bird, wingbeat, speeds: grid(1000), mode: "free" })));
// afpt's own example bird, on the speeds afpt is timed on (benches/afpt.R).
const jackdaw = { bird: { preset: "jackdaw" }, wingbeat: { twistRatio: 0.5 } };
report("flightPerformance, 100 speeds (jackdaw)", time(() => fl.flightPerformance({ ...jackdaw, speeds: grid(100) })));
report("flightPerformance, 1000 speeds (jackdaw)", time(() => fl.flightPerformance({ ...jackdaw, speeds: grid(1000) })));
const kappas = Array.from({ length: 50 }, (_, k) => 0.018 * k);
report("twistStudy, 50 twist ratios (envelopes)", time(() => fl.twistStudy({ bird, wingbeat, twistRatios: kappas })));
report("free-flight trim, one speed (with setup)", time(() => fl.trim({ bird, wingbeat, speed: 12, mode: "free" })));
// The same 1000 speeds in the paper's model: the difference is the cost of
// the real-bird parts (Reynolds drag, chemical power, flyable flags).
const paper = { ...bird, profileDragCoefficient: 0.02, profileDragLiftFactor: 0, powerAvailableW: 6.035 };
report("flightPerformance, 1000 speeds, paper's bird", time(() => fl.flightPerformance({ bird: paper, wingbeat, speeds: grid(1000) })));
// The corrected model (issue #12) against the paper's, on the rock pigeon
// preset and the default 200 speeds (the page's case).
const pigeon = { bird: { preset: "rock_pigeon" }, wingbeat: { twistRatio: 0.5 } };
for (const mode of ["tethered", "free"]) {
  for (const model of ["paper", "corrected"]) {
    report(`flightPerformance, rock pigeon, ${mode}, ${model}`, time(() => fl.flightPerformance({ ...pigeon, mode, model })));
  }
}
// The page's twist study: 19 ratios from 0 to 0.9, run 4 to a task (www/app.js).
const kappas19 = Array.from({ length: 19 }, (_, i) => Number((0.05 * i).toFixed(6)));
for (const mode of ["tethered", "free"]) {
  for (const model of ["paper", "corrected"]) {
    report(`twistStudy, 19 twist ratios 0-0.9, ${model}, ${mode}`, time(() => fl.twistStudy({ ...pigeon, twistRatios: kappas19, model, mode })));
  }
  report(`twistStudy, 4 twist ratios (one page task), corrected, ${mode}`, time(() => fl.twistStudy({ ...pigeon, twistRatios: kappas19.slice(8, 12), model: "corrected", mode })));
}
report("range on 50 g of fat (81 best-speed solves)", time(() => fl.range({ bird: { ...bird, massKg: 0.405, fatMassKg: 0.05 }, wingbeat })));
report("comparePowerCurves, 3 models x 200 speeds", time(() => fl.comparePowerCurves({ bird, wingbeat })));
const input = { aspectRatio: 8, omega: 0.5, flapAmplitude: 0.2, twistRatio: 0, meanRootTwist: 0.05, chordwisePanels: 8, spanwisePanels: 40, stepsPerCycle: 40, cycles: 4 };
report("vlmWingbeat 8x40 panels, 4 cycles x 40 steps", time(() => fl.vlmWingbeat(input)));
// Time per step with a long wake: steps 161 to 200 of a 5-cycle run.
const run = new fl.VlmRun({ ...input, cycles: 5 });
run.advance(161);
const t = performance.now();
run.advance(40);
report("VLM step with a 160- to 200-step wake", (performance.now() - t) / 40 / 1000);
run.free();
// The PteraSoftware case (tests/validation/pterasoftware_case.md) in exact
// geometry, once (a few seconds); includes vlmWingbeat's steady glide run
// and closed form.
const ptera = { aspectRatio: 8, omega: 0.5, flapAmplitude: (20 * Math.PI) / 180, meanPitch: (4 * Math.PI) / 180, chordwisePanels: 6, spanwisePanels: 33, stepsPerCycle: 40, cycles: 4, geometry: "exact" };
const t0 = performance.now();
const pr = fl.vlmWingbeat(ptera);
report("vlmWingbeat PteraSoftware case, exact (once)", (performance.now() - t0) / 1000);
console.log(`wasm    PteraSoftware case: C_L ${(2 * pr.vlm.lift).toFixed(5)} (PteraSoftware 0.32105)`);

// afpt in this run, where R and afpt's sources are here (AFPT_SRC: the
// folder of afpt's .R files, not part of this repository); else the figure
// the project measured on this machine on 2026-12-16 (issue #11), labelled.
const afpt = {};
const src = process.env.AFPT_SRC;
if (src && existsSync(src)) {
  try {
    const out = execFileSync("Rscript", ["benches/afpt.R", src], { encoding: "utf8" });
    process.stdout.write(out);
    for (const m of out.matchAll(/computeFlappingPower, (\d+) speeds \(jackdaw\)\s+([\d.]+) s/g)) afpt[m[1]] = { s: Number(m[2]), how: "this run" };
  } catch (e) {
    console.log(`afpt    not run: ${e.message.split("\n")[0]}`);
  }
}
// Recorded: the fastest of three 100-speed runs and the CPU time of one
// 1000-speed run (its elapsed time was 32.5 s on a loaded machine).
if (!afpt["100"]) afpt["100"] = { s: 1.42, how: "recorded 2026-12-16, not this run; set AFPT_SRC to measure" };
if (!afpt["1000"]) afpt["1000"] = { s: 15.0, how: "recorded 2026-12-16 (CPU time), not this run; set AFPT_SRC to measure" };

const ratio = (name, x, how) => console.log(`ratio   ${name.padEnd(62)} ${x.toPrecision(3).padStart(9)}${how ? `  (${how})` : ""}`);
console.log("");
ratio("afpt computeFlappingPower / flightPerformance, 100 speeds, jackdaw", afpt["100"].s / times["flightPerformance, 100 speeds (jackdaw)"], `afpt ${afpt["100"].how}`);
ratio("afpt computeFlappingPower / flightPerformance, 1000 speeds, jackdaw", afpt["1000"].s / times["flightPerformance, 1000 speeds (jackdaw)"], `afpt ${afpt["1000"].how}; goal ≥ 2e4`);
ratio("flightPerformance 1000 speeds / goal 0.5 ms", times["flightPerformance, 1000 speeds + envelope"] / 5e-4, "goal ≤ 1");
ratio("flightPerformance 1000 speeds, free / tethered", times["flightPerformance, 1000 speeds, free flight"] / times["flightPerformance, 1000 speeds + envelope"], "goal ≤ 4");
for (const mode of ["tethered", "free"]) {
  ratio(`flightPerformance, rock pigeon, ${mode}: corrected / paper`, times[`flightPerformance, rock pigeon, ${mode}, corrected`] / times[`flightPerformance, rock pigeon, ${mode}, paper`], "goal ≤ 2 (issue #12; not met)");
}
ratio("PteraSoftware 5.1.0 / vlmWingbeat, PteraSoftware case, exact", 65.7 / times["vlmWingbeat PteraSoftware case, exact (once)"], "PteraSoftware's 65.7 s recorded on this machine 2026-12-16; goal ≥ 50 natively, see cargo bench --bench vlm");
