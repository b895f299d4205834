//! Trim at one speed and climb angle, and its warnings.

use super::corrected::{checked_root_angle, TrimStart};
use super::corrected_climb::AtSpeed;
use super::free::{self, FreeCycle};
use super::{Flight, Mode};
use crate::corrections;
use crate::free_flight;
use crate::lifting_line::{var, SectionLift, Wing};
use crate::validity::{Warning, Warnings};
use crate::wingbeat::{self, MaxAlpha, Wingbeat};

mod no_trim;
pub use no_trim::NoTrim;

/// The largest thrust residual of a trim, relative to the lift and thrust
/// needed [-]: the trims iterate Φ to steps of 1e-12·Φ, far inside it.
const THRUST_TOL: f64 = 1e-8;

/// A trimmed flight state at one speed and climb angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trim {
    /// Airspeed v [m/s].
    pub speed: f64,
    /// Flight-path angle γ, positive climbing [rad].
    pub climb_angle: f64,
    /// Dimensionless frequency ω = 2πfs/v [-].
    pub omega: f64,
    /// Flap amplitude Φ [rad].
    pub flap_amplitude: f64,
    /// Mean root angle ᾱ_g0 [rad].
    pub root_angle: f64,
    /// Power required, both wings [W].
    pub power_required: f64,
    /// Largest section |c_l| over span and cycle [-].
    pub max_section_lift: f64,
    /// Propulsion efficiency η = (⟨T⟩ − T_glide)/⟨P⟩ [-]; None without flapping.
    pub efficiency: Option<f64>,
    /// Historical efficiency ⟨T⟩/⟨P⟩ [-]; None without flapping.
    pub efficiency_classic: Option<f64>,
    /// Drag other than induced: body and wing profile drag, with the
    /// lift-dependent profile term [N].
    pub drag: f64,
    /// Largest |α0| and |α1| over the cycle.
    pub max_alpha: MaxAlpha,
}

/// Coefficients of the tethered cycle means, fixed by A and the stroke,
/// all read off the general quadratic forms once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Tethered {
    /// ⟨T⟩ per unit (Φω)² [ρSv²].
    pub(super) thrust: f64,
    /// ⟨P⟩ per unit (Φω)² [ρSv³].
    pub(super) power: f64,
    /// Induced drag without flapping, D_i = d00·α0² + 2d01·α0α1 + d11·α1².
    pub(super) induced: (f64, f64, f64),
    /// Section lift per unit α0 (everywhere), per unit α1 at root and tip.
    pub(super) section_lift: SectionLift,
}

impl Tethered {
    /// Read the coefficients off the general forms: ⟨T⟩ and ⟨P⟩ of a unit
    /// flapping wingbeat (Φ = ω = 1, zero means) give c_T and c_P.
    pub(super) fn new(wing: &Wing, twist_ratio: f64) -> Tethered {
        let unit = Wingbeat {
            omega: 1.0,
            flap_amplitude: 1.0,
            twist_ratio,
            ..Default::default()
        };
        let c = wingbeat::analyse(wing, &unit.kinematics());
        let d = &wing.forms().induced_drag.0;
        Tethered {
            thrust: c.mean.thrust,
            power: c.mean.power,
            induced: (
                d[var::ALPHA0][var::ALPHA0],
                d[var::ALPHA0][var::ALPHA1],
                d[var::ALPHA1][var::ALPHA1],
            ),
            section_lift: wing.section_lift(),
        }
    }
}

impl Flight {
    /// Stability of the free body about the mean state of a trim (in
    /// tethered flight the same body, were it released).
    pub fn stability(&self, t: &Trim) -> free_flight::Stability {
        let kin = self
            .wingbeat(t.omega, t.root_angle, t.flap_amplitude)
            .kinematics();
        free_flight::stability(&self.wing, &self.body(), &kin)
    }

    /// Trim at speed v [m/s] and climb angle γ [rad], or why there is none.
    pub fn trim(&self, v: f64, gamma: f64) -> Result<Trim, NoTrim> {
        self.trim_using(v, gamma, None)
    }

