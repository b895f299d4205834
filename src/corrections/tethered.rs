//! The corrected model's cycle means for the tethered standard wingbeat,
//! for fast trims: the frequency-dependent set-up (the Theodorsen function
//! and the mode factors, `cycle::Core`) once per speed, then the means at
//! any (ᾱ_g0, Φ) from the wingbeat's signals without the full cycle
//! analysis (no moments, no side force, no largest section lift).
//!
//! `tests` checks every mean against `cycle::analyse_corrected`.

use super::cycle::{Core, Extra, Modes, TwistTerms};
use super::finite_amplitude::WeightForm;
use super::Corrections;
use crate::lifting_line::{var, Wing};
use crate::wingbeat::{Kinematics, Signal, Wingbeat};

/// The cycle means of one wing [ρSv², ρSv³].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Means {
    /// Mean lift [ρSv²].
    pub lift: f64,
    /// Mean thrust [ρSv²].
    pub thrust: f64,
    /// Mean power [ρSv³].
    pub power: f64,
    /// Thrust of the same wing gliding at the mean angles, T_glide [ρSv²].
    pub glide_thrust: f64,
}

/// The tethered wingbeat at one flap amplitude Φ, to share between the
/// evaluations at that Φ: the weight cos ϕ(t) (it depends on Φ and ϕ̄
/// alone), the kinematics at ᾱ_g0 = 0, the lift's cubic in ᾱ_g0 and the
/// parts of the third-order angle terms that do not depend on ᾱ_g0.
#[derive(Debug, Clone, Copy)]
pub struct Amplitude {
    phi: f64,
    weight: WeightForm,
    kin: Kinematics,
    lift: [f64; 4],
    /// The angle terms' parts without the root angle (None without the
    /// finite-amplitude correction).
    twist: Option<TwistTerms>,
    /// The pitch-rate terms (`pitch_rate::terms`; the root angle is
    /// constant, so they do not depend on ᾱ_g0), or None without them.
    pitch: Option<[Signal; 2]>,
}

/// The tethered standard wingbeat at one frequency, on one wing.
#[derive(Debug, Clone)]
pub struct Tethered {
    core: Core,
    finite_amplitude: bool,
    omega: f64,
    twist_ratio: f64,
    mean_twist_gradient: f64,
    mean_flap_angle: f64,
    /// Induced-drag form entries d00, d01, d11 [ρSv²].
    induced: (f64, f64, f64),
    /// Quasi-steady power per (1 − κ)q², q = Φω [ρSv³]: (A/2)·(16/π)·S2/2.
    power_qs: f64,
}

/// Newton steps of [`Tethered::root_angle`] at most.
const ROOT_STEPS: usize = 30;

impl Tethered {
    /// Set up on `wing` with its modes' constants `modes` for dimensionless
    /// frequency ω, twist ratio κ, mean twist gradient ᾱ1 [rad] and mean
    /// flap angle ϕ̄ [rad].
    pub fn new(
        wing: &Wing,
        modes: &Modes,
        c: Corrections,
        omega: f64,
        twist_ratio: f64,
        mean_twist_gradient: f64,
        mean_flap_angle: f64,
    ) -> Tethered {
        let d = &wing.forms().induced_drag.0;
        Tethered {
            core: Core::new(wing, modes, omega, c),
            finite_amplitude: c.finite_amplitude,
            omega,
            twist_ratio,
            mean_twist_gradient,
            mean_flap_angle,
            induced: (
                d[var::ALPHA0][var::ALPHA0],
                d[var::ALPHA0][var::ALPHA1],
                d[var::ALPHA1][var::ALPHA1],
            ),
            power_qs: 0.5 * wing.aspect_ratio() * 8.0 / std::f64::consts::PI * wing.sums().s2,
        }
    }

    fn beat(&self, a: f64, phi: f64) -> crate::wingbeat::Kinematics {
        Wingbeat {
            omega: self.omega,
            flap_amplitude: phi,
            twist_ratio: self.twist_ratio,
            mean_root_twist: a,
            mean_twist_gradient: self.mean_twist_gradient,
            mean_flap_angle: self.mean_flap_angle,
            ..Default::default()
        }
        .kinematics()
    }

    /// The mean lift of one wing [ρSv²] at root angle a [rad], Φ [rad].
    pub fn lift(&self, a: f64, phi: f64) -> f64 {
        let kin = self.beat(a, phi);
        self.lift_with(&kin, &self.core.weight(&kin.flap_angle))
    }

