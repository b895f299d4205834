//! The corrected model's climb: the flight-path angle γ and the flap
//! amplitude Φ at which a limit binds, solved together.
//!
//! The climb is the largest γ at which a trim stays within power and stall
//! (`climb.rs`). Searching γ with a full trim at each trial costs the
//! corrected model about 17 trims of 7 cycle means each. Here the trim's
//! thrust balance and the binding limit are two equations in (γ, Φ):
//!
//! - ⟨T⟩(γ, Φ) = need(γ), the root angle set by the lift W·cos γ at each Φ;
//! - the limit's relative excess (power or stall) = 0.
//!
//! In free flight the lift is a third equation, in (γ, ᾱ_g0, Φ), so that
//! each step is one cycle analysis (no root-angle solve).
//! Broyden's (1965) method solves them from the last speed's solution and
//! Jacobian, so that along a grid a climb costs three to six cycle means.
//! At the root both equations hold, so the angle is the root of the
//! general search's excess (the same trims, the same limits) to the solver
//! tolerance; `tests` checks it against that search. Where the solve does
//! not converge, or the other limit binds first and its solve fails too,
//! the caller falls back to the general search. So it does where the
//! solve lands on the bottom of a window of climbs (the limit falling as
//! γ grows, above a glide past the limit), whose top is the climb.
//!
//! Where the thrust needed is more than ⟨T⟩(Φ) reaches (at a twist ratio
//! near 1 the corrected thrust turns over with Φ), the climb ends at the
//! fold of the trims: ⟨T⟩ = need and ∂⟨T⟩/∂Φ = 0, solved the same way
//! from the last such climb along the grid and checked with one full trim
//! either side (`fold`).

use std::cell::Cell;

mod fold;
mod level_fold;

pub(in crate::flight) use fold::FoldSearch;

use super::climb::{Climb, Extrapolate, Limit, Track};
use super::corrected::checked_root_angle;
use super::{Flight, Mode};
use crate::corrections::{self, tethered::Tethered, Setup};
use crate::free_flight::BodyResponse;
use crate::solve::{self, Jacobian};
use crate::wingbeat::FLAP_AMPLITUDE_MAX;

/// Broyden steps of one limit's solve at most.
const STEPS: usize = 16;
/// Converged when both steps are below this, relative to max(|γ|, 1e-3)
/// and to Φ [-] (inside the general search's 1e-11 on γ).
const STEP_TOL: f64 = 1e-12;
/// The ratio of a solution's Φ to the quasi-steady estimate above which a
/// full trim checks that it is the trim's Φ [-] (`AtSpeed::on_trims_branch`):
/// in 2 000 random birds' corrected climbs, 5.4 % lay above 1.5 and 193 of
/// the 201 off the trim's branch (Φ > 1e-3 rad), the other 8 at Φ = 1.2–1.8
/// rad, far outside the model.
const BRANCH_RATIO: f64 = 1.5;
/// Relative finite-difference step of the first Jacobian [-].
const FD_STEP: f64 = 1e-6;

/// The corrected model's trim equations at one speed.
pub(super) struct AtSpeed<'a> {
    flight: &'a Flight,
    v: f64,
    omega: f64,
    /// The tethered closed form (tethered mode).
    tethered: Option<Tethered>,
    /// The cycle set-up at this speed's ω (free mode).
    setup: Option<Setup>,
    /// The body's system at ω where it does not depend on the wingbeat
    /// (free mode, `Flight::fixed_response`).
    system: Option<BodyResponse>,
    /// The last root angle, to start the next root-angle solve from [rad].
    guess: Cell<f64>,
}

/// A trim point: climb angle γ, flap amplitude Φ and mean root angle
/// ᾱ_g0 [rad] (NaN where not known: the start then takes the lift's).
#[derive(Debug, Clone, Copy)]
struct Point {
    g: f64,
    phi: f64,
    a: f64,
}

/// The last Jacobian of a solve: over (γ, Φ) in tethered flight, where the
/// root angle is solved exactly at each Φ, and over (γ, ᾱ_g0, Φ) in free
/// flight, where the lift is a third equation.
#[derive(Debug, Clone, Copy)]
enum Jac {
    Tethered(Jacobian<2>),
    Free(Jacobian<3>),
}

