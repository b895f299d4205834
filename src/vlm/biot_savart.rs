//! Biot–Savart kernels of straight and semi-infinite vortex segments, with
//! the left wing's image.
//! References to K&P are to Katz & Plotkin, *Low-Speed Aerodynamics*, 2nd
//! ed. (2001).

use super::parallel::par_chunks;
use glam::DVec3;
use std::f64::consts::PI;

// ---------------------------------------------------------------------------
// Biot–Savart kernels (K&P §10.4.5, eq. 10.115), unit circulation.
// ---------------------------------------------------------------------------

pub(super) const INV_4PI: f64 = 0.25 / PI;
/// Vortex core radius squared [s²] (radius 1e-8 s, far below the smallest
/// mesh spacing, 3e-5 at 200 cosine panels). It only regularises points on
/// a segment's line, where rounding would otherwise give 0/0; a point on
/// the extension of a segment then feels nothing, as it should. Segments
/// are never evaluated at their own midpoints: the callers skip them.
pub(super) const CORE2: f64 = 1e-16;
/// Keeps the denominators positive (and their products normal) for
/// degenerate segments and points at a segment end.
pub(super) const TINY: f64 = 1e-150;

/// Velocity at p of the straight segment a → a + d of unit circulation.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn bs(
    px: f64,
    py: f64,
    pz: f64,
    ax: f64,
    ay: f64,
    az: f64,
    dx: f64,
    dy: f64,
    dz: f64,
) -> [f64; 3] {
    let (r1x, r1y, r1z) = (px - ax, py - ay, pz - az);
    let (r2x, r2y, r2z) = (r1x - dx, r1y - dy, r1z - dz);
    let cx = r1y * r2z - r1z * r2y;
    let cy = r1z * r2x - r1x * r2z;
    let cz = r1x * r2y - r1y * r2x;
    let c2 = cx * cx + cy * cy + cz * cz;
    let l2 = dx * dx + dy * dy + dz * dz;
    let n1 = (r1x * r1x + r1y * r1y + r1z * r1z).sqrt();
    let n2 = (r2x * r2x + r2y * r2y + r2z * r2z).sqrt();
    let num = (dx * r1x + dy * r1y + dz * r1z) * n2 - (dx * r2x + dy * r2y + dz * r2z) * n1;
    let s = INV_4PI * num / ((c2 + CORE2 * l2 + TINY) * (n1 * n2 + TINY));
    [s * cx, s * cy, s * cz]
}

/// Velocity at p of the semi-infinite line from a along +x, unit circulation.
#[inline(always)]
pub(super) fn bs_semi(p: DVec3, a: DVec3) -> DVec3 {
    let r = p - a;
    let c2 = r.y * r.y + r.z * r.z;
    let n = r.length();
    let s = INV_4PI * (n + r.x) / ((c2 + CORE2 + TINY) * (n + TINY));
    DVec3::new(0.0, -r.z * s, r.y * s)
}

/// Mirror image y → −y.
#[inline]
pub(super) fn mirror(p: DVec3) -> DVec3 {
    DVec3::new(p.x, -p.y, p.z)
}

/// Straight vortex segments of the right wing (structure of arrays). Every
/// sum below adds the left wing's mirror image: the image of a → b with
/// circulation Γ is a' → b' with −Γ, whose velocity at p is M·K(Mp), with
/// M = diag(1, −1, 1).
#[derive(Default)]
pub(super) struct Segs {
    pub(super) ax: Vec<f64>,
    pub(super) ay: Vec<f64>,
    pub(super) az: Vec<f64>,
    pub(super) dx: Vec<f64>,
    pub(super) dy: Vec<f64>,
    pub(super) dz: Vec<f64>,
    pub(super) g: Vec<f64>,
}

impl Segs {
    pub(super) fn push(&mut self, a: DVec3, b: DVec3, g: f64) {
        let d = b - a;
        self.ax.push(a.x);
        self.ay.push(a.y);
        self.az.push(a.z);
        self.dx.push(d.x);
        self.dy.push(d.y);
        self.dz.push(d.z);
        self.g.push(g);
    }

