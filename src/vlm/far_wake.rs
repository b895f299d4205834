//! The far wake of an exact-geometry run as a treecode: blocks of old wake
//! rings replaced by their second-order multipole expansion where they are
//! far from the point.
//!
//! The exact wake is fixed in the air: the row of rings shed at step s lies
//! between the shed lines of steps s and s − 1, carries Γ_TE(s − 1), and
//! never changes after step s except for the free-stream translation
//! (dt, 0, 0) per step. So its rows are stored once, in air coordinates
//! (frame C shifted by −s·dt·x̂ at step s), and blocks of 2^l rows aligned
//! on multiples of 2^l get their moments once, when complete.
//!
//! Expansion. A closed set of straight segments (each row is one: its rings'
//! loops, adjacent segments merged) induces, with f(r) = r/|r|³,
//! u(x) = (1/4π) Σ Γ ∫ dl × f(x − x'). About the centre c, with R = x − c
//! and ξ = x' − c: f(R − ξ) = f(R) − ξ_b ∂_b f(R) + ½ ξ_b ξ_c ∂_b∂_c f(R) −
//! …; the first term integrates to zero on closed sets, so to second order
//! u_i = (1/4π) ε_ijk (−M_jb ∂_b f_k + ½ N_jbc ∂_b∂_c f_k), with the moments
//! M_jb = Σ Γ ∫ ξ_b dl_j and N_jbc = Σ Γ ∫ ξ_b ξ_c dl_j (exact per segment).
//!
//! Error bound. The Taylor remainder of f is (1/6)(ξ·∇)³f at some point of
//! the segment, and every component of a third derivative of f is a fourth
//! directional derivative of 1/r, at most 4!/r⁵ in size (the Legendre bound
//! |∂_e1…∂_en (1/r)| ≤ n!/r^(n+1)). So a block of radius ρ (all its segment
//! ends within ρ of c) at distance r > ρ errs by at most
//! E = (1/4π)·Σ|Γ||dl|·4ρ³/(r − ρ)⁵ [v]. A block is used when ρ ≤ θ·r
//! (θ = [`VlmConfig::far_wake_theta`](super::VlmConfig::far_wake_theta)),
//! otherwise its two halves are tried: older rows in blocks of 2^l rows,
//! a single row in up to 2^3 spanwise blocks of columns. The caller only
//! passes rows whose smallest spanwise blocks pass the test at every point,
//! so no segment is ever summed directly here. Block moments come from the
//! segments (spanwise blocks of a row) or from the two halves' moments,
//! shifted exactly (blocks of rows), so no segment is stored. The bound is
//! summed over the blocks used ([`FarWake::velocity`] returns it), and
//! tested against the direct sum in the unit tests below and, for whole
//! runs, in `tests/vlm_far_wake.rs`.

use super::biot_savart::{mirror, Segs, INV_4PI};
use super::rings::lattice_segments;
use glam::DVec3;

/// Second-order multipole of a closed set of vortex segments.
#[derive(Debug, Clone, Copy)]
pub(super) struct Multipole {
    /// Expansion centre, the middle of the bounding box [s].
    c: DVec3,
    /// Bounding box of the segments [s].
    lo: DVec3,
    hi: DVec3,
    /// F[j] = Σ Γ ∫ dl_j (zero for a closed set, up to rounding) [vs²].
    f: [f64; 3],
    /// Largest distance of a segment end from c [s].
    rho: f64,
    /// Σ |Γ|·|dl| over the segments [vs²].
    strength: f64,
    /// M[j][b] = Σ Γ ∫ ξ_b dl_j [vs³].
    m: [[f64; 3]; 3],
    /// N[j][b][c] = Σ Γ ∫ ξ_b ξ_c dl_j [vs⁴].
    n: [[[f64; 3]; 3]; 3],
}

impl Multipole {
    /// No vorticity, centred in the bounding box with corners lo and hi [s].
    fn empty(lo: DVec3, hi: DVec3) -> Multipole {
        Multipole {
            c: 0.5 * (lo + hi),
            lo,
            hi,
            f: [0.0; 3],
            rho: 0.0,
            strength: 0.0,
            m: [[0.0; 3]; 3],
            n: [[[0.0; 3]; 3]; 3],
        }
    }

