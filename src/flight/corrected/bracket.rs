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
/// trims): the maximum is searched for (Brent's method, to 1e-3 in Φ where
/// the excess is stationary, and to 1e-6 where that leaves the maximum
/// within 1e-3 of the need below zero) until a point where the thrust
/// suffices, and the root is bracketed below that point. What is known
/// beforehand (`hint`, [`Hint`]) shortens this: a root found by a faster
/// solve, where it lies inside the growth's bracket, narrows that bracket
/// first, by two evaluations HINT_WIDTH either side of it (which bracket
/// the root where the hint is that root); the top of a hump, where it lies
/// inside the hump's bracket, is taken as its largest excess, with no
/// search.
pub(super) fn bracketed_amplitude(
    mut excess: impl FnMut(f64) -> f64,
    start: f64,
    hint: Option<Hint>,
) -> Result<f64, NoTrim> {
    let f0 = excess(0.0);
    if f0 >= 0.0 {
        return Err(NoTrim::SteeperThanGlide);
    }
    // The last two points of the growth, (Φ, excess), before `hi`.
    let (mut before, mut lo) = ((0.0, f0), (0.0, f0));
    let mut hi = start.max(1e-6);
    let f_hi = loop {
        // NaN: no root angle within ±π/2 gives the lift at this Φ, and the
        // flap's tilt takes more of it at larger Φ.
        let f = excess(hi);
        if f.is_nan() {
            return Err(NoTrim::Lift);
        }
        if f >= 0.0 {
            break f;
        }
        let hump = lo.0 > 0.0 && lo.1 > before.1 && lo.1 > f;
        if hump {
            // A hint on the hump that brackets a root rising with Φ: the
            // smallest root, where the hump has one top.
            let inside = |h: f64| h > before.0 && h < hi;
            if let Some(Hint::Root(h)) = hint.filter(|h| inside(h.angle())) {
                let [a, b] = around(&mut excess, h);
                if a.1 < 0.0 && b.1 >= 0.0 {
                    return solve::root_from(&mut excess, a, b, 1e-13).ok_or(NoTrim::Lift);
                }
            }
            // The largest excess on the hump: first to HUMP_COARSE in Φ,
            // which fixes it to about ½f''·(10⁻³Φ)², some 10⁻⁶ of the
            // need; to 10⁻⁶ only where that is within HUMP_MARGIN of the
            // need of a positive excess. Brent's minimiser gives the
            // excess at the best point it evaluated (−∞ if none gives the
            // lift).
            let mut top_of = |(a, b): (f64, f64), tol: f64, (x, e): (f64, f64)| {
                let neg = |p: f64| {
                    let e = excess(p);
                    if e.is_nan() {
                        f64::INFINITY
                    } else {
                        -e
                    }
                };
                // Any point of positive excess brackets the root.
                let (top, neg_best) = solve::minimise_until(neg, a, b, tol, 0.0, Some((x, -e)));
                (top, -neg_best)
            };
            // From the growth's largest excess; the finer search from the
            // first one's top, within four times its tolerance (Brent's
            // method ends with the minimiser inside a bracket of twice its
            // tolerance about the point it gives). A known top needs
            // neither (NaN there: no root angle gives the lift, and the
            // hump has no root).
            let (top, best) = match hint {
                Some(Hint::Top(t)) if inside(t) => (t, excess(t)),
                _ => {
                    let (mut top, mut best) = top_of((before.0, hi), HUMP_COARSE, lo);
                    if best < 0.0 && best >= -HUMP_MARGIN * f0.abs() {
                        let w = 4.0 * HUMP_COARSE * top;
                        let near = ((top - w).max(before.0), (top + w).min(hi));
                        (top, best) = top_of(near, 1e-6, (top, best));
                    }
                    (top, best)
                }
            };
            if best >= 0.0 {
                let left = if top > lo.0 { lo } else { before };
                // Near the top the excess is about best − c·(Φ − top)²,
                // on which regula falsi creeps where best is small (next
                // to a fold, a near-double root: 15 of its 28 steps at the
                // rock pigeon's κ = 0.8). √best − √(best − excess) has the
                // same root and sign, and is about linear in Φ there.
                let lin = |e: f64| {
                    let d = best - e;
                    best.sqrt() - d.signum() * d.abs().sqrt()
                };
                let (a, b) = ((left.0, lin(left.1)), (top, lin(best)));
                return solve::root_from(|p| lin(excess(p)), a, b, 1e-13).ok_or(NoTrim::Lift);
            }
        }
        if hi >= wingbeat::FLAP_AMPLITUDE_MAX {
            return Err(NoTrim::Amplitude(hi));
        }
        (before, lo) = (lo, (hi, f));
        hi = (BRACKET_GROWTH * hi).min(wingbeat::FLAP_AMPLITUDE_MAX);
    };
    let (mut lo, mut hi) = (lo, (hi, f_hi));
    if let Some(Hint::Root(h)) = hint.filter(|h| h.angle() > lo.0 && h.angle() < hi.0) {
        // The bracket narrowed to the points either side of the hint that
        // lie inside it (a NaN among them fails the search below).
        for p in around(&mut excess, h) {
            if p.0 > lo.0 && p.0 < hi.0 {
                if p.1 < 0.0 {
                    lo = p;
                } else {
                    hi = p;
                }
            }
        }
    }
    // The root search fails only on a NaN inside the bracket (as above).
    solve::root_from(excess, lo, hi, 1e-13).ok_or(NoTrim::Lift)
}

