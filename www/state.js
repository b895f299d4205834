// The page state and its URL hash: #p=rock_pigeon&m=0.355&b=0.67&S=0.065&...
// Every value read from a hash is checked (finite, in range) before use; a
// bad one is ignored and reported in a visible note.
import { FIELD, FIELDS, rangeProblem } from "./fields.js";

export const DEFAULT_PRESET = "rock_pigeon";
export const MODES = ["tethered", "free"];
/** The aerodynamic models, as the API's `model`; "paper" is the default (not written to the hash). */
export const MODELS = ["paper", "corrected"];
/** afpt's bird types, as the API's `bird.type`. */
export const BIRD_TYPES = ["passerine", "seabird", "bat", "other"];
const NUMERIC = FIELDS.map((f) => f.id);
const KNOWN = new Set(["p", "mode", "model", "type", ...NUMERIC]);
/** The inputs written to the hash: the auto ones only when typed in. */
const SAVED = ["m", "b", "S", "fat", ...FIELDS.filter((f) => f.optional).map((f) => f.id), "f", "k", "wind"];

/** The hash of a state (only the values the page uses). */
export function encodeHash(s) {
  const q = new URLSearchParams();
  q.set("p", s.preset);
  q.set("type", s.type);
  for (const id of SAVED) if (!(FIELD[id].auto && s.auto[id])) q.set(id, String(s.values[id]));
  if (s.air === "rho") q.set("rho", String(s.values.rho));
  else q.set("alt", String(s.values.alt));
  q.set("mode", s.mode);
  if (s.model && s.model !== "paper") q.set("model", s.model);
  if (!s.vAuto) q.set("v", String(s.values.v));
  return q.toString();
}

/**
 * Parse a hash into checked values. Returns {preset, values, air, mode, model, vAuto,
 * notes}; `values` holds only the numbers that passed, `notes` says what was
 * ignored and why.
 */
export function decodeHash(hash, presetIds) {
  const text = hash.replace(/^#/, "");
  const out = { preset: null, values: {}, air: null, mode: null, model: null, type: null, vAuto: true, notes: [], given: false };
  if (!text) return out;
  out.given = true;
  let q;
  try {
    q = new URLSearchParams(text);
  } catch {
    out.notes.push("The URL hash could not be read; using the defaults.");
    return out;
  }
  for (const [key, raw] of q) {
    if (!KNOWN.has(key)) {
      out.notes.push(`Ignored unknown URL parameter “${key}”.`);
      continue;
    }
    if (key === "p") {
      if (presetIds.includes(raw) || raw === "custom") out.preset = raw;
      else out.notes.push(`Ignored p=${raw}: no such preset.`);
      continue;
    }
    if (key === "type") {
      if (BIRD_TYPES.includes(raw)) out.type = raw;
      else out.notes.push(`Ignored type=${raw}: use ${BIRD_TYPES.join(", ")}.`);
      continue;
    }
    if (key === "mode") {
      if (MODES.includes(raw)) out.mode = raw;
      else out.notes.push(`Ignored mode=${raw}: use tethered or free.`);
      continue;
    }
    if (key === "model") {
      if (MODELS.includes(raw)) out.model = raw;
      else out.notes.push(`Ignored model=${raw}: use ${MODELS.join(" or ")}.`);
      continue;
    }
    const value = raw.trim() === "" ? NaN : Number(raw);
    const problem = rangeProblem(FIELD[key], value);
    if (problem) {
      out.notes.push(`Ignored ${key}=${raw}: ${problem}.`);
      continue;
    }
    out.values[key] = value;
  }
  if ("alt" in out.values && "rho" in out.values) {
    out.notes.push("The URL gives both alt and rho; using the altitude.");
    delete out.values.rho;
  }
  if ("rho" in out.values) out.air = "rho";
  else if ("alt" in out.values) out.air = "alt";
  if ("v" in out.values) out.vAuto = false;
  return out;
}
