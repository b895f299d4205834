//! The oscillating trailing wake: Sclavounos' (1987) unsteady lifting line
//! in place of Prandtl's quasi-steady induced angle at each harmonic.
//!
//! [`shed_wake`](super::shed_wake) lags each section with Theodorsen's
//! two-dimensional C(k), which holds the section's own shed wake as an
//! infinite (2-D) sheet, and keeps the trailing wake quasi-steady: the
//! induced angle of every harmonic is Prandtl's, the operator diag(n) on
//! the odd modes. Behind an oscillating wing the wake's vorticity at
//! distance ξ downstream was shed at time t − ξ (time in s/v, ξ and y in
//! semispans s), so the trailing vortices of a harmonic e^{iνt} (ν = jω,
//! the harmonic's span-reduced frequency [-]) change phase along the wake,
//! and the shed (spanwise) vorticity is only a span wide. Sclavounos (1987,
//! "An unsteady lifting-line theory", J. Eng. Math. 21:201–226) matches the
//! 2-D unsteady section (the inner problem) to this 3-D wake (the outer
//! problem); the section then sees, besides its 2-D wake, the 3-D wake's
//! downwash MINUS its 2-D part. Bird & Ramesh (2021, Theor. Comput. Fluid
//! Dyn. 35:609–631) re-derive and implement it (public code: H.J.A. Bird,
//! github.com/hjabird/LiftingLineTheory.jl, src/HarmonicULLT.jl; Bird's
//! note <https://hjab.co.uk/posts/sclavounos-integro-diff-equation> quotes
//! Sclavounos' kernel). This module derives the kernel itself, from
//! Biot–Savart, checks it against the direct wake integrals in the tests,
//! and finds it to be Sclavounos' as quoted there (below eq. K). No code
//! is taken from the public implementation.
//!
//! Derivation (for e^{iνt}, free stream U = 1 along +x, wake on x = ξ > 0
//! in the plane z = 0). The wake is a doublet sheet of strength
//! μ(ξ, η) = Γ(η)·e^{−iνξ} (the circulation at shedding time), so its
//! vorticity γ = ẑ × ∇μ is trailing, γ_x = −Γ'(η)e^{−iνξ}, and shed,
//! γ_y = −iνΓ(η)e^{−iνξ} (opposite to the bound vortex when Γ grows).
//! Writing Γ = ∫Γ'(η')H(η − η')dη', Biot–Savart gives the upwash at the
//! line point (0, y) as w(y) = −(1/4π)∫Γ'(η')·K_3D(y − η')dη' (Γ [s·v],
//! w [v], K [1/s], y, η' [s]; w > 0 up, Γ > 0 for lift) with, for
//! Y = y − η' and R = (ξ² + Y²)^{1/2},
//!
//! K_3D(Y) = ∫₀^∞ e^{−iνξ}·[Y/R³ + iν·(1 + Y/R)/ξ] dξ.
//!
//! The shed term's 1 + sgn Y part, summed over η', is the 2-D sheet of
//! strength −iνΓ(y)e^{−iνξ} behind the section: exactly the wake that
//! Theodorsen's C(k) holds (with the near wake resolved on the chord). It
//! is removed, which is how this correction avoids counting the shed wake
//! twice; what is left is
//!
//! K(Y) = ∫₀^∞ e^{−iνξ}·[Y/R³ + iν·(Y/R − sgn Y)/ξ] dξ = sgn Y·k(ν|Y|)/|Y|,
//!
//! k(x) = ∫₀^∞ e^{−ixt}·[(1 + t²)^{−3/2} + ix·((1 + t²)^{−1/2} − 1)/t] dt
//!      = 1 + ix·∫₀^∞ e^{−ixt}·(√(1 + t²) − 1 − t)/t dt
//!
//! (the first term integrated by parts against t/√(1 + t²) − 1). Turning
//! the path to t = −iτ (the integrand decays in Im t < 0; √(1 + t²) is
//! √(1 − τ²) for τ < 1 and −i√(τ² − 1) beyond the branch point τ = 1):
//!
//! k(x) = e^{−x} − ix·E1(x) + ix·Q(x) − x·R(x),          (eq. K)
//! Q(x) = ∫₀¹ e^{−xτ}(√(1 − τ²) − 1)/τ dτ,
//! R(x) = ∫₁^∞ e^{−xτ}(1 − √(1 − τ^{−2})) dτ.
//!
//! Steady, k(0) = 1: K = 1/Y, Prandtl's kernel. High frequency, k(x) ≈
//! −i/(2x) → 0: the 3-D wake looks 2-D near the line, strip theory.
//! Sclavounos' kernel as Bird's note quotes it, for e^{iωt},
//! K_S(y) = ½·sgn y·[e^{−ν|y|}/|y| − iν·E1(ν|y|) + ν·P(ν|y|)],
//! P(x) = ∫₁^∞ e^{−xt}(√(t² − 1) − t)/t dt + i∫₀¹ e^{−xt}(√(1 − t²) − 1)/t dt,
//! is ½·K of eq. K term by term (P = −R + iQ; his ½ goes with his
//! normalisation of the integro-differential equation; his equation
//! numbers could not be checked here, the paper not being at hand, so
//! the equations are this module's: eq. K, eq. N); the version of
//! HarmonicULLT.jl read here has the last three terms with the other sign
//! (its convention was not traced). At low frequency the logarithms of
//! eq. K cancel those of 1/C(k) in the lag matrix, and with
//! R(0) = π/2 − 1 so do the O(ω) real parts: the finite wing keeps no
//! O(k ln k) lag of the 2-D wake's far field (the physics of a finite
//! wing's weaker lag, cf. [`finite_wing_lag`](super::finite_wing_lag)).
//!
//! In the lifting line (Γ = 4Σ a_n sin nθ, y = cos θ, units of MODEL.md)
//! the induced angle α_i = −w of mode n is
//! α_i,n(θ) = −(n/π)∫₀^π cos nθ'·K(cos θ − cos θ') dθ', which is
//! n·sin nθ/sin θ for K = 1/Y (Glauert). Its Galerkin projection, as in
//! the lag matrices, is the trailing operator
//!
//! N_mn(ν) = (2/π)∫₀^π sin θ·sin mθ·α_i,n(θ) dθ = n·δ_mn + ΔN_mn(ν) (eq. N)
//!
//! with ΔN from the regular part K − 1/Y = sgn Y·(k(ν|Y|) − 1)/|Y| (a jump
//! and a logarithm at Y = 0, integrated by splitting at θ' = θ and
//! Gauss–Legendre on u with θ' − θ ∝ u³). ν = 0 gives ΔN = 0 exactly, the
//! present model bit for bit. Cost: per harmonic, OUTER·2·INNER kernel
//! values (both harmonics share them: the exponentials of 2x are squares
//! of those of x), each two E1 and 2·KERNEL_POINTS + 1 exponentials:
//! 3.4 million instructions per frequency (callgrind; about 0.3 ms here,
//! 0.14 ms with the streamwise kernel), against 15 thousand for the lag
//! matrices (1.3 µs).
//!
//! Measured against the stored VLM values (tests/oscillating_wake_goals.rs,
//! on the strip lag, [`Corrections::STRIP_LAG`](super::Corrections::STRIP_LAG)):
//! 13 of the 60 goal-region cases meet issue #12's goals, against 50 (worst |ΔL|,
//! |ΔT*|, |ΔP| 3.7, 16.3, 11.3 % against 3.7, 11.6, 17.2 %); with the pitch
//! rate too, 27 (3.7, 7.2, 6.9 %). The rigid wing's thrust misses go
//! (ΔT* −8 … −11.6 % → +0.4 … +1.5 %) but the power of A = 6 and 8 rises to
//! +5 … +9 %, nearly independent of ω. So Sclavounos' wake is off; its
//! streamwise variant ([`streamwise_wake`](super::streamwise_wake),
//! tabulated in [`streamwise_table`](super::streamwise_table)) is in
//! `Corrections::ALL` with the pitch rate.

