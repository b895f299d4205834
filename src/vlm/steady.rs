//! The steady solution: the wing at t = 0 with a flat semi-infinite wake.

use super::biot_savart::{leg_pair, Segs};
use super::error::check;
use super::loads::{loads, trefftz};
use super::lu::Lu;
use super::mesh::{mesh_at, planar_points, Planform};
use super::result::strips;
use super::rings::{influence, lattice_segments, self_indices};
use super::{Geometry, Motion, VlmConfig, VlmError, VlmHistory, VlmResult};
use glam::DVec3;

pub(super) fn solve_steady(
    cfg: &VlmConfig,
    pf: &Planform,
    motion: &dyn Motion,
) -> Result<VlmResult, VlmError> {
    let (nc, ns) = (pf.nc, pf.ns);
    let shed: Vec<DVec3> = (0..=ns)
        .map(|j| DVec3::X * pf.chord[j] / (4.0 * nc as f64))
        .collect();
    let (m, _) = mesh_at(pf, motion, 0.0, 0.0, &shed)?;
    let exact = cfg.geometry == Geometry::Exact;
    let planar = if exact {
        None
    } else {
        Some(planar_points(pf, &shed))
    };
    let inf = planar.as_ref().unwrap_or(&m.pos);
    let inf_n: Vec<DVec3> = if exact {
        m.normal.clone()
    } else {
        vec![DVec3::Z; nc * ns]
    };
    let a = influence(&inf.g, (nc, ns), &inf.coll, &inf_n, None, true);
    let lu = Lu::factor(a, nc * ns, 0.0)?;
    let mut gam: Vec<f64> = (0..nc * ns)
        .map(|p| -(DVec3::X - m.vel.coll[p]).dot(m.normal[p]))
        .collect();
    lu.solve(&mut gam);
    check(&gam, 0.0)?;
    let mut segs = Segs::default();
    lattice_segments(&inf.g, &gam, ns, true, &mut segs);
    let te = &inf.g[nc * (ns + 1)..];
    let gte = &gam[(nc - 1) * ns..];
    let kappa: Vec<f64> = (0..=ns)
        .map(|j| if j > 0 { gte[j - 1] } else { 0.0 } - if j < ns { gte[j] } else { 0.0 })
        .collect();
    let induced = |p: DVec3, k: usize| {
        let legs: DVec3 = te
            .iter()
            .zip(&kappa)
            .map(|(&a, &k)| k * leg_pair(p, a))
            .sum();
        segs.velocity_skip(p, k) + legs
    };
    let (sl, ss) = self_indices(nc, ns);
    let v_lead: Vec<DVec3> = inf
        .lead
        .iter()
        .zip(sl)
        .map(|(&p, k)| induced(p, k))
        .collect();
    let v_side: Vec<DVec3> = inf
        .side
        .iter()
        .zip(ss)
        .map(|(&p, k)| induced(p, k))
        .collect();
    let scale = 0.5 * cfg.aspect_ratio;
    let l = loads(pf, &m, &v_lead, &v_side, &gam, None, scale);
    l.finite(0.0)?;
    let mut history = VlmHistory::default();
    history.push(0.0, &l);
    let (strip_y, strip_circulation) = strips(pf, &gam);
    Ok(VlmResult {
        history,
        mean: l,
        window: (0.0, 0.0),
        trefftz_drag: Some(trefftz(te, gte, &pf.coll_s) * scale),
        far_wake_error_bound: None,
        wake_energy_rate: None,
        strip_y,
        strip_circulation,
    })
}
