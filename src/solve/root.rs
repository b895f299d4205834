//! Roots of one equation: on a bracket (the Illinois method, with
//! bisection next to a jump to no value), by Newton's method, and the
//! secant's and the parabola's steps for the trims' own searches.

/// A root of `f` in [a, b], where f(a) and f(b) differ in sign (or one is
/// zero): the Illinois variant of regula falsi (Dowell & Jarratt 1971),
/// which stays in the bracket and converges superlinearly. Stops when the
/// bracket is below `tol` relative to max(|a|, |b|, 1e-300), or when f
/// vanishes.
pub fn root(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, tol: f64) -> Option<f64> {
    let (fa, fb) = (f(a), f(b));
    root_from(f, (a, fa), (b, fb), tol)
}

/// [`root`] with f(a) = `fa` and f(b) = `fb` already known (the same
/// steps, without evaluating the ends again).
pub fn root_from(f: impl FnMut(f64) -> f64, a: (f64, f64), b: (f64, f64), tol: f64) -> Option<f64> {
    root_across_jumps(f, a, b, tol, |_| false, |_, _| None)
}

/// [`root_from`] where `f` stands for values it does not have by a marker
/// (`marked`: no trim there, beyond a jump of f): while an end of the
/// bracket is marked, its value says only which side the root is on, and
/// the bracket is bisected (regula falsi from the other end would creep
/// towards the jump, its points landing on that end's side each time).
/// Before each such bisection the caller may know the root another way
/// from the bracket (`known`, given each end and whether it is marked, the
/// end on the side of a's sign first; a climb's search: the fold of the
/// trims, solved from the trim at the feasible end); its root, where it
/// gives one, ends the search.
pub fn root_across_jumps(
    mut f: impl FnMut(f64) -> f64,
    (mut a, mut fa): (f64, f64),
    (mut b, mut fb): (f64, f64),
    tol: f64,
    marked: impl Fn(f64) -> bool,
    mut known: impl FnMut((f64, bool), (f64, bool)) -> Option<f64>,
) -> Option<f64> {
    if !(fa.is_finite() && fb.is_finite()) {
        return None;
    }
    if fa == 0.0 {
        return Some(a);
    }
    if fb == 0.0 {
        return Some(b);
    }
    if fa.signum() == fb.signum() {
        return None;
    }
    let (mut marked_a, mut marked_b) = (marked(fa), marked(fb));
    let mut side = 0i8;
    for _ in 0..200 {
        let width = (b - a).abs();
        if width <= tol * a.abs().max(b.abs()).max(1e-300) {
            break;
        }
        let mut c = (a * fb - b * fa) / (fb - fa);
        // A point within half the tolerance of an end (or on it) moves to
        // that distance, as in Brent's (1973) zeroin: where that end is the
        // root to rounding, the points would otherwise land on it and
        // bisect the other side down to the tolerance.
        let nudge = 0.5 * tol * a.abs().max(b.abs()).max(1e-300);
        if (c - a).abs() < nudge {
            c = a + nudge.copysign(b - a);
        } else if (c - b).abs() < nudge {
            c = b + nudge.copysign(a - b);
        }
        if marked_a || marked_b {
            if let Some(r) = known((a, marked_a), (b, marked_b)) {
                return Some(r);
            }
        }
        if !(c > a.min(b) && c < a.max(b)) || marked_a || marked_b {
            c = 0.5 * (a + b);
        }
        let fc = f(c);
        if !fc.is_finite() {
            return None;
        }
        if fc == 0.0 {
            return Some(c);
        }
        if fc.signum() == fb.signum() {
            (b, marked_b) = (c, marked(fc));
            fb = fc;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            (a, marked_a) = (c, marked(fc));
            fa = fc;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
    }
    Some(if fa.abs() < fb.abs() { a } else { b })
}

/// A root of `f` in [a, b] with f(a) ≤ 0 ≤ f(b), by Newton's method from
/// `x0` with `f` returning (value, derivative); a step that leaves the
/// shrinking bracket, or a bad derivative (an infinite one stands for a
/// vertical tangent), bisects instead. Stops when a
/// step is below `tol` relative to max(|x|, 1e-300).
pub fn newton(f: impl Fn(f64) -> (f64, f64), mut a: f64, mut b: f64, x0: f64, tol: f64) -> f64 {
    let mut x = x0.clamp(a, b);
    for _ in 0..100 {
        let (fx, dfx) = f(x);
        if fx == 0.0 || !fx.is_finite() {
            return x;
        }
        if fx < 0.0 {
            a = x;
        } else {
            b = x;
        }
        let mut next = x - fx / dfx;
        // A Newton step below the tolerance, on a finite derivative, has
        // converged, even where round-off puts it on the bracket's end
        // (bisecting from there would only spend evaluations).
        if dfx.is_finite()
            && (next - x).abs() <= tol * next.abs().max(1e-300)
            && next >= a
            && next <= b
        {
            return next;
        }
        if !(next > a && next < b) {
            next = 0.5 * (a + b);
        }
        if (next - x).abs() <= tol * next.abs().max(1e-300) || b - a <= tol * b.abs().max(a.abs()) {
            return next;
        }
        x = next;
    }
    x
}

/// The secant step from the points (x0, f0) and (x1, f1) to the root of
/// the line through them, −f1·(x1 − x0)/(f1 − f0); 0 where f1 = f0.
pub fn secant_step((x0, f0): (f64, f64), (x1, f1): (f64, f64)) -> f64 {
    if f1 == f0 {
        0.0
    } else {
        -f1 * (x1 - x0) / (f1 - f0)
    }
}

/// The step from x2 to the root nearest x2 of the parabola through the
/// points (x0, f0), (x1, f1), (x2, f2) (distinct x), as in Muller's (1956)
/// method: in the cancellation-free form −2f2/(b ± √(b² − 4c·f2)), the
/// sign that of b. None where the parabola has no real root (it turns over
/// short of zero).
pub fn quadratic_step(
    (x0, f0): (f64, f64),
    (x1, f1): (f64, f64),
    (x2, f2): (f64, f64),
) -> Option<f64> {
    let (d1, d2) = ((f1 - f0) / (x1 - x0), (f2 - f1) / (x2 - x1));
    let c = (d2 - d1) / (x2 - x0);
    let b = d2 + c * (x2 - x1);
    let disc = b * b - 4.0 * c * f2;
    if disc.is_nan() || disc < 0.0 {
        return None;
    }
    let den = b + disc.sqrt().copysign(b);
    (den != 0.0).then(|| -2.0 * f2 / den)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_root_from_known_ends_is_the_same_root_for_two_fewer_calls() {
        // `root_from` takes the ends' values as given: the same iterates as
        // `root` (the same root, bit for bit) with two evaluations fewer.
        let calls = std::cell::Cell::new(0);
        let f = |x: f64| {
            calls.set(calls.get() + 1);
            x.exp() - 3.0 + 0.2 * x * x
        };
        let r = root(f, 0.0, 2.0, 1e-13).unwrap();
        let n = calls.replace(0);
        let s = root_from(f, (0.0, -2.0), (2.0, f(2.0)), 1e-13).unwrap();
        assert_eq!(r, s);
        assert_eq!(calls.get(), n - 1, "{n} calls by root");
        assert!((r.exp() - 3.0 + 0.2 * r * r).abs() < 1e-12);
    }

    #[test]
    fn a_quadratic_step_is_exact_on_a_parabola() {
        // 1e-8 − (x − 0.7)²: its roots 0.7 ∓ 1e-4 nearly merge. From three
        // points below the smaller one the step lands on it (to rounding:
        // 1e-14 of the points' spacing), where the secant from the last
        // two goes a sixth of the way (to 0.6917).
        let f = |x: f64| 1e-8 - (x - 0.7) * (x - 0.7);
        let p = |x: f64| (x, f(x));
        let (x2, root) = (0.69, 0.7 - 1e-4);
        let step = quadratic_step(p(0.6), p(0.65), p(x2)).unwrap();
        assert!((x2 + step - root).abs() < 1e-14, "{}", x2 + step);
        let secant = x2 + secant_step(p(0.65), p(x2));
        assert!((root - secant) > 0.8 * (root - x2), "{secant}");
        // Where the parabola turns over short of zero, no step.
        let short = |x: f64| (x, -1e-8 - (x - 0.7) * (x - 0.7));
        assert_eq!(quadratic_step(short(0.6), short(0.65), short(0.69)), None);
    }

    #[test]
    fn a_bracket_whose_end_is_the_root_closes_at_once() {
        // One end 1e-16 from the root 0.65 of 0.0025 − (x − 0.7)² (to
        // rounding, as a trim next to a fold can give), the other 6.5e-10
        // away: the first point lands on
        // that end and moves half the tolerance off it, past the root, so
        // that the bracket closes. Bisecting the other side down to the
        // tolerance took 14 evaluations.
        let calls = std::cell::Cell::new(0);
        let g = |x: f64| 0.0025 - (x - 0.7) * (x - 0.7);
        let f = |x: f64| {
            calls.set(calls.get() + 1);
            g(x)
        };
        let (a, b) = (0.65 - 1e-16, 0.65 + 6.5e-10);
        let r = root_from(f, (a, g(a)), (b, g(b)), 1e-13).unwrap();
        assert!((r - 0.65).abs() < 1e-13, "{r}");
        assert!(calls.get() <= 2, "{} evaluations", calls.get());
    }

    #[test]
    fn a_jump_to_a_marker_is_bisected() {
        // f = −0.003 − 0.001·x below 0.3 and a marker (1, no value) from
        // there: the root is the jump. Regula falsi creeps towards it from
        // below (as a climb's search did to where the trims end next to a
        // fold, the stall excess about −0.003 there); bisection halves the
        // bracket at each step: 39 evaluations from 1 to 3e-12, where
        // regula falsi took 123.
        let f = |x: f64| if x < 0.3 { -0.003 - 0.001 * x } else { 1.0 };
        let count = |marked: fn(f64) -> bool| {
            let calls = std::cell::Cell::new(0);
            let g = |x: f64| {
                calls.set(calls.get() + 1);
                f(x)
            };
            let r = root_across_jumps(g, (0.0, -0.003), (1.0, 1.0), 1e-11, marked, |_, _| None);
            let r = r.unwrap();
            assert!((r - 0.3).abs() < 1e-11, "{r}");
            calls.get()
        };
        let (bisected, crept) = (count(|e| e == 1.0), count(|_| false));
        assert!(
            bisected <= 40 && crept > 2 * bisected,
            "{bisected} against {crept}"
        );
    }
}
