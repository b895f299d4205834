//! Series of the lifting line that depend on the aspect ratio alone.
//!
//! Notation (seed eq. 4.9–4.11, n odd): A_n = 2/(A + 2n);
//! I_1n = sin(nπ/2)/(n² − 4); c_n = −(4/π)·I_1n, the sine coefficients of
//! sinθ·|cosθ|; b_n = A_n·c_n, the Fourier coefficient a_n per unit α1.
//!
//! The four single series are closed forms in divided differences of the
//! digamma function ([`crate::special`]). With n = 2k + 1 and p = A/2,
//! A_n = 1/(2(k + X)), n − 2 = 2(k + Z), n + 2 = 2(k + Y), where
//! X = (A + 2)/4, Y = 3/2, Z = −1/2, so each series is a sum over k ≥ 0 of
//! one over a product of the factors (k + X), (k + Y), (k + Z): a divided
//! difference of ψ with those nodes. The node Z is peeled off by the
//! recurrence D(X…Z) = (D(X…) − D(…Z))/(Z − X) (w = 1/(X − Z) = 4/(A + 4)
//! is never large), leaving the divided differences at X and Y alone,
//! which [`crate::special::pair_sums`] gives to full accuracy also where X
//! meets Y, at A = 4, and a few constants at Y and Z in π² alone. The
//! results agree with sums computed to 30 digits to 1e-15 relative over the
//! accepted range of A (see the tests).
//!
//! The double series of the yaw moment has no such form; its partial sums
//! at N, 2N, 4N, 8N terms are combined by Richardson extrapolation, each
//! level removing one power of 1/N from the truncation error.

use std::f64::consts::PI;

use crate::special::{alternating_pair_sum, pair_sums};

/// Extrapolation levels of the double series of the yaw moment.
const LEVELS_DOUBLE: usize = 3;

/// Eq. 4.11: A_n = a/(πA + n·a) = 2/(A + 2n) for a = 2π [-].
pub fn a_n(aspect_ratio: f64, n: u32) -> f64 {
    2.0 / (aspect_ratio + 2.0 * n as f64)
}

/// sin(nπ/2) for odd n: +1, −1, +1, … [-].
fn sign_n(n: u32) -> f64 {
    if n % 4 == 1 {
        1.0
    } else {
        -1.0
    }
}

/// Standard integral I_1n = ∫_{π/2}^{π} sinθ sin nθ cosθ dθ = sin(nπ/2)/(n² − 4)
/// for odd n, so I_11 = −1/3 [-].
pub fn i_1n(n: u32) -> f64 {
    let nf = n as f64;
    sign_n(n) / (nf * nf - 4.0)
}

/// Standard integral I_nm = ∫_{π/2}^{π} sin nθ sin mθ cosθ dθ for odd n, m
/// [-]. With h(2k) = 2(−1)^(k+1)/(4k² − 1), I_nm = ¼[h(n+m) − h(|n−m|)].
pub fn i_nm(n: u32, m: u32) -> f64 {
    0.25 * (h_even((n + m) / 2) - h_even(n.abs_diff(m) / 2))
}

/// h(2k) = −2∫_{π/2}^{π} cos 2kθ cosθ dθ = 2(−1)^(k+1)/(4k² − 1) [-].
fn h_even(k: u32) -> f64 {
    let kf = k as f64;
    let sign = if k % 2 == 1 { 1.0 } else { -1.0 };
    2.0 * sign / (4.0 * kf * kf - 1.0)
}

/// The sine coefficient c_n = −(4/π)·I_1n of sinθ·|cosθ| [-].
pub fn c_n(n: u32) -> f64 {
    -4.0 / PI * i_1n(n)
}

/// Fourier coefficient of the circulation per unit α1, b_n = A_n·c_n [-].
pub fn b_n(aspect_ratio: f64, n: u32) -> f64 {
    a_n(aspect_ratio, n) * c_n(n)
}

/// Number of terms at the first extrapolation level: at least `floor`, and past
/// n ≈ 2A, where the terms settle into their asymptotic power law.
fn first_level(aspect_ratio: f64, floor: usize) -> usize {
    let mut n = floor;
    while (n as f64) < aspect_ratio {
        n *= 2;
    }
    n
}

