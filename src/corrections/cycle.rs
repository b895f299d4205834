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
//! - power P = (A/2)·⟨ϕ'·∫Γy dy − h'·∫Γ dy⟩ (exact in ϕ), plus with the
//!   pitch-rate correction Theodorsen's non-circulatory power of the
//!   twisting sections (`pitch_rate::noncirculatory_power`; its
//!   three-quarter-chord angle is one more drive of the modes);
//! - drag D = (A/2)·⟨cos ϕ·∫Γδ dy⟩, the induced drag with the shed wake's
//!   energy, and thrust T = P − D (the energy identity, kept).
//!
//! With the shed wake the harmonic part of (a_1, a_3, …, a_{2M−1}),
//! M = LAGGED_MODES, is K·(d_1, …) with the lag matrix K of
//! `shed_wake::lag_matrix` (each section lagged at its own reduced
//! frequency; with the oscillating wake, `oscillating_wake` eq. N in
//! place of Prandtl's diag(n) in K); higher modes, side force, moments
//! and the largest section lift stay quasi-steady (on the corrected wing).
//! The glide thrust is −cos ϕ̄·D_i(ᾱ0, ᾱ1): the same wing at the mean
//! angles and mean flap angle, not flapping.
//!
//! The corrected means themselves (drives, lag, lift, power change, drag)
//! are in `cycle/means.rs`; this file joins them to the paper's means in
//! one cycle analysis.

mod means;

pub use means::Modes;
pub(super) use means::{Core, Extra, TwistTerms};

use super::finite_amplitude::WeightForm;
use super::Corrections;
use crate::lifting_line::{var, Loads, QuadForm, Wing};
use crate::wingbeat::{self, Cycle, Kinematics, Signal, POWER_FLOOR};

/// Analyse one cycle with the corrections `c`, on `wing` (which carries
/// the finite-chord correction when it was built with it).
pub fn analyse_corrected(wing: &Wing, kin: &Kinematics, c: Corrections) -> Cycle {
    Setup::new(wing, kin.omega, c).analyse(wing, kin)
}

/// The frequency-dependent set-up of [`analyse_corrected`] (the lag
/// matrices and the mode factors), to share between analyses at one
/// frequency.
#[derive(Debug, Clone)]
pub struct Setup {
    core: Core,
    corrections: Corrections,
}

impl Setup {
    /// For the wing `wing` at frequency ω [-] with corrections `c`.
    pub fn new(wing: &Wing, omega: f64, c: Corrections) -> Setup {
        Setup::with_modes(wing, &Modes::new(wing), omega, c)
    }

    /// [`Setup::new`] with the wing's modes' constants already built.
    pub fn with_modes(wing: &Wing, modes: &Modes, omega: f64, c: Corrections) -> Setup {
        Setup {
            core: Core::new(wing, modes, omega, c),
            corrections: c,
        }
    }

    /// [`analyse_corrected`] of `kin`, whose frequency must be this
    /// set-up's, on the wing it was built for.
    pub fn analyse(&self, wing: &Wing, kin: &Kinematics) -> Cycle {
        self.analyse_weighted(wing, kin, &self.weight(&kin.flap_angle))
    }

    /// The triple means of the weight cos ϕ(t) of the flap signal `flap`
    /// (or of 1 without the finite-amplitude correction), to share between
    /// analyses of kinematics with that flap signal.
    pub fn weight(&self, flap: &Signal) -> WeightForm {
        self.core.weight(flap)
    }

    /// [`Setup::analyse`] with `w` = [`Setup::weight`] of `kin`'s flap
    /// angle.
    pub fn analyse_weighted(&self, wing: &Wing, kin: &Kinematics, w: &WeightForm) -> Cycle {
        analyse_with(wing, kin, self.corrections, &self.core, w)
    }

    /// The mean lift, thrust and power of [`Setup::analyse_weighted`] and
    /// its largest section lift (the same numbers), without the rest of
    /// the cycle (moments, side force, efficiencies): what the free climbs'
    /// residuals and the free trims' brackets need.
    pub fn means_weighted(&self, wing: &Wing, kin: &Kinematics, w: &WeightForm) -> CycleMeans {
        let u = kin.load_signals();
        let m = means_of(&u, kin, &self.core, w);
        CycleMeans {
            max_section_lift: wingbeat::max_section_lift(wing, &u[var::ALPHA0], &u[var::ALPHA1]),
            ..m
        }
    }

