//! The cycle analysis of the corrected model.
//!
//! Notation of MODEL.md (right wing, y from 0 to 1, θ from π/2 to π):
//! Γ = 4Σ a_n sin nθ over odd n, with a_n = A_n·d_n for the quasi-steady
//! wing, where d_n = δ_n1·α0 + c_n·α1 is the "drive" of mode n and
//! A_n = 2/(A·E + 2n) (E = 1 without the finite-chord correction). Then
//! - ∫Γ dy = π a_1, ∫Γ y dy = −4 Σ a_n I_1n;
//! - the section's effective angle is α_e = 2Γ/(a·c) = (A·E/2) Σ a_n
//!   sin nθ/sinθ, and ∫Γ α_e dy = (πA·E/2) Σ a_n² (the modes are orthogonal
//!   over the half span);
//! - the downwash angle is δ = α0 + α1·y − α_e (the trailing wake's α_i,
//!   plus with the lag the shed wake's share), so
//!   ∫Γ δ dy = π Σ (a_n d_n − (A·E/2) a_n²), which is π Σ n a_n² (MODEL.md's
//!   ∫Γα_i dy) when a_n = A_n d_n.
//!
//! Loads (units A/2 in front, as in `lifting_line::build_forms`):
//! - lift L = (A/2)·π·⟨a_1·cos ϕ⟩ (finite_amplitude eq. for the tilt);
//! - power P = (A/2)·⟨ϕ'·∫Γy dy − h'·∫Γ dy⟩ (exact in ϕ);
//! - drag D = (A/2)·⟨cos ϕ·∫Γδ dy⟩, the induced drag with the shed wake's
//!   energy, and thrust T = P − D (the energy identity, kept).
//!
//! With the shed wake the harmonic part of a_n, n ≤ 2·LAGGED_MODES − 1, is
//! multiplied by R_n (shed_wake eq. R); higher modes, side force, moments
//! and the largest section lift stay quasi-steady (on the corrected wing).
//! The glide thrust is −cos ϕ̄·D_i(ᾱ0, ᾱ1): the same wing at the mean
//! angles and mean flap angle, not flapping.

use std::f64::consts::PI;

use super::finite_amplitude::Weight;
use super::shed_wake::{self, LAGGED_MODES};
use super::{Complex, Corrections};
use crate::lifting_line::{var, Wing};
use crate::series;
use crate::wingbeat::{self, Cycle, Kinematics, Signal, HARMONICS};

/// Power below which efficiency is reported as undefined [ρSv³] (as in
/// `wingbeat`).
const POWER_FLOOR: f64 = 1e-300;

/// The signal with harmonic j multiplied by the complex factor `r(j)`
/// (j = 0 for the first harmonic): c − i·s ↦ r·(c − i·s), for
/// x(t) = Re[(c − i s) e^{iωt}].
fn lag(x: &Signal, r: impl Fn(usize) -> Complex) -> Signal {
    let mut y = *x;
    for j in 0..HARMONICS {
        let f = r(j);
        let (c, s) = (x.cos[j], x.sin[j]);
        y.cos[j] = c * f.re + s * f.im;
        y.sin[j] = s * f.re - c * f.im;
    }
    y
}

