//! The lifting line of seed §4 on the elliptic wing, and the loads on the
//! right wing (MODEL.md, "Loads on the right wing").
//!
//! Units (seed §3): lengths in s, speeds in v, forces in ρSv², moments in
//! ρSv²s, power in ρSv³, with S the area of ONE wing. All loads are for the
//! right wing.
//!
//! Every load is a quadratic form in the load vector
//! u = [1, α0, α1, ϕ', h', ϕ, λ] whose coefficients depend on A alone
//! ([`Wing::new`] computes them once), so each evaluation costs O(1).

use std::f64::consts::PI;

use crate::error::{check, Error};
use crate::kinematics::WingState;
use crate::series::{self, Sums};
use crate::validity::{Warning, Warnings, SECTION_LIFT_WARN};

/// Smallest aspect ratio accepted [-]. The model itself wants A ≳ 4 and
/// warns below that; smaller values are still computed.
pub const ASPECT_RATIO_MIN: f64 = 0.5;
/// Largest aspect ratio accepted [-].
pub const ASPECT_RATIO_MAX: f64 = 100.0;
/// Largest accepted magnitude of an angle input [rad].
pub const ANGLE_MAX: f64 = PI / 2.0;
/// Largest accepted magnitude of a rate input (ϕ', h') [-].
pub const RATE_MAX: f64 = 10.0;

/// Eq. 4.9: the a_1 coefficient per unit α1, (4/π)·|I_11| = 4/(3π) [-].
const K1: f64 = 4.0 / (3.0 * PI);

/// Indices into the load vector u = [1, α0, α1, ϕ', h', ϕ, λ].
pub mod var {
    /// The constant 1 (carries the linear terms).
    pub const ONE: usize = 0;
    /// Eq. 4.4: α0 [rad].
    pub const ALPHA0: usize = 1;
    /// Eq. 4.5: α1 [rad].
    pub const ALPHA1: usize = 2;
    /// Flap rate ϕ' [-].
    pub const FLAP_RATE: usize = 3;
    /// Heave rate h' [-].
    pub const HEAVE_RATE: usize = 4;
    /// Flap angle ϕ [rad].
    pub const FLAP: usize = 5;
    /// Sweep λ [rad].
    pub const SWEEP: usize = 6;
    /// Length of the load vector.
    pub const LEN: usize = 7;
}

/// A load vector u = [1, α0, α1, ϕ', h', ϕ, λ] (see [`var`]).
pub type LoadVector = [f64; var::LEN];

/// The load vector of an instantaneous wing state.
pub fn load_vector(state: &WingState) -> LoadVector {
    [
        1.0,
        state.alpha0(),
        state.alpha1(),
        state.flap_rate,
        state.heave_rate,
        state.flap_angle,
        state.sweep,
    ]
}

/// A symmetric quadratic form uᵀ·M·u over load vectors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuadForm(pub [[f64; var::LEN]; var::LEN]);

impl QuadForm {
    /// The zero form.
    pub const ZERO: QuadForm = QuadForm([[0.0; var::LEN]; var::LEN]);

    /// Add the term coef·u_i·u_j, keeping the matrix symmetric.
    fn add(&mut self, i: usize, j: usize, coef: f64) -> &mut Self {
        if i == j {
            self.0[i][i] += coef;
        } else {
            self.0[i][j] += 0.5 * coef;
            self.0[j][i] += 0.5 * coef;
        }
        self
    }

    /// uᵀ·M·w.
    pub fn bilinear(&self, u: &LoadVector, w: &LoadVector) -> f64 {
        let mut s = 0.0;
        for (row, ui) in self.0.iter().zip(u) {
            if *ui != 0.0 {
                s += ui * row.iter().zip(w).map(|(m, wj)| m * wj).sum::<f64>();
            }
        }
        s
    }

    /// uᵀ·M·u.
    pub fn eval(&self, u: &LoadVector) -> f64 {
        self.bilinear(u, u)
    }

