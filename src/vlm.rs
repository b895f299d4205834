//! Unsteady ring-vortex lattice method (VLM): an independent numerical
//! reference for the lifting-line model.
//!
//! The scheme is the unsteady vortex-ring method of Katz & Plotkin,
//! *Low-Speed Aerodynamics*, 2nd ed. (2001), §12.3 (steady rings and
//! horseshoes) and §13.8–13.12 (time stepping, wake shedding, loads):
//!
//! - The right wing carries `chordwise × spanwise` vortex rings. The leading
//!   segment of each ring lies on its panel's quarter-chord line and the
//!   collocation point sits at the panel's three-quarter chord (K&P §12.3).
//!   The trailing segment of the last row lies behind the trailing edge, on
//!   the line from which the wake is shed.
//! - The left wing is the mirror image y → −y (symmetric flight). Its
//!   influence is added to every influence coefficient, so only the right
//!   wing is solved.
//! - Every time step a row of wake rings is shed from the trailing edge. The
//!   newest wake ring takes the circulation of the trailing-edge wing ring of
//!   the previous step (the Kutta condition of K&P §13.12). The wake is
//!   prescribed: wake points move with the free stream, (dt, 0, 0) per step.
//!   The shed line sits `wake_offset·dt` behind the trailing edge (K&P place
//!   the latest shed vortex at 0.2–0.3 of the distance travelled in a step).
//! - No penetration at the collocation points:
//!   (V_induced + V_∞ − V_body)·n = 0, where V_∞ = (1, 0, 0) in frame C.
//! - Loads: the unsteady Kutta–Joukowski force on every bound segment,
//!   ρ Γ_net (V × l) with V the velocity of the air relative to the segment
//!   (free stream − body motion + everything induced but the segment itself),
//!   plus the unsteady term ρ (∂Γ/∂t) ΔS n of each panel. This is the
//!   vector form of K&P's ΔP = ρ[(U·τ_i)ΔΓ/Δc + (U·τ_j)ΔΓ/Δb + ∂Γ/∂t]
//!   (eq. 13.148 ff.); in vector form it keeps the leading-edge suction, so
//!   the thrust needs no separate induced-drag term.
//!
//! Geometry is exact by default ([`Geometry::Exact`]): every step, every
//! mesh point is placed with [`crate::kinematics::surface_point`] (each section
//! rotated by its own twist), the influence matrix is rebuilt and factorised
//! (or reused when the wing only translates), and the wake is a fixed-in-air
//! sheet. [`Geometry::SmallAmplitude`] keeps the planar mesh and flat wake
//! for all influences (one LU for the run, wake influences tabulated by
//! age), and applies the motion through the normals and velocities of the
//! boundary condition and the force — the consistent small-amplitude
//! counterpart of the lifting-line model.
//!
//! Accuracy (measured; tests in `tests/vlm_*.rs`): the steady elliptic wing
//! at 8 × 40 panels has a lift slope 6.8 %, 2.7 % and 0.97 % below the
//! lifting line's πA/(A + 2) at A = 6, 12, 24 (a lifting surface, converged
//! to 0.1 % in the mesh; the circular wing gives Kinner's C_Lα within
//! 0.6 %), and a Trefftz-plane span efficiency of 0.998–0.9996. Unsteady
//! loads converge at first order when panels and time step are refined
//! together; a heaving plate at A = 400 is within 2.5 % (thrust) and 0.2 %
//! (power) of Garrick's 2-D theory; the energy identity P = T + (wake
//! energy flux) holds to 3 % of P at 4 × 16 panels, 1.5 % at 8 × 32.
//!
//! Cost: [`Geometry::SmallAmplitude`] runs 4 cycles × 40 steps at 8 × 40
//! panels in about 0.25 s natively (release) and 0.65 s in wasm (Node).
//! [`Geometry::Exact`] sums the wake over O(steps² · panels · spanwise)
//! kernel evaluations when summed directly (`far_wake_theta = 0`); by
//! default its older rows go through a treecode of second-order multipoles
//! (`far_wake`, opening criterion [`VlmConfig::far_wake_theta`], with an
//! error bound), which leaves O(steps · panels · (spanwise + log steps))
//! and changes the loads by about 1e-4 (relative; `tests/vlm_far_wake.rs`).
//! Natively, the large Biot–Savart sums are spread over the available
//! cores; `cargo bench --bench vlm` gives the times.
//!
//! Units follow MODEL.md: lengths in the semi-span s, speeds in the flight
//! speed v, time in s/v. Internally ρ = 1 and forces are in ρv²s²; reported
//! forces are for ONE (right) wing in ρSv² (× A/2), moments in ρSv²s, power
//! in ρSv³. The kinematic rates in [`WingState`] are not used: body
//! velocities are central differences of the exact positions in time.
//!
//! Layout: [`VlmConfig`] (`config`), [`solve`] and [`Run`] (`run`) over the
//! `steady` solution or the `unsteady` march, whose influences come from
//! `exact` (with `far_wake`) or `small_amplitude`; the numerics are in
//! `biot_savart`, `rings`, `mesh`, `lu`, `loads` and `parallel`; the outputs in `result` and
//! `error`; `memory` counts what a run will allocate.

mod biot_savart;
mod config;
mod error;
mod exact;
mod far_wake;
mod loads;
mod lu;
mod memory;
mod mesh;
mod parallel;
mod result;
mod rings;
mod run;
mod small_amplitude;
mod steady;
mod unsteady;

pub use config::{
    Geometry, Spacing, VlmConfig, FAR_WAKE_THETA, MAX_CHORDWISE, MAX_CYCLES, MAX_PANELS,
    MAX_SPANWISE, MAX_STEPS_PER_CYCLE,
};
pub use error::VlmError;
pub use memory::{MemoryNeed, MAX_MEMORY_BYTES};
pub use result::{VlmHistory, VlmLoads, VlmResult};
pub use run::{solve, Run};

use crate::kinematics::WingState;

/// Kinematics supplier for [`solve`].
pub trait Motion {
    /// At dimensionless time `t` [s/v]: the wing's angles (the rate fields
    /// are ignored; velocities are central differences of positions, so the
    /// motion is also sampled at t ± 1e-5/max(ω, 1), including t < 0) and
    /// the heave h of the root, positive up [s].
    fn at(&self, t: f64) -> (WingState, f64);
}

impl<F: Fn(f64) -> (WingState, f64)> Motion for F {
    fn at(&self, t: f64) -> (WingState, f64) {
        self(t)
    }
}
