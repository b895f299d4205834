//! The corrected free trim's root angle at one flap amplitude: the mean
//! root angle that gives the lift, and the cycle (or its means) there.

use crate::corrections;
use crate::flight::Flight;
use crate::free_flight::BodyResponse;
use crate::solve;
use crate::wingbeat;

impl Flight {
    /// The root angle ᾱ_g0 [rad] at which the corrected model's mean lift
    /// is `lift` [ρSv²] with flap amplitude Φ [rad] (by
    /// [`Flight::free_root_angle`]), and the cycle there, with `setup` (the
    /// model's set-up at ω) and `system` (`Flight::fixed_response` at ω),
    /// starting from ᾱ_g0 = `alpha0` [rad]; NaN where no root angle gives
    /// the lift (the cycle is then at the last angle tried).
    pub(in crate::flight) fn free_at(
        &self,
        omega: f64,
        alpha0: f64,
        lift: f64,
        phi: f64,
        setup: &corrections::Setup,
        system: Option<&BodyResponse>,
    ) -> (f64, wingbeat::Cycle) {
        let r = self.free_root_angle(omega, alpha0, lift, phi, setup, system);
        let cycle = setup.analyse_weighted(&self.wing, &r.kin, &r.weight);
        (r.checked(cycle.mean.lift, lift), cycle)
    }

    /// [`Flight::free_at`] with the corrected means alone
    /// (lift, thrust, power, largest section lift; `Setup::means_weighted`,
    /// the same numbers): where the rest of the cycle is not needed.
    pub(in crate::flight) fn free_means_at(
        &self,
        omega: f64,
        alpha0: f64,
        lift: f64,
        phi: f64,
        setup: &corrections::Setup,
        system: Option<&BodyResponse>,
    ) -> (f64, corrections::CycleMeans) {
        let r = self.free_root_angle(omega, alpha0, lift, phi, setup, system);
        let m = setup.means_weighted(&self.wing, &r.kin, &r.weight);
        (r.checked(m.lift, lift), m)
    }

    /// The corrected model's root angle of [`Flight::free_at`]: the mean
    /// lift is a cubic in ᾱ_g0 (the third-order angle terms), exactly so
    /// where the body's response does not depend on ᾱ_g0: then the cubic's
    /// coefficients from the set-up (`Setup::lift_cubic`) and its root,
    /// otherwise the secant method on the lift alone; one weight cos ϕ(t)
    /// serves every cycle (the flap signal does not depend on ᾱ_g0).
    fn free_root_angle(
        &self,
        omega: f64,
        alpha0: f64,
        lift: f64,
        phi: f64,
        s: &corrections::Setup,
        system: Option<&BodyResponse>,
    ) -> FreeRoot {
        let kin = |a: f64| self.flown_using(omega, a, phi, system);
        let k0 = kin(alpha0);
        // Where the body's response does not depend on the mean root
        // angle, the flown kinematics at another angle are these with the
        // root twist shifted (no new response).
        let fixed = self.response_is_fixed();
        let kin = |a: f64| {
            if fixed {
                wingbeat::Kinematics {
                    root_twist: k0.root_twist.combine(
                        1.0,
                        &wingbeat::Signal::constant(1.0),
                        a - alpha0,
                    ),
                    ..k0
                }
            } else {
                kin(a)
            }
        };
        let w = s.weight(&k0.flap_angle);
        let (a1, k1, converged) = if fixed {
            // With the response fixed the lift is exactly a cubic in ᾱ_g0
            // (the linear drive and the third-order angle terms of g0 =
            // ᾱ_g0 + the root twist's harmonics): its coefficients about
            // ᾱ_g0 = 0 from the set-up (`Setup::lift_cubic`), its root by
            // `cubic_root` (Newton's method, the bracketed roots where that
            // fails).
            let l = s.lift_cubic(&kin(0.0), &w);
            let a = corrections::tethered::cubic_root(l, lift, alpha0);
            (a, kin(if a.is_nan() { alpha0 } else { a }), a.is_finite())
        } else {
            // The secant method on the lift alone, from `alpha0`, to steps
            // below 1e-13 (the lift's relative residual is then below
            // 1e-12).
            let residual = |k: &wingbeat::Kinematics| s.lift_weighted(k, &w) - lift;
            let (mut a0, mut a1) = (alpha0, alpha0 + 1e-3);
            let (mut f0, mut k1) = (residual(&k0), kin(a1));
            let mut converged = false;
            for _ in 0..LIFT_STEPS {
                let f1 = residual(&k1);
                let step = solve::secant_step((a0, f0), (a1, f1));
                if !step.is_finite() {
                    break;
                }
                if step.abs() <= 1e-13 * (1.0 + a1.abs()) {
                    converged = true;
                    break;
                }
                (a0, f0) = (a1, f1);
                a1 += step;
                k1 = kin(a1);
            }
            (a1, k1, converged)
        };
        FreeRoot {
            angle: a1,
            kin: k1,
            weight: w,
            converged,
        }
    }
}

/// The root angle of [`Flight::free_root_angle`] and the flown wingbeat
/// there.
struct FreeRoot {
    /// ᾱ_g0 [rad], the last one tried if not converged.
    angle: f64,
    /// The flown kinematics at `angle`.
    kin: wingbeat::Kinematics,
    /// The weight cos ϕ(t) of the flap signal (`Setup::weight`).
    weight: corrections::finite_amplitude::WeightForm,
    converged: bool,
}

impl FreeRoot {
    /// The root angle where it converged within ±π/2 and the cycle there
    /// has the lift `need` to 1e-9 (`lift` is the cycle's) [rad]; NaN
    /// where the lift is out of the cubic's reach (beyond its largest
    /// value, or a secant that wanders beyond ±π/2).
    fn checked(&self, lift: f64, need: f64) -> f64 {
        let in_range = self.angle.abs() <= crate::lifting_line::ANGLE_MAX;
        let balanced = (lift - need).abs() <= 1e-9 * need.abs();
        if self.converged && in_range && balanced {
            self.angle
        } else {
            f64::NAN
        }
    }
}

/// Secant steps of the corrected free trim's root angle at most.
const LIFT_STEPS: usize = 30;
