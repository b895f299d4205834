//! Free flight (seed §6): the body heaves and pitches in response to the
//! wingbeat, and that motion feeds back into α0 = α_g0 + τ − h'.
//!
//! Dimensionless equations for the symmetric bird (both wings):
//! - heave of the centre of mass z: μ·z'' = 2L − w, μ = m/(ρSs);
//! - pitch τ: ι·τ'' = 2·(M_y − x_r·L − z_r·T), ι = I_yy/(ρSs³), where the
//!   wing root sits x_r aft of and z_r above the centre of mass (units of
//!   s) and M_y is the pitching moment about the root;
//! - the root heaves with h = z − x_r·τ.
//!
//! Choices (documented in the README): the mean pitching moment is trimmed
//! by the tail, so only the periodic part drives τ; the loads are linearised
//! about the cycle mean, so the response is the first harmonic, solved in
//! closed form from a 2×2 complex system. Second harmonics of the forcing
//! (from the quadratic thrust and sweep terms) are left out.

use crate::lifting_line::{var, QuadForm, Wing};
use crate::wingbeat::{Kinematics, Signal};

/// The body of a bird in free flight, dimensionless.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// Mass ratio μ = m/(ρSs) [-].
    pub mu: f64,
    /// Pitch inertia ratio ι = I_yy/(ρSs³) [-].
    pub iota: f64,
    /// Wing root aft of the centre of mass [s].
    pub root_x: f64,
    /// Wing root above the centre of mass [s].
    pub root_z: f64,
}

/// A complex number, for the harmonic amplitudes X of Re(X·e^{iωt}).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct C(pub(crate) f64, pub(crate) f64);

