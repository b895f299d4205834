//! The export `flightPerformance`: power curves, climb rate and the
//! characteristic speeds with their flyable flags (SI units; angles in
//! radians).

use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use super::arrays::{self, JsArray};
use super::bird::{flight_model_of, AirInput, BirdInput, ModeInput, ModelInput, StrokeInput};
use super::{from_js, js_err, to_js, whole_number};
use crate::error::check;
use crate::flight::{self, Cost, Envelope, Flight, LimitedSpeed};
use crate::spec;
use crate::validity::{Warning, Warnings};

/// Speeds of the automatic grid.
const AUTO_SPEEDS: usize = 200;

#[wasm_bindgen(typescript_custom_section)]
const TS_PERFORMANCE: &str = r#"
/** A speed and what sets it. */
export interface LimitedSpeed {
  /** Airspeed [m/s]. */
  value: number;
  /** The binding limit: the largest section lift reaches c_l,max ("stall"), the power required reaches the power available ("power"), or the level trims end there, no flap amplitude up to π giving the thrust and lift ("amplitude"). */
  limitedBy: "stall" | "power" | "amplitude";
}

/** Evenly spaced airspeeds. */
export interface SpeedGrid {
  /** Lowest speed [m/s]; 0.1 to 300. */
  min: number;
  /** Highest speed [m/s]; min to 300. */
  max: number;
  /** Number of speeds; 2 to 10000. */
  count: number;
}

/** A characteristic speed, whether the bird can fly it level (within the stall and power limits), and the best speed it can fly. */
export interface FlyableSpeed {
  /** The speed [m/s]. */
  value: number;
  /** Whether it lies within minSpeed to maxSpeed. */
  flyable: boolean;
  /** The speed of least power (or longest range) within minSpeed to maxSpeed [m/s]: value itself when flyable; null when the bird cannot fly level at all. */
  bestFlyable: number | null;
}

/** The characteristic speeds with their flyable flags. */
export interface FlyableSpeeds {
  /** Minimum mechanical power. */
  minPowerSpeed: FlyableSpeed | null;
  /** Maximum range on mechanical power. */
  maxRangeSpeed: FlyableSpeed | null;
  /** Minimum chemical power (the same speed as minPowerSpeed: P_chem is affine in P_mech). */
  minChemicalPowerSpeed: FlyableSpeed | null;
  /** Maximum range on chemical power, in still air. */
  maxChemicalRangeSpeed: FlyableSpeed | null;
}

/** Input of `flightPerformance`. */
export interface PerformanceInput {
  /** The bird. */
  bird: BirdInput;
  /** Its wingbeat. Default {}. */
  wingbeat?: StrokeInput;
  /** The air. Default sea level. */
  air?: AirInput;
  /** The speed grid of the curves: count speeds from min to max [m/s]; min ≥ 0.1, max ≤ 300, count 2 to 10000. Default: 200 speeds from 0.45 to 3 times the bird's steady stall speed √(2mg/(ρ·area·c_l,max)), widened to take in every characteristic speed. */
  speeds?: SpeedGrid;
  /** Default "tethered". */
  mode?: FlightMode;
  /** The aerodynamic model; default "paper". */
  model?: AeroModel;
}

