//! The export `trimmedWingbeat`: the level trim at one speed and its
//! wingbeat in SI units, both wings, mode-aware, with the frames a drawing
//! of the wings needs (angles in radians).

use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use super::bird::{flight_model_of, AirInput, BirdInput, ModeInput, ModelInput, StrokeInput};
use super::trim::{trim_at, TrimOutput};
use super::{from_js, js_err, to_js, whole_number};
use crate::flight::{self, Beat, BeatLoads, Mode};
use crate::wingbeat;

#[wasm_bindgen(typescript_custom_section)]
const TS_BEAT: &str = r#"
/** Input of `trimmedWingbeat`: the level trim at one speed, over one wingbeat. */
export interface TrimmedWingbeatInput {
  /** The bird. */
  bird: BirdInput;
  /** Its wingbeat. Default {}. */
  wingbeat?: StrokeInput;
  /** The air. Default sea level. */
  air?: AirInput;
  /** Airspeed of the level trim [m/s]; 0.1 to 300. */
  speed: number;
  /** Default "tethered". In free flight the wingbeat includes the body's heave and pitch response. */
  mode?: FlightMode;
  /** The aerodynamic model of the trim and the cycle means (the histories are the quasi-steady instantaneous loads); default "paper". */
  model?: AeroModel;
  /** Samples of the loads over one wingbeat; 2 to 10000. Default 64. */
  samples?: number;
  /** Frames of the wing's and the body's motion over one wingbeat, for a drawing; 0 to 10000. Default 0. */
  frames?: number;
}

/** Loads of both wings over one wingbeat, at t_k = k·period/samples. */
export interface TrimmedWingbeatHistory {
  /** Time since the bottom of the stroke [s]. */
  time: number[];
  /** Phase ωt, 0 at the bottom of the stroke (ϕ = ϕ̄ + Φ cos ωt) [rad]. */
  phase: number[];
  /** Lift of both wings [N]. */
  lift: number[];
  /** Thrust of both wings [N]. */
  thrust: number[];
  /** Aerodynamic power of both wings [W]. */
  power: number[];
}

/** Exact cycle means of both wings. */
export interface TrimmedWingbeatMeans {
  /** Mean lift [N]: the weight. */
  lift: number;
  /** Mean thrust [N]: the trim's drag. */
  thrust: number;
  /** Mean power [W]: the trim's power required. */
  power: number;
}

/** The right wing and the body at ωt = 2πk/frames. The wing's state has the fields and units of WingStateInput, so `{ aspectRatio, rootTwist: f.rootTwist[k], … }` is an input of `wingLoads` and `spanwise`. */
export interface WingbeatFrames {
  /** Phase ωt, 0 at the bottom of the stroke [rad]. */
  phase: number[];
  /** Root twist α_g0 [rad]. */
  rootTwist: number[];
  /** Twist gradient α_g1 = ᾱ_g1 − κϕ' [rad per semi-span]. */
  twistGradient: number[];
  /** Body pitch τ about its mean, positive nose up [rad]; 0 when tethered. */
  pitch: number[];
  /** Flap angle ϕ, positive tip down [rad]. */
  flapAngle: number[];
  /** Flap rate ϕ' in units of v/s, positive tip moving down [-]. */
  flapRate: number[];
  /** Heave rate h' of the wing root in units of v, positive up [-]; 0 when tethered. */
  heaveRate: number[];
  /** Sweep λ, positive aft [rad]. */
  sweep: number[];
  /** Heave of the centre of mass about its mean, positive up [m]; 0 when tethered. */
  heave: number[];
  /** Eq. 4.4: α0 = α_g0 + τ − h' [rad]. */
  alpha0: number[];
  /** Eq. 4.5: α1 = α_g1 + ϕ' [rad per semi-span]. */
  alpha1: number[];
}

/** The level trim at one speed and its wingbeat as flown in the mode, both wings, SI units. */
export interface TrimmedWingbeat {
  /** The level trim. */
  trim: TrimResult;
  /** The mode flown. */
  mode: FlightMode;
  /** Weight m·g [N]. */
  weight: number;
  /** Wingbeat period 1/f [s]. */
  period: number;
  /** Heave amplitude of the centre of mass [m]; 0 when tethered. */
  heaveAmplitude: number;
  /** Pitch amplitude of the body [rad]; 0 when tethered. */
  pitchAmplitude: number;
  /** Exact cycle means. */
  mean: TrimmedWingbeatMeans;
  /** Loads over the wingbeat. */
  history: TrimmedWingbeatHistory;
  /** The motion over the wingbeat (empty unless frames > 0). */
  frames: WingbeatFrames;
  /** The trim's warnings and those of the wingbeat as flown. */
  warnings: string[];
}
"#;

