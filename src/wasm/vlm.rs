//! `vlmWingbeat`: the closed-form wingbeat checked against the unsteady
//! vortex-lattice method, for the same input.

use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use super::fail::{Fail, Value};
use super::tree::Tree;
use super::{from_tree, to_js, whole_number, WingbeatInput};
use crate::kinematics::WingState;
use crate::lifting_line::Wing;
use crate::vlm::{self, Geometry, VlmConfig, VlmResult};
use crate::wingbeat::{self, Kinematics};

#[wasm_bindgen(typescript_custom_section)]
const TS_VLM: &str = r#"
/** The input of `wingbeat`, plus the lattice. */
export interface VlmWingbeatInput extends WingbeatInput {
  /** Panels along the chord; 1 to 64. Default 8. */
  chordwisePanels?: number;
  /** Panels along the span of one wing (cosine spaced); 1 to 200. Default 40. */
  spanwisePanels?: number;
  /** Time steps per cycle; 4 to 400. Default 40. */
  stepsPerCycle?: number;
  /** Cycles to march (means are over the last); 1 to 20. Default 4. */
  cycles?: number;
  /** "smallAmplitude" (planar influences, exact normals and velocities; one LU; fast) or "exact" (mesh moved with the exact rotations every step; slow). Default "smallAmplitude". */
  geometry?: "smallAmplitude" | "exact";
}

/** Means of one wing over the last cycle. */
export interface VlmMeans {
  /** Lift [ρSv²]. */
  lift: number;
  /** Thrust [ρSv²]. */
  thrust: number;
  /** Power [ρSv³]. */
  power: number;
  /** Rolling moment about the root [ρSv²s]. */
  rollMoment: number;
  /** η = (⟨T⟩ − T_glide)/⟨P⟩ [-]; null if no power is spent. */
  efficiency: number | null;
}

/** Loads over the last cycle, VLM and closed form at the same times. */
export interface VlmHistory {
  /** Time since the start of the last cycle [s/v]. */
  t: number[];
  /** VLM lift [ρSv²]. */
  lift: number[];
  /** VLM thrust [ρSv²]. */
  thrust: number[];
  /** VLM power [ρSv³]. */
  power: number[];
  /** Closed-form lift [ρSv²]. */
  closedFormLift: number[];
  /** Closed-form thrust [ρSv²]. */
  closedFormThrust: number[];
  /** Closed-form power [ρSv³]. */
  closedFormPower: number[];
}

/** The closed form against the VLM for one wingbeat. */
export interface VlmComparison {
  /** VLM means. */
  vlm: VlmMeans;
  /** Closed-form means. */
  closedForm: VlmMeans;
  /** (closed form − VLM)/|VLM| of lift, thrust, power and efficiency [-]; null where the VLM value is zero or missing. */
  relativeDifference: { lift: number | null; thrust: number | null; power: number | null; efficiency: number | null };
  /** Histories over the last cycle. */
  history: VlmHistory;
  /** Validity warnings of the wingbeat (closed form). */
  warnings: string[];
}
"#;

/// The VLM fields of `vlmWingbeat`; the rest is a `wingbeat` input.
const VLM_KEYS: [&str; 5] = [
    "chordwisePanels",
    "spanwisePanels",
    "stepsPerCycle",
    "cycles",
    "geometry",
];

#[derive(Debug, Deserialize, Default)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct VlmOptions {
    chordwise_panels: Option<f64>,
    spanwise_panels: Option<f64>,
    steps_per_cycle: Option<f64>,
    cycles: Option<f64>,
    #[serde(default)]
    geometry: GeometryInput,
}

#[derive(Debug, Deserialize, Default, Clone, Copy)]
#[serde(rename_all = "camelCase")]
enum GeometryInput {
    #[default]
    SmallAmplitude,
    Exact,
}

#[derive(Debug, Serialize)]
#[serde(rename_all = "camelCase")]
struct Means {
    lift: f64,
    thrust: f64,
    power: f64,
    roll_moment: f64,
    efficiency: Option<f64>,
}

#[derive(Debug, Serialize)]
#[serde(rename_all = "camelCase")]
struct Differences {
    lift: Option<f64>,
    thrust: Option<f64>,
    power: Option<f64>,
    efficiency: Option<f64>,
}

#[derive(Debug, Serialize, Default)]
#[serde(rename_all = "camelCase")]
struct History {
    t: Vec<f64>,
    lift: Vec<f64>,
    thrust: Vec<f64>,
    power: Vec<f64>,
    closed_form_lift: Vec<f64>,
    closed_form_thrust: Vec<f64>,
    closed_form_power: Vec<f64>,
}