    /// This form minus another.
    fn minus(&self, other: &QuadForm) -> QuadForm {
        let mut m = *self;
        for (r, o) in m.0.iter_mut().zip(other.0.iter()) {
            for (x, y) in r.iter_mut().zip(o) {
                *x -= y;
            }
        }
        m
    }
}

/// The eight loads on the right wing, in the paper's units.
///
/// The type parameter lets the same record hold values (`f64`), quadratic
/// forms, or time histories.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Loads<T = f64> {
    /// Lift, along +z of C [ρSv²].
    pub lift: T,
    /// Thrust, along −x of C (forward) [ρSv²].
    pub thrust: T,
    /// Side force, along +y of C (to the right) [ρSv²].
    pub side_force: T,
    /// Power spent by the wing on the air [ρSv³].
    pub power: T,
    /// Induced drag D_i = P − T, never negative for steady states [ρSv²].
    pub induced_drag: T,
    /// Rolling moment about the x axis through the root, positive right
    /// wing up [ρSv²s].
    pub roll_moment: T,
    /// Pitching moment about the y axis through the root, positive nose up
    /// [ρSv²s].
    pub pitch_moment: T,
    /// Yawing moment about the z axis through the root, positive nose left
    /// (right wing pulled forward) [ρSv²s].
    pub yaw_moment: T,
}

impl<T> Loads<T> {
    /// Apply `f` to every load.
    pub fn map<U>(&self, mut f: impl FnMut(&T) -> U) -> Loads<U> {
        Loads {
            lift: f(&self.lift),
            thrust: f(&self.thrust),
            side_force: f(&self.side_force),
            power: f(&self.power),
            induced_drag: f(&self.induced_drag),
            roll_moment: f(&self.roll_moment),
            pitch_moment: f(&self.pitch_moment),
            yaw_moment: f(&self.yaw_moment),
        }
    }
}

/// One span station of the lifting-line solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpanStation {
    /// Span station y, 0 at the root, 1 at the tip [s].
    pub y: f64,
    /// Eq. 4.8: circulation Γ [vs].
    pub circulation: f64,
    /// Eq. 4.12: induced angle α_i [rad].
    pub induced_angle: f64,
    /// Section lift coefficient c_l = 2Γ/c [-].
    pub section_lift: f64,
}

/// The elliptic wing of aspect ratio A with every A-dependent coefficient of
/// the model evaluated once.
#[derive(Debug, Clone, PartialEq)]
pub struct Wing {
    aspect_ratio: f64,
    /// The aspect ratio the spanwise series see, A·E: A for the paper's
    /// lifting line (E = 1); see [`Wing::with_edge_factor`].
    series_aspect: f64,
    sums: Sums,
    forms: Loads<QuadForm>,
}

/// Terms of the spanwise series evaluated at interior stations.
const SPAN_TERMS: u32 = 2048;

/// The aspect ratio if within [ASPECT_RATIO_MIN, ASPECT_RATIO_MAX].
fn check_aspect_ratio(aspect_ratio: f64) -> Result<f64, Error> {
    check(
        "aspectRatio",
        aspect_ratio,
        ASPECT_RATIO_MIN,
        ASPECT_RATIO_MAX,
    )
}

impl Wing {
    /// Build the wing of aspect ratio `aspect_ratio` = 2s²/S of the pair [-].
    pub fn new(aspect_ratio: f64) -> Result<Wing, Error> {
        let a = check_aspect_ratio(aspect_ratio)?;
        let sums = Sums::new(a);
        let forms = build_forms(a, a, &sums);
        Ok(Wing {
            aspect_ratio: a,
            series_aspect: a,
            sums,
            forms,
        })
    }

