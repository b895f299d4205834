//! The corrected model's cycle means for the tethered standard wingbeat in
//! closed form, for fast trims: O(1) per (ᾱ_g0, Φ) after an O(1) set-up
//! per frequency (one Theodorsen function).
//!
//! The formulas are those of `cycle` (see there) specialised to α0 = a
//! constant, α1 = ᾱ1 + (1 − κ)ϕ', ϕ = ϕ̄ + Φ cos ωt, h' = 0. With
//! complex amplitudes (x(t) = x̄ + Re[X e^{iωt}]), ϕ' has amplitude iq,
//! q = Φω, and the weight cos ϕ has mean w̄ = cos ϕ̄·J0(Φ) and cosine
//! harmonics W1 = −2 sin ϕ̄·J1(Φ), W2 = −2 cos ϕ̄·J2(Φ) (Jacobi–Anger).
//! For first-harmonic x, y:
//!
//! ⟨x y w⟩ = w̄(x̄ȳ + ½Re XY*) + ½W1(x̄ Re Y + ȳ Re X) + ¼W2 Re XY.  (eq. T)
//!
//! `tests` checks every mean against `cycle::analyse_corrected`.

use std::f64::consts::PI;

use super::finite_amplitude::bessel_j;
use super::shed_wake::{self, LAGGED_MODES};
use super::{Complex, Corrections};
use crate::lifting_line::{var, Wing};
use crate::series;

/// The cycle means of one wing [ρSv², ρSv³].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Means {
    /// Mean lift [ρSv²].
    pub lift: f64,
    /// Mean thrust [ρSv²].
    pub thrust: f64,
    /// Mean power [ρSv³].
    pub power: f64,
    /// Thrust of the same wing gliding at the mean angles, T_glide [ρSv²].
    pub glide_thrust: f64,
}

/// A first-harmonic signal: mean and complex amplitude.
#[derive(Debug, Clone, Copy)]
struct Harm {
    mean: f64,
    amp: Complex,
}

/// The weight cos ϕ: mean and cosine harmonics 1, 2.
#[derive(Debug, Clone, Copy)]
struct W3 {
    mean: f64,
    c1: f64,
    c2: f64,
}

impl W3 {
    /// Eq. T.
    fn triple(&self, x: Harm, y: Harm) -> f64 {
        let xy_conj = x.amp * y.amp.conj();
        let xy = x.amp * y.amp;
        self.mean * (x.mean * y.mean + 0.5 * xy_conj.re)
            + 0.5 * self.c1 * (x.mean * y.amp.re + y.mean * x.amp.re)
            + 0.25 * self.c2 * xy.re
    }
}

/// The tethered standard wingbeat at one frequency, on one wing.
#[derive(Debug, Clone)]
pub struct Tethered {
    corrections: Corrections,
    omega: f64,
    half_a: f64,
    ae: f64,
    /// 1 − κ.
    kappa_c: f64,
    /// ᾱ1 [rad].
    alpha1: f64,
    /// (sin ϕ̄, cos ϕ̄).
    flap_mean: (f64, f64),
    /// Induced-drag form entries d00, d01, d11 [ρSv²].
    induced: (f64, f64, f64),
    /// Quasi-steady power per (1 − κ)q² [ρSv³].
    power_qs: f64,
    /// A_n, c_n and R_n (harmonic 1) of the lagged modes.
    modes: [(f64, f64, Complex); LAGGED_MODES],
}

impl Tethered {
    /// Set up for dimensionless frequency ω, twist ratio κ, mean twist
    /// gradient ᾱ1 [rad] and mean flap angle ϕ̄ [rad].
    pub fn new(
        wing: &Wing,
        c: Corrections,
        omega: f64,
        twist_ratio: f64,
        mean_twist_gradient: f64,
        mean_flap_angle: f64,
    ) -> Tethered {
        let ae = wing.series_aspect();
        let k = shed_wake::reduced_frequency(omega, wing.aspect_ratio());
        let theo = if c.shed_wake {
            shed_wake::theodorsen(k)
        } else {
            Complex::real(1.0)
        };
        let mut modes = [(0.0, 0.0, Complex::real(1.0)); LAGGED_MODES];
        for (m, mode) in modes.iter_mut().enumerate() {
            let n = 2 * m as u32 + 1;
            *mode = (
                series::a_n(ae, n),
                series::c_n(n),
                shed_wake::mode_factor(ae, n, theo),
            );
        }
        let d = &wing.forms().induced_drag.0;
        let half_a = 0.5 * wing.aspect_ratio();
        Tethered {
            corrections: c,
            omega,
            half_a,
            ae,
            kappa_c: 1.0 - twist_ratio,
            alpha1: mean_twist_gradient,
            flap_mean: mean_flap_angle.sin_cos(),
            induced: (
                d[var::ALPHA0][var::ALPHA0],
                d[var::ALPHA0][var::ALPHA1],
                d[var::ALPHA1][var::ALPHA1],
            ),
            // (A/2)·(16/π)·S2·⟨ϕ'α1⟩ with ⟨ϕ'α1⟩ = (1 − κ)q²/2.
            power_qs: half_a * 8.0 / PI * wing.sums().s2,
            modes,
        }
    }