impl C {
    pub(crate) fn add(self, o: C) -> C {
        C(self.0 + o.0, self.1 + o.1)
    }
    fn sub(self, o: C) -> C {
        C(self.0 - o.0, self.1 - o.1)
    }
    fn mul(self, o: C) -> C {
        C(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    pub(crate) fn scale(self, k: f64) -> C {
        C(self.0 * k, self.1 * k)
    }
    fn div(self, o: C) -> C {
        let d = o.0 * o.0 + o.1 * o.1;
        C(
            (self.0 * o.0 + self.1 * o.1) / d,
            (self.1 * o.0 - self.0 * o.1) / d,
        )
    }
    /// The first harmonic of a signal: c·cos ωt + s·sin ωt = Re((c − is)e^{iωt}).
    pub(crate) fn of(s: &Signal) -> C {
        C(s.cos[0], -s.sin[0])
    }
    /// Back to a zero-mean first-harmonic signal.
    pub(crate) fn signal(self) -> Signal {
        Signal::first(0.0, self.0, -self.1)
    }
}

/// The gradient of a quadratic form at the mean load vector, g = 2·Mᵀ·ū:
/// the first harmonic of the form linearised about ū is g·U.
fn gradient(form: &QuadForm, mean: &[f64; var::LEN]) -> [f64; var::LEN] {
    let mut g = [0.0; var::LEN];
    for (row, &m_i) in form.0.iter().zip(mean) {
        if m_i != 0.0 {
            for (g_j, &m) in g.iter_mut().zip(row) {
                *g_j += 2.0 * m * m_i;
            }
        }
    }
    g
}

/// g·U for a real gradient g and complex amplitudes U.
fn dot(g: &[f64; var::LEN], amp: &[C; var::LEN]) -> C {
    g.iter()
        .zip(amp)
        .fold(C::default(), |f, (&g, &a)| f.add(a.scale(g)))
}

/// The gradients of the lift and of the pitching moment about the centre
/// of mass, G = M_y − x_r·L − z_r·T, at the mean load vector.
fn lift_and_pitch(
    wing: &Wing,
    body: &Body,
    mean: &[f64; var::LEN],
) -> ([f64; var::LEN], [f64; var::LEN]) {
    let f = wing.forms();
    let lift = gradient(&f.lift, mean);
    let (moment, thrust) = (gradient(&f.pitch_moment, mean), gradient(&f.thrust, mean));
    let pitch =
        std::array::from_fn(|j| moment[j] - body.root_x * lift[j] - body.root_z * thrust[j]);
    (lift, pitch)
}

/// Complex amplitudes of the body response: heave Z of the centre of mass
/// and pitch Θ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Response {
    /// Heave amplitude of the centre of mass, cos and sin parts [s].
    pub heave: Signal,
    /// Pitch amplitude, cos and sin parts [rad].
    pub pitch: Signal,
}

/// The periodic body response to the wingbeat `kin` (whose pitch and heave
/// are ignored and replaced), and the kinematics including it.
pub fn respond(wing: &Wing, body: &Body, kin: &Kinematics) -> (Response, Kinematics) {
    respond_using(wing, body, kin, None)
}

/// [`respond`] with the body's system at `kin`'s frequency already built
/// (`system`, for a mean state whose response is that of `kin`'s: the
/// caller's to know), or built here about `kin`'s mean if None.
pub(crate) fn respond_using(
    wing: &Wing,
    body: &Body,
    kin: &Kinematics,
    system: Option<&BodyResponse>,
) -> (Response, Kinematics) {
    let w = kin.omega;
    let mut free = *kin;
    free.pitch = Signal::default();
    free.heave_rate = Signal::default();
    if w <= 0.0 {
        let zero = Response {
            heave: Signal::default(),
            pitch: Signal::default(),
        };
        return (zero, free);
    }
    let u = free.load_signals();
    let mean: [f64; var::LEN] = std::array::from_fn(|i| u[i].mean);
    let base: [C; var::LEN] = std::array::from_fn(|i| C::of(&u[i]));
    let built;
    let system = match system {
        Some(s) => s,
        None => {
            built = BodyResponse::new(wing, body, w, &mean);
            &built
        }
    };
    let [(z, theta)] = system.to([&base]);
    let heave = z.signal();
    let pitch = theta.signal();
    free.pitch = pitch;
    // h = z − x_r·τ, so h' = z' − x_r·τ'.
    free.heave_rate = heave.combine(1.0, &pitch, -body.root_x).derivative(w);
    (Response { heave, pitch }, free)
}

/// The linear heave and pitch response of the body at frequency ω about a
/// mean load vector: the 2×2 complex system of [`respond`], set up once and
/// solved for any number of harmonic forcings (it depends on the mean state
/// and ω only, so a flap amplitude and a sweep can be solved for apart and
/// superposed).
#[derive(Debug, Clone, Copy)]
pub(crate) struct BodyResponse {
    /// Gradients of the lift and of the pitching moment at the mean.
    lift: [f64; var::LEN],
    pitch: [f64; var::LEN],
    /// Load-vector amplitudes per unit heave Z and per unit pitch Θ.
    by_z: [C; var::LEN],
    by_t: [C; var::LEN],
    /// The system matrix [a11 a12; a21 a22] and its determinant.
    a: [C; 4],
    det: C,
}

impl BodyResponse {
    /// The system at frequency ω > 0 about the mean load vector `mean`.
    pub(crate) fn new(wing: &Wing, body: &Body, w: f64, mean: &[f64; var::LEN]) -> Self {
        // Unit responses: Z = 1 gives h' = iω, α0 = −iω; Θ = 1 gives
        // h' = −iωx_r and α0 = 1 + iωx_r.
        let iw = C(0.0, w);
        let mut by_z = [C::default(); var::LEN];
        by_z[var::HEAVE_RATE] = iw;
        by_z[var::ALPHA0] = iw.scale(-1.0);
        let mut by_t = [C::default(); var::LEN];
        by_t[var::HEAVE_RATE] = iw.scale(-body.root_x);
        by_t[var::ALPHA0] = C(1.0, 0.0).add(iw.scale(body.root_x));
        let (lift, pitch) = lift_and_pitch(wing, body, mean);
        let (lz, lt) = (dot(&lift, &by_z), dot(&lift, &by_t));
        let (gz, gt) = (dot(&pitch, &by_z), dot(&pitch, &by_t));
        // [−μω² − 2L_Z, −2L_Θ; −2G_Z, −ιω² − 2G_Θ]·[Z; Θ] = [2L0; 2G0].
        let a11 = C(-body.mu * w * w, 0.0).sub(lz.scale(2.0));
        let a12 = lt.scale(-2.0);
        let a21 = gz.scale(-2.0);
        let a22 = C(-body.iota * w * w, 0.0).sub(gt.scale(2.0));
        BodyResponse {
            lift,
            pitch,
            by_z,
            by_t,
            a: [a11, a12, a21, a22],
            det: a11.mul(a22).sub(a12.mul(a21)),
        }
    }

