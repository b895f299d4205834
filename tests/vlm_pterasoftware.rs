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

/// The paper's and the corrected closed form on the case, against
/// PteraSoftware's means: issue #12's check of the corrected model "against
/// PteraSoftware too". In the closed form the body pitch with the flap axis
/// pitched is root twist (`Wingbeat::kinematics_pitched`). The goals are
/// issue #12's (`GOAL`), on the whole mean thrust here: PteraSoftware's
/// glide thrust is not on record, so the thrust's difference is taken
/// relative to max(|C_P|, |C_T|) of PteraSoftware. Measured: paper ΔL
/// +9.3 %, ΔT +2.0 %, ΔP +12.7 %; corrected +3.1 %, −5.8 %, +3.1 %. The case's
/// τ = 4° was read off flapline's lattice (the case file, "Why 4°"), not
/// given by PteraSoftware, which is a caveat on the lift.
#[test]
fn the_corrected_closed_form_meets_the_goals_against_pterasoftware() {
    let kin = Wingbeat {
        omega: case::OMEGA,
        flap_amplitude: case::PHI_DEG.to_radians(),
        ..Default::default()
    }
    .kinematics_pitched(case::TAU_DEG.to_radians());
    let rows = reference();
    let ptera = |q: &str| rows.iter().find(|r| r.0 == q).expect("in the CSV").1;
    let (cl, ct, cp) = (ptera("CL"), ptera("CT"), ptera("CP"));
    let differences = |model: Model| {
        let wing = corrections::wing(case::config(0.0).aspect_ratio, model).unwrap();
        let m = corrections::analyse(&wing, &kin, model).mean;
        // Both wings in ½ρv²·S_pair: twice the one-wing loads in ρSv².
        let (l, t, p) = (2.0 * m.lift, 2.0 * m.thrust, 2.0 * m.power);
        [
            100.0 * (l / cl - 1.0),
            100.0 * (t - ct) / cp.max(ct.abs()),
            100.0 * (p / cp - 1.0),
        ]
    };
    let paper = differences(Model::Paper);
    let corrected = differences(Model::Corrected(Corrections::ALL));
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
