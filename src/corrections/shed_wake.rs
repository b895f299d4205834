//! The shed wake: an unsteady (Theodorsen-type) lag of the circulation.
//!
//! The paper's lifting line is quasi-steady: the circulation follows the
//! angle of attack with no delay, as if the vorticity shed at the trailing
//! edge as the circulation changes had no effect. Theodorsen (1935, NACA
//! Report 496, eq. for C(k) on p. 8) gives the lag of the circulatory lift
//! of a two-dimensional section oscillating at reduced frequency
//! k = ωb/v (b the semichord):
//!
//! C(k) = H1⁽²⁾(k) / (H1⁽²⁾(k) + i·H0⁽²⁾(k)),  H_n⁽²⁾ = J_n − i·Y_n,
//!
//! for a motion ∝ e^{iωt}. C(0) = 1, C(∞) = ½.
//!
//! Finite wing. Inside the lifting line, the section relation
//! Γ = ½·a·c·(α − α_i) becomes Γ̂ = ½·a·c·C(k)·(α̂ − α̂_i) for the complex
//! amplitude of each harmonic, with each section's own reduced frequency
//! k(y) = ω·c(y)/2 = k0·sinθ (k0 = 4ω/(πA) on the root semichord; time in
//! s/v, so ω is already reduced). The trailing (spanwise) vortices stay
//! quasi-steady; only the shed wake's lag enters, and more weakly the
//! larger the induced part of the angle of attack. In Fourier form the
//! modes couple through the spanwise variation of C: [`lag_matrix`] solves
//! the Galerkin system over the first LAGGED_MODES odd modes. The same
//! construction is the low-frequency unsteady lifting line of Phlips, East
//! & Pratt (1981) and James (1975) to first order in the shed wake's
//! strength, with the section's C(k) in place of their A-dependent kernel.
//!
//! With a uniform C the matrix is diagonal: the harmonic of a_n is
//! multiplied by
//!
//! R_n = A_n(C)/A_n(1) = (A·E + 2n)·C / (A·E + 2n·C)   (this module's eq. R),
//!
//! with R_1 → C as A → ∞ (strip theory) and R_n → 1 as n → ∞
//! ([`mode_factor`], kept as the tests' reference).
//!
//! Harmonic j of the wingbeat has j·k at every section.
//!
//! Limits: ω → 0 gives k → 0, C → 1 and K = diag(A_n): the paper's model.

use std::f64::consts::PI;

use super::complex::Complex;
use super::finite_wing_lag;
use super::oscillating_wake::{prandtl, Matrix};

/// Modes n = 1, 3, …, 2·LAGGED_MODES − 1 carry the lag; higher modes stay
/// quasi-steady. For the paper's linear drives the change of mode n is
/// ∝ (R_n − 1)·(its share of a load), with |R_n − 1| ≤ A·E·|C − 1|/(2n)
/// and shares falling as n⁻⁵ or faster. The corrected model's other drives
/// (the third-order angle terms, the pitch rate) and the streamwise wake's
/// coupling of the modes converge more slowly: measured on the validation
/// grid (2026-12-16, every correction), a fifth lagged mode moves the
/// power by up to 4e-4 (ΔP by 0.04 points) and the flapping thrust by up
/// to 0.10 points of ΔT*, the lift by under 2e-9 (a sixth, with tables not
/// checked for six modes, by about a seventh of that). Three modes instead
/// of four would move the power by up to 7e-4 (ΔP by 0.07 points) and ΔT*
/// by 0.03 points, for 19 % less tethered work (not taken).
pub const LAGGED_MODES: usize = 4;

/// Quadrature points on 0 < θ < π/2 of the spanwise lag matrix (the
/// midpoint rule on a π-periodic integrand whose only kink, at θ = 0, is
/// damped by the modes' sin nθ·sin mθ ∝ θ²; 16 points agree with 512 to
/// 5e-6 in every entry, 2.5e-5 of the leading K_11 ≈ 0.2, tested).
pub(super) const SPAN_POINTS: usize = 16;

