//! The streamwise wake's trailing operator N(ν) (`oscillating_wake` eq. N
//! with `streamwise_wake` eq. S) from a stored Chebyshev table, in place
//! of its quadrature at every speed.
//!
//! N(ν) depends on the span-reduced frequency ν alone: the trailing wake's
//! kernel and the modes live on the span, and neither the aspect ratio nor
//! the chord enters. So it is tabulated once. With s = ln ν on
//! [ln NU_MIN, ln NU_MAX] mapped to x ∈ [−1, 1], the change
//! ΔN(ν) = N(ν) − diag(n) is the Chebyshev series Σ′ c_j T_j(x) of
//! TERMS terms (c_0 halved), its coefficients from the values at the
//! TERMS Chebyshev points of the fine rule (`oscillating_wake`'s
//! quadrature with 96 × 48 points and a 24-point kernel rule, against the
//! per-speed rule's 32 × 16 and 16: 7e-6 off at ν = 0.5, 2e-4 at ν = 100).
//! ΔN is smooth in s (as ν → 0 it goes as ν and ν² ln ν, as ν → ∞ N goes
//! to 0, both smooth in ln ν): 64 terms reproduce the fine rule to 1.2e-7
//! in every entry on the whole range (measured, 15 points; 48 terms 8e-6,
//! 32 terms 5e-4), tested to 5e-7. N is symmetric (to rounding in the
//! quadrature); the table holds its upper triangle.
//!
//! Outside the range: below NU_MIN, ΔN = ΔN(NU_MIN)·ν/NU_MIN (its leading
//! term, O(ν); the next, O(ν² ln ν), is below 1e-5 there), so that ν = 0
//! is the quasi-steady diag(n) exactly; above NU_MAX (ω beyond 500, a
//! wingbeat far outside the model's range), N = N(NU_MAX)·NU_MAX/ν, which
//! keeps the strip limit N → 0.
//!
//! The coefficients are in `streamwise_table/coefficients.rs`, written by
//! `FLAPLINE_REGENERATE_TABLE=1 cargo test --release --lib streamwise_table`
//! and checked against the fine rule by the tests.

use super::complex::Complex;
use super::oscillating_wake::Matrix;
use super::shed_wake::LAGGED_MODES;

#[path = "streamwise_table/coefficients.rs"]
mod coefficients;

/// The tabulated range of ν [-].
pub const NU_MIN: f64 = 1e-3;
/// The tabulated range of ν [-].
pub const NU_MAX: f64 = 1e3;
/// Chebyshev terms of the table.
const TERMS: usize = 64;
/// Real numbers per term: the upper triangle of a complex 4 × 4 matrix.
const ENTRIES: usize = LAGGED_MODES * (LAGGED_MODES + 1);

/// The (m, n ≥ m) entries of the upper triangle in the table's order.
fn upper() -> impl Iterator<Item = (usize, usize)> {
    (0..LAGGED_MODES).flat_map(|m| (m..LAGGED_MODES).map(move |n| (m, n)))
}

/// ΔN on the table's range, at x ∈ [−1, 1], by Clenshaw's recurrence.
fn change_at(x: f64, c: &[[f64; ENTRIES]; TERMS]) -> Matrix {
    let (mut b1, mut b2) = ([0.0; ENTRIES], [0.0; ENTRIES]);
    for cj in c.iter().skip(1).rev() {
        for e in 0..ENTRIES {
            let b = 2.0 * x * b1[e] - b2[e] + cj[e];
            b2[e] = b1[e];
            b1[e] = b;
        }
    }
    let mut d = [[Complex::default(); LAGGED_MODES]; LAGGED_MODES];
    for (k, (m, n)) in upper().enumerate() {
        let v = |e: usize| x * b1[e] - b2[e] + 0.5 * c[0][e];
        let z = Complex::new(v(2 * k), v(2 * k + 1));
        d[m][n] = z;
        d[n][m] = z;
    }
    d
}

/// x ∈ [−1, 1] of ν on the table's range.
fn to_x(nu: f64) -> f64 {
    let (s0, s1) = (NU_MIN.ln(), NU_MAX.ln());
    ((2.0 * nu.ln() - s0 - s1) / (s1 - s0)).clamp(-1.0, 1.0)
}

/// diag(n) + `change`.
fn with_prandtl(change: Matrix) -> Matrix {
    let mut n = change;
    for (m, row) in n.iter_mut().enumerate() {
        row[m] = row[m] + Complex::real((2 * m + 1) as f64);
    }
    n
}

/// The trailing operator N(ν) of the streamwise wake at ν ≥ 0 [-] from
/// the table (diag(n) at ν = 0).
pub fn operator(nu: f64) -> Matrix {
    operator_from(nu.abs(), &coefficients::COEFFICIENTS)
}