    /// The moments of the segments of `parts` about the middle of their
    /// bounding box.
    pub(super) fn of(parts: &[&Segs]) -> Multipole {
        let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        let ends = |s: &Segs, k: usize| {
            let a = DVec3::new(s.ax[k], s.ay[k], s.az[k]);
            (a, DVec3::new(s.dx[k], s.dy[k], s.dz[k]))
        };
        for s in parts {
            for k in 0..s.g.len() {
                let (a, d) = ends(s, k);
                lo = lo.min(a).min(a + d);
                hi = hi.max(a).max(a + d);
            }
        }
        let mut mp = Multipole::empty(lo, hi);
        let c = mp.c;
        for s in parts {
            for k in 0..s.g.len() {
                let (a, dv) = ends(s, k);
                let g = s.g[k];
                let uv = a - c;
                mp.rho = mp.rho.max(uv.length()).max((uv + dv).length());
                mp.strength += g.abs() * dv.length();
                let (u, d) = (uv.to_array(), dv.to_array());
                for j in 0..3 {
                    let gd = g * d[j];
                    mp.f[j] += gd;
                    for b in 0..3 {
                        mp.m[j][b] += gd * (u[b] + 0.5 * d[b]);
                        for e in 0..3 {
                            mp.n[j][b][e] += gd
                                * (u[b] * u[e]
                                    + 0.5 * (u[b] * d[e] + d[b] * u[e])
                                    + d[b] * d[e] / 3.0);
                        }
                    }
                }
            }
        }
        mp
    }

    /// The moments of the union of `a` and `b`, shifted to the middle of
    /// their joint bounding box (exact: with δ = c_child − c,
    /// M' = M + δ_b F_j, N' = N + δ_c M_jb + δ_b M_jc + δ_b δ_c F_j); ρ is
    /// bounded by |δ| + ρ_child.
    pub(super) fn join(a: &Multipole, b: &Multipole) -> Multipole {
        let (lo, hi) = (a.lo.min(b.lo), a.hi.max(b.hi));
        let mut mp = Multipole::empty(lo, hi);
        let c = mp.c;
        for ch in [a, b] {
            let dv = ch.c - c;
            mp.rho = mp.rho.max(dv.length() + ch.rho);
            mp.strength += ch.strength;
            let d = dv.to_array();
            for j in 0..3 {
                mp.f[j] += ch.f[j];
                for p in 0..3 {
                    mp.m[j][p] += ch.m[j][p] + d[p] * ch.f[j];
                    for q in 0..3 {
                        mp.n[j][p][q] += ch.n[j][p][q]
                            + d[q] * ch.m[j][p]
                            + d[p] * ch.m[j][q]
                            + d[p] * d[q] * ch.f[j];
                    }
                }
            }
        }
        mp
    }

    /// The expansion's velocity at x (no image) [v].
    pub(super) fn velocity(&self, x: DVec3) -> DVec3 {
        let r = (x - self.c).to_array();
        let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
        let ir2 = 1.0 / r2;
        let ir3 = ir2 * ir2.sqrt();
        let ir5 = ir3 * ir2;
        let ir7 = ir5 * ir2;
        let mut w = [[0.0; 3]; 3];
        for (wj, (m, n)) in w.iter_mut().zip(self.m.iter().zip(&self.n)) {
            let mr = m[0] * r[0] + m[1] * r[1] + m[2] * r[2];
            let p: [f64; 3] =
                std::array::from_fn(|k| n[k][0] * r[0] + n[k][1] * r[1] + n[k][2] * r[2]);
            let tr = n[0][0] + n[1][1] + n[2][2];
            let q = p[0] * r[0] + p[1] * r[1] + p[2] * r[2];
            for k in 0..3 {
                let t1 = m[k] * ir3 - 3.0 * mr * r[k] * ir5;
                let t2 = -3.0 * (2.0 * p[k] + tr * r[k]) * ir5 + 15.0 * q * r[k] * ir7;
                wj[k] = -t1 + 0.5 * t2;
            }
        }
        INV_4PI * DVec3::new(w[1][2] - w[2][1], w[2][0] - w[0][2], w[0][1] - w[1][0])
    }