    /// The wing of aspect ratio A whose sections have the lift slope
    /// a = 2π/E instead of 2π (E ≥ 1, Jones' edge-velocity factor; see
    /// `corrections::finite_chord`). With c0 = 8/(πA), seed eq. 4.11 becomes
    /// A_n = a/(πA + n·a) = 2/(A·E + 2n): every spanwise series is that of
    /// the paper at aspect ratio A·E, while the units (the A/2 in front of
    /// every load) keep A. E = 1 is [`Wing::new`], bit for bit.
    pub fn with_edge_factor(aspect_ratio: f64, edge_factor: f64) -> Result<Wing, Error> {
        let a = check_aspect_ratio(aspect_ratio)?;
        if edge_factor == 1.0 {
            return Wing::new(a);
        }
        let e = check("edgeFactor", edge_factor, 1.0, 10.0)?;
        let series_aspect = a * e;
        let sums = Sums::new(series_aspect);
        let forms = build_forms(a, series_aspect, &sums);
        Ok(Wing {
            aspect_ratio: a,
            series_aspect,
            sums,
            forms,
        })
    }

    /// The aspect ratio of the spanwise series, A·E [-] (A for the paper).
    pub fn series_aspect(&self) -> f64 {
        self.series_aspect
    }

    /// The aspect ratio A [-].
    pub fn aspect_ratio(&self) -> f64 {
        self.aspect_ratio
    }

    /// The A-dependent sums.
    pub fn sums(&self) -> &Sums {
        &self.sums
    }

    /// The loads as quadratic forms in the load vector.
    pub fn forms(&self) -> &Loads<QuadForm> {
        &self.forms
    }

    /// Eq. 4.11: A_1 = 2/(A + 2) [-] (A·E in place of A with an edge factor).
    pub fn a1_factor(&self) -> f64 {
        series::a_n(self.series_aspect, 1)
    }

    /// Eq. 4.10: Fourier coefficient a_n for odd n ≥ 1 [-] (zero for even n).
    pub fn fourier_coefficient(&self, n: u32, alpha0: f64, alpha1: f64) -> f64 {
        if n % 2 == 0 {
            return 0.0;
        }
        let delta = if n == 1 { alpha0 } else { 0.0 };
        series::a_n(self.series_aspect, n) * (delta + series::c_n(n) * alpha1)
    }

    /// The loads on the right wing in state `state`.
    pub fn loads(&self, state: &WingState) -> Loads {
        let u = load_vector(state);
        self.forms.map(|q| q.eval(&u))
    }

    /// Section lift coefficient per unit α0, C0 = 2πA/(A + 2), the same at
    /// every station [-].
    pub fn section_lift_per_alpha0(&self) -> f64 {
        PI * self.aspect_ratio * self.a1_factor()
    }

    /// Section lift coefficient per unit α1 at the root, C1(0) [-].
    pub fn section_lift_per_alpha1_root(&self) -> f64 {
        PI * self.aspect_ratio * self.sums.sum_b_root
    }

    /// Section lift coefficient per unit α1 at the tip, C1(1) [-]:
    /// πA·Σ n b_n = πA·(Σ c_n − (A/2)·Σ b_n), with Σ c_n = 2/π (A·E in
    /// place of the A inside the bracket with an edge factor).
    pub fn section_lift_per_alpha1_tip(&self) -> f64 {
        let a = self.aspect_ratio;
        PI * a * (2.0 / PI - 0.5 * self.series_aspect * self.sums.sum_b)
    }

    /// Σ b_n·U_{n−1}(x) = Σ b_n sin nθ / sinθ at x = cosθ = −y, which is the
    /// section lift coefficient per unit α1 divided by πA [-].
    fn alpha1_series(&self, y: f64) -> f64 {
        let a = self.series_aspect;
        let y = y.abs();
        if y >= 1.0 {
            return self.section_lift_per_alpha1_tip() / (PI * a);
        }
        if y == 0.0 {
            return self.sums.sum_b_root;
        }
        // sin((2j+1)θ)/sinθ obeys U_{j+1} = 2cos2θ·U_j − U_{j−1}, U_0 = 1.
        let z = 2.0 * (2.0 * y * y - 1.0);
        let (mut prev, mut cur) = (-1.0, 1.0);
        let mut s = 0.0;
        for j in 0..SPAN_TERMS {
            s += series::b_n(a, 2 * j + 1) * cur;
            let next = z * cur - prev;
            prev = cur;
            cur = next;
        }
        s
    }

