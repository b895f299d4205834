//! The corrected model's trims: by cycle analyses (free flight) and by
//! the tethered closed-form means (`corrections::tethered`; that trim in
//! `corrected/tethered.rs`, the bracket shared by both in `bracket.rs`,
//! the free trim's root angle at one Φ in `root_angle.rs`).

mod bracket;
mod root_angle;
mod tethered;

use super::climb::Track;
use super::trim::{amplitude_for, NoTrim};
use super::Flight;
use crate::corrections;
use crate::solve;
use crate::wingbeat;
pub(super) use bracket::checked_root_angle;
use bracket::{bracketed_amplitude, search_step, snapped, Hint, BRACKET_GROWTH};

impl Flight {
    /// Trim by cycle analyses: free flight, or a model whose means are not
    /// the paper's quadratic forms (the corrected model). Returns ᾱ_g0, Φ
    /// and the trimmed cycle.
    ///
    /// ⟨T⟩ is fitted as a quadratic in Φ from three cycles (exact for the
    /// paper's model, where it is quadratic). For the corrected model the
    /// mean lift also depends on Φ (the flap tilts it, by about Φ²/4) and
    /// ⟨T⟩ is quadratic only to leading order: lift and thrust are then
    /// solved together for (ᾱ_g0, Φ) from the fit's root by Broyden's
    /// method, and where that fails Φ by the secant method with ᾱ_g0
    /// solved at each Φ (the lift is a cubic in it); where the fit has no
    /// root, a bracket on Φ; next to a fold whose top is known
    /// (`TrimStart::Fold`), the bracket alone.
    pub(super) fn trim_general(
        &self,
        omega: f64,
        alpha0: f64,
        lift: f64,
        thrust: f64,
        setup: Option<&corrections::Setup>,
        mut warm: Option<&mut Option<TrimStart>>,
    ) -> Result<(f64, f64, wingbeat::Cycle), NoTrim> {
        // The model's set-up at ω (the shed wake's lag matrices), shared by
        // every cycle of the trim.
        let built;
        let setup = match setup {
            Some(s) => Some(s),
            None => {
                built = corrections::setup(&self.wing, &self.modes, omega, self.model);
                built.as_ref()
            }
        };
        // As in the tethered corrected trim: the corrections raise the
        // amplitude (the lag costs thrust; the body's response changes it
        // by well under a percent), so where the quasi-steady tethered
        // closed form needs more than π there is no trim either.
        let quasi_steady = self.quasi_steady_amplitude(omega, alpha0, thrust);
        if !self.model.is_quadratic() {
            if let Err(e @ NoTrim::Amplitude(_)) = quasi_steady {
                return Err(e);
            }
        }
        // The trim is the smallest Φ that gives the thrust. ⟨T⟩(Φ) can
        // cross the need again past its first maximum (rising once more),
        // so a root of the fast solves below is kept only within one of the
        // bracket's steps of the quasi-steady amplitude, where the bracket
        // looks first; beyond, the bracket decides.
        let near = |phi: f64| quasi_steady.map_or(true, |p| phi <= BRACKET_GROWTH * p);
        // The body's system at ω, once for every cycle of the corrected
        // trim where it does not depend on the wingbeat
        // (`Flight::fixed_response`).
        let system = setup.and_then(|_| self.fixed_response(omega));
        let system = system.as_ref();
        // Along a grid: lift and thrust together from the last three trims,
        // extrapolated, and the last Jacobian, kept where Φ moved by at most
        // WARM_STEP from the prediction (the same trim continued, not
        // another root); the cold start below otherwise.
        let last = warm.as_deref().copied().flatten();
        if let (Some(s), Some(TrimStart::Free { mut track, jac })) = (setup, last) {
            if let Some([a, phi]) = track.predict(omega) {
                let t = self.trim_free_joint(omega, (lift, thrust), [a, phi], s, system, Some(jac));
                let continued = |t: &(f64, f64, wingbeat::Cycle, solve::Jacobian<2>)| {
                    (t.1 / phi - 1.0).abs() <= WARM_STEP && near(t.1)
                };
                if let Some((a, phi, c, jac)) = t.filter(continued) {
                    if let Some(w) = warm.as_deref_mut() {
                        track.push(omega, [a, phi]);
                        *w = Some(TrimStart::Free { track, jac });
                    }
                    return Ok((a, phi, c));
                }
            }
        }
        if let Some(w) = warm.as_deref_mut() {
            *w = None;
        }
        // A quadratic model has no set-up (`corrections::setup`), and the
        // fit is its exact amplitude.
        let Some(s) = setup else {
            let phi = self.fitted_amplitude(omega, alpha0, thrust, None)?;
            return Ok((alpha0, phi, self.cycle_using(omega, alpha0, phi, None)));
        };
        // Each root-angle solve starts from the last one's root (the trims
        // at neighbouring Φ are close), or from α0 where there was none.
        let start = std::cell::Cell::new(alpha0);
        let next_start = |a: f64| start.set(if a.is_finite() { a } else { alpha0 });
        let at = |phi: f64| {
            let (a, c) = self.free_at(omega, start.get(), lift, phi, s, system);
            next_start(a);
            (a, c)
        };
        // The brackets' thrust excess at Φ, from the corrected means alone
        // (the trim's whole cycle is analysed once, at the root): NaN where
        // no root angle gives the lift, zero at rounding (`snapped`: next
        // to a fold the bracket's root search otherwise goes on in the
        // noise, 3 % of the rock pigeon's free work at κ = 0.8, measured;
        // the tethered trim's bracket does not snap, as that cost its
        // κ = 0.5 run 2 %).
        let excess = |phi: f64| {
            let (a, m) = self.free_means_at(omega, start.get(), lift, phi, s, system);
            next_start(a);
            if a.is_nan() {
                f64::NAN
            } else {
                snapped(m.thrust - thrust, (lift, thrust))
            }
        };
        // The bracket grows from the quasi-steady amplitude (the
        // corrections raise Φ), at least FIT_FAILED_START.
        let from = quasi_steady.map_or(FIT_FAILED_START, |p| p.max(FIT_FAILED_START));
        // Next to a fold whose top is known, the bracket alone: the fast
        // solves below creep on the near-double root there (`TrimStart::Fold`).
        if let Some(TrimStart::Fold { top }) = last {
            let phi = bracketed_amplitude(excess, from, Some(Hint::Top(top)))?;
            let (a, c) = at(phi);
            return Ok((a, phi, c));
        }
        let fitted = self.fitted_amplitude(omega, alpha0, thrust, setup);
        // The fit through Φ = 0 and ±1 rad is only approximate for the
        // corrected model (its thrust is not quadratic in Φ): where it has
        // no root, the bracket decides from the thrust itself (a Φ whose
        // lift no root angle reaches ends it: no trim), grown from the
        // quasi-steady amplitude (the corrections raise Φ; a root below it,
        // as the body's response can make, is bracketed by the first step).
        let Ok(phi) = fitted else {
            let phi = bracketed_amplitude(excess, from, None)?;
            let (a, c) = at(phi);
            return Ok((a, phi, c));
        };
        // Lift and thrust together from (α0, the fit's Φ); the secant on Φ
        // below, with a root-angle solve at each Φ, where that fails (or
        // where the fit's Φ is not near, below).
        let t = near(phi)
            .then(|| self.trim_free_joint(omega, (lift, thrust), [alpha0, phi], s, system, None))
            .flatten();
        if let Some((a, phi, c, jac)) = t.filter(|t| near(t.1)) {
            if let Some(w) = warm {
                let mut track = Track::default();
                track.push(omega, [a, phi]);
                *w = Some(TrimStart::Free { track, jac });
            }
            return Ok((a, phi, c));
        }
        // Secant on Φ from the quadratic fit's root (the thrust residual is
        // smooth and monotonic there), Muller's steps from the third point
        // (`search_step`); converged when the step is below 1e-12·Φ or the
        // excess is at rounding, on a root where the thrust rises with Φ.
        // Where it does not converge (or leaves [0, π], or meets a secant
        // along which the thrust falls), a bracket and the Illinois method,
        // as in the tethered corrected trim: a trim that was not solved is
        // never returned. A root beyond the bracket's first step is the
        // bracket's hint. Where the fit's root is beyond that step itself,
        // it lies past a largest thrust (near a fold, where the fit's three
        // cycles do not follow the thrust): the joint solve from it fails
        // (304 of 329 for the rock pigeon at κ = 0.8, measured), and is not
        // tried, and the secant, which falls at its first step from there,
        // starts from the quasi-steady amplitude instead, below the root.
        let s0 = if near(phi) {
            phi
        } else {
            quasi_steady.unwrap_or(phi)
        };
        let (mut p0, mut p1) = (s0, s0 * (1.0 + 1e-3) + 1e-9);
        let (_, c) = at(p0);
        let mut f0 = snapped(c.mean.thrust - thrust, (lift, thrust));
        let mut before = None;
        let mut hint = None;
        for _ in 0..ITERATIONS {
            let (a, c) = at(p1);
            let f1 = snapped(c.mean.thrust - thrust, (lift, thrust));
            let Some(step) = search_step(before, (p0, f0), (p1, f1)) else {
                break;
            };
            before = Some((p0, f0));
            // A secant along which the thrust does not rise is past a
            // largest thrust: the bracket decides.
            let rises = (f1 - f0) / (p1 - p0) > 0.0;
            if !(step.is_finite() && rises) {
                break;
            }
            (p0, f0) = (p1, f1);
            p1 += step;
            if !(0.0..=wingbeat::FLAP_AMPLITUDE_MAX).contains(&p1) {
                break;
            }
            if step.abs() <= 1e-12 * p1.max(1e-3) {
                if near(p0) {
                    return Ok((a, p0, c));
                }
                hint = Some(p0);
                break;
            }
        }
        // The bracket grows from below the smallest root: the quasi-steady
        // amplitude (the corrections raise Φ) where it is below the fit's.
        let from = quasi_steady.map_or(phi, |p| p.min(phi));
        let phi = bracketed_amplitude(excess, from, hint.map(Hint::Root))?;
        let (a, c) = at(phi);
        Ok((a, phi, c))
    }
}

