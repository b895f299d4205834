//! The free-flight cycle at one speed and mean state, in closed form in the
//! flap amplitude Φ.
//!
//! The body's heave and pitch respond linearly to the harmonic part of the
//! wingbeat about its mean state ([`crate::free_flight`]), so the harmonic
//! load vector is U = Φ·V_f + V_s: V_f per unit flap amplitude and V_s from
//! the sweep, each with the body's response included, from one 2×2 system
//! set up once. Every cycle mean is then an exact quadratic in Φ,
//! ⟨Q⟩ = Q(ū) + ½Re(Uᴴ·Q·U) = Q(ū) + q_ss + 2Φ·q_fs + Φ²·q_ff,
//! so a free trim costs one response and a few quadratic forms, where a
//! general cycle analysis per trial amplitude cost four of each.

use super::Flight;
use crate::free_flight::{BodyResponse, C};
use crate::lifting_line::{var, LoadVector, QuadForm};
use crate::wingbeat::{self, MaxAlpha, Signal};

/// Q·a for a real form Q and complex a.
fn times(q: &QuadForm, a: &[C; var::LEN]) -> [C; var::LEN] {
    let mut out = [C::default(); var::LEN];
    for (o, row) in out.iter_mut().zip(&q.0) {
        let (mut re, mut im) = (0.0, 0.0);
        for (&c, x) in row.iter().zip(a) {
            re += c * x.0;
            im += c * x.1;
        }
        *o = C(re, im);
    }
    out
}

/// ½Re(aᴴ·b): with b = Q·c, the cycle mean of the product of two first
/// harmonics a, c through a symmetric real form Q.
fn half_re(a: &[C; var::LEN], b: &[C; var::LEN]) -> f64 {
    0.5 * a
        .iter()
        .zip(b)
        .map(|(x, y)| x.0 * y.0 + x.1 * y.1)
        .sum::<f64>()
}

/// The free-flight cycle of a [`Flight`] at one frequency and mean α0.
#[derive(Debug, Clone, Copy)]
pub(super) struct FreeCycle {
    /// The mean load vector ū.
    mean: LoadVector,
    /// Harmonic load vector per unit flap amplitude, response included.
    per_flap: [C; var::LEN],
    /// Harmonic load vector of the sweep, response included.
    rest: [C; var::LEN],
}

/// Coefficients (c2, c1, c0) of a cycle mean c2·Φ² + c1·Φ + c0.
pub(super) type Quadratic = (f64, f64, f64);

impl FreeCycle {
    /// The cycle at frequency ω and mean α0 [rad].
    pub(super) fn new(f: &Flight, omega: f64, alpha0: f64) -> FreeCycle {
        let flap = f.wingbeat(omega, alpha0, 1.0);
        let unit_flap = wingbeat::Wingbeat {
            sweep_amplitude: 0.0,
            ..flap
        }
        .kinematics()
        .load_signals();
        let base_f: [C; var::LEN] = std::array::from_fn(|i| C::of(&unit_flap[i]));
        // The mean and the sweep's forcing from the wingbeat at Φ = 0;
        // without a sweep it has no harmonics and its mean is the unit
        // flap's (the flap's harmonics have no mean): the same numbers,
        // without its kinematics.
        let (mean, base_s): (LoadVector, Option<[C; var::LEN]>) = if flap.sweep_amplitude == 0.0 {
            (std::array::from_fn(|i| unit_flap[i].mean), None)
        } else {
            let sweep = f.wingbeat(omega, alpha0, 0.0).kinematics().load_signals();
            (
                std::array::from_fn(|i| sweep[i].mean),
                Some(std::array::from_fn(|i| C::of(&sweep[i]))),
            )
        };
        let zero = [C::default(); var::LEN];
        if omega <= 0.0 {
            return FreeCycle {
                mean,
                per_flap: base_f,
                rest: base_s.unwrap_or(zero),
            };
        }
        let body = BodyResponse::new(&f.wing, &f.body(), omega, &mean);
        let (per_flap, rest) = match base_s {
            None => {
                let [rf] = body.to([&base_f]);
                (body.with_response(&base_f, rf), zero)
            }
            Some(base_s) => {
                let [rf, rs] = body.to([&base_f, &base_s]);
                (
                    body.with_response(&base_f, rf),
                    body.with_response(&base_s, rs),
                )
            }
        };
        FreeCycle {
            mean,
            per_flap,
            rest,
        }
    }

