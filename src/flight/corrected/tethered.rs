//! The corrected model's tethered trim by its closed-form means
//! (`corrections::tethered`).

use super::bracket::{bracketed_amplitude, checked_root_angle, search_step, snapped, Hint};
use super::{TrimStart, WARM_STEP};
use crate::corrections;
use crate::flight::trim::NoTrim;
use crate::flight::Flight;
use crate::wingbeat;

impl Flight {
    /// Tethered trim of the corrected model by its closed-form means
    /// (`corrections::tethered`): ᾱ_g0 exactly from the lift at each Φ, Φ
    /// by the secant method from the quasi-steady closed form's amplitude
    /// (the same wing without the amplitude and frequency corrections), or
    /// along a grid from the last trims (`warm`, which it updates), at speed
    /// v [m/s] for the mean lift and thrust [ρSv²]; next to a fold whose
    /// top is known (`TrimStart::Fold`), by the bracket alone.
    pub(in crate::flight) fn trim_tethered_corrected(
        &self,
        ev: &corrections::tethered::Tethered,
        v: f64,
        alpha0: f64,
        (lift, thrust): (f64, f64),
        warm: Option<&mut Option<TrimStart>>,
    ) -> Result<(f64, f64, corrections::tethered::Means), NoTrim> {
        let omega = self.omega(v);
        let p0 = self.quasi_steady_amplitude(omega, alpha0, thrust)?;
        let guess = std::cell::Cell::new(alpha0);
        let at = |phi: f64| {
            let amp = ev.amplitude(phi);
            let a = ev.root_angle_with(lift, guess.get(), &amp);
            if a.is_nan() {
                // No root angle gives the lift at this Φ: no means either
                // (NaN, as the means at a NaN angle would be), and the next
                // root angle from the caller's start.
                let nan = f64::NAN;
                let m = corrections::tethered::Means {
                    lift: nan,
                    thrust: nan,
                    power: nan,
                    glide_thrust: nan,
                };
                return (a, m, nan);
            }
            guess.set(a);
            let m = ev.means_with(a, &amp);
            (a, m, m.thrust - thrust)
        };
        // The secant on Φ² (the thrust excess is linear in Φ² but for the
        // corrections' terms of higher order, so a few steps) from (x0, f0)
        // and x1, Muller's steps from the third point (`search_step`); None
        // if it leaves [0, π²], stalls, or meets a secant along which the
        // thrust does not rise (past a largest thrust, where the bracket
        // decides). Converged at a step in Φ² below 2e-13·Φ² (in Φ below
        // 1e-13·Φ) or an excess at rounding (`snapped`). With the root,
        // the slope of the last secant.
        let secant = |(mut x0, mut f0): (f64, f64), mut x1: f64| {
            let mut before = None;
            for _ in 0..SECANT_STEPS {
                let phi = x1.sqrt();
                let (a, m, f1) = at(phi);
                let step = search_step(before, (x0, f0), (x1, f1))?;
                let slope = (f1 - f0) / (x1 - x0);
                if !(step.is_finite() && slope > 0.0) {
                    return None;
                }
                if step.abs() <= 2e-13 * x1.max(1e-6) || snapped(f1, (lift, thrust)) == 0.0 {
                    return Some((a, phi, m, slope));
                }
                before = Some((x0, f0));
                (x0, f0) = (x1, f1);
                x1 += step;
                if !(0.0..=wingbeat::FLAP_AMPLITUDE_MAX.powi(2)).contains(&x1) {
                    return None;
                }
            }
            None
        };
        let last = match warm.as_deref().copied() {
            Some(Some(TrimStart::Tethered { ratio, slope })) => Some((ratio, slope)),
            // Next to a fold whose top is known: the bracket alone.
            Some(Some(TrimStart::Fold { top })) => {
                let phi = bracketed_amplitude(|phi| at(phi).2, p0, Some(Hint::Top(top)))?;
                let (a, m, _) = at(phi);
                checked_root_angle(a)?;
                return Ok((a, phi, m));
            }
            _ => None,
        };
        let keep = |warm: Option<&mut Option<TrimStart>>, phi: f64, slope: f64| {
            if let Some(w) = warm {
                let mut ratio = last.map_or_else(Default::default, |(r, _)| r);
                ratio.push(v, phi / p0);
                *w = Some(TrimStart::Tethered {
                    ratio,
                    slope: slope / (omega * omega),
                });
            }
        };
        // Along a grid: from the last trims' ratio to the quasi-steady
        // amplitude, extrapolated, the first step by the last slope; kept
        // where Φ moved by at most WARM_STEP from that prediction (the
        // secant's thrust rises, so this is the same trim continued, not
        // another root).
        if let Some((Some(ratio), slope)) = last.map(|(r, s)| (r.predict(v), s)) {
            let x0 = (ratio * p0).powi(2);
            let (_, _, f0) = at(x0.sqrt());
            let x1 = x0 - f0 / (slope * omega * omega);
            let found = secant((x0, f0), x1)
                .filter(|&(_, phi, _, _)| (phi / (ratio * p0) - 1.0).abs() <= WARM_STEP);
            if let Some((a, phi, m, s)) = found {
                if checked_root_angle(a).is_ok() {
                    keep(warm, phi, s);
                    return Ok((a, phi, m));
                }
            }
            guess.set(alpha0);
        }
        // From the quasi-steady estimate; if the secant fails, a bracket
        // and the Illinois method.
        let (x0, x1) = (p0 * p0, p0 * p0 * (1.0 + 2e-3) + 1e-18);
        let (_, _, f0) = at(p0);
        if let Some((a, phi, m, s)) = secant((x0, f0), x1) {
            checked_root_angle(a)?;
            keep(warm, phi, s);
            return Ok((a, phi, m));
        }
        if let Some(w) = warm {
            *w = None;
        }
        guess.set(alpha0);
        let phi = bracketed_amplitude(|phi| at(phi).2, p0, None)?;
        let (a, m, _) = at(phi);
        checked_root_angle(a)?;
        Ok((a, phi, m))
    }
}

/// Secant steps of the corrected tethered trim before it falls back to a
/// bracket.
const SECANT_STEPS: usize = 12;