/// Analyse one cycle with the corrections `c`, on `wing` (which carries
/// the finite-chord correction when it was built with it).
pub fn analyse_corrected(wing: &Wing, kin: &Kinematics, c: Corrections) -> Cycle {
    use var::*;
    let mut cycle = wingbeat::analyse(wing, kin);
    let u = kin.load_signals();
    let half_a = 0.5 * wing.aspect_ratio();
    let ae = wing.series_aspect();
    let w = if c.finite_amplitude {
        Weight::cos_of(&kin.flap_angle)
    } else {
        Weight::ONE
    };
    let factors = c.shed_wake.then(|| {
        shed_wake::mode_factors(
            ae,
            shed_wake::reduced_frequency(kin.omega, wing.aspect_ratio()),
        )
    });

    // Quasi-steady drag with the weight: Σ Q_ij⟨u_i u_j w⟩ (α0, α1 only).
    let d = &wing.forms().induced_drag.0;
    let mut drag = 0.0;
    for i in [ALPHA0, ALPHA1] {
        for j in [ALPHA0, ALPHA1] {
            drag += d[i][j] * w.mean_product(&u[i], &u[j]);
        }
    }
    let one = Signal::constant(1.0);
    let mut lift = 0.0;
    let mut power_change = 0.0;
    for m in 0..LAGGED_MODES {
        let n = 2 * m as u32 + 1;
        let delta_n1 = if n == 1 { 1.0 } else { 0.0 };
        let drive = u[ALPHA0].combine(delta_n1, &u[ALPHA1], series::c_n(n));
        let qs = drive.combine(series::a_n(ae, n), &one, 0.0);
        let a = match &factors {
            Some(f) => lag(&qs, |j| f[j][m]),
            None => qs,
        };
        if n == 1 {
            lift = half_a * PI * w.mean_product(&a, &one);
        }
        if factors.is_some() {
            let change = a.combine(1.0, &qs, -1.0);
            power_change += half_a
                * (-4.0 * series::i_1n(n) * u[FLAP_RATE].mean_product(&change)
                    - delta_n1 * PI * u[HEAVE_RATE].mean_product(&change));
            drag += half_a
                * PI
                * (w.mean_product(&a, &drive)
                    - 0.5 * ae * w.mean_product(&a, &a)
                    - n as f64 * w.mean_product(&qs, &qs));
        }
    }
    let mean = &mut cycle.mean;
    mean.lift = lift;
    mean.power += power_change;
    mean.induced_drag = drag;
    mean.thrust = mean.power - drag;
    if c.finite_amplitude {
        cycle.glide_thrust *= kin.flap_angle.mean.cos();
    }
    let flapping = mean.power > POWER_FLOOR;
    cycle.efficiency = flapping.then(|| (mean.thrust - cycle.glide_thrust) / mean.power);
    cycle.efficiency_classic = flapping.then(|| mean.thrust / mean.power);
    cycle
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::corrections::{self, Model};
    use crate::wingbeat::Wingbeat;

    fn beat(omega: f64, phi: f64) -> Kinematics {
        Wingbeat {
            omega,
            flap_amplitude: phi,
            twist_ratio: 0.4,
            mean_root_twist: 0.06,
            mean_twist_gradient: -0.02,
            mean_flap_angle: 0.1,
            sweep_amplitude: 0.05,
            sweep_phase: 0.7,
            ..Default::default()
        }
        .kinematics()
    }

    fn only(finite_amplitude: bool, shed_wake: bool) -> Corrections {
        Corrections {
            finite_chord: false,
            finite_amplitude,
            shed_wake,
        }
    }

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * b.abs().max(1e-300)
    }

    #[test]
    fn no_correction_is_the_paper() {
        let wing = Wing::new(8.0).unwrap();
        let kin = beat(0.8, 0.3);
        let paper = wingbeat::analyse(&wing, &kin);
        // Through the dispatcher: bit for bit.
        assert_eq!(corrections::analyse(&wing, &kin, Model::Paper), paper);
        // Through the corrected path with nothing on: the same loads to
        // rounding (the lift and drag are summed in another order).
        let c = analyse_corrected(&wing, &kin, only(false, false));
        for (x, y) in [
            (c.mean.lift, paper.mean.lift),
            (c.mean.thrust, paper.mean.thrust),
            (c.mean.power, paper.mean.power),
            (c.mean.induced_drag, paper.mean.induced_drag),
        ] {
            assert!(close(x, y, 1e-12), "{x} vs {y}");
        }
    }

    #[test]
    fn shed_wake_vanishes_as_omega_goes_to_zero() {
        // The lag's change is of order k = ω/A (1 − F ≈ (π/2)k, times the
        // share of the shed wake): relative change of the flapping power
        // below 2ω/A, and → 0.
        let wing = Wing::new(8.0).unwrap();
        for omega in [1e-2, 1e-4, 1e-6] {
            let kin = beat(omega, 0.3);
            let p = wingbeat::analyse(&wing, &kin);
            let s = analyse_corrected(&wing, &kin, only(false, true));
            let flap_power = p.mean.power - 0.0;
            let rel = (s.mean.power - p.mean.power).abs() / flap_power.abs();
            assert!(rel < 2.0 * omega / 8.0, "ω = {omega}: {rel}");
            assert!(close(s.mean.lift, p.mean.lift, 1e-12));
        }
    }

    #[test]
    fn finite_amplitude_vanishes_as_the_flap_angle_goes_to_zero() {
        // The weight is 1 − O(ϕ²): relative change of lift below ϕ_max².
        let wing = Wing::new(8.0).unwrap();
        for phi in [0.1, 1e-3, 1e-5] {
            let mut kin = beat(0.8, phi);
            kin.flap_angle.mean = 0.0;
            let p = wingbeat::analyse(&wing, &kin);
            let f = analyse_corrected(&wing, &kin, only(true, false));
            let rel = (f.mean.lift - p.mean.lift).abs() / p.mean.lift;
            assert!(rel <= phi * phi / 4.0 * 1.01 + 1e-15, "Φ = {phi}: {rel}");
            assert!(close(f.mean.power, p.mean.power, 1e-12));
        }
    }

    #[test]
    fn finite_amplitude_tilts_the_mean_lift_by_j0() {
        // ϕ̄ = 0, α1 mean zero: ⟨L⟩ = L_paper·J0(Φ) exactly (the lift's
        // harmonic has no partner in cos ϕ, whose odd harmonics vanish).
        let wing = Wing::new(6.0).unwrap();
        let kin = Wingbeat {
            omega: 1.0,
            flap_amplitude: 0.35,
            twist_ratio: 0.5,
            mean_root_twist: 0.05,
            ..Default::default()
        }
        .kinematics();
        let p = wingbeat::analyse(&wing, &kin);
        let f = analyse_corrected(&wing, &kin, only(true, false));
        let j0 = super::super::finite_amplitude::bessel_j(0, 0.35);
        assert!(close(f.mean.lift, p.mean.lift * j0, 1e-13));
        // The glide's induced drag is tilted the same way on average: with
        // ᾱ0 doubled, the drag's excess scales as ᾱ0² (Φ²ᾱ0² terms).
        assert!(f.mean.induced_drag < p.mean.induced_drag);
    }

    #[test]
    fn shed_wake_in_plunge_is_garrick() {
        // Pure heave h' = Re[iq e^{iωt}] drives mode 1 alone (through α0),
        // so a_1's harmonic is A_1·R_1 times its quasi-steady value, and
        // exactly P = Re(R_1)·P_qs and T = |R_1|²·T_qs. As A → ∞, R_1 → C
        // (tested in shed_wake): Garrick's (1936) plunging airfoil, P = F·P_qs,
        // T = (F² + G²)·T_qs, η = (F² + G²)/F.
        let a = 8.0;
        let wing = Wing::new(a).unwrap();
        let omega = 0.25 * a;
        let mut kin = Kinematics {
            omega,
            ..Default::default()
        };
        kin.heave_rate = Signal::first(0.0, 0.0, -0.01);
        let p = wingbeat::analyse(&wing, &kin);
        let s = analyse_corrected(&wing, &kin, only(false, true));
        let r = shed_wake::mode_factor(a, 1, shed_wake::theodorsen(0.25));
        assert!(close(s.mean.power, r.re * p.mean.power, 1e-12));
        assert!(close(
            s.mean.thrust,
            (r.re * r.re + r.im * r.im) * p.mean.thrust,
            1e-12
        ));
        // The shed wake takes energy: η falls below the quasi-steady one.
        assert!(s.efficiency_classic.unwrap() < p.efficiency_classic.unwrap());
    }
}
