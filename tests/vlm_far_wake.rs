//! The far-wake treecode of exact geometry (`far_wake_theta` > 0) against
//! the direct sum over the whole wake (`far_wake_theta = 0`, the solver as
//! it was before the treecode), on small cases.

use flapline::kinematics::WingState;
use flapline::vlm::{solve, Geometry, VlmConfig, VlmResult};

fn run(theta: f64, (nc, ns, spc, cycles): (usize, usize, usize, usize), omega: f64) -> VlmResult {
    let cfg = VlmConfig {
        aspect_ratio: 8.0,
        chordwise_panels: nc,
        spanwise_panels: ns,
        steps_per_cycle: spc,
        cycles,
        omega,
        geometry: Geometry::Exact,
        far_wake_theta: theta,
        ..Default::default()
    };
    let flap = move |t: f64| {
        let s = WingState {
            pitch: 0.07,
            root_twist: 0.02,
            flap_angle: 0.35 * (omega * t).cos(),
            sweep: 0.1 * (omega * t).sin(),
            ..Default::default()
        };
        (s, 0.05 * (omega * t).sin())
    };
    solve(&cfg, &flap).expect("runs")
}

#[test]
fn treecode_loads_match_the_direct_sum() {
    // 4 × 12 panels, 4 cycles of 20 steps at ω = 0.5, flapping, sweeping,
    // heaving: a wake 80 rows (25 semi-spans) long, of which all but the
    // nearest few rows go through the treecode. Measured relative
    // differences at θ = 0.15: mean lift 7.6e-5, power 3.4e-5, thrust
    // 5.6e-4 (the thrust is a small difference of large forces); every
    // sample of the lift history within 1.4e-4 of the largest |lift|.
    // Allowed: 3e-4, 3e-4, 2e-3 and 1e-3, each about 4 times the measured
    // error and far below the lattice's own discretisation error (percents
    // at this mesh, tests/vlm_unsteady.rs), so the treecode changes no
    // conclusion drawn from a run.
    let shape = (4, 12, 20, 4);
    let direct = run(0.0, shape, 0.5);
    let tree = run(vlm_default_theta(), shape, 0.5);
    assert_eq!(direct.far_wake_error_bound, None);
    let bound = tree.far_wake_error_bound.expect("the treecode was used");
    assert!(bound > 0.0 && bound.is_finite());
    let (d, t) = (&direct.mean, &tree.mean);
    for (what, a, b, tol) in [
        ("lift", d.lift, t.lift, 3e-4),
        ("thrust", d.thrust, t.thrust, 2e-3),
        ("power", d.power, t.power, 3e-4),
    ] {
        let rel = (b - a).abs() / a.abs();
        assert!(rel < tol, "{what}: direct {a}, treecode {b}, {rel:e}");
    }
    let big = direct
        .history
        .lift
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    for (k, (a, b)) in direct
        .history
        .lift
        .iter()
        .zip(&tree.history.lift)
        .enumerate()
    {
        assert!((a - b).abs() < 1e-3 * big, "step {k}: {a} vs {b}");
    }
}

#[test]
fn a_smaller_theta_is_closer_to_the_direct_sum() {
    // The expansion's error falls as θ³: measured relative lift errors of
    // 1.2e-6, 6.6e-5 and 9.6e-4 at θ = 0.05, 0.15 and 0.4 (the largest θ
    // accepted is 0.5). Allowed at θ = 0.4: 3e-3.
    let shape = (2, 8, 16, 3);
    let lift = |theta| run(theta, shape, 0.6).mean.lift;
    let direct = lift(0.0);
    let err = |theta| (lift(theta) - direct).abs();
    let (fine, coarse) = (err(0.05), err(0.4));
    assert!(fine < coarse, "θ 0.05: {fine:e}, θ 0.4: {coarse:e}");
    assert!(coarse < 3e-3 * direct.abs(), "{coarse:e}");
}

fn vlm_default_theta() -> f64 {
    let theta = flapline::vlm::FAR_WAKE_THETA;
    assert_eq!(VlmConfig::default().far_wake_theta, theta);
    theta
}
