// "Check against VLM": the wingbeat of the wingbeat plots, solved again by
// flapline's unsteady vortex-lattice method in a Web Worker (vlm-worker.js),
// and compared with the closed form: one chart of the histories over the last
// cycle and a table of the cycle means. The page stays responsive while the
// worker runs; a result whose inputs have changed since is marked stale.
import { makeChart, C } from "./charts.js";
import { el, fmt, finite, DEG } from "./util.js";

const $ = (sel) => document.querySelector(sel);

/** The lattice controls (defaults in index.html): id suffix, API field, range. */
const LATTICE = [
  { id: "nc", api: "chordwisePanels", min: 1, max: 64 },
  { id: "ns", api: "spanwisePanels", min: 1, max: 200 },
  { id: "steps", api: "stepsPerCycle", min: 4, max: 400 },
  { id: "cycles", api: "cycles", min: 1, max: 20 },
];

// Test hook: every progress fraction the page received.
window.__flaplineVlmProgress = [];

/**
 * Wire the section. update(c) gives it the current case: {speed, rho,
 * wingArea, mode, wingbeat} (`wingbeat`: the input of the trim at that
 * speed, tethered kinematics), or {error} when there is no wingbeat.
 */
export function makeVlm() {
  const run = $("#vlm-run");
  const cancel = $("#vlm-cancel");
  const progress = $("#vlm-progress");
  const status = $("#vlm-status");
  const section = $("#vlm");
  let current = null; // the case of the inputs on screen
  let shown = null; // {key, case, lattice, result, ms}
  let worker = null;
  let job = null; // {id, key, case, lattice, t0}
  let nextId = 1;
  let frame = 0;
  let pendingFraction = 0;
  let percent = null; // the "37 %" of the status line

  const chart = makeChart($("#vlm-chart"), {
    x: { label: "Phase ωt [deg]", legend: "ωt [deg]", range: () => [0, 360] },
    y: [
      { scale: "N", label: "Force, both wings [N]" },
      { scale: "W", label: "Power, both wings [W]", side: 1 },
    ],
    series: [
      { label: "Lift, closed form [N]", stroke: C.blue, scale: "N", spanGaps: true },
      { label: "Lift, VLM [N]", stroke: C.blue, scale: "N", dash: [5, 3], points: true, spanGaps: true },
      { label: "Thrust, closed form [N]", stroke: C.green, scale: "N", spanGaps: true },
      { label: "Thrust, VLM [N]", stroke: C.green, scale: "N", dash: [5, 3], points: true, spanGaps: true },
      { label: "Power, closed form [W]", stroke: C.red, scale: "W", spanGaps: true },
      { label: "Power, VLM [W]", stroke: C.red, scale: "W", dash: [5, 3], points: true, spanGaps: true },
    ],
  });
  chart.set([[0, 360], ...Array(6).fill([null, null])], { emptyWhy: "Run the check to compare the two over a wingbeat." });
  emptyTable("Not run yet.");

  const inputs = LATTICE.map((f) => ({ ...f, box: $(`#vlm-${f.id}`), err: $(`#vlm-err-${f.id}`) }));
  const geometry = $("#vlm-geometry");
  for (const f of inputs) f.box.addEventListener("input", refresh);
  geometry.addEventListener("change", refresh);
  run.addEventListener("click", start);
  cancel.addEventListener("click", stop);

  /** The lattice from the controls, or null (errors shown beside the boxes). */
  function lattice() {
    let ok = true;
    const out = {};
    for (const f of inputs) {
      const v = f.box.value.trim() === "" ? NaN : Number(f.box.value);
      const bad = !Number.isInteger(v) || v < f.min || v > f.max;
      f.err.textContent = bad ? `A whole number from ${f.min} to ${f.max}.` : "";
      if (bad) f.box.setAttribute("aria-invalid", "true");
      else f.box.removeAttribute("aria-invalid");
      f.box.closest(".vfield").classList.toggle("invalid", bad);
      ok &&= !bad;
      out[f.api] = v;
    }
    out.geometry = geometry.value;
    return ok ? out : null;
  }

  const keyOf = (c, lat) => JSON.stringify([c.wingbeat, c.speed, c.rho, c.wingArea, lat]);

  /** Re-check the controls and the staleness of the shown result; say what a run costs. */
  function refresh() {
    const lat = lattice();
    const c = current;
    const cost = $("#vlm-cost");
    if (lat) {
      const steps = lat.stepsPerCycle * lat.cycles;
      cost.textContent =
        `${lat.chordwisePanels} × ${lat.spanwisePanels} = ${lat.chordwisePanels * lat.spanwisePanels} panels per wing, ${steps} time steps; ` +
        `the means are over the last cycle` +
        (lat.geometry === "exact" ? ". The exact geometry takes several seconds at the default lattice (about 7 s in Node on the project's machine)." : ".");
    } else cost.textContent = "";
    if (!job) run.disabled = !lat || !c || !!c.error;
    if (c?.error) $("#vlm-case").textContent = `Nothing to check: ${c.error}`;
    else if (c) $("#vlm-case").textContent = caseText(c);
    const stale = shown && (!c || c.error || !lat || keyOf(c, lat) !== shown.key);
    section.classList.toggle("is-stale", !!stale);
    const note = $("#vlm-stale");
    note.hidden = !stale;
    note.textContent = stale ? `Stale: the inputs have changed since this check, which is for ${caseText(shown.case, true)} Run it again to update.` : "";
  }

  function caseText(c, short = false) {
    const w = c.wingbeat;
    const what = `the level trim at v = ${fmt(c.speed)} m/s: A = ${fmt(w.aspectRatio)}, ω = ${fmt(w.omega, 3)}, ` +
      `Φ = ${fmt(w.flapAmplitude * DEG, 1)}°, κ = ${w.twistRatio}, ᾱ_g0 = ${fmt(w.meanRootTwist * DEG, 2)}°.`;
    return short ? what : `Case: ${what} (The wingbeat plots' airspeed and trim, ${c.mode} mode; tethered kinematics, no profile drag.)`;
  }

  function start() {
    const lat = lattice();
    const c = current;
    if (!lat || !c || c.error || job) return;
    job = { id: nextId++, key: keyOf(c, lat), case: c, lattice: lat, t0: performance.now() };
    window.__flaplineVlmProgress = [];
    worker ??= makeWorker();
    worker.postMessage({ id: job.id, input: { ...c.wingbeat, ...lat } });
    run.disabled = true;
    cancel.disabled = false;
    progress.value = 0;
    status.className = "vlm-status";
    // The percentage changes every frame: kept out of the live region's announcements (the bar has it).
    percent = el("span", { "aria-hidden": "true" }, "0 %");
    status.replaceChildren("Running… ", percent);
  }

  function makeWorker() {
    const w = new Worker(new URL("./vlm-worker.js", import.meta.url), { type: "module" });
    w.onmessage = ({ data }) => {
      if (data.type === "csp") {
        console.error(`Content Security Policy violation in the VLM worker: ${data.directive} blocked ${data.blocked} (${data.source})`);
        return;
      }
      if (!job || data.id !== job.id) return;
      if (data.type === "progress") onProgress(data.fraction);
      else if (data.type === "result") finish(data.result, data.ms);
      else fail(data.message);
    };
    w.onerror = (e) => {
      e.preventDefault();
      fail(`The VLM worker failed: ${e.message || "it could not load the model"}`);
      w.terminate();
      if (worker === w) worker = null;
    };
    return w;
  }

  function onProgress(f) {
    window.__flaplineVlmProgress.push(f);
    pendingFraction = f;
    // At most one DOM update per frame, however fast the slices come.
    frame ||= requestAnimationFrame(() => {
      frame = 0;
      if (!job) return;
      progress.value = pendingFraction;
      if (pendingFraction < 1) percent.textContent = `${Math.floor(100 * pendingFraction)} %`;
      else status.textContent = "Finishing (means and the steady reference)…";
    });
  }

  function done() {
    job = null;
    cancel.disabled = true;
    refresh();
  }

  function stop() {
    if (!job) return;
    worker?.terminate();
    worker = null;
    const secs = (performance.now() - job.t0) / 1000;
    done();
    progress.value = 0;
    status.className = "vlm-status";
    status.textContent = `Cancelled after ${fmt(secs, 1)} s.` + (shown ? " The results below are from the previous run." : "");
  }

  function fail(message) {
    done();
    progress.value = 0;
    status.className = "vlm-status error";
    status.textContent = `The VLM check failed: ${message}`;
  }

  function finish(result, ms) {
    const j = job;
    shown = { key: j.key, case: j.case, lattice: j.lattice, result, ms };
    progress.value = 1;
    status.className = "vlm-status";
    status.textContent = `Done in ${fmt(ms / 1000, 2)} s (${j.lattice.chordwisePanels} × ${j.lattice.spanwisePanels} panels, ` +
      `${j.lattice.stepsPerCycle} steps per cycle, ${j.lattice.cycles} cycles, ${j.lattice.geometry === "exact" ? "exact" : "small-amplitude"} geometry).`;
    draw(shown);
    done();
  }

  function draw({ case: c, result: r }) {
    // One wing in ρSv² and ρSv³ -> both wings in N and W, by the API's siScale.
    const { forceN, powerW } = c.scale;
    const force = (a) => a.map((x) => x * forceN);
    const power = (a) => a.map((x) => x * powerW);
    const h = r.history;
    // Both at the VLM's time steps: the closed form of the same case (tethered
    // kinematics, as the VLM runs it; in free mode the wingbeat chart adds the
    // body's motion).
    const phaseDeg = h.t.map((t) => t * c.wingbeat.omega * DEG);
    chart.set([phaseDeg, force(h.closedFormLift), force(h.lift), force(h.closedFormThrust), force(h.thrust),
      power(h.closedFormPower), power(h.power)], {
      hlines: [{ y: 0, scale: "N", color: C.grey, dash: [2, 2] }],
      note: `Last of the cycles marched; ωt = 0 at the bottom of the stroke. Solid: closed form; dashed with points: VLM; both at the VLM's ${h.t.length - 1} time steps per cycle. ` +
        `Model units ρSv², ρSv³ (S = one wing) converted to N and W with ρ = ${fmt(c.rho, 3)} kg/m³, v = ${fmt(c.speed)} m/s.`,
      emptyWhy: "The VLM gave no history.",
    });
    // The paper's closed form is the run's own; the corrected one is the same kinematics through the API's wingbeat.
    const corr = c.closedForms?.corrected;
    const rel = (a, b) => (finite(a) && finite(b) && b !== 0 ? (a - b) / Math.abs(b) : NaN);
    const rows = [
      ["Mean lift [N]", "lift", forceN, 4],
      ["Mean thrust [N]", "thrust", forceN, 4],
      ["Mean aerodynamic power [W]", "power", powerW, 4],
      ["Propulsion efficiency η [–]", "efficiency", 1, 3],
    ];
    const body = $("#vlm-table tbody");
    body.replaceChildren();
    const pct = (d) => (finite(d) ? `${d >= 0 ? "+" : "−"}${fmt(100 * Math.abs(d), 1)} %` : "–");
    for (const [name, key, unit, n] of rows) {
      const paper = r.closedForm[key];
      const corrected = corr ? corr[key] : NaN;
      const vlm = r.vlm[key];
      body.append(
        el("tr", {}, el("th", { scope: "row" }, name), el("td", {}, sig(unit * paper, n)), el("td", {}, sig(unit * corrected, n)),
          el("td", {}, sig(unit * vlm, n)), el("td", { class: "diff" }, pct(r.relativeDifference[key])), el("td", { class: "diff" }, pct(rel(corrected, vlm)))),
      );
    }
    const warn = r.warnings.length ? ` Closed-form validity: ${r.warnings.join("; ")}.` : "";
    $("#vlm-table-note").textContent =
      `Both wings, means over the last cycle; difference = (closed form − VLM)/|VLM|, for the paper's closed form and the corrected one ` +
      `(the same kinematics: the trim of the model selected above). η = (⟨T⟩ − T_glide)/⟨P⟩, T_glide from the same wing without flapping.${warn}`;
  }

  /** n significant digits, trailing zeros kept (3.200, not 3.2). */
  function sig(v, n) {
    if (!finite(v)) return "–";
    return Math.abs(v) >= 1e-3 && Math.abs(v) < 1e5 ? v.toPrecision(n) : v.toExponential(n - 1);
  }

  function emptyTable(text) {
    $("#vlm-table tbody").replaceChildren(el("tr", {}, el("td", { colspan: 6, class: "none" }, text)));
  }

  return {
    /** The inputs changed: the new case (the shown result may become stale). */
    update(c) {
      current = c;
      refresh();
    },
  };
}
