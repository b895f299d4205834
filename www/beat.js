// The wingbeat views of the page: the trimmed wingbeat at the chosen airspeed
// (the API's trimmedWingbeat: both wings in N and W, mode-aware, with the
// frames the schematic draws), its lift/thrust/power chart, the spanwise c_l,
// and the case the VLM check runs.
import { C } from "./charts.js";
import { charts } from "./plots.js";
import { fmt, DEG } from "./util.js";
import { envelopeNote } from "./views.js";

const $ = (sel) => document.querySelector(sel);
/** Frames of the wing's motion over one wingbeat: one per degree of phase. */
const FRAMES = 360;

export function wingbeatAt(fl, inputs, speed) {
  const out = { speed, error: null };
  try {
    out.wingbeat = fl.trimmedWingbeat({ ...inputs, speed, samples: 64, frames: FRAMES });
  } catch (e) {
    // A speed the API refuses (not one without a trim) is the airspeed box's error.
    if (e.field === "speed" && e.kind !== "noTrim") out.speedError = e.message;
    out.error = `No trimmed wingbeat at ${fmt(speed)} m/s: ${e.message}`;
    return out;
  }
  out.trim = out.wingbeat.trim;
  out.twistRatio = inputs.wingbeat.twistRatio;
  out.semiSpanM = inputs.bird.wingSpanM / 2;
  // Tethered and free at this speed: for the trim table, made when the table is drawn.
  out.compareModes = () => {
    if (out.compare === undefined) {
      try {
        out.compare = fl.compareModes({ bird: inputs.bird, wingbeat: inputs.wingbeat, air: inputs.air, speed, climbAngle: 0, model: inputs.model });
      } catch (e) {
        out.compare = null;
        out.compareError = `No tethered/free comparison: ${e.message}`;
      }
    }
    return out.compare;
  };
  // The chart's curves against the phase in degrees, closed at 360° by the first sample.
  const h = out.wingbeat.history;
  const close = (a) => [...a, a[0]];
  out.phaseDeg = [...h.phase.map((p) => p * DEG), 360];
  out.liftN = close(h.lift);
  out.thrustN = close(h.thrust);
  out.powerW = close(h.power);
  return out;
}

/** The wingbeat the VLM check runs: the level trim at the wingbeat plots' airspeed (tethered kinematics). */
export function vlmCase(fl, r) {
  const b = r.beat;
  if (!b.wingbeat) return { error: b.error ?? "no trimmed wingbeat at this speed." };
  const t = b.trim;
  const rho = r.perf.densityKgM3;
  const wingbeat = {
    aspectRatio: t.aspectRatio, omega: t.omega, flapAmplitude: t.flapAmplitude, twistRatio: r.inputs.wingbeat.twistRatio,
    meanRootTwist: t.rootAngle, meanTwistGradient: 0, meanFlapAngle: 0, sweepAmplitude: 0, sweepPhase: 0,
  };
  return {
    speed: b.speed,
    rho,
    wingArea: r.inputs.bird.wingAreaM2,
    // The API's factors from the wing model's units to both wings' N and W.
    scale: fl.siScale({ speed: b.speed, densityKgM3: rho, wingAreaM2: r.inputs.bird.wingAreaM2 }),
    mode: r.inputs.mode,
    wingbeat,
    // Both aerodynamic models' cycle means of the same kinematics (one wing, ρSv² and ρSv³), for the table.
    closedForms: Object.fromEntries(["paper", "corrected"].map((model) => {
      try {
        const w = fl.wingbeat({ ...wingbeat, samples: 2, model });
        return [model, { lift: w.mean.lift, thrust: w.mean.thrust, power: w.mean.power, efficiency: w.efficiency }];
      } catch {
        return [model, null];
      }
    })),
  };
}

/** The index of the frame nearest the phase [rad]. */
export function frameAt(b, phase) {
  const n = b.wingbeat.frames.phase.length;
  return ((Math.round((phase / (2 * Math.PI)) * n) % n) + n) % n;
}

/** Spanwise c_l of frame k: the API's wing state at that phase (body motion included in free flight). */
export function spanwiseAt(fl, b, k) {
  const f = b.wingbeat.frames;
  return fl.spanwise(
    {
      aspectRatio: b.trim.aspectRatio, rootTwist: f.rootTwist[k], twistGradient: f.twistGradient[k], pitch: f.pitch[k],
      flapAngle: f.flapAngle[k], flapRate: f.flapRate[k], heaveRate: f.heaveRate[k], sweep: f.sweep[k],
    },
    { points: 41 },
  );
}

