//! What both corrected trims share: the bracket on Φ that decides where
//! their fast solves fail, and the range of the mean root angle.

use crate::flight::trim::NoTrim;
use crate::solve;
use crate::wingbeat;

/// The factor by which [`bracketed_amplitude`] grows its bracket [-].
pub(super) const BRACKET_GROWTH: f64 = 1.5;

/// The relative tolerance in Φ of the first search for the largest excess
/// on a hump of ⟨T⟩(Φ) [-].
const HUMP_COARSE: f64 = 1e-3;

/// How close to zero, relative to the excess at Φ = 0 (about the thrust
/// needed), that search's largest excess must come for a finer search
/// [-]: a thousand times the first search's error in it (see
/// [`bracketed_amplitude`]).
const HUMP_MARGIN: f64 = 1e-3;

/// The flap amplitude where the thrust excess (thrust minus thrust needed,
/// increasing with Φ) vanishes, by a bracket and the Illinois method: no
/// flapping must give too little thrust (else the descent is steeper than
/// the glide), and the bracket grows from `start` by half until the thrust
/// suffices (else the amplitude needed is beyond π; where the excess is NaN
/// on the way, no root angle gives the lift there). Where the excess
/// falls from one step to the next, ⟨T⟩(Φ) has passed a maximum between
/// them (a hump: it rose to the step before), and the thrust may suffice
/// only in a window narrower than a step around it (next to a fold of the
/// trims): the maximum is found (Brent's method, to 1e-3 in Φ where the
/// excess is stationary, and to 1e-6 where that leaves the maximum within
/// 1e-3 of the need below zero) and, if the thrust suffices there, the
/// root is bracketed below it.
pub(super) fn bracketed_amplitude(
    mut excess: impl FnMut(f64) -> f64,
    start: f64,
) -> Result<f64, NoTrim> {
    let f0 = excess(0.0);
    if f0 >= 0.0 {
        return Err(NoTrim::SteeperThanGlide);
    }
    // The last two points of the growth, (Φ, excess), before `hi`.
    let (mut before, mut lo) = ((0.0, f0), (0.0, f0));
    let mut hi = start.max(1e-6);
    loop {
        // NaN: no root angle within ±π/2 gives the lift at this Φ, and the
        // flap's tilt takes more of it at larger Φ.
        let f = excess(hi);
        if f.is_nan() {
            return Err(NoTrim::Lift);
        }
        if f >= 0.0 {
            break;
        }
        let hump = lo.0 > 0.0 && lo.1 > before.1 && lo.1 > f;
        if hump {
            // The largest excess on the hump: first to HUMP_COARSE in Φ,
            // which fixes it to about ½f''·(10⁻³Φ)², some 10⁻⁶ of the
            // need; to 10⁻⁶ only where that is within HUMP_MARGIN of the
            // need of a positive excess. Brent's minimiser gives the
            // excess at the best point it evaluated (−∞ if none gives the
            // lift).
            let mut top_of = |tol: f64| {
                let neg = |p: f64| {
                    let e = excess(p);
                    if e.is_nan() {
                        f64::INFINITY
                    } else {
                        -e
                    }
                };
                let (top, neg_best) = solve::minimise_with_value(neg, before.0, hi, tol);
                (top, -neg_best)
            };
            let (mut top, mut best) = top_of(HUMP_COARSE);
            if best < 0.0 && best >= -HUMP_MARGIN * f0.abs() {
                (top, best) = top_of(1e-6);
            }
            if best >= 0.0 {
                let left = if top > lo.0 { lo.0 } else { before.0 };
                return solve::root(excess, left, top, 1e-13).ok_or(NoTrim::Lift);
            }
        }
        if hi >= wingbeat::FLAP_AMPLITUDE_MAX {
            return Err(NoTrim::Amplitude(hi));
        }
        (before, lo) = (lo, (hi, f));
        hi = (BRACKET_GROWTH * hi).min(wingbeat::FLAP_AMPLITUDE_MAX);
    }
    // The root search fails only on a NaN inside the bracket (as above).
    solve::root(excess, lo.0, hi, 1e-13).ok_or(NoTrim::Lift)
}

/// The corrected trim's root angle, if one was found (NaN: none gives the
/// lift) within ±π/2 (the accepted range of a root twist,
/// `lifting_line::ANGLE_MAX`, where the third-order angle terms still mean
/// something); a root beyond is no root.
pub(in crate::flight) fn checked_root_angle(a: f64) -> Result<f64, NoTrim> {
    if a.abs() <= crate::lifting_line::ANGLE_MAX {
        Ok(a)
    } else {
        Err(NoTrim::Lift)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bracket_finds_a_window_narrower_than_its_step() {
        // The excess 0.0025 − (Φ − 0.7)² is positive only on (0.65, 0.75);
        // growing from 0.4 by half steps over it (0.6, 0.9), and falls from
        // one step to the next: the maximum at 0.7 brackets the smallest
        // root, 0.65 (exact).
        let window = |p: f64| 0.0025 - (p - 0.7) * (p - 0.7);
        let phi = bracketed_amplitude(window, 0.4).unwrap();
        assert!((phi - 0.65).abs() < 1e-12, "{phi}");
        // A flat-topped window 2e-4 wide at 0.7 (a quartic, on which the
        // minimiser's parabolas converge only linearly), narrower than the
        // first search's tolerance there (7e-4): found by the finer
        // search, its smaller end 0.7 − 1e-4 (to the root's tolerance).
        let narrow = |p: f64| 1e-16 - (p - 0.7).powi(4);
        let phi = bracketed_amplitude(narrow, 0.4).unwrap();
        assert!((phi - (0.7 - 1e-4)).abs() < 1e-10, "{phi}");
        // A maximum short of the need, and nothing after it up to π: no
        // trim.
        let short = |p: f64| -0.01 - (p - 0.7) * (p - 0.7);
        assert!(matches!(
            bracketed_amplitude(short, 0.4),
            Err(NoTrim::Amplitude(_))
        ));
    }
}
