//! The corrected model through the flight layer: its trim satisfies the
//! trim equations under its own cycle analysis, and the paper's model is
//! unchanged by the model switch.

use flapline::corrections::{self, Corrections, Model};
use flapline::flight::{self, Bird, Flight, Mode, Stroke};
use flapline::wingbeat::Wingbeat;

fn pigeon(model: Model, mode: Mode) -> Flight {
    let stroke = Stroke {
        frequency_hz: 6.0,
        twist_ratio: 0.5,
        ..Default::default()
    };
    Flight::new(
        Bird::paper(0.355, 0.67, 0.065),
        stroke,
        flight::RHO_SEA_LEVEL,
        mode,
    )
    .unwrap()
    .with_model(model)
    .unwrap()
}

#[test]
fn corrected_trim_balances_lift_and_thrust() {
    // Mean lift of both wings = W and mean thrust = drag at the trimmed
    // (ᾱ_g0, Φ), recomputed by corrections::analyse (the general analysis,
    // not the tethered closed form the trim uses): the secant stops at
    // steps below 1e-13, so the residuals are rounding (allowed 1e-9
    // relative).
    let f = pigeon(Model::Corrected(Corrections::ALL), Mode::Tethered);
    let (rho, s_one, w) = (flight::RHO_SEA_LEVEL, 0.5 * 0.065, 0.355 * flight::G);
    for v in [8.0, 10.0, 12.7, 15.0] {
        let t = f.trim(v, 0.0).expect("trim");
        let kin = Wingbeat {
            omega: t.omega,
            flap_amplitude: t.flap_amplitude,
            twist_ratio: 0.5,
            mean_root_twist: t.root_angle,
            ..Default::default()
        }
        .kinematics();
        let c = corrections::analyse(f.wing(), &kin, f.model());
        let q2 = 2.0 * rho * s_one * v * v;
        let r = c.mean.lift * q2 / w - 1.0;
        assert!(
            r.abs() < 1e-9,
            "v = {v}: lift {r}, Φ = {}",
            t.flap_amplitude
        );
        let drag = f.drag(v, w);
        assert!(
            (c.mean.thrust * q2 / drag - 1.0).abs() < 1e-9,
            "v = {v}: thrust"
        );
        // And it differs from the paper's trim (the corrections matter).
        let p = pigeon(Model::Paper, Mode::Tethered).trim(v, 0.0).unwrap();
        assert!((t.power_required / p.power_required - 1.0).abs() > 1e-3);
    }
}

#[test]
fn paper_model_is_unchanged_by_the_switch() {
    for mode in [Mode::Tethered, Mode::Free] {
        let a = pigeon(Model::Paper, mode);
        let b = Flight::new(
            Bird::paper(0.355, 0.67, 0.065),
            Stroke {
                frequency_hz: 6.0,
                twist_ratio: 0.5,
                ..Default::default()
            },
            flight::RHO_SEA_LEVEL,
            mode,
        )
        .unwrap();
        for v in [8.0, 12.7] {
            assert_eq!(a.trim(v, 0.0), b.trim(v, 0.0));
        }
    }
}

#[test]
fn corrected_performance_cost() {
    // Not a pass/fail timing: prints the cost ratio corrected/paper of the
    // work of flightPerformance (trim, climb, envelope over 200 speeds).
    let run = |model| {
        let f = pigeon(model, Mode::Tethered);
        let start = std::time::Instant::now();
        for k in 0..200 {
            let v = 5.0 + 0.06 * k as f64;
            let _ = f.trim(v, 0.0);
            let _ = f.climb(v);
        }
        let _ = f.envelope();
        start.elapsed().as_secs_f64()
    };
    let paper = run(Model::Paper);
    let corrected = run(Model::Corrected(Corrections::ALL));
    println!(
        "paper {:.3} ms, corrected {:.3} ms, ratio {:.1}",
        paper * 1e3,
        corrected * 1e3,
        corrected / paper
    );
    assert!(corrected.is_finite() && paper.is_finite());
}