    /// The bound E of the module notes at distance `r` from the centre [v].
    pub(super) fn error_bound(&self, r: f64) -> f64 {
        if r <= self.rho {
            return f64::INFINITY;
        }
        INV_4PI * self.strength * 4.0 * self.rho.powi(3) / (r - self.rho).powi(5)
    }
}

/// Depth of the spanwise split of a row: up to 2^3 blocks of columns.
const COL_DEPTH: usize = 3;

/// The rows of an exact wake in air coordinates and their block moments.
#[derive(Default)]
pub(super) struct FarWake {
    /// Depth of the spanwise split (≤ [`COL_DEPTH`], 2^depth ≤ spanwise).
    depth: usize,
    /// Row i (shed at step i + 1): its spanwise blocks as a binary heap
    /// (0: the whole row; children of n: 2n + 1, 2n + 2).
    cols: Vec<Vec<Multipole>>,
    /// Smallest x of each row [s, air coordinates].
    x_min: Vec<f64>,
    /// levels[l][b]: the rows b·2^l .. (b+1)·2^l (level 0: cols[b][0]).
    levels: Vec<Vec<Multipole>>,
}

impl FarWake {
    /// An empty wake with room for `rows` rows (so that its vectors are
    /// never reallocated, and the memory count holds them once).
    pub(super) fn with_capacity(rows: usize) -> FarWake {
        FarWake {
            depth: 0,
            cols: Vec::with_capacity(rows),
            x_min: Vec::with_capacity(rows),
            levels: (0..=rows.max(1).ilog2())
                .map(|l| Vec::with_capacity(rows >> l))
                .collect(),
        }
    }

    /// Rows stored.
    pub(super) fn len(&self) -> usize {
        self.cols.len()
    }

    /// Smallest x of row i in air coordinates [s].
    pub(super) fn x_min(&self, i: usize) -> f64 {
        self.x_min[i]
    }

    /// Largest radius of row i's leaf blocks [s]: a row at least ρ/θ from
    /// a point is summed through its expansions alone.
    pub(super) fn row_radius(&self, i: usize) -> f64 {
        let first = (1 << self.depth) - 1;
        self.cols[i][first..]
            .iter()
            .map(|m| m.rho)
            .fold(0.0, f64::max)
    }

    /// Appends the next row, between `front` (the newer shed line) and
    /// `back` (air coordinates), of circulations `gam` (ns); completes
    /// the blocks it closes.
    pub(super) fn push(&mut self, front: &[DVec3], back: &[DVec3], gam: &[f64]) {
        let ns = gam.len();
        if self.cols.is_empty() {
            self.depth = COL_DEPTH.min(ns.ilog2() as usize);
        }
        // Heap nodes and their column ranges.
        let nodes = (2 << self.depth) - 1;
        let mut range = vec![(0, ns); nodes];
        for n in 1..nodes {
            let (lo, hi) = range[(n - 1) / 2];
            let mid = (lo + hi) / 2;
            range[n] = if n % 2 == 1 { (lo, mid) } else { (mid, hi) };
        }
        let block = |(lo, hi): (usize, usize)| {
            let mut lines = Vec::with_capacity(2 * (hi - lo + 1));
            lines.extend_from_slice(&front[lo..=hi]);
            lines.extend_from_slice(&back[lo..=hi]);
            let mut segs = Segs::default();
            lattice_segments(&lines, &gam[lo..hi], hi - lo, false, &mut segs);
            segs
        };
        let cols: Vec<Multipole> = range.iter().map(|&r| Multipole::of(&[&block(r)])).collect();
        self.x_min.push(
            front
                .iter()
                .chain(back)
                .map(|p| p.x)
                .fold(f64::INFINITY, f64::min),
        );
        if self.levels.is_empty() {
            self.levels.push(Vec::new());
        }
        self.levels[0].push(cols[0]);
        self.cols.push(cols);
        let i = self.cols.len() - 1;
        let mut l = 1;
        while (i + 1) % (1 << l) == 0 {
            if self.levels.len() <= l {
                self.levels.push(Vec::new());
            }
            let b = i >> l;
            let below = &self.levels[l - 1];
            let joined = Multipole::join(&below[2 * b], &below[2 * b + 1]);
            self.levels[l].push(joined);
            l += 1;
        }
    }

