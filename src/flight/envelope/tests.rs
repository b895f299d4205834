//! The envelope's tests (`super`).

use super::*;
use crate::flight::fixtures::{edge_least_power_starling, pigeon, stroke};
use crate::flight::{Bird, Mode, G};
use std::f64::consts::PI;

#[test]
fn shared_set_up_changes_no_trim_or_climb() {
    // The level trims and climbs with each speed's set-up shared are
    // the separate trims and climbs along the same grid (both models,
    // both modes; the set-up is deterministic): bit for bit, but for
    // the corrected trims, which start from the last speed's trim and
    // stop below 1e-13 in ᾱ_g0 and Φ (allowed 1e-10 relative on Φ,
    // ᾱ_g0 and the power, whose slopes in them are O(1)).
    use crate::corrections::{Corrections, Model};
    let speeds: Vec<f64> = (0..40).map(|k| 5.0 + 0.5 * k as f64).collect();
    let cases = [Mode::Tethered, Mode::Free]
        .into_iter()
        .flat_map(|mode| [0.0, 0.5, 0.9].map(|kappa| (mode, kappa)));
    for (mode, kappa) in cases {
        for model in [Model::Paper, Model::Corrected(Corrections::ALL)] {
            let f = Flight::new(pigeon(), stroke(kappa), 1.225, mode)
                .unwrap()
                .with_model(model)
                .unwrap();
            let shared = f.level_trims_and_climbs(&speeds);
            let climbs = f.climbs(&speeds);
            let both = shared.iter().filter(|(t, c)| t.is_ok() && c.is_some());
            // At κ = 0.9 the corrected model has no level trim here
            // (its best climb is a descent): only its climbs compare.
            let level = kappa < 0.9 || model == Model::Paper;
            assert!(both.count() >= 20 || !level, "{mode:?} κ={kappa} {model:?}");
            let warm = model != Model::Paper;
            for ((&v, (t, c)), alone) in speeds.iter().zip(&shared).zip(&climbs) {
                let cold = f.trim(v, 0.0);
                let at = format!("{mode:?} κ={kappa} {model:?} v = {v}");
                match (t, &cold) {
                    (Ok(t), Ok(cold)) if warm => {
                        let close = |x: f64, y: f64| (x - y).abs() <= 1e-10 * y.abs().max(1e-3);
                        assert!(close(t.flap_amplitude, cold.flap_amplitude), "{at}");
                        assert!(close(t.root_angle, cold.root_angle), "{at}");
                        assert!(close(t.power_required, cold.power_required), "{at}");
                    }
                    _ => assert_eq!(t, &cold, "{at}"),
                }
                assert_eq!(c, alone, "{at}");
            }
        }
    }
}

#[test]
fn closed_form_power_curve_minimum() {
    // With ᾱ_g1 = 0 in tethered flight η is constant, and
    // P = (D + D_i,glide)v/η = (a v³ + c/v)/η with D_i,glide from the
    // elliptic wing: the minimum-power speed is v⁴ = c/(3a), the
    // maximum-range speed v⁴ = c/a (classical result; e.g. Pennycuick
    // 2008, ch. 3). The lift-dependent profile drag k_p·C_L² adds
    // k_p·W²/(½ρv²·area) to c, a constant c_d0 and the body drag make a.
    for kp in [0.0, 0.03, 0.2] {
        let b = Bird {
            profile_drag_lift_factor: kp,
            ..pigeon()
        };
        let f = Flight::new(b, stroke(0.5), 1.225, Mode::Tethered).unwrap();
        let c_d0 = 0.02;
        assert_eq!(b.profile_drag, crate::flight::ProfileDrag::Constant(c_d0));
        let q = 0.5 * 1.225;
        let a_coef = q * (b.body_frontal_area_m2 * b.body_drag_coefficient + b.wing_area_m2 * c_d0);
        // Induced drag of both wings, elliptic: C_Di = C_L²/(πA) on the
        // area of both wings, so D_i = W²/(½ρv²·π·span²).
        let w = b.mass_kg * G;
        let c_coef = w * w / (q * PI * b.wing_span_m.powi(2)) + kp * w * w / (q * b.wing_area_m2);
        let env = f.envelope();
        let vmp = (c_coef / (3.0 * a_coef)).powf(0.25);
        let vmr = (c_coef / a_coef).powf(0.25);
        assert!(
            (env.min_power_speed.unwrap() / vmp - 1.0).abs() < 1e-7,
            "k_p {kp}: {:?} vs {vmp}",
            env.min_power_speed
        );
        assert!(
            (env.max_range_speed.unwrap() / vmr - 1.0).abs() < 1e-7,
            "k_p {kp}: {:?} vs {vmr}",
            env.max_range_speed
        );
    }
}