    fn lift_with(&self, kin: &Kinematics, w: &WeightForm) -> f64 {
        self.core
            .lift(&kin.load_signals(), w, &self.core.extra(kin))
    }

    /// The mean root angle ᾱ_g0 [rad] at which one wing's mean lift is
    /// `lift` [ρSv²] for flap amplitude Φ [rad], by the secant method from
    /// `guess` [rad] (the lift is linear in ᾱ_g0 but for the third-order
    /// angle terms, so two steps are exact without them).
    pub fn root_angle(&self, lift: f64, phi: f64, guess: f64) -> f64 {
        self.root_angle_with(lift, guess, &self.amplitude(phi))
    }

    /// The set-up at flap amplitude Φ [rad], to share between evaluations
    /// at one Φ.
    pub fn amplitude(&self, phi: f64) -> Amplitude {
        let kin = self.beat(0.0, phi);
        let weight = self.core.weight(&kin.flap_angle);
        let twist = self.finite_amplitude.then(|| TwistTerms::of(&kin));
        let pitch = self.core.pitch_terms(&kin);
        Amplitude {
            phi,
            weight,
            kin,
            lift: self
                .core
                .lift_cubic_with(&kin, &weight, twist.as_ref(), pitch.as_ref()),
            twist,
            pitch,
        }
    }

    /// The kinematics at root angle a of the set-up `amp`.
    fn kin_at(a: f64, amp: &Amplitude) -> Kinematics {
        Kinematics {
            root_twist: Signal::constant(a),
            ..amp.kin
        }
    }

    /// `finite_amplitude::exact_angle_terms` at root angle a (the same
    /// numbers: with g0 = a constant, each product with it is a scaling),
    /// or None without the finite-amplitude correction, with the pitch-rate
    /// terms of `amp`.
    fn extra_at(&self, a: f64, amp: &Amplitude) -> Extra {
        // With g0 = a: y⁰ −a³/6, y¹ −a²·α1/2, y² a·(−g1²/2 − g1·ϕ'), y³.
        let angle = amp.twist.map(|t| {
            let zero = Signal::default();
            [
                Signal::constant(-a * a * a / 6.0),
                amp.kin.alpha1().combine(-0.5 * a * a, &zero, 0.0),
                t.y2.combine(a, &zero, 0.0),
                t.y3,
            ]
        });
        Extra {
            angle,
            pitch: amp.pitch,
        }
    }

    /// [`Tethered::root_angle`] with the set-up of this Φ ([`cubic_root`]
    /// of the lift's cubic).
    pub fn root_angle_with(&self, lift: f64, guess: f64, amp: &Amplitude) -> f64 {
        cubic_root(amp.lift, lift, guess)
    }

    /// The cycle means at mean root angle a = ᾱ_g0 [rad] and flap
    /// amplitude Φ [rad].
    pub fn means(&self, a: f64, phi: f64) -> Means {
        self.means_with(a, &self.amplitude(phi))
    }

    /// [`Tethered::means`] with the set-up of this Φ.
    pub fn means_with(&self, a: f64, amp: &Amplitude) -> Means {
        let u = Self::kin_at(a, amp).load_signals();
        let p = self.core.parts(&u, &amp.weight, &self.extra_at(a, amp));
        // ⟨ϕ'·α1⟩ = (1 − κ)q²/2 of the quasi-steady power form.
        let q = amp.phi * self.omega;
        let power = self.power_qs * (1.0 - self.twist_ratio) * q * q + p.power_change;
        let (d00, d01, d11) = self.induced;
        let b = self.mean_twist_gradient;
        let glide = d00 * a * a + 2.0 * d01 * a * b + d11 * b * b;
        let scale = if self.finite_amplitude {
            self.mean_flap_angle.cos()
        } else {
            1.0
        };
        Means {
            lift: p.lift,
            thrust: power - p.drag,
            power,
            glide_thrust: -scale * glide,
        }
    }
}