impl Flight {
    /// The first estimate of [`Flight::trim_general`]: the Φ [rad] of the
    /// thrust `thrust` [ρSv²] from ⟨T⟩ fitted as a quadratic in Φ by three
    /// cycles at ᾱ_g0 = `alpha0`, or why there is none.
    pub(super) fn fitted_amplitude(
        &self,
        omega: f64,
        alpha0: f64,
        thrust: f64,
        setup: Option<&corrections::Setup>,
    ) -> Result<f64, NoTrim> {
        let t = |phi: f64| self.cycle_using(omega, alpha0, phi, setup).mean.thrust;
        let (t0, tp, tm) = (t(0.0), t(1.0), t(-1.0));
        amplitude_for((0.5 * (tp + tm) - t0, 0.5 * (tp - tm), t0 - thrust))
    }

    /// The corrected free trim as two equations in (ᾱ_g0, Φ), mean lift
    /// and thrust (`lift`, `thrust`) [ρSv²], by Broyden's method from
    /// (`alpha0`, `phi0`) [rad] and the Jacobian `jac` (by finite
    /// differences if None): one cycle analysis a step, where the secant on
    /// Φ solves the root angle at each Φ. Converged where the next step
    /// would be below 1e-13 (relative to 1 + |ᾱ_g0| and to Φ). The trim
    /// and the last Jacobian, or None
    /// where it fails, leaves the trims' ranges or ends on a root where
    /// the thrust falls with Φ (the secant then decides).
    fn trim_free_joint(
        &self,
        omega: f64,
        (lift, thrust): (f64, f64),
        [alpha0, phi0]: [f64; 2],
        setup: &corrections::Setup,
        system: Option<&crate::free_flight::BodyResponse>,
        jac: Option<solve::Jacobian<2>>,
    ) -> Option<(f64, f64, wingbeat::Cycle, solve::Jacobian<2>)> {
        let last = std::cell::RefCell::new(None);
        let residual = |[a, phi]: [f64; 2]| {
            let in_range = phi > 0.0
                && phi <= wingbeat::FLAP_AMPLITUDE_MAX
                && a.abs() <= crate::lifting_line::ANGLE_MAX;
            if !in_range {
                return None;
            }
            let kin = self.flown_using(omega, a, phi, system);
            let w = setup.weight(&kin.flap_angle);
            let m = setup.means_weighted(&self.wing, &kin, &w);
            *last.borrow_mut() = Some((a, phi, kin, w));
            Some([m.lift - lift, m.thrust - thrust])
        };
        let h = [1e-6, 1e-6 * phi0];
        let tol = |[a, phi]: [f64; 2]| [1e-13 * (1.0 + a.abs()), 1e-13 * phi];
        let (_, j) = solve::broyden(residual, [alpha0, phi0], jac, h, tol, JOINT_STEPS)?;
        // The trim is the root where the thrust rises with Φ along the lift
        // balance, ∂T/∂Φ − ∂T/∂ᾱ·(∂L/∂Φ)/(∂L/∂ᾱ) > 0 (from the last
        // Jacobian); past the largest thrust a second root falls back.
        let rises = j[1][1] - j[1][0] * j[0][1] / j[0][0] > 0.0;
        if !rises {
            return None;
        }
        // The whole cycle at the last point evaluated, the trim (its means
        // are the residuals', bit for bit: `Setup::means_weighted`).
        last.into_inner()
            .map(|(a, phi, kin, w)| (a, phi, setup.analyse_weighted(&self.wing, &kin, &w), j))
    }
}