#[test]
fn climb_is_zero_at_max_level_speed_and_min_speed_on_a_boundary() {
    for kappa in [0.0, 0.5, 0.8] {
        let f = Flight::new(pigeon(), stroke(kappa), 1.225, Mode::Tethered).unwrap();
        let env = f.envelope();
        let vmax = env.max_speed.unwrap();
        assert_eq!(vmax.limited_by, Limit::Power);
        let c = f.climb(vmax.value).unwrap();
        assert!(c.rate.abs() < 1e-7, "κ={kappa}: climb {} at vmax", c.rate);
        let vmin = env.min_speed.unwrap();
        let (p, s) = f.level_margins(vmin.value);
        match vmin.limited_by {
            Limit::Stall => assert!(s.abs() < 1e-8 && p >= -1e-9, "{s} {p}"),
            Limit::Power => assert!(p.abs() < 1e-8 * f.bird.power_available_w && s >= -1e-9),
            Limit::Angle | Limit::Amplitude => panic!("not a speed limit"),
        }
        // Just inside the envelope level flight is feasible, just outside not.
        let inside = f.level_margins(vmin.value * (1.0 + 1e-6));
        assert!(inside.0 >= 0.0 && inside.1 >= 0.0);
        let best = env.best_climb.unwrap();
        assert!(best.rate > 0.0 && best.speed > vmin.value && best.speed < vmax.value);
    }
}

#[test]
fn more_power_raises_max_speed_and_climb() {
    let mut prev = (0.0, 0.0);
    for pa in [5.0, 6.0, 8.0, 12.0] {
        let b = Bird {
            power_available_w: pa,
            ..pigeon()
        };
        let env = Flight::new(b, stroke(0.5), 1.225, Mode::Tethered)
            .unwrap()
            .envelope();
        let vmax = env.max_speed.unwrap().value;
        let climb = env.best_climb.unwrap().rate;
        assert!(vmax > prev.0 && climb > prev.1, "P_a = {pa}");
        prev = (vmax, climb);
    }
}

#[test]
fn twist_raises_max_speed_and_climb_and_lowers_min_speed() {
    // The paper's central result (seed abstract).
    let envs: Vec<Envelope> = [0.0, 0.4, 0.8]
        .iter()
        .map(|&k| {
            Flight::new(pigeon(), stroke(k), 1.225, Mode::Tethered)
                .unwrap()
                .envelope()
        })
        .collect();
    for w in envs.windows(2) {
        assert!(w[1].max_speed.unwrap().value > w[0].max_speed.unwrap().value);
        assert!(w[1].best_climb.unwrap().rate > w[0].best_climb.unwrap().rate);
        assert!(w[1].min_speed.unwrap().value <= w[0].min_speed.unwrap().value);
    }
}

#[test]
fn more_mass_raises_min_power_speed_and_lowers_climb() {
    let light = Flight::new(pigeon(), stroke(0.5), 1.225, Mode::Tethered)
        .unwrap()
        .envelope();
    let heavy_bird = Bird {
        mass_kg: 0.45,
        ..pigeon()
    };
    let heavy = Flight::new(heavy_bird, stroke(0.5), 1.225, Mode::Tethered)
        .unwrap()
        .envelope();
    assert!(heavy.min_power_speed.unwrap() > light.min_power_speed.unwrap());
    assert!(heavy.best_climb.unwrap().rate < light.best_climb.unwrap().rate);
}

#[test]
fn free_flight_differs_little_from_tethered() {
    // Seed abstract: "under most circumstances, the difference in
    // performance between tethered and free flights is small".
    let b = Bird {
        root_aft_m: 0.01,
        ..pigeon()
    };
    let t = Flight::new(b, stroke(0.5), 1.225, Mode::Tethered).unwrap();
    let f = t.with_mode(Mode::Free);
    for v in [8.0, 12.0, 18.0] {
        let (pt, pf) = (t.trim(v, 0.0).unwrap(), f.trim(v, 0.0).unwrap());
        let d = (pf.power_required - pt.power_required).abs() / pt.power_required;
        assert!(d < 0.05, "v = {v}: {d}");
    }
}