    /// Heave Z and pitch Θ amplitudes driven by each forcing in `bases`.
    pub(crate) fn to<const N: usize>(&self, bases: [&[C; var::LEN]; N]) -> [(C, C); N] {
        let [a11, a12, a21, a22] = self.a;
        bases.map(|base| {
            let (b1, b2) = (
                dot(&self.lift, base).scale(2.0),
                dot(&self.pitch, base).scale(2.0),
            );
            let z = b1.mul(a22).sub(a12.mul(b2)).div(self.det);
            let theta = a11.mul(b2).sub(a21.mul(b1)).div(self.det);
            (z, theta)
        })
    }

    /// The load-vector amplitudes of a forcing `base` with the body's
    /// response added: base + Z·(per unit Z) + Θ·(per unit Θ).
    pub(crate) fn with_response(&self, base: &[C; var::LEN], (z, theta): (C, C)) -> [C; var::LEN] {
        // The body moves α0 and h' only.
        let mut u = *base;
        for i in [var::ALPHA0, var::HEAVE_RATE] {
            u[i] = u[i].add(self.by_z[i].mul(z)).add(self.by_t[i].mul(theta));
        }
        u
    }
}

/// Stability of the body's heave and pitch about the mean state of a
/// wingbeat.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stability {
    /// Largest real part of the characteristic roots [per unit time s/v];
    /// positive: a disturbance grows.
    pub growth_rate: f64,
    /// The same per wingbeat: growth_rate·2π/ω [-].
    pub growth_per_beat: f64,
}

impl Stability {
    /// Whether a disturbance grows (beyond round-off: the pitch mode of a
    /// bird with its root at the centre of mass is neutral, a root at 0).
    pub fn unstable(&self) -> bool {
        self.growth_per_beat > 1e-9
    }
}

/// The stability of the body motion linearised about the cycle mean of
/// `kin` (the same linearisation as [`respond`]): with W = z' and
/// perturbations ∝ e^{st},
///
/// μ·s·W = 2·[L_α(Θ − W + x_r·sΘ) + L_h(W − x_r·sΘ)],
/// ι·s²·Θ = 2·[G_α(…) + G_h(…)],  G = M_y − x_r·L − z_r·T,
///
/// a cubic in s; the largest real part of its roots decides. The tail is
/// not modelled (it trims the mean moment only), so nothing damps the
/// pitch but the wing: a root ahead of the centre of mass diverges.
pub fn stability(wing: &Wing, body: &Body, kin: &Kinematics) -> Stability {
    let u = kin.load_signals();
    let mean: [f64; var::LEN] = std::array::from_fn(|i| u[i].mean);
    let (lift, pitch) = lift_and_pitch(wing, body, &mean);
    let (la, lh) = (lift[var::ALPHA0], lift[var::HEAVE_RATE]);
    let (ga, gh) = (pitch[var::ALPHA0], pitch[var::HEAVE_RATE]);
    let x = body.root_x;
    // Coefficients of W and of Θ, sΘ in the perturbed lift and moment.
    let (lz, lt0, lt1) = (lh - la, la, x * (la - lh));
    let (gz, gt0, gt1) = (gh - ga, ga, x * (ga - gh));
    let (mu, iota) = (body.mu, body.iota);
    // (μs − 2Lz)(ιs² − 2Gt1·s − 2Gt0) − 4Gz(Lt0 + Lt1·s) = 0.
    let a3 = mu * iota;
    let a2 = -2.0 * mu * gt1 - 2.0 * iota * lz;
    let a1 = -2.0 * mu * gt0 + 4.0 * lz * gt1 - 4.0 * gz * lt1;
    let a0 = 4.0 * lz * gt0 - 4.0 * gz * lt0;
    let growth_rate = largest_real_root_part(a2 / a3, a1 / a3, a0 / a3);
    let omega = kin.omega.max(1e-12);
    Stability {
        growth_rate,
        growth_per_beat: growth_rate * 2.0 * std::f64::consts::PI / omega,
    }
}