/// What [`bracketed_amplitude`] may know of the excess beforehand.
#[derive(Debug, Clone, Copy)]
pub(super) enum Hint {
    /// A root found by a faster solve, Φ [rad].
    Root(f64),
    /// The top of a hump of ⟨T⟩(Φ), Φ [rad]: a fold's (∂⟨T⟩/∂Φ = 0),
    /// for the trims at climb angles or speeds next to it. The top moves
    /// by about as much as the angle or speed, which changes the largest
    /// excess by about the square of that, and the need by that itself.
    Top(f64),
}

impl Hint {
    /// The flap amplitude Φ of the hint [rad].
    fn angle(self) -> f64 {
        match self {
            Hint::Root(p) | Hint::Top(p) => p,
        }
    }
}

/// A step that shrinks the thrust excess by less than this factor is slow
/// [-]: the secant's about ½ next to a fold, where a step that converges
/// shrinks it a hundredfold or more.
const SLOW: f64 = 0.1;

/// The next step of the corrected trims' secant searches on the thrust
/// excess f(x), at (x1, f1) from (x0, f0) (`p0`, `p1`), with the point
/// before them, `before`: from the third point on, to the root of the
/// parabola through the three (Muller's step), which converges where the
/// root lies next to a largest thrust (a fold, where the secant's steps
/// only shrink the excess by about half). None where that parabola has no
/// root and the last step gained little (SLOW): the thrust turns over
/// short of the need, and the bracket decides.
pub(super) fn search_step(
    before: Option<(f64, f64)>,
    p0: (f64, f64),
    p1: (f64, f64),
) -> Option<f64> {
    match before.map(|p| solve::quadratic_step(p, p0, p1)) {
        Some(Some(step)) => Some(step),
        Some(None) if p1.1.abs() > SLOW * p0.1.abs() => None,
        _ => Some(solve::secant_step(p0, p1)),
    }
}

/// A thrust excess below this, relative to the lift and thrust needed, is
/// at rounding [-]: the means sum terms of that size, and about 2e-17 of
/// 0.5 is left at the rock pigeon. Next to a fold the excess is so flat in
/// Φ that rounding moves a root by more than the searches' 1e-13·Φ, and
/// they would go on in the noise.
const ROUNDING: f64 = 1e-15;

/// The thrust excess `e` [ρSv²], zero where it is at rounding (below
/// ROUNDING of the lift and thrust needed, [ρSv²]): a root to rounding,
/// which ends the trims' searches there, and still far inside
/// `trim::THRUST_TOL` (1e-8).
pub(super) fn snapped(e: f64, (lift, thrust): (f64, f64)) -> f64 {
    if e.abs() <= ROUNDING * (lift.abs() + thrust.abs()) {
        0.0
    } else {
        e
    }
}

/// The points (Φ, excess) HINT_WIDTH either side of a hint Φ = `h`.
fn around(excess: &mut impl FnMut(f64) -> f64, h: f64) -> [(f64, f64); 2] {
    [1.0 - HINT_WIDTH, 1.0 + HINT_WIDTH].map(|s| (h * s, excess(h * s)))
}