    /// Velocity at `x` (air coordinates) of rows 0..`rows` and their mirror
    /// image, with θ as opening criterion; adds the error bound of the
    /// blocks used to `bound` [v].
    pub(super) fn velocity(&self, x: DVec3, rows: usize, theta: f64, bound: &mut f64) -> DVec3 {
        let rows = rows.min(self.len());
        let mut u = DVec3::ZERO;
        let mut w = DVec3::ZERO;
        let xm = mirror(x);
        let mut start = 0;
        for l in (0..self.levels.len()).rev() {
            if rows - start >= 1 << l {
                let b = start >> l;
                self.block(x, l, b, theta, &mut u, bound);
                self.block(xm, l, b, theta, &mut w, bound);
                start += 1 << l;
            }
        }
        u + mirror(w)
    }

    fn block(&self, x: DVec3, l: usize, b: usize, theta: f64, acc: &mut DVec3, bound: &mut f64) {
        let node = &self.levels[l][b];
        let r = (x - node.c).length();
        if node.rho <= theta * r {
            *acc += node.velocity(x);
            *bound += node.error_bound(r);
        } else if l == 0 {
            if self.depth == 0 {
                *acc += node.velocity(x);
                *bound += node.error_bound(r);
            } else {
                self.col(x, b, 0, theta, acc, bound);
            }
        } else {
            self.block(x, l - 1, 2 * b, theta, acc, bound);
            self.block(x, l - 1, 2 * b + 1, theta, acc, bound);
        }
    }
}

