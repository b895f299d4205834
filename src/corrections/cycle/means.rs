//! The corrected means of one cycle from the signals: the modes' drives,
//! their (lagged) Fourier coefficients and the lift, power change and
//! drag they give (notation and equations in the parent module, `cycle`).

use std::f64::consts::PI;

use super::super::finite_amplitude::{self, Weight, WeightForm};
use super::super::oscillating_wake;
use super::super::pitch_rate;
use super::super::shed_wake::{self, LAGGED_MODES};
use super::super::{Complex, Corrections};
use crate::lifting_line::{var, Wing};
use crate::series;
use crate::wingbeat::{Kinematics, Signal, HARMONICS};

/// The wing's constants and the lag at one frequency: what the corrected
/// means need besides the signals.
#[derive(Debug, Clone)]
pub(in crate::corrections) struct Core {
    half_a: f64,
    ae: f64,
    /// The lag matrices K of harmonics 1 and 2 (`shed_wake::lag_matrix`).
    lag: Option<[[[Complex; LAGGED_MODES]; LAGGED_MODES]; HARMONICS]>,
    /// Induced-drag form entries over (α0, α1) [ρSv²].
    induced: [[f64; 2]; 2],
    /// Per lagged mode: A_n, c_n, I_1n and the shapes of y⁰…y³.
    modes: [(f64, f64, f64, [f64; 4]); LAGGED_MODES],
    /// Per lagged mode: the pitch-rate shapes of sinθ and sinθ·|y|
    /// (`pitch_rate::shape`).
    pitch_shapes: [[f64; 2]; LAGGED_MODES],
    finite_amplitude: bool,
    pitch_rate: bool,
}

/// The drives' terms beyond the paper's α0 + α1·y.
#[derive(Debug, Clone, Copy, Default)]
pub(in crate::corrections) struct Extra {
    /// The third-order angle terms, coefficients of y⁰…y³ [rad]
    /// (`finite_amplitude::exact_angle_terms`).
    pub(in crate::corrections) angle: Option<[Signal; 4]>,
    /// The pitch-rate terms, coefficients of sinθ and sinθ·|y| [rad]
    /// (`pitch_rate::terms`).
    pub(in crate::corrections) pitch: Option<[Signal; 2]>,
}

impl Extra {
    fn is_some(&self) -> bool {
        self.angle.is_some() || self.pitch.is_some()
    }
}

/// The corrected parts of the cycle means.
#[derive(Debug, Clone, Copy)]
pub(in crate::corrections) struct Parts {
    /// Mean lift [ρSv²].
    pub(in crate::corrections) lift: f64,
    /// Change of the mean power from the quasi-steady linear value [ρSv³].
    pub(in crate::corrections) power_change: f64,
    /// Mean drag D = P − T, the induced drag with the shed wake's energy [ρSv²].
    pub(in crate::corrections) drag: f64,
}

impl Core {
    /// For the wing `wing` at frequency ω [-] with corrections `c`.
    pub(in crate::corrections) fn new(wing: &Wing, omega: f64, c: Corrections) -> Core {
        use var::*;
        let ae = wing.series_aspect();
        let k0 = shed_wake::root_reduced_frequency(omega, wing.aspect_ratio());
        let lag = c.shed_wake.then(|| {
            let finite_wing = c.finite_wing_lag.then(|| wing.aspect_ratio());
            let trailing = c
                .oscillating_wake
                .then(|| oscillating_wake::harmonic_operators(omega, c.streamwise_wake));
            shed_wake::lag_matrices(
                ae,
                [1.0, 2.0].map(|j| j * k0),
                finite_wing,
                trailing.as_ref(),
            )
        });
        let d = &wing.forms().induced_drag.0;
        let mut modes = [(0.0, 0.0, 0.0, [0.0; 4]); LAGGED_MODES];
        for (m, mode) in modes.iter_mut().enumerate() {
            let n = 2 * m as u32 + 1;
            *mode = (
                series::a_n(ae, n),
                series::c_n(n),
                series::i_1n(n),
                [0, 1, 2, 3].map(|k| finite_amplitude::shape(k, n)),
            );
        }
        Core {
            half_a: 0.5 * wing.aspect_ratio(),
            ae,
            lag,
            induced: [
                [d[ALPHA0][ALPHA0], d[ALPHA0][ALPHA1]],
                [d[ALPHA1][ALPHA0], d[ALPHA1][ALPHA1]],
            ],
            modes,
            pitch_shapes: std::array::from_fn(|m| {
                let n = 2 * m as u32 + 1;
                [pitch_rate::shape(0, n), pitch_rate::shape(1, n)]
            }),
            finite_amplitude: c.finite_amplitude,
            pitch_rate: c.pitch_rate,
        }
    }