/// A solution, the residuals there and the last Jacobian.
type Solution = (Point, State, Jac);

/// The trim equations' residuals at (γ, Φ).
#[derive(Debug, Clone, Copy)]
struct State {
    /// ⟨T⟩ − need [ρSv²].
    thrust: f64,
    /// (P − P_a)/P_a [-].
    power: f64,
    /// c_l,max-relative excess of the largest section lift [-].
    stall: f64,
}

impl State {
    fn limit(&self, limit: Limit) -> f64 {
        match limit {
            Limit::Stall => self.stall,
            _ => self.power,
        }
    }
}

/// Where the corrected climbs along a grid start: the last solutions
/// (speed [m/s] and point), the last Jacobian and limit, and the last
/// climbs that ended at the largest thrust (the fold of ⟨T⟩(Φ)).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct CorrectedStart {
    limits: Points,
    jacobian: Option<Jac>,
    limit: Option<Limit>,
    folds: Points,
}

impl Extrapolate for Point {
    fn line(self, before: Point, v: f64, v1: f64, v0: f64) -> Point {
        let s = (v - v1) / (v1 - v0);
        let line = |x1: f64, x0: f64| x1 + (x1 - x0) * s;
        Point {
            g: line(self.g, before.g),
            phi: line(self.phi, before.phi),
            a: line(self.a, before.a),
        }
    }
}

/// The last three corrected solutions of one kind along a grid.
type Points = Track<Point>;