impl FarWake {
    /// Row i's heap node n, not accepted at x: its children. A leaf is
    /// always expanded: [`ExactRun`](super::exact) only passes rows at
    /// least ρ_leaf/θ from every point, where every leaf is accepted.
    fn col(&self, x: DVec3, i: usize, n: usize, theta: f64, acc: &mut DVec3, bound: &mut f64) {
        let first = (1 << self.depth) - 1;
        for c in [2 * n + 1, 2 * n + 2] {
            let node = &self.cols[i][c];
            let r = (x - node.c).length();
            if c >= first || node.rho <= theta * r {
                *acc += node.velocity(x);
                *bound += node.error_bound(r);
            } else {
                self.col(x, i, c, theta, acc, bound);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vlm::biot_savart::bs;

    /// Velocity at x of segments `s` (no image) [v].
    fn direct(s: &Segs, x: DVec3) -> DVec3 {
        let mut v = [0.0; 3];
        for k in 0..s.g.len() {
            let u = bs(
                x.x, x.y, x.z, s.ax[k], s.ay[k], s.az[k], s.dx[k], s.dy[k], s.dz[k],
            );
            for (vi, ui) in v.iter_mut().zip(u) {
                *vi += s.g[k] * ui;
            }
        }
        DVec3::from_array(v)
    }

    /// A wavy sheet of `rows` rows of 6 rings with smoothly varying Γ, as a
    /// wake: row i between lines x = 0.3·i and 0.3·(i + 1).
    fn sheet(rows: usize) -> (FarWake, Vec<Segs>) {
        let ns = 6;
        let line = |i: usize| -> Vec<DVec3> {
            (0..=ns)
                .map(|j| {
                    let y = j as f64 / ns as f64;
                    let x = 0.3 * i as f64 + 0.02 * y;
                    DVec3::new(x, y, 0.1 * (0.7 * i as f64).sin() * y)
                })
                .collect()
        };
        let mut w = FarWake::default();
        let mut all = vec![];
        for i in 0..rows {
            let gam: Vec<f64> = (0..ns)
                .map(|j| {
                    0.05 * (1.0 + 0.3 * (0.5 * i as f64).cos()) * (1.0 - (j as f64 / 6.0).powi(2))
                })
                .collect();
            w.push(&line(i), &line(i + 1), &gam);
            let mut lines = line(i);
            lines.extend(line(i + 1));
            let mut segs = Segs::default();
            lattice_segments(&lines, &gam, ns, false, &mut segs);
            all.push(segs);
        }
        (w, all)
    }

    fn all_direct(segs: &[Segs], x: DVec3, rows: usize) -> DVec3 {
        let (mut u, mut v) = (DVec3::ZERO, DVec3::ZERO);
        for r in &segs[..rows] {
            u += direct(r, x);
            v += direct(r, mirror(x));
        }
        u + mirror(v)
    }

    #[test]
    fn expansion_error_is_within_its_bound_and_falls_as_the_cube() {
        let (_, segs) = sheet(8);
        let parts: Vec<&Segs> = segs.iter().collect();
        let mp = Multipole::of(&parts);
        let mut errs = vec![];
        for d in [4.0, 8.0, 16.0] {
            let x = mp.c + DVec3::new(-d, 0.3 * d, 0.2 * d);
            let exact: DVec3 = parts.iter().map(|r| direct(r, x)).sum();
            let e = (mp.velocity(x) - exact).length();
            assert!(e <= mp.error_bound((x - mp.c).length()), "{d}: {e}");
            errs.push(e);
        }
        // Third order: each doubling of the distance divides the error by
        // 2^5 = 32 (relative to a velocity falling as 2^3); allow 16.
        assert!(
            errs[0] / errs[1] > 16.0 && errs[1] / errs[2] > 16.0,
            "{errs:?}"
        );
    }

    #[test]
    fn a_multipole_takes_the_bytes_the_memory_count_assumes() {
        assert_eq!(std::mem::size_of::<Multipole>(), 400);
    }

    #[test]
    fn joined_moments_equal_the_moments_of_the_union() {
        let (w, segs) = sheet(4);
        let direct = Multipole::of(&segs.iter().collect::<Vec<_>>());
        let joined = w.levels[2][0];
        let x = DVec3::new(-3.0, 0.2, 0.4);
        let (a, b) = (direct.velocity(x), joined.velocity(x));
        assert!((a - b).length() <= 1e-13 * a.length(), "{a} {b}");
        assert!(joined.rho >= direct.rho && joined.rho <= 1.5 * direct.rho);
    }

    #[test]
    fn treecode_matches_the_direct_sum_within_the_bound() {
        // Points ahead of the sheet by at least 1.2 (the leaves' radius is
        // about 0.16, so every leaf is within ρ/r ≤ 0.14).
        let (w, segs) = sheet(37);
        for (x, rows) in [
            (DVec3::new(-1.2, 0.4, 0.05), 37),
            (DVec3::new(-1.5, 0.9, -0.2), 20),
            (DVec3::new(-4.0, 0.5, 0.3), 37),
        ] {
            let exact = all_direct(&segs, x, rows);
            let mut errs = vec![];
            for theta in [0.15, 0.3] {
                let mut bound = 0.0;
                let u = w.velocity(x, rows, theta, &mut bound);
                let e = (u - exact).length();
                assert!(e <= bound, "{x} θ {theta}: {e} > {bound}");
                errs.push(e / exact.length());
            }
            // Relative errors measured 1e-6 to 2e-4; a smaller θ is closer.
            // The far sheet's velocity is a sum of dipole fields of
            // alternating sign, so its relative error exceeds each block's
            // (measured 0.3–1.1 % at θ = 0.15, 1–6 % at θ = 0.3; in a run
            // the far wake is a small part of the induced velocity).
            assert!(errs[0] < errs[1] && errs[0] < 0.015, "{x}: {errs:?}");
        }
    }
}
