//! The corrected model's trims: by cycle analyses (free flight) and by
//! the tethered closed-form means (`corrections::tethered`).

use super::trim::{amplitude_for, NoTrim};
use super::Flight;
use crate::corrections;
use crate::wingbeat;

impl Flight {
    /// Trim by cycle analyses: free flight, or a model whose means are not
    /// the paper's quadratic forms (the corrected model). Returns ᾱ_g0, Φ
    /// and the trimmed cycle.
    ///
    /// ⟨T⟩ is fitted as a quadratic in Φ from three cycles (exact for the
    /// paper's model, where it is quadratic). For the corrected model the
    /// mean lift also depends on Φ (the flap tilts it, by about Φ²/4) and
    /// ⟨T⟩ is quadratic only to leading order: ᾱ_g0 is then solved exactly
    /// at each Φ (the lift is linear in it) and Φ by the secant method from
    /// the fit's root.
    pub(super) fn trim_general(
        &self,
        omega: f64,
        alpha0: f64,
        lift: f64,
        thrust: f64,
    ) -> Result<(f64, f64, wingbeat::Cycle), NoTrim> {
        // The model's set-up at ω (the shed wake's lag matrices), shared by
        // every cycle of the trim.
        let setup = corrections::setup(&self.wing, omega, self.model);
        let cycle = |a: f64, phi: f64| self.cycle_using(omega, a, phi, setup.as_ref());
        let t0 = cycle(alpha0, 0.0).mean.thrust;
        let tp = cycle(alpha0, 1.0).mean.thrust;
        let tm = cycle(alpha0, -1.0).mean.thrust;
        let phi = amplitude_for((0.5 * (tp + tm) - t0, 0.5 * (tp - tm), t0 - thrust))?;
        if self.model.is_quadratic() {
            return Ok((alpha0, phi, cycle(alpha0, phi)));
        }
        // At fixed Φ the mean lift is exactly linear in ᾱ_g0 (α0 enters the
        // load vector linearly and the weight cos ϕ does not depend on it):
        // two cycles give the ᾱ_g0 of the required lift, a third its thrust.
        // The two lifts by the lift alone, and one weight cos ϕ(t) for the
        // three cycles (the flap signal does not depend on ᾱ_g0).
        let at = |phi: f64| -> (f64, wingbeat::Cycle) {
            let kin = |a: f64| self.flown(omega, a, phi);
            match &setup {
                Some(s) => {
                    let k0 = kin(alpha0);
                    let w = s.weight(&k0.flap_angle);
                    let l0 = s.lift_weighted(&k0, &w);
                    let l1 = s.lift_weighted(&kin(alpha0 + 1.0), &w);
                    let a0 = alpha0 + (lift - l0) / (l1 - l0);
                    (a0, s.analyse_weighted(&self.wing, &kin(a0), &w))
                }
                None => {
                    let l0 = cycle(alpha0, phi).mean.lift;
                    let l1 = cycle(alpha0 + 1.0, phi).mean.lift;
                    let a0 = alpha0 + (lift - l0) / (l1 - l0);
                    (a0, cycle(a0, phi))
                }
            }
        };
        // Secant on Φ from the quadratic fit's root (the thrust residual is
        // smooth and monotonic there); converged when the step is below
        // 1e-12·Φ. Where it does not converge (or leaves [0, π]), a bracket
        // and the Illinois method, as in the tethered corrected trim: a
        // trim that was not solved is never returned.
        let (mut p0, mut p1) = (phi, phi * (1.0 + 1e-3) + 1e-9);
        let (_, c) = at(p0);
        let mut f0 = c.mean.thrust - thrust;
        for _ in 0..ITERATIONS {
            let (a, c) = at(p1);
            let f1 = c.mean.thrust - thrust;
            let step = if f1 == f0 {
                0.0
            } else {
                -f1 * (p1 - p0) / (f1 - f0)
            };
            if !step.is_finite() {
                break;
            }
            (p0, f0) = (p1, f1);
            p1 += step;
            if !(0.0..=wingbeat::FLAP_AMPLITUDE_MAX).contains(&p1) {
                break;
            }
            if step.abs() <= 1e-12 * p1.max(1e-3) {
                return Ok((a, p0, c));
            }
        }
        let phi = bracketed_amplitude(|phi| at(phi).1.mean.thrust - thrust, phi)?;
        let (a, c) = at(phi);
        Ok((a, phi, c))
    }
}

