//! The PteraSoftware case of tests/validation/pterasoftware_case.md, for
//! its test (tests/vlm_pterasoftware.rs) and its benchmark (benches/vlm.rs):
//! A = 8 elliptic, ϕ = 20°·cos ωt, ω = 0.5, body pitch τ = 4° with the flap
//! axis pitched, 6 × 33 panels per wing, 40 steps per cycle, 4 cycles,
//! exact geometry.

use flapline::kinematics::WingState;
use flapline::vlm::{Geometry, VlmConfig};

/// Flap amplitude Φ [rad], frequency ω [-] and body pitch τ [rad].
pub const PHI_DEG: f64 = 20.0;
pub const OMEGA: f64 = 0.5;
pub const TAU_DEG: f64 = 4.0;

/// The lattice and flight condition, with the far-wake treecode's θ [-].
pub fn config(far_wake_theta: f64) -> VlmConfig {
    VlmConfig {
        aspect_ratio: 8.0,
        chordwise_panels: 6,
        spanwise_panels: 33,
        steps_per_cycle: 40,
        cycles: 4,
        omega: OMEGA,
        geometry: Geometry::Exact,
        far_wake_theta,
        ..Default::default()
    }
}

/// The wing state at time t [s/v] and its heave (none).
pub fn motion(t: f64) -> (WingState, f64) {
    let s = WingState {
        pitch: TAU_DEG.to_radians(),
        flap_angle: PHI_DEG.to_radians() * (OMEGA * t).cos(),
        ..Default::default()
    };
    (s, 0.0)
}