    /// The cycle mean of the load `q` as a quadratic in Φ.
    pub(super) fn quadratic(&self, q: &QuadForm) -> Quadratic {
        let qf = times(q, &self.per_flap);
        if self.rest.iter().all(|x| x.0 == 0.0 && x.1 == 0.0) {
            // No sweep: the terms of the sweep's forcing are zeros (the
            // same numbers, without the second product).
            return (half_re(&self.per_flap, &qf), 0.0, q.eval(&self.mean));
        }
        let qs = times(q, &self.rest);
        (
            half_re(&self.per_flap, &qf),
            2.0 * half_re(&self.per_flap, &qs),
            q.eval(&self.mean) + half_re(&self.rest, &qs),
        )
    }

    /// The signal of load-vector entry `i` at flap amplitude Φ.
    fn signal(&self, i: usize, phi: f64) -> Signal {
        let mut s = self.per_flap[i].scale(phi).add(self.rest[i]).signal();
        s.mean = self.mean[i];
        s
    }

    /// Largest section |c_l| and the largest |α0| and |α1| at amplitude Φ.
    pub(super) fn extremes(&self, f: &Flight, phi: f64) -> (f64, MaxAlpha) {
        let (a0, a1) = (self.signal(var::ALPHA0, phi), self.signal(var::ALPHA1, phi));
        (
            wingbeat::max_section_lift(&f.wing, &a0, &a1),
            MaxAlpha {
                alpha0: a0.max_abs(),
                alpha1: a1.max_abs(),
            },
        )
    }

    /// Thrust of the same wing at the same mean angles without flapping,
    /// T_glide = −D_i(ᾱ0, ᾱ1) [ρSv²], as [`wingbeat::analyse`] has it.
    pub(super) fn glide_thrust(&self, f: &Flight) -> f64 {
        let mut glide: LoadVector = [0.0; var::LEN];
        glide[var::ONE] = 1.0;
        glide[var::ALPHA0] = self.mean[var::ALPHA0];
        glide[var::ALPHA1] = self.mean[var::ALPHA1];
        f.wing.forms().thrust.eval(&glide)
    }
}

/// c2·Φ² + c1·Φ + c0.
pub(super) fn at((c2, c1, c0): Quadratic, phi: f64) -> f64 {
    (c2 * phi + c1) * phi + c0
}

/// The mean of a quadratic form over load vectors ū + α0·e_α0 as a
/// quadratic in α0 [(α0², α0, 1) coefficients], for `base` with its α0
/// entry zero.
fn in_alpha0(q: &QuadForm, base: &LoadVector) -> Quadratic {
    let row = &q.0[var::ALPHA0];
    let cross: f64 = row.iter().zip(base).map(|(m, u)| m * u).sum();
    (row[var::ALPHA0], 2.0 * cross, q.eval(base))
}

/// The free cycle at one speed with the body's response held at one mean
/// α0: thrust, power and the largest section lift as functions of the
/// mean α0 and of Φ, exact in the mean state (where α0 enters the loads'
/// quadratic forms) and frozen in the harmonic parts (which depend on α0
/// only through the body's response, and weakly). At the α0 it was built
/// for it gives exactly what [`FreeCycle`] gives; the free climb iterates
/// it to that fixed point.
#[derive(Debug, Clone, Copy)]
pub(super) struct Frozen {
    /// Harmonic parts of ⟨T⟩ and ⟨P⟩: (Φ², Φ, 1) coefficients.
    thrust: Quadratic,
    power: Quadratic,
    /// ⟨T⟩ and ⟨P⟩ of the mean state as quadratics in α0.
    mean_thrust: Quadratic,
    mean_power: Quadratic,
    /// Mean α1 [rad].
    alpha1: f64,
    /// Harmonic α0 and α1 per unit Φ and of the sweep.
    flap: (C, C),
    rest: (C, C),
}

impl Frozen {
    /// Freeze the cycle `c`.
    pub(super) fn new(f: &Flight, c: &FreeCycle) -> Frozen {
        let forms = f.wing.forms();
        let mut base = c.mean;
        base[var::ALPHA0] = 0.0;
        let harmonic = |q: &QuadForm| {
            let (a, b, m) = c.quadratic(q);
            (a, b, m - q.eval(&c.mean))
        };
        Frozen {
            thrust: harmonic(&forms.thrust),
            power: harmonic(&forms.power),
            mean_thrust: in_alpha0(&forms.thrust, &base),
            mean_power: in_alpha0(&forms.power, &base),
            alpha1: c.mean[var::ALPHA1],
            flap: (c.per_flap[var::ALPHA0], c.per_flap[var::ALPHA1]),
            rest: (c.rest[var::ALPHA0], c.rest[var::ALPHA1]),
        }
    }

    /// ⟨T⟩ at mean α0 as a quadratic in Φ.
    pub(super) fn thrust(&self, alpha0: f64) -> Quadratic {
        let (a, b, c) = self.thrust;
        (a, b, c + at(self.mean_thrust, alpha0))
    }