/// Richardson extrapolation of partial sums taken at N, 2N, 4N, … terms whose
/// truncation error expands in N^−q, N^−(q+1), …
fn richardson(partials: &mut [f64], q: i32) -> f64 {
    let len = partials.len();
    for level in 0..len.saturating_sub(1) {
        let f = 2f64.powi(q + level as i32);
        for k in (level + 1..len).rev() {
            partials[k] = (f * partials[k] - partials[k - 1]) / (f - 1.0);
        }
    }
    partials[len - 1]
}

/// The sums of seed §4 that depend on A alone.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sums {
    /// S2(A) = Σ A_n·I_1n² (MODEL.md, "Quadratic forms") [-].
    pub s2: f64,
    /// S3(A) = Σ n·A_n²·I_1n² [-].
    pub s3: f64,
    /// Σ b_n, the circulation series at the tip per unit α1 (alternating) [-].
    pub sum_b: f64,
    /// Σ sin(nπ/2)·b_n, the series at the root per unit α1 [-].
    pub sum_b_root: f64,
    /// B(A) = Σ_n Σ_m b_n b_m I_nm = (1/16)∫_{π/2}^{π} Γ₁² cosθ dθ, with Γ₁
    /// the circulation per unit α1 [-].
    pub b_yaw: f64,
}

/// Σ_{k≥0} 1/((k + Y)²(k + Z)) = −ψ'(3/2)/2 = 2 − π²/4, from
/// 1/(u²(u − 2)) = ¼/(u − 2) − ¼/u − ½/u² with u = k + 3/2 [-].
const D_YYZ: f64 = 2.0 - PI * PI / 4.0;
/// Σ_{k≥0} 1/((k + Y)²(k + Z)²) = ψ'(3/2)/2 + 2 = π²/4 [-].
const D_YYZZ: f64 = PI * PI / 4.0;

impl Sums {
    /// Evaluate every sum for aspect ratio `a` (positive, finite).
    pub fn new(a: f64) -> Sums {
        let single = SingleSums::new(a);
        Sums {
            s2: single.s2,
            s3: single.s3,
            sum_b: single.sum_b,
            sum_b_root: single.sum_b_root,
            b_yaw: yaw_double_sum(a),
        }
    }
}

/// The single series of [`Sums`] in closed form.
struct SingleSums {
    s2: f64,
    s3: f64,
    sum_b: f64,
    sum_b_root: f64,
}

impl SingleSums {
    /// With X = (A + 2)/4, Y = 3/2, w = 4/(A + 4) and the sums
    /// D_xy = Σ 1/((k+X)(k+Y)) = ψ[X, Y], D_xyy = Σ 1/((k+X)(k+Y)²) and
    /// D_xxyy = Σ 1/((k+X)²(k+Y)²) over k ≥ 0:
    ///
    /// - S2 = (1/32)·Σ 1/((k+X)(k+Y)²(k+Z)²) = (w/32)·(w·G + π²/4),
    ///   G = D_xyy − (2 − π²/4) > 0;
    /// - S3 = (1/32)·Σ (k+½)/((k+X)²(k+Y)²(k+Z)²)
    ///   = w·S2 − (w(1 − w)/32)·(D_xxyy + w·G), from k + ½ = (k+Z) + 1;
    /// - Σ sin(nπ/2)·b_n = −(1/2π)·Σ 1/((k+X)(k+Y)(k+Z)) = (w/2π)·D_xy,
    ///   since Σ 1/((k+Y)(k+Z)) = 0 (telescoping);
    /// - Σ b_n = −(1/2π)·Σ (−1)^k/((k+X)(k+Y)(k+Z)) = (w/2π)·(2 + E_xy),
    ///   E_xy = Σ (−1)^k/((k+X)(k+Y)), since Σ (−1)^k/((k+Y)(k+Z)) = −2.
    ///
    /// Every step adds terms of one sign except S3, whose two parts differ
    /// by a factor of about five, so no digits are lost. In terms of ψ away
    /// from A = 4: D_xy = 4(ψ((A+2)/4) − ψ(3/2))/(A − 4).
    fn new(a: f64) -> SingleSums {
        let x = (a + 2.0) / 4.0;
        let y = 1.5;
        let w = 4.0 / (a + 4.0);
        let d = pair_sums(x, y);
        let g = d.xyy - D_YYZ;
        let s2 = w / 32.0 * (w * g + D_YYZZ);
        let s3 = w * s2 - w * (1.0 - w) / 32.0 * (d.xxyy + w * g);
        let sum_b_root = w / (2.0 * PI) * d.xy;
        let sum_b = w / (2.0 * PI) * (2.0 + alternating_pair_sum(x, y));
        SingleSums {
            s2,
            s3,
            sum_b,
            sum_b_root,
        }
    }
}