    /// The drives of the modes: δ_n1·α0 + c_n·α1 (linear) and with the
    /// third-order terms of the exact normal wash (`extra.angle`, the
    /// coefficients of y⁰…y³) and the pitch rate (`extra.pitch`).
    fn drives(
        &self,
        u: &[Signal; var::LEN],
        extra: &Extra,
    ) -> ([Signal; LAGGED_MODES], [Signal; LAGGED_MODES]) {
        let linear: [Signal; LAGGED_MODES] = std::array::from_fn(|m| {
            let delta_n1 = if m == 0 { 1.0 } else { 0.0 };
            u[var::ALPHA0].combine(delta_n1, &u[var::ALPHA1], self.modes[m].1)
        });
        let drive = std::array::from_fn(|m| {
            let mut d = linear[m];
            if let Some(e) = &extra.angle {
                for (k, term) in e.iter().enumerate() {
                    d = d.combine(1.0, term, self.modes[m].3[k]);
                }
            }
            if let Some(p) = &extra.pitch {
                for (k, term) in p.iter().enumerate() {
                    d = d.combine(1.0, term, self.pitch_shapes[m][k]);
                }
            }
            d
        });
        (linear, drive)
    }

    /// The Fourier coefficients a_n of the drives: A_n·d_n for the mean (and
    /// for the harmonics without the shed wake), K·d for each harmonic with
    /// it (x(t) = Re[(c − i s)e^{ijωt}] for harmonic j).
    fn response(&self, drive: &[Signal; LAGGED_MODES]) -> [Signal; LAGGED_MODES] {
        let mut a: [Signal; LAGGED_MODES] =
            std::array::from_fn(|m| drive[m].combine(self.modes[m].0, &drive[m], 0.0));
        if let Some(k) = &self.lag {
            for (j, kj) in k.iter().enumerate() {
                for (m, am) in a.iter_mut().enumerate() {
                    let mut z = Complex::default();
                    for (n, d) in drive.iter().enumerate() {
                        z = z + kj[m][n] * Complex::new(d.cos[j], -d.sin[j]);
                    }
                    am.cos[j] = z.re;
                    am.sin[j] = -z.im;
                }
            }
        }
        a
    }

    /// The mean lift [ρSv²] of the mode drives `drive`: (A/2)·π·⟨a_1·w⟩
    /// (linear in the drives).
    pub(in crate::corrections) fn lift_of_drives(
        &self,
        drive: &[Signal; LAGGED_MODES],
        w: &WeightForm,
    ) -> f64 {
        self.half_a * PI * w.mean(&self.response_first(drive))
    }

    /// The first mode's a_1 of [`Core::response`] alone (the same numbers).
    fn response_first(&self, drive: &[Signal; LAGGED_MODES]) -> Signal {
        let mut a = drive[0].combine(self.modes[0].0, &drive[0], 0.0);
        if let Some(k) = &self.lag {
            for (j, kj) in k.iter().enumerate() {
                let mut z = Complex::default();
                for (n, d) in drive.iter().enumerate() {
                    z = z + kj[0][n] * Complex::new(d.cos[j], -d.sin[j]);
                }
                a.cos[j] = z.re;
                a.sin[j] = -z.im;
            }
        }
        a
    }

    /// c_n and the shapes of y⁰…y³ of mode m.
    pub(in crate::corrections) fn mode_shapes(&self, m: usize) -> (f64, [f64; 4]) {
        (self.modes[m].1, self.modes[m].3)
    }

