//! Finite amplitude: the geometric terms of the flap angle that the small-
//! angle linearisation of MODEL.md drops.
//!
//! The section force is Γ times the cross product of the relative wind and
//! the span direction (Kutta–Joukowski). With the wing flapped by ϕ about
//! the x axis (the flight direction), the span direction is
//! e_yL = (0, cos ϕ, −sin ϕ) exactly, and the freestream (along x) still
//! meets the section at its geometric angle of attack: flapping about the
//! flight direction does not change it. So, exactly in ϕ:
//! - the lift is Γ·cos ϕ per unit span, not Γ (its tilt with the flap);
//! - the downwash of the wake, vertical for a wake in the plane of the
//!   flight path (the lifting line's flat wake), w·e_z, makes the section
//!   force Γ·(e_x·… ) whose backward component is Γ·w·cos ϕ: the induced
//!   drag ∫Γα_i of MODEL.md becomes ∫Γ α_i cos ϕ;
//! - the flapping motion's own velocity ϕ'y is normal to the span for any
//!   ϕ, so the thrust term Γϕ'y and the power Γ(ϕ'y − h') are exact.
//!
//! For the wingbeat ϕ = ϕ̄ + Φ cos ωt, the Jacobi–Anger expansion (A&S
//! 9.1.42–9.1.45) gives cos ϕ = cos ϕ̄·[J0(Φ) − 2J2(Φ) cos 2ωt + …]
//! − sin ϕ̄·[2J1(Φ) cos ωt − …]: ⟨cos ϕ⟩ = cos ϕ̄·J0(Φ) ≈ 1 − Φ²/4 for
//! ϕ̄ = 0, the tilt of the mean lift; and the glide's induced drag is
//! scaled by the same factor, a thrust term of order Φ²ᾱ0².
//!
//! The weight cos ϕ(t) is carried as a [`Weight`], its mean and harmonics
//! 1–4, enough for exact cycle means of its product with two signals of two
//! harmonics each. Limit: Φ → 0 and ϕ̄ → 0 give the weight 1, the paper.
//!
//! The boundary condition, exactly in the twist. The section pitched by
//! α_g = α_g0 + τ + α_g1·y about the flapped span meets the freestream at
//! its geometric angle and the flap's relative wind ϕ'y along the flapped
//! normal, so the normal wash per unit speed is sin α_g + ϕ'y·cos α_g, not
//! the linear α_g + ϕ'y (seed eqs. 4.4–4.5). To third order, with
//! g0 = α_g0 + τ, g1 = α_g1 and x = ϕ'y, the difference is
//! −(g0 + g1y)³/6 − ϕ'y(g0 + g1y)²/2, a cubic in y whose coefficients
//! [`exact_angle_terms`] gives as signals. Its projection on the lifting
//! line's modes uses the sine coefficients of sinθ·|cosθ|^k ([`shape`]).
//! It matters where the twist swings far: at κ = 0.9 and Φω = 0.5 the
//! cubic nearly cancels the small residual angle (1 − κ)ϕ'y at the tip.
//!
//! Not included: the flap angle's effect on the downwash in the boundary
//! condition (its normal component w·cos ϕ, a change of order Φ²·α_i/α,
//! below 0.3 % of the lift for A ≥ 6 and Φ ≤ 0.35), the body pitch and
//! heave in the cubic terms, and the mutual induction of the two wings (all
//! absent from the project's small-amplitude lattice too).

use crate::wingbeat::{Kinematics, Signal, HARMONICS};

/// Harmonics carried by a [`Weight`]: twice a [`Signal`]'s.
pub const WEIGHT_HARMONICS: usize = 2 * HARMONICS;

/// Samples per cycle for a flap angle that is not a pure first harmonic:
/// the trapezoidal rule is exact for harmonics below it, and those of
/// cos ϕ(t) above 4 fall like J_n(|ϕ|max), below 1e-15 at n = 28 for
/// |ϕ| ≤ π/2.
const SAMPLES: usize = 32;