#[derive(Debug, Serialize)]
#[serde(rename_all = "camelCase")]
struct Comparison {
    vlm: Means,
    closed_form: Means,
    relative_difference: Differences,
    history: History,
    warnings: Vec<String>,
}

/// Read the lattice options, each a whole number in its documented range.
fn config(aspect_ratio: f64, omega: f64, o: &VlmOptions) -> Result<VlmConfig, JsError> {
    let pick = |field: &str, v: Option<f64>, default: f64, max: usize, min: f64| {
        whole_number(field, v.unwrap_or(default), min, max as f64)
    };
    Ok(VlmConfig {
        aspect_ratio,
        chordwise_panels: pick(
            "chordwisePanels",
            o.chordwise_panels,
            8.0,
            vlm::MAX_CHORDWISE,
            1.0,
        )?,
        spanwise_panels: pick(
            "spanwisePanels",
            o.spanwise_panels,
            40.0,
            vlm::MAX_SPANWISE,
            1.0,
        )?,
        steps_per_cycle: pick(
            "stepsPerCycle",
            o.steps_per_cycle,
            40.0,
            vlm::MAX_STEPS_PER_CYCLE,
            4.0,
        )?,
        cycles: pick("cycles", o.cycles, 4.0, vlm::MAX_CYCLES, 1.0)?,
        omega,
        geometry: match o.geometry {
            GeometryInput::SmallAmplitude => Geometry::SmallAmplitude,
            GeometryInput::Exact => Geometry::Exact,
        },
        ..Default::default()
    })
}

/// Efficiency (⟨T⟩ − T_glide)/⟨P⟩, None without power.
fn efficiency(thrust: f64, glide_thrust: f64, power: f64) -> Option<f64> {
    (power > 1e-300).then(|| (thrust - glide_thrust) / power)
}

fn relative(closed: f64, reference: f64) -> Option<f64> {
    (reference != 0.0).then(|| (closed - reference) / reference.abs())
}

/// A VLM check that runs in slices, so that a Web Worker can report
/// progress between them: `new VlmRun(input)`, then `advance(steps)` until
/// it returns 1, then `result()`.
#[wasm_bindgen]
pub struct VlmRun {
    wing: Wing,
    kin: Kinematics,
    cycle: wingbeat::Cycle,
    config: VlmConfig,
    run: Option<vlm::Run>,
}

fn vlm_err(e: vlm::VlmError) -> JsError {
    use vlm::VlmError as E;
    let f = match &e {
        E::OutOfRange {
            field,
            value,
            min,
            max,
        } => Fail::new("range", *field, e.to_string())
            .range(*min, *max)
            .value(Value::Num(*value)),
        E::TooLarge { .. } => Fail::new("memory", "", e.to_string()),
        E::Unfinished { .. } => Fail::new("state", "", e.to_string()),
        E::BadMotion { .. } | E::Singular { .. } => Fail::new("internal", "", e.to_string()),
    };
    f.into_js()
}

/// A VlmRun used after it gave its result.
fn used_up() -> JsError {
    Fail::new("state", "", "this VlmRun has already given its result").into_js()
}

#[wasm_bindgen]
impl VlmRun {
    /// Validate the input and prepare the lattice (no step taken yet).
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "VlmWingbeatInput")] input: JsValue,
    ) -> Result<VlmRun, JsError> {
        let what = "vlmWingbeat(input)";
        let tree: Tree = super::read_tree(what, input)?;
        let (lattice, rest) = tree.split_keys(&VLM_KEYS);
        let opts: VlmOptions = from_tree(what, lattice)?;
        let i: WingbeatInput = from_tree(what, rest)?;
        let (wing, beat, kin) = i.core()?;
        if beat.omega <= 0.0 {
            return Err(Fail::new(
                "range",
                "omega",
                "omega = 0: the VLM check needs a flapping wing (omega > 0)",
            )
            .value(Value::Num(0.0))
            .into_js());
        }
        let config = config(wing.aspect_ratio(), beat.omega, &opts)?;
        let cycle = crate::corrections::analyse(&wing, &kin, i.model());
        let run = vlm::Run::new(&config, Box::new(move |t: f64| (kin.state_at(t), 0.0)))
            .map_err(vlm_err)?;
        Ok(VlmRun {
            wing,
            kin,
            cycle,
            config,
            run: Some(run),
        })
    }

    /// Take up to `steps` time steps; returns the fraction done, 0 to 1.
    pub fn advance(&mut self, steps: f64) -> Result<f64, JsError> {
        let n = whole_number("steps", steps, 0.0, 1e9)?;
        match self.run.as_mut() {
            Some(r) => r.advance(n).map_err(vlm_err),
            None => Err(used_up()),
        }
    }

    /// The comparison, once `advance` has returned 1 (once only).
    #[wasm_bindgen(unchecked_return_type = "VlmComparison")]
    pub fn result(&mut self) -> Result<JsValue, JsError> {
        let run = self.run.take().ok_or_else(used_up)?;
        if !run.is_done() {
            let (done, total) = run.steps();
            self.run = Some(run);
            return Err(Fail::new(
                "state",
                "",
                format!(
                    "the VLM run is not finished ({done} of {total} steps): call advance() until it returns 1"
                ),
            )
            .into_js());
        }
        let result = run.finish().map_err(vlm_err)?;
        to_js(&self.compare(&result)?)
    }
}

