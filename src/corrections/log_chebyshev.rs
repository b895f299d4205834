//! Piecewise Chebyshev series in ln x: the stored tables of the corrected
//! model's functions of one frequency ([`streamwise_table`]'s N(ν),
//! [`section_table`]'s G(k0)).
//!
//! s = ln x on [ln min, ln max] is cut into P equal pieces; on each, mapped
//! to t ∈ [−1, 1], every entry of the function is the Chebyshev series
//! Σ′ c_j T_j(t) of T terms (c_0 halved), its coefficients from the values
//! at the piece's T Chebyshev points (`fit`). The tests of each table
//! check it against its reference between the nodes and where the pieces
//! meet; the coefficient files are written by `source` behind a
//! regenerate switch.
//!
//! [`streamwise_table`]: super::streamwise_table
//! [`section_table`]: super::section_table

use super::complex::Complex;
use super::oscillating_wake::Matrix;
use super::shed_wake::LAGGED_MODES;

/// The coefficients: per piece, per term, the E entries.
pub(super) type Table<const P: usize, const T: usize, const E: usize> = [[[f64; E]; T]; P];

/// Real numbers per term of a table of symmetric complex matrices of the
/// lagged modes: the upper triangle's real and imaginary parts.
pub(super) const MATRIX_ENTRIES: usize = LAGGED_MODES * (LAGGED_MODES + 1);

/// The (m, n ≥ m) entries of the upper triangle in the tables' order.
fn upper() -> impl Iterator<Item = (usize, usize)> {
    (0..LAGGED_MODES).flat_map(|m| (m..LAGGED_MODES).map(move |n| (m, n)))
}

/// The symmetric matrix of the upper triangle `v` ([`MATRIX_ENTRIES`]
/// real numbers), plus `diag(m)` on the diagonal.
pub(super) fn matrix_of(v: &[f64; MATRIX_ENTRIES], diag: impl Fn(usize) -> f64) -> Matrix {
    let mut a = [[Complex::default(); LAGGED_MODES]; LAGGED_MODES];
    for (k, (m, n)) in upper().enumerate() {
        let d = if m == n { diag(m) } else { 0.0 };
        let z = Complex::new(d + v[2 * k], v[2 * k + 1]);
        a[m][n] = z;
        a[n][m] = z;
    }
    a
}

/// The upper triangle of `a` less `diag(m)` on the diagonal: the inverse
/// of [`matrix_of`] for a symmetric `a`.
#[cfg(test)]
pub(super) fn entries_of(a: &Matrix, diag: impl Fn(usize) -> f64) -> [f64; MATRIX_ENTRIES] {
    let mut v = [0.0; MATRIX_ENTRIES];
    for (k, (m, n)) in upper().enumerate() {
        let d = if m == n { diag(m) } else { 0.0 };
        v[2 * k] = a[m][n].re - d;
        v[2 * k + 1] = a[m][n].im;
    }
    v
}

/// The largest |a_mn − b_mn| over the upper triangles [-].
#[cfg(test)]
pub(super) fn worst_upper(a: &Matrix, b: &Matrix) -> f64 {
    upper()
        .map(|(m, n)| (a[m][n] - b[m][n]).abs())
        .fold(0.0, f64::max)
}

/// The largest |a_mn − b_mn| over the whole matrices [-] (for matrices
/// symmetric only to rounding).
#[cfg(test)]
pub(super) fn worst(a: &Matrix, b: &Matrix) -> f64 {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .map(|(x, y)| (*x - *y).abs())
        .fold(0.0, f64::max)
}

/// The E entries at x ∈ [min, max] (x clamped into it): on x's piece, the
/// Chebyshev polynomials T_j(t) by their recurrence (bounded by 1 on
/// [−1, 1], so as stable as Clenshaw's sum), then each row of
/// coefficients added with its T_j (the entries side by side, which
/// vectorises).
pub(super) fn eval<const P: usize, const T: usize, const E: usize>(
    x: f64,
    (min, max): (f64, f64),
    c: &Table<P, T, E>,
) -> [f64; E] {
    let (s0, s1) = (min.ln(), max.ln());
    let u = ((x.ln() - s0) / (s1 - s0) * P as f64).clamp(0.0, P as f64);
    let p = (u.floor() as usize).min(P - 1);
    let t = 2.0 * (u - p as f64) - 1.0;
    let mut out = c[p][0].map(|v| 0.5 * v);
    let (mut before, mut tj) = (1.0, t);
    for cj in c[p].iter().skip(1) {
        for (o, v) in out.iter_mut().zip(cj) {
            *o += tj * v;
        }
        (before, tj) = (tj, 2.0 * t * tj - before);
    }
    out
}

/// The coefficients of `f` on [min, max] from its values at each piece's
/// Chebyshev points.
#[cfg(test)]
pub(super) fn fit<const P: usize, const T: usize, const E: usize>(
    (min, max): (f64, f64),
    f: impl Fn(f64) -> [f64; E],
) -> Box<Table<P, T, E>> {
    use std::f64::consts::PI;
    let (s0, s1) = (min.ln(), max.ln());
    let width = (s1 - s0) / P as f64;
    let mut table = Box::new([[[0.0; E]; T]; P]);
    for (p, piece) in table.iter_mut().enumerate() {
        let values: Vec<[f64; E]> = (0..T)
            .map(|k| {
                let t = (PI * (k as f64 + 0.5) / T as f64).cos();
                f((s0 + width * (p as f64 + 0.5 * (t + 1.0))).exp())
            })
            .collect();
        for (j, c) in piece.iter_mut().enumerate() {
            for (k, v) in values.iter().enumerate() {
                let weight = 2.0 / T as f64 * (j as f64 * PI * (k as f64 + 0.5) / T as f64).cos();
                for e in 0..E {
                    c[e] += weight * v[e];
                }
            }
        }
    }
    table
}

/// The Rust source of a coefficient file: the doc line `doc`, then
/// `pub(super) static COEFFICIENTS: super::Table = […];`, one row a term.
#[cfg(test)]
pub(super) fn source<const P: usize, const T: usize, const E: usize>(
    doc: &str,
    c: &Table<P, T, E>,
) -> String {
    let mut s = format!(
        "//! {doc}\n\n#[rustfmt::skip]\npub(super) static COEFFICIENTS: super::Table = [\n"
    );
    for piece in c {
        s += "[\n";
        for row in piece {
            s += "[";
            for (e, x) in row.iter().enumerate() {
                if e % 10 == 0 {
                    s += "\n";
                }
                s += &format!("{x:e},");
            }
            s += "],\n";
        }
        s += "],\n";
    }
    s + "];\n"
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_reproduces_a_smooth_function() {
        // x·ln x/(1 + x) and 1/(1 + x) on [1e-3, 1e3]: 8 pieces of 16 terms
        // reproduce them to 1e-12 between the nodes (the series of analytic
        // functions of ln x converge geometrically), and the table's
        // entries stay separate.
        let range = (1e-3, 1e3);
        let f = |x: f64| [x * x.ln() / (1.0 + x), 1.0 / (1.0 + x)];
        let c = fit::<8, 16, 2>(range, f);
        for x in [1e-3, 2.2e-3, 0.05, 0.7, 1.0, 3.3, 61.0, 999.0] {
            let (got, want) = (eval(x, range, &c), f(x));
            for e in 0..2 {
                assert!((got[e] - want[e]).abs() < 1e-12, "{x}: {got:?} {want:?}");
            }
        }
    }
}
