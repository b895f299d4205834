//! A minimal complex number for the harmonic amplitudes of the shed-wake
//! correction (the core has no complex-number dependency).

use std::ops::{Add, Div, Mul, Sub};

/// re + i·im.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Complex {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

impl Complex {
    /// re + i·im.
    pub const fn new(re: f64, im: f64) -> Complex {
        Complex { re, im }
    }

    /// The real number x.
    pub const fn real(x: f64) -> Complex {
        Complex { re: x, im: 0.0 }
    }

    /// Complex conjugate.
    pub fn conj(self) -> Complex {
        Complex::new(self.re, -self.im)
    }

    /// |z| (the square root of the sum of squares: the model's values are
    /// far from where `hypot`'s guard against overflow matters).
    pub fn abs(self) -> f64 {
        (self.re * self.re + self.im * self.im).sqrt()
    }

    /// self·x for real x.
    pub fn scale(self, x: f64) -> Complex {
        Complex::new(self.re * x, self.im * x)
    }

    /// e^z (the tests' direct wake integrals on complex paths).
    #[cfg(test)]
    pub(super) fn exp(self) -> Complex {
        let (s, c) = self.im.sin_cos();
        Complex::new(c, s).scale(self.re.exp())
    }

    /// The principal √z (the tests' direct wake integrals).
    #[cfg(test)]
    pub(super) fn sqrt(self) -> Complex {
        let r = self.abs();
        Complex::new(
            (0.5 * (r + self.re)).sqrt(),
            (0.5 * (r - self.re)).sqrt().copysign(self.im),
        )
    }
}

impl Add for Complex {
    type Output = Complex;
    fn add(self, o: Complex) -> Complex {
        Complex::new(self.re + o.re, self.im + o.im)
    }
}

impl Sub for Complex {
    type Output = Complex;
    fn sub(self, o: Complex) -> Complex {
        Complex::new(self.re - o.re, self.im - o.im)
    }
}

impl Mul for Complex {
    type Output = Complex;
    fn mul(self, o: Complex) -> Complex {
        Complex::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
}

impl Div for Complex {
    type Output = Complex;
    /// Smith's algorithm (no overflow for large components).
    fn div(self, o: Complex) -> Complex {
        if o.re.abs() >= o.im.abs() {
            let r = o.im / o.re;
            let d = o.re + o.im * r;
            Complex::new((self.re + self.im * r) / d, (self.im - self.re * r) / d)
        } else {
            let r = o.re / o.im;
            let d = o.re * r + o.im;
            Complex::new((self.re * r + self.im) / d, (self.im * r - self.re) / d)
        }
    }
}