    pub(super) fn clear(&mut self) {
        for v in [
            &mut self.ax,
            &mut self.ay,
            &mut self.az,
            &mut self.dx,
            &mut self.dy,
            &mut self.dz,
            &mut self.g,
        ] {
            v.clear();
        }
    }

    /// Velocities at many points, segments in cache-sized blocks.
    pub(super) fn velocities(&self, pts: &[DVec3]) -> Vec<DVec3> {
        par_chunks(pts.len(), pts.len() * self.g.len(), |lo, hi| {
            self.velocities_here(&pts[lo..hi])
        })
    }

    /// [`Segs::velocities`] on the calling thread.
    pub(super) fn velocities_here(&self, pts: &[DVec3]) -> Vec<DVec3> {
        const SB: usize = 512;
        let n = self.g.len();
        let mut out = vec![DVec3::ZERO; pts.len()];
        for c in (0..n).step_by(SB) {
            for (o, &p) in out.iter_mut().zip(pts) {
                *o += self.velocity_range(p, c, c + SB);
            }
        }
        out
    }

    /// Velocity at p induced by all segments but `skip` (the segment p is
    /// the midpoint of) and their mirror images.
    pub(super) fn velocity_skip(&self, p: DVec3, skip: usize) -> DVec3 {
        self.velocity_range(p, 0, skip) + self.velocity_range(p, skip + 1, self.g.len())
    }

    /// Velocity at p induced by segments lo..hi and their images.
    ///
    /// On x86-64 with AVX2 (detected at run time) the same loop is compiled
    /// for 4-wide vectors: the same IEEE operations in the same order, so
    /// the same bits as the 2-wide SSE2 baseline (no FMA contraction; tested
    /// below). In wasm built with `+simd128` the loop uses 2-wide SIMD.
    pub(super) fn velocity_range(&self, p: DVec3, lo: usize, hi: usize) -> DVec3 {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            return unsafe { self.velocity_range_avx2(p, lo, hi) };
        }
        self.velocity_range_any(p, lo, hi)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn velocity_range_avx2(&self, p: DVec3, lo: usize, hi: usize) -> DVec3 {
        self.velocity_range_any(p, lo, hi)
    }

    #[inline(always)]
    fn velocity_range_any(&self, p: DVec3, lo: usize, hi: usize) -> DVec3 {
        let hi = hi.min(self.g.len());
        let lo = lo.min(hi);
        let (ax, ay, az) = (&self.ax[lo..hi], &self.ay[lo..hi], &self.az[lo..hi]);
        let (dx, dy, dz, g) = (
            &self.dx[lo..hi],
            &self.dy[lo..hi],
            &self.dz[lo..hi],
            &self.g[lo..hi],
        );
        // Blocks: a branch-free map into small buffers, which the compiler
        // vectorises, then plain sums (a loop accumulating directly would
        // stay scalar: floating-point sums are never reassociated).
        const B: usize = 64;
        let mut v = [0.0f64; 3];
        let mut buf = [[0.0f64; B]; 3];
        let mut c = 0;
        while c < hi - lo {
            let e = (c + B).min(hi - lo);
            let len = e - c;
            let [bx, by, bz] = &mut buf;
            let (bx, by, bz) = (&mut bx[..len], &mut by[..len], &mut bz[..len]);
            let (ax, ay, az) = (&ax[c..e], &ay[c..e], &az[c..e]);
            let (dx, dy, dz, g) = (&dx[c..e], &dy[c..e], &dz[c..e], &g[c..e]);
            for l in 0..len {
                let u = bs(p.x, p.y, p.z, ax[l], ay[l], az[l], dx[l], dy[l], dz[l]);
                let w = bs(p.x, -p.y, p.z, ax[l], ay[l], az[l], dx[l], dy[l], dz[l]);
                bx[l] = g[l] * (u[0] + w[0]);
                by[l] = g[l] * (u[1] - w[1]);
                bz[l] = g[l] * (u[2] + w[2]);
            }
            for (vi, b) in v.iter_mut().zip(&buf) {
                *vi += b[..len].iter().sum::<f64>();
            }
            c = e;
        }
        DVec3::from_array(v)
    }

