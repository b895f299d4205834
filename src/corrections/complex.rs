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

/// The inverse of a complex symmetric matrix (its upper triangle read) by
/// its factors L·D·Lᵀ, L unit lower triangular, without pivoting (for a
/// diagonally dominant matrix, such as the shed wake's lag matrices):
/// K = L⁻ᵀ·D⁻¹·L⁻¹, symmetric, from about 60 complex products for N = 4
/// where Gauss–Jordan elimination takes about 100.
pub(super) fn invert_symmetric<const N: usize>(a: [[Complex; N]; N]) -> [[Complex; N]; N] {
    let zero = Complex::default();
    let one = Complex::real(1.0);
    // L·D·Lᵀ = A: d_j = a_jj − Σ_k l_jk²·d_k and l_ij = (a_ji − Σ_k
    // l_ik·l_jk·d_k)/d_j (k < j < i), with ld[i][k] = l_ik·d_k kept.
    let mut l = [[zero; N]; N];
    let mut ld = [[zero; N]; N];
    let mut inv_d = [zero; N];
    for j in 0..N {
        let mut d = a[j][j];
        for k in 0..j {
            d = d - l[j][k] * ld[j][k];
        }
        inv_d[j] = one / d;
        for i in j + 1..N {
            let mut x = a[j][i];
            for k in 0..j {
                x = x - ld[i][k] * l[j][k];
            }
            ld[i][j] = x;
            l[i][j] = x * inv_d[j];
        }
    }
    // M = L⁻¹ (unit lower triangular): m_ij = −Σ_{j ≤ k < i} l_ik·m_kj.
    let mut m = [[zero; N]; N];
    for i in 0..N {
        let mut row = [zero; N];
        row[i] = one;
        for (j, r) in row.iter_mut().enumerate().take(i) {
            *r = (j..i).fold(zero, |x, k| x - l[i][k] * m[k][j]);
        }
        m[i] = row;
    }
    // K_ij = Σ_{k ≥ max(i, j)} m_ki·m_kj/d_k, the upper triangle mirrored.
    let mut out = [[zero; N]; N];
    for i in 0..N {
        for j in i..N {
            let mut x = zero;
            for k in j..N {
                x = x + m[k][i] * m[k][j] * inv_d[k];
            }
            out[i][j] = x;
            out[j][i] = x;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symmetric_inverse_inverts() {
        // A·K = I to rounding (1e-14) for a complex symmetric, diagonally
        // dominant matrix like the lag's, and K is symmetric.
        let c = |re: f64, im: f64| Complex::new(re, im);
        let a = [
            [c(2.1, 0.4), c(0.3, -0.2), c(-0.1, 0.05), c(0.02, 0.01)],
            [c(0.3, -0.2), c(3.4, 0.9), c(0.25, 0.1), c(-0.04, 0.03)],
            [c(-0.1, 0.05), c(0.25, 0.1), c(5.2, -0.3), c(0.15, -0.12)],
            [c(0.02, 0.01), c(-0.04, 0.03), c(0.15, -0.12), c(7.3, 1.1)],
        ];
        let k = invert_symmetric(a);
        for i in 0..4 {
            for j in 0..4 {
                let mut x = Complex::default();
                for (m, kj) in k.iter().enumerate() {
                    x = x + a[i][m] * kj[j];
                }
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((x - Complex::real(want)).abs() < 1e-14, "{i} {j}: {x:?}");
                assert_eq!(k[i][j], k[j][i]);
            }
        }
    }
}
