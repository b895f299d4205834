//! The oscillating-wake correction (`corrections::oscillating_wake`)
//! measured against issue #12's goals with the stored VLM values of
//! tests/validation/vlm_closed_form.csv (no VLM run: the corrected model is
//! recomputed for each case, seconds).
//!
//! The counts are printed (`cargo test --release --test
//! oscillating_wake_goals -- --nocapture`), each variant against the strip
//! lag ([`Corrections::STRIP_LAG`], the corrected model until 2026-12-16);
//! the test asserts that the recomputed model ([`Corrections::ALL`]) is the
//! stored one, so that the comparison is with the table's model, that the
//! corrections change the means and the order of the variants the README
//! gives. A second test checks the chosen variant on held-out lattice cases.

mod common;

use common::validation::{
    cycles, goal_differences, meets_goals, model_three, vlm_config, vlm_three, wingbeat, ALPHA,
    GOAL_OMEGA, MESH,
};
use flapline::corrections::{self, Corrections, Model};
use flapline::wingbeat::Kinematics;

/// Lift, flapping thrust ⟨T⟩ − T_glide and power [ρSv², ρSv², ρSv³].
type Means = [f64; 3];

struct Case {
    a: f64,
    phi: f64,
    omega: f64,
    kappa: f64,
    vlm: Means,
    /// The stored corrected ΔL, ΔT*, ΔP [%].
    stored: [f64; 3],
}

fn cases() -> Vec<Case> {
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/validation/vlm_closed_form.csv"),
    )
    .expect("the stored validation table");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("column {name}"))
    };
    let idx = [
        "A",
        "phi",
        "omega",
        "kappa",
        "lift_vlm",
        "thrust_vlm",
        "glide_thrust_vlm",
        "power_vlm",
        "dL_corr_pct",
        "dT_corr_pct_of_max_P_T",
        "dP_corr_pct",
    ]
    .map(col);
    lines
        .filter(|l| !l.is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let x = |i: usize| -> f64 { f[idx[i]].parse().expect("a number") };
            Case {
                a: x(0),
                phi: x(1),
                omega: x(2),
                kappa: x(3),
                vlm: [x(4), x(5) - x(6), x(7)],
                stored: [x(8), x(9), x(10)],
            }
        })
        .collect()
}

fn means(c: &Case, model: Model) -> Means {
    model_three(c.a, &wingbeat(c.phi, c.omega, c.kappa, ALPHA), model)
}

/// The goal-region count and the worst |ΔL|, |ΔT*|, |ΔP| of `model`, with
/// the per-case differences.
fn score(cases: &[Case], model: Model) -> (usize, [f64; 3], Vec<[f64; 3]>) {
    let mut worst = [0.0_f64; 3];
    let mut count = 0;
    let mut all = Vec::new();
    for c in cases {
        let d = goal_differences(means(c, model), c.vlm);
        all.push(d);
        if (GOAL_OMEGA.0..=GOAL_OMEGA.1).contains(&c.omega) {
            count += meets_goals(&d) as usize;
            for (w, x) in worst.iter_mut().zip(d) {
                *w = w.max(x.abs());
            }
        }
    }
    (count, worst, all)
}