    /// Circulation, induced angle and section lift at span station `y`
    /// (−1 ≤ y ≤ 1; the solution is mirror symmetric) for the given α0 and
    /// α1 [rad]. At interior stations the series is summed to n = 4095; the
    /// truncation error is below 1e-7 of the tip value except within about
    /// 1e-3 of the tip.
    pub fn station(&self, y: f64, alpha0: f64, alpha1: f64) -> SpanStation {
        let a = self.aspect_ratio;
        let ratio = self.a1_factor() * alpha0 + self.alpha1_series(y) * alpha1;
        let sin_theta = (1.0 - y * y).max(0.0).sqrt();
        // c_l = πA·Σ a_n U_{n−1}; Γ = c·c_l/2 with c = (8/πA)·sinθ;
        // α_i = α − c_l/a (seed eq. 4.2; a = 2π/E, so a = 2π for the paper).
        let section_lift = PI * a * ratio;
        let slope = 2.0 * PI * a / self.series_aspect;
        SpanStation {
            y,
            circulation: 4.0 * sin_theta * ratio,
            induced_angle: alpha0 + alpha1 * y.abs() - section_lift / slope,
            section_lift,
        }
    }

    /// The largest |c_l| over the span for given α0, α1 [-]. C1 is positive
    /// and increases from root to tip (tested), so the extreme is at one end.
    pub fn max_section_lift(&self, alpha0: f64, alpha1: f64) -> f64 {
        self.section_lift().largest(alpha0, alpha1, 0.0)
    }

    /// The section lift coefficients per unit α0 and α1 at the root and the
    /// tip, where the largest |c_l| of the span lies.
    pub fn section_lift(&self) -> SectionLift {
        SectionLift {
            per_alpha0: self.section_lift_per_alpha0(),
            per_alpha1_root: self.section_lift_per_alpha1_root(),
            per_alpha1_tip: self.section_lift_per_alpha1_tip(),
        }
    }
}

/// c_l = C0·α0 + C1(y)·α1, with C1 positive and increasing from the root to
/// the tip, so the largest |c_l| over the span is at the root or the tip.
/// The one place its largest value (and slope) over a stroke is formed: the
/// wing, the wingbeat and both trims use it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionLift {
    /// C0, the same at every station [-].
    pub per_alpha0: f64,
    /// C1 at the root [-].
    pub per_alpha1_root: f64,
    /// C1 at the tip [-].
    pub per_alpha1_tip: f64,
}

impl SectionLift {
    /// The largest |c_l| over the span while α0 is constant and α1 swings by
    /// ±`alpha1_swing` about `alpha1` [-]: |C0α0 + C1ᾱ1| + C1·swing at the
    /// root or the tip.
    pub fn largest(&self, alpha0: f64, alpha1: f64, alpha1_swing: f64) -> f64 {
        let at = |c1: f64| self.at(c1, alpha0, alpha1, alpha1_swing);
        at(self.per_alpha1_root).max(at(self.per_alpha1_tip))
    }

    /// The largest |c_l| at the station whose C1 is `c1` [-].
    pub fn at(&self, c1: f64, alpha0: f64, alpha1: f64, alpha1_swing: f64) -> f64 {
        (self.per_alpha0 * alpha0 + c1 * alpha1).abs() + c1.abs() * alpha1_swing.abs()
    }

    /// [`SectionLift::at`] and its derivative, given the derivatives of α0
    /// and of the swing with respect to the same variable.
    pub fn at_with_slope(
        &self,
        c1: f64,
        (alpha0, d_alpha0): (f64, f64),
        alpha1: f64,
        (swing, d_swing): (f64, f64),
    ) -> (f64, f64) {
        let mean = self.per_alpha0 * alpha0 + c1 * alpha1;
        (
            mean.abs() + c1.abs() * swing,
            mean.signum() * self.per_alpha0 * d_alpha0 + c1.abs() * d_swing,
        )
    }
}

