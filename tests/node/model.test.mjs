// The aerodynamic model switch (`model: "paper" | "corrected"`) through the
// JS API: the default is the paper's model exactly, the corrected one
// differs in the directions its corrections act, and a bad name is an Error
// naming the field and the allowed values.
import { test } from "node:test";
import assert from "node:assert/strict";
import { flightPerformance, trim, wingbeat, compareModes, twistStudy, trimmedWingbeat } from "flapline";

const pigeon = { massKg: 0.355, wingSpanM: 0.67, wingAreaM2: 0.065 };
const beat = { aspectRatio: 6.9, omega: 1.19, flapAmplitude: 0.3, twistRatio: 0.5, meanRootTwist: 0.05 };

test("model paper is the default, bit for bit", () => {
  assert.deepEqual(wingbeat({ ...beat, model: "paper" }), wingbeat(beat));
  assert.deepEqual(trim({ bird: pigeon, speed: 12, model: "paper" }), trim({ bird: pigeon, speed: 12 }));
});

test("model corrected: less lift per angle (finite chord, flap tilt) and less power (shed wake)", () => {
  const p = wingbeat(beat);
  const c = wingbeat({ ...beat, model: "corrected" });
  // Jones' E at A = 6.9 (about 1.04) and ⟨cos ϕ⟩ = J0(0.3): a few per cent less lift.
  const ratio = c.mean.lift / p.mean.lift;
  assert.ok(ratio < 0.97 && ratio > 0.9, `lift ratio ${ratio}`);
  // Theodorsen's lag at k = ω/A = 0.17 takes a tenth or more of the power.
  assert.ok(c.mean.power < 0.92 * p.mean.power, `${c.mean.power} vs ${p.mean.power}`);
  // A trim in the corrected model needs a larger root angle for the same weight.
  const tp = trim({ bird: pigeon, speed: 12 });
  const tc = trim({ bird: pigeon, speed: 12, model: "corrected" });
  assert.ok(tc.rootAngle > tp.rootAngle, `${tc.rootAngle} vs ${tp.rootAngle}`);
  // Every binding that analyses a wingbeat takes it and gives finite results.
  const perf = flightPerformance({ bird: pigeon, model: "corrected", speeds: { min: 6, max: 20, count: 15 } });
  assert.ok(perf.powerRequired.some((x) => Number.isFinite(x)));
  const cm = compareModes({ bird: pigeon, speed: 12, model: "corrected" });
  assert.equal(cm.tethered.powerRequired, tc.powerRequired, "compareModes' tethered trim is trim's");
  // The paper finds tethered and free close; so does the corrected model (within 10 %).
  assert.ok(Math.abs(cm.powerDifference) < 0.1, `${cm.powerDifference}`);
  const tw = twistStudy({ bird: pigeon, twistRatios: [0, 0.5], model: "corrected" });
  assert.equal(tw.twistRatio.length, 2);
  const tb = trimmedWingbeat({ bird: pigeon, speed: 12, model: "corrected" });
  assert.ok(Number.isFinite(tb.trim.flapAmplitude));
});

test("a bad model is an Error naming the field", () => {
  for (const call of [() => wingbeat({ ...beat, model: "lattice" }), () => trim({ bird: pigeon, speed: 12, model: 3 })]) {
    try {
      call();
      assert.fail("no error");
    } catch (e) {
      assert.ok(e instanceof Error);
      assert.match(e.message, /model/, e.message);
    }
  }
});