    /// The corrected model's tethered closed form at speed v, to share
    /// between trims at one speed; None where the trim does not use it.
    pub(super) fn corrected_tethered(&self, v: f64) -> Option<corrections::tethered::Tethered> {
        (self.mode == Mode::Tethered && !self.model.is_quadratic()).then(|| {
            corrections::tethered::Tethered::new(
                &self.wing,
                &self.modes,
                self.model.corrections(),
                self.omega(v),
                self.stroke.twist_ratio,
                self.stroke.mean_twist_gradient,
                self.stroke.mean_flap_angle,
            )
        })
    }

    /// [`Flight::trim`] with the corrected model's set-up at this speed, if
    /// already built.
    pub(super) fn trim_using(
        &self,
        v: f64,
        gamma: f64,
        at: Option<&AtSpeed>,
    ) -> Result<Trim, NoTrim> {
        self.trim_warm(v, gamma, at, None)
    }

    /// [`Flight::trim_using`] started, in the corrected model, from the
    /// last trims along a grid (`warm`, which it updates), or next to a
    /// fold of ⟨T⟩(Φ) from its top (`TrimStart::Fold`).
    pub(super) fn trim_warm(
        &self,
        v: f64,
        gamma: f64,
        at: Option<&AtSpeed>,
        warm: Option<&mut Option<TrimStart>>,
    ) -> Result<Trim, NoTrim> {
        let (lift, thrust) = self.requirements(v, gamma);
        let mut alpha0 = self.mean_alpha0(lift);
        let omega = self.omega(v);
        let t_glide = self.glide_thrust(alpha0);
        let rho_sv3 = self.density * self.one_wing * v.powi(3);
        /// What each mode's cycle gives (thrust in ρSv², power in ρSv³,
        /// one wing).
        struct Cycle {
            phi: f64,
            thrust: f64,
            power: f64,
            max_section_lift: f64,
            efficiency: Option<f64>,
            efficiency_classic: Option<f64>,
            max_alpha: MaxAlpha,
        }
        let c = match self.mode {
            Mode::Tethered if self.tethered_closed_form() => {
                // ⟨T⟩ = T_glide + c_T·(Φω)², exactly (no cross terms between
                // the mean and the first harmonic).
                if self.tethered.thrust.is_nan() || self.tethered.thrust <= 0.0 {
                    return Err(NoTrim::NoThrust);
                }
                let rate2 = (thrust - t_glide) / self.tethered.thrust;
                if rate2.is_nan() || rate2 < 0.0 {
                    return Err(NoTrim::SteeperThanGlide);
                }
                let rate = rate2.sqrt();
                let phi = rate / omega;
                if phi.is_nan() || phi > wingbeat::FLAP_AMPLITUDE_MAX {
                    return Err(NoTrim::Amplitude(phi));
                }
                // α1 = ᾱ_g1 + (1−κ)ϕ' swings by ±(1−κ)Φω; α0 is constant, so
                // the largest |c_l| is |mean| + amplitude at root or tip.
                let a1_mean = self.stroke.mean_twist_gradient;
                let a1_amp = (1.0 - self.stroke.twist_ratio).abs() * rate;
                let power = self.tethered.power * rate2;
                let flapping = power > 0.0;
                Cycle {
                    phi,
                    thrust,
                    power,
                    max_section_lift: self.tethered.section_lift.largest(alpha0, a1_mean, a1_amp),
                    efficiency: flapping.then(|| self.tethered.thrust / self.tethered.power),
                    efficiency_classic: flapping.then(|| thrust / power),
                    max_alpha: MaxAlpha {
                        alpha0: alpha0.abs(),
                        alpha1: a1_mean.abs() + a1_amp,
                    },
                }
            }
            Mode::Tethered => {
                let built;
                let ev = match at.and_then(|a| a.tethered()) {
                    Some(e) => e,
                    None => {
                        built = self.corrected_tethered(v).ok_or(NoTrim::NoThrust)?;
                        &built
                    }
                };
                let (a0, phi, m) =
                    self.trim_tethered_corrected(ev, v, alpha0, (lift, thrust), warm)?;
                alpha0 = a0;
                let a1_mean = self.stroke.mean_twist_gradient;
                let a1_amp = (1.0 - self.stroke.twist_ratio).abs() * phi * omega;
                let flapping = m.power > 0.0;
                Cycle {
                    phi,
                    thrust: m.thrust,
                    power: m.power,
                    max_section_lift: self.tethered.section_lift.largest(a0, a1_mean, a1_amp),
                    efficiency: flapping.then(|| (m.thrust - m.glide_thrust) / m.power),
                    efficiency_classic: flapping.then(|| m.thrust / m.power),
                    max_alpha: MaxAlpha {
                        alpha0: a0.abs(),
                        alpha1: a1_mean.abs() + a1_amp,
                    },
                }
            }
            Mode::Free if !self.model.is_quadratic() => {
                // The corrected model: trims by its cycle analyses.
                let setup = at.and_then(|a| a.setup());
                let (a0, phi, c) = self
                    .trim_general(omega, alpha0, lift, thrust, setup, warm)
                    .map_err(|e| self.sweep_surplus(e, thrust))?;
                alpha0 = checked_root_angle(a0)?;
                Cycle {
                    phi,
                    thrust: c.mean.thrust,
                    power: c.mean.power,
                    max_section_lift: c.max_section_lift,
                    efficiency: c.efficiency,
                    efficiency_classic: c.efficiency_classic,
                    max_alpha: c.max_alpha,
                }
            }
            Mode::Free => {
                // ⟨T⟩ is exactly quadratic in Φ (super::free).
                let cycle = FreeCycle::new(self, omega, alpha0);
                let forms = self.wing.forms();
                let thrust_of = cycle.quadratic(&forms.thrust);
                let phi = amplitude_for((thrust_of.0, thrust_of.1, thrust_of.2 - thrust))
                    .map_err(|e| self.sweep_surplus(e, thrust))?;
                let power = free::at(cycle.quadratic(&forms.power), phi);
                let mean_thrust = free::at(thrust_of, phi);
                let (max_section_lift, max_alpha) = cycle.extremes(self, phi);
                let flapping = power > wingbeat::POWER_FLOOR;
                Cycle {
                    phi,
                    thrust: mean_thrust,
                    power,
                    max_section_lift,
                    efficiency: flapping.then(|| (mean_thrust - cycle.glide_thrust(self)) / power),
                    efficiency_classic: flapping.then(|| mean_thrust / power),
                    max_alpha,
                }
            }
        };
        // The trim's thrust meets the need: a corrected trim's bracket can
        // close in on a jump of ⟨T⟩(Φ) instead of a root, where the root
        // angle moves between branches of the lift's cubic (measured on a
        // randomised sweep of realistic birds: at Φ ≥ 1.9 rad).
        // (NaN fails too.)
        let met = (c.thrust - thrust).abs() <= THRUST_TOL * (thrust.abs() + lift.abs());
        if !met {
            return Err(NoTrim::Jump(c.phi));
        }
        // A trim that needs thrust must cost at least the thrust's work:
        // ⟨P⟩ ≥ ⟨T⟩ (both per ρSv^n of one wing, v folded in).
        let covered = c.power >= thrust;
        if thrust > 0.0 && c.phi > 0.0 && !covered {
            return Err(NoTrim::Energy(c.phi));
        }
        Ok(Trim {
            speed: v,
            climb_angle: gamma,
            omega,
            flap_amplitude: c.phi,
            root_angle: alpha0,
            power_required: 2.0 * c.power * rho_sv3,
            max_section_lift: c.max_section_lift,
            efficiency: c.efficiency,
            efficiency_classic: c.efficiency_classic,
            drag: self.drag(v, self.weight * gamma.cos()),
            max_alpha: c.max_alpha,
        })
    }
}

