//! The bird around the wing: the default policy, the physiology against
//! afpt's published numbers, the presets flying with every default, and
//! their power curves against trims and climbs solved afresh.

mod common;

use flapline::corrections::{Corrections, Model};
use flapline::flight::{self, BirdSpec, Flight, Mode, ProfileDrag, Stroke};
use flapline::physiology::BirdType;
use flapline::presets::PRESETS;

/// A preset with its type and every other field default, flown with the
/// API's wingbeat and air defaults, its root `root_aft_m` aft.
fn preset_flight(id: &str, mode: Mode, root_aft_m: f64) -> Flight {
    let (spec, f) = common::preset_spec(id, None);
    let spec = BirdSpec {
        root_aft_m: Some(root_aft_m),
        ..spec
    };
    common::default_flight(spec, f, mode)
}

#[test]
fn every_preset_flies_level_over_a_range_of_speeds_with_the_defaults() {
    // Issue #8 item 7: with every default each preset must fly level over a
    // range of speeds, in either model and mode. "A range": the fastest
    // level speed at least 1.2 times the slowest (the mute swan, the
    // tightest, has 1.52 in the paper's model and 1.40 in the corrected
    // one, tethered).
    for p in PRESETS {
        for mode in [Mode::Tethered, Mode::Free] {
            let paper = preset_flight(p.id, mode, 0.0);
            let corrected = paper
                .with_model(Model::Corrected(Corrections::ALL))
                .unwrap();
            for f in [paper, corrected] {
                let e = f.envelope();
                let (lo, hi) = (e.min_speed.unwrap().value, e.max_speed.unwrap().value);
                assert!(
                    hi > 1.2 * lo,
                    "{} ({:?}, {mode:?}): {lo} to {hi} m/s",
                    p.id,
                    f.model()
                );
            }
        }
    }
}

