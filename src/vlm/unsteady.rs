//! The unsteady march: impulsive start, one row of wake rings shed per step,
//! loads at every step and means over the last cycle.

use super::exact::ExactRun;
use super::loads::loads;
use super::mesh::{mesh_at, Planform};
use super::result::strips;
use super::rings::lattice_energy;
use super::small_amplitude::SmallModel;
use super::{Geometry, Motion, VlmConfig, VlmError, VlmHistory, VlmLoads, VlmResult};
use glam::DVec3;
use std::f64::consts::PI;

/// The wake lattice at step k: L_0 = the current shed line `te_now`, then
/// L_m = the line shed at step k − m (`shed(k − m)`) convected by m·dt, and
/// the ring strengths: ring m carries Γ_TE(k − m) (K&P §13.12).
pub(super) fn wake_lattice<'a>(
    te_now: &[DVec3],
    shed: impl Fn(usize) -> &'a [DVec3],
    gte: &[Vec<f64>],
    k: usize,
    dt: f64,
) -> (Vec<DVec3>, Vec<f64>) {
    wake_lattice_rows(te_now, shed, gte, (k, k), dt)
}

/// The first `rows` (≤ k) rows of [`wake_lattice`] at step k: lines L_0 to
/// L_rows. Its last line closes the rings, so the rest of the wake is a
/// closed lattice too.
pub(super) fn wake_lattice_rows<'a>(
    te_now: &[DVec3],
    shed: impl Fn(usize) -> &'a [DVec3],
    gte: &[Vec<f64>],
    (k, rows): (usize, usize),
    dt: f64,
) -> (Vec<DVec3>, Vec<f64>) {
    let mut lines = te_now.to_vec();
    let mut gam = Vec::with_capacity(rows * te_now.len());
    for m in 1..=rows.min(k) {
        let dx = DVec3::X * (m as f64 * dt);
        lines.extend(shed(k - m).iter().map(|&p| p + dx));
        gam.extend_from_slice(&gte[k - m]);
    }
    (lines, gam)
}

/// Induced velocities at the lead and side points of one step.
pub(super) type ForcePointVelocities = (Vec<DVec3>, Vec<DVec3>);

/// State of an unsteady run between its steps.
pub(super) struct Unsteady {
    /// Time steps of the run (the solution at t = 0 is one more).
    pub(super) steps: usize,
    /// Time steps per cycle (the averaging window).
    spc: usize,
    /// Whether the wake energy is wanted.
    wake_energy: bool,
    /// The next step, 0..=steps (steps + 1 when done).
    pub(super) k: usize,
    dt: f64,
    shed_off: Vec<DVec3>,
    scale: f64,
    small: Option<SmallModel>,
    exact: ExactRun,
    history: VlmHistory,
    /// Γ of the trailing-edge rings at every step so far.
    gte: Vec<Vec<f64>>,
    /// Γ at the last two steps.
    prev: [Vec<f64>; 2],
    /// Lattice kinetic energy at the start and the end of the last cycle.
    energy: [f64; 2],
    /// Γ of the current step.
    gam: Vec<f64>,
    wbuf: Vec<f64>,
}

impl Unsteady {
    pub(super) fn new(cfg: &VlmConfig, pf: &Planform) -> Result<Unsteady, VlmError> {
        let (ns, n) = (pf.ns, pf.panels());
        let spc = cfg.steps_per_cycle;
        let steps = spc * cfg.cycles;
        let dt = 2.0 * PI / (cfg.omega * spc as f64);
        let small = match cfg.geometry {
            Geometry::SmallAmplitude => Some(SmallModel::new(pf, dt, cfg.wake_offset, steps)?),
            Geometry::Exact => None,
        };
        Ok(Unsteady {
            steps,
            spc,
            wake_energy: cfg.wake_energy,
            k: 0,
            dt,
            shed_off: vec![DVec3::X * (cfg.wake_offset * dt); ns + 1],
            scale: 0.5 * cfg.aspect_ratio,
            small,
            exact: ExactRun::new(
                if cfg.geometry == Geometry::Exact {
                    steps
                } else {
                    0
                },
                cfg.far_wake_theta,
            ),
            history: VlmHistory::default(),
            gte: Vec::with_capacity(steps + 1),
            prev: [vec![], vec![]],
            energy: [0.0; 2],
            gam: vec![0.0; n],
            wbuf: vec![0.0; 2 * n],
        })
    }

