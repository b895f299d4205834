//! The finite wing's weaker shed-wake lag: R.T. Jones' aspect-ratio
//! modification of Theodorsen's function, in the form DeLaurier (1993)
//! quotes from Scherer (1968).
//!
//! [`shed_wake`](super::shed_wake) lags each section with the
//! two-dimensional C(k): the shed vorticity behind the section is taken as
//! an infinite sheet. Behind a finite wing the shed sheet is only a span
//! wide, so it induces less at the wing, and the lag is weaker the lower
//! the aspect ratio. R.T. Jones (1940, NACA Report 681, "The unsteady lift
//! of a wing of finite aspect ratio") computed the indicial and the
//! oscillating lift of elliptic wings (A = 3 and 6 as cited; the report
//! itself could not be read here) and gave approximate operational
//! equivalents of them. DeLaurier (1993, "An aerodynamic model for
//! flapping-wing flight", Aeronautical Journal 97(964), 125–130: the
//! circulatory normal force of a section, with its "modified Theodorsen
//! function" for a wing of finite aspect ratio, after Scherer 1968)
//! writes Jones' results, for a motion ∝ e^{iωt}, as
//!
//! F′(k) = 1 − C1·k²/(k² + C2²),  G′(k) = −C1·C2·k/(k² + C2²),
//! C1 = ½·A/(2.32 + A),  C2 = 0.181 + 0.772/A,        (this module's eq. J)
//!
//! i.e. C′(k, A) = 1 − C1·ik/(ik + C2), with k = ωc/(2v) the section's
//! reduced frequency (c its chord) and A the wing's aspect ratio; DeLaurier
//! applies it strip by strip, multiplied by the quasi-steady A/(2 + A). The
//! constants are the source's (not fitted to this project's lattice);
//! the equation numbers of DeLaurier's paper could not be checked here, nor
//! Jones' own table.
//!
//! As A → ∞, eq. J becomes C1 = ½, C2 = 0.181: a one-pole approximation of
//! the two-dimensional C(k), within 0.065 of it (not Theodorsen's
//! function itself). So that the correction vanishes in its limit, the
//! section's C is the exact C(k) times Jones' finite-wing factor relative
//! to his infinite wing,
//!
//! C_A(k) = C(k)·C′(k, A)/C′(k, ∞)        (this module's eq. A),
//!
//! which is C(k) as A → ∞ (strip Theodorsen, the present
//! [`shed_wake`](super::shed_wake)) and 1 as k → 0 (quasi-steady). This
//! ratio is this module's construction, not the source's; the source's
//! constants enter only through eq. J.
//!
//! Inside the lifting line the trailing vortices stay quasi-steady as in
//! [`shed_wake`](super::shed_wake): eq. A replaces each section's C(k(θ))
//! in the lag matrices, so the induced part of the angle of attack
//! weakens the lag further (DeLaurier's strip theory has no such
//! feedback: there the whole wing's lag is C′ itself).
//!
//! Measured against the vortex lattice (the stored VLM values of
//! tests/validation/vlm_closed_form.csv, the corrected model with the
//! strip lag, [`Corrections::STRIP_LAG`](super::Corrections::STRIP_LAG), and
//! this correction added; measured before the streamwise wake was on):
//! the model then lags far too little. Issue #12's goals are met in 27 of the 60
//! goal-region cases (ω = 0.25–1.5), against 50 without it (whole table
//! 31/78 against 56/78). The thrust and power errors change sign instead
//! of shrinking: worst |ΔT*| 11.6 % → 18.1 % (A = 8, Φ = 0.35, ω = 1.5,
//! κ = 0.9: +6.7 → +18.1 %), worst |ΔP| 17.2 % → 11.8 % (A = 6, Φ = 0.2,
//! ω = 1.5, κ = 0.5: −3.3 → +11.8 %), worst |ΔL| 3.7 % unchanged; the
//! largest worsening of one case is 14.1 percentage points (A = 6,
//! Φ = 0.2, ω = 1.5, κ = 0.9, ΔT* +2.2 → +16.4 %). Other readings of the
//! same source did no better (measured once, not kept): eq. J itself in
//! each section 3/60; eq. J, or eq. A, as the whole wing's lag of mode 1
//! (each section's C set so that the lifting line returns it) 5/60 and
//! 41/60. Probably Jones' finite-wing function already holds the induced
//! angle that the lifting line adds, and its one pole departs from C(k)
//! by more than the lattice departs from strip Theodorsen. So the
//! correction is off in [`Corrections::ALL`](super::Corrections::ALL).