/// The half-width of the bracket tried around a hint, relative to it [-]:
/// a thousand times the free secant's last step (1e-12·Φ). Next to a fold
/// the secant also stops at an excess at rounding (`snapped`), which left
/// its root 1.5e-11 from the bracket's at the rock pigeon (κ = 0.8); a
/// hint outside costs its two evaluations only.
const HINT_WIDTH: f64 = 1e-9;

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

    /// [`bracketed_amplitude`] of `f` from 0.4 with `hint`, and how many
    /// evaluations of `f` it took.
    fn counted(f: fn(f64) -> f64, hint: Option<Hint>) -> (Result<f64, NoTrim>, usize) {
        let calls = std::cell::Cell::new(0);
        let phi = bracketed_amplitude(
            |p| {
                calls.set(calls.get() + 1);
                f(p)
            },
            0.4,
            hint,
        );
        (phi, calls.get())
    }

    #[test]
    fn bracket_finds_a_window_narrower_than_its_step() {
        // The excess 0.0025 − (Φ − 0.7)² is positive only on (0.65, 0.75);
        // growing from 0.4 by half steps over it (0.6, 0.9), and falls from
        // one step to the next: the maximum at 0.7 brackets the smallest
        // root, 0.65 (exact).
        let window = |p: f64| 0.0025 - (p - 0.7) * (p - 0.7);
        let phi = bracketed_amplitude(window, 0.4, None).unwrap();
        assert!((phi - 0.65).abs() < 1e-12, "{phi}");
        // A flat-topped window 2e-4 wide at 0.7 (a quartic, on which the
        // minimiser's parabolas converge only linearly), narrower than the
        // first search's tolerance there (7e-4): found by the finer
        // search, its smaller end 0.7 − 1e-4 (to the root's tolerance).
        let narrow = |p: f64| 1e-16 - (p - 0.7).powi(4);
        let phi = bracketed_amplitude(narrow, 0.4, None).unwrap();
        assert!((phi - (0.7 - 1e-4)).abs() < 1e-10, "{phi}");
        // A window 2e-6 wide, its top 1e-12 above the need (next to a
        // fold, where the two roots nearly merge): its smaller end, 0.7 −
        // 1e-6, to the root's tolerance, in at most 14 evaluations.
        // Regula falsi on the excess itself crept towards it from the top
        // and took 35 (9 now, with the growth's 4: the linearised excess
        // is exactly linear on this parabola).
        let calls = std::cell::Cell::new(0);
        let fold = |p: f64| {
            calls.set(calls.get() + 1);
            1e-12 - (p - 0.7) * (p - 0.7)
        };
        let phi = bracketed_amplitude(fold, 0.4, None).unwrap();
        assert!((phi - (0.7 - 1e-6)).abs() < 1e-13, "{phi}");
        assert!(calls.get() <= 14, "{} evaluations", calls.get());
        // A hint (a faster solve's root, here to 1e-12) saves steps and
        // gives the same root, on a hump and off one; a wrong hint costs
        // its two evaluations only.
        let counted = |f, hint| {
            let (phi, n) = counted(f, hint);
            (phi.unwrap(), n)
        };
        let rising: fn(f64) -> f64 = |p| p * p - 0.49;
        let hump: fn(f64) -> f64 = |p| 0.0025 - (p - 0.7) * (p - 0.7);
        for (f, root) in [(rising, 0.7), (hump, 0.65)] {
            let (plain, n) = counted(f, None);
            let (hinted, m) = counted(f, Some(Hint::Root(root * (1.0 + 1e-12))));
            let (wrong, k) = counted(f, Some(Hint::Root(root * 1.05)));
            for phi in [plain, hinted, wrong] {
                assert!((phi - root).abs() < 1e-13, "{phi} for {root}");
            }
            assert!(
                m + 2 < n && k <= n + 2,
                "{n} evaluations, {m} hinted, {k} wrong"
            );
        }
        // A maximum short of the need, and nothing after it up to π: no
        // trim.
        let short = |p: f64| -0.01 - (p - 0.7) * (p - 0.7);
        assert!(matches!(
            bracketed_amplitude(short, 0.4, None),
            Err(NoTrim::Amplitude(_))
        ));
    }

    #[test]
    fn a_known_top_is_the_humps_largest_excess() {
        // Next to a fold whose top is known (`Hint::Top`), the hump's top
        // is not searched for: the fold's window 2e-6 wide (as above) gives
        // its smaller end to the root's tolerance from the top, and a hump
        // 1e-12 short of the need has no root, in the growth's evaluations
        // (Φ = 0, then 0.4 to π by half steps: 8) and the top's; searching
        // for that top (to 1e-6, as it is so close to the need) takes eight
        // more.
        let fold: fn(f64) -> f64 = |p| 1e-12 - (p - 0.7) * (p - 0.7);
        let short: fn(f64) -> f64 = |p| -1e-12 - (p - 0.7) * (p - 0.7);
        let top = Some(Hint::Top(0.7));
        let (phi, known) = counted(fold, top);
        assert!((phi.unwrap() - (0.7 - 1e-6)).abs() < 1e-13);
        let (none, beyond) = counted(short, top);
        assert!(matches!(none, Err(NoTrim::Amplitude(_))), "{none:?}");
        let (searched, searches) = counted(short, None);
        assert!(matches!(searched, Err(NoTrim::Amplitude(_))));
        assert!(
            known <= 7 && beyond <= 9,
            "{known} and {beyond} evaluations"
        );
        assert!(searches >= beyond + 8, "{searches} evaluations searching");
    }
}