/// B(A) = Σ_n Σ_m b_n b_m I_nm over odd n, m. The partial sums over the
/// square n, m < N are accumulated shell by shell (the terms whose larger
/// index is the newest), so one pass gives every level. Their error falls
/// as N^−4 (measured in the tests).
fn yaw_double_sum(a: f64) -> f64 {
    let first = first_level(a, 16);
    let count = first << LEVELS_DOUBLE;
    let b: Vec<f64> = (0..count as u32).map(|j| b_n(a, 2 * j + 1)).collect();
    // h(2k) for every k = |i − j| or i + j + 1 that occurs.
    let h: Vec<f64> = (0..=2 * count as u32).map(h_even).collect();
    let mut partials = [0.0; LEVELS_DOUBLE + 1];
    let mut sum = 0.0;
    let mut level = 0;
    for j in 0..count {
        // Diagonal: I_jj = ¼[h(2j+1 ·2/2) − h(0)].
        let mut shell = 0.5 * b[j] * (h[2 * j + 1] - h[0]) * 0.5 * b[j];
        // Σ_{i<j} b_i (h(i+j+1) − h(j−i)), in the order i = 0, 1, …, on
        // slices so that the loop carries no bounds checks.
        let cross = b[..j]
            .iter()
            .zip(&h[j + 1..2 * j + 1])
            .zip(h[1..=j].iter().rev())
            .fold(0.0, |c, ((bi, hp), hm)| c + bi * (hp - hm));
        shell += 0.5 * b[j] * cross;
        sum += shell;
        if j + 1 == first << level {
            partials[level] = sum;
            level += 1;
        }
    }
    richardson(&mut partials, 4)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// S2(A) = Σ A_n·I_1n² over odd n [-].
    fn s2(a: f64) -> f64 {
        SingleSums::new(a).s2
    }

    /// Extrapolation levels of the reference single series (partial sums at
    /// N·2^k, k = 0..=LEVELS).
    const LEVELS: usize = 4;

    /// Σ_{j≥0} term(j) for terms falling off as j^−(q+1), by extrapolation.
    fn extrapolated_sum(term: impl Fn(u32) -> f64, first: usize, q: i32) -> f64 {
        let mut partials = [0.0; LEVELS + 1];
        let mut sum = 0.0;
        let mut j = 0usize;
        for (level, p) in partials.iter_mut().enumerate() {
            let end = first << level;
            while j < end {
                sum += term(j as u32);
                j += 1;
            }
            *p = sum;
        }
        richardson(&mut partials, q)
    }

    /// The single series by Richardson-extrapolated partial sums of 64·2⁴
    /// terms or more (the implementation before the closed forms), as an
    /// independent reference: [S2, S3, Σ b_n, Σ sin(nπ/2) b_n]. The root
    /// series starts at 8× the old first level: with the old one its terms
    /// had not settled into their power law for A ≳ 15, leaving errors up to
    /// 3e-10 relative near A = 60 (measured against the closed form and
    /// 40-digit values); from 512 terms on it is good to 1e-14.
    fn extrapolated(a: f64) -> [f64; 4] {
        let first = first_level(a, 64);
        let odd = |j: u32| 2 * j + 1;
        let s2 = extrapolated_sum(|j| a_n(a, odd(j)) * i_1n(odd(j)).powi(2), first, 4);
        let s3 = extrapolated_sum(
            |j| odd(j) as f64 * (a_n(a, odd(j)) * i_1n(odd(j))).powi(2),
            first,
            4,
        );
        // Pairs n = 4j+1, 4j+3 make the alternating series smooth in j.
        let sum_b = extrapolated_sum(|j| b_n(a, 4 * j + 1) + b_n(a, 4 * j + 3), first, 3);
        let sum_b_root = extrapolated_sum(|j| sign_n(odd(j)) * b_n(a, odd(j)), 8 * first, 2);
        [s2, s3, sum_b, sum_b_root]
    }

    /// The first `n_terms` odd terms of [S2, S3, Σ b_n, Σ sin(nπ/2) b_n],
    /// summed from the small end.
    fn partial_sums(a: f64, n_terms: u32) -> [f64; 4] {
        let (mut s2, mut s3, mut tip, mut root) = (0.0, 0.0, 0.0, 0.0);
        for j in (0..n_terms).rev() {
            let n = 2 * j + 1;
            s2 += a_n(a, n) * i_1n(n).powi(2);
            s3 += n as f64 * (a_n(a, n) * i_1n(n)).powi(2);
            root += sign_n(n) * b_n(a, n);
            tip += b_n(a, n);
        }
        [s2, s3, tip, root]
    }

    /// Brute force with 2^17 terms (n < 2^18), summed from the small end:
    /// [S2, S3, Σ b_n, Σ sin(nπ/2) b_n]. The tails of S2 and S3 (terms
    /// ~n^−5) are below 1e-22; the tip series alternates in pairs (tail
    /// below the last pair, ~n^−4 ≈ 1e-22); the root series (terms
    /// −(4/π)/((n+p)(n²−4)), one sign) gets its Euler–Maclaurin tail for
    /// the odd n ≥ N + 1, N = 2^18: ½∫_N^∞ f + f'(N)/12·(−1)… expanded in 1/N,
    /// −(4/π)[1/(4N²) − p/(6N³)], good to 1e-20.
    fn brute_force(a: f64) -> [f64; 4] {
        let n_terms = 1u32 << 17;
        let [s2, s3, tip, root] = partial_sums(a, n_terms);
        let big_n = 2.0 * n_terms as f64;
        let p = 0.5 * a;
        let tail = -4.0 / PI * (0.25 / (big_n * big_n) - p / (6.0 * big_n.powi(3)));
        [s2, s3, tip, root + tail]
    }

    /// Aspect ratios for the comparisons: log-spaced over the accepted range
    /// 0.5–100 plus the points around A = 4, where the node X of the closed
    /// forms meets Y.
    fn test_aspect_ratios() -> Vec<f64> {
        let mut v: Vec<f64> = (0..=80)
            .map(|i| 0.5 * 200f64.powf(i as f64 / 80.0))
            .collect();
        for d in [1e-12, 1e-8, 1e-4, 1e-2] {
            v.push(4.0 + d);
            v.push(4.0 - d);
        }
        v.extend([4.0, 0.5, 0.500_000_1, 99.999, 100.0]);
        v
    }

    /// Closed forms vs the extrapolated and the brute-force sums. 1e-13
    /// relative is what the two references themselves are good to (the
    /// extrapolation's documented accuracy; the brute force has rounding
    /// ~1e-15 and tails below 1e-18); the closed forms are good to about
    /// 1e-15 (next test).
    #[test]
    fn closed_forms_match_extrapolation_and_brute_force() {
        let names = ["S2", "S3", "Σb", "Σ sin b"];
        for a in test_aspect_ratios() {
            let s = SingleSums::new(a);
            let closed = [s.s2, s.s3, s.sum_b, s.sum_b_root];
            let ext = extrapolated(a);
            let brute = brute_force(a);
            for i in 0..4 {
                let (c, e, b) = (closed[i], ext[i], brute[i]);
                assert!(
                    ((c - e) / e).abs() < 1e-13,
                    "{} A={a}: {c} vs extrapolated {e}",
                    names[i]
                );
                assert!(
                    ((c - b) / b).abs() < 1e-13,
                    "{} A={a}: {c} vs brute force {b}",
                    names[i]
                );
            }
        }
    }

    /// Values from mpmath 1.3 at 40 digits, `nsum` over the series
    /// definitions (odd n), rounded to the nearest f64; the root series
    /// agrees with its digamma form 2ψ[X, 3/2]/(π(A + 4)) to all 40 digits.
    #[test]
    fn closed_forms_match_high_precision_values() {
        let table: [(f64, [f64; 4]); 5] = [
            (
                0.5,
                [
                    0.10172735480115117,
                    0.0829791804151825,
                    0.4090608969593876,
                    0.240775457002937,
                ],
            ),
            (
                4.0,
                [
                    0.045442200179173275,
                    0.017441817145353648,
                    0.18590392524486724,
                    0.07438919551493349,
                ],
            ),
            (
                4.000_000_01,
                [
                    0.04544220010917232,
                    0.0174418170942056,
                    0.18590392496306357,
                    0.07438919533950507,
                ],
            ),
            (
                8.0,
                [
                    0.02825604144085893,
                    0.007078364498607849,
                    0.11627545438559171,
                    0.035367765131532294,
                ],
            ),
            (
                100.0,
                [
                    0.002988778416600342,
                    9.126764972019265e-05,
                    0.012347059818010112,
                    0.000811703599929391,
                ],
            ),
        ];
        for (a, want) in table {
            let s = SingleSums::new(a);
            let got = [s.s2, s.s3, s.sum_b, s.sum_b_root];
            for i in 0..4 {
                let r = ((got[i] - want[i]) / want[i]).abs();
                assert!(
                    r < 2e-15,
                    "A={a}, sum {i}: {} vs {} ({r:e})",
                    got[i],
                    want[i]
                );
            }
        }
    }

    /// Around A = 4 the closed forms are smooth: a second difference over
    /// steps h ≫ rounding stays at the size of the curvature, so there is no
    /// spike from cancelling poles.
    #[test]
    fn closed_forms_are_smooth_through_a_equal_4() {
        let f = |a: f64| {
            let s = SingleSums::new(a);
            [s.s2, s.s3, s.sum_b, s.sum_b_root]
        };
        for h in [1e-3, 1e-5] {
            let (m, c, p) = (f(4.0 - h), f(4.0), f(4.0 + h));
            for i in 0..4 {
                let second = (p[i] - 2.0 * c[i] + m[i]) / (h * h);
                // |d²S/dA²| is below 0.02 for every sum here; rounding adds
                // ~4e-16·|S|/h².
                let bound = 0.02 + 4e-16 * c[i].abs() / (h * h) * 4.0;
                assert!(second.abs() < bound, "sum {i}, h = {h}: {second}");
            }
        }
    }

    #[test]
    fn standard_integrals_match_quadrature() {
        // Composite Simpson with 20000 panels: error below 1e-12 for these
        // smooth trigonometric integrands.
        let simpson = |f: &dyn Fn(f64) -> f64| {
            let n = 20000;
            let (a, b) = (PI / 2.0, PI);
            let h = (b - a) / n as f64;
            let mut s = f(a) + f(b);
            for k in 1..n {
                s += f(a + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
            }
            s * h / 3.0
        };
        for n in [1u32, 3, 5, 7, 9] {
            for m in [1u32, 3, 5, 11] {
                let q = simpson(&|t: f64| (n as f64 * t).sin() * (m as f64 * t).sin() * t.cos());
                assert!(
                    (q - i_nm(n, m)).abs() < 1e-12,
                    "I_{n}{m}: {q} vs {}",
                    i_nm(n, m)
                );
            }
            assert!((i_nm(1, n) - i_1n(n)).abs() < 1e-15);
        }
        assert!((i_1n(1) + 1.0 / 3.0).abs() < 1e-16);
    }

    /// Digamma ψ(x) for x > 0 (recurrence, then the asymptotic series);
    /// an independent route to the closed form of S2.
    fn digamma(mut x: f64) -> f64 {
        let mut r = 0.0;
        while x < 10.0 {
            r -= 1.0 / x;
            x += 1.0;
        }
        let x2 = 1.0 / (x * x);
        r + x.ln()
            - 0.5 / x
            - x2 * (1.0 / 12.0
                - x2 * (1.0 / 120.0 - x2 * (1.0 / 252.0 - x2 * (1.0 / 240.0 - x2 / 132.0))))
    }

    fn trigamma(mut x: f64) -> f64 {
        let mut r = 0.0;
        while x < 10.0 {
            r += 1.0 / (x * x);
            x += 1.0;
        }
        let x2 = 1.0 / (x * x);
        r + 1.0 / x
            + 0.5 * x2
            + x2 / x * (1.0 / 6.0 - x2 * (1.0 / 30.0 - x2 * (1.0 / 42.0 - x2 / 30.0)))
    }

    /// S2 in closed form: 1/((n+p)(n−2)²(n+2)²) with p = A/2 in partial
    /// fractions, each summed over odd n with ψ and ψ'. Valid away from A = 4.
    fn s2_closed(a: f64) -> f64 {
        let p = a / 2.0;
        // Residues of f(n) = 1/((n+p)(n-2)^2(n+2)^2).
        let r_p = 1.0 / ((p * p - 4.0) * (p * p - 4.0)); // at n = −p
        let d2 = 1.0 / (16.0 * (2.0 + p)); // 1/(n−2)^2 at n = 2
        let d_2 = 1.0 / (16.0 * (p - 2.0)); // 1/(n+2)^2 at n = −2
                                            // Simple-pole parts from the derivative of the rest at the double poles.
        let s2p = -(1.0 / (16.0 * (2.0 + p).powi(2)) + 2.0 / (64.0 * (2.0 + p)));
        let s_2 = -(1.0 / (16.0 * (p - 2.0).powi(2)) - 2.0 / (64.0 * (p - 2.0)));
        // Σ_{n odd ≥ 1} 1/(n − z) = −½ψ((1 − z)/2) + const (constants cancel:
        // the simple residues sum to zero); Σ 1/(n − z)² = ¼ψ'((1 − z)/2).
        let simple = |z: f64| -0.5 * digamma((1.0 - z) / 2.0);
        let double = |z: f64| 0.25 * trigamma((1.0 - z) / 2.0);
        // ψ((1-2)/2) = ψ(−1/2) = ψ(1/2) + 2 via the recurrence.
        let psi_m_half = digamma(0.5) + 2.0;
        let tri_m_half = trigamma(0.5) + 4.0;
        let simple2 = -0.5 * psi_m_half;
        let double2 = 0.25 * tri_m_half;
        // 2/(A + 2n) = 1/(n + p), so S2 = Σ f(n).
        r_p * simple(-p) + s2p * simple2 + d2 * double2 + s_2 * simple(-2.0) + d_2 * double(-2.0)
    }

    #[test]
    fn s2_matches_digamma_closed_form() {
        for a in [0.7, 3.0, 6.0, 8.0, 12.5, 30.0, 99.0] {
            let s = Sums::new(a).s2;
            let c = s2_closed(a);
            assert!(((s - c) / c).abs() < 1e-12, "A = {a}: {s} vs {c}");
        }
    }

    #[test]
    fn parseval_fixes_sum_of_squares() {
        // Σ I_1n² = π²/64 (Parseval on sinθ|cosθ|), so Σ A_n I_1n² → (2/A)π²/64
        // as A → ∞ with relative error O(1/A).
        let a = 1.0e6;
        let s = s2(a) * a / 2.0;
        assert!((s / (PI * PI / 64.0) - 1.0).abs() < 1e-4);
    }

    /// Brute force: sums of 2^16 (single) and 2^12 (double) terms, with the
    /// truncation error bounded by the tail power (below 1e-15 relative for
    /// S2 and S3; for the others the tails are estimated below).
    #[test]
    fn extrapolation_matches_long_brute_force() {
        for a in [0.5, 4.0, 8.0, 17.0, 60.0] {
            let s = Sums::new(a);
            let n_terms = 1u32 << 16;
            let [s2, s3, tip, root] = partial_sums(a, n_terms);
            assert!(((s.s2 - s2) / s2).abs() < 1e-13, "S2 A={a}");
            assert!(((s.s3 - s3) / s3).abs() < 1e-13, "S3 A={a}");
            // Root series: terms ~ (8/π)/n³ of one sign, tail after 2^17
            // ≈ (2/π)/(2·(2^17)²) = 1.9e-11 absolute; subtract its estimate
            // and allow 1e-12 for the remainder.
            let tail = -(1.0 / PI) / (n_terms as f64 * 2.0).powi(2);
            assert!(
                (s.sum_b_root - (root + tail)).abs() < 2e-12,
                "root A={a}: {} vs {}",
                s.sum_b_root,
                root + tail
            );
            // Alternating tip series: the tail is below the last term, 1e-17.
            assert!((s.sum_b - tip).abs() < 1e-14, "tip A={a}");
        }
    }

    #[test]
    fn yaw_double_sum_matches_brute_force() {
        for a in [1.0, 4.0, 8.0, 25.0] {
            let fast = Sums::new(a).b_yaw;
            let j_max = 2048u32;
            let b: Vec<f64> = (0..j_max).map(|j| b_n(a, 2 * j + 1)).collect();
            let mut brute = 0.0;
            for i in 0..j_max {
                for j in 0..j_max {
                    brute += b[i as usize] * b[j as usize] * i_nm(2 * i + 1, 2 * j + 1);
                }
            }
            // Truncation error of the brute force at n = 4096: N^−4 decay
            // from below 1e-9 relative at n = 256, so about 2e-14 here; the
            // three-level extrapolation itself is good to about 2e-12
            // (largest at the largest A, whose terms settle latest).
            assert!(
                ((fast - brute) / brute).abs() < 5e-12,
                "A = {a}: {fast} vs {brute}"
            );
        }
    }
}