impl<'a> AtSpeed<'a> {
    /// The set-up at speed v [m/s] (None for the quadratic models, which
    /// need none).
    #[inline]
    pub(super) fn new(flight: &'a Flight, v: f64) -> Option<AtSpeed<'a>> {
        (!flight.model.is_quadratic()).then(|| AtSpeed::build(flight, v))
    }

    /// [`AtSpeed::new`] for a model that needs a set-up (kept apart, so
    /// that the quadratic models' test is inlined at the callers).
    fn build(flight: &'a Flight, v: f64) -> AtSpeed<'a> {
        let omega = flight.omega(v);
        let tethered = flight.corrected_tethered(v);
        let setup = match flight.mode {
            Mode::Free => corrections::setup(&flight.wing, &flight.modes, omega, flight.model),
            Mode::Tethered => None,
        };
        AtSpeed {
            flight,
            v,
            omega,
            tethered,
            setup,
            system: flight.fixed_response(omega),
            guess: Cell::new(f64::NAN),
        }
    }

    /// The tethered closed form, if in tethered mode.
    pub(super) fn tethered(&self) -> Option<&Tethered> {
        self.tethered.as_ref()
    }

    /// The cycle set-up, if in free mode.
    pub(super) fn setup(&self) -> Option<&Setup> {
        self.setup.as_ref()
    }

    /// The residuals at climb angle γ [rad] and flap amplitude Φ [rad],
    /// with the root angle of the lift W·cos γ (the trim's at that Φ);
    /// None outside the trims' ranges.
    fn state(&self, g: f64, phi: f64) -> Option<State> {
        let f = self.flight;
        if !(phi > 0.0 && phi <= FLAP_AMPLITUDE_MAX) {
            return None;
        }
        let (lift, thrust) = f.requirements(self.v, g);
        let alpha0 = f.mean_alpha0(lift);
        let start = if self.guess.get().is_finite() {
            self.guess.get()
        } else {
            alpha0
        };
        let (mean_thrust, power, cl) = match &self.tethered {
            Some(ev) => {
                let amp = ev.amplitude(phi);
                let a = checked_root_angle(ev.root_angle_with(lift, start, &amp)).ok()?;
                self.guess.set(a);
                let m = ev.means_with(a, &amp);
                let a1_amp = (1.0 - f.stroke.twist_ratio).abs() * phi * self.omega;
                let cl = f
                    .tethered
                    .section_lift
                    .largest(a, f.stroke.mean_twist_gradient, a1_amp);
                (m.thrust, m.power, cl)
            }
            None => {
                let (a, m) = f.free_means_at(
                    self.omega,
                    start,
                    lift,
                    phi,
                    self.setup.as_ref()?,
                    self.system.as_ref(),
                );
                checked_root_angle(a).ok()?;
                self.guess.set(a);
                (m.thrust, m.power, m.max_section_lift)
            }
        };
        self.state_of(mean_thrust - thrust, power, cl)
    }

    /// The residuals of a trim of thrust residual `thrust` [ρSv²], mean
    /// power `power` [ρSv³] and largest section lift `cl` [-]; None if one
    /// is not finite.
    fn state_of(&self, thrust: f64, power: f64, cl: f64) -> Option<State> {
        let f = self.flight;
        let rho_sv3 = f.density * f.one_wing * self.v.powi(3);
        let pa = f.bird.power_available_w.max(1e-12);
        let s = State {
            thrust,
            power: (2.0 * power * rho_sv3 - pa) / pa,
            stall: cl / f.bird.max_lift_coefficient - 1.0,
        };
        [s.thrust, s.power, s.stall]
            .iter()
            .all(|x| x.is_finite())
            .then_some(s)
    }

    /// Where the trim's first estimate of Φ at climb angle γ [rad]
    /// succeeds, the quasi-steady amplitude there [rad] (0 where the
    /// quasi-steady estimate has none); None where it fails. It succeeds
    /// where `Flight::quasi_steady_amplitude` does in tethered flight; in
    /// free flight, as `Flight::trim_general` starts, where the
    /// quasi-steady estimate is within its amplitude limit and then either
    /// the thrust at Φ = 0 is short of the need (the bracket's start) or
    /// the quadratic fit has a root (`Flight::fitted_amplitude`). The one
    /// cycle at Φ = 0 is looked at before the fit's three: either decides,
    /// so the order changes only the cost.
    fn first_estimate(&self, g: f64) -> Option<f64> {
        let f = self.flight;
        let (lift, thrust) = f.requirements(self.v, g);
        let alpha0 = f.mean_alpha0(lift);
        let quasi_steady = f.quasi_steady_amplitude(self.omega, alpha0, thrust);
        let succeeds = match f.mode {
            Mode::Tethered => quasi_steady.is_ok(),
            Mode::Free => {
                if let Err(super::NoTrim::Amplitude(_)) = quasi_steady {
                    return None;
                }
                let setup = self.setup.as_ref()?;
                let (_, m) =
                    f.free_means_at(self.omega, alpha0, lift, 0.0, setup, self.system.as_ref());
                m.thrust < thrust
                    || f.fitted_amplitude(self.omega, alpha0, thrust, Some(setup))
                        .is_ok()
            }
        };
        succeeds.then(|| quasi_steady.unwrap_or(0.0))
    }

    /// Where `limit` binds, by Broyden's method from `x` and the Jacobian
    /// `jac` (by finite differences if None or of the other mode): the
    /// solution, the state there and the last Jacobian, or None if the
    /// solve fails. Tethered, over (γ, Φ), the root angle solved at each Φ
    /// by the closed form's cubic; free, over (γ, ᾱ_g0, Φ) with the lift as
    /// a third equation, one cycle analysis a step.
    fn solve(&self, limit: Limit, x: Point, jac: Option<Jac>) -> Option<Solution> {
        let last = Cell::new(None);
        let g_ok = |g: f64| g.abs() < super::climb::GAMMA_MAX;
        let (h_g, h_phi) = (FD_STEP * x.g.abs().max(1e-2), FD_STEP * x.phi);
        let tol_g = |g: f64| STEP_TOL * g.abs().max(1e-3);
        match (&self.setup, &self.tethered) {
            (Some(setup), None) => {
                let f = self.flight;
                let a0 = if x.a.is_finite() {
                    x.a
                } else {
                    f.mean_alpha0(f.requirements(self.v, x.g).0)
                };
                let residual = |[g, a, phi]: [f64; 3]| {
                    if !(g_ok(g) && phi > 0.0 && phi <= FLAP_AMPLITUDE_MAX) {
                        return None;
                    }
                    checked_root_angle(a).ok()?;
                    let (lift, thrust) = f.requirements(self.v, g);
                    let kin = f.flown_using(self.omega, a, phi, self.system.as_ref());
                    let m = setup.means_weighted(&f.wing, &kin, &setup.weight(&kin.flap_angle));
                    let s = self.state_of(m.thrust - thrust, m.power, m.max_section_lift)?;
                    last.set(Some(s));
                    Some([m.lift - lift, s.thrust, s.limit(limit)])
                };
                let jac = match jac {
                    Some(Jac::Free(j)) => Some(j),
                    _ => None,
                };
                let tol =
                    |[g, a, phi]: [f64; 3]| [tol_g(g), STEP_TOL * (1.0 + a.abs()), STEP_TOL * phi];
                let h = [h_g, FD_STEP, h_phi];
                let (r, j) = solve::broyden(residual, [x.g, a0, x.phi], jac, h, tol, STEPS)?;
                let p = Point {
                    g: r[0],
                    a: r[1],
                    phi: r[2],
                };
                Some((p, last.get()?, Jac::Free(j)))
            }
            _ => {
                let residual = |[g, phi]: [f64; 2]| {
                    if !g_ok(g) {
                        return None;
                    }
                    let s = self.state(g, phi)?;
                    last.set(Some(s));
                    Some([s.thrust, s.limit(limit)])
                };
                let jac = match jac {
                    Some(Jac::Tethered(j)) => Some(j),
                    _ => None,
                };
                let tol = |[g, phi]: [f64; 2]| [tol_g(g), STEP_TOL * phi];
                let (r, j) = solve::broyden(residual, [x.g, x.phi], jac, [h_g, h_phi], tol, STEPS)?;
                let p = Point {
                    g: r[0],
                    phi: r[1],
                    a: self.guess.get(),
                };
                Some((p, last.get()?, Jac::Tethered(j)))
            }
        }
    }

    /// The climb from `x` with the limit `first` tried first, or what
    /// else was found (the caller then searches). Updates `start`.
    fn climb(&self, x: Point, first: Limit, start: &mut CorrectedStart) -> Found {
        let other = |l: Limit| {
            if l == Limit::Stall {
                Limit::Power
            } else {
                Limit::Stall
            }
        };
        let (mut limit, mut x, mut jac) = (first, x, start.jacobian);
        for _ in 0..2 {
            let Some((sol, s, j)) = self.solve(limit, x, jac) else {
                return Found::Nothing;
            };
            // The trim's root is where the thrust rises with Φ (the
            // smallest amplitude that gives the thrust; past the largest
            // thrust a second root falls back): checked by a difference.
            self.guess.set(sol.a);
            let dphi = sol.phi * FD_STEP;
            let Some(below) = self.state(sol.g, sol.phi - dphi) else {
                return Found::Nothing;
            };
            if below.thrust >= s.thrust {
                return Found::Nothing;
            }
            // The other limit must not be exceeded there (else it binds at
            // a smaller angle), and the trim must exist there by its own
            // first estimate (else this is a root the trim never reaches,
            // e.g. below the glide, where no flapping is needed).
            if s.limit(other(limit)) <= 0.0 {
                let Some(quasi_steady) = self.first_estimate(sol.g) else {
                    return Found::Nothing;
                };
                if !self.on_trims_branch(sol, quasi_steady) {
                    return Found::Nothing;
                }
                match self.rises(limit, sol, &s, &below) {
                    Some(true) => {}
                    Some(false) => return Found::WindowBottom(sol.g),
                    None => return Found::Nothing,
                }
                start.limits.push(self.v, sol);
                start.jacobian = Some(j);
                start.limit = Some(limit);
                // The binding limit as `Flight::classify_from` names it.
                let limited_by = if s.power >= s.stall {
                    Limit::Power
                } else {
                    Limit::Stall
                };
                return Found::Climb(Climb {
                    rate: self.v * sol.g.sin(),
                    angle: sol.g,
                    limited_by,
                });
            }
            (limit, x, jac) = (other(limit), sol, None);
        }
        Found::Nothing
    }

    /// Whether the solution's Φ is the trim's at its angle: the trim takes
    /// the smallest amplitude that gives the thrust, and a solve can end on
    /// a later rising branch of ⟨T⟩(Φ) (a 14 g bat's cold solve from the
    /// quasi-steady Φ = 2.30 rad ended at 1.99 rad, where the trim's Φ is
    /// 0.31 rad). Where Φ is more than BRANCH_RATIO times the quasi-steady
    /// estimate at that angle, `quasi_steady` [rad], one full trim decides
    /// (to 1e-6 relative); elsewhere it is taken to be.
    fn on_trims_branch(&self, sol: Point, quasi_steady: f64) -> bool {
        sol.phi <= BRANCH_RATIO * quasi_steady
            || self
                .flight
                .trim_using(self.v, sol.g, Some(self))
                .is_ok_and(|t| (t.flap_amplitude - sol.phi).abs() <= 1e-6 * sol.phi)
    }

    /// The quasi-steady amplitude at climb angle γ [rad] (the tethered
    /// closed form's, on the same wing; past its limit the amplitude it
    /// asks for; 0 where no flapping is needed) [rad].
    fn quasi_steady_amplitude(&self, g: f64) -> f64 {
        let f = self.flight;
        let (lift, thrust) = f.requirements(self.v, g);
        match f.quasi_steady_amplitude(self.omega, f.mean_alpha0(lift), thrust) {
            Ok(p) | Err(super::NoTrim::Amplitude(p)) => p,
            Err(_) => 0.0,
        }
    }

    /// Whether `limit` rises with γ along the trims at the solution `sol`
    /// (state `s`; `below`, the state at Φ·(1 − FD_STEP), where the thrust
    /// is less): the climb is where the limit comes to bind as γ grows.
    /// Where it falls instead (a glide past the limit, with a window of
    /// climbs above it: a sweep's, see `Flight::climb_general_probing`),
    /// the root is the window's bottom. Along the trims dΦ/dγ = −T_γ/T_Φ,
    /// so the limit's rate is L_γ − L_Φ·T_γ/T_Φ, by differences (one more
    /// state, a step in γ at Φ); its sign is that of L_γ·T_Φ − L_Φ·T_γ, as
    /// T_Φ > 0. None where the state fails.
    fn rises(&self, limit: Limit, sol: Point, s: &State, below: &State) -> Option<bool> {
        let h = FD_STEP * sol.g.abs().max(1e-2);
        let ahead = self.state(sol.g + h, sol.phi)?;
        let (l_g, t_g) = (ahead.limit(limit) - s.limit(limit), ahead.thrust - s.thrust);
        let (l_phi, t_phi) = (s.limit(limit) - below.limit(limit), s.thrust - below.thrust);
        Some(l_g * t_phi - l_phi * t_g >= 0.0)
    }
}

/// What [`AtSpeed::climb`] found.
pub(in crate::flight) enum Found {
    /// The climb.
    Climb(Climb),
    /// A root where the limit falls as γ grows: the bottom of a window of
    /// climbs ([`AtSpeed::rises`]), not the climb; its angle [rad].
    WindowBottom(f64),
    /// No solution.
    Nothing,
}

impl Flight {
    /// The corrected model's climb at speed v by [`AtSpeed::climb`], from
    /// the last solution along a grid or from the quasi-steady tethered
    /// climb (angle γ_t [rad], limit `limit_t`) at the first speed; what
    /// else it found where that fails.
    pub(super) fn climb_corrected(
        &self,
        at: &AtSpeed,
        g_t: f64,
        limit_t: Limit,
        start: &mut CorrectedStart,
    ) -> Found {
        let v = at.v;
        let (x, first) = match (start.limits.predict(v), start.limit) {
            (Some(x), Some(l)) => (x, l),
            _ => {
                start.jacobian = None;
                let x = Point {
                    g: g_t,
                    phi: at.quasi_steady_amplitude(g_t),
                    a: f64::NAN,
                };
                (x, limit_t)
            }
        };
        let c = at.climb(x, first, start);
        if !matches!(c, Found::Climb(_)) {
            *start = CorrectedStart {
                folds: start.folds,
                ..Default::default()
            };
        }
        c
    }
}

#[cfg(test)]
mod tests;