    /// Solves step k (< steps + 1) and records its loads.
    pub(super) fn step(
        &mut self,
        cfg: &VlmConfig,
        pf: &Planform,
        motion: &dyn Motion,
    ) -> Result<(), VlmError> {
        let (nc, ns, n) = (pf.nc, pf.ns, pf.panels());
        let (k, dt, spc, steps) = (self.k, self.dt, cfg.steps_per_cycle, self.steps);
        let t = k as f64 * dt;
        let (m, state) = mesh_at(pf, motion, t, cfg.omega, &self.shed_off)?;
        let gam = &mut self.gam;
        for (p, g) in gam.iter_mut().enumerate() {
            *g = -(DVec3::X - m.vel.coll[p]).dot(m.normal[p]);
        }
        let (v_lead, v_side) = match &mut self.small {
            Some(sm) => sm.step(ns, &self.gte, (k, t), gam, &mut self.wbuf)?,
            None => self.exact.step(
                (nc, ns),
                &m,
                &state,
                &self.gte,
                (k, t, dt, cfg.far_wake_theta),
                gam,
            )?,
        };
        // ∂Γ/∂t: second-order backward difference (first order at k = 1).
        let prev = &self.prev;
        let dgdt: Vec<f64> = match k {
            0 => vec![0.0; n],
            1 => (0..n).map(|p| (gam[p] - prev[1][p]) / dt).collect(),
            _ => (0..n)
                .map(|p| (3.0 * gam[p] - 4.0 * prev[1][p] + prev[0][p]) / (2.0 * dt))
                .collect(),
        };
        let l = loads(pf, &m, &v_lead, &v_side, gam, Some(&dgdt), self.scale);
        l.finite(t)?;
        self.history.push(t, &l);
        if cfg.wake_energy && (k == steps - spc || k == steps) {
            // Influence geometry: planar mesh and wake, or the exact ones.
            let inf = self.small.as_ref().map_or(&m.pos, |s| &s.q);
            let te_now = &inf.g[nc * (ns + 1)..];
            let (wl, wg) = match &self.small {
                Some(_) => wake_lattice(te_now, |_| te_now, &self.gte, k, dt),
                None => wake_lattice(te_now, |i| &self.exact.shed[i], &self.gte, k, dt),
            };
            let mut lines = inf.g[..nc * (ns + 1)].to_vec();
            lines.extend(wl);
            let mut g = gam.clone();
            g.extend(wg);
            self.energy[usize::from(k == steps)] = lattice_energy(&lines, &g, ns) * self.scale;
        }
        self.gte.push(gam[(nc - 1) * ns..].to_vec());
        self.prev = [std::mem::take(&mut self.prev[1]), gam.clone()];
        self.k += 1;
        Ok(())
    }

    /// The result after the last step (takes the history).
    pub(super) fn result(&mut self, pf: &Planform) -> VlmResult {
        let (steps, spc, dt) = (self.steps, self.spc, self.dt);
        let history = std::mem::take(&mut self.history);
        let mut mean = VlmLoads::default();
        for k in steps + 1 - spc..=steps {
            if let Some(s) = history.sample(k) {
                mean.add_scaled(&s, 1.0 / spc as f64);
            }
        }
        let period = spc as f64 * dt;
        let (strip_y, strip_circulation) = strips(pf, &self.gam);
        VlmResult {
            history,
            mean,
            window: ((steps - spc) as f64 * dt, steps as f64 * dt),
            trefftz_drag: None,
            far_wake_error_bound: (self.small.is_none() && self.exact.far_bound > 0.0)
                .then_some(self.exact.far_bound),
            wake_energy_rate: self
                .wake_energy
                .then(|| (self.energy[1] - self.energy[0]) / period),
            strip_y,
            strip_circulation,
        }
    }
}