fn operator_from(nu: f64, c: &[[f64; ENTRIES]; TERMS]) -> Matrix {
    if nu <= 0.0 {
        return with_prandtl([[Complex::default(); LAGGED_MODES]; LAGGED_MODES]);
    }
    if nu < NU_MIN {
        let d = change_at(-1.0, c);
        return with_prandtl(d.map(|row| row.map(|z| z.scale(nu / NU_MIN))));
    }
    let n = with_prandtl(change_at(to_x(nu), c));
    if nu > NU_MAX {
        return n.map(|row| row.map(|z| z.scale(NU_MAX / nu)));
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fine rule's N(ν) [-], the table's reference.
    fn fine(nu: f64) -> Matrix {
        crate::corrections::oscillating_wake::operators_with::<96, 48, 24>(
            nu,
            crate::corrections::oscillating_wake::OuterWake::Streamwise,
        )[0]
    }

    /// The coefficients from the fine rule at the Chebyshev points.
    fn fit() -> Vec<[f64; ENTRIES]> {
        use std::f64::consts::PI;
        let (s0, s1) = (NU_MIN.ln(), NU_MAX.ln());
        let values: Vec<[f64; ENTRIES]> = (0..TERMS)
            .map(|k| {
                let x = (PI * (k as f64 + 0.5) / TERMS as f64).cos();
                let n = fine((0.5 * (s0 + s1) + 0.5 * (s1 - s0) * x).exp());
                let mut v = [0.0; ENTRIES];
                for (e, (m, p)) in upper().enumerate() {
                    let diag = if m == p { (2 * m + 1) as f64 } else { 0.0 };
                    v[2 * e] = n[m][p].re - diag;
                    v[2 * e + 1] = n[m][p].im;
                }
                v
            })
            .collect();
        (0..TERMS)
            .map(|j| {
                let mut c = [0.0; ENTRIES];
                for (k, v) in values.iter().enumerate() {
                    let t = (j as f64 * PI * (k as f64 + 0.5) / TERMS as f64).cos();
                    for e in 0..ENTRIES {
                        c[e] += 2.0 / TERMS as f64 * v[e] * t;
                    }
                }
                c
            })
            .collect()
    }

    fn worst(a: &Matrix, b: &Matrix) -> f64 {
        let mut w: f64 = 0.0;
        for (ra, rb) in a.iter().zip(b) {
            for (x, y) in ra.iter().zip(rb) {
                w = w.max((*x - *y).abs());
            }
        }
        w
    }

    #[test]
    fn table_is_the_fine_rule() {
        // With FLAPLINE_REGENERATE_TABLE=1 the coefficients are written;
        // otherwise the stored table must reproduce the fine rule at points
        // between its nodes to 5e-7 (measured 1.2e-7 on 15 points: the
        // series' truncation; the entries are O(1) on the diagonal).
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/src/corrections/streamwise_table/coefficients.rs"
        );
        if std::env::var("FLAPLINE_REGENERATE_TABLE").as_deref() == Ok("1") {
            let c = fit();
            let mut s = String::from(
                "//! Generated by `FLAPLINE_REGENERATE_TABLE=1 cargo test --release --lib \
                 streamwise_table` (see `streamwise_table`): the Chebyshev coefficients of \
                 ΔN(ν), one row a term, the upper triangle's real and imaginary parts.\n\n\
                 #[rustfmt::skip]\npub(super) const COEFFICIENTS: [[f64; super::ENTRIES]; super::TERMS] = [\n",
            );
            for row in &c {
                s += "    [";
                for (e, x) in row.iter().enumerate() {
                    if e % 4 == 0 {
                        s += "\n        ";
                    }
                    s += &format!("{x:e}, ");
                }
                s += "\n    ],\n";
            }
            s += "];\n";
            std::fs::write(path, s).expect("write the table");
            return;
        }
        for nu in [1.3e-3, 0.02, 0.25, 0.9, 2.7, 11.0, 140.0, 800.0] {
            let w = worst(&operator(nu), &fine(nu));
            assert!(w < 5e-7, "ν = {nu}: {w:e}");
        }
    }

    #[test]
    fn table_limits() {
        // ν = 0 is Prandtl's diag(n) exactly; the extrapolations meet the
        // table at its ends (to rounding); N → 0 as ν → ∞ (strip theory).
        let zero = operator(0.0);
        for (m, row) in zero.iter().enumerate() {
            for (n, z) in row.iter().enumerate() {
                let d = if m == n { (2 * m + 1) as f64 } else { 0.0 };
                assert_eq!(*z, Complex::real(d));
            }
        }
        for nu in [NU_MIN, NU_MAX] {
            let (a, b) = (operator(nu * (1.0 - 1e-12)), operator(nu * (1.0 + 1e-12)));
            assert!(worst(&a, &b) < 1e-10, "ν = {nu}");
        }
        let far = operator(1e6);
        assert!(far.iter().flatten().all(|z| z.abs() < 1e-2));
        // Below the range ΔN is linear in ν.
        let (a, b) = (operator(1e-4), operator(2e-4));
        assert!((a[0][0].im * 2.0 - b[0][0].im).abs() < 1e-15);
    }
}