use std::f64::consts::PI;

use super::complex::Complex;
use super::shed_wake::LAGGED_MODES;
use super::streamwise_wake::StreamwiseRule;
use super::wake_functions::{e1, gauss_legendre};

/// A complex LAGGED_MODES × LAGGED_MODES matrix.
pub type Matrix = [[Complex; LAGGED_MODES]; LAGGED_MODES];

/// Gauss–Legendre points of the integrals Q and R of eq. K (each smooth
/// after its substitution; 16 points agree with 400 to 2e-9 for
/// 0.001 ≤ x ≤ 12, tested).
const KERNEL_POINTS: usize = 16;
/// Outer (θ on 0 < θ < π/2, midpoint rule) and inner (θ' on each side of
/// θ, Gauss–Legendre on u, θ' − θ ∝ u³) points of eq. N: 32 × 16 agree
/// with 96 × 96 to 5.2e-5 in every entry at ν ≤ 4 (measured 6.6e-6 at
/// ν = 0.25, 5.1e-5 at ν = 4; the outer midpoint rule's error, falling as
/// h⁴; 12 inner points are 2e-3 off), tested.
const OUTER: usize = 32;
const INNER: usize = 16;

/// The kernel k(x) of eq. K at x = ν|Y| ≥ 0 [-] (k(0) = 1).
pub fn kernel(x: f64) -> Complex {
    KernelRule::<KERNEL_POINTS>::new().eval(x)
}