impl Flight {
    /// The first estimate of the corrected tethered trim: the Φ [rad] of
    /// the thrust `thrust` [ρSv²] in the quasi-steady closed form on the
    /// same wing at mean α0 = `alpha0`, or why there is none. The
    /// corrections raise it (the lag costs thrust), so beyond π there is no
    /// trim either.
    pub(super) fn quasi_steady_amplitude(
        &self,
        omega: f64,
        alpha0: f64,
        thrust: f64,
    ) -> Result<f64, NoTrim> {
        if self.tethered.thrust.is_nan() || self.tethered.thrust <= 0.0 {
            return Err(NoTrim::NoThrust);
        }
        let rate2 = (thrust - self.glide_thrust(alpha0)) / self.tethered.thrust;
        if rate2.is_nan() || rate2 < 0.0 {
            return Err(NoTrim::SteeperThanGlide);
        }
        let p0 = rate2.sqrt() / omega;
        if p0.is_nan() || p0 > wingbeat::FLAP_AMPLITUDE_MAX {
            return Err(NoTrim::Amplitude(p0));
        }
        Ok(p0)
    }
}

/// Where the bracket of [`Flight::trim_general`] starts at the least when
/// the quadratic fit has no root [rad] (from the quasi-steady amplitude
/// where that is larger).
const FIT_FAILED_START: f64 = 0.1;

