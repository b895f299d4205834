// The page's inputs: each field's number box, slider, auto box and reset
// button, the preset and bird-type pickers, the defaults the API resolves
// (shown in the boxes and tooltips), the air and the mode.
import { FIELDS, FIELD, toSlider, fromSlider, sliderAttrs, boxText, specText } from "./fields.js";
import { el, fmtSig, finite } from "./util.js";
import { BIRD_TYPES } from "./state.js";

const $ = (sel) => document.querySelector(sel);

/** The inputs that default to the API's resolved value: all ticked auto. */
export function autoDefaults() {
  return Object.fromEntries(FIELDS.filter((f) => f.auto).map((f) => [f.id, true]));
}

/**
 * The controls over the page `state` and the `ui` elements: `fl` is the
 * package, `PRESETS` the presets and `PRESET` the same by id, `update(trigger)` recomputes and
 * `fieldError(id, message)` shows an error beside a box.
 */
export function makeControls({ fl, PRESETS, PRESET, state, ui, update, fieldError }) {

  function buildField(f) {
    const row = el("div", { class: "field", id: `field-${f.id}` });
    const label = el("label", { for: `in-${f.id}` }, f.label + " ", el("span", { class: "unit" }, `[${f.unit}]`));
    const slider = el("input", { type: "range", id: `sl-${f.id}`, ...sliderAttrs(f), "aria-label": `${f.label} [${f.unit}], slider` });
    const box = el("input", {
      type: "number", id: `in-${f.id}`, step: f.slider.log ? "any" : f.slider.step, min: f.min, max: f.max, inputmode: "decimal",
      "aria-describedby": `err-${f.id} warn-${f.id}`,
    });
    const controls = el("div", { class: "controls" }, slider, box);
    let reset = null;
    if ((f.optional && !f.auto) || f.id === "f") {
      const what = f.id === "f" ? "Pennycuick's (1996) prediction" : "its default";
      reset = el("button", { type: "button", class: "reset", id: `reset-${f.id}`, "aria-label": `Reset ${f.label} to ${what}`, title: `Reset to ${what}` }, "↺");
      controls.append(reset);
    }
    if (f.auto) {
      const auto = el("input", { type: "checkbox", id: `${f.id}-auto`, checked: "" });
      controls.append(el("label", { class: "auto", for: `${f.id}-auto` }, auto, ` auto (${f.auto.label})`));
      auto.addEventListener("change", () => {
        state.auto[f.id] = auto.checked;
        update(`${f.id}-auto`);
      });
    }
    if (f.id === "v") {
      const auto = el("input", { type: "checkbox", id: "v-auto", checked: "" });
      controls.append(el("label", { class: "auto", for: "v-auto" }, auto, " auto (best climb)"));
      auto.addEventListener("change", () => {
        state.vAuto = auto.checked;
        update("v-auto");
      });
    }
    const err = el("p", { class: "field-error", id: `err-${f.id}`, "aria-live": "polite" });
    const warn = el("p", { class: "field-warn", id: `warn-${f.id}` });
    row.append(label, controls, err, warn);
    $(`#fields-${f.group}`).append(row);
    ui[f.id] = { row, box, slider, err, warn, reset };

    slider.addEventListener("input", () => {
      const v = fromSlider(f, slider.value);
      box.value = boxText(v);
      setValue(f.id, v);
    });
    box.addEventListener("input", () => {
      const v = box.value.trim() === "" ? NaN : Number(box.value);
      if (finite(v)) slider.value = toSlider(f, v);
      setValue(f.id, v);
    });
    reset?.addEventListener("click", () => resetField(f.id));
  }

  function setValue(id, v) {
    state.values[id] = v;
    if (FIELD[id].auto) setAuto(id, false);
    if (id === "v") {
      state.vAuto = false;
      $("#v-auto").checked = false;
    }
    if (["m", "b", "S", "f"].includes(id)) syncPresetSelect();
    update(id);
  }

  function setAuto(id, on) {
    state.auto[id] = on;
    const box = document.getElementById(`${id}-auto`);
    if (box) box.checked = on;
  }

  /** Show a value in its box and slider (programmatic changes). */
  function show(id, v) {
    state.values[id] = v;
    ui[id].box.value = boxText(v);
    ui[id].slider.value = toSlider(FIELD[id], v);
  }

  function birdInput(v = state.values) {
    const bird = { massKg: v.m, wingSpanM: v.b, wingAreaM2: v.S, type: state.type, fatMassKg: v.fat };
    // Every input with a default is sent as shown, except those left on auto.
    for (const f of FIELDS) if (f.optional && !(f.auto && state.auto[f.id])) bird[f.optional] = v[f.id];
    return bird;
  }
  const airInput = () => (state.air === "rho" ? { densityKgM3: state.values.rho } : { altitudeM: state.values.alt });

  function defaultsFor(m, b, S, f = state.values.f) {
    return fl.resolveBird({ massKg: m, wingSpanM: b, wingAreaM2: S, type: state.type }, finite(f) ? { frequencyHz: f } : undefined);
  }

  function setType(type) {
    state.type = type;
    $("#bird-type").value = type;
  }

  function applyPreset(id) {
    const p = PRESET[id];
    state.preset = id;
    setType(p.type);
    for (const [k, v] of [["m", p.massKg], ["b", p.wingSpanM], ["S", p.wingAreaM2], ["f", p.frequencyHz], ["fat", FIELD.fat.spec.default]]) show(k, v);
    const d = defaultsFor(p.massKg, p.wingSpanM, p.wingAreaM2, p.frequencyHz);
    state.auto = autoDefaults();
    for (const f of FIELDS) if (f.optional) showDefault(f, d);
    for (const f of FIELDS) if (f.auto) setAuto(f.id, true);
  }

  /** Show the resolved default of an input (an auto one without a number is left blank). */
  function showDefault(f, resolved) {
    const v = resolved[f.optional];
    if (finite(v)) show(f.id, v);
    else {
      state.values[f.id] = null;
      ui[f.id].box.value = "";
      ui[f.id].box.placeholder = f.auto?.label ?? "";
    }
  }

  /** The auto inputs follow the bird: show what the API resolved. */
  function showAutoValues(resolved) {
    for (const f of FIELDS) if (f.auto && state.auto[f.id]) showDefault(f, resolved);
  }

  function resetField(id) {
    try {
      if (id === "f") {
        // Pennycuick's (1996) frequency depends on the bird and the air, not on the speed.
        const r = fl.trim({ bird: birdInput(), air: airInput(), speed: 10, mode: "tethered" });
        show("f", r.frequencyHz);
      } else {
        const { m, b, S } = state.values;
        showDefault(FIELD[id], defaultsFor(m, b, S));
      }
    } catch (e) {
      fieldError(id, `Cannot compute the default: ${e.message}`);
      return;
    }
    syncPresetSelect();
    update(`reset-${id}`);
  }

  function syncPresetSelect() {
    const p = PRESET[state.preset];
    const v = state.values;
    const same = p && v.m === p.massKg && v.b === p.wingSpanM && v.S === p.wingAreaM2 && Math.abs(v.f - p.frequencyHz) < 5e-4 * p.frequencyHz && state.type === p.type;
    $("#preset").value = same ? state.preset : "custom";
  }

  function buildTypeSelect() {
    const sel = $("#bird-type");
    for (const t of BIRD_TYPES) sel.append(el("option", { value: t }, t));
    sel.title = "afpt's four bird types. The type selects the body frontal-area and the basal-metabolic-rate allometries (both of the empty mass).";
    sel.addEventListener("change", () => {
      state.type = sel.value;
      syncPresetSelect();
      update("type");
    });
  }

  function buildPresetSelect() {
    const sel = $("#preset");
    for (const p of PRESETS) sel.append(el("option", { value: p.id }, `${p.name} (${p.species})`));
    sel.append(el("option", { value: "custom" }, "Custom bird"));
    sel.addEventListener("change", () => {
      if (sel.value === "custom") return;
      applyPreset(sel.value);
      update("preset");
    });
  }

  function updateTooltips(resolved) {
    const p = PRESET[state.preset];
    const src = p ? `${p.name}: ${p.morphologySource}` : "";
    // What the spec says (range, default, source), then what the page adds.
    const extra = {
      m: p ? `Preset ${p.name}: ${p.massKg} kg. Source: ${src}` : "Custom mass.",
      b: p ? `Preset ${p.name}: ${p.wingSpanM} m. Source: ${src}` : "Custom span.",
      S: p ? `Preset ${p.name}: ${p.wingAreaM2} m² (both wings). Source: ${src}` : "Custom area.",
      cdb: resolved ? `Acts on the body frontal area, ${fmtSig(resolved.bodyFrontalAreaM2, 3)} m² here.` : "",
      cd0: "On the area of both wings. Untick auto and type a number for a constant c_d0.",
      kp: "C_L is the mean lift coefficient of both wings.",
      clmax: "The largest |c_l| over span and wingbeat must stay below it (stall limit, the paper's criterion).",
      P: resolved ? `${fmtSig(resolved.powerAvailableW, 4)} W for this bird at ${fmtSig(resolved.frequencyHz, 4)} Hz.` : "",
      mf: "Sets the muscle volume of the power-available model.",
      eta: "Chemical power P_chem = R·(P/η + BMR).",
      resp: "The extra cost of breathing and circulation in P_chem = R·(P/η + BMR).",
      bmr: resolved ? `${fmtSig(resolved.basalMetabolicRateW, 3)} W for this bird.` : "",
      fat: "The fat is part of the mass; the empty mass is the rest.",
      wind: "Used by the range panel only.",
      f: (p ? `Preset ${p.name}: ${fmtSig(p.frequencyHz, 4)} Hz, ${p.frequencyMeasured ? "measured" : "predicted"}. Source: ${p.frequencySource}. ` : "") +
        "↺ sets Pennycuick's prediction for the current bird and air.",
      k: "κ = 0 is the paper's rigid wing; κ = 1 would cancel the flapping angle-of-attack gradient.",
      v: "Airspeed of the wingbeat, spanwise and schematic views. Auto: the best-climb speed.",
    };
    const tip = Object.fromEntries(FIELDS.map((f) => [f.id, `${specText(f)} ${extra[f.id] ?? ""}`.trim()]));
    for (const [id, t] of Object.entries(tip)) {
      if (ui[id].row.title === t) continue;
      ui[id].row.title = t;
      ui[id].box.title = t;
      ui[id].slider.title = t;
    }
    const ps = $("#preset-source");
    ps.textContent = p
      ? `Mass, span, area: ${p.morphologySource} Frequency: ${p.frequencySource}`
      : "Custom bird: mass, span, area or frequency differ from the preset.";
  }

  function setAir(kind) {
    state.air = kind;
    for (const r of document.querySelectorAll('input[name="air"]')) r.checked = r.value === kind;
    ui.alt.row.hidden = kind !== "alt";
    ui.rho.row.hidden = kind !== "rho";
  }
  function setMode(mode) {
    state.mode = mode;
    for (const r of document.querySelectorAll('input[name="mode"]')) r.checked = r.value === mode;
  }
  function setModel(model) {
    state.model = model;
    for (const r of document.querySelectorAll('input[name="model"]')) r.checked = r.value === model;
  }

  return { buildField, setValue, setAuto, show, birdInput, defaultsFor, setType, applyPreset, showDefault, showAutoValues, resetField, syncPresetSelect, buildTypeSelect, buildPresetSelect, updateTooltips, setAir, setMode, setModel, airInput };
}
