//! The JS boundary, in wasm under Node (wasm-bindgen-test). Physics is
//! tested natively; here: round trips, every kind of bad input
//! (`web/bad_inputs.rs`), the module still working after an error, and
//! the lattice's exports (`web/vlm.rs`).
#![cfg(target_arch = "wasm32")]

#[path = "web/bad_inputs.rs"]
mod bad_inputs;
mod common;
#[path = "web/vlm.rs"]
mod vlm;

use serde::{Deserialize, Serialize};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

use flapline::wasm;

/// A JS value to build inputs from (objects nest as JS objects).
#[derive(Clone)]
enum V {
    N(f64),
    S(&'static str),
    B(bool),
    O(Vec<(&'static str, V)>),
    A(Vec<f64>),
}

impl Serialize for V {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        match self {
            V::N(x) => s.serialize_f64(*x),
            V::S(x) => s.serialize_str(x),
            V::B(x) => s.serialize_bool(*x),
            V::A(x) => x.serialize(s),
            V::O(pairs) => {
                let mut m = s.serialize_map(Some(pairs.len()))?;
                for (k, v) in pairs {
                    m.serialize_entry(k, v)?;
                }
                m.end()
            }
        }
    }
}

impl V {
    fn js(&self) -> JsValue {
        let ser = serde_wasm_bindgen::Serializer::json_compatible();
        self.serialize(&ser).unwrap()
    }
}

fn obj(pairs: &[(&'static str, V)]) -> JsValue {
    V::O(pairs.to_vec()).js()
}

/// The message of a thrown error.
fn message(e: wasm_bindgen::JsError) -> String {
    format!("{:?}", JsValue::from(e))
}

#[derive(Deserialize, Debug)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct Loads {
    alpha0: f64,
    alpha1: f64,
    lift: f64,
    thrust: f64,
    side_force: f64,
    power: f64,
    induced_drag: f64,
    roll_moment: f64,
    pitch_moment: f64,
    yaw_moment: f64,
    warnings: Vec<String>,
}

fn loads(v: JsValue) -> Loads {
    serde_wasm_bindgen::from_value(v).unwrap()
}

#[wasm_bindgen_test]
fn wing_loads_round_trip() {
    let out = loads(
        wasm::wing_loads(obj(&[
            ("aspectRatio", V::N(8.0)),
            ("rootTwist", V::N(0.1)),
            ("flapRate", V::N(0.2)),
            ("flapAngle", V::N(0.1)),
        ]))
        .unwrap(),
    );
    assert_eq!(out.alpha0, 0.1);
    assert_eq!(out.alpha1, 0.2);
    // Same numbers as the native core.
    let wing = flapline::lifting_line::Wing::new(8.0).unwrap();
    let s = flapline::kinematics::WingState {
        root_twist: 0.1,
        flap_rate: 0.2,
        flap_angle: 0.1,
        ..Default::default()
    };
    // Every load, field by field, so that a swapped or dropped field fails
    // (the loads themselves are checked natively against the discrete
    // lifting line).
    let l = wing.loads(&s);
    assert_eq!(out.lift, l.lift);
    assert_eq!(out.thrust, l.thrust);
    assert_eq!(out.side_force, l.side_force);
    assert_eq!(out.power, l.power);
    assert_eq!(out.induced_drag, l.induced_drag);
    assert_eq!(out.roll_moment, l.roll_moment);
    assert_eq!(out.pitch_moment, l.pitch_moment);
    assert_eq!(out.yaw_moment, l.yaw_moment);
    assert!(out.roll_moment > 0.0 && out.pitch_moment == 0.0);
    // α0 + α1 = 0.3 is at the edge, not beyond: the only warning is none or
    // about the tip; nothing else.
    assert!(out.warnings.len() <= 1);
}

#[wasm_bindgen_test]
fn warnings_name_the_broken_assumption() {
    let out = loads(
        wasm::wing_loads(obj(&[("aspectRatio", V::N(3.0)), ("flapRate", V::N(0.6))])).unwrap(),
    );
    let all = out.warnings.join("\n");
    assert!(all.contains("aspect ratio A = 3.000"), "{all}");
    assert!(all.contains("flap rate") && all.contains("0.600"), "{all}");
}

#[wasm_bindgen_test]
fn spanwise_round_trip() {
    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase", deny_unknown_fields)]
    struct Span {
        y: Vec<f64>,
        circulation: Vec<f64>,
        induced_angle: Vec<f64>,
        section_lift_coefficient: Vec<f64>,
        warnings: Vec<String>,
    }
    let v = wasm::spanwise(
        obj(&[("aspectRatio", V::N(6.0)), ("rootTwist", V::N(0.05))]),
        obj(&[("points", V::N(11.0))]),
    )
    .unwrap();
    let s: Span = serde_wasm_bindgen::from_value(v).unwrap();
    assert_eq!(s.y.len(), 11);
    assert_eq!(s.y[0], 0.0);
    assert_eq!(s.y[10], 1.0);
    assert_eq!(s.circulation[10], 0.0);
    assert!(s.warnings.is_empty());
    // Prandtl's elliptic wing at uniform α: c_l = C_L = 2πα·A/(A + 2) and
    // α_i = C_L/(πA) at every station. The lifting line is exact there, so
    // 1e-15: rounding only (c_l is 0.24, α_i 0.013).
    let (a, alpha) = (6.0, 0.05);
    let cl = 2.0 * std::f64::consts::PI * alpha * a / (a + 2.0);
    for k in 0..11 {
        assert!(
            (s.section_lift_coefficient[k] - cl).abs() < 1e-15,
            "y = {}",
            s.y[k]
        );
        assert!((s.induced_angle[k] - cl / (std::f64::consts::PI * a)).abs() < 1e-15);
    }
}

fn pigeon() -> V {
    let (m, b, s) = common::PIGEON;
    V::O(vec![
        ("massKg", V::N(m)),
        ("wingSpanM", V::N(b)),
        ("wingAreaM2", V::N(s)),
    ])
}

fn stroke(kappa: f64) -> V {
    V::O(vec![
        ("frequencyHz", V::N(6.0)),
        ("twistRatio", V::N(kappa)),
    ])
}

#[derive(Deserialize, Debug)]
#[serde(rename_all = "camelCase")]
struct TrimOut {
    speed: f64,
    power_required: f64,
    flap_amplitude: f64,
    root_angle: f64,
    max_section_lift: f64,
    efficiency: Option<f64>,
    omega: f64,
    warnings: Vec<String>,
}

#[wasm_bindgen_test]
fn trim_round_trip_matches_core() {
    let v = wasm::trim(obj(&[
        ("bird", pigeon()),
        ("wingbeat", stroke(0.5)),
        ("speed", V::N(12.0)),
    ]))
    .unwrap();
    let t: TrimOut = serde_wasm_bindgen::from_value(v).unwrap();
    // The API's default bird, resolved by the core's one default policy.
    let (m, b, s) = common::PIGEON;
    let stroke = flapline::flight::Stroke {
        frequency_hz: 6.0,
        twist_ratio: 0.5,
        ..Default::default()
    };
    let f = common::fly(
        flapline::flight::BirdSpec::new(m, b, s),
        stroke,
        1.225,
        flapline::flight::Mode::Tethered,
    );
    let core = f.trim(12.0, 0.0).unwrap();
    assert_eq!(t.speed, 12.0);
    assert_eq!(t.power_required, core.power_required);
    assert_eq!(t.flap_amplitude, core.flap_amplitude);
    assert_eq!(t.root_angle, core.root_angle);
    assert_eq!(t.max_section_lift, core.max_section_lift);
    assert_eq!(t.efficiency, core.efficiency);
    assert_eq!(t.omega, core.omega);
    assert!(t.warnings.iter().any(|w| w.contains("flap amplitude")));
}

#[wasm_bindgen_test]
fn a_tethered_sweep_is_flagged_as_not_modelled() {
    // The tethered forms have no sweep: a sweepAmplitude changes nothing
    // there (the same power to the bit), and the trim says so; in free
    // flight it changes the power, and no such warning is given.
    let trim = |mode: &'static str, sweep: f64| -> TrimOut {
        let wingbeat = V::O(vec![
            ("frequencyHz", V::N(6.0)),
            ("twistRatio", V::N(0.5)),
            ("sweepAmplitude", V::N(sweep)),
        ]);
        let v = wasm::trim(obj(&[
            ("bird", pigeon()),
            ("wingbeat", wingbeat),
            ("speed", V::N(12.0)),
            ("mode", V::S(mode)),
        ]))
        .unwrap();
        serde_wasm_bindgen::from_value(v).unwrap()
    };
    let flagged = |t: &TrimOut| {
        t.warnings
            .iter()
            .any(|w| w.contains("not modelled in tethered"))
    };
    let (plain, swept) = (trim("tethered", 0.0), trim("tethered", 0.2));
    assert_eq!(plain.power_required, swept.power_required);
    assert!(flagged(&swept) && !flagged(&plain), "{:?}", swept.warnings);
    let (plain, swept) = (trim("free", 0.0), trim("free", 0.2));
    assert!(swept.power_required != plain.power_required && !flagged(&swept));
}

#[wasm_bindgen_test]
fn performance_twist_study_presets_round_trip() {
    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase")]
    struct Perf {
        speed: Vec<f64>,
        power_required: Vec<Option<f64>>,
        climb_rate: Vec<Option<f64>>,
        min_speed: Option<Limited>,
        max_speed: Option<Limited>,
        best_climb: Option<Best>,
    }
    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase")]
    struct Limited {
        value: f64,
        limited_by: String,
    }
    #[derive(Deserialize)]
    struct Best {
        rate: f64,
        speed: f64,
    }
    let v = wasm::flight_performance(obj(&[
        ("bird", pigeon()),
        ("wingbeat", stroke(0.5)),
        (
            "speeds",
            V::O(vec![
                ("min", V::N(5.0)),
                ("max", V::N(25.0)),
                ("count", V::N(41.0)),
            ]),
        ),
    ]))
    .unwrap();
    let p: Perf = serde_wasm_bindgen::from_value(v).unwrap();
    assert_eq!(p.speed.len(), 41);
    assert_eq!(p.power_required.len(), 41);
    assert!(p
        .power_required
        .iter()
        .all(|x| x.is_some_and(f64::is_finite)));
    assert!(p.climb_rate.iter().flatten().all(|x| x.is_finite()));
    let (lo, hi) = (p.min_speed.unwrap(), p.max_speed.unwrap());
    assert!(lo.value < hi.value);
    assert!(["stall", "power"].contains(&lo.limited_by.as_str()));
    assert_eq!(hi.limited_by, "power");
    let b = p.best_climb.unwrap();
    assert!(b.rate > 0.0 && b.speed > lo.value && b.speed < hi.value);

    let ts = wasm::twist_study(obj(&[
        ("bird", pigeon()),
        ("wingbeat", V::O(vec![("frequencyHz", V::N(6.0))])),
        ("twistRatios", V::A(vec![0.3, 0.6, 0.9])),
    ]))
    .unwrap();
    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase")]
    struct Ts {
        twist_ratio: Vec<f64>,
        best_climb_rate: Vec<Option<f64>>,
    }
    let ts: Ts = serde_wasm_bindgen::from_value(ts).unwrap();
    assert_eq!(ts.twist_ratio, vec![0.3, 0.6, 0.9]);
    let climbs: Vec<f64> = ts.best_climb_rate.iter().map(|c| c.unwrap()).collect();
    assert!(climbs[0] < climbs[1] && climbs[1] < climbs[2]);

    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase")]
    struct P {
        id: String,
        frequency_hz: f64,
    }
    let list: Vec<P> = serde_wasm_bindgen::from_value(wasm::presets().unwrap()).unwrap();
    assert!(list.len() >= 12);
    assert!(list.iter().any(|p| p.id == "rock_pigeon"));
    assert!(list
        .iter()
        .all(|p| p.frequency_hz.is_finite() && p.frequency_hz > 0.0));
}

#[wasm_bindgen_test]
fn a_speed_limit_where_the_trims_end_is_named_amplitude() {
    // The pigeon at twist ratio 0.8 in the corrected model: below 12.14 m/s
    // no flap amplitude up to π gives the thrust, while the lift is short
    // of stall (tested in the core: flight::envelope::limits); the API
    // names that limit "amplitude", and the paper's model's is "stall".
    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase")]
    struct Perf {
        min_speed: Option<Limited>,
    }
    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase")]
    struct Limited {
        limited_by: String,
    }
    let min = |model: &'static str| -> String {
        let v = wasm::flight_performance(obj(&[
            ("bird", pigeon()),
            ("wingbeat", stroke(0.8)),
            ("mode", V::S("tethered")),
            ("model", V::S(model)),
        ]))
        .unwrap();
        let p: Perf = serde_wasm_bindgen::from_value(v).unwrap();
        p.min_speed.unwrap().limited_by
    };
    assert_eq!(min("corrected"), "amplitude");
    assert_eq!(min("paper"), "stall");
}

#[wasm_bindgen_test]
fn range_and_automatic_grid_round_trip() {
    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase")]
    struct History {
        mass_kg: Vec<f64>,
        distance_m: Vec<f64>,
    }
    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase")]
    struct RangeOut {
        distance_m: f64,
        time_s: f64,
        fat_mass_kg: f64,
        history: History,
    }
    // Total mass 0.405 kg, of which `fat` is fat.
    let with_fat = |fat: f64| {
        V::O(vec![
            ("massKg", V::N(0.405)),
            ("wingSpanM", V::N(0.67)),
            ("wingAreaM2", V::N(0.065)),
            ("fatMassKg", V::N(fat)),
        ])
    };
    let r: RangeOut = serde_wasm_bindgen::from_value(
        wasm::range(obj(&[("bird", with_fat(0.05)), ("wingbeat", stroke(0.5))])).unwrap(),
    )
    .unwrap();
    assert_eq!(r.fat_mass_kg, 0.05);
    assert!(r.distance_m > 0.0 && r.time_s > 0.0);
    assert_eq!(r.history.mass_kg.len(), 17);
    assert_eq!(*r.history.distance_m.last().unwrap(), r.distance_m);
    // The fuel given on range itself means the same as on the bird.
    let same: RangeOut = serde_wasm_bindgen::from_value(
        wasm::range(obj(&[
            (
                "bird",
                V::O(vec![
                    ("massKg", V::N(0.405)),
                    ("wingSpanM", V::N(0.67)),
                    ("wingAreaM2", V::N(0.065)),
                ]),
            ),
            ("wingbeat", stroke(0.5)),
            ("fatMassKg", V::N(0.05)),
        ]))
        .unwrap(),
    )
    .unwrap();
    assert_eq!(same.distance_m, r.distance_m);
    // Disagreeing fuel is refused.
    let e = message(
        wasm::range(obj(&[("bird", with_fat(0.05)), ("fatMassKg", V::N(0.06))])).unwrap_err(),
    );
    assert!(e.contains("disagree"), "{e}");
    // flightPerformance without speeds picks its own grid around the bird.
    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase")]
    struct Perf {
        speed: Vec<f64>,
        min_power_speed: f64,
        max_speed: LimitedOut,
    }
    #[derive(Deserialize)]
    struct LimitedOut {
        value: f64,
    }
    let p: Perf = serde_wasm_bindgen::from_value(
        wasm::flight_performance(obj(&[("bird", pigeon())])).unwrap(),
    )
    .unwrap();
    assert_eq!(p.speed.len(), 200);
    assert!(p.speed[0] < p.min_power_speed && *p.speed.last().unwrap() > p.max_speed.value);
}

#[wasm_bindgen_test]
fn wingbeat_round_trip() {
    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase")]
    struct Hist {
        t: Vec<f64>,
        power: Vec<f64>,
    }
    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase")]
    struct Wb {
        mean: Loads,
        efficiency: Option<f64>,
        efficiency_classic: Option<f64>,
        history: Hist,
    }
    let v = wasm::wingbeat(obj(&[
        ("aspectRatio", V::N(8.0)),
        ("omega", V::N(0.8)),
        ("flapAmplitude", V::N(0.25)),
        ("meanRootTwist", V::N(0.05)),
        ("samples", V::N(32.0)),
    ]))
    .unwrap();
    let w: Wb = serde_wasm_bindgen::from_value(v).unwrap();
    assert_eq!(w.history.t.len(), 32);
    let mean_p: f64 = w.history.power.iter().sum::<f64>() / 32.0;
    assert!((mean_p - w.mean.power).abs() < 1e-14);
    let wing = flapline::lifting_line::Wing::new(8.0).unwrap();
    let ratio = wing.sums().s3 / wing.sums().s2;
    assert!((w.efficiency.unwrap() - (1.0 - ratio)).abs() < 1e-13);
    assert!(w.efficiency_classic.unwrap() < w.efficiency.unwrap());
    // No flapping, no power: efficiency is null, not NaN.
    let still = wasm::wingbeat(obj(&[
        ("aspectRatio", V::N(8.0)),
        ("omega", V::N(0.8)),
        ("flapAmplitude", V::N(0.0)),
    ]))
    .unwrap();
    let s: Wb = serde_wasm_bindgen::from_value(still).unwrap();
    assert!(s.efficiency.is_none());
}