/** Performance curves over the speed grid, and the characteristic speeds (solved, not read off the grid). Array entries are null where no trim exists. */
export interface Performance {
  /** Airspeed [m/s]. */
  speed: number[];
  /** Power required in level flight [W]. */
  powerRequired: (number | null)[];
  /** Flap amplitude Φ in level flight [rad]. */
  flapAmplitude: (number | null)[];
  /** Mean root angle in level flight [rad]. */
  rootAngle: (number | null)[];
  /** Largest section |c_l| in level flight [-]. */
  maxSectionLift: (number | null)[];
  /** Largest sustained climb rate (negative: sink) [m/s]; null where even gliding stalls. */
  climbRate: (number | null)[];
  /** Propulsion efficiency η in level flight [-]. */
  efficiency: (number | null)[];
  /** Chemical (metabolic) power in level flight, R·(P/η + BMR) [W]. */
  chemicalPower: (number | null)[];
  /** Cost of transport P_chem/(m·g·v) in level flight [-]. */
  costOfTransport: (number | null)[];
  /** Whether level flight at this speed is within the stall and power limits. */
  flyableAt: boolean[];
  /** Power available [W]. */
  powerAvailable: number;
  /** Largest section lift coefficient allowed [-]. */
  maxLiftCoefficient: number;
  /** Minimum level speed; null if level flight is impossible. */
  minSpeed: LimitedSpeed | null;
  /** Maximum level speed; null if level flight is impossible. */
  maxSpeed: LimitedSpeed | null;
  /** Speed of minimum power [m/s]. */
  minPowerSpeed: number | null;
  /** Speed of maximum range (minimum power/speed) [m/s]. */
  maxRangeSpeed: number | null;
  /** Speed of minimum chemical power [m/s] (equal to minPowerSpeed). */
  minChemicalPowerSpeed: number | null;
  /** Speed of maximum range on chemical power, still air [m/s]. */
  maxChemicalRangeSpeed: number | null;
  /** Each characteristic speed, flagged where the bird cannot fly it, with the best flyable speed beside it. */
  flyable: FlyableSpeeds;
  /** Best climb rate [m/s] and its speed [m/s]. */
  bestClimb: { rate: number; speed: number } | null;
  /** Basal metabolic rate [W]. */
  basalMetabolicRateW: number;
  /** Aspect ratio [-]. */
  aspectRatio: number;
  /** Wingbeat frequency used [Hz]. */
  frequencyHz: number;
  /** Air density used [kg/m³]. */
  densityKgM3: number;
  /** Weight m·g [N]. */
  weight: number;
  /** Warnings, each with the speed range where it applies. */
  warnings: string[];
}
"#;

/// JS input of a speed grid.
#[derive(Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub(super) struct SpeedGrid {
    min: f64,
    max: f64,
    count: f64,
}

/// The speeds of a grid as given, or the automatic grid of the bird
/// (AUTO_SPEEDS speeds over `Flight::auto_speed_range`) [m/s].
pub(super) fn speed_grid(
    g: &Option<SpeedGrid>,
    f: &Flight,
    env: &Envelope,
) -> Result<Vec<f64>, JsError> {
    let (min, max, count) = match g {
        Some(g) => {
            let min = spec::SPEED.check_at("speeds.min", g.min).map_err(js_err)?;
            let max = check("speeds.max", g.max, min, spec::SPEED.max).map_err(js_err)?;
            (
                min,
                max,
                whole_number("speeds.count", g.count, 2.0, 10000.0)?,
            )
        }
        None => {
            let (lo, hi) = f.auto_speed_range(env);
            (lo, hi, AUTO_SPEEDS)
        }
    };
    Ok((0..count)
        .map(|k| min + (max - min) * k as f64 / (count - 1) as f64)
        .collect())
}

#[derive(Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct PerformanceInput {
    bird: BirdInput,
    #[serde(default)]
    wingbeat: StrokeInput,
    #[serde(default)]
    air: AirInput,
    speeds: Option<SpeedGrid>,
    #[serde(default)]
    mode: ModeInput,
    #[serde(default)]
    model: ModelInput,
}

/// JS output of a speed and its limit.
#[derive(Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub(super) struct LimitedSpeedOutput {
    value: f64,
    limited_by: &'static str,
}

/// A speed limit for JS (stall, power or amplitude).
pub(super) fn limited(s: Option<LimitedSpeed>) -> Option<LimitedSpeedOutput> {
    s.map(|s| LimitedSpeedOutput {
        value: s.value,
        limited_by: s.limited_by.name(),
    })
}

#[derive(Debug, Serialize)]
#[serde(rename_all = "camelCase")]
struct BestClimbOutput {
    rate: f64,
    speed: f64,
}

#[derive(Debug, Serialize)]
#[serde(rename_all = "camelCase")]
struct FlyableOutput {
    value: f64,
    flyable: bool,
    best_flyable: Option<f64>,
}

