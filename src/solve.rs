//! One-dimensional root finding and minimisation on a bracket, and
//! Broyden's method for N equations.
//!
//! Used only where the model has no algebraic answer (the climb angle at
//! which a limit becomes active, the speeds where the limits meet, the
//! minimum of the power curve, the corrected model's trims and climbs).

mod crossing;
pub use crossing::{minimise_at_crossing, Branched};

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
    root_across_jumps(f, a, b, tol, |_| false)
}

/// [`root_from`] where `f` stands for values it does not have by a marker
/// (`marked`: no trim there, beyond a jump of f): while an end of the
/// bracket is marked, its value says only which side the root is on, and
/// the bracket is bisected (regula falsi from the other end would creep
/// towards the jump, its points landing on that end's side each time).
pub fn root_across_jumps(
    mut f: impl FnMut(f64) -> f64,
    (mut a, mut fa): (f64, f64),
    (mut b, mut fb): (f64, f64),
    tol: f64,
    marked: impl Fn(f64) -> bool,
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

/// The minimiser of a unimodal `f` on [a, b], to `tol` relative in x, by
/// Brent's (1973, ch. 5) method: a parabola through the three best points
/// where it steps inside the bracket and by less than half the step
/// before last, a golden-section step otherwise. Superlinear on a smooth
/// minimum: 8 evaluations to 1e-6 from a bracket of 14 %, where golden
/// sections alone take 24. A tolerance below √ε ≈ 1e-8 buys little (f
/// then changes by rounding only) and costs evaluations. Infinite values
/// (no trim there) only ever take golden-section steps.
pub fn minimise(f: impl FnMut(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
    minimise_with_value(f, a, b, tol).0
}

/// [`minimise`] and f at the minimiser it returns, the best point it
/// evaluated (the last of equal values: it moves to a point no worse),
/// without evaluating it again.
pub fn minimise_with_value(f: impl FnMut(f64) -> f64, a: f64, b: f64, tol: f64) -> (f64, f64) {
    minimise_until(f, a, b, tol, f64::NEG_INFINITY, None)
}

/// [`minimise_with_value`] that stops at the first point where f is at or
/// below `enough` (that point and its value): for a caller that needs only
/// a point below a level, not the minimiser. The search starts from the
/// point `start` inside the bracket with its value, where the caller has
/// one (a good guess saves steps), or from the golden section.
pub fn minimise_until(
    mut f: impl FnMut(f64) -> f64,
    a: f64,
    b: f64,
    tol: f64,
    enough: f64,
    start: Option<(f64, f64)>,
) -> (f64, f64) {
    const GOLDEN: f64 = 0.381_966_011_250_105_1; // (3 − √5)/2
    let (mut a, mut b) = (a.min(b), a.max(b));
    let (mut x, mut fx) = match start.filter(|s| s.0 > a && s.0 < b) {
        Some(s) => s,
        None => {
            let x = a + GOLDEN * (b - a);
            (x, f(x))
        }
    };
    let (mut w, mut v) = (x, x);
    if fx <= enough {
        return (x, fx);
    }
    let (mut fw, mut fv) = (fx, fx);
    // The last step d and the one before it, e.
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..300 {
        let mid = 0.5 * (a + b);
        let tol1 = 0.5 * tol * x.abs() + 1e-300;
        if (x - mid).abs() <= 2.0 * tol1 - 0.5 * (b - a) {
            break;
        }
        let golden_step = |x: f64| if x >= mid { a - x } else { b - x };
        let mut parabolic = false;
        if e.abs() > tol1 {
            // The parabola through (v, fv), (w, fw), (x, fx): its vertex
            // is x + p/q.
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            if p.is_finite()
                && q.is_finite()
                && p.abs() < (0.5 * q * e).abs()
                && p > q * (a - x)
                && p < q * (b - x)
            {
                e = d;
                d = p / q;
                let u = x + d;
                if u - a < 2.0 * tol1 || b - u < 2.0 * tol1 {
                    d = tol1.copysign(mid - x);
                }
                parabolic = true;
            }
        }
        if !parabolic {
            e = golden_step(x);
            d = GOLDEN * e;
        }
        let u = if d.abs() >= tol1 {
            x + d
        } else {
            x + tol1.copysign(d)
        };
        let fu = f(u);
        if fu <= enough {
            return (u, fu);
        }
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    (x, fx)
}

/// Minimise `f` by a scan of `grid`, then [`minimise`] between the
/// neighbours of the best grid point, to `tol` relative. None if `f` is
/// infinite everywhere on the grid. Where `f` stops being finite next to
/// the best grid point, the search can slide off the edge: the grid point
/// is kept then.
pub fn minimise_on_grid(grid: &[f64], f: impl Fn(f64) -> f64, tol: f64) -> Option<f64> {
    let values: Vec<f64> = grid.iter().map(|&v| f(v)).collect();
    minimise_on_values(grid, &values, f, tol)
}

/// [`minimise_on_grid`] with `f` already evaluated on the grid (`values`),
/// for several minimisations of functions of one costly evaluation.
pub fn minimise_on_values(
    grid: &[f64],
    values: &[f64],
    f: impl FnMut(f64) -> f64,
    tol: f64,
) -> Option<f64> {
    let (k, best) = least(values)?;
    if !best.is_finite() {
        return None;
    }
    let lo = grid[k.saturating_sub(1)];
    let hi = grid[(k + 1).min(grid.len() - 1)];
    let (x, fx) = minimise_with_value(f, lo, hi, tol);
    Some(if fx.is_finite() { x } else { grid[k] })
}

/// The index and value of the least of `values` (by total order, so that
/// NaN sorts last and −∞ first), None if there are none.
pub fn least(values: &[f64]) -> Option<(usize, f64)> {
    values
        .iter()
        .copied()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(&b.1))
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

/// The coefficients [c0, c1, c2, c3] of the cubic c0 + c1·x + c2·x² + c3·x³
/// through the four points (x_i, y_i) (distinct x_i): Newton's divided
/// differences, then the Newton form multiplied out (the tests' check
/// that the corrected free lift is a cubic in the root angle).
#[cfg(test)]
pub(crate) fn cubic_through(x: [f64; 4], y: [f64; 4]) -> [f64; 4] {
    let mut d = y;
    for level in 1..4 {
        for i in (level..4).rev() {
            d[i] = (d[i] - d[i - 1]) / (x[i] - x[i - level]);
        }
    }
    // p = d0 + (x − x0)(d1 + (x − x1)(d2 + (x − x2)·d3)), by Horner's rule
    // on the coefficient arrays.
    let mut c = [d[3], 0.0, 0.0, 0.0];
    for k in (0..3).rev() {
        // c ← c·(x − x_k) + d_k
        let mut next = [0.0; 4];
        for j in 0..4 {
            next[j] = -x[k] * c[j] + if j > 0 { c[j - 1] } else { 0.0 };
        }
        next[0] += d[k];
        c = next;
    }
    c
}

/// An N × N Jacobian, rows the equations and columns the unknowns.
pub type Jacobian<const N: usize> = [[f64; N]; N];

/// The solution d of J·d = b by Gaussian elimination with partial
/// pivoting, or None where J is singular (a zero or non-finite pivot).
fn linear_solve<const N: usize>(mut j: Jacobian<N>, mut b: [f64; N]) -> Option<[f64; N]> {
    for c in 0..N {
        let p = (c..N).max_by(|&x, &y| j[x][c].abs().total_cmp(&j[y][c].abs()))?;
        j.swap(c, p);
        b.swap(c, p);
        let pivot = j[c][c];
        if !(pivot.is_finite() && pivot != 0.0) {
            return None;
        }
        let row = j[c];
        for r in c + 1..N {
            let m = j[r][c] / pivot;
            for (x, y) in j[r][c..].iter_mut().zip(&row[c..]) {
                *x -= m * y;
            }
            b[r] -= m * b[c];
        }
    }
    let mut d = [0.0; N];
    for r in (0..N).rev() {
        let tail: f64 = (r + 1..N).map(|k| j[r][k] * d[k]).sum();
        d[r] = (b[r] - tail) / j[r][r];
    }
    d.iter().all(|v| v.is_finite()).then_some(d)
}

/// A root of N equations f(x) = 0 in N unknowns by Broyden's (1965)
/// method from `x0`, with the Jacobian `jac` or, if None, forward
/// differences of steps `h`. Converged when each component of the next
/// step, −J⁻¹f at the last point, is within `tol` of that point (an
/// absolute bound per unknown, from the point): the point is then the
/// root to about that step, and the step is not taken (a converged step's
/// change of f is mostly rounding, and would spoil the Jacobian that the
/// caller may start its next solve from). Returns the root (the last point
/// f was evaluated at) and the last Jacobian; None where f fails (None, or
/// a value not finite), the Jacobian is singular, `steps` steps do not
/// converge, or STALL steps in a row do not lower the least residual
/// (its 2-norm) reached so far: where there is no root nearby (past a fold
/// of the equations), the steps wander without end.
pub fn broyden<const N: usize>(
    mut f: impl FnMut([f64; N]) -> Option<[f64; N]>,
    x0: [f64; N],
    jac: Option<Jacobian<N>>,
    h: [f64; N],
    tol: impl Fn([f64; N]) -> [f64; N],
    steps: usize,
) -> Option<([f64; N], Jacobian<N>)> {
    let mut eval = |x: [f64; N]| f(x).filter(|r| r.iter().all(|v| v.is_finite()));
    let mut x = x0;
    let mut fx = eval(x)?;
    let mut j = match jac {
        Some(j) => j,
        None => {
            let mut j = [[0.0; N]; N];
            for c in 0..N {
                let mut xc = x;
                xc[c] += h[c];
                let fc = eval(xc)?;
                for r in 0..N {
                    j[r][c] = (fc[r] - fx[r]) / h[c];
                }
            }
            j
        }
    };
    let norm = |f: &[f64; N]| f.iter().map(|v| v * v).sum::<f64>();
    let (mut least, mut stalled) = (norm(&fx), 0);
    for _ in 0..=steps {
        let d = linear_solve(j, fx.map(|v| -v))?;
        let t = tol(x);
        if (0..N).all(|k| d[k].abs() <= t[k]) {
            return Some((x, j));
        }
        let next: [f64; N] = std::array::from_fn(|k| x[k] + d[k]);
        let fn_ = eval(next)?;
        // Broyden's update: J += (Δf − J·Δx)·Δxᵀ/(Δx·Δx) (the step is not
        // zero: it exceeds the tolerance).
        let dd: f64 = d.iter().map(|v| v * v).sum();
        for (row, (fr, f0)) in j.iter_mut().zip(fn_.iter().zip(&fx)) {
            let jd: f64 = row.iter().zip(&d).map(|(a, b)| a * b).sum();
            let u = (fr - f0) - jd;
            for (a, dk) in row.iter_mut().zip(&d) {
                *a += u * dk / dd;
            }
        }
        (x, fx) = (next, fn_);
        if norm(&fx) < least {
            (least, stalled) = (norm(&fx), 0);
        } else {
            stalled += 1;
            if stalled >= STALL {
                return None;
            }
        }
    }
    None
}

/// Steps of [`broyden`] in a row that may fail to lower its least residual
/// before it gives up.
const STALL: usize = 6;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cubic_through_four_points_is_the_cubic() {
        // A cubic is its own interpolant: the coefficients back to 1e-13
        // (rounding of the differences over nodes 0.1 apart, with values
        // of order 1), and a quadratic gives c3 = 0 to the same.
        let c = [0.3, 5.1, -0.7, -0.8];
        let p = |x: f64| c[0] + x * (c[1] + x * (c[2] + x * c[3]));
        let x = [0.05, 0.15, -0.05, 0.25];
        let got = cubic_through(x, x.map(p));
        for (g, e) in got.iter().zip(c) {
            assert!((g - e).abs() < 1e-13, "{got:?}");
        }
        let q = |x: f64| 1.0 - 2.0 * x + 0.5 * x * x;
        let got = cubic_through(x, x.map(q));
        assert!(
            got[3].abs() < 1e-13 && (got[2] - 0.5).abs() < 1e-13,
            "{got:?}"
        );
    }

    #[test]
    fn brent_minimises_smooth_curves_in_few_evaluations() {
        // A power-curve-like f(v) = v³ + 1/v (minimum at 3^(−1/4)) from a
        // bracket of ±7 % about it, as the envelope's grid gives: to 1e-8
        // relative (as far as f's rounding fixes it) in under 20
        // evaluations, and to 1e-6 in under 10 (golden sections alone need
        // log(0.14/tol)/log(1.618): 34 and 24).
        let exact = 3f64.powf(-0.25);
        for (tol, most) in [(1e-8, 20), (1e-6, 10)] {
            let mut calls = 0;
            let m = minimise(
                |v| {
                    calls += 1;
                    v.powi(3) + 1.0 / v
                },
                0.93 * exact,
                1.07 * exact,
                tol,
            );
            assert!((m / exact - 1.0).abs() < 2.0 * tol, "{m} vs {exact}");
            assert!(calls < most, "tol {tol}: {calls} evaluations");
        }
        // No trim (an infinite value) on part of the bracket: the search
        // still finds the finite minimum, here on its edge at x = 1.
        let edge = minimise(
            |x| if x < 1.0 { f64::INFINITY } else { x * x },
            0.0,
            3.0,
            1e-10,
        );
        assert!((edge - 1.0).abs() < 1e-9, "{edge}");
    }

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
    fn a_minimisation_until_a_level_stops_at_the_first_point_below_it() {
        // (x − 1)² − 0.01 on [0, 3]: the first point at or below 0 ends
        // the search, before the minimum is found to 1e-10; with no level
        // it is `minimise_with_value`, the same point and value.
        let calls = std::cell::Cell::new(0);
        let f = |x: f64| {
            calls.set(calls.get() + 1);
            (x - 1.0).powi(2) - 0.01
        };
        let (x, fx) = minimise_until(f, 0.0, 3.0, 1e-10, 0.0, None);
        let n = calls.replace(0);
        assert!(fx <= 0.0 && fx == f(x), "{x} {fx}");
        calls.set(0);
        let full = minimise_with_value(f, 0.0, 3.0, 1e-10);
        assert!(n < calls.get(), "{n} against {}", calls.get());
        assert_eq!(
            minimise_until(f, 0.0, 3.0, 1e-10, f64::NEG_INFINITY, None),
            full
        );
        // From a start (with its value, not evaluated again), the same
        // minimum to the tolerance, in no more evaluations: on a hump of the corrected thrust
        // searched to 1e-3 from the bracket's growth, [0.4, 1.05] with its
        // largest excess at 0.6 (as `corrected::bracketed_amplitude`).
        for start in [0.6, 0.69, 0.9] {
            let hump = |x: f64| (x - 0.7).powi(2) + 0.1 * (x - 0.7).powi(3);
            calls.set(0);
            let g = |x: f64| {
                calls.set(calls.get() + 1);
                hump(x)
            };
            let (x, _) = minimise_until(g, 0.4, 1.05, 1e-3, f64::NEG_INFINITY, None);
            let n_golden = calls.replace(0);
            let s = Some((start, hump(start)));
            let (y, _) = minimise_until(g, 0.4, 1.05, 1e-3, f64::NEG_INFINITY, s);
            for m in [x, y] {
                assert!((m - 0.7).abs() < 2e-3 * 0.7, "{m} from {start}");
            }
            assert!(
                calls.get() <= n_golden,
                "{} against {n_golden}",
                calls.get()
            );
        }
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
            let r = root_across_jumps(g, (0.0, -0.003), (1.0, 1.0), 1e-11, marked).unwrap();
            assert!((r - 0.3).abs() < 1e-11, "{r}");
            calls.get()
        };
        let (bisected, crept) = (count(|e| e == 1.0), count(|_| false));
        assert!(
            bisected <= 40 && crept > 2 * bisected,
            "{bisected} against {crept}"
        );
    }

    #[test]
    fn a_minimum_on_a_grid_is_not_evaluated_twice() {
        // `minimise_on_values` keeps the value at the minimiser it returns
        // (a point Brent's method evaluated): as many calls as `minimise`
        // makes on the same bracket, and the same minimiser.
        let (grid, calls) = ([0.5f64, 0.8, 1.1, 1.4], std::cell::Cell::new(0));
        let f = |v: f64| {
            calls.set(calls.get() + 1);
            v.powi(3) + 1.0 / v
        };
        let values = grid.map(|v| v.powi(3) + 1.0 / v);
        let m = minimise_on_values(&grid, &values, f, 1e-8).unwrap();
        let n = calls.replace(0);
        assert_eq!(m, minimise(f, 0.5, 1.1, 1e-8));
        assert_eq!(calls.get(), n);
        // The value at the minimiser, as Brent's method kept it, is f there.
        let (x, fx) = minimise_with_value(f, 0.5, 1.1, 1e-8);
        assert_eq!((x, fx), (m, f(m)));
    }

    #[test]
    fn roots_and_minima() {
        let r = root(|x| x * x * x - 2.0, 0.0, 3.0, 1e-14).unwrap();
        assert!((r - 2f64.cbrt()).abs() < 1e-13);
        assert!(root(|x| x * x + 1.0, -1.0, 1.0, 1e-12).is_none());
        let m = minimise(
            |x| (x - 1.3).powi(2) + 0.1 * (x - 1.3).powi(4),
            0.0,
            5.0,
            1e-10,
        );
        assert!((m - 1.3).abs() < 1e-8);
        let n = newton(|x| (x * x * x - 2.0, 3.0 * x * x), 0.0, 3.0, 0.0, 1e-14);
        assert!((n - 2f64.cbrt()).abs() < 1e-13);
        // An infinite derivative (a vertical tangent, here at the start)
        // bisects rather than stopping on the zero-length step it gives.
        let sqrt_root = newton(
            |x: f64| {
                let r = x.max(0.0).sqrt();
                (r - 0.5, if r > 0.0 { 0.5 / r } else { f64::INFINITY })
            },
            -1.0,
            1.0,
            0.0,
            1e-14,
        );
        assert!((sqrt_root - 0.25).abs() < 1e-13, "{sqrt_root}");
        // A kinked function still converges to its corner.
        let k = minimise(|x: f64| (x - 0.7).abs(), 0.0, 2.0, 1e-10);
        assert!((k - 0.7).abs() < 1e-9);
    }

    #[test]
    fn broyden_solves_nonlinear_systems() {
        // x² + y² = 4 and x·y = 1: the root near (1.93, 0.52) is
        // x = √(2 + √3), y = 1/x (from (x² + y²)² − 4(xy)² = (x² − y²)²).
        let x = (2.0 + 3f64.sqrt()).sqrt();
        let f = |p: [f64; 2]| Some([p[0] * p[0] + p[1] * p[1] - 4.0, p[0] * p[1] - 1.0]);
        let (r, _) =
            broyden(f, [1.8, 0.6], None, [1e-7, 1e-7], |_| [1e-14, 1e-14], 30).expect("converges");
        assert!(
            (r[0] - x).abs() < 1e-12 && (r[1] - 1.0 / x).abs() < 1e-12,
            "{r:?}"
        );
        // A singular Jacobian (f independent of y) is refused.
        let g = |p: [f64; 2]| Some([p[0] - 1.0, p[0] - 2.0]);
        assert!(broyden(g, [0.0, 0.0], None, [1e-6, 1e-6], |_| [1e-12; 2], 10).is_none());
        // Three equations: x + y + z = 6, x·y·z = 6, x² + y² + z² = 14 has
        // the root (1, 2, 3) near (1.1, 1.9, 3.05).
        let f3 = |p: [f64; 3]| {
            Some([
                p[0] + p[1] + p[2] - 6.0,
                p[0] * p[1] * p[2] - 6.0,
                p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - 14.0,
            ])
        };
        let (r, _) =
            broyden(f3, [1.1, 1.9, 3.05], None, [1e-7; 3], |_| [1e-14; 3], 40).expect("converges");
        for (x, y) in r.iter().zip([1.0, 2.0, 3.0]) {
            assert!((x - y).abs() < 1e-12, "{r:?}");
        }
        // No root: x² + y² = −0.01 (a fold passed, as where the thrust
        // needed is more than the wing gives). The steps wander; the solve
        // gives up once STALL of them have not lowered the residual, long
        // before its 200 steps.
        let calls = std::cell::Cell::new(0);
        let none = |p: [f64; 2]| {
            calls.set(calls.get() + 1);
            Some([p[0] * p[0] + p[1] * p[1] + 0.01, p[0] - p[1]])
        };
        assert!(broyden(none, [0.3, 0.2], None, [1e-7; 2], |_| [1e-14; 2], 200).is_none());
        assert!(calls.get() < 50, "{} evaluations", calls.get());
    }

    #[test]
    fn broyden_hands_on_a_jacobian_that_serves_the_next_solve() {
        // Along a grid each solve starts from the last root and Jacobian.
        // Solved to rounding (tolerance 1e-16: the last steps are noise),
        // the Jacobian handed on must still be close to the true one at
        // the root, within 10 % in every entry (the secant updates of a
        // smooth system), and the next, shifted problem must converge from
        // it in a few steps (measured 4; allowed 6). A Jacobian updated
        // with the noise of a converged step is off by O(1) (measured: the
        // entry ∂f2/∂x 2.18 against 0.52) and fails.
        let f =
            |c: f64| move |p: [f64; 2]| Some([p[0] * p[0] + p[1] * p[1] - c, p[0] * p[1] - 1.0]);
        let tight = |p: [f64; 2]| p.map(|v| 1e-16 * v.abs());
        let (r, j) = broyden(f(4.0), [1.8, 0.6], None, [1e-7, 1e-7], tight, 60).expect("converges");
        let exact = [[2.0 * r[0], 2.0 * r[1]], [r[1], r[0]]];
        for (row, want) in j.iter().zip(&exact) {
            for (a, b) in row.iter().zip(want) {
                assert!((a - b).abs() <= 0.1 * b.abs(), "{j:?} vs {exact:?}");
            }
        }
        let loose = |p: [f64; 2]| p.map(|v| 1e-12 * v.abs());
        broyden(f(4.01), r, Some(j), [1e-7, 1e-7], loose, 6).expect("converges from the last root");
    }
}