/// Broyden steps of the corrected free trim at most.
const JOINT_STEPS: usize = 30;

/// Where the corrected trims along a grid start.
#[derive(Debug, Clone, Copy)]
pub(super) enum TrimStart {
    /// Free flight: the last three trims' mean root angle ᾱ_g0 and flap
    /// amplitude Φ [rad] (by frequency ω [-], which is 1/v times a
    /// constant), and the last Jacobian of the lift and thrust over
    /// (ᾱ_g0, Φ).
    Free {
        track: Track<[f64; 2]>,
        jac: solve::Jacobian<2>,
    },
    /// Tethered flight: the last three trims' Φ over their quasi-steady
    /// amplitudes [-] (by speed [m/s]), and the last slope of the thrust
    /// excess in Φ² over ω² [ρSv²] (the quasi-steady thrust grows as
    /// (Φω)²).
    Tethered { ratio: Track, slope: f64 },
    /// Either mode, one trim next to a fold of ⟨T⟩(Φ) whose top, Φ [rad],
    /// is known (`corrected_climb::fold`): the bracket alone, its hump's
    /// largest excess taken there ([`Hint::Top`]). The secants creep on the
    /// near-double root next to a fold (11 full cycles of the free trim's
    /// for a root 5e-4 from the top, at the rock pigeon's κ = 0.8), and
    /// where they fail the bracket searches for the top.
    Fold { top: f64 },
}