/// A periodic weight w(t) = mean + Σ_{k=1..4} (cos_k·cos kωt + sin_k·sin kωt).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Weight {
    /// Cycle mean [-].
    pub mean: f64,
    /// Cosine coefficients [-].
    pub cos: [f64; WEIGHT_HARMONICS],
    /// Sine coefficients [-].
    pub sin: [f64; WEIGHT_HARMONICS],
}

impl Weight {
    /// The constant weight 1 (the paper's small angles).
    pub const ONE: Weight = Weight {
        mean: 1.0,
        cos: [0.0; WEIGHT_HARMONICS],
        sin: [0.0; WEIGHT_HARMONICS],
    };

    /// cos ϕ(t) of the flap angle ϕ(t).
    pub fn cos_of(flap: &Signal) -> Weight {
        if flap.cos[1..]
            .iter()
            .chain(&flap.sin[1..])
            .all(|c| *c == 0.0)
        {
            jacobi_anger(flap.mean, flap.cos[0], flap.sin[0])
        } else {
            sampled(flap)
        }
    }
}

/// Coefficients of a signal in the basis 1, cos ωt, sin ωt, cos 2ωt,
/// sin 2ωt.
const BASIS: usize = 2 * HARMONICS + 1;

fn coefficients(x: &Signal) -> [f64; BASIS] {
    [x.mean, x.cos[0], x.sin[0], x.cos[1], x.sin[1]]
}

/// The weight's triple means as a bilinear form over the coefficients of
/// two signals (the basis 1, cos ωt, sin ωt, cos 2ωt, sin 2ωt):
/// ⟨x·y·w⟩ = xᵀ M y with M_pq = ⟨b_p·b_q·w⟩, symmetric: the exact cycle
/// means of the products of signals of two harmonics with the weight
/// (tested against the sum over harmonic triples and against sampling).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeightForm([[f64; BASIS]; BASIS]);

impl WeightForm {
    /// The form of `w`: with C_k = ⟨cos kωt·w⟩ and S_k = ⟨sin kωt·w⟩
    /// (S_{−k} = −S_k), ⟨cos j·cos l·w⟩ = ½(C_{j−l} + C_{j+l}),
    /// ⟨sin j·sin l·w⟩ = ½(C_{j−l} − C_{j+l}) and ⟨sin j·cos l·w⟩ =
    /// ½(S_{j+l} + S_{j−l}).
    pub fn of(w: &Weight) -> WeightForm {
        let c = |k: i32| match k.unsigned_abs() as usize {
            0 => w.mean,
            k => 0.5 * w.cos[k - 1],
        };
        let s = |k: i32| match k {
            0 => 0.0,
            k if k > 0 => 0.5 * w.sin[k as usize - 1],
            k => -0.5 * w.sin[(-k) as usize - 1],
        };
        // Basis element p: (harmonic, is sine).
        let kind = |p: usize| ((p as i32 + 1) / 2, p > 0 && p % 2 == 0);
        let mut m = [[0.0; BASIS]; BASIS];
        for (p, row) in m.iter_mut().enumerate() {
            for (q, x) in row.iter_mut().enumerate() {
                let ((j, sj), (l, sl)) = (kind(p), kind(q));
                *x = match (j, l, sj, sl) {
                    (0, 0, _, _) => c(0),
                    (0, l, _, false) => c(l),
                    (0, l, _, true) => s(l),
                    (j, 0, false, _) => c(j),
                    (j, 0, true, _) => s(j),
                    (j, l, false, false) => 0.5 * (c(j - l) + c(j + l)),
                    (j, l, true, true) => 0.5 * (c(j - l) - c(j + l)),
                    (j, l, true, false) => 0.5 * (s(j + l) + s(j - l)),
                    (j, l, false, true) => 0.5 * (s(l + j) + s(l - j)),
                };
            }
        }
        WeightForm(m)
    }