    /// The mean lift of [`Setup::analyse`] alone [ρSv²] (the same number,
    /// without the rest of the cycle), with `w` as in
    /// [`Setup::analyse_weighted`].
    pub fn lift_weighted(&self, kin: &Kinematics, w: &WeightForm) -> f64 {
        self.core
            .lift(&kin.load_signals(), w, &self.core.extra(kin))
    }

    /// The mean lift of [`Setup::analyse`] [ρSv²] as the cubic
    /// ℓ0 + ℓ1·x + ℓ2·x² + ℓ3·x³ in a shift x [rad] of `kin`'s mean root
    /// twist (`kin` otherwise unchanged; exact), with `w` as in
    /// [`Setup::analyse_weighted`].
    pub fn lift_cubic(&self, kin: &Kinematics, w: &WeightForm) -> [f64; 4] {
        self.core.lift_cubic(kin, w)
    }
}

/// The corrected mean lift, thrust and power of one cycle and its largest
/// section lift.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CycleMeans {
    /// Mean lift [ρSv²].
    pub lift: f64,
    /// Mean thrust [ρSv²].
    pub thrust: f64,
    /// Mean power [ρSv³].
    pub power: f64,
    /// Mean drag D = P − T, the induced drag with the shed wake's energy
    /// [ρSv²].
    pub induced_drag: f64,
    /// Largest section |c_l| over span and cycle [-] (quasi-steady, on the
    /// corrected wing).
    pub max_section_lift: f64,
}

/// The corrected lift, thrust, power and drag of the load signals `u`: the
/// paper's quasi-steady power (`Core::quasi_steady_power`, its four
/// products rather than the whole Gram matrix) plus the parts' change, the
/// parts' lift and drag, and T = P − D. The largest section lift is left
/// at 0 (the caller's, where it needs it).
fn means_of(u: &[Signal; var::LEN], kin: &Kinematics, core: &Core, w: &WeightForm) -> CycleMeans {
    let p = core.parts(u, w, &core.extra(kin));
    let power = core.quasi_steady_power(u) + p.power_change;
    CycleMeans {
        lift: p.lift,
        thrust: power - p.drag,
        power,
        induced_drag: p.drag,
        max_section_lift: 0.0,
    }
}

