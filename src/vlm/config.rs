//! The discretisation and flight condition of a run ([`VlmConfig`]), its
//! limits and their check.

use super::memory::{self, MemoryNeed, MAX_MEMORY_BYTES};
use super::VlmError;
use serde::{Deserialize, Serialize};

/// Spanwise distribution of the ring edges on the right wing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Spacing {
    /// y_j = sin(π j / 2N): the right half of a full-span cosine spacing,
    /// dense at the tip (default).
    Cosine,
    /// y_j = j / N.
    Uniform,
}

/// How the geometry enters the influence coefficients.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Geometry {
    /// Exact geometry every step: mesh rebuilt from the exact rotations,
    /// wake fixed in the air. Costs an influence matrix, an LU and a sweep
    /// over the whole wake per step.
    Exact,
    /// Planar mesh and flat wake (fixed relative to the wing) for all
    /// influences; exact normals, velocities and segment directions in the
    /// boundary condition and the loads. One LU per run; wake influences are
    /// tabulated by age (memory ≈ 16·N·spanwise·steps bytes).
    SmallAmplitude,
}

/// Largest accepted `chordwise_panels`.
pub const MAX_CHORDWISE: usize = 64;
/// Largest accepted `spanwise_panels`.
pub const MAX_SPANWISE: usize = 200;
/// Largest accepted number of panels per wing, chordwise × spanwise.
pub const MAX_PANELS: usize = 3200;
/// Largest accepted `steps_per_cycle`.
pub const MAX_STEPS_PER_CYCLE: usize = 400;
/// Largest accepted `cycles`.
pub const MAX_CYCLES: usize = 20;

/// Discretisation and flight condition of a VLM run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct VlmConfig {
    /// Aspect ratio A of the wing pair [-], in [0.1, 1000]. Sets the elliptic
    /// chord c(y) = c0·sqrt(1 − y²), c0 = 8/(πA) [s].
    pub aspect_ratio: f64,
    /// Panels along the chord, 1..=64 (uniform in chord fraction).
    pub chordwise_panels: usize,
    /// Panels along the right wing's span, 1..=200.
    pub spanwise_panels: usize,
    /// Time steps per flapping cycle, 4..=400 (ignored when steady).
    pub steps_per_cycle: usize,
    /// Cycles to march, 1..=20 (ignored when steady). Means are over the
    /// last one, so use at least 2–3 for a periodic state.
    pub cycles: usize,
    /// Dimensionless flapping frequency ω = 2πfs/v [-], in [0, 1000]. Zero
    /// runs the steady solution with a flat semi-infinite wake at t = 0.
    pub omega: f64,
    /// Spanwise spacing of the ring edges.
    pub spacing: Spacing,
    /// Geometry treatment of the influence coefficients.
    pub geometry: Geometry,
    /// Distance of the shed line behind the trailing edge, as a fraction of
    /// the free-stream travel per step dt [-], in [0, 1]; default 0.25 (K&P
    /// recommend 0.2–0.3). Measured against Garrick's thrust of a heaving
    /// plate (A = 400, 8 chordwise panels, dt ≈ panel chord): 0.25 is 1–2.5 %
    /// low, 0.5 is 4–7 % high, both converging (slowly, about as √h) to it;
    /// 0 (shed vortex on the trailing edge) depends strongly on dt. In
    /// steady runs the line is a quarter of the last panel behind the
    /// trailing edge instead (it carries no net vorticity there).
    pub wake_offset: f64,
    /// Opening criterion θ of the far-wake treecode in exact geometry [-],
    /// in [0, 0.5]; default 0.15. Rows of the wake at least ρ/θ downstream
    /// of every point of the wing (ρ: a row's radius, about half the span)
    /// are summed as blocks of 2^l rows, each replaced by its second-order
    /// multipole where it is farther than ρ_block/θ from the point (see
    /// `far_wake.rs` for the expansion and its error bound). 0 sums the
    /// whole wake directly, as the solver did before the treecode. Ignored
    /// in small-amplitude geometry and steady runs.
    #[serde(default = "default_theta")]
    pub far_wake_theta: f64,
    /// Also compute the kinetic energy left in the wake over the last cycle
    /// (an O(rings²) sum, evaluated twice; for checks only).
    pub wake_energy: bool,
}

/// Default [`VlmConfig::far_wake_theta`].
pub const FAR_WAKE_THETA: f64 = 0.15;

fn default_theta() -> f64 {
    FAR_WAKE_THETA
}

impl Default for VlmConfig {
    /// A = 8, 8 × 40 panels, 40 steps per cycle, 4 cycles, ω = 1, cosine
    /// spacing, exact geometry, wake offset 0.25, far-wake θ 0.15, no energy
    /// check.
    fn default() -> Self {
        VlmConfig {
            aspect_ratio: 8.0,
            chordwise_panels: 8,
            spanwise_panels: 40,
            steps_per_cycle: 40,
            cycles: 4,
            omega: 1.0,
            spacing: Spacing::Cosine,
            geometry: Geometry::Exact,
            wake_offset: 0.25,
            far_wake_theta: FAR_WAKE_THETA,
            wake_energy: false,
        }
    }
}

impl VlmConfig {
    /// The memory this run needs at its peak, by part (an upper bound; the
    /// fields must be within their ranges).
    pub fn memory(&self) -> MemoryNeed {
        memory::need(self)
    }

    /// Checks every field against its documented range, and the memory
    /// the run needs against [`MAX_MEMORY_BYTES`].
    pub fn validate(&self) -> Result<(), VlmError> {
        fn range(field: &'static str, value: f64, min: f64, max: f64) -> Result<(), VlmError> {
            if value.is_finite() && value >= min && value <= max {
                Ok(())
            } else {
                Err(VlmError::OutOfRange {
                    field,
                    value,
                    min,
                    max,
                })
            }
        }
        let count = |field, v: usize, min: usize, max: usize| {
            range(field, v as f64, min as f64, max as f64)
        };
        range("aspect_ratio", self.aspect_ratio, 0.1, 1000.0)?;
        count("chordwise_panels", self.chordwise_panels, 1, MAX_CHORDWISE)?;
        count("spanwise_panels", self.spanwise_panels, 1, MAX_SPANWISE)?;
        let n = self.chordwise_panels * self.spanwise_panels;
        count("chordwise_panels × spanwise_panels", n, 1, MAX_PANELS)?;
        count(
            "steps_per_cycle",
            self.steps_per_cycle,
            4,
            MAX_STEPS_PER_CYCLE,
        )?;
        count("cycles", self.cycles, 1, MAX_CYCLES)?;
        range("omega", self.omega, 0.0, 1000.0)?;
        range("wake_offset", self.wake_offset, 0.0, 1.0)?;
        range("far_wake_theta", self.far_wake_theta, 0.0, 0.5)?;
        let need = self.memory();
        if need.total() > MAX_MEMORY_BYTES {
            return Err(VlmError::TooLarge {
                need,
                limit: MAX_MEMORY_BYTES,
            });
        }
        Ok(())
    }
}