/// Eq. K's integrals as sums of exponentials, both on 0 < φ < π/2 with
/// an N-point Gauss–Legendre rule: Q with τ = sin φ,
/// Q = −∫ e^{−x sin φ}·tan(φ/2)·cos φ dφ; R with τ = 1/sin φ, less its
/// τ⁻²/2 tail done exactly,
/// R = (e^{−x} − x·E1(x))/2 + ∫ e^{−x/sin φ}·(1 − cos φ)·cos φ/(2(1 + cos φ)) dφ
/// (both integrands smooth; the second's cut-off near φ ≈ x is damped by
/// its φ²/8). Each node is (coefficient, rate) of one exponential.
struct KernelRule<const N: usize> {
    q: [(f64, f64); N],
    r: [(f64, f64); N],
}

impl<const N: usize> KernelRule<N> {
    fn new() -> Self {
        let gl = gauss_legendre::<N>();
        let (mut q, mut r) = ([(0.0, 0.0); N], [(0.0, 0.0); N]);
        for ((&(u, w), qi), ri) in gl.iter().zip(&mut q).zip(&mut r) {
            let phi = 0.5 * PI * u;
            let (s, c) = phi.sin_cos();
            let w = 0.5 * PI * w;
            *qi = (-w * (0.5 * phi).tan() * c, s);
            *ri = (w * (1.0 - c) * c / (2.0 * (1.0 + c)), 1.0 / s);
        }
        KernelRule { q, r }
    }

    /// k(x) of eq. K.
    fn eval(&self, x: f64) -> Complex {
        self.eval_pair(x).0
    }

    /// k(x) and k(2x) of eq. K, the exponentials of 2x as squares of
    /// those of x (harmonics 1 and 2 share every node).
    pub(super) fn eval_pair(&self, x: f64) -> (Complex, Complex) {
        if x <= 0.0 {
            return (Complex::real(1.0), Complex::real(1.0));
        }
        let sums = |nodes: &[(f64, f64); N]| -> (f64, f64) {
            nodes.iter().fold((0.0, 0.0), |(s1, s2), &(a, rate)| {
                let e = (-x * rate).exp();
                (s1 + a * e, s2 + a * e * e)
            })
        };
        let ((q1, q2), (r1, r2)) = (sums(&self.q), sums(&self.r));
        let ex = (-x).exp();
        let k = |x: f64, ex: f64, q: f64, r: f64| {
            let e1x = e1(x);
            let r = 0.5 * (ex - x * e1x) + r;
            Complex::new(ex - x * r, x * (q - e1x))
        };
        (k(x, ex, q1, r1), k(2.0 * x, ex * ex, q2, r2))
    }
}

/// Prandtl's quasi-steady trailing operator diag(n) on the odd modes
/// n = 1, 3, …: eq. N at ν = 0.
pub fn prandtl() -> Matrix {
    std::array::from_fn(|m| {
        std::array::from_fn(|n| {
            if m == n {
                Complex::real((2 * m + 1) as f64)
            } else {
                Complex::default()
            }
        })
    })
}

/// The outer wake whose downwash eq. N projects.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OuterWake {
    /// Sclavounos' (1987): the oscillating trailing vortices and the 3-D
    /// shed sheet less its 2-D part (eq. K).
    Sclavounos,
    /// Bird & Ramesh's (2021) streamwise ULLT: the oscillating trailing
    /// vortices alone, the shed wake left to C(k)
    /// ([`streamwise_wake`](super::streamwise_wake) eq. S).
    Streamwise,
}