fn analyse_with(
    wing: &Wing,
    kin: &Kinematics,
    c: Corrections,
    core: &Core,
    w: &WeightForm,
) -> Cycle {
    let u = kin.load_signals();
    // The paper's means that stay (moments, side force) from one Gram
    // matrix of the signals; lift, thrust, power and induced drag are the
    // corrected ones (`means_of`, with the efficiencies below).
    let g = wingbeat::gram(&u);
    let forms = wing.forms();
    let paper = |q: &QuadForm| wingbeat::mean_by_gram(q, &g);
    let m = means_of(&u, kin, core, w);
    let means = Loads {
        lift: m.lift,
        thrust: m.thrust,
        side_force: paper(&forms.side_force),
        power: m.power,
        induced_drag: m.induced_drag,
        roll_moment: paper(&forms.roll_moment),
        pitch_moment: paper(&forms.pitch_moment),
        yaw_moment: paper(&forms.yaw_moment),
    };
    let mut cycle = wingbeat::cycle_of(wing, &u, means);
    let mean = cycle.mean;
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
    use crate::corrections::{self, shed_wake, Model};
    use crate::series;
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
            finite_amplitude,
            shed_wake,
            ..Corrections::NONE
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
    fn quasi_steady_power_is_the_power_form_mean() {
        // `Core::quasi_steady_power` takes four products of the power form;
        // the general mean over all its entries must agree (to rounding,
        // 1e-14: the sums run in another order), with every signal present.
        let wing = corrections::wing(7.0, Model::Corrected(Corrections::ALL)).unwrap();
        let mut kin = beat(1.1, 0.5);
        kin.heave_rate = Signal {
            mean: 0.01,
            cos: [0.03, -0.004],
            sin: [0.01, 0.002],
        };
        let u = kin.load_signals();
        assert!(u.iter().all(|x| x.mean_product(x) > 0.0));
        let core = Core::new(&wing, &Modes::new(&wing), kin.omega, Corrections::ALL);
        let general = wingbeat::mean_of(&wing.forms().power, &u);
        assert!(close(core.quasi_steady_power(&u), general, 1e-14));
    }

    #[test]
    fn means_alone_are_the_cycle_analysis_means() {
        // `Setup::means_weighted` (the climbs' residuals) and the whole cycle
        // analysis must give the same lift, thrust, power, induced drag and
        // largest section lift: bit for bit, on a wingbeat with a sweep, a
        // body pitch and a heave (as free flight has them).
        let wing = corrections::wing(7.0, Model::Corrected(Corrections::ALL)).unwrap();
        let mut kin = beat(1.1, 0.5);
        kin.pitch = Signal {
            mean: 0.02,
            cos: [0.01, 0.0],
            sin: [-0.015, 0.002],
        };
        kin.heave_rate = Signal {
            mean: 0.0,
            cos: [0.03, 0.0],
            sin: [0.01, 0.0],
        };
        for c in [Corrections::ALL, Corrections::STRIP_LAG, only(true, false)] {
            let s = Setup::new(&wing, kin.omega, c);
            let w = s.weight(&kin.flap_angle);
            let (m, cycle) = (
                s.means_weighted(&wing, &kin, &w),
                s.analyse_weighted(&wing, &kin, &w),
            );
            assert_eq!(
                [
                    m.lift,
                    m.thrust,
                    m.power,
                    m.induced_drag,
                    m.max_section_lift
                ],
                [
                    cycle.mean.lift,
                    cycle.mean.thrust,
                    cycle.mean.power,
                    cycle.mean.induced_drag,
                    cycle.max_section_lift
                ],
                "{c:?}"
            );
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
    fn finite_wing_lag_limits() {
        // ω → 0: the finite wing's lag vanishes with the strip one (the
        // quasi-steady model, as in shed_wake_vanishes_as_omega_goes_to_zero).
        let fw = Corrections {
            finite_wing_lag: true,
            ..only(false, true)
        };
        let wing = Wing::new(8.0).unwrap();
        for omega in [1e-2, 1e-4, 1e-6] {
            let kin = beat(omega, 0.3);
            let p = wingbeat::analyse(&wing, &kin);
            let s = analyse_corrected(&wing, &kin, fw);
            let rel = (s.mean.power - p.mean.power).abs() / p.mean.power.abs();
            assert!(rel < 2.0 * omega / 8.0, "ω = {omega}: {rel}");
            assert!(close(s.mean.lift, p.mean.lift, 1e-12));
        }
        // At ω = 1 it moves the power towards the quasi-steady value (a
        // weaker lag), and without the shed wake it does nothing.
        let kin = beat(1.0, 0.3);
        let p = wingbeat::analyse(&wing, &kin).mean.power;
        let strip = analyse_corrected(&wing, &kin, only(false, true)).mean.power;
        let finite = analyse_corrected(&wing, &kin, fw).mean.power;
        assert!(
            (finite - p).abs() < (strip - p).abs(),
            "{p} {strip} {finite}"
        );
        let off = Corrections {
            finite_wing_lag: true,
            ..only(true, false)
        };
        assert_eq!(
            analyse_corrected(&wing, &kin, off).mean,
            analyse_corrected(&wing, &kin, only(true, false)).mean
        );
    }

    #[test]
    fn finite_amplitude_vanishes_with_the_angles() {
        // Every angle of the wingbeat scaled by ε: the lift is O(ε) and the
        // correction O(ε³) (the weight 1 − O(ϕ²), the third-order angle
        // terms), so its relative size falls as ε²: the ratio between
        // ε = 0.1 and 0.01 is 1e-2 to within the next order (allowed
        // 0.8e-2 to 1.2e-2), and the power likewise.
        let wing = Wing::new(8.0).unwrap();
        let rel = |eps: f64| {
            let kin = Wingbeat {
                omega: 0.8,
                flap_amplitude: 3.0 * eps,
                twist_ratio: 0.4,
                mean_root_twist: 0.6 * eps,
                mean_twist_gradient: -0.2 * eps,
                mean_flap_angle: eps,
                ..Default::default()
            }
            .kinematics();
            let p = wingbeat::analyse(&wing, &kin);
            let f = analyse_corrected(&wing, &kin, only(true, false));
            (
                (f.mean.lift / p.mean.lift - 1.0).abs(),
                (f.mean.power / p.mean.power - 1.0).abs(),
            )
        };
        let (l1, p1) = rel(0.1);
        let (l2, p2) = rel(0.01);
        assert!(
            l1 > 1e-4 && (0.8e-2..1.2e-2).contains(&(l2 / l1)),
            "{l1} {l2}"
        );
        assert!(
            p1 > 1e-4 && (0.8e-2..1.2e-2).contains(&(p2 / p1)),
            "{p1} {p2}"
        );
    }

    #[test]
    fn finite_amplitude_tilts_the_mean_lift_by_j0() {
        // ϕ̄ = 0, rigid wing, ᾱ1 = 0: the lift's harmonic has no partner in
        // cos ϕ (whose odd harmonics vanish), and of the third-order angle
        // terms only −α_g0³/6 has a mean, so exactly
        // ⟨L⟩ = L_paper·J0(Φ)·(1 − α_g0²/6).
        let wing = Wing::new(6.0).unwrap();
        let a = 0.05;
        let kin = Wingbeat {
            omega: 1.0,
            flap_amplitude: 0.35,
            mean_root_twist: a,
            ..Default::default()
        }
        .kinematics();
        let p = wingbeat::analyse(&wing, &kin);
        let f = analyse_corrected(&wing, &kin, only(true, false));
        let j0 = super::super::bessel_j::upto_4(0.35)[0];
        assert!(close(
            f.mean.lift,
            p.mean.lift * j0 * (1.0 - a * a / 6.0),
            1e-13
        ));
        // The glide's induced drag is tilted the same way on average.
        assert!(f.mean.induced_drag < p.mean.induced_drag);
    }

    #[test]
    fn shed_wake_in_plunge() {
        // Pure heave h' = Re[iq e^{iωt}] drives mode 1 alone (through α0), and
        // only a_1 carries the heave's power: P = Re(K_11/A_1)·P_qs exactly.
        // In strip theory (K_11 → A_1·C) that is Garrick's (1936) plunging
        // airfoil, P = F·P_qs. The shed wake takes energy: η falls.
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
        let k = shed_wake::lag_matrix(a, shed_wake::root_reduced_frequency(omega, a));
        let a1 = series::a_n(a, 1);
        assert!(close(s.mean.power, k[0][0].re / a1 * p.mean.power, 1e-12));
        assert!(s.mean.power < p.mean.power);
        assert!(s.efficiency_classic.unwrap() < p.efficiency_classic.unwrap());
    }

    #[test]
    fn lift_cubic_is_the_lift_at_shifted_root_twists() {
        // The cubic of `Setup::lift_cubic` against the cycle's lift at four
        // shifts of the mean root twist, for kinematics with a root twist
        // that oscillates, a body pitch and a heave (every product with r
        // of the expansion), with and without the angle terms: to 1e-12 of
        // the lift (rounding of the expansion's reordered sums).
        let wing = corrections::wing(7.0, Model::Corrected(Corrections::ALL)).unwrap();
        let mut kin = beat(0.9, 0.5);
        kin.root_twist = Signal {
            mean: 0.04,
            cos: [0.03, -0.01],
            sin: [0.05, 0.02],
        };
        kin.pitch = Signal {
            mean: 0.02,
            cos: [-0.02, 0.004],
            sin: [0.01, 0.0],
        };
        kin.heave_rate = Signal::first(0.0, 0.01, -0.03);
        for c in [
            Corrections::ALL,
            Corrections {
                finite_amplitude: false,
                ..Corrections::ALL
            },
        ] {
            let s = Setup::new(&wing, kin.omega, c);
            let w = s.weight(&kin.flap_angle);
            let l = s.lift_cubic(&kin, &w);
            if c.finite_amplitude {
                assert!(l[3].abs() > 1e-3 && l[2].abs() > 1e-4, "not a cubic: {l:?}");
            }
            for x in [-0.4, -0.1, 0.2, 0.6] {
                let shifted = Kinematics {
                    root_twist: kin.root_twist.combine(1.0, &Signal::constant(1.0), x),
                    ..kin
                };
                let lift = s.analyse(&wing, &shifted).mean.lift;
                let cubic = l[0] + x * (l[1] + x * (l[2] + x * l[3]));
                assert!(
                    close(cubic, lift, 1e-12),
                    "{c:?} x = {x}: {cubic} vs {lift}"
                );
            }
        }
    }
}
