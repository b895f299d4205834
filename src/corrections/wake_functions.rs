//! The special functions and the quadrature rule of the oscillating-wake
//! kernels ([`oscillating_wake`](super::oscillating_wake) eq. K,
//! [`streamwise_wake`](super::streamwise_wake) eq. S): the exponential
//! integral E1, x·K1(x) and Gauss–Legendre nodes. Every argument is
//! dimensionless [-]; f64 only.

use std::f64::consts::PI;

/// Euler–Mascheroni constant γ [-].
const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// The exponential integral E1(x) = ∫ₓ^∞ e^{−t}/t dt for x > 0: the series
/// A&S 5.1.11 for x ≤ 2, the continued fraction A&S 5.1.22 (modified
/// Lentz) beyond; relative error near 1e-15.
pub fn e1(x: f64) -> f64 {
    if x <= 2.0 {
        let mut sum = 0.0;
        let mut term = 1.0;
        for k in 1..60 {
            term *= -x / k as f64;
            let add = term / k as f64;
            sum += add;
            if add.abs() < 1e-17 * sum.abs().max(1e-300) {
                break;
            }
        }
        -EULER_GAMMA - x.ln() - sum
    } else {
        // E1 = e^{−x}/(x + 1 − 1²/(x + 3 − 2²/(x + 5 − …))).
        let tiny = 1e-300;
        let mut b = x + 1.0;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..200 {
            let a = -((i * i) as f64);
            b += 2.0;
            d = 1.0 / (a * d + b);
            c = b + a / c;
            let del = c * d;
            h *= del;
            if (del - 1.0).abs() < 1e-16 {
                break;
            }
        }
        h * (-x).exp()
    }
}

/// Gauss–Legendre nodes and weights on (0, 1), by Newton's method on
/// P_n (converged to rounding).
pub fn gauss_legendre<const N: usize>() -> [(f64, f64); N] {
    let mut out = [(0.0, 0.0); N];
    let n = N as f64;
    for (i, o) in out.iter_mut().enumerate() {
        let mut x = (PI * (i as f64 + 0.75) / (n + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=N {
                let kf = k as f64;
                (p0, p1) = (p1, ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf);
            }
            dp = n * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        *o = (0.5 * (1.0 - x), 1.0 / ((1.0 - x * x) * dp * dp));
    }
    out
}

/// x·K1(x) for x > 0 [-], by Abramowitz & Stegun (1964) 9.8.7 (x ≤ 2,
/// with I1 by 9.8.3; |ε| < 8e-9) and 9.8.8 (x ≥ 2, relative |ε| < 2.2e-7).
// The coefficients are A&S's as printed.
#[allow(clippy::approx_constant)]
pub fn x_k1(x: f64) -> f64 {
    if x <= 2.0 {
        let t2 = (x / 3.75).powi(2);
        // 9.8.3: x⁻¹·I1(x).
        let i1 = x * [
            0.5,
            0.878_905_94,
            0.514_988_69,
            0.150_849_34,
            0.026_587_33,
            0.003_015_32,
            0.000_324_11,
        ]
        .iter()
        .rev()
        .fold(0.0, |acc, &c| acc * t2 + c);
        let h2 = (0.5 * x).powi(2);
        // 9.8.7.
        x * (0.5 * x).ln() * i1
            + [
                1.0,
                0.154_431_44,
                -0.672_785_79,
                -0.181_568_97,
                -0.019_194_02,
                -0.001_104_04,
                -0.000_046_86,
            ]
            .iter()
            .rev()
            .fold(0.0, |acc, &c| acc * h2 + c)
    } else {
        let t = 2.0 / x;
        // 9.8.8: x^{1/2}·e^x·K1(x).
        let p = [
            1.253_314_14,
            0.234_986_19,
            -0.036_556_20,
            0.015_042_68,
            -0.007_803_53,
            0.003_256_14,
            -0.000_682_45,
        ]
        .iter()
        .rev()
        .fold(0.0, |acc, &c| acc * t + c);
        x.sqrt() * (-x).exp() * p
    }
}

/// Simpson's rule for a complex integrand on [a, b] with n (even)
/// intervals: the tests' direct wake integrals on complex paths.
#[cfg(test)]
pub(super) fn simpson(
    f: impl Fn(f64) -> super::Complex,
    a: f64,
    b: f64,
    n: usize,
) -> super::Complex {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s = s + f(a + i as f64 * h).scale(if i % 2 == 1 { 4.0 } else { 2.0 });
    }
    s.scale(h / 3.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn e1_matches_its_table() {
        // A&S table 5.1 (E1(1) = 0.219383934, E1(0.5) = 0.559773595,
        // x·e^x·E1(x) at x = 2, 5: 0.722265723, 0.852110880): their 9
        // digits, allowed 2e-9 relative.
        for (x, v) in [
            (1.0, 0.219_383_934),
            (0.5, 0.559_773_595),
            (2.0, 0.722_657_234 / (2.0 * 2f64.exp())),
            (5.0, 0.852_110_880 / (5.0 * 5f64.exp())),
        ] {
            assert!((e1(x) / v - 1.0).abs() < 2e-9, "E1({x}) = {}", e1(x));
        }
        // Continuity across the switch at x = 2 (both forms near 1e-15).
        assert!((e1(2.0 - 1e-12) / e1(2.0 + 1e-12) - 1.0).abs() < 1e-10);
    }
    #[test]
    fn gauss_legendre_is_exact_for_polynomials() {
        // 8 points integrate u^15 exactly on (0, 1): 1/16 to rounding.
        let s: f64 = gauss_legendre::<8>()
            .iter()
            .map(|(u, w)| w * u.powi(15))
            .sum();
        assert!((s - 1.0 / 16.0).abs() < 1e-15, "{s}");
    }

    /// x·K1(x) = x∫₀^∞ e^{−x cosh u} cosh u du by the trapezoidal rule
    /// (spectrally accurate for this even, doubly exponentially decaying
    /// integrand; step 0.01 to where e^{−x cosh u} < 1e-30).
    fn x_k1_integral(x: f64) -> f64 {
        let h = 0.01;
        let top = (140.0 / x).acosh();
        let n = (top / h) as usize + 1;
        let s: f64 = (1..=n)
            .map(|i| {
                let c = (i as f64 * h).cosh();
                (-x * c).exp() * c
            })
            .sum();
        x * h * (0.5 * (-x).exp() + s)
    }

    #[test]
    fn x_k1_matches_the_integral() {
        // A&S bound the errors by 8e-9 (x ≤ 2, absolute in x·K1) and
        // 2.2e-7 (relative in x^{1/2}e^x K1, x ≥ 2); allowed 1e-8 and
        // 3e-7 relative.
        for x in [0.01, 0.1, 0.5, 1.0, 1.99, 2.01, 3.0, 6.0, 12.0] {
            let (a, b) = (x_k1(x), x_k1_integral(x));
            let tol = if x <= 2.0 { 1e-8 } else { 3e-7 * b };
            assert!((a - b).abs() < tol, "x = {x}: {a} vs {b}");
        }
    }
}
