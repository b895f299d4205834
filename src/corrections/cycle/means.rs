//! The corrected means of one cycle from the signals: the modes' drives,
//! their (lagged) Fourier coefficients and the lift, power change and
//! drag they give (notation and equations in the parent module, `cycle`).

use std::f64::consts::PI;

use super::super::finite_amplitude::{self, coefficient_dot as dot, product, Weight, WeightForm};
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
    /// The quasi-steady power form's coefficients of ⟨r·α⟩ for r over
    /// (ϕ', h') and α over (α0, α1), both halves of the symmetric matrix
    /// [ρSv³] (its only entries: `lifting_line::build_forms`).
    power: [[f64; 2]; 2],
    /// The lagged modes' constants of the wing.
    modes: Modes,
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

/// The parts of the third-order angle terms (`finite_amplitude::
/// exact_angle_terms`) that the root twist g0 does not enter.
#[derive(Debug, Clone, Copy)]
pub(in crate::corrections) struct TwistTerms {
    /// −½g1² − g1·ϕ', the y² term per unit g0 [rad].
    pub(in crate::corrections) y2: Signal,
    /// −⅙g1³ − ½g1²·ϕ', the y³ term [rad].
    pub(in crate::corrections) y3: Signal,
}

impl TwistTerms {
    /// Of the twist gradient g1 and the flap rate ϕ' of `kin`.
    pub(in crate::corrections) fn of(kin: &Kinematics) -> TwistTerms {
        let (g1, rate) = (kin.twist_gradient, kin.flap_rate);
        let g11 = product(&g1, &g1);
        TwistTerms {
            y2: g11.combine(-0.5, &product(&g1, &rate), -1.0),
            // As in `exact_angle_terms`: −g1²·(g1/6 + ϕ'/2).
            y3: product(&g11, &g1.combine(-1.0 / 6.0, &rate, -0.5)),
        }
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

/// The lagged modes' constants of one wing, which depend on its A·E and
/// the mode alone: built once a wing and shared by the set-ups at every
/// frequency (`corrections::setup`, `tethered::Tethered::new`).
#[derive(Debug, Clone, Copy)]
pub struct Modes {
    /// Per lagged mode: A_n, c_n, I_1n and the shapes of y⁰…y³.
    constants: [(f64, f64, f64, [f64; 4]); LAGGED_MODES],
    /// Per lagged mode: the pitch-rate shapes of sinθ and sinθ·|y|
    /// (`pitch_rate::shape`).
    pitch_shapes: [[f64; 2]; LAGGED_MODES],
}

impl Modes {
    /// The constants of the modes of `wing`.
    pub fn new(wing: &Wing) -> Modes {
        let ae = wing.series_aspect();
        Modes {
            constants: std::array::from_fn(|m| {
                let n = 2 * m as u32 + 1;
                (
                    series::a_n(ae, n),
                    series::c_n(n),
                    series::i_1n(n),
                    [0, 1, 2, 3].map(|k| finite_amplitude::shape(k, n)),
                )
            }),
            pitch_shapes: std::array::from_fn(|m| {
                let n = 2 * m as u32 + 1;
                [pitch_rate::shape(0, n), pitch_rate::shape(1, n)]
            }),
        }
    }
}

impl Core {
    /// For the wing `wing` with its modes' constants `modes` (of the same
    /// wing) at frequency ω [-] with corrections `c`.
    pub(in crate::corrections) fn new(
        wing: &Wing,
        modes: &Modes,
        omega: f64,
        c: Corrections,
    ) -> Core {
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
        let p = &wing.forms().power.0;
        let power = [FLAP_RATE, HEAVE_RATE].map(|r| [ALPHA0, ALPHA1].map(|a| p[r][a] + p[a][r]));
        Core {
            half_a: 0.5 * wing.aspect_ratio(),
            ae,
            lag,
            induced: [
                [d[ALPHA0][ALPHA0], d[ALPHA0][ALPHA1]],
                [d[ALPHA1][ALPHA0], d[ALPHA1][ALPHA1]],
            ],
            power,
            modes: *modes,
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
            u[var::ALPHA0].combine(delta_n1, &u[var::ALPHA1], self.modes.constants[m].1)
        });
        let drive = std::array::from_fn(|m| {
            let mut d = linear[m];
            if let Some(e) = &extra.angle {
                for (k, term) in e.iter().enumerate() {
                    d = d.combine(1.0, term, self.modes.constants[m].3[k]);
                }
            }
            if let Some(p) = &extra.pitch {
                for (k, term) in p.iter().enumerate() {
                    d = d.combine(1.0, term, self.modes.pitch_shapes[m][k]);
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
            std::array::from_fn(|m| drive[m].combine(self.modes.constants[m].0, &drive[m], 0.0));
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

    /// The paper's quasi-steady mean power [ρSv³] of the load signals `u`
    /// (`lifting_line::build_forms`' power form, by its four products).
    pub(in crate::corrections) fn quasi_steady_power(&self, u: &[Signal; var::LEN]) -> f64 {
        use var::*;
        let mut p = 0.0;
        for (r, row) in [FLAP_RATE, HEAVE_RATE].into_iter().zip(&self.power) {
            for (a, c) in [ALPHA0, ALPHA1].into_iter().zip(row) {
                p += c * u[r].mean_product(&u[a]);
            }
        }
        p
    }

    /// The mean lift [ρSv²] of the mode drives `drive`: (A/2)·π·⟨a_1·w⟩
    /// (linear in the drives), by [`Core::lift_covector`].
    pub(in crate::corrections) fn lift_of_drives(
        &self,
        drive: &[Signal; LAGGED_MODES],
        w: &WeightForm,
    ) -> f64 {
        lift_by_covector(&self.lift_covector(w), drive)
    }

    /// The mean lift (A/2)·π·⟨a_1·w⟩ as a linear form over the drives'
    /// coefficients, L_m per mode m: lift = Σ_m Σ_p L_m,p·d_m,p (p over
    /// the mean and the cosine and sine of each harmonic). a_1 is A_1·d_1
    /// in the mean (and in the harmonics without the shed wake); with it,
    /// harmonic j of a_1 is Σ_n K_j,1n·(c_n − i·s_n) as cos − i·sin, so
    /// with K = κ_r + i·κ_i and ⟨·w⟩'s weights W_c, W_s of that harmonic,
    /// W_c·a_c + W_s·a_s = Σ_n c_n·(W_c·κ_r − W_s·κ_i) + s_n·(W_c·κ_i +
    /// W_s·κ_r). One form serves every set of drives at one weight (the
    /// lift's cubic needs four).
    fn lift_covector(&self, w: &WeightForm) -> [Signal; LAGGED_MODES] {
        let h = self.half_a * PI;
        let weight = w.mean_weights();
        let mut l = [Signal::default(); LAGGED_MODES];
        let a1 = self.modes.constants[0].0;
        l[0] = weight.combine(h * a1, &weight, 0.0);
        if let Some(k) = &self.lag {
            for (n, ln) in l.iter_mut().enumerate() {
                for (j, kj) in k.iter().enumerate() {
                    let (kr, ki) = (kj[0][n].re, kj[0][n].im);
                    let (wc, ws) = (weight.cos[j], weight.sin[j]);
                    ln.cos[j] = h * (wc * kr - ws * ki);
                    ln.sin[j] = h * (wc * ki + ws * kr);
                }
            }
        }
        l
    }

    /// The mean lift [ρSv²] as the cubic ℓ0 + ℓ1·x + ℓ2·x² + ℓ3·x³ in a
    /// shift x [rad] of `kin`'s mean root twist (the kinematics otherwise
    /// unchanged), with `w` as in [`Core::lift`]: exact, since x enters
    /// the linear drive once (α0 + x) and the third-order angle terms of
    /// `finite_amplitude::exact_angle_terms` through g0 = r + x (r the root
    /// twist and the pitch at x = 0; their products are bilinear, so the
    /// expansion in x keeps their order), and not the pitch-rate terms
    /// (derivatives). Per power of x, with s = g1 + ϕ' = α1:
    /// - y⁰: −⅙(rrr + 3x·rr + 3x²·r + x³);
    /// - y¹: −½(rr·s + 2x·r·s + x²·s);
    /// - y²: −½g11·r − (r·g1)·ϕ' + x·(−½g11 − g1·ϕ');
    /// - y³: −⅙g11·g1 − ½g11·ϕ'.
    pub(in crate::corrections) fn lift_cubic(&self, kin: &Kinematics, w: &WeightForm) -> [f64; 4] {
        let twist = self.finite_amplitude.then(|| TwistTerms::of(kin));
        self.lift_cubic_with(kin, w, twist.as_ref(), self.pitch_terms(kin).as_ref())
    }

    /// [`Core::lift_cubic`] with `kin`'s [`TwistTerms`] (None without the
    /// finite-amplitude correction) and pitch-rate terms (None without
    /// the pitch-rate correction). The lift is Σ_m L_m·d_m over the modes'
    /// drives (`lift_covector`), and each term of the drives enters mode
    /// m with its shape s_m,k (`finite_amplitude::shape`: δ_m1 for y⁰,
    /// c_n for y¹ and α1), so each term X counts once, as C_k·X with
    /// C_k = Σ_m s_m,k·L_m (and P_k likewise for the pitch-rate terms).
    pub(in crate::corrections) fn lift_cubic_with(
        &self,
        kin: &Kinematics,
        w: &WeightForm,
        twist: Option<&TwistTerms>,
        pitch: Option<&[Signal; 2]>,
    ) -> [f64; 4] {
        let form = self.lift_covector(w);
        let weighted = |shape: &dyn Fn(usize) -> f64| {
            let mut c = Signal::default();
            for (m, l) in form.iter().enumerate() {
                c = c.combine(1.0, l, shape(m));
            }
            c
        };
        let shapes: [Signal; 4] =
            std::array::from_fn(|k| weighted(&|m| self.modes.constants[m].3[k]));
        let (alpha0, alpha1) = (kin.alpha0(), kin.alpha1());
        let mut lift = [
            dot(&shapes[0], &alpha0) + dot(&shapes[1], &alpha1),
            shapes[0].mean,
            0.0,
            0.0,
        ];
        if let Some(terms) = pitch {
            for (k, term) in terms.iter().enumerate() {
                lift[0] += dot(&weighted(&|m| self.modes.pitch_shapes[m][k]), term);
            }
        }
        let Some(t) = twist else {
            // Without the angle terms the lift is linear in x.
            return lift;
        };
        lift[0] += dot(&shapes[3], &t.y3);
        lift[1] += dot(&shapes[2], &t.y2);
        lift[2] = -0.5 * dot(&shapes[1], &alpha1);
        lift[3] = -shapes[0].mean / 6.0;
        let r = kin.root_twist.combine(1.0, &kin.pitch, 1.0);
        // The products with r (none in the tethered wingbeat, where the
        // root twist is a constant and there is no pitch), in
        // `exact_angle_terms`' order (the truncated products must match).
        if r != Signal::default() {
            let (g1, rate) = (kin.twist_gradient, kin.flap_rate);
            let g11 = product(&g1, &g1);
            let rr = product(&r, &r);
            lift[0] += -dot(&shapes[0], &product(&rr, &r)) / 6.0
                - 0.5 * dot(&shapes[1], &product(&rr, &alpha1))
                + dot(
                    &shapes[2],
                    &product(&g11, &r).combine(-0.5, &product(&product(&r, &g1), &rate), -1.0),
                );
            lift[1] += -0.5 * dot(&shapes[0], &rr) - dot(&shapes[1], &product(&r, &alpha1));
            lift[2] += -0.5 * dot(&shapes[0], &r);
        }
        lift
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
        // The weighted Gram matrix ⟨u_i·u_j·w⟩ of (α0, α1): the glide's
        // induced drag and each mode's quasi-steady ⟨(A_n·d_n)²·w⟩ from it.
        let (w0, w1) = (w.apply(&u[ALPHA0]), w.apply(&u[ALPHA1]));
        let gram = [
            WeightForm::mean_with(&u[ALPHA0], &w0),
            WeightForm::mean_with(&u[ALPHA0], &w1),
            WeightForm::mean_with(&u[ALPHA1], &w1),
        ];
        let mut drag = self.induced[0][0] * gram[0]
            + (self.induced[0][1] + self.induced[1][0]) * gram[1]
            + self.induced[1][1] * gram[2];
        let changed = self.lag.is_some() || extra.is_some();
        let (mut lift, mut power_change) = (0.0, 0.0);
        let (linears, drives) = self.drives(u, extra);
        let response = self.response(&drives);
        for m in 0..LAGGED_MODES {
            let n = 2 * m + 1;
            let (an, _, i1n, _) = self.modes.constants[m];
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
                // ⟨(A_n·(δ_n1·α0 + c_n·α1))²·w⟩.
                let cn = self.modes.constants[m].1;
                let qs_qs = an
                    * an
                    * (delta_n1 * delta_n1 * gram[0]
                        + 2.0 * delta_n1 * cn * gram[1]
                        + cn * cn * gram[2]);
                drag += self.half_a * PI * (ad - 0.5 * self.ae * aa - n as f64 * qs_qs);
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

/// Σ_m Σ_p L_m,p·d_m,p: the lift of [`Core::lift_covector`]'s form `l`
/// for the drives `drive` [ρSv²].
fn lift_by_covector(l: &[Signal; LAGGED_MODES], drive: &[Signal; LAGGED_MODES]) -> f64 {
    l.iter().zip(drive).map(|(l, d)| dot(l, d)).sum()
}
