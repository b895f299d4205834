//! The streamwise-vorticity variant of the oscillating wake: Bird & Ramesh's
//! (2021, "Unsteady lifting-line theory and the influence of wake
//! vorticity on aerodynamic loads", Theor. Comput. Fluid Dyn. 35:609–631)
//! ULLT whose outer wake holds only the trailing (streamwise) vorticity.
//!
//! [`oscillating_wake`](super::oscillating_wake) (Sclavounos 1987) adds
//! to each section's 2-D problem the 3-D wake's downwash minus its 2-D
//! part: the oscillating trailing vortices AND the finite-width shed sheet
//! less the infinite one that C(k) holds. Bird & Ramesh also propose an
//! outer solution with the streamwise vorticity alone: the trailing
//! vortices with the phase of their shedding time, and the shed wake left
//! as C(k) has it (the infinite 2-D sheet, not corrected for the span).
//! (As the streamwise_filaments downwash model of Bird's public code,
//! github.com/hjabird/LiftingLineTheory.jl src/HarmonicULLT.jl, has it:
//! the same inner solution, only the outer kernel changed; no code taken.)
//! It is not the consistent matched expansion, and they compare both
//! with Euler CFD on rectangular wings. In this module's notation (that of
//! oscillating_wake's eq. K, time in s/v, y in semispans, e^{iνt}) its
//! kernel is the trailing part alone,
//!
//! K_T(Y) = ∫₀^∞ e^{−iνξ}·Y/R³ dξ = sgn Y·k_T(ν|Y|)/|Y|,
//! k_T(x) = ∫₀^∞ e^{−ixt}(1 + t²)^{−3/2} dt
//!        = 1 + ix·∫₀^∞ e^{−ixt}(t/√(1 + t²) − 1) dt,
//!
//! and with the path turned to t = −iτ as for eq. K (t/√(1 + t²) is
//! −iτ/√(1 − τ²) below the branch point τ = 1 and τ/√(τ² − 1) above it),
//!
//! k_T(x) = x·K1(x) − i·x·M(x),  M(x) = ∫₀¹ e^{−xτ}τ/√(1 − τ²) dτ
//!        = ∫₀^{π/2} e^{−x sin φ} sin φ dφ                 (this module's eq. S)
//!
//! (the real part is the classical ∫₀^∞ cos(xt)(1 + t²)^{−3/2} dt =
//! x·K1(x)). k_T(0) = 1 (Prandtl); as x → ∞, k_T ≈ −i/x → 0. This module
//! derives eq. S itself; the tests check it against the direct integral on
//! another path. It replaces eq. K in oscillating_wake's eq. N, nothing
//! else; the 2-D shed wake stays in C(k), so nothing is counted twice (the
//! 3-D correction of the shed wake is left out, not added).
//!
//! Measured against the stored VLM values (tests/oscillating_wake_goals.rs,
//! on the strip lag, [`Corrections::STRIP_LAG`](super::Corrections::STRIP_LAG),
//! with `oscillating_wake`): 50 of the 60 goal-region cases meet issue
//! #12's goals (8 of the strip lag's 10 misses fixed, 8 passing cases lost;
//! worst |ΔL|, |ΔT*|, |ΔP| 3.7, 11.7, 12.2 %); with the pitch rate too, 58
//! (all 10 misses fixed, 2 lost by ΔP = +4.0 and +4.1 %; worst 3.7, 5.9,
//! 4.05 %), and 12 of 12 lattice cases held out of that choice. The best of
//! the variants tried, chosen after the fact, of a model that is not the
//! consistent expansion: in `Corrections::ALL` with the pitch rate since
//! 2026-12-16, its operator from `streamwise_table`.

use std::f64::consts::PI;

use super::complex::Complex;
use super::wake_functions::{gauss_legendre, x_k1};

/// Gauss–Legendre points of M(x) (a smooth integrand; 16 points agree
/// with 400 to 1e-12 for x ≤ 12, tested).
const M_POINTS: usize = 16;

