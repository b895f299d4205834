//! Native micro-benchmarks (release build), run by `make bench`.
//! Each figure is the median of 7 batches of at least 50 ms each, so a
//! noisy machine shifts it less than a single timing would; compare
//! figures from one run only (benches/node.mjs times the same work in wasm).

use std::hint::black_box;
use std::time::Instant;

use flapline::flight::{Bird, Flight, Mode, Stroke};
use flapline::kinematics::WingState;
use flapline::lifting_line::Wing;

/// Median time per call [s] of `f`.
fn time(mut f: impl FnMut()) -> f64 {
    let mut reps = 1usize;
    loop {
        let t = Instant::now();
        for _ in 0..reps {
            f();
        }
        if t.elapsed().as_secs_f64() > 0.05 {
            break;
        }
        reps *= 2;
    }
    let mut v: Vec<f64> = (0..7)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..reps {
                f();
            }
            t.elapsed().as_secs_f64() / reps as f64
        })
        .collect();
    v.sort_by(f64::total_cmp);
    v[3]
}

fn pigeon() -> Bird {
    Bird::paper(0.355, 0.67, 0.065)
}

fn report(name: &str, seconds: f64) {
    let (v, unit) = if seconds < 1e-6 {
        (seconds * 1e9, "ns")
    } else if seconds < 1e-3 {
        (seconds * 1e6, "µs")
    } else {
        (seconds * 1e3, "ms")
    };
    println!("native  {name:<44} {v:>10.3} {unit}");
}

fn main() {
    let state = WingState {
        root_twist: 0.05,
        twist_gradient: -0.02,
        flap_angle: 0.1,
        flap_rate: 0.2,
        heave_rate: 0.01,
        sweep: 0.02,
        ..Default::default()
    };
    report(
        "wingLoads (Wing::new(A) + loads)",
        time(|| {
            let w = Wing::new(black_box(8.0)).unwrap();
            black_box(w.loads(black_box(&state)));
        }),
    );
    let wing = Wing::new(8.0).unwrap();
    report(
        "loads on a built Wing",
        time(|| {
            black_box(wing.loads(black_box(&state)));
        }),
    );
    let stroke = Stroke {
        frequency_hz: 6.0,
        twist_ratio: 0.5,
        ..Default::default()
    };
    let f = Flight::new(pigeon(), stroke, 1.225, Mode::Tethered).unwrap();
    let speeds: Vec<f64> = (0..1000).map(|k| 4.0 + 21.0 * k as f64 / 999.0).collect();
    // The core of flightPerformance: trims and climbs along the grid, and
    // the envelope (without the JS conversion and the real-bird parts).
    let curve = |f: &Flight| {
        time(|| {
            for &v in &speeds {
                black_box(f.trim(v, 0.0).ok());
            }
            black_box(f.climbs(&speeds));
            black_box(f.envelope());
        })
    };
    let tethered = curve(&f);
    report("flightPerformance, 1000 speeds + envelope", tethered);
    let free = curve(&f.with_mode(Mode::Free));
    report("the same in free flight", free);
    let cold = time(|| {
        for &v in &speeds {
            black_box(f.climb(v));
        }
    });
    let warm = time(|| {
        black_box(f.climbs(&speeds));
    });
    report("1000 climbs, each from scratch (Flight::climb)", cold);
    report("1000 climbs along the grid (Flight::climbs)", warm);
    println!(
        "ratio   climbs from scratch / along the grid {:>26.2}",
        cold / warm
    );
    println!(
        "ratio   free / tethered flightPerformance core {:>24.2}",
        free / tethered
    );
    report(
        "twistStudy, 50 twist ratios (envelopes)",
        time(|| {
            // As the JS twistStudy does: one wing, re-twisted.
            let base = Flight::new(pigeon(), stroke, 1.225, Mode::Tethered).unwrap();
            for k in 0..50 {
                let fk = base.with_twist_ratio(0.018 * k as f64).unwrap();
                black_box(fk.envelope());
            }
        }),
    );
    report(
        "free-flight trim, one speed (with setup)",
        time(|| {
            let free = Flight::new(pigeon(), stroke, 1.225, Mode::Free).unwrap();
            black_box(free.trim(black_box(12.0), 0.0).ok());
        }),
    );
}