/// The largest relative change of Φ from one speed's free trim to the
/// next's that continues it [-]: neighbours on a grid move Φ by a few
/// percent; a larger move would be another root.
const WARM_STEP: f64 = 0.2;

/// Largest number of secant steps of [`Flight::trim_general`].
const ITERATIONS: usize = 40;

#[cfg(test)]
mod tests {
    use super::super::fixtures::{corrected_pigeon, stroke};
    use super::super::{Bird, Mode, Stroke};
    use super::*;
    use crate::corrections::{Corrections, Model};

    #[test]
    fn free_lift_is_a_cubic_in_the_root_angle() {
        // `free_at` takes the lift as exactly a cubic in ᾱ_g0 where the
        // body's response does not depend on it (its coefficients from
        // `Setup::lift_cubic`, checked in `corrections::cycle`): the cubic
        // through four flown cycles must give the lift of the flown cycle
        // (a full cycle analysis with its own response) at three other angles,
        // to 1e-12 of the lift (the nodes' rounding, amplified by the
        // extrapolation to 0.6 rad, is about 1e-13).
        let f = corrected_pigeon(0.5, Mode::Free);
        let (v, phi) = (10.0, 0.6);
        let omega = f.omega(v);
        let lift = |a: f64| f.cycle_using(omega, a, phi, None).mean.lift;
        let x = [0.05, 0.15, -0.05, 0.25];
        let c = solve::cubic_through(x, x.map(lift));
        assert!(c[3].abs() > 1e-4, "not a cubic: {c:?}");
        for a in [-0.3, 0.4, 0.6] {
            let cubic = c[0] + a * (c[1] + a * (c[2] + a * c[3]));
            assert!(
                (cubic - lift(a)).abs() < 1e-12 * lift(a).abs(),
                "{a}: {cubic} {}",
                lift(a)
            );
        }
    }

    #[test]
    fn free_corrected_trims_take_the_smallest_amplitude() {
        // The trim is the smallest Φ that gives the thrust, where ⟨T⟩ rises
        // with Φ. The body's response changes the free trim's Φ from the
        // tethered one by a few percent at most (4.0 % at 5.95 m/s, the
        // slowest trim here; 2.3 % at 6 m/s with the strip lag; allowed
        // 6 %), while a root past the largest thrust lay 28–39 % higher
        // (with the strip lag): the rock pigeon preset's free trims at
        // 6.0–6.1 m/s took that root until the joint solve and the secant
        // checked the slope.
        let p = crate::presets::find("rock_pigeon").unwrap();
        let bird = Bird::paper(p.mass_kg, p.wing_span_m, p.wing_area_m2);
        let stroke = Stroke {
            frequency_hz: p.frequency_hz(),
            ..stroke(0.5)
        };
        let flight = |mode| {
            Flight::new(bird, stroke, 1.225, mode)
                .unwrap()
                .with_model(Model::Corrected(Corrections::ALL))
                .unwrap()
        };
        let (free, tethered) = (flight(Mode::Free), flight(Mode::Tethered));
        let mut compared = 0;
        for k in 0..40 {
            let v = 5.9 + 0.05 * k as f64;
            if let (Ok(f), Ok(t)) = (free.trim(v, 0.0), tethered.trim(v, 0.0)) {
                compared += 1;
                let rel = f.flap_amplitude / t.flap_amplitude - 1.0;
                assert!(
                    rel.abs() < 0.06,
                    "v={v}: Φ {} free, {} tethered",
                    f.flap_amplitude,
                    t.flap_amplitude
                );
            }
        }
        assert!(compared >= 35, "{compared}");
    }