/// The lag of the circulation's harmonic with the reduced frequency of
/// each section, k(θ) = k0·sinθ (k0 = ωc0/2 = 4ω/(πA), the root
/// semichord's): the lifting line with the section slope a·C(k(θ)) in
/// Fourier form, Σ_n a_n [(πA/ã(θ)) + n] sin nθ = α sinθ, projected on
/// sin mθ (Galerkin, over the first LAGGED_MODES odd modes), is
/// Σ_n [(A·E/2)·G_mn + n δ_mn] a_n = d_m with
/// G_mn = (2/π)∫₀^π sin nθ sin mθ / C(k0 sinθ) dθ (midpoint rule, 32
/// points on each half; C is smooth there). Returns K = [(A·E/2)G + N]⁻¹,
/// a_harmonic = K·d_harmonic. With C ≡ 1, K = diag(A_n): the paper's
/// modes; with C uniform it is diag(A_n·R_n) (eq. R).
pub fn lag_matrix(series_aspect: f64, k0: f64) -> [[Complex; LAGGED_MODES]; LAGGED_MODES] {
    lag_matrix_with(series_aspect, k0, None, SPAN_POINTS)
}

/// [`lag_matrix`] at each of the root reduced frequencies `k0s` (the same
/// matrices, the modes' sines shared). With `finite_wing` = Some(A) each
/// section's C(k) is the finite wing's C_A(k) of
/// [`finite_wing_lag`] (eq. A) for aspect ratio A. With `trailing` =
/// Some(N) the quasi-steady trailing operator diag(n) of harmonic j is
/// replaced by N[j] ([`oscillating_wake`](super::oscillating_wake) eq. N).
pub fn lag_matrices<const J: usize>(
    series_aspect: f64,
    k0s: [f64; J],
    finite_wing: Option<f64>,
    trailing: Option<&[Matrix; J]>,
) -> [Matrix; J] {
    lag_matrices_with(series_aspect, k0s, finite_wing, trailing, SPAN_POINTS)
}

fn lag_matrix_with(series_aspect: f64, k0: f64, finite_wing: Option<f64>, points: usize) -> Matrix {
    let [k] = lag_matrices_with(series_aspect, [k0], finite_wing, None, points);
    k
}

fn lag_matrices_with<const J: usize>(
    series_aspect: f64,
    k0s: [f64; J],
    finite_wing: Option<f64>,
    trailing: Option<&[Matrix; J]>,
    points: usize,
) -> [Matrix; J] {
    // The model's rule from its stored table where it has one.
    let gs = match finite_wing {
        None if points == SPAN_POINTS => k0s.map(|k0| {
            super::section_table::matrix(k0)
                .unwrap_or_else(|| section_matrices([k0], None, points)[0])
        }),
        _ => section_matrices(k0s, finite_wing, points),
    };
    let mut out = [[[Complex::default(); LAGGED_MODES]; LAGGED_MODES]; J];
    for (j, (g, o)) in gs.iter().zip(out.iter_mut()).enumerate() {
        // The upper triangle that `invert_symmetric` reads (G's, and the
        // trailing wake's operator's: Prandtl's diag(n), the stored
        // streamwise N and `harmonic_operators`' Sclavounos N are
        // symmetric).
        let t = trailing.map_or_else(prandtl, |t| t[j]);
        let mut mat = [[Complex::default(); LAGGED_MODES]; LAGGED_MODES];
        for m in 0..LAGGED_MODES {
            for n in m..LAGGED_MODES {
                mat[m][n] = g[m][n].scale(0.5 * series_aspect) + t[m][n];
            }
        }
        *o = super::complex::invert_symmetric(mat);
    }
    out
}