#[test]
fn every_presets_power_curve_is_its_trims_and_climbs_solved_afresh() {
    // `flightPerformance` (and the page) draw the curves from trims and
    // climbs along the grid, each started from the speeds before it
    // (`Flight::level_trims_and_climbs`). On every preset, in both models
    // and modes, over twist ratios from -0.5 to 0.95, at its own mass at
    // sea level, 35 % heavier (a fat load) in air of 0.9 kg/m³ and 25 %
    // lighter in air of 0.7, each must be the trim and climb solved
    // afresh (`Flight::trim`, `Flight::climb`): found at the same speeds,
    // the climb rates within 1e-9 m/s (the climbs' angles are solved to
    // 1e-11 rad, and the grids reach about 100 m/s) and the level powers
    // within 1e-10 relative (the trims' amplitudes and root angles are
    // iterated to 1e-13; on 2026-12-17, over these presets at three masses
    // and three densities, 216 000 speeds, the largest differences were
    // 1.3e-11 m/s and 3.7e-13, after the fix of
    // `a_stall_limit_just_below_the_fold_is_the_climb`, which that run
    // found). 100 speeds over the automatic range (the API's default grid
    // has 200). The random birds of `tests/envelope_sweep.rs` are held to
    // this only in the paper's model (the corrected one's islands and
    // folds can part the two).
    let corrected = Model::Corrected(Corrections::ALL);
    for p in PRESETS {
        for mode in [Mode::Tethered, Mode::Free] {
            for kappa in [-0.5, 0.0, 0.25, 0.5, 0.7, 0.8, 0.9, 0.95] {
                for (mass, rho) in [(1.0, flight::RHO_SEA_LEVEL), (1.35, 0.9), (0.75, 0.7)] {
                    let paper = common::preset_at(p.id, mass, kappa, rho, mode);
                    for f in [paper.with_model(corrected).unwrap(), paper] {
                        let (lo, hi) = f.auto_speed_range(&f.envelope());
                        let speeds: Vec<f64> =
                            (0..100).map(|k| lo + (hi - lo) * k as f64 / 99.0).collect();
                        let grid = f.level_trims_and_climbs(&speeds);
                        for (&v, (trim, climb)) in speeds.iter().zip(&grid) {
                            let model = if f.model() == Model::Paper {
                                "paper"
                            } else {
                                "corrected"
                            };
                            let at = format!(
                                "{} ×{mass} at {rho} kg/m³ {mode:?} {model}, κ = {kappa}, {v} m/s",
                                p.id
                            );
                            let (cold_trim, cold_climb) = (f.trim(v, 0.0), f.climb(v));
                            match (trim, &cold_trim) {
                                (Ok(a), Ok(b)) => assert!(
                                    (a.power_required / b.power_required - 1.0).abs() < 1e-10,
                                    "{at}: {a:?} {b:?}"
                                ),
                                (Err(_), Err(_)) => {}
                                _ => panic!("{at}: {trim:?} against {cold_trim:?}"),
                            }
                            match (climb, cold_climb) {
                                (Some(a), Some(b)) => {
                                    assert!((a.rate - b.rate).abs() < 1e-9, "{at}: {a:?} {b:?}")
                                }
                                (None, None) => {}
                                _ => panic!("{at}: {climb:?} against {cold_climb:?}"),
                            }
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn free_and_tethered_power_differ_as_the_readme_says() {
    // README, "Free flight": at the minimum-power speed, with the root at the
    // centre of mass free and tethered power differ by under 0.3 % for every
    // preset (0.04 % for the pigeon); with the root 1 cm aft by under 2.5 %
    // (0.66 % for the pigeon). The bands are those figures rounded up.
    let diff = |id: &str, aft: f64| {
        let t = preset_flight(id, Mode::Tethered, aft);
        let f = t.with_mode(Mode::Free);
        let v = t.envelope().min_power_speed.unwrap();
        let (a, b) = (t.trim(v, 0.0).unwrap(), f.trim(v, 0.0).unwrap());
        ((b.power_required - a.power_required) / a.power_required).abs()
    };
    for p in PRESETS {
        assert!(diff(p.id, 0.0) < 0.003, "{}", p.id);
        assert!(diff(p.id, 0.01) < 0.025, "{}", p.id);
    }
    let pigeon = diff("rock_pigeon", 0.01);
    assert!(pigeon > 0.004 && pigeon < 0.009, "{pigeon}");
}

#[test]
fn resolved_muscle_power_matches_afpt() {
    // afpt 1.1.0.4, muscle fraction 0.17, default constants (issue #8):
    // the empty mass carries the muscle, so fat adds no power. Tolerance
    // 5e-5: the references have 5 to 6 significant figures.
    for (m, span, area, f, want) in [
        (0.215, 0.67, 0.0652, 5.948, 5.2335),
        (0.355, 0.67, 0.065, 7.1861, 10.0587),
        (3.575, 1.60, 0.331, 4.2751, 65.9235),
    ] {
        let b = BirdSpec::new(m, span, area).resolve(f).unwrap();
        assert!(
            (b.power_available_w / want - 1.0).abs() < 5e-5,
            "{m}: {}",
            b.power_available_w
        );
        let fat = BirdSpec {
            fat_mass_kg: Some(0.2 * m),
            ..BirdSpec::new(1.2 * m, span, area)
        };
        let bf = fat.resolve(f).unwrap();
        assert!((bf.power_available_w / b.power_available_w - 1.0).abs() < 1e-12);
        assert!(
            (bf.metabolism.basal_metabolic_rate_w / b.metabolism.basal_metabolic_rate_w - 1.0)
                .abs()
                < 1e-12
        );
    }
}

#[test]
fn bird_type_selects_frontal_area_and_basal_rate() {
    // afpt's allometries, by hand: passerine S_b = 0.0129·m^0.614,
    // BMR = 6.25·m^0.724; other S_b = 0.00813·m^0.666, BMR 3.79·m^0.723.
    let (m, b, s): (f64, f64, f64) = common::JACKDAW;
    let pas = BirdSpec {
        bird_type: Some(BirdType::Passerine),
        ..BirdSpec::new(m, b, s)
    }
    .resolve(5.948)
    .unwrap();
    let oth = BirdSpec::new(m, b, s).resolve(5.948).unwrap();
    assert!((pas.body_frontal_area_m2 - 0.0129 * m.powf(0.614)).abs() < 1e-15);
    assert!((oth.body_frontal_area_m2 - 0.00813 * m.powf(0.666)).abs() < 1e-15);
    assert!((pas.metabolism.basal_metabolic_rate_w - 6.25 * m.powf(0.724)).abs() < 1e-12);
    assert!((oth.metabolism.basal_metabolic_rate_w - 3.79 * m.powf(0.723)).abs() < 1e-12);
    assert_eq!(oth.profile_drag, ProfileDrag::Laminar);
}

#[test]
fn the_papers_inputs_give_the_papers_bird() {
    // Issue #8: a caller that passes the paper's inputs explicitly gets
    // exactly the paper model (Bird::paper, which the golden files pin).
    let (m, b, s) = common::PIGEON;
    let spec = BirdSpec {
        profile_drag_coefficient: Some(flight::DEFAULT_PROFILE_DRAG_COEFFICIENT),
        profile_drag_lift_factor: Some(0.0),
        body_frontal_area_m2: Some(flight::default_body_frontal_area(m)),
        body_drag_coefficient: Some(flight::DEFAULT_BODY_DRAG_COEFFICIENT),
        power_available_w: Some(flight::default_power_available(m)),
        ..BirdSpec::new(m, b, s)
    };
    let stroke = Stroke {
        frequency_hz: 6.0,
        twist_ratio: 0.5,
        ..Default::default()
    };
    let given = common::fly(spec, stroke, 1.225, Mode::Tethered);
    let paper = Flight::new(common::paper_pigeon(), stroke, 1.225, Mode::Tethered).unwrap();
    for v in [6.0, 11.0, 19.0] {
        assert_eq!(given.trim(v, 0.0).ok(), paper.trim(v, 0.0).ok());
        assert_eq!(given.climb(v), paper.climb(v));
    }
    assert_eq!(given.envelope(), paper.envelope());
}

#[test]
fn bad_physiology_is_refused_with_its_field() {
    let base = BirdSpec::new(0.3, 0.6, 0.06);
    let cases: [(BirdSpec, &str); 4] = [
        (
            BirdSpec {
                fat_mass_kg: Some(0.3),
                ..base
            },
            "bird.fatMassKg",
        ),
        (
            BirdSpec {
                fat_energy_density_j_kg: Some(-1.0),
                ..base
            },
            "bird.fatEnergyDensityJKg",
        ),
        (
            BirdSpec {
                muscle_fraction: Some(f64::NAN),
                ..base
            },
            "bird.muscleFraction",
        ),
        (
            BirdSpec {
                conversion_efficiency: Some(1.5),
                ..base
            },
            "bird.conversionEfficiency",
        ),
    ];
    for (spec, field) in cases {
        let e = spec.resolve(6.0).unwrap_err().to_string();
        assert!(e.contains(field), "{e}");
    }
}