    #[test]
    fn slow_corrected_trims_say_the_lift_is_short() {
        // Below the corrected pigeon's slowest trim (3.5–5 m/s) the lift
        // is out of the corrected wing's reach at the amplitudes the
        // thrust needs: the verdict is the lift (or, in free flight at a
        // few speeds, the amplitude), never "no thrust", which would tell
        // the user to lower a twist ratio that is already 0 (the wing
        // makes thrust: c_T > 0).
        for mode in [Mode::Tethered, Mode::Free] {
            let f = corrected_pigeon(0.0, mode);
            assert!(f.tethered.thrust > 0.0);
            let mut lift = 0;
            for k in 0..16 {
                let v = 3.5 + 0.1 * k as f64;
                match f.trim(v, 0.0) {
                    Err(NoTrim::Lift) => lift += 1,
                    Err(NoTrim::Amplitude(_)) => {}
                    other => panic!("{mode:?} v={v}: {other:?}"),
                }
            }
            assert!(lift >= 12, "{mode:?}: {lift} of 16 say the lift");
        }
    }

    #[test]
    fn free_corrected_trim_balances_lift_and_thrust() {
        // The free trim's mean lift and thrust, recomputed by the general
        // analysis of the flown kinematics (the body's response included),
        // are the requirements at every speed of 3–15 m/s that trims: the
        // root angle's secant stops at steps below 1e-13 and Φ's below
        // 1e-12·Φ, so the residuals are rounding (allowed 1e-9 relative).
        // The lift is a cubic in ᾱ_g0 (the third-order angle terms), so a
        // linear solve would miss it by 1.4–2.5 % at 8–15 m/s.
        let mut lift_capped = false;
        for kappa in [0.0, 0.5] {
            let f = corrected_pigeon(kappa, Mode::Free);
            let mut trimmed = 0;
            for k in 0..25 {
                let v = 3.0 + 0.5 * k as f64;
                let t = match f.trim(v, 0.0) {
                    Ok(t) => t,
                    Err(e) => {
                        lift_capped |= e == NoTrim::Lift;
                        continue;
                    }
                };
                trimmed += 1;
                let kin = f.flown(t.omega, t.root_angle, t.flap_amplitude);
                let c = corrections::analyse(&f.wing, &kin, f.model);
                let (lift, thrust) = f.requirements(v, 0.0);
                for (x, y, name) in [
                    (c.mean.lift, lift, "lift"),
                    (c.mean.thrust, thrust, "thrust"),
                ] {
                    assert!(
                        (x / y - 1.0).abs() < 1e-9,
                        "κ={kappa} v={v}: {name} {x} vs {y}"
                    );
                }
            }
            assert!(trimmed >= 15, "κ={kappa}: {trimmed} trims");
        }
        // Slow enough, no root angle gives the lift (the cubic's largest
        // value is below it): said so, not a trim with the wrong lift.
        // Below about 5 m/s the search meets the limits in an order that
        // rounding can change (the lift at some Φ on the way, or the
        // thrust at Φ = π), so the verdict is looked for on a fine grid of
        // those speeds too.
        let f = corrected_pigeon(0.0, Mode::Free);
        lift_capped |= (0..20).any(|k| f.trim(4.0 + 0.05 * k as f64, 0.0) == Err(NoTrim::Lift));
        assert!(lift_capped);
        assert!(NoTrim::Lift.explain(4.5, 0.0).contains("fly faster"));
    }
}
