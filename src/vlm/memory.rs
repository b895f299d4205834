//! The memory a run needs, counted from its configuration before anything
//! is allocated, so that a run too large for a 32-bit wasm instance is
//! refused with an error instead of aborting on a failed allocation.
//!
//! The count follows the allocations of `steady`, `unsteady`, `exact` and
//! `small_amplitude` and is an upper bound of their peak: vectors filled by
//! `push` or `extend` are counted at twice their length (their capacity
//! doubles), and the natively parallel builds (`parallel::par_chunks`) at
//! twice their result (the threads' pieces and the joined vector). In wasm,
//! which stays on one thread, the peak is lower. `tests/vlm_memory.rs`
//! checks the bound against a counting allocator.

use super::small_amplitude::{BATCH, BLOCK, TABLE_CHUNK_WORK};
use super::{Geometry, VlmConfig};

/// One mebibyte [bytes].
const MIB: f64 = 1024.0 * 1024.0;

/// The most memory a run may need, 512 MiB [bytes].
///
/// Why this figure: a wasm32 instance addresses at most 4 GiB, a browser
/// may refuse to grow a memory long before that on a machine with little
/// RAM, and the page holds two instances (its main thread and the Web
/// Worker that runs the VLM); at 512 MiB a run leaves both together near
/// 1 GiB at most. The limit is 13 times the page's default run (8 × 40
/// panels, 4 cycles of 40 steps, small amplitude: 40 MiB by this count)
/// and more than 6 times the finest run of the validation table's
/// convergence check (12 × 48 panels, 160 steps: about 80 MiB).
pub const MAX_MEMORY_BYTES: f64 = 512.0 * MIB;

/// Bytes of an f64, of a 3-vector, of one vortex segment (seven f64: start,
/// direction, circulation) and of a `Vec` header.
const F64: f64 = 8.0;
const V3: f64 = 24.0;
const SEG: f64 = 56.0;
const VEC: f64 = 24.0;
/// Bytes of a far-wake multipole: 50 f64.
const MULTIPOLE: f64 = 400.0;

/// The memory a run needs at its peak, by what holds it [bytes]. Each term
/// is an upper bound of its part (see the module notes); f64 because the
/// products overflow a 32-bit `usize`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct MemoryNeed {
    /// Influence matrices and their LU factors, N² f64 each for N =
    /// chordwise × spanwise panels: two (steady), three (exact: the factors
    /// of the last shape are kept while the next matrix is built) or four
    /// (small amplitude: the LU and the lead- and side-point influences,
    /// plus one being built).
    pub matrices: f64,
    /// The wake: the small-amplitude table of influences by age (2N ×
    /// spanwise × steps f64) with the segments of the chunk being
    /// tabulated, or the exact wake's shed lines and segments at the last
    /// step; plus the wake-energy lattice when it is asked for.
    pub wake: f64,
    /// Per-step records: the load histories and the trailing-edge
    /// circulation of every step.
    pub histories: f64,
    /// Everything of the size of the mesh (points, normals, velocities,
    /// right-hand sides, the wing's own segments), bounded by 2 KiB per
    /// panel, plus 1 MiB for the rest.
    pub buffers: f64,
}

impl MemoryNeed {
    /// The whole peak [bytes].
    pub fn total(&self) -> f64 {
        self.matrices + self.wake + self.histories + self.buffers
    }
}

/// Segments of a ring lattice of `rows` rows and `ns` columns.
fn lattice_segments(rows: f64, ns: f64) -> f64 {
    (rows + 1.0) * ns + rows * (ns + 1.0)
}