impl VlmRun {
    /// The closed form against the finished run.
    fn compare(&self, run: &VlmResult) -> Result<Comparison, JsError> {
        let cycle = &self.cycle;
        // The same wing without flapping, at the mean angles and pitch.
        let pitch = self.kin.pitch.mean;
        let mean_state = WingState {
            root_twist: cycle.mean_alpha.0 - pitch,
            twist_gradient: cycle.mean_alpha.1,
            pitch,
            ..Default::default()
        };
        let steady_cfg = VlmConfig {
            omega: 0.0,
            ..self.config
        };
        let steady = vlm::solve(&steady_cfg, &move |_t: f64| (mean_state, 0.0)).map_err(vlm_err)?;
        // Near-field thrust (minus the induced drag) of the steady run, from
        // the same force evaluation as the flapping run, as in
        // tests/vlm_validation.rs; the Trefftz drag is 0.4–0.9 % larger.
        let glide = steady.mean.thrust;
        let m = &run.mean;
        let vlm_means = Means {
            lift: m.lift,
            thrust: m.thrust,
            power: m.power,
            roll_moment: m.roll_moment,
            efficiency: efficiency(m.thrust, glide, m.power),
        };
        let c = &cycle.mean;
        let closed = Means {
            lift: c.lift,
            thrust: c.thrust,
            power: c.power,
            roll_moment: c.roll_moment,
            efficiency: cycle.efficiency,
        };
        Ok(Comparison {
            relative_difference: Differences {
                lift: relative(closed.lift, vlm_means.lift),
                thrust: relative(closed.thrust, vlm_means.thrust),
                power: relative(closed.power, vlm_means.power),
                efficiency: match (closed.efficiency, vlm_means.efficiency) {
                    (Some(a), Some(b)) => relative(a, b),
                    _ => None,
                },
            },
            history: last_cycle(&self.wing, &self.kin, run),
            warnings: wingbeat::validity_warnings(&self.wing, &self.kin, cycle).texts(),
            vlm: vlm_means,
            closed_form: closed,
        })
    }
}

/// The closed form against the unsteady VLM for one standard wingbeat, in
/// one call (a [`VlmRun`] advanced to the end).
#[wasm_bindgen(js_name = vlmWingbeat, unchecked_return_type = "VlmComparison")]
pub fn vlm_wingbeat(
    #[wasm_bindgen(unchecked_param_type = "VlmWingbeatInput")] input: JsValue,
) -> Result<JsValue, JsError> {
    let mut run = VlmRun::new(input)?;
    run.advance(1e9)?;
    run.result()
}

/// The samples of the averaging window, with the closed form at the same times.
fn last_cycle(wing: &Wing, kin: &Kinematics, run: &VlmResult) -> History {
    let (start, end) = run.window;
    let mut h = History::default();
    let r = &run.history;
    for k in 0..r.t.len() {
        let t = r.t[k];
        if t < start - 1e-12 || t > end + 1e-12 {
            continue;
        }
        let l = wing.loads(&kin.state_at(t));
        h.t.push(t - start);
        h.lift.push(r.lift[k]);
        h.thrust.push(r.thrust[k]);
        h.power.push(r.power[k]);
        h.closed_form_lift.push(l.lift);
        h.closed_form_thrust.push(l.thrust);
        h.closed_form_power.push(l.power);
    }
    h
}
