//! Periodic signals: a mean plus harmonics of the flapping frequency ω,
//! with their exact cycle means of products.

use std::f64::consts::PI;

/// Harmonics carried by a [`Signal`].
pub const HARMONICS: usize = 2;

/// A periodic signal x(t) = mean + Σ_k [c_k·cos(kωt) + s_k·sin(kωt)].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Signal {
    /// Cycle mean.
    pub mean: f64,
    /// Cosine coefficients c_k, k = 1..=HARMONICS.
    pub cos: [f64; HARMONICS],
    /// Sine coefficients s_k, k = 1..=HARMONICS.
    pub sin: [f64; HARMONICS],
}

impl Signal {
    /// A constant.
    pub fn constant(mean: f64) -> Signal {
        Signal {
            mean,
            ..Default::default()
        }
    }

    /// mean + c·cos ωt + s·sin ωt.
    pub fn first(mean: f64, c: f64, s: f64) -> Signal {
        let mut x = Signal::constant(mean);
        x.cos[0] = c;
        x.sin[0] = s;
        x
    }

    /// Value at time t for frequency ω.
    pub fn at(&self, omega: f64, t: f64) -> f64 {
        let mut v = self.mean;
        for k in 0..HARMONICS {
            let p = (k + 1) as f64 * omega * t;
            v += self.cos[k] * p.cos() + self.sin[k] * p.sin();
        }
        v
    }

    /// Time derivative d/dt for frequency ω (the mean drops out).
    pub fn derivative(&self, omega: f64) -> Signal {
        let mut d = Signal::default();
        for k in 0..HARMONICS {
            let w = (k + 1) as f64 * omega;
            d.cos[k] = w * self.sin[k];
            d.sin[k] = -w * self.cos[k];
        }
        d
    }

    /// a·self + b·other.
    pub fn combine(&self, a: f64, other: &Signal, b: f64) -> Signal {
        let mut x = Signal::constant(a * self.mean + b * other.mean);
        for k in 0..HARMONICS {
            x.cos[k] = a * self.cos[k] + b * other.cos[k];
            x.sin[k] = a * self.sin[k] + b * other.sin[k];
        }
        x
    }

    /// Exact cycle mean of the product with `other`.
    pub fn mean_product(&self, other: &Signal) -> f64 {
        let mut m = self.mean * other.mean;
        for k in 0..HARMONICS {
            m += 0.5 * (self.cos[k] * other.cos[k] + self.sin[k] * other.sin[k]);
        }
        m
    }

    /// The first-harmonic amplitude sqrt(c_1² + s_1²) (the square root of
    /// the sum, not `hypot`, which guards against an overflow that no
    /// signal of the model comes near and is 5–8 % of a free trim).
    pub fn amplitude(&self) -> f64 {
        (self.cos[0] * self.cos[0] + self.sin[0] * self.sin[0]).sqrt()
    }

    /// Whether only the mean and the first harmonic are present.
    fn is_first_harmonic(&self) -> bool {
        self.cos[1..]
            .iter()
            .chain(&self.sin[1..])
            .all(|c| *c == 0.0)
    }

    /// max over the cycle of |x(t)|: exact (|mean| + amplitude) for a first
    /// harmonic; otherwise sampled at 1440 points per cycle and refined by a
    /// parabola through the best sample and its neighbours.
    pub fn max_abs(&self) -> f64 {
        if self.is_first_harmonic() {
            return self.mean.abs() + self.amplitude();
        }
        let n = 1440;
        let f = |phase: f64| self.at(1.0, phase).abs();
        let step = 2.0 * PI / n as f64;
        let (mut best, mut best_k) = (f(0.0), 0);
        for k in 1..n {
            let v = f(k as f64 * step);
            if v > best {
                best = v;
                best_k = k;
            }
        }
        let (l, c, r) = (
            f((best_k as f64 - 1.0) * step),
            best,
            f((best_k as f64 + 1.0) * step),
        );
        let denom = l - 2.0 * c + r;
        if denom < 0.0 {
            c - 0.125 * (r - l).powi(2) / denom
        } else {
            c
        }
    }
}