impl Flight {
    /// A free trim's "steeper than the glide" where the flight needs thrust
    /// `thrust` > 0 [ρSv²] and the wings sweep: a wing that neither flaps
    /// nor sweeps gives no thrust (its glide thrust is minus its induced
    /// drag), so the thrust at Φ = 0 beyond the need is the sweep's
    /// ([`NoTrim::SweepThrust`]); any other verdict unchanged.
    fn sweep_surplus(&self, why: NoTrim, thrust: f64) -> NoTrim {
        match why {
            NoTrim::SteeperThanGlide if thrust > 0.0 && self.stroke.sweep_amplitude != 0.0 => {
                NoTrim::SweepThrust
            }
            other => other,
        }
    }
}

/// The flap amplitude Φ ≥ 0 at which the thrust excess c2·Φ² + c1·Φ + c0
/// (thrust minus thrust needed) vanishes, or why there is none.
pub(super) fn amplitude_for((c2, c1, c0): free::Quadratic) -> Result<f64, NoTrim> {
    if c2.is_nan() || c2 <= 0.0 {
        return Err(NoTrim::NoThrust);
    }
    // No real root: less thrust is needed than any amplitude gives (a
    // descent steeper than the glide).
    let disc = c1 * c1 - 4.0 * c2 * c0;
    if disc.is_nan() || disc < 0.0 {
        return Err(NoTrim::SteeperThanGlide);
    }
    let phi = (-c1 + disc.sqrt()) / (2.0 * c2);
    if phi.is_nan() || phi < 0.0 {
        return Err(NoTrim::SteeperThanGlide);
    }
    if phi > wingbeat::FLAP_AMPLITUDE_MAX {
        return Err(NoTrim::Amplitude(phi));
    }
    Ok(phi)
}

