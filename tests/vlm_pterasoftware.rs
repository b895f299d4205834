//! flapline's exact-geometry VLM on the PteraSoftware case of
//! tests/validation/pterasoftware_case.md, against PteraSoftware 5.1.0's
//! means (tests/validation/pterasoftware_case.csv).
//!
//! Tolerances (the case file says why): C_L and C_P within 2 %, C_T within
//! 5 %. Measured: −0.97 %, +1.99 % and −0.87 %. Heavy (about 1 s in
//! release, 4 s in the test profile): runs in release builds or with
//! VLM_HEAVY set.

#[path = "common/pterasoftware_case.rs"]
mod case;
mod common;

use common::heavy;
use flapline::vlm::solve;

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