#[test]
fn oscillating_wake_against_the_stored_vlm() {
    let cases = cases();
    assert_eq!(cases.len(), 78);
    // The stored corrected columns are the model's (Corrections::ALL), to
    // the CSV's 6 digits.
    let (n_all, _, d_all) = score(&cases, Model::Corrected(Corrections::ALL));
    for (c, d) in cases.iter().zip(&d_all) {
        for (x, y) in d.iter().zip(c.stored) {
            assert!(
                (x - y).abs() < 1e-4,
                "A = {}, ω = {}: {x} vs {y}",
                c.a,
                c.omega
            );
        }
    }
    // The variants are measured against the strip lag, the corrected
    // model until 2026-12-16.
    let base = Model::Corrected(Corrections::STRIP_LAG);
    let (n0, w0, d0) = score(&cases, base);
    let goal_cases = cases
        .iter()
        .filter(|c| (GOAL_OMEGA.0..=GOAL_OMEGA.1).contains(&c.omega))
        .count();
    let whole0 = d0.iter().filter(|d| meets_goals(d)).count();
    println!("baseline (Corrections::STRIP_LAG): {n0}/{goal_cases} (whole table {whole0}/78), worst |ΔL| {:.2} %, |ΔT*| {:.2} %, |ΔP| {:.2} %", w0[0], w0[1], w0[2]);
    let ow = |streamwise_wake: bool, pitch_rate: bool| Corrections {
        oscillating_wake: true,
        streamwise_wake,
        pitch_rate,
        ..Corrections::STRIP_LAG
    };
    // The variants (reported, not tuned: each kernel is its source's).
    let variants = [
        ("oscillating_wake (Sclavounos)", ow(false, false)),
        (
            "oscillating_wake (Sclavounos) + pitch_rate",
            ow(false, true),
        ),
        (
            "oscillating_wake, streamwise_wake (Bird & Ramesh)",
            ow(true, false),
        ),
        (
            "oscillating_wake, streamwise_wake + pitch_rate",
            ow(true, true),
        ),
        (
            "pitch_rate alone",
            Corrections {
                pitch_rate: true,
                ..Corrections::STRIP_LAG
            },
        ),
        (
            "quasi-steady corrected (no shed_wake)",
            Corrections {
                shed_wake: false,
                ..Corrections::STRIP_LAG
            },
        ),
    ];
    let mut moved = 0;
    for (name, c) in variants {
        let (n, w, d) = score(&cases, Model::Corrected(c));
        let whole = d.iter().filter(|d| meets_goals(d)).count();
        println!(
            "\n{name}: {n}/{goal_cases} (whole table {whole}/78), worst |ΔL| {:.2} %, |ΔT*| {:.2} %, |ΔP| {:.2} %",
            w[0], w[1], w[2]
        );
        println!("  case (A, Φ, ω, κ): ΔL, ΔT*, ΔP baseline -> with the variant [%]");
        let (mut fixed, mut lost) = (0, 0);
        for ((c, a), b) in cases.iter().zip(&d0).zip(&d) {
            if !(GOAL_OMEGA.0..=GOAL_OMEGA.1).contains(&c.omega) {
                continue;
            }
            moved += ((a[2] - b[2]).abs() > 0.01) as usize;
            let mark = match (meets_goals(a), meets_goals(b)) {
                (false, true) => {
                    fixed += 1;
                    "fixed"
                }
                (true, false) => {
                    lost += 1;
                    "LOST"
                }
                (false, false) => "still missing",
                (true, true) => continue,
            };
            println!(
                "  {:>4} {:.2} {:>4} {:.1}: {:+6.1} {:+6.1} {:+6.1} -> {:+6.1} {:+6.1} {:+6.1}  {mark}",
                c.a, c.phi, c.omega, c.kappa, a[0], a[1], a[2], b[0], b[1], b[2]
            );
        }
        println!(
            "  fixed {fixed} of the {} misses, lost {lost} of the {n0} passing cases",
            goal_cases - n0
        );
    }
    // The set-up's cost per frequency (printed, not asserted: the machine
    // is shared).
    let wing = corrections::wing(8.0, base).expect("A = 8");
    // The modes' constants once for the wing, as `Flight` builds them.
    let modes = corrections::Modes::new(&wing);
    for (name, c) in [
        ("STRIP_LAG", Corrections::STRIP_LAG),
        (
            "STRIP_LAG + oscillating_wake (Sclavounos)",
            ow(false, false),
        ),
        (
            "ALL (the streamwise wake, tabulated, and the pitch rate)",
            Corrections::ALL,
        ),
    ] {
        let t = std::time::Instant::now();
        let runs = 200;
        for i in 0..runs {
            let s = corrections::setup(&wing, &modes, 1.0 + 1e-3 * i as f64, Model::Corrected(c));
            std::hint::black_box(s);
        }
        println!(
            "set-up {name}: {:.1} µs per frequency",
            t.elapsed().as_secs_f64() * 1e6 / runs as f64
        );
    }
    // The corrections act: they move the goal region's power.
    assert!(moved > 0);
    // What the README says of them: Sclavounos' wake meets fewer goals
    // than the strip lag, the streamwise wake with the pitch rate (the
    // model's corrections) more.
    let count = |c: Corrections| score(&cases, Model::Corrected(c)).0;
    assert!(count(ow(false, false)) < n0);
    assert_eq!(ow(true, true), Corrections::ALL);
    assert!(n_all > n0);
}