/// The memory [`VlmConfig`] needs; `cfg` must have passed its range checks.
pub(super) fn need(cfg: &VlmConfig) -> MemoryNeed {
    let (nc, ns) = (cfg.chordwise_panels as f64, cfg.spanwise_panels as f64);
    let n = nc * ns;
    let buffers = 2048.0 * n + MIB;
    if cfg.omega == 0.0 {
        // One solve: the matrix (and its pieces natively), factored in place.
        return MemoryNeed {
            matrices: 2.0 * n * n * F64,
            wake: 0.0,
            histories: 0.0,
            buffers,
        };
    }
    let steps = (cfg.steps_per_cycle * cfg.cycles) as f64;
    // Load histories: eight vectors grown by push; Γ_TE: one vector of ns
    // per step.
    let histories = 2.0 * 8.0 * (steps + 1.0) * F64 + (steps + 1.0) * (ns * F64 + VEC);
    // At the last step k = steps, the wake lattice: its lines (extended, so
    // doubled) and circulations.
    let lattice = 2.0 * (steps + 1.0) * (ns + 1.0) * V3 + steps * ns * F64;
    let energy = if cfg.wake_energy {
        // A second wake lattice, the wing's lines and circulations joined
        // to it (doubled), and the energy sum's segments (doubled), ring
        // areas and centres, and velocities (doubled).
        let rows = nc + steps;
        lattice
            + 2.0 * (rows + 1.0) * (ns + 1.0) * V3
            + 2.0 * rows * ns * F64
            + 2.0 * lattice_segments(rows, ns) * SEG
            + rows * ns * (2.0 * V3 + V3 + 2.0 * V3)
    } else {
        0.0
    };
    let (matrices, wake) = match cfg.geometry {
        Geometry::SmallAmplitude => {
            let npts = 2.0 * n;
            let table = npts * ns * steps * F64;
            // One extension of the table: `rows` ages at a time, their
            // lines and segments, and each batch's values (doubled).
            let per_age =
                2 * cfg.chordwise_panels * cfg.spanwise_panels * (2 * cfg.spanwise_panels + 1);
            let rows = ((TABLE_CHUNK_WORK / per_age).max(BLOCK) as f64).min(steps);
            let chunk = 2.0 * (rows + 1.0) * (ns + 1.0) * V3
                + 2.0 * lattice_segments(rows, ns) * SEG
                + 2.0 * npts.min(BATCH as f64) * rows * ns * F64
                + npts * V3;
            (4.0 * n * n * F64, table + chunk + energy)
        }
        Geometry::Exact => {
            // The reused segment store (doubled), the lattice, the shed
            // line of every step, and the wake's velocities at the 3N
            // collocation, lead and side points (joined, so doubled).
            let segs = 2.0 * lattice_segments(steps, ns) * SEG;
            let shed = steps * ((ns + 1.0) * V3 + 2.0 * VEC);
            let points = 3.0 * n * V3 * 3.0;
            (
                3.0 * n * n * F64,
                segs + lattice + shed + points + energy + far_wake(cfg, steps, n),
            )
        }
    };
    MemoryNeed {
        matrices,
        wake,
        histories,
        buffers,
    }
}

/// The far-wake treecode of an exact run (`far_wake_theta` > 0): per row,
/// the multipoles of its spanwise blocks (2^(d+1) − 1 for a split of depth
/// d = min(3, ⌊log2 spanwise⌋)) and its share of the blocks of rows (fewer
/// than one per row), a `Vec` and its smallest x, all reserved for the run
/// at its start; and the treecode's velocities at the 3N points (joined
/// natively, so doubled).
fn far_wake(cfg: &VlmConfig, steps: f64, n: f64) -> f64 {
    if cfg.far_wake_theta == 0.0 {
        return 0.0;
    }
    let depth = cfg.spanwise_panels.ilog2().min(3);
    let nodes = ((2usize << depth) - 1) as f64;
    steps * ((nodes + 1.0) * MULTIPOLE + VEC + F64) + 2.0 * 3.0 * n * (V3 + F64)
}

/// `bytes` in MiB (or GiB from 1 GiB up), for messages.
pub(super) fn show(bytes: f64) -> String {
    if bytes >= 1024.0 * MIB {
        format!("{:.2} GiB", bytes / (1024.0 * MIB))
    } else {
        format!("{:.1} MiB", bytes / MIB)
    }
}
