//! Golden files: the performance of two presets, kept in tests/golden/ so
//! that any change in the numbers shows up in review.
//!
//! Regenerate after an intended change with
//! `FLAPLINE_REGENERATE_GOLDEN=1 cargo test --test golden`, and explain the
//! change in the commit message.

use flapline::corrections::{Corrections, Model};
use flapline::flight::{self, Bird, Flight, Mode, Stroke};
use flapline::presets;
use serde_json::{json, Value};

fn bird(id: &str) -> (Bird, f64) {
    let p = presets::find(id).unwrap();
    let m = p.mass_kg;
    // The paper's model, with its constant drag coefficients and power.
    let b = Bird::paper(m, p.wing_span_m, p.wing_area_m2);
    (b, p.frequency_hz())
}

fn performance(id: &str, mode: Mode, model: Model) -> Value {
    let (b, f) = bird(id);
    let stroke = Stroke {
        frequency_hz: f,
        twist_ratio: 0.5,
        ..Default::default()
    };
    let fl = Flight::new(b, stroke, flight::RHO_SEA_LEVEL, mode)
        .unwrap()
        .with_model(model)
        .unwrap();
    let speeds: Vec<f64> = (0..25).map(|k| 4.0 + k as f64).collect();
    let trims: Vec<Value> = speeds
        .iter()
        .map(|&v| match fl.trim(v, 0.0).ok() {
            Some(t) => json!({
                "speed": v,
                "powerRequired": t.power_required,
                "flapAmplitude": t.flap_amplitude,
                "rootAngle": t.root_angle,
                "maxSectionLift": t.max_section_lift,
                "efficiency": t.efficiency,
                "climbRate": fl.climb(v).map(|c| c.rate),
            }),
            None => json!({ "speed": v }),
        })
        .collect();
    let e = fl.envelope();
    let mut v = json!({
        "preset": id,
        "mode": format!("{mode:?}"),
        "trims": trims,
        "minSpeed": e.min_speed.map(|s| json!([s.value, s.limited_by.name()])),
        "maxSpeed": e.max_speed.map(|s| json!([s.value, s.limited_by.name()])),
        "minPowerSpeed": e.min_power_speed,
        "maxRangeSpeed": e.max_range_speed,
        "bestClimb": e.best_climb.map(|c| json!([c.rate, c.speed])),
    });
    // The paper's files predate the model switch and stay as they were.
    if model != Model::Paper {
        v["model"] = json!(model.name());
    }
    v
}

/// The speeds that minimise a curve (least power, longest range, best
/// climb): where a smooth f has its minimum, f changes only by about
/// f''·δv²/2, so values computed to a relative error ε fix the minimiser
/// only to about √ε, and a search lands anywhere within that band depending
/// on the error of each trial. The paper's trims are exact to round-off
/// (ε = 1e-16: 1e-8; measured: a change of the free trim's arithmetic at
/// the 1e-15 level moved the rock pigeon's free maximum-range speed by
/// 4e-9 relative), allowed 1e-7.
const MINIMISER_TOL: f64 = 1e-7;

/// [`MINIMISER_TOL`] for the corrected model, whose trims are iterated to
/// steps of 1e-13 (ε ≈ 1e-13: √ε ≈ 3e-7; measured: starting the tethered
/// trims of the searches from their last two moved the rock pigeon's
/// minimum-power speed by 2.0e-7 relative), allowed 2e-6.
const MINIMISER_TOL_CORRECTED: f64 = 2e-6;

/// Whether `path` names a minimising speed (see [`MINIMISER_TOL`]).
fn is_minimiser(path: &str) -> bool {
    path.ends_with(".minPowerSpeed")
        || path.ends_with(".maxRangeSpeed")
        || path.ends_with(".bestClimb[1]")
}

/// Numbers agree to 1e-9 relative (solver tolerances are 1e-10 and
/// below), minimising speeds to `minimiser_tol`; everything else exactly.
fn same(a: &Value, b: &Value, path: &str, minimiser_tol: f64) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            let tol = if is_minimiser(path) {
                minimiser_tol
            } else {
                1e-9
            };
            assert!(
                (x - y).abs() <= tol * y.abs().max(1e-12),
                "{path}: {x} vs golden {y}"
            );
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{path}: length");
            for (k, (p, q)) in x.iter().zip(y).enumerate() {
                same(p, q, &format!("{path}[{k}]"), minimiser_tol);
            }
        }
        (Value::Object(x), Value::Object(y)) => {
            assert_eq!(
                x.keys().collect::<Vec<_>>(),
                y.keys().collect::<Vec<_>>(),
                "{path}: keys"
            );
            for (k, p) in x {
                same(p, &y[k], &format!("{path}.{k}"), minimiser_tol);
            }
        }
        _ => assert_eq!(a, b, "{path}"),
    }
}

#[test]
fn golden_performance() {
    let regenerate = std::env::var_os("FLAPLINE_REGENERATE_GOLDEN").is_some();
    for id in ["rock_pigeon", "herring_gull"] {
        for (mode, model) in [
            (Mode::Tethered, Model::Paper),
            (Mode::Free, Model::Paper),
            (Mode::Tethered, Model::Corrected(Corrections::ALL)),
            (Mode::Free, Model::Corrected(Corrections::ALL)),
        ] {
            let now = performance(id, mode, model);
            let dir = format!("{}/tests/golden", env!("CARGO_MANIFEST_DIR"));
            let suffix = match model {
                Model::Paper => String::new(),
                m => format!("_{}", m.name()),
            };
            let path = format!(
                "{dir}/{}",
                format!("{id}_{mode:?}{suffix}.json").to_lowercase()
            );
            if regenerate {
                std::fs::create_dir_all(&dir).unwrap();
                std::fs::write(&path, serde_json::to_string_pretty(&now).unwrap() + "\n").unwrap();
                continue;
            }
            let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
                panic!("{path}: {e}; regenerate with FLAPLINE_REGENERATE_GOLDEN=1")
            });
            let golden: Value = serde_json::from_str(&text).unwrap();
            let tol = match model {
                Model::Paper => MINIMISER_TOL,
                _ => MINIMISER_TOL_CORRECTED,
            };
            same(
                &now,
                &golden,
                &format!("{id} {mode:?} {}", model.name()),
                tol,
            );
        }
    }
}