/** What the schematic draws: the frames, the stroke amplitude and the planform, or null. */
export function schematicView(b) {
  if (!b?.wingbeat) return null;
  const w = b.wingbeat;
  return { frames: w.frames, flapAmplitude: b.trim.flapAmplitude, aspectRatio: b.trim.aspectRatio, semiSpanM: b.semiSpanM, mode: w.mode };
}

/** The body motion of free flight, as text; null when tethered. */
function bodyMotion(w) {
  return w.mode === "free" ? { heave: `±${fmt(1000 * w.heaveAmplitude, 1)} mm`, pitch: `±${fmt(w.pitchAmplitude * DEG, 2)}°` } : null;
}

/** The wingbeat chart, the spanwise chart's fixed curves and the schematic's note; `phase` [rad]. */
export function drawBeat(r, phase) {
  const b = r.beat;
  if (!b.wingbeat) {
    const why = b.error ?? "No wingbeat.";
    charts.beat.set([[0, 360], [null, null], [null, null], [null, null]], { emptyWhy: why });
    charts.span.set([[0, 1], [null, null], [null, null], [null, null], [null, null]], { emptyWhy: why });
    $("#schematic-note").textContent = why;
    return;
  }
  const w = b.wingbeat;
  const tr = b.trim;
  const free = w.mode === "free";
  const motion = bodyMotion(w);
  b.columns ??= [b.phaseDeg, b.liftN, b.thrustN, b.powerW];
  charts.beat.set(b.columns, {
    markers: [{ x: (phase * DEG) % 360, color: C.black, dash: [2, 2] }],
    hlines: [{ y: 0, scale: "N", color: C.grey, dash: [2, 2] }],
    note:
      `At ${fmt(b.speed)} m/s (${envelopeNote(r.perf, b.speed) || "inside the level-flight envelope"}); ϕ = Φ cos ωt, ωt = 0 at the bottom of the stroke. ` +
      `Both wings, in N and W. ` +
      `Means: lift ${fmt(w.mean.lift, 3)} N (weight ${fmt(w.weight, 3)} N), thrust ${fmt(w.mean.thrust, 3)} N (the drag), power ${fmt(w.mean.power, 3)} W ` +
      `(the power required). ` +
      (free ? `Free flight: the body's heave (${motion.heave}) and pitch (${motion.pitch}) are included.` : "Tethered: the body is held fixed."),
  });
  const alpha = free ? "α = α_g0 + τ − h' + (α_g1 + ϕ')y" : "α = α_g0 + (α_g1 + ϕ')y";
  b.spanOpts = {
    hlines: [
      { y: r.perf.maxLiftCoefficient, scale: "cl", color: C.purple, label: `c_l,max = ${r.perf.maxLiftCoefficient}` },
      { y: -r.perf.maxLiftCoefficient, scale: "cl", color: C.purple, label: `−c_l,max` },
    ],
    note: `At ${fmt(b.speed)} m/s: ${alpha} with α_g1 = −κϕ' (κ = ${b.twistRatio}); largest |c_l| over the wingbeat ${fmt(tr.maxSectionLift, 3)}.`,
  };
  $("#schematic-note").textContent =
    `ϕ = Φ cos ωt with Φ = ${fmt(tr.flapAmplitude * DEG, 1)}°, mean root angle ${fmt(tr.rootAngle * DEG, 1)}°, ω = 2πfs/v = ${fmt(tr.omega, 3)} at ${fmt(b.speed)} m/s. ` +
    `Slow motion: one wingbeat in 1.6 s (real ${fmt(1000 * w.period, 0)} ms). Front view from ahead (the bird's right wing on the left); the ribbon is the chord, whose tilt shows the twist. Orange arrows: local wind.` +
    (free ? ` Free flight: the body heaves ${motion.heave} and pitches ${motion.pitch}, drawn to scale.` : "");
}

/** The spanwise curves at mid-downstroke (ωt = 270°), mid-upstroke (90°) and the bottom of the stroke (0°), from the frames (made once per wingbeat). */
export function spanBase(fl, b) {
  if (!b.spanBase) {
    const at = (deg) => spanwiseAt(fl, b, frameAt(b, deg / DEG));
    const down = at(270);
    b.spanBase = [down.y, down.sectionLiftCoefficient, at(90).sectionLiftCoefficient, at(0).sectionLiftCoefficient];
  }
  return b.spanBase;
}
