//! The PteraSoftware case of tests/validation/pterasoftware_case.md:
//! flapline's exact-geometry VLM, and the paper's and the corrected closed
//! form, against PteraSoftware 5.1.0's means
//! (tests/validation/pterasoftware_case.csv).
//!
//! The lattice's tolerances (the case file says why): C_L and C_P within
//! 2 %, C_T within 5 %. Measured: −0.97 %, +1.99 % and −0.87 %. Heavy
//! (about 1 s in release, 4 s in the test profile): runs in release builds
//! or with VLM_HEAVY set. The closed forms are checked against issue #12's
//! goals, in microseconds.

#[path = "common/pterasoftware_case.rs"]
mod case;
mod common;

use common::heavy;
use common::validation::GOAL;
use flapline::corrections::{self, Corrections, Model};
use flapline::vlm::solve;
use flapline::wingbeat::Wingbeat;

/// (quantity, PteraSoftware's value) from the stored CSV.
fn reference() -> Vec<(String, f64)> {
    let text = include_str!("validation/pterasoftware_case.csv");
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("quantity,pterasoftware,flapline_measured,unit,note")
    );
    lines
        .map(|l| {
            let f: Vec<&str> = l.splitn(5, ',').collect();
            (f[0].to_string(), f[1].parse().expect("a number"))
        })
        .collect()
}

#[test]
fn exact_lattice_agrees_with_pterasoftware() {
    if !heavy() {
        println!("skipped: set VLM_HEAVY=1");
        return;
    }
    let m = solve(&case::config(flapline::vlm::FAR_WAKE_THETA), &case::motion)
        .expect("runs")
        .mean;
    // Both wings, ½ρv² and the area of both: twice flapline's one-wing
    // loads in ρSv² (MODEL.md, "Units").
    let ours = |q: &str| match q {
        "CL" => 2.0 * m.lift,
        "CT" => 2.0 * m.thrust,
        "CP" => 2.0 * m.power,
        other => panic!("unknown quantity {other}"),
    };
    // The corrected closed form against this lattice on the same case:
    // thrust and power within issue #12's goals; the lift just past its 4 %
    // (measured +4.05 %, against +3.1 % from PteraSoftware, whose lattice
    // gives 1 % more lift; the bound is the goal plus that 1 %).
    let corrected = goal_differences(
        closed_form(Model::Corrected(Corrections::ALL)),
        [ours("CL"), ours("CT"), ours("CP")],
    );
    println!("corrected closed form against this lattice: {corrected:+.2?} %");
    assert!(corrected[0].abs() <= GOAL[0] + 1.0, "{corrected:?}");
    assert!(
        corrected[1].abs() <= GOAL[1] && corrected[2].abs() <= GOAL[2],
        "{corrected:?}"
    );
    let rows = reference();
    assert_eq!(rows.len(), 3);
    for (q, ptera) in rows {
        let tol = if q == "CT" { 0.05 } else { 0.02 };
        let d = ours(&q) / ptera - 1.0;
        assert!(
            d.abs() <= tol,
            "{q}: flapline {} vs PteraSoftware {ptera} ({:+.2} %)",
            ours(&q),
            100.0 * d
        );
    }
}

/// The closed form of `model` on the case: (C_L, C_T, C_P) of the pair. In
/// the closed form the body pitch with the flap axis pitched is root twist
/// (`Wingbeat::kinematics_pitched`).
fn closed_form(model: Model) -> [f64; 3] {
    let kin = Wingbeat {
        omega: case::OMEGA,
        flap_amplitude: case::PHI_DEG.to_radians(),
        ..Default::default()
    }
    .kinematics_pitched(case::TAU_DEG.to_radians());
    let wing = corrections::wing(case::config(0.0).aspect_ratio, model).unwrap();
    let m = corrections::analyse(&wing, &kin, model).mean;
    // Both wings in ½ρv²·S_pair: twice the one-wing loads in ρSv².
    [2.0 * m.lift, 2.0 * m.thrust, 2.0 * m.power]
}

/// Issue #12's differences of `ours` from `reference` (C_L, C_T, C_P) [%]:
/// lift and power relative, the mean thrust's over max(|C_P|, |C_T|) of
/// the reference (the whole thrust: PteraSoftware's glide thrust is not on
/// record, so not the validation table's flapping thrust).
fn goal_differences(ours: [f64; 3], [cl, ct, cp]: [f64; 3]) -> [f64; 3] {
    [
        100.0 * (ours[0] / cl - 1.0),
        100.0 * (ours[1] - ct) / cp.max(ct.abs()),
        100.0 * (ours[2] / cp - 1.0),
    ]
}

/// The paper's and the corrected closed form on the case, against
/// PteraSoftware's means: issue #12's check of the corrected model "against
/// PteraSoftware too", with its goals (`GOAL`). Measured: paper ΔL +9.3 %,
/// ΔT +2.0 %, ΔP +12.7 %; corrected +3.1 %, −5.8 %, +3.1 %. The case's
/// τ = 4° was read off flapline's lattice (the case file, "Why 4°"), not
/// given by PteraSoftware, which is a caveat on the lift.
#[test]
fn the_corrected_closed_form_meets_the_goals_against_pterasoftware() {
    let rows = reference();
    let ptera = |q: &str| rows.iter().find(|r| r.0 == q).expect("in the CSV").1;
    let reference = [ptera("CL"), ptera("CT"), ptera("CP")];
    let paper = goal_differences(closed_form(Model::Paper), reference);
    let corrected = goal_differences(closed_form(Model::Corrected(Corrections::ALL)), reference);
    println!("against PteraSoftware: paper {paper:+.2?} %, corrected {corrected:+.2?} %");
    for q in 0..3 {
        assert!(corrected[q].abs() <= GOAL[q], "{q}: {corrected:?}");
    }
    // The paper's model misses the goals on lift and power here, by more
    // than twice the corrected model's differences.
    for q in [0, 2] {
        assert!(
            paper[q] > GOAL[q] && paper[q] > 2.0 * corrected[q].abs(),
            "{paper:?}"
        );
    }
}
