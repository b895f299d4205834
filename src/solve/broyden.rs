//! Broyden's (1965) method for N equations in N unknowns.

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
/// f was evaluated at, also where `x0` is the root and the Jacobian is
/// built by differences, whose points come first) and the last Jacobian;
/// None where f fails (None, or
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
    // The differences' points are evaluated before x0, so that the point
    // returned is always the last one evaluated (callers keep the state
    // of their last evaluation as the root's): a start that is already
    // the root returns at once.
    let mut columns = [[0.0; N]; N];
    if jac.is_none() {
        for (c, column) in columns.iter_mut().enumerate() {
            let mut xc = x;
            xc[c] += h[c];
            *column = eval(xc)?;
        }
    }
    let mut fx = eval(x)?;
    let mut j = jac.unwrap_or_else(|| {
        let mut j = [[0.0; N]; N];
        for (c, fc) in columns.iter().enumerate() {
            for r in 0..N {
                j[r][c] = (fc[r] - fx[r]) / h[c];
            }
        }
        j
    });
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
        let r = norm(&fx);
        if r < least {
            (least, stalled) = (r, 0);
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
    fn the_root_returned_is_the_last_point_evaluated() {
        // Callers keep the state of their last evaluation as the root's
        // (the corrected climbs' limits, the free trim's cycle). From a
        // start that is already the root, with the Jacobian by
        // differences, the differences' points must not come last: the
        // state kept would be 1e-6 off the root (the corrected climbs then
        // saw the other limit exceeded at a kink and searched afresh).
        for start in [[1.0, 2.0], [1.3, 1.7]] {
            let last = std::cell::Cell::new([f64::NAN; 2]);
            let f = |p: [f64; 2]| {
                last.set(p);
                Some([p[0] + p[1] - 3.0, p[0] * p[1] - 2.0])
            };
            let (r, _) = broyden(f, start, None, [1e-6; 2], |_| [1e-12; 2], 30).expect("converges");
            assert_eq!(r, last.get(), "from {start:?}");
            assert!(
                (r[0] - 1.0).abs() < 1e-12 && (r[1] - 2.0).abs() < 1e-12,
                "{r:?}"
            );
        }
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