    fn weight(&self, phi: f64) -> W3 {
        if !self.corrections.finite_amplitude {
            return W3 {
                mean: 1.0,
                c1: 0.0,
                c2: 0.0,
            };
        }
        let (s, c) = self.flap_mean;
        W3 {
            mean: c * bessel_j(0, phi),
            c1: -2.0 * s * bessel_j(1, phi),
            c2: -2.0 * c * bessel_j(2, phi),
        }
    }

    /// The lagged and quasi-steady harmonic of a_n per unit q (drive
    /// amplitude c_n(1 − κ)·i per unit q).
    fn mode_amp(&self, m: usize) -> (Complex, Complex) {
        let (an, cn, r) = self.modes[m];
        let h = Complex::new(0.0, cn * self.kappa_c * an);
        (h * r, h)
    }

    /// The mean root angle ᾱ_g0 [rad] at which one wing's mean lift is
    /// `lift` [ρSv²] for flap amplitude Φ [rad] (the lift is linear in it).
    pub fn root_angle(&self, lift: f64, phi: f64) -> f64 {
        let w = self.weight(phi);
        let q = phi * self.omega;
        let (a1, c1, _) = self.modes[0];
        let x1 = self.mode_amp(0).0.scale(q);
        let per = self.half_a * PI;
        (lift / per - 0.5 * w.c1 * x1.re) / (w.mean * a1) - c1 * self.alpha1
    }

    /// The cycle means at mean root angle a = ᾱ_g0 [rad] and flap
    /// amplitude Φ [rad].
    pub fn means(&self, a: f64, phi: f64) -> Means {
        let w = self.weight(phi);
        let q = phi * self.omega;
        let (d00, d01, d11) = self.induced;
        let b = self.alpha1;
        let kq2 = (self.kappa_c * q).powi(2);
        let glide = d00 * a * a + 2.0 * d01 * a * b + d11 * b * b;
        let mut drag = w.mean * glide + d11 * (0.5 * w.mean - 0.25 * w.c2) * kq2;
        let mut power = self.power_qs * self.kappa_c * q * q;
        let mut lift = 0.0;
        for m in 0..LAGGED_MODES {
            let n = 2 * m + 1;
            let (an, cn, _) = self.modes[m];
            let (x, x0) = self.mode_amp(m);
            let (x, x0) = (x.scale(q), x0.scale(q));
            let dmean = if n == 1 { a } else { 0.0 } + cn * b;
            let a_lag = Harm {
                mean: an * dmean,
                amp: x,
            };
            if n == 1 {
                lift = self.half_a * PI * (w.mean * a_lag.mean + 0.5 * w.c1 * x.re);
            }
            if self.corrections.shed_wake {
                let a_qs = Harm {
                    mean: an * dmean,
                    amp: x0,
                };
                let drive = Harm {
                    mean: dmean,
                    amp: Complex::new(0.0, cn * self.kappa_c * q),
                };
                // ⟨ϕ' a_n⟩ = ½ q Im X_n.
                power += self.half_a * (-4.0 * series::i_1n(n as u32)) * 0.5 * q * (x - x0).im;
                drag += self.half_a
                    * PI
                    * (w.triple(a_lag, drive)
                        - 0.5 * self.ae * w.triple(a_lag, a_lag)
                        - n as f64 * w.triple(a_qs, a_qs));
            }
        }
        let glide_scale = if self.corrections.finite_amplitude {
            self.flap_mean.1
        } else {
            1.0
        };
        Means {
            lift,
            thrust: power - drag,
            power,
            glide_thrust: -glide_scale * glide,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::corrections::cycle::analyse_corrected;
    use crate::wingbeat::Wingbeat;

    #[test]
    fn closed_form_means_match_the_general_analysis() {
        // Two implementations of the same formulas (eq. T against the
        // general triple products): agreement to rounding, 1e-11 relative.
        for c in [
            Corrections::ALL,
            Corrections {
                finite_chord: true,
                finite_amplitude: false,
                shed_wake: true,
            },
            Corrections {
                finite_chord: false,
                finite_amplitude: true,
                shed_wake: false,
            },
        ] {
            let wing =
                crate::corrections::wing(7.0, crate::corrections::Model::Corrected(c)).unwrap();
            for (omega, phi, kappa, a1, mean_flap) in [
                (0.8, 0.35, 0.5, 0.0, 0.0),
                (1.5, 0.6, 0.9, -0.02, 0.1),
                (0.3, 0.2, 0.0, 0.03, -0.15),
            ] {
                let t = Tethered::new(&wing, c, omega, kappa, a1, mean_flap);
                let a = 0.07;
                let kin = Wingbeat {
                    omega,
                    flap_amplitude: phi,
                    twist_ratio: kappa,
                    mean_root_twist: a,
                    mean_twist_gradient: a1,
                    mean_flap_angle: mean_flap,
                    ..Default::default()
                }
                .kinematics();
                let g = analyse_corrected(&wing, &kin, c);
                let m = t.means(a, phi);
                for (x, y, name) in [
                    (m.lift, g.mean.lift, "lift"),
                    (m.thrust, g.mean.thrust, "thrust"),
                    (m.power, g.mean.power, "power"),
                    (m.glide_thrust, g.glide_thrust, "glide"),
                ] {
                    assert!(
                        (x - y).abs() <= 1e-11 * y.abs().max(1e-6),
                        "{c:?} ω = {omega}: {name} {x} vs {y}"
                    );
                }
                // The root angle inverts the lift.
                let back = t.root_angle(m.lift, phi);
                assert!((back - a).abs() < 1e-13, "{back}");
            }
        }
    }
}
