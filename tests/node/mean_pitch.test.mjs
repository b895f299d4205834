// meanPitch (body pitch τ, the flap axis pitched with the body) in wingbeat
// and vlmWingbeat: validated like every input, equal to root twist in the
// closed form (α0 = α_g0 + τ − h'), and not in exact geometry once the wing
// flaps (the flap axis tilts).
import { test } from "node:test";
import assert from "node:assert/strict";
import { wingbeat, vlmWingbeat } from "flapline";

function caught(fn) {
  try {
    fn();
  } catch (e) {
    assert.ok(e instanceof Error, "an Error");
    return { field: e.field, kind: e.kind, min: e.min, max: e.max, value: e.value, message: e.message };
  }
  assert.fail("no error thrown");
}

const beat = { aspectRatio: 8, omega: 0.5, flapAmplitude: 0.35 };

test("meanPitch is range-checked, finite and a number", () => {
  const r = caught(() => wingbeat({ ...beat, meanPitch: 2 }));
  assert.deepEqual([r.field, r.kind, r.value], ["meanPitch", "range", 2]);
  assert.ok(Math.abs(r.min + Math.PI / 2) < 1e-15 && Math.abs(r.max - Math.PI / 2) < 1e-15, `${r.min} ${r.max}`);
  assert.match(r.message, /meanPitch/);
  const n = caught(() => wingbeat({ ...beat, meanPitch: NaN }));
  assert.deepEqual([n.field, n.kind], ["meanPitch", "notFinite"]);
  const t = caught(() => vlmWingbeat({ ...beat, meanPitch: "0.1" }));
  assert.deepEqual([t.field, t.kind], ["meanPitch", "type"]);
  const v = caught(() => vlmWingbeat({ ...beat, meanPitch: -Infinity, chordwisePanels: 1, spanwisePanels: 2, stepsPerCycle: 4, cycles: 1 }));
  assert.deepEqual([v.field, v.kind], ["meanPitch", "notFinite"]);
});

test("in the closed form meanPitch is root twist: α0 = α_g0 + τ", () => {
  const a = wingbeat({ ...beat, meanPitch: 0.07 }).mean;
  const b = wingbeat({ ...beat, meanRootTwist: 0.07 }).mean;
  for (const k of ["lift", "thrust", "power", "rollMoment"]) {
    assert.ok(Math.abs(a[k] - b[k]) <= 1e-12 * Math.abs(b[k]), `${k}: ${a[k]} vs ${b[k]}`);
  }
  assert.ok(a.lift > 0);
});

test("in exact geometry meanPitch tilts the flap axis; without flapping it is root twist", () => {
  const lattice = { chordwisePanels: 2, spanwisePanels: 8, stepsPerCycle: 12, cycles: 2, geometry: "exact" };
  const lift = (extra) => vlmWingbeat({ ...beat, ...lattice, ...extra }).vlm.lift;
  // Φ = 0: pitch then no flap is the same rotation about y as the twist.
  const still = { flapAmplitude: 0 };
  const [p0, t0] = [lift({ ...still, meanPitch: 0.07 }), lift({ ...still, meanRootTwist: 0.07 })];
  assert.ok(Math.abs(p0 - t0) <= 1e-9 * Math.abs(t0), `${p0} vs ${t0}`);
  // Φ = 0.35: the pitched flap axis moves the wing fore and aft as it
  // flaps, so the loads differ (by about 1 % here), though not by much.
  const [p, t] = [lift({ meanPitch: 0.07 }), lift({ meanRootTwist: 0.07 })];
  const d = Math.abs(p - t) / Math.abs(t);
  assert.ok(d > 1e-4 && d < 0.1, `${p} vs ${t}: ${d}`);
});