    /// out[k] = n·(velocity at p of unit segment k and its image); AVX2
    /// as [`Segs::velocity_range`].
    pub(super) fn unit_normals(&self, p: DVec3, nrm: DVec3, out: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            return unsafe { self.unit_normals_avx2(p, nrm, out) };
        }
        self.unit_normals_any(p, nrm, out)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn unit_normals_avx2(&self, p: DVec3, nrm: DVec3, out: &mut [f64]) {
        self.unit_normals_any(p, nrm, out)
    }

    #[inline(always)]
    fn unit_normals_any(&self, p: DVec3, nrm: DVec3, out: &mut [f64]) {
        let n = self.g.len().min(out.len());
        let (ax, ay, az) = (&self.ax[..n], &self.ay[..n], &self.az[..n]);
        let (dx, dy, dz) = (&self.dx[..n], &self.dy[..n], &self.dz[..n]);
        for (k, o) in out[..n].iter_mut().enumerate() {
            let u = bs(p.x, p.y, p.z, ax[k], ay[k], az[k], dx[k], dy[k], dz[k]);
            let w = bs(p.x, -p.y, p.z, ax[k], ay[k], az[k], dx[k], dy[k], dz[k]);
            *o = nrm.x * (u[0] + w[0]) + nrm.y * (u[1] - w[1]) + nrm.z * (u[2] + w[2]);
        }
    }
}

/// Velocity at p of a semi-infinite leg and its image, unit circulation.
pub(super) fn leg_pair(p: DVec3, a: DVec3) -> DVec3 {
    let u = bs_semi(p, a);
    let w = bs_semi(mirror(p), a);
    u + mirror(w)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vector_widths_give_the_same_bits() {
        let mut segs = Segs::default();
        for k in 0..150 {
            let a = DVec3::new(
                0.1 * k as f64,
                (0.37 * k as f64).sin(),
                0.05 * (k % 7) as f64,
            );
            let d = DVec3::new(0.02, 0.1 + 0.01 * (k % 5) as f64, -0.01);
            segs.push(a, a + d, 1.0 + 0.1 * (k as f64).cos());
        }
        let p = DVec3::new(0.7, 0.3, 0.02);
        let nrm = DVec3::new(0.1, 0.05, 1.0).normalize();
        let base = segs.velocity_range_any(p, 3, 140);
        let mut a = vec![0.0; 150];
        segs.unit_normals_any(p, nrm, &mut a);
        let mut b = vec![0.0; 150];
        segs.unit_normals(p, nrm, &mut b);
        assert_eq!(
            base.to_array().map(f64::to_bits),
            segs.velocity_range(p, 3, 140).to_array().map(f64::to_bits)
        );
        assert_eq!(
            a.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            b.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
    }

    #[test]
    fn segment_kernel_matches_infinite_line_and_vanishes_on_its_line() {
        // A long segment approximates the infinite line Γ/(2πh).
        let v = bs(0.0, 0.0, 0.5, -1e4, 0.0, 0.0, 2e4, 0.0, 0.0);
        assert!((v[1].abs() - 1.0 / (2.0 * PI * 0.5)).abs() < 1e-6);
        // On the segment itself and on its extension: zero.
        let on = bs(0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0);
        let ext = bs(2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0);
        assert!(on.iter().chain(&ext).all(|c| c.abs() < 1e-6));
        // Semi-infinite line: half the infinite line abreast of its start.
        let w = bs_semi(DVec3::new(0.0, 0.5, 0.0), DVec3::ZERO);
        assert!((w.z - 0.5 / (2.0 * PI * 0.5)).abs() < 1e-12);
    }
}
