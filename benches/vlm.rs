//! VLM benchmark: the PteraSoftware case of
//! tests/validation/pterasoftware_case.md in exact geometry (treecode and
//! direct wake sum, against PteraSoftware's time); the 4-cycle, 40-step,
//! 8 × 40-panel case in both geometry treatments, and for the
//! small-amplitude one the longest single step of a stepped [`Run`] (what a
//! progress-reporting caller waits at most), and the time per step once the
//! wake is 160 to 200 steps long. Run by `make bench` (`cargo bench --bench
//! vlm`).
#![allow(dead_code)] // `main` is unused while cargo builds this with the test harness

#[path = "../tests/common/pterasoftware_case.rs"]
mod case;

use flapline::kinematics::WingState;
use flapline::vlm::{solve, Geometry, Run, VlmConfig};
use std::time::Instant;

fn flap(t: f64) -> (WingState, f64) {
    let s = WingState {
        root_twist: 0.05,
        flap_angle: 0.3 * t.cos(),
        ..Default::default()
    };
    (s, 0.0)
}

/// PteraSoftware 5.1.0 on the case, measured on this machine on 2026-12-16
/// (issue #11) [s].
const PTERASOFTWARE_S: f64 = 65.7;
/// The same, re-run in the session of 2026-12-16 that added the treecode,
/// while two other builds shared the two cores (so slower) [s].
const PTERASOFTWARE_RERUN_S: f64 = 100.0;

/// The PteraSoftware case: A = 8, Φ = 20°, ω = 0.5, τ = 4°, 6 × 33 panels,
/// 40 steps per cycle, 4 cycles, exact geometry; best of `repeats` [s].
fn pterasoftware_case(far_wake_theta: f64, repeats: usize) -> f64 {
    let (cfg, m) = (case::config(far_wake_theta), case::motion);
    let mut best = f64::INFINITY;
    for _ in 0..repeats {
        let start = Instant::now();
        match solve(&cfg, &m) {
            Ok(_) => best = best.min(start.elapsed().as_secs_f64()),
            Err(e) => println!("vlm PteraSoftware case: {e}"),
        }
    }
    best
}

fn main() {
    let tree = pterasoftware_case(flapline::vlm::FAR_WAKE_THETA, 3);
    let direct = pterasoftware_case(0.0, 1);
    println!(
        "vlm PteraSoftware case (exact, 6 × 33, 161 steps): treecode θ = {} {tree:.3} s (best of 3), \
         direct wake sum {direct:.3} s: {:.1} × the direct sum",
        flapline::vlm::FAR_WAKE_THETA,
        direct / tree
    );
    println!(
        "vlm PteraSoftware case: {:.0} × PteraSoftware 5.1.0 (65.7 s, measured on this machine \
         2026-12-16); {:.0} × its re-run in this session on a loaded machine ({:.0} s)",
        PTERASOFTWARE_S / tree,
        PTERASOFTWARE_RERUN_S / tree,
        PTERASOFTWARE_RERUN_S
    );
    // The small-amplitude run is repeated and the fastest reported, to
    // filter out a loaded machine; the exact run once.
    for (geometry, repeats) in [(Geometry::SmallAmplitude, 5), (Geometry::Exact, 1)] {
        let mut best = f64::INFINITY;
        for _ in 0..repeats {
            let cfg = VlmConfig {
                geometry,
                ..Default::default()
            };
            let start = Instant::now();
            match solve(&cfg, &flap) {
                Ok(_) => best = best.min(start.elapsed().as_secs_f64()),
                Err(e) => println!("vlm {geometry:?}: {e}"),
            }
        }
        let steps = 4 * 40 + 1;
        println!(
            "vlm {geometry:?}: {best:.3} s, {:.2} ms/step over {steps} steps",
            1e3 * best / steps as f64
        );
    }
    let cfg = VlmConfig {
        geometry: Geometry::SmallAmplitude,
        ..Default::default()
    };
    let start = Instant::now();
    match Run::new(&cfg, Box::new(flap)) {
        Ok(mut run) => {
            let setup = start.elapsed().as_secs_f64();
            let mut longest = 0.0f64;
            while !run.is_done() {
                let t = Instant::now();
                if let Err(e) = run.advance(1) {
                    println!("vlm Run: {e}");
                    break;
                }
                longest = longest.max(t.elapsed().as_secs_f64());
            }
            println!(
                "vlm Run SmallAmplitude: set-up {:.1} ms, longest step {:.1} ms, total {:.3} s",
                1e3 * setup,
                1e3 * longest,
                start.elapsed().as_secs_f64()
            );
        }
        Err(e) => println!("vlm Run: {e}"),
    }
    // Time per step with a long wake: steps 161 to 200 of a 5-cycle run.
    for geometry in [Geometry::SmallAmplitude, Geometry::Exact] {
        let cfg = VlmConfig {
            geometry,
            cycles: 5,
            ..Default::default()
        };
        match Run::new(&cfg, Box::new(flap)) {
            Ok(mut run) => {
                let ok = run.advance(161).is_ok();
                let t = Instant::now();
                if ok && run.advance(40).is_ok() {
                    println!(
                        "vlm {geometry:?}: {:.2} ms/step with a 160- to 200-step wake",
                        1e3 * t.elapsed().as_secs_f64() / 40.0
                    );
                }
            }
            Err(e) => println!("vlm Run: {e}"),
        }
    }
}
