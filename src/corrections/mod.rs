//! The corrected model: three published corrections of the paper's
//! quasi-steady lifting line (project issue #12), each switchable on its
//! own and each reducing to the paper's model in its limit.
//!
//! - [`finite_chord`]: Jones' (1941) lifting-surface correction of the lift
//!   slope, through the edge-velocity factor E (vanishes as A → ∞).
//! - [`finite_amplitude`]: the tilt of the lift and of the induced drag
//!   with the flap angle, exact in ϕ (vanishes as Φ, ϕ̄ → 0).
//! - [`shed_wake`]: Theodorsen's (1935) lag of the circulation's harmonic
//!   part inside the lifting line (vanishes as ω → 0).
//! - [`pitch_rate`]: Theodorsen's (1935) three-quarter-chord angle of the
//!   twist rate and the non-circulatory power (vanishes as ω → 0).
//! - [`finite_wing_lag`]: R.T. Jones' (1940) weaker lag of a finite wing's
//!   shed wake, in each section's C(k) (vanishes as A → ∞ or ω → 0).
//! - [`oscillating_wake`]: Sclavounos' (1987) oscillating trailing wake in
//!   place of Prandtl's quasi-steady induced angle at each harmonic
//!   (vanishes as ω → 0); [`streamwise_wake`]: its streamwise-vorticity
//!   variant (Bird & Ramesh 2021), with its operator from
//!   [`streamwise_table`].
//!
//! [`Corrections::ALL`] (the JS "corrected") has the finite chord, the
//! finite amplitude, the shed wake with the streamwise oscillating wake,
//! and the pitch rate.
//!
//! Signals are a mean plus harmonics, so each correction keeps every cycle
//! mean in closed form: a complex factor on each harmonic of the Fourier
//! coefficients a_n (shed wake), and exact means of triple products with
//! the weight cos ϕ(t) (finite amplitude). No time stepping.
//!
//! [`Model::Paper`] is the paper's model, bit for bit: [`wing`] is then
//! `Wing::new` and [`analyse`] is `wingbeat::analyse`.

pub mod bessel_j;
mod complex;
mod cycle;
pub mod finite_amplitude;
pub mod finite_chord;
pub mod finite_wing_lag;
mod log_chebyshev;
pub mod oscillating_wake;
pub mod pitch_rate;
pub mod section_table;
pub mod shed_wake;
pub mod streamwise_table;
pub mod streamwise_wake;
pub mod tethered;
mod wake_functions;

pub use complex::Complex;
pub use cycle::{analyse_corrected, CycleMeans, Modes, Setup};

use crate::error::Error;
use crate::lifting_line::Wing;
use crate::wingbeat::{self, Cycle, Kinematics};

/// Which corrections the corrected model applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Corrections {
    /// Jones' finite-chord (lifting-surface) correction of the lift slope.
    pub finite_chord: bool,
    /// The flap angle's tilt of the lift and of the induced drag.
    pub finite_amplitude: bool,
    /// Theodorsen's lag of the circulation (the shed wake).
    pub shed_wake: bool,
    /// The twist rate's angle at the three-quarter chord (Theodorsen 1935).
    pub pitch_rate: bool,
    /// The shed wake's lag weakened for the finite wing (R.T. Jones 1940,
    /// in DeLaurier's 1993 form; [`finite_wing_lag`]). Acts only with
    /// `shed_wake`.
    pub finite_wing_lag: bool,
    /// The oscillating trailing wake of each harmonic (Sclavounos 1987;
    /// [`oscillating_wake`]) in place of Prandtl's quasi-steady one. Acts
    /// only with `shed_wake`.
    pub oscillating_wake: bool,
    /// The oscillating wake's trailing (streamwise) vorticity alone, the
    /// shed wake left to C(k) (Bird & Ramesh 2021; [`streamwise_wake`]).
    /// Acts only with `oscillating_wake`.
    pub streamwise_wake: bool,
}

impl Corrections {
    /// The corrected model's corrections: the finite chord, the finite
    /// amplitude, the shed wake's lag with the streamwise oscillating wake
    /// in place of Prandtl's (Bird & Ramesh 2021) and the pitch rate. 58 of
    /// the 60 goal-region cases meet issue #12's goals with them (50 with
    /// the strip lag alone, [`Corrections::STRIP_LAG`]), and 12 of 12 held
    /// out; a post-hoc choice among the published variants, see
    /// [`oscillating_wake`]. Off: the finite wing's lag
    /// ([`finite_wing_lag`]: 27 of 60) and Sclavounos' whole oscillating
    /// wake (13 of 60).
    pub const ALL: Corrections = Corrections {
        finite_chord: true,
        finite_amplitude: true,
        shed_wake: true,
        pitch_rate: true,
        finite_wing_lag: false,
        oscillating_wake: true,
        streamwise_wake: true,
    };

