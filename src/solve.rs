//! One-dimensional root finding and minimisation on a bracket, and
//! Broyden's method for N equations.
//!
//! Used only where the model has no algebraic answer (the climb angle at
//! which a limit becomes active, the speeds where the limits meet, the
//! minimum of the power curve, the corrected model's trims and climbs).
//! The minimisers are here; roots in `root.rs`, Broyden's method in
//! `broyden.rs`, the minimum at a crossing of two branches in
//! `crossing.rs`.

mod broyden;
mod crossing;
mod root;
pub use broyden::{broyden, Jacobian};
pub use crossing::{minimise_at_crossing, Branched};
pub use root::{newton, quadratic_step, root, root_across_jumps, root_from, secant_step};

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
    minimise_on_values_with_value(grid, values, f, tol).map(|(x, _)| x)
}

/// [`minimise_on_values`] and f at the minimiser it returns (the best
/// point evaluated, or the grid point kept).
pub fn minimise_on_values_with_value(
    grid: &[f64],
    values: &[f64],
    f: impl FnMut(f64) -> f64,
    tol: f64,
) -> Option<(f64, f64)> {
    let (k, best) = least(values)?;
    if !best.is_finite() {
        return None;
    }
    let lo = grid[k.saturating_sub(1)];
    let hi = grid[(k + 1).min(grid.len() - 1)];
    let (x, fx) = minimise_with_value(f, lo, hi, tol);
    Some(if fx.is_finite() {
        (x, fx)
    } else {
        (grid[k], best)
    })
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
        // minimum to the tolerance, in no more evaluations: on a hump of
        // the corrected thrust searched to 1e-3 from the bracket's growth,
        // [0.4, 1.05] with its largest excess at 0.6 (as
        // `corrected::bracketed_amplitude`).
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
}