#[test]
fn free_envelope_is_close_to_tethered() {
    // Root at the centre of mass: the body barely moves, so every
    // characteristic speed and the best climb agree within 3 %. (This
    // once caught a climb search that took "no trim" for feasible.)
    let t = Flight::new(pigeon(), stroke(0.5), 1.225, Mode::Tethered).unwrap();
    let (et, ef) = (t.envelope(), t.with_mode(Mode::Free).envelope());
    let close = |a: f64, b: f64| (a - b).abs() < 0.03 * a.abs();
    assert!(close(
        et.min_speed.unwrap().value,
        ef.min_speed.unwrap().value
    ));
    assert!(close(
        et.max_speed.unwrap().value,
        ef.max_speed.unwrap().value
    ));
    assert!(close(
        et.min_power_speed.unwrap(),
        ef.min_power_speed.unwrap()
    ));
    assert!(close(
        et.best_climb.unwrap().rate,
        ef.best_climb.unwrap().rate
    ));
    assert!(close(
        et.best_climb.unwrap().speed,
        ef.best_climb.unwrap().speed
    ));
}

#[test]
fn the_scans_end_changes_no_envelope() {
    // The scan ends past a run of speeds needing four times the power
    // (`HOPELESS`): an assumption about the power curve's shape. The
    // envelopes must be those of the whole scan, bit for bit, for the
    // pigeon at twist ratios 0–0.9 in both models and modes (the
    // randomised sweep in the README checks more birds).
    use crate::corrections::{Corrections, Model};
    for mode in [Mode::Tethered, Mode::Free] {
        for kappa in [0.0, 0.5, 0.8, 0.9] {
            for model in [Model::Paper, Model::Corrected(Corrections::ALL)] {
                let f = Flight::new(pigeon(), stroke(kappa), 1.225, mode)
                    .unwrap()
                    .with_model(model)
                    .unwrap();
                let whole = f.envelope_scanning(f64::INFINITY);
                assert_eq!(f.envelope(), whole, "{mode:?} κ={kappa} {}", model.name());
            }
        }
    }
}

#[test]
fn with_twist_ratio_equals_a_new_flight() {
    let base = Flight::new(pigeon(), stroke(0.2), 1.225, Mode::Tethered).unwrap();
    let fresh = Flight::new(pigeon(), stroke(0.7), 1.225, Mode::Tethered).unwrap();
    let reused = base.with_twist_ratio(0.7).unwrap();
    assert_eq!(reused.trim(12.0, 0.05).ok(), fresh.trim(12.0, 0.05).ok());
    assert_eq!(reused.climb(10.0), fresh.climb(10.0));
    assert!(base.with_twist_ratio(1.5).is_err());
}

#[test]
fn a_least_power_where_the_trims_end_is_found() {
    // `edge_least_power_starling`: its level power falls toward the speed
    // where its trims begin, so its least power lies at that edge
    // (2.2334 W at 5.7275 m/s), not at the smooth minimum the scan sees
    // (2.333 W at 9.04 m/s), which the envelope reported until it searched
    // toward the edges of the scan's trims. The envelope's least-power
    // speed must be that edge: 1e-5 of the speed below it there is no
    // trim (it is bisected to 1e-6), and its cold trim needs less power
    // than any cold trim of a grid over the trims' low end (5.6–7 m/s,
    // 1e-3 m/s apart; the power falls there by about 5 W per m/s, so the
    // grid's point nearest the edge, up to 1e-3 m/s inside it, needs up to
    // 5e-3 W more, and the edge's 6e-6 m/s of tolerance costs 3e-5 W).
    let f = edge_least_power_starling();
    let v = f.envelope().min_power_speed.unwrap();
    let p = f.trim(v, 0.0).unwrap().power_required;
    let grid = (0..=1400)
        .map(|k| 5.6 + 1e-3 * k as f64)
        .filter_map(|u| f.trim(u, 0.0).ok().map(|t| (u, t.power_required)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    assert!(p < grid.1, "{v} m/s: {p} W, grid {grid:?}");
    assert!(f.trim(v * (1.0 - 1e-5), 0.0).is_err(), "{v} m/s");
}