impl Flight {
    /// Tethered trim of the corrected model by its closed-form means
    /// (`corrections::tethered`): ᾱ_g0 exactly from the lift at each Φ, Φ
    /// by the secant method from the quasi-steady closed form's amplitude
    /// (the same wing without the amplitude and frequency corrections).
    pub(super) fn trim_tethered_corrected(
        &self,
        ev: &corrections::tethered::Tethered,
        omega: f64,
        alpha0: f64,
        lift: f64,
        thrust: f64,
    ) -> Result<(f64, f64, corrections::tethered::Means), NoTrim> {
        if self.tethered.thrust.is_nan() || self.tethered.thrust <= 0.0 {
            return Err(NoTrim::NoThrust);
        }
        let rate2 = (thrust - self.glide_thrust(alpha0)) / self.tethered.thrust;
        if rate2.is_nan() || rate2 < 0.0 {
            return Err(NoTrim::SteeperThanGlide);
        }
        // The quasi-steady amplitude: the corrections raise it (the lag
        // costs thrust), so beyond π there is no trim either.
        let p0 = rate2.sqrt() / omega;
        if p0.is_nan() || p0 > wingbeat::FLAP_AMPLITUDE_MAX {
            return Err(NoTrim::Amplitude(p0));
        }
        let guess = std::cell::Cell::new(alpha0);
        let at = |phi: f64| {
            let amp = ev.amplitude(phi);
            let a = ev.root_angle_with(lift, guess.get(), &amp);
            guess.set(a);
            let m = ev.means_with(a, &amp);
            (a, m, m.thrust - thrust)
        };
        // The secant from the quasi-steady estimate (a few steps where the
        // corrections are small); if it leaves [0, π] or stalls, a bracket
        // and the Illinois method.
        let (mut x0, mut x1) = (p0, p0 * (1.0 + 1e-3) + 1e-9);
        let (_, _, mut f0) = at(x0);
        for _ in 0..SECANT_STEPS {
            let (a, m, f1) = at(x1);
            let step = if f1 == f0 {
                0.0
            } else {
                -f1 * (x1 - x0) / (f1 - f0)
            };
            if !step.is_finite() {
                break;
            }
            if step.abs() <= 1e-13 * x1.max(1e-3) {
                checked_root_angle(a)?;
                return Ok((a, x1, m));
            }
            (x0, f0) = (x1, f1);
            x1 += step;
            if !(0.0..=wingbeat::FLAP_AMPLITUDE_MAX).contains(&x1) {
                break;
            }
        }
        guess.set(alpha0);
        let phi = bracketed_amplitude(|phi| at(phi).2, p0)?;
        let (a, m, _) = at(phi);
        checked_root_angle(a)?;
        Ok((a, phi, m))
    }
}

/// The flap amplitude where the thrust excess (thrust minus thrust needed,
/// increasing with Φ) vanishes, by a bracket and the Illinois method: no
/// flapping must give too little thrust (else the descent is steeper than
/// the glide), and the bracket grows from `start` by half until the thrust
/// suffices (else the amplitude needed is beyond π).
fn bracketed_amplitude(mut excess: impl FnMut(f64) -> f64, start: f64) -> Result<f64, NoTrim> {
    if excess(0.0) >= 0.0 {
        return Err(NoTrim::SteeperThanGlide);
    }
    let (mut lo, mut hi) = (0.0, start.max(1e-6));
    loop {
        let f = excess(hi);
        if f.is_nan() {
            return Err(NoTrim::NoThrust);
        }
        if f >= 0.0 {
            break;
        }
        if hi >= wingbeat::FLAP_AMPLITUDE_MAX {
            return Err(NoTrim::Amplitude(hi));
        }
        lo = hi;
        hi = (1.5 * hi).min(wingbeat::FLAP_AMPLITUDE_MAX);
    }
    crate::solve::root(excess, lo, hi, 1e-13).ok_or(NoTrim::NoThrust)
}

/// The corrected trim's root angle, if within ±π/2 (the accepted range of
/// a root twist, `lifting_line::ANGLE_MAX`).
pub(super) fn checked_root_angle(a: f64) -> Result<f64, NoTrim> {
    if a.abs() <= crate::lifting_line::ANGLE_MAX {
        Ok(a)
    } else {
        Err(NoTrim::RootAngle(a))
    }
}

/// Secant steps of the corrected tethered trim before it falls back to a
/// bracket.
const SECANT_STEPS: usize = 12;

/// Largest number of secant steps of [`Flight::trim_general`].
const ITERATIONS: usize = 40;