#[derive(Debug, Serialize)]
#[serde(rename_all = "camelCase")]
struct FlyableSpeeds {
    min_power_speed: Option<FlyableOutput>,
    max_range_speed: Option<FlyableOutput>,
    min_chemical_power_speed: Option<FlyableOutput>,
    max_chemical_range_speed: Option<FlyableOutput>,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct PerformanceOutput {
    speed: JsArray,
    power_required: JsArray,
    flap_amplitude: JsArray,
    root_angle: JsArray,
    max_section_lift: JsArray,
    climb_rate: JsArray,
    efficiency: JsArray,
    chemical_power: JsArray,
    cost_of_transport: JsArray,
    flyable_at: JsArray,
    power_available: f64,
    max_lift_coefficient: f64,
    min_speed: Option<LimitedSpeedOutput>,
    max_speed: Option<LimitedSpeedOutput>,
    min_power_speed: Option<f64>,
    max_range_speed: Option<f64>,
    min_chemical_power_speed: Option<f64>,
    max_chemical_range_speed: Option<f64>,
    flyable: FlyableSpeeds,
    best_climb: Option<BestClimbOutput>,
    basal_metabolic_rate_w: f64,
    aspect_ratio: f64,
    frequency_hz: f64,
    density_kg_m3: f64,
    weight: f64,
    warnings: Vec<String>,
}

/// The curves over the speed grid, before they become JS arrays.
struct Curves {
    power_required: Vec<Option<f64>>,
    flap_amplitude: Vec<Option<f64>>,
    root_angle: Vec<Option<f64>>,
    max_section_lift: Vec<Option<f64>>,
    climb_rate: Vec<Option<f64>>,
    efficiency: Vec<Option<f64>>,
    chemical_power: Vec<Option<f64>>,
    cost_of_transport: Vec<Option<f64>>,
    flyable_at: Vec<bool>,
}

impl Curves {
    /// Level trims and climbs of `f` at each speed, with the warnings of
    /// each trim collected by speed range.
    fn new(f: &Flight, speeds: &[f64], ranges: &mut WarningRanges) -> Curves {
        let n = speeds.len();
        let mut c = Curves {
            power_required: Vec::with_capacity(n),
            flap_amplitude: Vec::with_capacity(n),
            root_angle: Vec::with_capacity(n),
            max_section_lift: Vec::with_capacity(n),
            climb_rate: Vec::with_capacity(n),
            efficiency: Vec::with_capacity(n),
            chemical_power: Vec::with_capacity(n),
            cost_of_transport: Vec::with_capacity(n),
            flyable_at: Vec::with_capacity(n),
        };
        let (pa, cmax) = (f.bird().power_available_w, f.bird().max_lift_coefficient);
        let curve = f.level_trims_and_climbs(speeds);
        let mut scratch = Warnings::default();
        for (&v, (t, climb)) in speeds.iter().zip(&curve) {
            let t = t.ok();
            let chem = t.map(|t| f.chemical_power(t.power_required));
            c.power_required.push(t.map(|t| t.power_required));
            c.flap_amplitude.push(t.map(|t| t.flap_amplitude));
            c.root_angle.push(t.map(|t| t.root_angle));
            c.max_section_lift.push(t.map(|t| t.max_section_lift));
            c.efficiency.push(t.and_then(|t| t.efficiency));
            c.chemical_power.push(chem);
            c.cost_of_transport
                .push(chem.map(|c| f.cost_of_transport(v, c)));
            c.flyable_at
                .push(t.is_some_and(|t| t.power_required <= pa && t.max_section_lift <= cmax));
            c.climb_rate.push(climb.map(|c| c.rate));
            if let Some(t) = t {
                flight::add_trim_warnings(f, &t, &mut scratch);
                ranges.add(v, scratch.0.drain(..));
            }
        }
        c
    }
}

/// Collects warnings over a range of speeds, one line per kind (a short
/// list searched in order: a curve has a handful of kinds).
#[derive(Default)]
pub(super) struct WarningRanges(Vec<(Warning, f64, f64)>);

impl WarningRanges {
    /// Record the warnings at one speed [m/s].
    pub(super) fn add(&mut self, speed: f64, warnings: impl IntoIterator<Item = Warning>) {
        for w in warnings {
            match self.0.iter_mut().find(|e| e.0.same_kind(&w)) {
                Some(e) => {
                    e.1 = e.1.min(speed);
                    e.2 = e.2.max(speed);
                }
                None => self.0.push((w, speed, speed)),
            }
        }
    }
    /// One line per kind, in the order of the kinds' names, with the speeds
    /// where it applies.
    pub(super) fn lines(mut self) -> Vec<String> {
        self.0.sort_by_key(|e| e.0.kind());
        self.0
            .into_iter()
            .map(|(text, lo, hi)| {
                if lo == hi {
                    format!("{text} (at {lo:.3} m/s)")
                } else {
                    format!("{text} (between {lo:.3} and {hi:.3} m/s; value shown at {lo:.3} m/s)")
                }
            })
            .collect()
    }
}

/// A characteristic speed with its flag, and a warning where it stalls.
fn flag(
    f: &Flight,
    env: &Envelope,
    cost: Cost,
    name: &str,
    value: Option<f64>,
    warnings: &mut Vec<String>,
) -> Option<FlyableOutput> {
    let v = value?;
    let fl = f.flyable(env, cost, v);
    if !fl.flyable {
        let best = fl
            .best_flyable
            .map_or("none: the bird cannot fly level".into(), |b| {
                format!("{b:.3} m/s")
            });
        warnings.push(format!(
            "the {name} speed {v:.3} m/s cannot be flown level (outside {}): \
             best flyable {best}",
            match (env.min_speed, env.max_speed) {
                (Some(a), Some(b)) => format!("{:.3} to {:.3} m/s", a.value, b.value),
                _ => "every speed".into(),
            }
        ));
    }
    Some(FlyableOutput {
        value: fl.value,
        flyable: fl.flyable,
        best_flyable: fl.best_flyable,
    })
}

/// Power curve, climb rate and characteristic speeds of a bird.
#[wasm_bindgen(js_name = flightPerformance, unchecked_return_type = "Performance")]
pub fn flight_performance(
    #[wasm_bindgen(unchecked_param_type = "PerformanceInput")] input: JsValue,
) -> Result<JsValue, JsError> {
    let i: PerformanceInput = from_js("flightPerformance(input)", input)?;
    let f = flight_model_of(&i.bird, &i.wingbeat, &i.air, i.mode, i.model).map_err(js_err)?;
    let env = f.envelope();
    let speeds = speed_grid(&i.speeds, &f, &env)?;
    let mut ranges = WarningRanges::default();
    let c = Curves::new(&f, &speeds, &mut ranges);
    let mut out = PerformanceOutput {
        speed: arrays::numbers(&speeds),
        power_required: arrays::nullable(&c.power_required),
        flap_amplitude: arrays::nullable(&c.flap_amplitude),
        root_angle: arrays::nullable(&c.root_angle),
        max_section_lift: arrays::nullable(&c.max_section_lift),
        climb_rate: arrays::nullable(&c.climb_rate),
        efficiency: arrays::nullable(&c.efficiency),
        chemical_power: arrays::nullable(&c.chemical_power),
        cost_of_transport: arrays::nullable(&c.cost_of_transport),
        flyable_at: arrays::booleans(&c.flyable_at),
        power_available: f.bird().power_available_w,
        max_lift_coefficient: f.bird().max_lift_coefficient,
        min_speed: limited(env.min_speed),
        max_speed: limited(env.max_speed),
        min_power_speed: env.min_power_speed,
        max_range_speed: env.max_range_speed,
        // P_chem is affine in P with a positive slope: the same minimiser.
        min_chemical_power_speed: env.min_power_speed,
        max_chemical_range_speed: f.best_speed(Cost::ChemicalRange { wind: 0.0 }),
        flyable: FlyableSpeeds {
            min_power_speed: None,
            max_range_speed: None,
            min_chemical_power_speed: None,
            max_chemical_range_speed: None,
        },
        best_climb: env.best_climb.map(|c| BestClimbOutput {
            rate: c.rate,
            speed: c.speed,
        }),
        basal_metabolic_rate_w: f.bird().metabolism.basal_metabolic_rate_w,
        aspect_ratio: f.wing().aspect_ratio(),
        frequency_hz: f.stroke().frequency_hz,
        density_kg_m3: f.density(),
        weight: f.weight(),
        warnings: Vec::new(),
    };
    out.warnings = ranges.lines();
    let w = &mut out.warnings;
    out.flyable = FlyableSpeeds {
        min_power_speed: flag(
            &f,
            &env,
            Cost::Power,
            "minimum-power",
            env.min_power_speed,
            w,
        ),
        max_range_speed: flag(
            &f,
            &env,
            Cost::Range,
            "maximum-range",
            env.max_range_speed,
            w,
        ),
        min_chemical_power_speed: flag(
            &f,
            &env,
            Cost::ChemicalPower,
            "minimum-chemical-power",
            out.min_chemical_power_speed,
            w,
        ),
        max_chemical_range_speed: flag(
            &f,
            &env,
            Cost::ChemicalRange { wind: 0.0 },
            "maximum-chemical-range",
            out.max_chemical_range_speed,
            w,
        ),
    };
    if env.min_speed.is_none() {
        out.warnings.push(
            "level flight is impossible at every speed: power available or c_l,max is too low \
             for this bird; raise powerAvailableW, maxLiftCoefficient or twistRatio"
                .into(),
        );
    }
    to_js(&out)
}