/// The largest real part of the roots of s³ + b·s² + c·s + d: one real
/// root by Newton's method kept in the bracket ±R (the cubic changes sign
/// there, R = 1 + max|coef|, Cauchy's bound), then the quadratic left after
/// dividing it out.
fn largest_real_root_part(b: f64, c: f64, d: f64) -> f64 {
    let p = |s: f64| (((s + b) * s + c) * s + d, (3.0 * s + 2.0 * b) * s + c);
    let r = 1.0 + b.abs().max(c.abs()).max(d.abs());
    let s1 = crate::solve::newton(p, -r, r, 0.0, 1e-15);
    // s² + (b + s1)s + (c + s1(b + s1)) is what remains.
    let (qb, qc) = (b + s1, c + s1 * (b + s1));
    let disc = qb * qb - 4.0 * qc;
    let other = if disc >= 0.0 {
        0.5 * (-qb + disc.sqrt())
    } else {
        -0.5 * qb
    };
    s1.max(other)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wingbeat::{analyse, Wingbeat};
    use std::f64::consts::PI;

    fn beat() -> Wingbeat {
        Wingbeat {
            omega: 0.9,
            flap_amplitude: 0.4,
            twist_ratio: 0.3,
            mean_root_twist: 0.08,
            ..Default::default()
        }
    }

    #[test]
    fn heave_matches_closed_form_transfer_function() {
        // With the root over the centre of mass and no sweep, only heave
        // responds: −μω²Z = 2λ_L(−iωZ + k·α1~), λ_L = (A/2)πA_1, k = 4/(3π).
        let a = 8.0;
        let wing = Wing::new(a).unwrap();
        let body = Body {
            mu: 40.0,
            iota: 5.0,
            root_x: 0.0,
            root_z: 0.0,
        };
        let b = beat();
        let (r, _) = respond(&wing, &body, &b.kinematics());
        let lam = 0.5 * a * PI * 2.0 / (a + 2.0);
        let k = 4.0 / (3.0 * PI);
        let w = b.omega;
        // α1~ = (1−κ)ϕ'~, ϕ = Φcos ωt ⇒ ϕ' = −Φω sin ωt ⇒ amplitude iωΦ.
        let alpha1 = C(0.0, w * b.flap_amplitude).scale(1.0 - b.twist_ratio);
        let z = alpha1
            .scale(2.0 * lam * k)
            .div(C(-body.mu * w * w, 2.0 * w * lam));
        assert!((r.heave.cos[0] - z.0).abs() < 1e-15 && (r.heave.sin[0] + z.1).abs() < 1e-15);
        assert_eq!(r.pitch.amplitude(), 0.0);
    }

    /// RK4 integration of heave and pitch with the instantaneous loads,
    /// until the start-up transient has decayed; returns z(t), τ(t) over the
    /// last cycle at `n` samples.
    fn integrate(wing: &Wing, body: &Body, b: &Wingbeat, n: usize) -> (Vec<f64>, Vec<f64>) {
        let kin = b.kinematics();
        let w = b.omega;
        let period = 2.0 * PI / w;
        let steps_per_cycle = 400;
        let dt = period / steps_per_cycle as f64;
        let cycles = 120;
        // Weight balances the mean lift of both wings, and the tail trims the
        // mean pitching moment (as the harmonic solution assumes).
        let mean = analyse(wing, &kin).mean;
        let weight = 2.0 * mean.lift;
        let trim = -2.0 * (mean.pitch_moment - body.root_x * mean.lift - body.root_z * mean.thrust);
        let rhs = |t: f64, y: [f64; 4]| {
            let (z_dot, tau, tau_dot) = (y[1], y[2], y[3]);
            let mut s = kin.state_at(t);
            s.pitch = tau;
            s.heave_rate = z_dot - body.root_x * tau_dot;
            let l = wing.loads(&s);
            let moment = l.pitch_moment - body.root_x * l.lift - body.root_z * l.thrust;
            [
                z_dot,
                (2.0 * l.lift - weight) / body.mu,
                tau_dot,
                (2.0 * moment + trim) / body.iota,
            ]
        };
        let mut y = [0.0; 4];
        let mut t = 0.0;
        let (mut zs, mut taus) = (Vec::new(), Vec::new());
        for step in 0..cycles * steps_per_cycle {
            if step >= (cycles - 1) * steps_per_cycle && (step % (steps_per_cycle / n)) == 0 {
                zs.push(y[0]);
                taus.push(y[2]);
            }
            let add = |a: [f64; 4], k: [f64; 4], h: f64| std::array::from_fn(|i| a[i] + h * k[i]);
            let k1 = rhs(t, y);
            let k2 = rhs(t + dt / 2.0, add(y, k1, dt / 2.0));
            let k3 = rhs(t + dt / 2.0, add(y, k2, dt / 2.0));
            let k4 = rhs(t + dt, add(y, k3, dt));
            y = std::array::from_fn(|i| {
                y[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            });
            t += dt;
        }
        (zs, taus)
    }

    #[test]
    fn response_matches_time_integration() {
        // Root aft of the centre of mass couples pitch and heave, all through
        // the (linear) lift, so the harmonic solution is exact; RK4 with 400
        // steps per cycle is good to about 1e-9, and 120 cycles let the
        // transient decay below that. The mean drift of z is removed.
        let wing = Wing::new(7.0).unwrap();
        let body = Body {
            mu: 30.0,
            iota: 0.5,
            root_x: 0.2,
            root_z: 0.0,
        };
        let b = beat();
        let (r, _) = respond(&wing, &body, &b.kinematics());
        let n = 8;
        let (zs, taus) = integrate(&wing, &body, &b, n);
        let zmean = zs.iter().sum::<f64>() / n as f64;
        let tmean = taus.iter().sum::<f64>() / n as f64;
        let period = 2.0 * PI / b.omega;
        let scale = r.heave.amplitude();
        for k in 0..n {
            // Samples start at a whole number of periods.
            let t = period * k as f64 / n as f64;
            assert!(
                (zs[k] - zmean - r.heave.at(b.omega, t)).abs() < 1e-6 * scale,
                "z at {k}"
            );
            assert!(
                (taus[k] - tmean - r.pitch.at(b.omega, t)).abs()
                    < 1e-6 * r.pitch.amplitude().max(1e-9),
                "τ at {k}"
            );
        }
    }

    #[test]
    fn cubic_roots() {
        // (s − 1)(s + 2)(s + 3): largest 1; (s + 1)(s² + 0.2s + 4): −0.1.
        assert!((largest_real_root_part(4.0, 1.0, -6.0) - 1.0).abs() < 1e-12);
        assert!((largest_real_root_part(1.2, 4.2, 4.0) + 0.1).abs() < 1e-12);
        // (s + 1)³, a triple root (fixed by round-off only to ε^(1/3) ≈ 6e-6);
        // (s − 0.5)(s² + 1): the real root beats the imaginary pair; and a
        // neutral root at 0, s(s + 1)(s + 2).
        assert!((largest_real_root_part(3.0, 3.0, 1.0) + 1.0).abs() < 1e-5);
        assert!((largest_real_root_part(-0.5, 1.0, -0.5) - 0.5).abs() < 1e-12);
        assert!(largest_real_root_part(3.0, 2.0, 0.0).abs() < 1e-15);
    }

    #[test]
    fn root_ahead_of_the_centre_of_mass_diverges_at_the_predicted_rate() {
        // With no sweep and z_r = 0 the moment about the centre of mass is
        // −x_r·L, and the lift is linear in α0: the difference of a run with
        // a small initial pitch and one without obeys the linearised
        // equations exactly. RK4 (400 steps a cycle) of the full
        // instantaneous loads, over 2 cycles: its log growth against the
        // cubic's root. Tolerance 1e-3 relative: the slower modes' share
        // left after 2 cycles.
        let wing = Wing::new(7.0).unwrap();
        let b = beat();
        let kin = b.kinematics();
        let ahead = Body {
            mu: 30.0,
            iota: 0.5,
            root_x: -0.2,
            root_z: 0.0,
        };
        let st = stability(&wing, &ahead, &kin);
        assert!(st.unstable() && st.growth_rate > 0.0, "{st:?}");
        let behind = Body {
            root_x: 0.2,
            ..ahead
        };
        assert!(!stability(&wing, &behind, &kin).unstable());
        let at_cg = Body {
            root_x: 0.0,
            ..ahead
        };
        assert!(!stability(&wing, &at_cg, &kin).unstable());

        let run = |tau0: f64, t_end: f64| {
            let mean = analyse(&wing, &kin).mean;
            let weight = 2.0 * mean.lift;
            let trim = 2.0 * ahead.root_x * mean.lift;
            let rhs = |t: f64, y: [f64; 4]| {
                let mut s = kin.state_at(t);
                s.pitch = y[2];
                s.heave_rate = y[1] - ahead.root_x * y[3];
                let l = wing.loads(&s);
                [
                    y[1],
                    (2.0 * l.lift - weight) / ahead.mu,
                    y[3],
                    (-2.0 * ahead.root_x * l.lift + trim) / ahead.iota,
                ]
            };
            let steps = (t_end / (2.0 * PI / b.omega) * 400.0) as usize;
            let dt = t_end / steps as f64;
            let mut y = [0.0, 0.0, tau0, 0.0];
            let mut out = Vec::new();
            for k in 0..steps {
                let t = k as f64 * dt;
                let add =
                    |a: [f64; 4], k: [f64; 4], h: f64| std::array::from_fn(|i| a[i] + h * k[i]);
                let k1 = rhs(t, y);
                let k2 = rhs(t + dt / 2.0, add(y, k1, dt / 2.0));
                let k3 = rhs(t + dt / 2.0, add(y, k2, dt / 2.0));
                let k4 = rhs(t + dt, add(y, k3, dt));
                y = std::array::from_fn(|i| {
                    y[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
                });
                out.push(y[2]);
            }
            out
        };
        let t_end = 2.0 * 2.0 * PI / b.omega;
        let (pert, base) = (run(1e-6, t_end), run(0.0, t_end));
        let n = pert.len();
        let d = |k: usize| pert[k] - base[k];
        // Growth between 3/4 and the end of the run.
        let k0 = 3 * n / 4;
        let measured = (d(n - 1) / d(k0)).ln() / (t_end * (n - 1 - k0) as f64 / n as f64);
        assert!(
            (measured / st.growth_rate - 1.0).abs() < 1e-3,
            "{measured} vs {}",
            st.growth_rate
        );
    }

    #[test]
    fn heavy_body_tends_to_tethered() {
        let wing = Wing::new(8.0).unwrap();
        let b = beat();
        let tethered = analyse(&wing, &b.kinematics()).mean;
        let mut prev = f64::INFINITY;
        for mu in [10.0, 100.0, 1000.0, 1e5] {
            let body = Body {
                mu,
                iota: mu / 10.0,
                root_x: 0.02,
                root_z: 0.01,
            };
            let (_, kin) = respond(&wing, &body, &b.kinematics());
            let free = analyse(&wing, &kin).mean;
            let diff = (free.power - tethered.power).abs() / tethered.power;
            assert!(diff < prev);
            prev = diff;
        }
        assert!(prev < 1e-4);
    }
}