/// The section matrices G_mn = (2/π)∫₀^π sin nθ sin mθ / C(k0 sinθ) dθ of
/// [`lag_matrix`] at each root reduced frequency of `k0s` (their upper
/// triangles, m ≤ n), by the midpoint rule of `points` points on each
/// half, each section's C the finite wing's C_A of [`finite_wing_lag`]
/// for `finite_wing` = Some(A).
pub(super) fn section_matrices<const J: usize>(
    k0s: [f64; J],
    finite_wing: Option<f64>,
    points: usize,
) -> [Matrix; J] {
    let mut gs = [[[Complex::default(); LAGGED_MODES]; LAGGED_MODES]; J];
    let h = 0.5 * PI / points as f64;
    // The nodes θ_i = (i + ½)h by rotation through h from θ_0 = h/2: the
    // nodes are the same at every frequency, and two calls replace one a
    // node (the rounding grows by about an ulp a node).
    let (step_sin, step_cos) = h.sin_cos();
    let (mut sin, mut cos) = (0.5 * h).sin_cos();
    for i in 0..points {
        if i > 0 {
            (sin, cos) = (
                sin * step_cos + cos * step_sin,
                cos * step_cos - sin * step_sin,
            );
        }
        // sin(n + 2)θ = 2cos 2θ·sin nθ − sin(n − 2)θ, from sin θ and
        // sin(−θ) = −sin θ (the odd modes' sines without a call each).
        let cos2 = 2.0 * cos * cos - 1.0;
        let mut modes = [sin; LAGGED_MODES];
        let mut before = -sin;
        for n in 1..LAGGED_MODES {
            modes[n] = 2.0 * cos2 * modes[n - 1] - before;
            before = modes[n - 1];
        }
        for (g, &k0) in gs.iter_mut().zip(&k0s) {
            let k = k0 * sin;
            let mut inv = inverse_theodorsen(k);
            if let Some(a) = finite_wing {
                inv = inv / finite_wing_lag::finite_wing_factor(k, a);
            }
            let inv = inv.scale(4.0 / PI * h);
            // (2/π)·2·∫₀^{π/2} (the odd modes' products are symmetric
            // about π/2); G is symmetric, so its upper triangle.
            for m in 0..LAGGED_MODES {
                for n in m..LAGGED_MODES {
                    g[m][n] = g[m][n] + inv.scale(modes[m] * modes[n]);
                }
            }
        }
    }
    gs
}

/// Below this reduced frequency C(k) is taken as exactly 1 (its deviation
/// is about (π/2)·k, under 1e-12 there) [-].
const K_QUASI_STEADY: f64 = 1e-12;

/// The effective reduced frequency of the wing, k = ω/A on the mean chord
/// 2/A [-], for dimensionless frequency ω [-] and aspect ratio A [-].
pub fn reduced_frequency(omega: f64, aspect_ratio: f64) -> f64 {
    omega.abs() / aspect_ratio
}

/// The reduced frequency of the root semichord, k0 = ω·c0/2 = 4ω/(πA) [-]:
/// section θ has k0·sinθ.
pub fn root_reduced_frequency(omega: f64, aspect_ratio: f64) -> f64 {
    4.0 * omega.abs() / (PI * aspect_ratio)
}

/// Bessel functions (J0, Y0, J1, Y1) of x > 0, by the polynomial
/// approximations of Abramowitz & Stegun (1964) eqs. 9.4.1–9.4.6 (absolute
/// errors below 1.1e-7 in J, Y or, for 9.4.3/9.4.6, in their moduli and
/// phases; checked in the tests against integral representations).
// The coefficients are A&S's as printed (two equal 2/π and π/4 to their
// 7–8 digits): kept so that the source can be checked line by line.
#[allow(clippy::approx_constant)]
pub fn bessel_01(x: f64) -> (f64, f64, f64, f64) {
    if x <= 3.0 {
        let t = (x / 3.0).powi(2);
        let poly = |c: &[f64]| c.iter().rev().fold(0.0, |acc, &ci| acc * t + ci);
        // 9.4.1
        let j0 = poly(&[
            1.0, -2.2499997, 1.2656208, -0.3163866, 0.0444479, -0.0039444, 0.0002100,
        ]);
        // 9.4.2
        let ln = (2.0 / PI) * (0.5 * x).ln();
        let y0 = ln * j0
            + poly(&[
                0.36746691,
                0.60559366,
                -0.74350384,
                0.25300117,
                -0.04261214,
                0.00427916,
                -0.00024846,
            ]);
        // 9.4.4
        let j1 = x * poly(&[
            0.5,
            -0.56249985,
            0.21093573,
            -0.03954289,
            0.00443319,
            -0.00031761,
            0.00001109,
        ]);
        // 9.4.5
        let y1 = (x * ln * j1
            + poly(&[
                -0.6366198, 0.2212091, 2.1682709, -1.3164827, 0.3123951, -0.0400976, 0.0027873,
            ]))
            / x;
        (j0, y0, j1, y1)
    } else {
        let t = 3.0 / x;
        let poly = |c: &[f64]| c.iter().rev().fold(0.0, |acc, &ci| acc * t + ci);
        // 9.4.3
        let f0 = poly(&[
            0.79788456,
            -0.00000077,
            -0.00552740,
            -0.00009512,
            0.00137237,
            -0.00072805,
            0.00014476,
        ]);
        let th0 = x + poly(&[
            -0.78539816,
            -0.04166397,
            -0.00003954,
            0.00262573,
            -0.00054125,
            -0.00029333,
            0.00013558,
        ]);
        // 9.4.6
        let f1 = poly(&[
            0.79788456,
            0.00000156,
            0.01659667,
            0.00017105,
            -0.00249511,
            0.00113653,
            -0.00020033,
        ]);
        let th1 = x + poly(&[
            -2.35619449,
            0.12499612,
            0.00005650,
            -0.00637879,
            0.00074348,
            0.00079824,
            -0.00029166,
        ]);
        let r = x.sqrt();
        (
            f0 * th0.cos() / r,
            f0 * th0.sin() / r,
            f1 * th1.cos() / r,
            f1 * th1.sin() / r,
        )
    }
}