    /// The pitch-rate shapes of sinθ and sinθ·|y| of mode m.
    pub(in crate::corrections) fn pitch_shapes(&self, m: usize) -> [f64; 2] {
        self.pitch_shapes[m]
    }

    /// The mean lift alone [ρSv²] (mode 1): (A/2)·π·⟨a_1·w⟩.
    pub(in crate::corrections) fn lift(
        &self,
        u: &[Signal; var::LEN],
        w: &WeightForm,
        extra: &Extra,
    ) -> f64 {
        let (_, drive) = self.drives(u, extra);
        self.lift_of_drives(&drive, w)
    }

    /// Lift, power change and drag for the load signals `u`, the weight
    /// cos ϕ (`w`, or 1) and the third-order angle terms (`extra`).
    pub(in crate::corrections) fn parts(
        &self,
        u: &[Signal; var::LEN],
        w: &WeightForm,
        extra: &Extra,
    ) -> Parts {
        use var::*;
        let (i0, i1) = (ALPHA0, ALPHA1);
        let mut drag = 0.0;
        for (r, i) in [i0, i1].into_iter().enumerate() {
            for (c, j) in [i0, i1].into_iter().enumerate() {
                drag += self.induced[r][c] * w.mean_product(&u[i], &u[j]);
            }
        }
        let changed = self.lag.is_some() || extra.is_some();
        let (mut lift, mut power_change) = (0.0, 0.0);
        let (linears, drives) = self.drives(u, extra);
        let response = self.response(&drives);
        for m in 0..LAGGED_MODES {
            let n = 2 * m + 1;
            let (an, _, i1n, _) = self.modes[m];
            let (linear, drive, a) = (linears[m], drives[m], response[m]);
            if m == 0 {
                lift = self.half_a * PI * w.mean(&a);
            }
            if changed {
                let qs_linear = linear.combine(an, &linear, 0.0);
                let change = a.combine(1.0, &qs_linear, -1.0);
                let delta_n1 = if m == 0 { 1.0 } else { 0.0 };
                power_change += self.half_a
                    * (-4.0 * i1n * u[FLAP_RATE].mean_product(&change)
                        - delta_n1 * PI * u[HEAVE_RATE].mean_product(&change));
                let wa = w.apply(&a);
                let (ad, aa) = (
                    WeightForm::mean_with(&drive, &wa),
                    WeightForm::mean_with(&a, &wa),
                );
                drag += self.half_a
                    * PI
                    * (ad - 0.5 * self.ae * aa - n as f64 * w.mean_product(&qs_linear, &qs_linear));
            }
        }
        if let Some(p) = &extra.pitch {
            // Theodorsen's non-circulatory power of the twisting sections
            // (the circulatory part is in the drives).
            power_change += pitch_rate::noncirculatory_power(p, &u[FLAP_RATE], &u[HEAVE_RATE]);
        }
        Parts {
            lift,
            power_change,
            drag,
        }
    }

    /// The triple means of the weight cos ϕ(t) of the flap signal, or of
    /// 1 without the finite-amplitude correction.
    pub(in crate::corrections) fn weight(&self, flap: &Signal) -> WeightForm {
        WeightForm::of(&if self.finite_amplitude {
            Weight::cos_of(flap)
        } else {
            Weight::ONE
        })
    }

    /// The third-order angle terms of `kin` (None without the finite-
    /// amplitude correction) and its pitch-rate terms (None without the
    /// pitch-rate correction).
    pub(in crate::corrections) fn extra(&self, kin: &Kinematics) -> Extra {
        Extra {
            angle: self
                .finite_amplitude
                .then(|| finite_amplitude::exact_angle_terms(kin)),
            pitch: self.pitch_terms(kin),
        }
    }

    /// The pitch-rate terms of `kin`, or None without the pitch-rate
    /// correction.
    pub(in crate::corrections) fn pitch_terms(&self, kin: &Kinematics) -> Option<[Signal; 2]> {
        self.pitch_rate
            .then(|| pitch_rate::terms(kin, 2.0 * self.half_a))
    }
}
