//! The export `twistStudy`: the characteristic speeds across twist ratios.

use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use super::bird::{flight_model_of, AirInput, BirdInput, ModeInput, ModelInput, StrokeInput};
use super::fail::{Fail, Value};
use super::performance::{limited, LimitedSpeedOutput};
use super::{from_js, js_err, to_js};
use crate::error::check;

#[wasm_bindgen(typescript_custom_section)]
const TS_TWIST: &str = r#"
/** Input of `twistStudy`. */
export interface TwistStudyInput {
  /** The bird. */
  bird: BirdInput;
  /** Its wingbeat (twistRatio is ignored). Default {}. */
  wingbeat?: StrokeInput;
  /** The air. Default sea level. */
  air?: AirInput;
  /** Twist ratios κ to study; 1 to 1000 values in −1 to 0.99. */
  twistRatios: number[];
  /** Default "tethered". */
  mode?: FlightMode;
  /** The aerodynamic model; default "paper". */
  model?: AeroModel;
}

/** Characteristic speeds and best climb for each twist ratio. */
export interface TwistStudy {
  /** Twist ratios κ [-]. */
  twistRatio: number[];
  /** Propulsion efficiency η at the minimum-power speed [-]. */
  efficiency: (number | null)[];
  /** Minimum level speed [m/s]. */
  minSpeed: (LimitedSpeed | null)[];
  /** Maximum level speed [m/s]. */
  maxSpeed: (LimitedSpeed | null)[];
  /** Minimum-power speed [m/s]. */
  minPowerSpeed: (number | null)[];
  /** Maximum-range speed [m/s]. */
  maxRangeSpeed: (number | null)[];
  /** Best climb rate [m/s]. */
  bestClimbRate: (number | null)[];
  /** Speed of the best climb [m/s]. */
  bestClimbSpeed: (number | null)[];
  /** Warnings. */
  warnings: string[];
}
"#;

#[derive(Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct TwistStudyInput {
    bird: BirdInput,
    #[serde(default)]
    wingbeat: StrokeInput,
    #[serde(default)]
    air: AirInput,
    twist_ratios: Vec<f64>,
    #[serde(default)]
    mode: ModeInput,
    #[serde(default)]
    model: ModelInput,
}

#[derive(Debug, Serialize, Default)]
#[serde(rename_all = "camelCase")]
struct TwistStudyOutput {
    twist_ratio: Vec<f64>,
    efficiency: Vec<Option<f64>>,
    min_speed: Vec<Option<LimitedSpeedOutput>>,
    max_speed: Vec<Option<LimitedSpeedOutput>>,
    min_power_speed: Vec<Option<f64>>,
    max_range_speed: Vec<Option<f64>>,
    best_climb_rate: Vec<Option<f64>>,
    best_climb_speed: Vec<Option<f64>>,
    warnings: Vec<String>,
}

/// The characteristic speeds and best climb across twist ratios.
#[wasm_bindgen(js_name = twistStudy, unchecked_return_type = "TwistStudy")]
pub fn twist_study(
    #[wasm_bindgen(unchecked_param_type = "TwistStudyInput")] input: JsValue,
) -> Result<JsValue, JsError> {
    let i: TwistStudyInput = from_js("twistStudy(input)", input)?;
    if i.twist_ratios.is_empty() || i.twist_ratios.len() > 1000 {
        let n = i.twist_ratios.len();
        let message = format!("twistRatios has {n} values: allowed 1 to 1000");
        return Err(Fail::new("range", "twistRatios", message)
            .range(1.0, 1000.0)
            .value(Value::Num(n as f64))
            .into_js());
    }
    let mut out = TwistStudyOutput::default();
    let base = flight_model_of(&i.bird, &i.wingbeat, &i.air, i.mode, i.model).map_err(js_err)?;
    for (k, &kappa) in i.twist_ratios.iter().enumerate() {
        check(&format!("twistRatios[{k}]"), kappa, -1.0, 0.99).map_err(js_err)?;
        let f = base.with_twist_ratio(kappa).map_err(js_err)?;
        let env = f.envelope();
        out.twist_ratio.push(kappa);
        out.efficiency.push(
            env.min_power_speed
                .and_then(|v| f.trim(v, 0.0).ok())
                .and_then(|t| t.efficiency),
        );
        out.min_speed.push(limited(env.min_speed));
        out.max_speed.push(limited(env.max_speed));
        out.min_power_speed.push(env.min_power_speed);
        out.max_range_speed.push(env.max_range_speed);
        out.best_climb_rate.push(env.best_climb.map(|c| c.rate));
        out.best_climb_speed.push(env.best_climb.map(|c| c.speed));
        if env.min_speed.is_none() {
            out.warnings.push(format!(
                "twist ratio κ = {kappa}: level flight is impossible at every speed"
            ));
        }
    }
    to_js(&out)
}