    /// M·y: the triple means ⟨b_p·y·w⟩ for each basis element b_p.
    pub fn apply(&self, y: &Signal) -> [f64; BASIS] {
        let y = coefficients(y);
        self.0.map(|row| dot(&row, &y))
    }

    /// ⟨x·y·w⟩ given M·y from [`WeightForm::apply`].
    pub fn mean_with(x: &Signal, my: &[f64; BASIS]) -> f64 {
        dot(&coefficients(x), my)
    }

    /// ⟨x·y·w⟩.
    pub fn mean_product(&self, x: &Signal, y: &Signal) -> f64 {
        WeightForm::mean_with(x, &self.apply(y))
    }

    /// ⟨x·w⟩.
    pub fn mean(&self, x: &Signal) -> f64 {
        dot(&coefficients(x), &self.0[0])
    }

    /// The weights ⟨b_p·w⟩ of [`WeightForm::mean`], ⟨x·w⟩ = Σ_p x_p·⟨b_p·w⟩,
    /// as a signal's coefficients (mean, cosines, sines).
    pub fn mean_weights(&self) -> Signal {
        let r = self.0[0];
        Signal {
            mean: r[0],
            cos: [r[1], r[3]],
            sin: [r[2], r[4]],
        }
    }
}

fn dot(a: &[f64; BASIS], b: &[f64; BASIS]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Σ_p x_p·y_p over the coefficients of two signals in the basis 1,
/// cos ωt, sin ωt, cos 2ωt, sin 2ωt: a linear form's coefficients (such as
/// [`WeightForm::mean_weights`]) applied to a signal.
pub(super) fn coefficient_dot(x: &Signal, y: &Signal) -> f64 {
    // Summed by kind rather than through `coefficients`' arrays: the same
    // terms, and 0.4 % less corrected tethered work (callgrind).
    x.mean * y.mean
        + x.cos.iter().zip(&y.cos).map(|(a, b)| a * b).sum::<f64>()
        + x.sin.iter().zip(&y.sin).map(|(a, b)| a * b).sum::<f64>()
}

/// The product of two signals, truncated to [`HARMONICS`] harmonics: exact
/// in its mean and harmonics up to 2 when the factors have first harmonics
/// only (their product has two), and for a product of three such signals
/// when the first two are multiplied first (the dropped harmonics 3 and 4
/// of a product of two would only reach harmonics 1–2 through a factor
/// with a second harmonic).
pub fn product(x: &Signal, y: &Signal) -> Signal {
    // With cos a·cos b = ½[cos(a−b) + cos(a+b)], sin a·sin b =
    // ½[cos(a−b) − cos(a+b)] and sin a·cos b = ½[sin(a+b) + sin(a−b)],
    // written out for two harmonics (the products' harmonics 3 and 4
    // dropped).
    let (x0, [x1c, x2c], [x1s, x2s]) = (x.mean, x.cos, x.sin);
    let (y0, [y1c, y2c], [y1s, y2s]) = (y.mean, y.cos, y.sin);
    Signal {
        mean: x0 * y0 + 0.5 * (x1c * y1c + x1s * y1s + x2c * y2c + x2s * y2s),
        cos: [
            x0 * y1c + x1c * y0 + 0.5 * (x1c * y2c + x1s * y2s + x2c * y1c + x2s * y1s),
            x0 * y2c + x2c * y0 + 0.5 * (x1c * y1c - x1s * y1s),
        ],
        sin: [
            x0 * y1s + x1s * y0 + 0.5 * (x1c * y2s - x1s * y2c + x2s * y1c - x2c * y1s),
            x0 * y2s + x2s * y0 + 0.5 * (x1c * y1s + x1s * y1c),
        ],
    }
}

/// The coefficients of y⁰…y³ of the third-order difference between the
/// exact normal wash sin α_g + ϕ'y·cos α_g and its linear form α_g + ϕ'y,
/// as signals [rad]: with g0 = α_g0 + τ, g1 = α_g1,
/// - y⁰: −g0³/6
/// - y¹: −g0²·(g1 + ϕ')/2
/// - y²: −g0·g1²/2 − g0·g1·ϕ'
/// - y³: −g1³/6 − g1²·ϕ'/2
pub fn exact_angle_terms(kin: &Kinematics) -> [Signal; 4] {
    let g0 = kin.root_twist.combine(1.0, &kin.pitch, 1.0);
    let g1 = kin.twist_gradient;
    let rate = kin.flap_rate;
    let g00 = product(&g0, &g0);
    let g11 = product(&g1, &g1);
    let g01 = product(&g0, &g1);
    let zero = Signal::default();
    [
        product(&g00, &g0).combine(-1.0 / 6.0, &zero, 0.0),
        product(&g00, &g1.combine(1.0, &rate, 1.0)).combine(-0.5, &zero, 0.0),
        product(&g11, &g0).combine(-0.5, &product(&g01, &rate), -1.0),
        // −g1²·(g1/6 + ϕ'/2): one product (bilinear).
        product(&g11, &g1.combine(-1.0 / 6.0, &rate, -0.5)),
    ]
}

/// The sine coefficient of sin nθ (odd n) in sinθ·|cosθ|^k, k = 0…3: the
/// drive of mode n per unit coefficient of y^k in the angle of attack
/// (y = |cosθ|). k = 0: δ_n1; k = 1: c_n (seed eq. 4.9); k = 2: ¼ for
/// n = 1 and 3 (sinθ cos²θ = ¼ sinθ + ¼ sin3θ); k = 3: −(4/π)·(¼J(2,n) +
/// ⅛J(4,n)) with J(m,n) = ∫_{π/2}^{π} sin mθ sin nθ dθ
/// = ½[sin((m+n)π/2)/(m+n) − sin((m−n)π/2)/(m−n)], from
/// sinθ cos³θ = ¼ sin2θ + ⅛ sin4θ.
pub fn shape(k: u32, n: u32) -> f64 {
    match k {
        0 => f64::from(u8::from(n == 1)),
        1 => crate::series::c_n(n),
        2 => {
            if n == 1 || n == 3 {
                0.25
            } else {
                0.0
            }
        }
        _ => {
            let j = |m: i32, n: i32| {
                let half =
                    |p: i32| (f64::from(p) * std::f64::consts::FRAC_PI_2).sin() / f64::from(p);
                0.5 * (half(m + n) - half(m - n))
            };
            let n = n as i32;
            -4.0 / std::f64::consts::PI * (0.25 * j(2, n) + 0.125 * j(4, n))
        }
    }
}

/// cos(ϕ̄ + a cos ωt + b sin ωt) = cos(ϕ̄ + R cos(ωt − θ)), R = √(a² + b²):
/// Re[e^{iϕ̄}·Σ iⁿ J_n(R) e^{in(ωt−θ)}] (Jacobi–Anger, A&S 9.1.42–9.1.45),
/// to harmonic 4.
fn jacobi_anger(mean: f64, a: f64, b: f64) -> Weight {
    let r = (a * a + b * b).sqrt();
    let j = super::bessel_j::upto_4(r);
    let (sp, cp) = mean.sin_cos();
    // e^{iθ} = (a + ib)/R, and e^{inθ} its powers (1 at R = 0, where the
    // harmonics vanish with J_n(0)).
    let unit = if r > 0.0 { (a / r, b / r) } else { (1.0, 0.0) };
    let mut power = (1.0, 0.0);
    let mut w = Weight {
        mean: cp * j[0],
        cos: [0.0; WEIGHT_HARMONICS],
        sin: [0.0; WEIGHT_HARMONICS],
    };
    for (n, jn) in j.iter().enumerate().skip(1) {
        // Real part of e^{iϕ̄}·2iⁿ: n even → 2cos ϕ̄·(−1)^(n/2);
        // n odd → −2 sin ϕ̄·(−1)^((n−1)/2).
        let coef = if n % 2 == 0 {
            2.0 * cp * if (n / 2) % 2 == 0 { 1.0 } else { -1.0 }
        } else {
            -2.0 * sp * if ((n - 1) / 2) % 2 == 0 { 1.0 } else { -1.0 }
        } * jn;
        power = (
            power.0 * unit.0 - power.1 * unit.1,
            power.0 * unit.1 + power.1 * unit.0,
        );
        // cos n(ωt − θ) = cos nθ cos nωt + sin nθ sin nωt.
        w.cos[n - 1] = coef * power.0;
        w.sin[n - 1] = coef * power.1;
    }
    w
}

/// The harmonics of cos ϕ(t) by the trapezoidal rule on SAMPLES points.
fn sampled(flap: &Signal) -> Weight {
    let mut w = Weight {
        mean: 0.0,
        cos: [0.0; WEIGHT_HARMONICS],
        sin: [0.0; WEIGHT_HARMONICS],
    };
    let step = 2.0 * std::f64::consts::PI / SAMPLES as f64;
    for i in 0..SAMPLES {
        let p = i as f64 * step;
        let v = flap.at(1.0, p).cos();
        w.mean += v / SAMPLES as f64;
        for k in 0..WEIGHT_HARMONICS {
            let (s, c) = ((k + 1) as f64 * p).sin_cos();
            w.cos[k] += 2.0 * v * c / SAMPLES as f64;
            w.sin[k] += 2.0 * v * s / SAMPLES as f64;
        }
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The reference for [`WeightForm`]: the sum over harmonic triples
    /// j + l + m = 0 of the complex amplitudes.
    impl Weight {
        /// Exact cycle mean of x(t)·y(t)·w(t) for signals of two harmonics:
        /// Σ over harmonic triples j + l + m = 0 of the complex amplitudes.
        fn mean_product(&self, x: &Signal, y: &Signal) -> f64 {
            let (xa, ya) = (
                amplitudes(x.mean, &x.cos, &x.sin),
                amplitudes(y.mean, &y.cos, &y.sin),
            );
            let wa = amplitudes(self.mean, &self.cos, &self.sin);
            let h = HARMONICS;
            let mut m = 0.0;
            for (j, &(xr, xi)) in xa.iter().enumerate() {
                if xr == 0.0 && xi == 0.0 {
                    continue;
                }
                for (l, &(yr, yi)) in ya.iter().enumerate() {
                    // W_{−(j+l)}, at index −(j + l) + 2h of the offset indices.
                    let (wr, wi) = wa[4 * h - j - l];
                    let (pr, pi) = (xr * yr - xi * yi, xr * yi + xi * yr);
                    m += pr * wr - pi * wi;
                }
            }
            m
        }
    }

    /// The complex amplitudes X_j, j = −H…H, of a periodic signal with H
    /// harmonics, at index j + H: X_0 = mean, X_j = (c_j − i s_j)/2 and
    /// X_{−j} its conjugate.
    fn amplitudes(mean: f64, cos: &[f64], sin: &[f64]) -> Vec<(f64, f64)> {
        let h = cos.len();
        let mut a = vec![(0.0, 0.0); 2 * h + 1];
        a[h] = (mean, 0.0);
        for k in 1..=h {
            let (c, s) = (0.5 * cos[k - 1], 0.5 * sin[k - 1]);
            a[h + k] = (c, -s);
            a[h - k] = (c, s);
        }
        a
    }
    use std::f64::consts::PI;

    /// ⟨x y w⟩ by brute force: 4096 samples of the exact cos ϕ(t).
    fn brute(x: &Signal, y: &Signal, flap: &Signal) -> f64 {
        let n = 4096;
        (0..n)
            .map(|i| {
                let t = 2.0 * PI * i as f64 / n as f64;
                x.at(1.0, t) * y.at(1.0, t) * flap.at(1.0, t).cos()
            })
            .sum::<f64>()
            / n as f64
    }

    #[test]
    fn triple_means_are_exact() {
        // Against 4096-sample brute force (exact to rounding for these
        // band-limited products, whose cos ϕ harmonics beyond 4 are below
        // J5(0.7) = 1.4e-5 … and are kept by the brute force: the weight's
        // truncation at harmonic 4 bounds the difference by 2·J5·|x||y|,
        // allowed 1e-4 at Φ = 0.5 with a second harmonic, 1e-12 without).
        let x = Signal {
            mean: 0.3,
            cos: [0.2, 0.05],
            sin: [-0.1, 0.02],
        };
        let y = Signal::first(-0.1, 0.4, 0.3);
        for flap in [
            Signal::first(0.1, 0.35, 0.0),
            Signal::first(-0.2, 0.2, 0.25),
            Signal::first(0.0, 0.0, 0.0),
        ] {
            let w = Weight::cos_of(&flap);
            let exact = w.mean_product(&y, &y);
            assert!((exact - brute(&y, &y, &flap)).abs() < 1e-12, "{flap:?}");
            let d = (w.mean_product(&x, &y) - brute(&x, &y, &flap)).abs();
            assert!(d < 1e-4, "{flap:?}: {d}");
        }
        let flap = Signal {
            mean: 0.1,
            cos: [0.3, 0.05],
            sin: [0.0, 0.02],
        };
        let w = Weight::cos_of(&flap);
        assert!((w.mean_product(&y, &y) - brute(&y, &y, &flap)).abs() < 1e-12);
    }

    #[test]
    fn weight_form_gives_the_triple_means() {
        // The bilinear form against the sum over harmonic triples, to
        // rounding, for weights with and without second harmonics.
        let x = Signal {
            mean: 0.3,
            cos: [0.2, 0.05],
            sin: [-0.1, 0.02],
        };
        let y = Signal {
            mean: -0.1,
            cos: [0.4, -0.07],
            sin: [0.3, 0.11],
        };
        for flap in [
            Signal::first(0.1, 0.35, 0.0),
            Signal::first(-0.2, 0.2, 0.25),
            Signal {
                mean: 0.1,
                cos: [0.3, 0.05],
                sin: [0.0, 0.02],
            },
        ] {
            let w = Weight::cos_of(&flap);
            let f = WeightForm::of(&w);
            for (a, b) in [(&x, &y), (&y, &x), (&x, &x), (&y, &y)] {
                let d = f.mean_product(a, b) - w.mean_product(a, b);
                assert!(d.abs() < 1e-15, "{flap:?}: {d}");
            }
            let one = Signal::constant(1.0);
            assert!((f.mean(&x) - w.mean_product(&x, &one)).abs() < 1e-15);
            // ⟨x·w⟩ as the weights of x's coefficients (the corrected
            // lift's linear form takes them).
            let m = f.mean_weights();
            let by_weights = m.mean * x.mean
                + (0..HARMONICS)
                    .map(|k| m.cos[k] * x.cos[k] + m.sin[k] * x.sin[k])
                    .sum::<f64>();
            assert!((by_weights - w.mean_product(&x, &one)).abs() < 1e-15);
        }
    }

    #[test]
    fn products_and_shapes_against_quadrature() {
        // The truncated product of first harmonics is exact (brute force
        // over 64 samples, exact for these trigonometric polynomials).
        let x = Signal::first(0.3, 0.2, -0.1);
        let y = Signal::first(-0.1, 0.4, 0.3);
        let p = product(&x, &y);
        for i in 0..64 {
            let t = 2.0 * PI * i as f64 / 64.0;
            assert!((p.at(1.0, t) - x.at(1.0, t) * y.at(1.0, t)).abs() < 1e-15);
        }
        // The shapes: (2/π)∫₀^π sinθ|cosθ|^k sin nθ dθ by Simpson's rule on
        // 20000 panels (the integrand's kink at π/2 is a panel edge; error
        // below 1e-10).
        for k in 0..4 {
            for n in [1u32, 3, 5, 7, 9] {
                let m = 20000;
                let h = PI / m as f64;
                let f = |t: f64| t.sin() * t.cos().abs().powi(k as i32) * (n as f64 * t).sin();
                let mut s = f(0.0) + f(PI);
                for i in 1..m {
                    s += f(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
                }
                let quad = 2.0 / PI * s * h / 3.0;
                assert!(
                    (shape(k, n) - quad).abs() < 1e-9,
                    "k = {k}, n = {n}: {} vs {quad}",
                    shape(k, n)
                );
            }
        }
    }

    #[test]
    fn exact_angle_terms_match_the_exact_normal_wash() {
        // At a sampled time and span station, the linear angle plus the
        // terms equals sin α_g + ϕ'y cos α_g to third order: the remainder
        // is of fifth order, g⁵/120 + |x|g⁴/24 ≤ 4.1e-5 here (|g| ≤ 0.25,
        // |x| = |ϕ'y| ≤ 0.2), against cubic terms of about 1e-2.
        let kin = crate::wingbeat::Wingbeat {
            omega: 1.5,
            flap_amplitude: 0.13,
            twist_ratio: 0.9,
            mean_root_twist: 0.05,
            mean_twist_gradient: 0.02,
            ..Default::default()
        }
        .kinematics();
        // Compared harmonic by harmonic (the signals carry the mean and
        // harmonics 1–2; the cubic's third harmonic is dropped), by a
        // 64-sample DFT of the exact difference at each station.
        let terms = exact_angle_terms(&kin);
        let n = 64;
        for y in [0.2, 0.6, 1.0] {
            let mut dft = Signal::default();
            for i in 0..n {
                let t = 2.0 * PI * i as f64 / (n as f64 * kin.omega);
                let st = kin.state_at(t);
                let g = st.root_twist + st.pitch + st.twist_gradient * y;
                let d = g.sin() + st.flap_rate * y * g.cos() - (g + st.flap_rate * y);
                let p = kin.omega * t;
                dft.mean += d / n as f64;
                for k in 0..HARMONICS {
                    let (sk, ck) = ((k + 1) as f64 * p).sin_cos();
                    dft.cos[k] += 2.0 * d * ck / n as f64;
                    dft.sin[k] += 2.0 * d * sk / n as f64;
                }
            }
            let mut sum = Signal::default();
            for (k, term) in terms.iter().enumerate() {
                sum = sum.combine(1.0, term, y.powi(k as i32));
            }
            let diff = dft.combine(1.0, &sum, -1.0);
            let worst = diff
                .cos
                .iter()
                .chain(&diff.sin)
                .fold(diff.mean.abs(), |m, c| m.max(c.abs()));
            assert!(worst < 5e-5, "y = {y}: {diff:?}");
            // And the terms are not negligible: the cubic matters.
            assert!(y < 1.0 || sum.amplitude() > 1e-3, "{sum:?}");
        }
    }

    #[test]
    fn small_amplitude_limit() {
        // Φ → 0: ⟨cos ϕ⟩ = J0(Φ) = 1 − Φ²/4 + Φ⁴/64 − …: the tilt of the
        // mean lift is Φ²/4 to second order (remainder below Φ⁴/64).
        for phi in [0.35, 0.2, 0.05, 1e-4] {
            let w = Weight::cos_of(&Signal::first(0.0, phi, 0.0));
            let tilt = 1.0 - w.mean;
            assert!((tilt - phi * phi / 4.0).abs() <= phi.powi(4) / 64.0 + 1e-16);
        }
        assert_eq!(Weight::cos_of(&Signal::default()), Weight::ONE);
    }
}
