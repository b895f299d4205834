//! One-dimensional root finding and minimisation on a bracket.
//!
//! Used only where the model has no algebraic answer (the climb angle at
//! which a limit becomes active, the speeds where the limits meet, the
//! minimum of the power curve).

/// A root of `f` in [a, b], where f(a) and f(b) differ in sign (or one is
/// zero): the Illinois variant of regula falsi (Dowell & Jarratt 1971),
/// which stays in the bracket and converges superlinearly. Stops when the
/// bracket is below `tol` relative to max(|a|, |b|, 1e-300), or when f
/// vanishes.
pub fn root(mut f: impl FnMut(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> Option<f64> {
    let (mut fa, mut fb) = (f(a), f(b));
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
    let mut side = 0i8;
    for _ in 0..200 {
        let width = (b - a).abs();
        if width <= tol * a.abs().max(b.abs()).max(1e-300) {
            break;
        }
        let mut c = (a * fb - b * fa) / (fb - fa);
        if !(c > a.min(b) && c < a.max(b)) {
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
            b = c;
            fb = fc;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            a = c;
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

/// The minimiser of a unimodal `f` on [a, b] by golden-section search, to
/// `tol` relative in x.
pub fn minimise(mut f: impl FnMut(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> f64 {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let mut c = b - g * (b - a);
    let mut d = a + g * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..300 {
        if (b - a).abs() <= tol * (a.abs() + b.abs()) * 0.5 {
            break;
        }
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = f(d);
        }
    }
    0.5 * (a + b)
}

/// Minimise `f` by a scan of `grid`, then golden section between the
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
    mut f: impl FnMut(f64) -> f64,
    tol: f64,
) -> Option<f64> {
    let (k, best) = values
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))?;
    if !best.is_finite() {
        return None;
    }
    let lo = grid[k.saturating_sub(1)];
    let hi = grid[(k + 1).min(grid.len() - 1)];
    let x = minimise(&mut f, lo, hi, tol);
    Some(if f(x).is_finite() { x } else { grid[k] })
}

#[cfg(test)]
mod tests {
    use super::*;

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