use super::complex::Complex;

/// Jones' finite-wing modified Theodorsen function C′(k, A) = F′ + iG′ of
/// eq. J at reduced frequency k ≥ 0 [-] and aspect ratio A > 0 [-]
/// (A = ∞ gives the infinite wing's C1 = ½, C2 = 0.181).
pub fn jones_finite_wing(k: f64, aspect_ratio: f64) -> Complex {
    // ½·A/(2.32 + A), written to be ½ at A = ∞.
    let c1 = 0.5 / (1.0 + 2.32 / aspect_ratio);
    let c2 = 0.181 + 0.772 / aspect_ratio;
    let d = k * k + c2 * c2;
    Complex::new(1.0 - c1 * k * k / d, -c1 * c2 * k / d)
}

/// The ratio C′(k, A)/C′(k, ∞) of eq. A: the finite wing's factor on the
/// section's C(k) (1 at k = 0 and as A → ∞).
pub fn finite_wing_factor(k: f64, aspect_ratio: f64) -> Complex {
    jones_finite_wing(k, aspect_ratio) / jones_finite_wing(k, f64::INFINITY)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::corrections::shed_wake::theodorsen;

    #[test]
    fn the_form_of_eq_j() {
        // C′(k, A) at A = 6, k = 0.2 by hand: C1 = 3/8.32, C2 = 0.181 +
        // 0.772/6; F′ = 1 − C1·0.04/(0.04 + C2²), G′ = −C1·C2·0.2/(0.04 + C2²).
        let (c1, c2) = (3.0 / 8.32, 0.181 + 0.772 / 6.0);
        let d = 0.04 + c2 * c2;
        let c = jones_finite_wing(0.2, 6.0);
        assert!((c.re - (1.0 - c1 * 0.04 / d)).abs() < 1e-15, "{c:?}");
        assert!((c.im + c1 * c2 * 0.2 / d).abs() < 1e-15, "{c:?}");
        // Its one pole: C′ = 1 − C1·ik/(ik + C2).
        let ik = Complex::new(0.0, 0.2);
        let pole = Complex::real(1.0) - ik.scale(c1) / (ik + Complex::real(c2));
        assert!((pole - c).abs() < 1e-15);
    }

    #[test]
    fn limits() {
        // k → 0: C′ → 1 and the factor → 1 (quasi-steady), at every A.
        for a in [3.0, 6.0, 12.0, f64::INFINITY] {
            assert_eq!(jones_finite_wing(0.0, a), Complex::real(1.0));
            assert_eq!(finite_wing_factor(0.0, a), Complex::real(1.0));
        }
        // k → ∞: F′ → 1 − C1, G′ → 0; the infinite wing's 1 − ½ = C(∞).
        let c = jones_finite_wing(1e8, f64::INFINITY);
        assert!((c.re - 0.5).abs() < 1e-12 && c.im.abs() < 1e-8, "{c:?}");
        // A → ∞: the factor → 1, so C_A → C (strip Theodorsen).
        for k in [0.05, 0.2, 1.0] {
            let f = finite_wing_factor(k, 1e12);
            assert!((f - Complex::real(1.0)).abs() < 1e-10, "{k}: {f:?}");
        }
        // The infinite wing's one pole is within 0.065 of C(k) (its own
        // error as an approximation of Theodorsen's function; measured at
        // most 0.0648, at k = 0.12).
        let mut worst = (0.0_f64, 0.0);
        for i in 1..=200 {
            let k = 0.01 * i as f64;
            let d = (jones_finite_wing(k, f64::INFINITY) - theodorsen(k)).abs();
            if d > worst.0 {
                worst = (d, k);
            }
        }
        assert!(worst.0 < 0.065, "{worst:?}");
    }

    #[test]
    fn the_finite_wing_lags_less() {
        // The lag 1 − C′ shrinks with the aspect ratio at every k, and
        // with it that of C_A = C·C′(A)/C′(∞).
        for k in [0.05, 0.1, 0.3, 1.0] {
            let c = theodorsen(k);
            let mut last = 0.0;
            for a in [3.0, 6.0, 12.0, 1e6] {
                let lag = (Complex::real(1.0) - c * finite_wing_factor(k, a)).abs();
                assert!(lag > last, "k = {k}, A = {a}: {lag} vs {last}");
                last = lag;
            }
        }
    }
}