/// The trailing operator N(ν) of eq. N at span-reduced frequency ν ≥ 0 [-]
/// for the outer wake `wake`, by the per-speed quadrature (the corrected
/// model takes the streamwise one from `streamwise_table` instead).
pub fn trailing_operator(nu: f64, wake: OuterWake) -> Matrix {
    operators_with::<OUTER, INNER, KERNEL_POINTS>(nu, wake)[0]
}

/// N(jω) of harmonics j = 1 and 2 of the wingbeat at frequency ω [-]
/// (ν = jω: time in s/v and y in semispans, as the wingbeat's), with the
/// streamwise wake alone if `streamwise`: symmetric, as the lag matrices
/// that take them need (`shed_wake::lag_matrices`).
pub fn harmonic_operators(omega: f64, streamwise: bool) -> [Matrix; 2] {
    if streamwise {
        // Tabulated once (`streamwise_table`): N depends on ν alone, and
        // the table holds its upper triangle.
        return [1.0, 2.0].map(|j| super::streamwise_table::operator(j * omega));
    }
    // This quadrature is symmetric only to about 1e-6 of the entries (its
    // error: the streamwise fine rule by the same quadrature is symmetric
    // to rounding): its symmetric part.
    operators_with::<OUTER, INNER, KERNEL_POINTS>(omega.abs(), OuterWake::Sclavounos)
        .map(|n| std::array::from_fn(|i| std::array::from_fn(|k| (n[i][k] + n[k][i]).scale(0.5))))
}

/// Eq. N at ν = ω and 2ω [-] with P outer midpoint points, Q inner
/// Gauss–Legendre points on each side of θ and the kernel's rule of K
/// points (the two share the nodes, the modes' cosines and the kernel's
/// exponentials).
pub(super) fn operators_with<const P: usize, const Q: usize, const K: usize>(
    omega: f64,
    wake: OuterWake,
) -> [Matrix; 2] {
    let mut ops = [prandtl(); 2];
    if omega <= 0.0 {
        return ops;
    }
    let inner = gauss_legendre::<Q>();
    let (rule, streamwise) = (KernelRule::<K>::new(), StreamwiseRule::<K>::new());
    let kernels = |x: f64| match wake {
        OuterWake::Sclavounos => rule.eval_pair(x),
        OuterWake::Streamwise => streamwise.eval_pair(x),
    };
    let h = 0.5 * PI / P as f64;
    for i in 0..P {
        let theta = (i as f64 + 0.5) * h;
        let y = theta.cos();
        // Δα_n(θ)·(−π/n) = ∫₀^π cos nθ'·(K − 1/Y) dθ', split at θ' = θ.
        let mut dalpha = [[Complex::default(); LAGGED_MODES]; 2];
        for (lo, len) in [(theta, -theta), (theta, PI - theta)] {
            for &(u, w) in &inner {
                let t = lo + len * u * u * u;
                let jac = (3.0 * len * u * u).abs() * w;
                let big_y = y - t.cos();
                let (k1, k2) = kernels(omega * big_y.abs());
                let one = Complex::real(1.0);
                let regs = [k1 - one, k2 - one].map(|r| r.scale(jac / big_y));
                for n in 0..LAGGED_MODES {
                    let c = ((2 * n + 1) as f64 * t).cos();
                    for (d, reg) in dalpha.iter_mut().zip(&regs) {
                        d[n] = d[n] + reg.scale(c);
                    }
                }
            }
        }
        // (2/π)·2·∫₀^{π/2} sin θ sin mθ·(−n/π)·(…) (symmetric about π/2).
        let s = theta.sin();
        for (op, da) in ops.iter_mut().zip(&dalpha) {
            for (m, row) in op.iter_mut().enumerate() {
                let sm = ((2 * m + 1) as f64 * theta).sin();
                for (n, x) in row.iter_mut().enumerate() {
                    let nf = (2 * n + 1) as f64;
                    *x = *x + da[n].scale(-4.0 / PI * h * s * sm * nf / PI);
                }
            }
        }
    }
    ops
}

#[cfg(test)]
mod tests;