/// The root angle a [rad] at which the mean lift ℓ0 + ℓ1·a + ℓ2·a² + ℓ3·a³
/// (`l` = [ℓ0, ℓ1, ℓ2, ℓ3], [ρSv²] per power of a) is `lift` [ρSv²]:
/// Newton's method from `guess` [rad]; where that fails (a step not
/// finite, no convergence, or a root beyond ±π/2), the root of
/// [`cubic_roots_in_range`] nearest `guess`; NaN if the cubic has no root
/// within ±π/2 (no root angle gives the lift: it is beyond the cubic's
/// reach).
pub fn cubic_root(l: [f64; 4], lift: f64, guess: f64) -> f64 {
    let mut x = guess;
    for _ in 0..ROOT_STEPS {
        let f = l[0] + x * (l[1] + x * (l[2] + x * l[3])) - lift;
        let df = l[1] + x * (2.0 * l[2] + 3.0 * x * l[3]);
        let step = -f / df;
        if !step.is_finite() {
            break;
        }
        x += step;
        if step.abs() <= 1e-15 * (1.0 + x.abs()) {
            if x.abs() <= crate::lifting_line::ANGLE_MAX {
                return x;
            }
            break;
        }
    }
    cubic_roots_in_range(l, lift)
        .into_iter()
        .flatten()
        .min_by(|x, y| (x - guess).abs().total_cmp(&(y - guess).abs()))
        .unwrap_or(f64::NAN)
}

