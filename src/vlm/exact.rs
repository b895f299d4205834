//! Exact geometry: the mesh moved with the exact rotations every step and a
//! wake fixed in the air.

use super::biot_savart::Segs;
use super::error::check;
use super::far_wake::FarWake;
use super::lu::Lu;
use super::mesh::Mesh;
use super::parallel::par_chunks;
use super::rings::{influence, lattice_segments, self_indices};
use super::unsteady::{wake_lattice_rows, ForcePointVelocities};
use super::VlmError;
use crate::kinematics::WingState;
use glam::DVec3;

/// Whether two states give the same wing shape (only the heave differs), so
/// that the exact influence matrix can be reused.
fn same_shape(a: &WingState, b: &WingState) -> bool {
    (
        a.root_twist,
        a.twist_gradient,
        a.pitch,
        a.flap_angle,
        a.sweep,
    ) == (
        b.root_twist,
        b.twist_gradient,
        b.pitch,
        b.flap_angle,
        b.sweep,
    )
}

/// State carried between the steps of an exact-geometry run.
pub(super) struct ExactRun {
    lu: Option<(Lu, WingState)>,
    wake: Segs,
    wing: Segs,
    /// The shed line of every past step, in frame C.
    pub(super) shed: Vec<Vec<DVec3>>,
    /// The wake's rows in air coordinates, for the treecode.
    far: FarWake,
    /// Largest error bound of the far-wake velocities so far [v].
    pub(super) far_bound: f64,
}

impl ExactRun {
    /// A run of `steps` time steps; `theta` > 0 keeps a far wake for the
    /// treecode.
    pub(super) fn new(steps: usize, theta: f64) -> ExactRun {
        ExactRun {
            lu: None,
            wake: Segs::default(),
            wing: Segs::default(),
            shed: Vec::new(),
            far: FarWake::with_capacity(if theta > 0.0 { steps } else { 0 }),
            far_bound: 0.0,
        }
    }

    /// Solves step k (time t, step dt, far-wake criterion θ) for `gam`
    /// (rhs holds the kinematic part on entry).
    pub(super) fn step(
        &mut self,
        (nc, ns): (usize, usize),
        m: &Mesh,
        state: &WingState,
        gte: &[Vec<f64>],
        (k, t, dt, theta): (usize, f64, f64, f64),
        rhs: &mut [f64],
    ) -> Result<ForcePointVelocities, VlmError> {
        let n = nc * ns;
        // Wake-induced velocities at the collocation, lead and side points.
        let pts: Vec<DVec3> = [&m.pos.coll, &m.pos.lead, &m.pos.side]
            .into_iter()
            .flatten()
            .copied()
            .collect();
        let vw = self.wake_velocities(m, gte, (k, dt), theta, &pts);
        for (r, (v, &nv)) in rhs.iter_mut().zip(vw.iter().zip(&m.normal)) {
            *r -= v.dot(nv);
        }
        if !self.lu.as_ref().is_some_and(|(_, s)| same_shape(s, state)) {
            let a = influence(&m.pos.g, (nc, ns), &m.pos.coll, &m.normal, None, false);
            self.lu = Some((Lu::factor(a, n, t)?, *state));
        }
        if let Some((lu, _)) = &self.lu {
            lu.solve(rhs);
        }
        check(rhs, t)?;
        self.wing.clear();
        lattice_segments(&m.pos.g, rhs, ns, false, &mut self.wing);
        let (sl, ss) = self_indices(nc, ns);
        let ind = |i: usize, p: DVec3, k: usize| self.wing.velocity_skip(p, k) + vw[i];
        let v_lead = (0..n).map(|p| ind(n + p, m.pos.lead[p], sl[p])).collect();
        let v_side = (0..n)
            .map(|p| ind(2 * n + p, m.pos.side[p], ss[p]))
            .collect();
        self.shed.push(m.pos.g[nc * (ns + 1)..].to_vec());
        Ok((v_lead, v_side))
    }

    /// Velocities at `pts` of the wake at step k (whose rows are Γ_TE of
    /// the earlier steps, `gte`): the rows near the wing summed directly,
    /// as one lattice; the older rows, every one of which is at least
    /// ρ_row/θ downstream of every point, through the treecode of
    /// [`FarWake`] (none when θ = 0: the direct sum of the whole wake).
    fn wake_velocities(
        &mut self,
        m: &Mesh,
        gte: &[Vec<f64>],
        (k, dt): (usize, f64),
        theta: f64,
        pts: &[DVec3],
    ) -> Vec<DVec3> {
        let nc = m.pos.g.len() / m.pos.te.len() - 1;
        let te_now = &m.pos.g[nc * m.pos.te.len()..];
        if k == 0 {
            return vec![DVec3::ZERO; pts.len()];
        }
        if theta > 0.0 {
            // Row k − 1 (0-based), shed now: between the current shed line
            // and the previous one, in air coordinates.
            let air = |line: &[DVec3], s: usize| -> Vec<DVec3> {
                line.iter()
                    .map(|&p| p - DVec3::X * (s as f64 * dt))
                    .collect()
            };
            let front = air(te_now, k);
            let back = air(&self.shed[k - 1], k - 1);
            self.far.push(&front, &back, &gte[k - 1]);
        }
        // Far rows: the oldest `far` rows, each at least ρ_row/θ behind the
        // points (in x alone, a lower bound of the distance).
        let far = if theta > 0.0 {
            let x_max = pts.iter().map(|p| p.x).fold(f64::NEG_INFINITY, f64::max);
            let shift = k as f64 * dt;
            (0..self.far.len())
                .take_while(|&i| {
                    self.far.x_min(i) + shift - x_max >= self.far.row_radius(i) / theta
                })
                .count()
        } else {
            0
        };
        let near = k - far;
        let shed = &self.shed;
        let (lines, gam) = wake_lattice_rows(te_now, |i| &shed[i], gte, (k, near), dt);
        self.wake.clear();
        let ns = m.pos.te.len() - 1;
        lattice_segments(&lines, &gam, ns, false, &mut self.wake);
        // Near rows and far rows at each point, the points spread over
        // threads natively. Work in kernel evaluations: two per segment
        // (the image), about 64 per block used of the treecode.
        let shift = DVec3::X * (k as f64 * dt);
        let (fw, near_segs) = (&self.far, &self.wake);
        let levels = (usize::BITS - far.leading_zeros()) as usize;
        let work = pts.len() * (2 * near_segs.g.len() + 64 * 2 * 8 * levels);
        let res = par_chunks(pts.len(), work, |lo, hi| {
            let mut v = near_segs.velocities_here(&pts[lo..hi]);
            let mut bound = 0.0f64;
            if far > 0 {
                for (vi, &p) in v.iter_mut().zip(&pts[lo..hi]) {
                    let mut b = 0.0;
                    *vi += fw.velocity(p - shift, far, theta, &mut b);
                    bound = bound.max(b);
                }
            }
            v.into_iter().map(|u| (u, bound)).collect()
        });
        let v: Vec<DVec3> = res
            .into_iter()
            .map(|(u, b)| {
                self.far_bound = self.far_bound.max(b);
                u
            })
            .collect();
        v
    }
}
