//! Tests of the corrected climbs against the search on full trims.

use super::super::fixtures::{corrected_pigeon, stall_below_fold_pigeon};
use super::*;

/// The pigeon in the corrected model, in both modes and at twist
/// ratios 0, 0.5 and 0.9.
pub(super) fn corrected_pigeons() -> Vec<(Mode, f64, Flight)> {
    let mut out = vec![];
    for mode in [Mode::Tethered, Mode::Free] {
        for kappa in [0.0, 0.5, 0.9] {
            let f = corrected_pigeon(kappa, mode);
            out.push((mode, kappa, f));
        }
    }
    out
}

/// The step either side of a climb angle at which the full trims are
/// checked [rad] (why: the first test).
const STEP: f64 = 1e-9;

/// The larger excess over the limits of `f`'s full trim at speed v [m/s]
/// and climb angle γ [rad] [-]. No trim is feasible below the glide (no
/// flapping needed) or where the sweep alone gives the thrust (-1), and
/// infeasible otherwise (+∞), as in `climb::excess_of`.
fn excess(f: &Flight, v: f64, g: f64) -> f64 {
    match f.excesses(v, g, None) {
        Ok((p, s)) => p.max(s),
        Err(crate::flight::NoTrim::SteeperThanGlide | crate::flight::NoTrim::SweepThrust) => -1.0,
        Err(_) => f64::INFINITY,
    }
}

#[test]
fn corrected_climbs_are_where_the_full_trims_reach_a_limit() {
    // Along a grid (each solve from the last one's solution), the climb
    // angle must be where the full trims' excess over the limits
    // (`Flight::excesses`, each trim solved on its own) changes sign,
    // with the limit that binds there. The Broyden steps end below
    // 1e-12 rad and the trims' Φ below 1e-13, so the excess, of slope
    // O(1) per radian, is checked 1e-9 rad either side, also where the
    // climb ends at the largest thrust (the amplitude limit, a jump to
    // no trim: a fold, where the trims find the last narrow window of
    // thrust by its maximum, and the climbs along the grid are solved
    // at the fold itself). The grid crosses the speeds where the limit
    // changes.
    for (mode, kappa, f) in corrected_pigeons() {
        // From 6 m/s: below, the wing needs C_L > 2.7 and ω > 2,
        // far outside the model, and the free trims' quadratic fit
        // fails erratically from one angle to the next.
        let speeds: Vec<f64> = (0..60).map(|k| 6.0 + 0.4 * k as f64).collect();
        let mut limits = std::collections::BTreeSet::new();
        for (&v, c) in speeds.iter().zip(&f.climbs(&speeds)) {
            let Some(c) = c else { continue };
            limits.insert(c.limited_by.name());
            if c.limited_by == Limit::Angle {
                continue;
            }
            let (below, above) = (excess(&f, v, c.angle - STEP), excess(&f, v, c.angle + STEP));
            // Past the largest thrust a trim may find a root on a
            // later branch of ⟨T⟩(Φ) (at κ = 0.9 the corrected
            // thrust turns over near Φ = 0.3 and the trims jump to
            // Φ ≈ 0.96, where it falls: far outside the goal
            // region's Φ ≤ 0.35), so above the amplitude limit only
            // the trim below is checked.
            let above_ok = above > 0.0 || c.limited_by == Limit::Amplitude;
            assert!(
                below <= 0.0 && above_ok,
                "{mode:?} κ={kappa} v={v}: {c:?}, excess {below} to {above}"
            );
            assert_eq!(f.classify(v, c.angle, None).limited_by, c.limited_by);
        }
        assert!(limits.len() >= 2, "{mode:?} κ={kappa}: only {limits:?}");
    }
}

/// Asserts that the climbs of `f` at `speeds` [m/s], cold and along the
/// grid, are where a limit comes to bind as the angle grows: the trims
/// STEP below hold the limits and those STEP above do not (as in the test
/// above), and that each is above `floor` [rad].
fn assert_climbs_bind_from_below(f: &Flight, speeds: &[f64], floor: f64) {
    for (&v, warm) in speeds.iter().zip(f.climbs(speeds)) {
        for c in [f.climb(v).unwrap(), warm.unwrap()] {
            let (below, above) = (excess(f, v, c.angle - STEP), excess(f, v, c.angle + STEP));
            assert!(below <= 0.0 && above > 0.0, "{v}: {c:?} {below} {above}");
            assert!(c.angle > floor, "{v}: {c:?}");
        }
    }
}