/// Validity and limit warnings for one trimmed state.
pub fn trim_warnings(flight: &Flight, t: &Trim) -> Warnings {
    let mut w = Warnings::default();
    add_trim_warnings(flight, t, &mut w);
    w
}

/// [`trim_warnings`] appended to `w` (so that a loop over many speeds can
/// reuse one buffer).
pub fn add_trim_warnings(flight: &Flight, t: &Trim, w: &mut Warnings) {
    let (cmax, pa) = (
        flight.bird().max_lift_coefficient,
        flight.bird().power_available_w,
    );
    w.aspect_ratio(flight.wing().aspect_ratio())
        .omega(t.omega)
        .small_angles(&[
            ("flap amplitude Φ", t.flap_amplitude),
            ("flap-rate amplitude Φω", t.flap_amplitude * t.omega),
            ("mean root angle ᾱ_g0", t.root_angle),
            (
                "angle-of-attack gradient α1 (largest over the cycle)",
                t.max_alpha.alpha1,
            ),
            ("climb angle γ", t.climb_angle),
        ])
        .when(
            t.max_section_lift > cmax,
            Warning::Stall(t.max_section_lift, cmax),
        )
        .when(t.power_required > pa, Warning::Power(t.power_required, pa))
        .when(
            flight.mode() == Mode::Tethered && flight.stroke().sweep_amplitude != 0.0,
            Warning::TetheredSweep(flight.stroke().sweep_amplitude),
        );
    if flight.mode() == Mode::Free {
        let st = flight.stability(t);
        w.when(st.unstable(), Warning::Unstable(st.growth_per_beat));
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::{pigeon, stroke};
    use super::*;
    use crate::flight::{Bird, Stroke};

    #[test]
    fn trim_reproduces_lift_weight_and_thrust_drag() {
        // Feed the trimmed wingbeat back through the instantaneous model,
        // sampled over the cycle (exact for these harmonics at 64 samples).
        for mode in [Mode::Tethered, Mode::Free] {
            let f = Flight::new(
                pigeon(),
                Stroke {
                    mean_twist_gradient: -0.03,
                    ..stroke(0.4)
                },
                1.2,
                mode,
            )
            .unwrap();
            for (v, gamma) in [(8.0, 0.0), (14.0, 0.05), (20.0, -0.02)] {
                let t = f.trim(v, gamma).unwrap();
                let kin0 = f
                    .wingbeat(t.omega, t.root_angle, t.flap_amplitude)
                    .kinematics();
                let kin = match mode {
                    Mode::Tethered => kin0,
                    Mode::Free => free_flight::respond(f.wing(), &f.body(), &kin0).1,
                };
                let h = wingbeat::history(f.wing(), &kin, 64);
                let mean = |x: &Vec<f64>| x.iter().sum::<f64>() / x.len() as f64;
                let q = f.density * f.one_wing * v * v;
                let lift = 2.0 * mean(&h.loads.lift) * q;
                let thrust = 2.0 * mean(&h.loads.thrust) * q;
                let w = f.weight;
                assert!(
                    (lift - w * gamma.cos()).abs() < 1e-9 * w,
                    "{mode:?} v={v}: lift {lift} vs {}",
                    w * gamma.cos()
                );
                assert!(
                    (thrust - f.drag(v, lift) - w * gamma.sin()).abs() < 1e-9 * w,
                    "{mode:?} v={v}: thrust"
                );
                // Power required = (D + W sin γ + ⟨D_i⟩)·v, both wings.
                let di = 2.0 * mean(&h.loads.induced_drag) * q;
                let p = (f.drag(v, lift) + w * gamma.sin() + di) * v;
                assert!(
                    (t.power_required - p).abs() < 1e-9 * p,
                    "{mode:?} v={v}: power {} vs {p}",
                    t.power_required
                );
            }
        }
    }

    #[test]
    fn tethered_fast_path_matches_general_cycle() {
        // The tethered closed form against the general cycle machinery.
        let f = Flight::new(
            pigeon(),
            Stroke {
                mean_twist_gradient: 0.02,
                ..stroke(0.3)
            },
            1.1,
            Mode::Tethered,
        )
        .unwrap();
        let t = f.trim(11.0, 0.1).unwrap();
        let c = f.cycle(t.omega, t.root_angle, t.flap_amplitude);
        let rho_sv3 = f.density * f.one_wing * 11.0f64.powi(3);
        assert!((t.power_required - 2.0 * c.mean.power * rho_sv3).abs() < 1e-12 * t.power_required);
        assert!((t.max_section_lift - c.max_section_lift).abs() < 1e-12);
        assert!((t.efficiency.unwrap() - c.efficiency.unwrap()).abs() < 1e-12);
        assert!((t.efficiency_classic.unwrap() - c.efficiency_classic.unwrap()).abs() < 1e-12);
    }

    #[test]
    fn free_closed_form_matches_general_cycle() {
        // The free trim's quadratic in Φ against the general route: the
        // body response and a full cycle analysis of the trimmed wingbeat,
        // with sweep (which adds the Φ-linear thrust term) and without,
        // root off the centre of mass in both directions. Both are exact,
        // so they agree to round-off (1e-12 relative).
        for (sweep, aft, above) in [(0.0, 0.0, 0.0), (0.1, 0.01, 0.005), (0.05, -0.004, -0.01)] {
            let b = Bird {
                root_aft_m: aft,
                root_above_m: above,
                ..pigeon()
            };
            let s = Stroke {
                mean_twist_gradient: 0.02,
                sweep_amplitude: sweep,
                sweep_phase: 0.7,
                ..stroke(0.4)
            };
            let f = Flight::new(b, s, 1.1, Mode::Free).unwrap();
            for (v, gamma) in [(9.0, 0.0), (13.0, 0.08), (18.0, -0.03)] {
                let t = f.trim(v, gamma).unwrap();
                let c = f.cycle(t.omega, t.root_angle, t.flap_amplitude);
                let (lift, thrust) = f.requirements(v, gamma);
                let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1e-3);
                assert!(close(c.mean.thrust, thrust), "v={v}: thrust");
                assert!(close(c.mean.lift, lift), "v={v}: lift");
                let rho_sv3 = f.density * f.one_wing * v.powi(3);
                assert!(
                    close(t.power_required, 2.0 * c.mean.power * rho_sv3),
                    "v={v}: power"
                );
                assert!(close(t.max_section_lift, c.max_section_lift), "v={v}: c_l");
                assert!(
                    close(t.efficiency.unwrap(), c.efficiency.unwrap()),
                    "v={v}: η"
                );
                assert!(close(t.max_alpha.alpha0, c.max_alpha.alpha0), "v={v}: α0");
                assert!(close(t.max_alpha.alpha1, c.max_alpha.alpha1), "v={v}: α1");
            }
        }
    }

    #[test]
    fn free_flight_with_the_root_ahead_is_flagged_unstable() {
        // A root 1 cm ahead of the centre of mass diverges in pitch; 1 cm aft
        // and at the centre of mass do not (free_flight's own tests check
        // the growth rate against a time integration).
        for (aft, unstable) in [(-0.01, true), (0.0, false), (0.01, false)] {
            let b = Bird {
                root_aft_m: aft,
                ..pigeon()
            };
            let f = Flight::new(b, stroke(0.5), 1.225, Mode::Free).unwrap();
            let t = f.trim(12.0, 0.0).unwrap();
            let flagged = trim_warnings(&f, &t)
                .0
                .iter()
                .any(|w| matches!(w, Warning::Unstable(_)));
            assert_eq!(flagged, unstable, "root aft {aft} m");
        }
    }
}
