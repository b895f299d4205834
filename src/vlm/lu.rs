//! Dense LU factorisation with partial pivoting.

use super::VlmError;

pub(super) struct Lu {
    pub(super) n: usize,
    pub(super) a: Vec<f64>,
    pub(super) piv: Vec<usize>,
}

impl Lu {
    /// Factors the n × n row-major `a`; on x86-64 with AVX2 (detected at run
    /// time) the same loops in 4-wide vectors, with the same bits (no FMA).
    pub(super) fn factor(a: Vec<f64>, n: usize, t: f64) -> Result<Lu, VlmError> {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            return unsafe { Self::factor_avx2(a, n, t) };
        }
        Self::factor_any(a, n, t)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn factor_avx2(a: Vec<f64>, n: usize, t: f64) -> Result<Lu, VlmError> {
        Self::factor_any(a, n, t)
    }

    #[inline(always)]
    fn factor_any(mut a: Vec<f64>, n: usize, t: f64) -> Result<Lu, VlmError> {
        let mut piv = vec![0; n];
        for k in 0..n {
            let (mut p, mut big) = (k, 0.0);
            for i in k..n {
                let v = a[i * n + k].abs();
                if v > big {
                    (p, big) = (i, v);
                }
            }
            if big <= 1e-300 || !big.is_finite() {
                return Err(VlmError::Singular { t });
            }
            piv[k] = p;
            if p != k {
                for c in 0..n {
                    a.swap(k * n + c, p * n + c);
                }
            }
            let inv = 1.0 / a[k * n + k];
            let (top, rest) = a.split_at_mut((k + 1) * n);
            let rk = &top[k * n + k + 1..k * n + n];
            for row in rest.chunks_exact_mut(n) {
                let l = row[k] * inv;
                row[k] = l;
                if l != 0.0 {
                    for (x, y) in row[k + 1..].iter_mut().zip(rk) {
                        *x -= l * y;
                    }
                }
            }
        }
        Ok(Lu { n, a, piv })
    }

    pub(super) fn solve(&self, b: &mut [f64]) {
        let n = self.n;
        for k in 0..n {
            b.swap(k, self.piv[k]);
        }
        for i in 0..n {
            let s: f64 = (0..i).map(|k| self.a[i * n + k] * b[k]).sum();
            b[i] -= s;
        }
        for i in (0..n).rev() {
            let s: f64 = (i + 1..n).map(|k| self.a[i * n + k] * b[k]).sum();
            b[i] = (b[i] - s) / self.a[i * n + i];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lu_solves_a_small_system() {
        let a = vec![0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0];
        let lu = Lu::factor(a, 3, 0.0).unwrap();
        let mut b = vec![5.0, 3.0, 4.0]; // x = (1, 2, 1)
        lu.solve(&mut b);
        for (x, e) in b.iter().zip([1.0, 2.0, 1.0]) {
            assert!((x - e).abs() < 1e-14);
        }
        assert!(Lu::factor(vec![1.0, 2.0, 2.0, 4.0], 2, 0.0).is_err());
    }

    #[test]
    fn vector_widths_give_the_same_bits() {
        let n = 37;
        let a: Vec<f64> = (0..n * n)
            .map(|k| {
                ((k * 7919) % 101) as f64 / 50.0 - 1.0 + if k % (n + 1) == 0 { 5.0 } else { 0.0 }
            })
            .collect();
        let x = Lu::factor(a.clone(), n, 0.0).unwrap();
        let y = Lu::factor_any(a, n, 0.0).unwrap();
        assert_eq!(x.piv, y.piv);
        assert!(x
            .a
            .iter()
            .zip(&y.a)
            .all(|(p, q)| p.to_bits() == q.to_bits()));
    }
}