#[test]
fn a_window_of_climbs_above_a_glide_past_a_limit_ends_at_its_top() {
    // Where a glide is past a limit and flapping brings it back
    // within, the trims hold the limits in a window of climb angles.
    // The solve can land on the window's bottom, where the limit binds
    // as the angle falls: that is not the climb, the window's top is
    // (found by the sweep). Before, the bat's climbs were the bottom
    // at 15.70 m/s cold and at 16.05 m/s along a grid from 15.70 m/s.
    let f = super::super::fixtures::windowed_glide_bat();
    let speeds = [15.704431785595215, 16.049693321958994, 16.4];
    assert_climbs_bind_from_below(&f, &speeds, -0.08);
    for v in speeds {
        let general = f.climb_general(v).unwrap();
        assert!(
            (f.climb(v).unwrap().angle - general.angle).abs() < 1e-9,
            "{v}: {general:?}"
        );
    }
    // The window's bottom, at 15.70 m/s.
    let stall = |g: f64| f.excesses(15.704431785595215, g, None).unwrap().1;
    assert!(stall(-0.0871) > 0.0 && stall(-0.0868) < 0.0);
    // The diver's power window, whose bottom lies 0.63 rad below the
    // closed form's glide, where the search on full trims begins: it
    // was the climb at 82 and 84 m/s, −1.100 and −1.170 rad.
    let f = super::super::fixtures::power_window_diver();
    let speeds = [81.99833825804694, 83.8010696546848];
    assert_climbs_bind_from_below(&f, &speeds, -1.0);
    let power = |g: f64| f.excesses(speeds[0], g, None).unwrap().0;
    assert!(power(-1.10045) > 0.0 && power(-1.1) < 0.0);
    // A window 3.7 mrad wide above a stalled glide, where the closed
    // form's glide, from which the search on full trims begins, lies
    // below the corrected one (no flapping needed there: taken as within
    // the limits, so the search's bracket did not start in the window,
    // and it found no climb).
    let f = super::super::fixtures::narrow_window_passerine();
    let v = 10.850894555319847;
    assert_climbs_bind_from_below(&f, &[v], -0.1100);
    let stall = |g: f64| f.excesses(v, g, None).unwrap().1;
    assert!(stall(-0.1105) > 0.0 && stall(-0.108) < 0.0);
}

#[test]
fn a_climb_solved_on_a_later_branch_of_the_thrust_is_not_taken() {
    // The bat's cold solve started from the quasi-steady Φ = 2.30 rad and
    // ended at γ = −0.0934 rad, Φ = 1.99 rad, where stall binds on a later
    // rising branch of ⟨T⟩(Φ); the trim there takes Φ = 0.31 rad, 62 %
    // below c_l,max (found by the sweep). The climb is where the trims
    // end, at about 0.0011 rad, as the search on full trims finds.
    let f = super::super::fixtures::two_branch_corrected_bat();
    let v = 12.097290155477884;
    let c = f.climb(v).unwrap();
    let general = f.climb_general(v).unwrap();
    assert!((c.angle - general.angle).abs() < 1e-9, "{c:?} {general:?}");
    let t = f.trim(v, -0.0934).unwrap();
    assert!(t.flap_amplitude < 0.32 && t.max_section_lift < 0.4 * f.bird.max_lift_coefficient);
}

#[test]
fn a_clearly_stalled_closed_form_glide_means_no_corrected_climb() {
    // Where the closed form's glide stalls by more than the margin, the
    // corrected model's search on full trims finds no climb either (at
    // the slow end of the speeds, where the shortcut is taken).
    let mut checked = 0;
    for (mode, kappa, f) in corrected_pigeons() {
        for k in 0..30 {
            let v = 2.0 + 0.2 * k as f64;
            let stalled = f.glide_angle(v).is_some_and(|g| {
                f.glide_stall_excess(v, g) > super::super::climb::GLIDE_STALL_MARGIN
            });
            if stalled {
                checked += 1;
                assert_eq!(f.climb_general(v), None, "{mode:?} κ={kappa} v={v}");
                assert_eq!(f.climb(v), None, "{mode:?} κ={kappa} v={v}");
            }
        }
    }
    assert!(checked >= 30, "{checked}");
}

#[test]
fn a_stall_limit_just_below_the_fold_is_the_climb() {
    // `stall_below_fold_pigeon` at 19.127 m/s: the climb is where its
    // stall limit binds, 2.6e-8 rad below the fold of the thrust. The cold
    // climb took the fold (0.2531727 m/s, c_l 4.5e-4 above c_l,max there),
    // as the fold's check of the full trims, 1e-7 rad either side, passed;
    // the climbs along a grid found the stall's 0.2531722 m/s. The fold is
    // now checked at itself too. As in the first test, the limit must
    // come to bind at the climb: the full trim STEP below within the
    // limits, the one STEP above not.
    let f = stall_below_fold_pigeon();
    let v = 19.12711126929505;
    let speeds: Vec<f64> = (0..=4).map(|k| v - 0.1 * (4 - k) as f64).collect();
    let along = f.climbs(&speeds)[4];
    for c in [f.climb(v), along] {
        let Some(c) = c else {
            panic!("no climb at {v} m/s");
        };
        assert_eq!(c.limited_by, Limit::Stall, "{c:?}");
        let (below, above) = (excess(&f, v, c.angle - STEP), excess(&f, v, c.angle + STEP));
        assert!(below <= 0.0 && above > 0.0, "{c:?}: {below:e}, {above:e}");
    }
}