/// The roots a [rad] within ±π/2 (`lifting_line::ANGLE_MAX`) of
/// ℓ0 + ℓ1·a + ℓ2·a² + ℓ3·a³ = `lift` (as in [`cubic_root`]), in
/// increasing order: the range split at the cubic's stationary points
/// (the roots of its derivative, by the quadratic formula in its
/// cancellation-free form), on each piece of which it is monotone, and the
/// root of each piece whose ends bracket one (the Illinois method, to
/// 1e-15). Every root is found, two next to an extremum too. A root the
/// pieces share (at a stationary point) is given once.
pub fn cubic_roots_in_range(l: [f64; 4], lift: f64) -> [Option<f64>; 3] {
    let p = |x: f64| l[0] + x * (l[1] + x * (l[2] + x * l[3])) - lift;
    let m = crate::lifting_line::ANGLE_MAX;
    // p'(x) = 3ℓ3·x² + 2ℓ2·x + ℓ1: its real roots inside (−m, m).
    let (a, b, c) = (3.0 * l[3], 2.0 * l[2], l[1]);
    let mut stationary = [f64::NAN; 2];
    if a != 0.0 {
        let disc = b * b - 4.0 * a * c;
        if disc > 0.0 {
            let q = -0.5 * (b + b.signum() * disc.sqrt());
            stationary = [q / a, if q != 0.0 { c / q } else { f64::NAN }];
        }
    } else if b != 0.0 {
        stationary[0] = -c / b;
    }
    // −m, the stationary points inside in order, m.
    let mut ends = [-m, m, m, m];
    let (mut s0, mut s1) = (stationary[0], stationary[1]);
    if s1 < s0 {
        (s0, s1) = (s1, s0);
    }
    let mut n = 1;
    for s in [s0, s1] {
        if s.abs() < m {
            ends[n] = s;
            n += 1;
        }
    }
    ends[n] = m;
    let mut roots = [None; 3];
    let mut found = 0;
    for w in ends[..=n].windows(2) {
        if let Some(r) = crate::solve::root(p, w[0], w[1], 1e-15) {
            if found == 0 || roots[found - 1] != Some(r) {
                roots[found] = Some(r);
                found += 1;
            }
        }
    }
    roots
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::corrections::cycle::analyse_corrected;

    /// ℓ of k·(a − r0)(a − r1)(a − r2) + lift.
    fn cubic_with_roots(k: f64, r: [f64; 3], lift: f64) -> [f64; 4] {
        let [r0, r1, r2] = r;
        [
            lift - k * r0 * r1 * r2,
            k * (r0 * r1 + r0 * r2 + r1 * r2),
            -k * (r0 + r1 + r2),
            k,
        ]
    }

    #[test]
    fn cubic_roots_are_all_found() {
        // Three roots in range, in order, and the one nearest each guess
        // (to 1e-14: the Illinois method's 1e-15 and the coefficients'
        // rounding).
        let r = [-1.2, 0.1, 1.0];
        let l = cubic_with_roots(-0.7, r, 0.4);
        let found = cubic_roots_in_range(l, 0.4);
        for (x, want) in found.iter().zip(r) {
            assert!((x.unwrap() - want).abs() < 1e-14, "{found:?}");
        }
        for (guess, want) in [(-1.5, -1.2), (0.3, 0.1), (1.5, 1.0)] {
            assert!((cubic_root(l, 0.4, guess) - want).abs() < 1e-14);
        }
        // Two roots 2e-3 apart next to the minimum at 0.5, inside one cell
        // of a 64-cell scan of ±π/2 (0.049 wide), which sees no sign change
        // there: both found, to 1e-13 (the cubic's rounding, about 1e-15 of
        // its terms of about 10, over its slope there, 0.08).
        let close = cubic_with_roots(-1.0, [0.499, 0.501, 40.0], 0.0);
        let found = cubic_roots_in_range(close, 0.0);
        assert!((found[0].unwrap() - 0.499).abs() < 1e-13, "{found:?}");
        assert!((found[1].unwrap() - 0.501).abs() < 1e-13, "{found:?}");
        assert_eq!(found[2], None);
        // Newton's method from the minimum steps to the root at 40, beyond
        // ±π/2; the fallback finds the pair.
        let near = cubic_root(close, 0.0, 0.5);
        assert!(
            (near - 0.499).abs() < 1e-13 || (near - 0.501).abs() < 1e-13,
            "{near}"
        );
        // Beyond the cubic's reach on ±π/2 (its least value there is
        // about −4e-5, at 0.5): none, and NaN from any guess.
        assert_eq!(cubic_roots_in_range(close, -1.0), [None; 3]);
        assert!(cubic_root(close, -1.0, 0.5).is_nan());
        // A quadratic (ℓ3 = 0) with its two roots, and a line.
        let quadratic = [1.0, 0.0, -4.0, 0.0];
        let found = cubic_roots_in_range(quadratic, 0.0);
        assert!((found[0].unwrap() + 0.5).abs() < 1e-15 && (found[1].unwrap() - 0.5).abs() < 1e-15);
        assert_eq!(found[2], None);
        let line = cubic_roots_in_range([0.3, 2.0, 0.0, 0.0], 0.0);
        assert!((line[0].unwrap() + 0.15).abs() < 1e-15 && line[1].is_none());
        // A root at a stationary point (a²·(a − 1.4): the double root 0,
        // exact, ends two pieces) is given once; the simple root 1.4 to
        // the search's 1e-15.
        let found = cubic_roots_in_range([0.0, 0.0, -1.4, 1.0], 0.0);
        assert_eq!(found[0], Some(0.0), "{found:?}");
        assert!((found[1].unwrap() - 1.4).abs() < 1e-15, "{found:?}");
        assert_eq!(found[2], None);
    }
    use crate::wingbeat::Wingbeat;

    #[test]
    fn closed_form_means_match_the_general_analysis() {
        // The same formulas through the fast path (no full cycle analysis)
        // and the general one: agreement to rounding, 1e-11 relative.
        for c in [
            Corrections::ALL,
            Corrections {
                finite_chord: true,
                shed_wake: true,
                ..Corrections::NONE
            },
            Corrections {
                finite_amplitude: true,
                ..Corrections::NONE
            },
            Corrections::STRIP_LAG,
            Corrections {
                pitch_rate: true,
                ..Corrections::NONE
            },
        ] {
            let wing =
                crate::corrections::wing(7.0, crate::corrections::Model::Corrected(c)).unwrap();
            for (omega, phi, kappa, a1, mean_flap) in [
                (0.8, 0.35, 0.5, 0.0, 0.0),
                (1.5, 0.6, 0.9, -0.02, 0.1),
                (0.3, 0.2, 0.0, 0.03, -0.15),
            ] {
                let t = Tethered::new(&wing, &Modes::new(&wing), c, omega, kappa, a1, mean_flap);
                let a = 0.07;
                let kin = Wingbeat {
                    omega,
                    flap_amplitude: phi,
                    twist_ratio: kappa,
                    mean_root_twist: a,
                    mean_twist_gradient: a1,
                    mean_flap_angle: mean_flap,
                    ..Default::default()
                }
                .kinematics();
                let g = analyse_corrected(&wing, &kin, c);
                let m = t.means(a, phi);
                for (x, y, name) in [
                    (m.lift, g.mean.lift, "lift"),
                    (m.thrust, g.mean.thrust, "thrust"),
                    (m.power, g.mean.power, "power"),
                    (m.glide_thrust, g.glide_thrust, "glide"),
                ] {
                    assert!(
                        (x - y).abs() <= 1e-11 * y.abs().max(1e-6),
                        "{c:?} ω = {omega}: {name} {x} vs {y}"
                    );
                }
                // The root angle inverts the lift.
                let back = t.root_angle(m.lift, phi, 0.5 * a);
                assert!((back - a).abs() < 1e-12, "{back}");
            }
        }
    }
}