/// The streamwise wake with the pitch rate (now in `Corrections::ALL`) was
/// picked among the variants above by the same 60 cases it is measured
/// on. A check on cases that took
/// no part in the choice: the lattice of the table (tests/vlm_validation.rs:
/// 8 × 32 panels, 40 steps a cycle, 2 to 4 cycles), at aspect ratios,
/// frequencies, twist ratios, an amplitude and a root angle that the table
/// does not have (A = 7 and 10; ω = 0.4, 0.75, 1.25; κ = 0.2 and 0.7;
/// Φ = 0.28 rad, ᾱ_g0 = 0.08 rad).
#[test]
fn held_out_cases() {
    let streamwise_pitch = Corrections::ALL;
    let (phi, alpha) = (0.28, 0.08);
    let (mut base, mut variant, mut cases) = (0, 0, 0);
    let mut worst = [[0.0_f64; 3]; 2];
    for a in [7.0, 10.0] {
        for omega in [0.4, 0.75, 1.25] {
            for kappa in [0.2, 0.7] {
                let kin = wingbeat(phi, omega, kappa, alpha);
                let vlm = vlm_means(a, omega, &kin);
                let mut line = format!("A = {a}, ω = {omega}, κ = {kappa}:");
                for (k, c) in [Corrections::STRIP_LAG, streamwise_pitch]
                    .into_iter()
                    .enumerate()
                {
                    let m = model_three(a, &kin, Model::Corrected(c));
                    let d = goal_differences(m, vlm);
                    for (w, x) in worst[k].iter_mut().zip(d) {
                        *w = w.max(x.abs());
                    }
                    let ok = meets_goals(&d);
                    *[&mut base, &mut variant][k] += ok as usize;
                    line += &format!(
                        "  {:+.1} {:+.1} {:+.1}{}",
                        d[0],
                        d[1],
                        d[2],
                        if ok { "" } else { " ✗" }
                    );
                }
                println!("{line}");
                cases += 1;
            }
        }
    }
    println!(
        "held out: the strip lag {base}/{cases}, worst {:.1} {:.1} {:.1} %; \
         Corrections::ALL (streamwise wake, pitch rate) {variant}/{cases}, worst {:.1} {:.1} {:.1} %",
        worst[0][0], worst[0][1], worst[0][2], worst[1][0], worst[1][1], worst[1][2]
    );
    // As measured (2026-12-16): 11 and 12 of the 12 within the goals, the
    // worst |ΔT*| 8.0 % and 3.7 %: the variant holds on cases it was not
    // chosen by.
    assert_eq!(cases, 12);
    assert!(variant >= base && variant == cases, "{variant} vs {base}");
    assert!(worst[1][1] < worst[0][1]);
}

/// The lattice's lift, flapping thrust and power of `kin` (the table's
/// discretisation).
fn vlm_means(a: f64, omega: f64, kin: &Kinematics) -> Means {
    vlm_three(&vlm_config(a, omega, MESH, cycles(omega)), kin)
}