#[derive(Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct BeatInput {
    bird: BirdInput,
    #[serde(default)]
    wingbeat: StrokeInput,
    #[serde(default)]
    air: AirInput,
    speed: f64,
    #[serde(default)]
    mode: ModeInput,
    #[serde(default)]
    model: ModelInput,
    samples: Option<f64>,
    frames: Option<f64>,
}

#[derive(Debug, Serialize)]
#[serde(rename_all = "camelCase")]
struct HistoryOutput {
    time: Vec<f64>,
    phase: Vec<f64>,
    lift: Vec<f64>,
    thrust: Vec<f64>,
    power: Vec<f64>,
}

#[derive(Debug, Serialize)]
#[serde(rename_all = "camelCase")]
struct MeansOutput {
    lift: f64,
    thrust: f64,
    power: f64,
}

#[derive(Debug, Serialize, Default)]
#[serde(rename_all = "camelCase")]
struct FramesOutput {
    phase: Vec<f64>,
    root_twist: Vec<f64>,
    twist_gradient: Vec<f64>,
    pitch: Vec<f64>,
    flap_angle: Vec<f64>,
    flap_rate: Vec<f64>,
    heave_rate: Vec<f64>,
    sweep: Vec<f64>,
    heave: Vec<f64>,
    alpha0: Vec<f64>,
    alpha1: Vec<f64>,
}

impl FramesOutput {
    fn new(b: &Beat) -> FramesOutput {
        let mut o = FramesOutput::default();
        for f in &b.frames {
            let s = &f.state;
            o.phase.push(f.phase);
            o.root_twist.push(s.root_twist);
            o.twist_gradient.push(s.twist_gradient);
            o.pitch.push(s.pitch);
            o.flap_angle.push(s.flap_angle);
            o.flap_rate.push(s.flap_rate);
            o.heave_rate.push(s.heave_rate);
            o.sweep.push(s.sweep);
            o.heave.push(f.heave);
            o.alpha0.push(s.alpha0());
            o.alpha1.push(s.alpha1());
        }
        o
    }
}

#[derive(Debug, Serialize)]
#[serde(rename_all = "camelCase")]
struct BeatOutput {
    trim: TrimOutput,
    mode: &'static str,
    weight: f64,
    period: f64,
    heave_amplitude: f64,
    pitch_amplitude: f64,
    mean: MeansOutput,
    history: HistoryOutput,
    frames: FramesOutput,
    warnings: Vec<String>,
}

/// The level trim at one speed and its wingbeat as flown, in SI units. A
/// trim whose wingbeat `wingbeat` would refuse (at low speed a mean root
/// angle past π/2) is a `noTrim` error on `speed`.
#[wasm_bindgen(js_name = trimmedWingbeat, unchecked_return_type = "TrimmedWingbeat")]
pub fn trimmed_wingbeat(
    #[wasm_bindgen(unchecked_param_type = "TrimmedWingbeatInput")] input: JsValue,
) -> Result<JsValue, JsError> {
    let i: BeatInput = from_js("trimmedWingbeat(input)", input)?;
    let samples = whole_number("samples", i.samples.unwrap_or(64.0), 2.0, 10000.0)?;
    let frames = whole_number("frames", i.frames.unwrap_or(0.0), 0.0, 10000.0)?;
    let f = flight_model_of(&i.bird, &i.wingbeat, &i.air, i.mode, i.model).map_err(js_err)?;
    let t = trim_at(&f, i.speed, 0.0).map_err(js_err)?;
    let b = f.beat(&t, samples, frames).map_err(js_err)?;
    let mut warnings = flight::trim_warnings(&f, &t).texts();
    for w in wingbeat::validity_warnings(f.wing(), &b.kinematics, &b.cycle).texts() {
        if !warnings.contains(&w) {
            warnings.push(w);
        }
    }
    let per = |g: fn(&BeatLoads) -> f64| b.loads.iter().map(g).collect();
    to_js(&BeatOutput {
        mode: match f.mode() {
            Mode::Tethered => "tethered",
            Mode::Free => "free",
        },
        weight: b.weight,
        period: b.period,
        heave_amplitude: b.heave_amplitude,
        pitch_amplitude: b.pitch_amplitude,
        mean: MeansOutput {
            lift: b.mean.lift,
            thrust: b.mean.thrust,
            power: b.mean.power,
        },
        history: HistoryOutput {
            lift: per(|l| l.lift),
            thrust: per(|l| l.thrust),
            power: per(|l| l.power),
            time: b.time.clone(),
            phase: b.phase.clone(),
        },
        frames: FramesOutput::new(&b),
        trim: TrimOutput::new(&f, &t),
        warnings,
    })
}