    /// No correction: the paper's model (through the corrected path, the
    /// same loads to rounding); the base to switch corrections on from.
    pub const NONE: Corrections = Corrections {
        finite_chord: false,
        finite_amplitude: false,
        shed_wake: false,
        pitch_rate: false,
        finite_wing_lag: false,
        oscillating_wake: false,
        streamwise_wake: false,
    };

    /// The corrected model until 2026-12-16 (kept for comparison): the
    /// finite chord, the finite amplitude and the shed wake's strip lag
    /// with Prandtl's quasi-steady trailing wake, no pitch rate.
    pub const STRIP_LAG: Corrections = Corrections {
        pitch_rate: false,
        oscillating_wake: false,
        streamwise_wake: false,
        ..Corrections::ALL
    };
}

impl Default for Corrections {
    fn default() -> Self {
        Corrections::ALL
    }
}

/// The aerodynamic model of a wingbeat analysis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Model {
    /// Iosilevskii's (2014) closed form, exactly as the paper has it.
    #[default]
    Paper,
    /// The paper's closed form with the given corrections.
    Corrected(Corrections),
}

/// The names of [`Model`] in the JS API.
pub const MODEL_NAMES: &[&str] = &["paper", "corrected"];

impl Model {
    /// The model of JS name `name` ("paper", or "corrected" with
    /// [`Corrections::ALL`]), or an error naming `field`.
    pub fn from_name(field: &str, name: &str) -> Result<Model, Error> {
        match name {
            "paper" => Ok(Model::Paper),
            "corrected" => Ok(Model::Corrected(Corrections::ALL)),
            _ => Err(Error::NotAllowed {
                field: field.to_string(),
                value: name.to_string(),
                allowed: MODEL_NAMES,
            }),
        }
    }

    /// The JS name of the model ("corrected" for any set of corrections).
    pub fn name(&self) -> &'static str {
        match self {
            Model::Paper => "paper",
            Model::Corrected(_) => "corrected",
        }
    }

    /// The corrections applied (none for the paper).
    pub fn corrections(&self) -> Corrections {
        match self {
            Model::Paper => Corrections::NONE,
            Model::Corrected(c) => *c,
        }
    }

    /// Whether the cycle means are those of the quasi-steady, small-angle
    /// quadratic forms of the wing (no amplitude or frequency dependence
    /// beyond the paper's): true for the paper and for the finite-chord
    /// correction alone.
    pub fn is_quadratic(&self) -> bool {
        let c = self.corrections();
        !c.finite_amplitude && !c.shed_wake && !c.pitch_rate
    }
}

/// The wing of aspect ratio A [-] for `model`: the paper's, or with the
/// finite-chord correction Jones' edge factor E(A).
pub fn wing(aspect_ratio: f64, model: Model) -> Result<Wing, Error> {
    if model.corrections().finite_chord {
        crate::error::check(
            "aspectRatio",
            aspect_ratio,
            crate::lifting_line::ASPECT_RATIO_MIN,
            crate::lifting_line::ASPECT_RATIO_MAX,
        )?;
        Wing::with_edge_factor(aspect_ratio, finite_chord::edge_factor(aspect_ratio))
    } else {
        Wing::new(aspect_ratio)
    }
}

/// Analyse one cycle of `kin` on `wing` (built by [`wing`] for the same
/// model) with `model`.
pub fn analyse(wing: &Wing, kin: &Kinematics, model: Model) -> Cycle {
    if model.is_quadratic() {
        wingbeat::analyse(wing, kin)
    } else {
        analyse_corrected(wing, kin, model.corrections())
    }
}

/// The frequency-dependent set-up of [`analyse`] at frequency ω [-] on
/// `wing` with its modes' constants `modes`, to share between analyses at
/// one frequency (None for a quadratic model, which needs none).
pub fn setup(wing: &Wing, modes: &Modes, omega: f64, model: Model) -> Option<Setup> {
    (!model.is_quadratic()).then(|| Setup::with_modes(wing, modes, omega, model.corrections()))
}

/// [`analyse`] with the set-up of `kin`'s frequency built by [`setup`] for
/// the same wing and model: the same cycle.
pub fn analyse_using(wing: &Wing, kin: &Kinematics, model: Model, setup: Option<&Setup>) -> Cycle {
    match setup {
        Some(s) if !model.is_quadratic() => s.analyse(wing, kin),
        _ => analyse(wing, kin, model),
    }
}