/// Theodorsen's function C(k) = F + iG for reduced frequency k ≥ 0
/// (NACA Report 496), from [`bessel_01`]; C = 1 for k below 1e-12.
pub fn theodorsen(k: f64) -> Complex {
    if k < K_QUASI_STEADY {
        return Complex::real(1.0);
    }
    let (j0, y0, j1, y1) = bessel_01(k);
    let h0 = Complex::new(j0, -y0);
    let h1 = Complex::new(j1, -y1);
    h1 / (h1 + Complex::new(0.0, 1.0) * h0)
}

/// 1/C(k) = (H1 + i·H0)/H1 = 1 + i·H0/H1 (the lag matrices' weight), as
/// [`theodorsen`] evaluates it; 1 for k below 1e-12.
fn inverse_theodorsen(k: f64) -> Complex {
    if k < K_QUASI_STEADY {
        return Complex::real(1.0);
    }
    let (j0, y0, j1, y1) = bessel_01(k);
    Complex::real(1.0) + Complex::new(0.0, 1.0) * (Complex::new(j0, -y0) / Complex::new(j1, -y1))
}

/// R.T. Jones' (1938, NACA Report 629) two-pole approximation of C(k),
/// 1 − 0.165/(1 − 0.0455i/k) − 0.335/(1 − 0.3i/k): a reference for the
/// tests (within about 0.01 of the exact function).
pub fn theodorsen_jones(k: f64) -> Complex {
    let one = Complex::real(1.0);
    let pole = |a: f64, b: f64| Complex::real(a) / Complex::new(1.0, -b / k);
    one - pole(0.165, 0.0455) - pole(0.335, 0.3)
}

/// Eq. R of the module: the factor R_n = (A·E + 2n)·C/(A·E + 2n·C) on the
/// harmonic part of the Fourier coefficient a_n, with `series_aspect` = A·E.
pub fn mode_factor(series_aspect: f64, n: u32, c: Complex) -> Complex {
    let n2 = 2.0 * n as f64;
    (c.scale(series_aspect + n2)) / (Complex::real(series_aspect) + c.scale(n2))
}