/// The loads of MODEL.md as quadratic forms (right wing, y from 0 to 1).
///
/// With a_1 = A_1(α0 + k α1), k = 4/(3π), and b_n = A_n c_n:
/// - ∫Γ dy = π a_1
/// - ∫Γ y dy = (4/3)A_1 α0 + (16/π) S2 α1
/// - ∫Γ y² dy = (π/4)(a_1 + a_3)
/// - ∫Γ α_i dy = π[A_1² α0² + 2A_1² k α0 α1 + (16/π²) S3 α1²]
/// - ∫Γ α_i y dy = (4/3)A_1² α0² + (16/π)A_1(T1 + S2) α0 α1
///   + [(π/4)(b_1 + b_3) + 2A·B] α1²,
///
/// where T1 = Σ n A_n I_1n² = π²/64 − (A/2) S2 (Parseval) and
/// B = Σ Σ b_n b_m I_nm.
///
/// `a` is the aspect ratio of the units (the A/2 in front of every load),
/// `ae` that of the series (A·E with an edge factor E, else A): every A
/// inside the integrals above is `ae`.
fn build_forms(a: f64, ae: f64, s: &Sums) -> Loads<QuadForm> {
    use var::*;
    let half_a = 0.5 * a;
    let a1 = series::a_n(ae, 1);
    let b1 = a1 * K1;
    let b3 = series::b_n(ae, 3);
    // ∫Γ y dy = g10·α0 + g11·α1.
    let (g10, g11) = (4.0 / 3.0 * a1, 16.0 / PI * s.s2);
    let t1 = PI * PI / 64.0 - 0.5 * ae * s.s2;

    let mut lift = QuadForm::ZERO;
    lift.add(ONE, ALPHA0, half_a * PI * a1)
        .add(ONE, ALPHA1, half_a * PI * b1);

    let mut side_force = QuadForm::ZERO;
    side_force
        .add(FLAP, ALPHA0, half_a * PI * a1)
        .add(FLAP, ALPHA1, half_a * PI * b1);

    let mut roll_moment = QuadForm::ZERO;
    roll_moment
        .add(ONE, ALPHA0, half_a * g10)
        .add(ONE, ALPHA1, half_a * g11);

    let mut pitch_moment = QuadForm::ZERO;
    pitch_moment
        .add(SWEEP, ALPHA0, -half_a * g10)
        .add(SWEEP, ALPHA1, -half_a * g11);

    // P = (A/2)[ϕ'·∫Γy dy − h'·∫Γ dy].
    let mut power = QuadForm::ZERO;
    power
        .add(FLAP_RATE, ALPHA0, half_a * g10)
        .add(FLAP_RATE, ALPHA1, half_a * g11)
        .add(HEAVE_RATE, ALPHA0, -half_a * PI * a1)
        .add(HEAVE_RATE, ALPHA1, -half_a * PI * b1);

    let mut induced_drag = QuadForm::ZERO;
    induced_drag
        .add(ALPHA0, ALPHA0, half_a * PI * a1 * a1)
        .add(ALPHA0, ALPHA1, half_a * PI * 2.0 * a1 * a1 * K1)
        .add(ALPHA1, ALPHA1, half_a * 16.0 / PI * s.s3);

    // Energy identity: T = P − D_i exactly.
    let thrust = power.minus(&induced_drag);

    // M_z = (A/2)[ϕ'·∫Γy² dy − h'·∫Γy dy − ∫Γα_i y dy].
    let mut yaw_moment = QuadForm::ZERO;
    yaw_moment
        .add(FLAP_RATE, ALPHA0, half_a * PI / 4.0 * a1)
        .add(FLAP_RATE, ALPHA1, half_a * PI / 4.0 * (b1 + b3))
        .add(HEAVE_RATE, ALPHA0, -half_a * g10)
        .add(HEAVE_RATE, ALPHA1, -half_a * g11)
        .add(ALPHA0, ALPHA0, -half_a * 4.0 / 3.0 * a1 * a1)
        .add(ALPHA0, ALPHA1, -half_a * 16.0 / PI * a1 * (t1 + s.s2))
        .add(
            ALPHA1,
            ALPHA1,
            -half_a * (PI / 4.0 * (b1 + b3) + 2.0 * ae * s.b_yaw),
        );

    Loads {
        lift,
        thrust,
        side_force,
        power,
        induced_drag,
        roll_moment,
        pitch_moment,
        yaw_moment,
    }
}

