//! The exports `trim` and `compareModes`: one speed (SI units; angles in
//! radians).

use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use super::bird::{flight_model_of, AirInput, BirdInput, ModeInput, ModelInput, StrokeInput};
use super::{from_js, js_err, to_js};
use crate::error::Error;
use crate::flight::{self, Flight, Mode, Trim};
use crate::spec;

#[wasm_bindgen(typescript_custom_section)]
const TS_TRIM: &str = r#"
/** Input of `trim`. */
export interface TrimInput {
  /** The bird. */
  bird: BirdInput;
  /** Its wingbeat. Default {}. */
  wingbeat?: StrokeInput;
  /** The air. Default sea level. */
  air?: AirInput;
  /** Airspeed [m/s]; 0.1 to 300. */
  speed: number;
  /** Flight-path angle γ, positive climbing [rad]; −1.4 to 1.4. Default 0. */
  climbAngle?: number;
  /** Default "tethered". */
  mode?: FlightMode;
  /** The aerodynamic model; default "paper". */
  model?: AeroModel;
}

/** A trimmed flight state. */
export interface TrimResult {
  /** Airspeed [m/s]. */
  speed: number;
  /** Power required by both wings [W]. */
  powerRequired: number;
  /** Power available [W]. */
  powerAvailable: number;
  /** Flap amplitude Φ [rad]. */
  flapAmplitude: number;
  /** Mean root angle ᾱ_g0 [rad]. */
  rootAngle: number;
  /** Largest section |c_l| over span and cycle [-]. */
  maxSectionLift: number;
  /** η = (⟨T⟩ − T_glide)/⟨P⟩ [-]; null without flapping. */
  efficiency: number | null;
  /** ⟨T⟩/⟨P⟩ [-]; null without flapping. */
  efficiencyClassic: number | null;
  /** Dimensionless frequency ω = 2πfs/v [-]. */
  omega: number;
  /** Wingbeat frequency used [Hz]. */
  frequencyHz: number;
  /** Aspect ratio [-]. */
  aspectRatio: number;
  /** Parasite drag, body and wing profile [N]. */
  drag: number;
  /** Validity, stall and power warnings. */
  warnings: string[];
}

/** Input of `compareModes`: one speed, both modes. */
export interface CompareModesInput {
  /** The bird. */
  bird: BirdInput;
  /** Its wingbeat. Default {}. */
  wingbeat?: StrokeInput;
  /** The air. Default sea level. */
  air?: AirInput;
  /** Airspeed [m/s]. */
  speed: number;
  /** Flight-path angle [rad]. Default 0. */
  climbAngle?: number;
  /** The aerodynamic model; default "paper". */
  model?: AeroModel;
}

/** Tethered and free flight at one speed, and how they differ. */
export interface ModeComparison {
  /** Body held fixed. */
  tethered: TrimResult;
  /** Body free to heave and pitch. */
  free: TrimResult;
  /** (free − tethered)/tethered power required [-]. */
  powerDifference: number;
  /** (free − tethered)/tethered flap amplitude [-]. */
  flapAmplitudeDifference: number;
  /** free − tethered largest section |c_l| [-]. */
  maxSectionLiftDifference: number;
}
"#;

#[derive(Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct TrimOutput {
    speed: f64,
    power_required: f64,
    power_available: f64,
    flap_amplitude: f64,
    root_angle: f64,
    max_section_lift: f64,
    efficiency: Option<f64>,
    efficiency_classic: Option<f64>,
    omega: f64,
    frequency_hz: f64,
    aspect_ratio: f64,
    drag: f64,
    warnings: Vec<String>,
}

impl TrimOutput {
    pub(super) fn new(f: &Flight, t: &Trim) -> TrimOutput {
        TrimOutput {
            speed: t.speed,
            power_required: t.power_required,
            power_available: f.bird().power_available_w,
            flap_amplitude: t.flap_amplitude,
            root_angle: t.root_angle,
            max_section_lift: t.max_section_lift,
            efficiency: t.efficiency,
            efficiency_classic: t.efficiency_classic,
            omega: t.omega,
            frequency_hz: f.stroke().frequency_hz,
            aspect_ratio: f.wing().aspect_ratio(),
            drag: t.drag,
            warnings: flight::trim_warnings(f, t).texts(),
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct TrimInput {
    bird: BirdInput,
    #[serde(default)]
    wingbeat: StrokeInput,
    #[serde(default)]
    air: AirInput,
    speed: f64,
    #[serde(default)]
    climb_angle: f64,
    #[serde(default)]
    mode: ModeInput,
    #[serde(default)]
    model: ModelInput,
}

/// Trim one wing state, or say why none exists.
pub(super) fn trim_at(f: &Flight, speed: f64, climb_angle: f64) -> Result<Trim, Error> {
    spec::SPEED.check(speed)?;
    spec::CLIMB_ANGLE.check(climb_angle)?;
    f.trim(speed, climb_angle).map_err(|why| Error::NoTrim {
        field: "speed".into(),
        message: why.explain(speed, climb_angle),
    })
}

/// Trim a bird at one speed and climb angle.
#[wasm_bindgen(unchecked_return_type = "TrimResult")]
pub fn trim(
    #[wasm_bindgen(unchecked_param_type = "TrimInput")] input: JsValue,
) -> Result<JsValue, JsError> {
    let i: TrimInput = from_js("trim(input)", input)?;
    let f = flight_model_of(&i.bird, &i.wingbeat, &i.air, i.mode, i.model).map_err(js_err)?;
    let t = trim_at(&f, i.speed, i.climb_angle).map_err(js_err)?;
    to_js(&TrimOutput::new(&f, &t))
}

#[derive(Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct CompareInput {
    bird: BirdInput,
    #[serde(default)]
    wingbeat: StrokeInput,
    #[serde(default)]
    air: AirInput,
    speed: f64,
    #[serde(default)]
    climb_angle: f64,
    #[serde(default)]
    model: ModelInput,
}

#[derive(Debug, Serialize)]
#[serde(rename_all = "camelCase")]
struct CompareOutput {
    tethered: TrimOutput,
    free: TrimOutput,
    power_difference: f64,
    flap_amplitude_difference: f64,
    max_section_lift_difference: f64,
}

/// Tethered and free flight at one speed, side by side.
#[wasm_bindgen(js_name = compareModes, unchecked_return_type = "ModeComparison")]
pub fn compare_modes(
    #[wasm_bindgen(unchecked_param_type = "CompareModesInput")] input: JsValue,
) -> Result<JsValue, JsError> {
    let i: CompareInput = from_js("compareModes(input)", input)?;
    let ft = flight_model_of(&i.bird, &i.wingbeat, &i.air, ModeInput::Tethered, i.model)
        .map_err(js_err)?;
    let ff = ft.with_mode(Mode::Free);
    let t = trim_at(&ft, i.speed, i.climb_angle).map_err(js_err)?;
    let fr = trim_at(&ff, i.speed, i.climb_angle).map_err(js_err)?;
    to_js(&CompareOutput {
        power_difference: (fr.power_required - t.power_required) / t.power_required,
        flap_amplitude_difference: (fr.flap_amplitude - t.flap_amplitude) / t.flap_amplitude,
        max_section_lift_difference: fr.max_section_lift - t.max_section_lift,
        tethered: TrimOutput::new(&ft, &t),
        free: TrimOutput::new(&ff, &fr),
    })
}