/// The lag of the first LAGGED_MODES modes at harmonic j = 1, 2 of the
/// wingbeat: `factors[j−1][m]` is R_{2m+1}(C(j·k)).
pub fn mode_factors(
    series_aspect: f64,
    k: f64,
) -> [[Complex; LAGGED_MODES]; crate::wingbeat::HARMONICS] {
    let mut f = [[Complex::real(1.0); LAGGED_MODES]; crate::wingbeat::HARMONICS];
    for (j, row) in f.iter_mut().enumerate() {
        let c = theodorsen((j + 1) as f64 * k);
        for (m, r) in row.iter_mut().enumerate() {
            *r = mode_factor(series_aspect, 2 * m as u32 + 1, c);
        }
    }
    f
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Composite Simpson's rule with n (even) panels, for a real integrand
    /// (`wake_functions::simpson`'s).
    fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
        super::super::wake_functions::simpson(|x| Complex::real(f(x)), a, b, n).re
    }

    /// Bessel's integrals (A&S 9.1.21 and 9.1.22): J_n = (1/π)∫₀^π cos(nθ −
    /// x sinθ)dθ; Y_n = (1/π)∫₀^π sin(x sinθ − nθ)dθ − (1/π)∫₀^∞ (e^{nt} +
    /// (−1)^n e^{−nt}) e^{−x sinh t} dt. Simpson's rule on 4000 and 40000
    /// panels: errors below 1e-10 for these smooth integrands.
    fn bessel_integral(n: i32, x: f64) -> (f64, f64) {
        let nf = n as f64;
        let j = simpson(|t| (nf * t - x * t.sin()).cos(), 0.0, PI, 4000) / PI;
        let y1 = simpson(|t| (x * t.sin() - nf * t).sin(), 0.0, PI, 4000) / PI;
        let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
        // e^{−x sinh t} < 1e-30 beyond t = asinh(70/x).
        let top = (70.0 / x).asinh();
        let y2 = simpson(
            |t| ((nf * t).exp() + sign * (-nf * t).exp()) * (-x * t.sinh()).exp(),
            0.0,
            top,
            40000,
        ) / PI;
        (j, y1 - y2)
    }

    #[test]
    fn bessel_polynomials_match_the_integrals() {
        // A&S bound the errors by 1.1e-7 (absolute, or for x ≥ 3 in the
        // modulus and phase); allowed 2e-7 (and 2e-7·(1 + |Y|) for the
        // logarithmic Y near 0).
        for x in [0.02, 0.1, 0.3, 1.0, 2.0, 2.99, 3.01, 5.0, 10.0, 30.0] {
            let (j0, y0, j1, y1) = bessel_01(x);
            let (rj0, ry0) = bessel_integral(0, x);
            let (rj1, ry1) = bessel_integral(1, x);
            for (v, r, name) in [
                (j0, rj0, "J0"),
                (y0, ry0, "Y0"),
                (j1, rj1, "J1"),
                (y1, ry1, "Y1"),
            ] {
                assert!(
                    (v - r).abs() < 2e-7 * (1.0 + r.abs()),
                    "{name}({x}) = {v}, integral {r}"
                );
            }
        }
    }

    #[test]
    fn theodorsen_matches_its_published_table() {
        // Theodorsen (1935) / Bisplinghoff, Ashley & Halfman (1955) table
        // 5-1: C(k) to four decimals; allowed 1e-4 (their rounding).
        for (k, f, g) in [
            (1.0, 0.5394, -0.1003),
            (0.5, 0.5979, -0.1507),
            (0.1, 0.8319, -0.1723),
        ] {
            let c = theodorsen(k);
            assert!(
                (c.re - f).abs() < 1e-4 && (c.im - g).abs() < 1e-4,
                "C({k}) = {c:?}"
            );
        }
    }

    #[test]
    fn inverse_theodorsen_is_the_reciprocal() {
        // The lag matrices' 1/C(k), from one complex division, is the
        // reciprocal of C(k) to rounding (both sides of A&S's switch at
        // x = 3 included).
        for k in [0.0, 1e-13, 1e-3, 0.1, 0.5, 1.0, 2.9, 3.1, 10.0] {
            let p = inverse_theodorsen(k) * theodorsen(k);
            assert!(
                (p.re - 1.0).abs() < 1e-14 && p.im.abs() < 1e-14,
                "k = {k}: {p:?}"
            );
        }
    }

    #[test]
    fn theodorsen_limits_and_jones_approximation() {
        // k → 0: C → 1, with 1 − F ≈ (π/2)k (the leading term of the
        // small-k expansion, whose next term is O(k² ln k)).
        let k = 1e-4;
        let c = theodorsen(k);
        assert!(((1.0 - c.re) / (0.5 * PI * k) - 1.0).abs() < 0.01, "{c:?}");
        assert_eq!(theodorsen(0.0), Complex::real(1.0));
        // k → ∞: C → ½.
        let c = theodorsen(1e4);
        assert!((c.re - 0.5).abs() < 1e-4 && c.im.abs() < 1e-4, "{c:?}");
        // Jones' approximation: within 0.015 everywhere on a grid (measured
        // at most 0.0145, at k = 0.41: the approximation's own error).
        for i in 1..=200 {
            let k = 0.01 * i as f64;
            let d = (theodorsen(k) - theodorsen_jones(k)).abs();
            assert!(d < 0.015, "k = {k}: {d}");
        }
    }

    #[test]
    fn lag_matrix_quadrature_is_converged() {
        for k0 in [0.05, 0.3, 1.0] {
            let (a, b) = (lag_matrix(6.0, k0), lag_matrix_with(6.0, k0, None, 512));
            for (ra, rb) in a.iter().zip(&b) {
                for (x, y) in ra.iter().zip(rb) {
                    assert!((*x - *y).abs() < 5e-6, "k0 = {k0}: {x:?} vs {y:?}");
                }
            }
        }
    }

    #[test]
    fn lag_matrix_limits() {
        // k0 → 0: C ≡ 1 and K = diag(A_n), the quasi-steady modes.
        let k = lag_matrix(8.0, 0.0);
        for (m, row) in k.iter().enumerate() {
            for (n, x) in row.iter().enumerate() {
                let want = if m == n {
                    2.0 / (8.0 + 2.0 * (2 * m + 1) as f64)
                } else {
                    0.0
                };
                assert!(
                    (x.re - want).abs() < 1e-14 && x.im.abs() < 1e-14,
                    "{m} {n}: {x:?}"
                );
            }
        }
        // The lag is weaker than with the root's C everywhere (the outer
        // sections have smaller chords): |1 − K_11/A_1| below |1 − R_1|.
        let a1 = 2.0 / 10.0;
        let k = lag_matrix(8.0, 0.3);
        let r = mode_factor(8.0, 1, theodorsen(0.3));
        let lag = (Complex::real(1.0) - k[0][0].scale(1.0 / a1)).abs();
        assert!(lag < (Complex::real(1.0) - r).abs() && lag > 0.0, "{lag}");
    }

    #[test]
    fn finite_wing_lag_matrix_limits() {
        // k0 → 0: the finite wing's C_A = 1 too, K = diag(A_n) exactly.
        assert_eq!(
            lag_matrices(8.0, [0.0], Some(6.0), None)[0],
            lag_matrix(8.0, 0.0)
        );
        // A → ∞: C_A → C, the strip lag matrix (to 1e-10).
        for k0 in [0.05, 0.3, 1.0] {
            let [a] = lag_matrices(8.0, [k0], Some(1e12), None);
            let b = lag_matrix(8.0, k0);
            for (ra, rb) in a.iter().zip(&b) {
                for (x, y) in ra.iter().zip(rb) {
                    assert!((*x - *y).abs() < 1e-10, "k0 = {k0}: {x:?} vs {y:?}");
                }
            }
        }
        // A finite wing lags less: |1 − K_11/A_1| below the strip value.
        let a1 = 2.0 / 10.0;
        let lag = |k: &Matrix| (Complex::real(1.0) - k[0][0].scale(1.0 / a1)).abs();
        let [finite] = lag_matrices(8.0, [0.3], Some(8.0), None);
        assert!(lag(&finite) < lag(&lag_matrix(8.0, 0.3)) && lag(&finite) > 0.0);
        // The quadrature stays converged with the finite wing's weight.
        for k0 in [0.05, 0.3, 1.0] {
            let a = lag_matrix_with(6.0, k0, Some(6.0), SPAN_POINTS);
            let b = lag_matrix_with(6.0, k0, Some(6.0), 512);
            for (ra, rb) in a.iter().zip(&b) {
                for (x, y) in ra.iter().zip(rb) {
                    assert!((*x - *y).abs() < 5e-6, "k0 = {k0}: {x:?} vs {y:?}");
                }
            }
        }
    }

    #[test]
    fn mode_factor_limits() {
        let c = theodorsen(0.3);
        // Quasi-steady: C = 1 gives R_n = 1.
        assert_eq!(mode_factor(8.0, 1, Complex::real(1.0)), Complex::real(1.0));
        // Strip theory: A → ∞ gives R_1 → C.
        let r = mode_factor(1e9, 1, c);
        assert!((r - c).abs() < 1e-8, "{r:?}");
        // High modes: R_n → 1 as n grows.
        let r = mode_factor(8.0, 4001, c);
        assert!((r - Complex::real(1.0)).abs() < 2e-3, "{r:?}");
        // ω → 0 gives R = 1 for every mode and harmonic.
        for row in mode_factors(8.0, reduced_frequency(0.0, 8.0)) {
            for r in row {
                assert_eq!(r, Complex::real(1.0));
            }
        }
    }
}