/// Check an instantaneous wing state against the accepted input ranges.
pub fn check_state(state: &WingState) -> Result<(), Error> {
    let angles = [
        ("rootTwist", state.root_twist),
        ("twistGradient", state.twist_gradient),
        ("pitch", state.pitch),
        ("flapAngle", state.flap_angle),
        ("sweep", state.sweep),
    ];
    for (field, v) in angles {
        check(field, v, -ANGLE_MAX, ANGLE_MAX)?;
    }
    check("flapRate", state.flap_rate, -RATE_MAX, RATE_MAX)?;
    check("heaveRate", state.heave_rate, -RATE_MAX, RATE_MAX)?;
    Ok(())
}

/// Warnings for an instantaneous state that leaves the model's validity
/// region (MODEL.md, "Validity"). Each names the assumption and the value.
pub fn validity_warnings(wing: &Wing, state: &WingState) -> Warnings {
    let cl = wing.max_section_lift(state.alpha0(), state.alpha1());
    let mut w = Warnings::default();
    w.aspect_ratio(wing.aspect_ratio())
        .small_angles(&[
            ("root twist α_g0 (rootTwist)", state.root_twist),
            ("twist gradient α_g1 (twistGradient)", state.twist_gradient),
            ("pitch τ", state.pitch),
            ("flap angle ϕ (flapAngle)", state.flap_angle),
            ("flap rate ϕ' (flapRate)", state.flap_rate),
            ("heave rate h' (heaveRate)", state.heave_rate),
            ("sweep λ", state.sweep),
            ("angle of attack α0", state.alpha0()),
            (
                "tip angle of attack α0 + α1",
                state.alpha0() + state.alpha1(),
            ),
        ])
        .when(cl > SECTION_LIFT_WARN, Warning::AttachedFlow(cl));
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn section_lift_per_alpha1_is_positive_and_increasing() {
        // The max-|c_l| shortcut relies on this; check it on a fine grid.
        for a in [0.5, 2.0, 4.0, 8.0, 16.0, 40.0, 100.0] {
            let w = Wing::new(a).unwrap();
            let mut prev = w.alpha1_series(0.0);
            assert!(prev > 0.0);
            for k in 1..=400 {
                let y = k as f64 / 400.0;
                let v = w.alpha1_series(y);
                assert!(v >= prev - 1e-9, "A={a} y={y}: {v} < {prev}");
                prev = v;
            }
        }
    }

    #[test]
    fn root_and_tip_values_agree_with_the_series() {
        // Interior series near the ends against the exact end values: the
        // series is smooth in y there, so 1e-3 away it differs by O(1e-3).
        let w = Wing::new(8.0).unwrap();
        let root = w.alpha1_series(1e-6);
        assert!((root - w.sums().sum_b_root).abs() < 1e-6);
        let tip = w.alpha1_series(1.0 - 1e-4);
        let exact = w.section_lift_per_alpha1_tip() / (PI * 8.0);
        assert!((tip - exact).abs() / exact < 1e-3, "{tip} vs {exact}");
    }

    #[test]
    fn forms_are_symmetric() {
        let w = Wing::new(7.0).unwrap();
        let f = w.forms();
        for q in [f.lift, f.thrust, f.power, f.yaw_moment] {
            for i in 0..var::LEN {
                for j in 0..var::LEN {
                    assert_eq!(q.0[i][j], q.0[j][i]);
                }
            }
        }
    }
}