    /// ⟨P⟩ at mean α0 and amplitude Φ [ρSv³].
    pub(super) fn power(&self, alpha0: f64, phi: f64) -> f64 {
        at(self.power, phi) + at(self.mean_power, alpha0)
    }

    /// Largest section |c_l| at mean α0 and amplitude Φ: |mean| plus the
    /// amplitude of the first harmonic, at the root or the tip.
    pub(super) fn max_section_lift(&self, f: &Flight, alpha0: f64, phi: f64) -> f64 {
        let sl = f.tethered.section_lift;
        let at_c1 = |c1: f64| {
            let h = |(a0, a1): (C, C)| a0.scale(sl.per_alpha0).add(a1.scale(c1));
            let swing = h(self.flap).scale(phi).add(h(self.rest));
            (sl.per_alpha0 * alpha0 + c1 * self.alpha1).abs()
                + (swing.0 * swing.0 + swing.1 * swing.1).sqrt()
        };
        at_c1(sl.per_alpha1_root).max(at_c1(sl.per_alpha1_tip))
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::{pigeon, stroke};
    use super::*;
    use crate::flight::{Bird, Mode, Stroke};

    #[test]
    fn a_fixed_response_serves_every_root_angle_and_amplitude() {
        // `Flight::fixed_response`, built once at ω, must give the flown
        // kinematics that the system built about each wingbeat's own mean
        // gives, at other root angles and amplitudes: to rounding (1e-15
        // of the largest entry), and only where the response is fixed (with
        // a sweep there is no fixed system).
        // The root aft of the centre of mass, so that the body pitches too.
        let bird = Bird {
            root_aft_m: 0.01,
            ..pigeon()
        };
        let f = Flight::new(bird, stroke(0.5), 1.225, Mode::Free).unwrap();
        let omega = 1.3;
        let system = f.fixed_response(omega).expect("no sweep, root level");
        for (a, phi) in [(0.0, 0.3), (0.12, 0.8), (-0.05, 1.4)] {
            let (x, y) = (
                f.flown(omega, a, phi),
                f.flown_using(omega, a, phi, Some(&system)),
            );
            for (s, t) in [(x.pitch, y.pitch), (x.heave_rate, y.heave_rate)] {
                let diff = [s.mean - t.mean, s.cos[0] - t.cos[0], s.sin[0] - t.sin[0]];
                let size = s.cos[0].abs().max(s.sin[0].abs());
                assert!(size > 1e-4, "no response to check: {s:?}");
                assert!(diff.iter().all(|d| d.abs() <= 1e-15 * size), "{diff:?}");
            }
        }
        let swept = Stroke {
            sweep_amplitude: 0.1,
            ..stroke(0.5)
        };
        let g = Flight::new(bird, swept, 1.225, Mode::Free).unwrap();
        assert!(g.fixed_response(omega).is_none());
        let tethered = Flight::new(pigeon(), stroke(0.5), 1.225, Mode::Tethered).unwrap();
        assert!(tethered.fixed_response(omega).is_none());
    }

    #[test]
    fn frozen_cycle_is_exact_without_sweep_or_a_raised_root() {
        // Frozen at one mean α0 and evaluated at another, against the cycle
        // built there: the same to round-off where the response does not
        // depend on α0 (no sweep, root level with the centre of mass), and
        // measurably not with either (so the climb iterates there).
        for (sweep, above, exact) in [(0.0, 0.0, true), (0.1, 0.0, false), (0.0, 0.01, false)] {
            let b = Bird {
                root_aft_m: 0.01,
                root_above_m: above,
                ..pigeon()
            };
            let s = Stroke {
                sweep_amplitude: sweep,
                sweep_phase: 0.6,
                ..stroke(0.5)
            };
            let f = Flight::new(b, s, 1.225, Mode::Free).unwrap();
            let (omega, a, b0, phi) = (1.1, 0.1, 0.2, 0.4);
            let frozen = Frozen::new(&f, &FreeCycle::new(&f, omega, a));
            let there = FreeCycle::new(&f, omega, b0);
            let forms = f.wing.forms();
            let thrust = at(there.quadratic(&forms.thrust), phi);
            let power = at(there.quadratic(&forms.power), phi);
            let cl = there.extremes(&f, phi).0;
            let rel = [
                (at(frozen.thrust(b0), phi) - thrust) / thrust,
                (frozen.power(b0, phi) - power) / power,
                (frozen.max_section_lift(&f, b0, phi) - cl) / cl,
            ];
            let worst = rel.iter().fold(0.0f64, |m, r| m.max(r.abs()));
            if exact {
                assert!(worst < 1e-13, "{rel:?}");
            } else {
                assert!(worst > 1e-9, "sweep {sweep}, above {above}: {rel:?}");
            }
        }
    }
}