/// The kernel k_T(x) of eq. S at x = ν|Y| ≥ 0 [-] (k_T(0) = 1).
pub fn kernel(x: f64) -> Complex {
    StreamwiseRule::<M_POINTS>::new().eval(x)
}

/// Eq. S with M on an N-point Gauss–Legendre rule in φ; each node is
/// (weight, sin φ).
pub(super) struct StreamwiseRule<const N: usize> {
    m: [(f64, f64); N],
}

impl<const N: usize> StreamwiseRule<N> {
    pub(super) fn new() -> Self {
        StreamwiseRule {
            m: gauss_legendre::<N>().map(|(u, w)| {
                let s = (0.5 * PI * u).sin();
                (0.5 * PI * w * s, s)
            }),
        }
    }

    /// k_T(x) of eq. S.
    pub(super) fn eval(&self, x: f64) -> Complex {
        self.eval_pair(x).0
    }

    /// k_T(x) and k_T(2x) of eq. S, the exponentials of 2x as squares of
    /// those of x.
    pub(super) fn eval_pair(&self, x: f64) -> (Complex, Complex) {
        if x <= 0.0 {
            return (Complex::real(1.0), Complex::real(1.0));
        }
        let (m1, m2) = self.m.iter().fold((0.0, 0.0), |(s1, s2), &(w, s)| {
            let e = (-x * s).exp();
            (s1 + w * e, s2 + w * e * e)
        });
        (
            Complex::new(x_k1(x), -x * m1),
            Complex::new(x_k1(2.0 * x), -2.0 * x * m2),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kernel_is_the_direct_trailing_integral() {
        // Eq. S against ∫₀^∞ e^{−ixξ}(1 + ξ²)^{−3/2} dξ on the ray
        // ξ = r·e^{−iπ/4} (analytic between it and the real axis, the
        // branch points ±i off both), Simpson's rule: agreement to 1e-7
        // (A&S's error in x·K1, 8e-9 to 2.2e-7·x·K1).
        let dir = Complex::new(1.0, -1.0).scale(std::f64::consts::FRAC_1_SQRT_2);
        for x in [0.01, 0.1, 0.5, 1.0, 2.0, 4.0, 8.0] {
            let f = |r: f64| {
                let xi = dir.scale(r);
                let one = Complex::real(1.0);
                let inv_r = one / (one + xi * xi).sqrt();
                (Complex::new(0.0, -x) * xi).exp() * inv_r * inv_r * inv_r * dir
            };
            let simpson = |a, b, n| super::super::wake_functions::simpson(f, a, b, n);
            let d = simpson(0.0, 20.0, 4000) + simpson(20.0, (60.0 / x).max(40.0), 20000);
            let k = kernel(x);
            assert!((k - d).abs() < 1e-7, "x = {x}: {k:?} vs {d:?}");
        }
    }

    #[test]
    fn kernel_limits_and_quadrature() {
        // x → 0: Prandtl, k_T → 1 (k_T − 1 ≈ −ix at first order).
        assert_eq!(kernel(0.0), Complex::real(1.0));
        let k = kernel(1e-6);
        assert!((k - Complex::new(1.0, -1e-6)).abs() < 1e-10, "{k:?}");
        // x → ∞: k_T ≈ −i/x (M ≈ 1/x², x·K1 exponentially small): within
        // 1 % at x = 50.
        let k = kernel(50.0);
        assert!((k - Complex::new(0.0, -0.02)).abs() < 2e-4, "{k:?}");
        // The 16-point rule of M against 400 points: 1e-12.
        let fine = StreamwiseRule::<400>::new();
        for x in [0.01, 0.3, 1.0, 3.0, 12.0] {
            let d = (kernel(x) - fine.eval(x)).abs();
            assert!(d < 1e-12, "x = {x}: {d}");
        }
    }
}
