//! The validation table: the closed form (quasi-steady lifting line,
//! `wingbeat::analyse`) and the corrected model (`corrections::analyse`
//! with every correction) against the unsteady vortex-lattice method over
//! A ∈ {6, 8, 12}, ω ∈ {0.1, 0.25, 0.5, 1, 1.5, 2}, κ ∈ {0, 0.5, 0.9} at
//! Φ = 0.2 rad, and A ∈ {6, 8, 12}, ω ∈ {0.25, 0.5, 1, 1.5}, κ ∈ {0, 0.9} at
//! Φ = 0.35 rad.
//!
//! The wingbeat is the standard one of MODEL.md, tethered, with flap
//! amplitude Φ, ᾱ_g0 = 0.05 rad and nothing else (no mean twist gradient,
//! flap angle or sweep). Both models give the right wing's cycle means of lift, thrust and
//! power and the efficiency η = (⟨T⟩ − T_glide)/⟨P⟩. For the VLM, T_glide is
//! the near-field thrust (minus the Kutta–Joukowski induced drag, with
//! leading-edge suction) of a steady VLM run on the same mesh at the mean
//! angles: the same force evaluation as the flapping run, so that
//! discretisation errors of the drag cancel in ⟨T⟩ − T_glide. (The Trefftz
//! drag of that run is 0.4–0.9 % larger.)
//!
//! Every difference is the closed form's error with the VLM as reference,
//! Δ = (closed form − VLM)/|VLM|. ΔT is that of the flapping thrust
//! ⟨T⟩ − T_glide, the numerator of η: ⟨T⟩ itself changes sign inside the
//! grid (drag at low ω, thrust at high ω), where its relative difference
//! would mean nothing. The CSV also holds ⟨T⟩ and T_glide of both. For the
//! corrected model, ΔT is taken relative to max(|⟨P⟩|, |⟨T⟩ − T_glide|) of
//! the VLM (issue #12's measure, finite where the flapping thrust is small).
//!
//! With FLAPLINE_REGENERATE_VALIDATION=1 the test writes
//! tests/validation/vlm_closed_form.{csv,md}; otherwise it checks that the
//! fresh numbers are those of the stored CSV and that the stored markdown is
//! the rendering of the stored CSV, so the table in the repository is always
//! what the code gives. It also asserts the physics the table shows. The
//! grid, the models' means, the rows and their CSV and Markdown are in
//! `vlm_validation/table.rs`; the checks are here.
//!
//! Discretisation (justified by `table_discretisation_is_converged`, which
//! runs under VLM_HEAVY=1 or in release builds): SmallAmplitude geometry,
//! 8 × 32 panels (cosine), 40 steps per cycle; 2 cycles for ω ≤ 0.5, 3 at
//! ω = 1, 4 at ω = 1.5 and 2, so the averaged cycle starts at least 8.4 semi-spans
//! of wake after the impulsive start.

mod common;

use common::validation::{cycles, vlm_config, wingbeat, ALPHA, GOAL, GOAL_OMEGA, MESH};
use common::{heavy, vlm_glide};
use flapline::corrections::{Corrections, Model};
use flapline::vlm::{Geometry, VlmConfig};
use std::time::Instant;

#[path = "vlm_validation/table.rs"]
mod table;

use table::*;

#[test]
fn validation_table() {
    let start = Instant::now();
    let rows = table();
    let elapsed = start.elapsed().as_secs_f64();
    println!("{} cases in {elapsed:.1} s", rows.len());
    print!("{}", markdown(&rows));

    let (csv_path, md_path) = (
        dir().join("vlm_closed_form.csv"),
        dir().join("vlm_closed_form.md"),
    );
    if std::env::var("FLAPLINE_REGENERATE_VALIDATION").as_deref() == Ok("1") {
        std::fs::create_dir_all(dir()).expect("create tests/validation");
        let text = csv(&rows);
        std::fs::write(&csv_path, &text).expect("write the CSV");
        // Rendered from the CSV as written, as the check below does.
        let written: Vec<Row> = parse_csv(&text).into_iter().map(|(r, _)| r).collect();
        std::fs::write(&md_path, markdown(&written)).expect("write the markdown");
        println!("wrote {} and {}", csv_path.display(), md_path.display());
    } else {
        let msg = "missing: run with FLAPLINE_REGENERATE_VALIDATION=1";
        let (stored, eta): (Vec<Row>, Vec<[f64; 3]>) =
            parse_csv(&std::fs::read_to_string(&csv_path).expect(msg))
                .into_iter()
                .unzip();
        // The stored values have 10 significant digits (rounding 5e-10) and
        // the Δ 6 decimals of a percent. The solver's sums are deterministic
        // (no thread-count dependence), so what differs across platforms is
        // libm rounding (~1e-15), amplified at most ~60× in ⟨T⟩ − T_glide.
        // 1e-8 relative (1e-6 points for Δ) covers both, and is far below
        // any change of the code or the discretisation (one more step per
        // cycle moves values by ~1e-3).
        assert_eq!(stored.len(), rows.len(), "cases in the stored CSV");
        for ((s, r), e) in stored.iter().zip(&rows).zip(&eta) {
            let case = format!(
                "A = {}, Φ = {}, ω = {}, κ = {}",
                r.a, r.phi, r.omega, r.kappa
            );
            assert_eq!(
                (s.a, s.phi, s.omega, s.kappa, s.cycles),
                (r.a, r.phi, r.omega, r.kappa, r.cycles),
                "{case}"
            );
            for (x, y) in [
                (s.cf.lift, r.cf.lift),
                (s.vlm.lift, r.vlm.lift),
                (s.cf.thrust, r.cf.thrust),
                (s.vlm.thrust, r.vlm.thrust),
                (s.cf.glide_thrust, r.cf.glide_thrust),
                (s.vlm.glide_thrust, r.vlm.glide_thrust),
                (s.cf.power, r.cf.power),
                (s.vlm.power, r.vlm.power),
                (e[0], r.cf.efficiency()),
                (e[1], r.vlm.efficiency()),
                (s.corr.lift, r.corr.lift),
                (s.corr.thrust, r.corr.thrust),
                (s.corr.glide_thrust, r.corr.glide_thrust),
                (s.corr.power, r.corr.power),
                (e[2], r.corr.efficiency()),
            ] {
                assert!(close(y, x, 1e-8), "{case}: fresh {y} vs stored {x}");
            }
            for (x, y) in s.d.iter().chain(&s.dc).zip(r.d.iter().chain(&r.dc)) {
                assert!((x - y).abs() <= 1e-6, "{case}: Δ fresh {y} vs stored {x}");
            }
        }
        let md = std::fs::read_to_string(&md_path).expect(msg);
        assert!(
            md == markdown(&stored),
            "vlm_closed_form.md is not the rendering of vlm_closed_form.csv: regenerate"
        );
    }
    check_physics(&rows);
}

/// What the table must show, physically.
fn check_physics(rows: &[Row]) {
    let w0 = OMEGA[0];
    let mut deficits = vec![];
    for &a in &ASPECT {
        // 1. Mean lift. Both models are linear in the angles to leading
        // order, so the mean lift is the steady lift at the mean angles: the
        // closed form's excess at the lowest ω must be that over the steady
        // VLM on the same mesh (the lifting-surface deficit: 7.4 %, 5.0 %,
        // 2.8 % at A = 6, 8, 12 in this convention; vlm_steady has the VLM
        // 6.8 % and 2.7 % below the lifting line at A = 6 and 12 on 8 × 40
        // panels), compounded with the mean tilt of the lift by the flap
        // angle, ⟨cos ϕ⟩ = 1 − Φ²/4 (second order in Φ: the VLM keeps it,
        // the closed form drops it). Measured within 0.005 points of that;
        // allowed 0.05 (the residual unsteadiness at k0 = 0.02, and Φ⁴).
        let kin = wingbeat(PHI, w0, 0.0, ALPHA);
        let cfg = vlm_config(a, w0, MESH, cycles(w0));
        let steady = vlm_glide(&cfg, &kin).mean.lift;
        let cf = closed_form(a, &kin).lift;
        let lift_steady = pct(cf, steady);
        deficits.push(lift_steady);
        let tilt = 100.0 * PHI * PHI / 4.0;
        for &k in &KAPPA {
            let r = find(rows, a, w0, k);
            let expected = (1.0 + lift_steady / 100.0) / (1.0 - tilt / 100.0) * 100.0 - 100.0;
            println!(
                "A = {a}, κ = {k}: ΔL {:.3} at ω = {w0}, steady {lift_steady:.3}, steady with tilt {expected:.3}",
                r.d[0]
            );
            assert!(
                (r.d[0] - expected).abs() < 0.05,
                "A = {a}, κ = {k}: ΔL {} vs steady {lift_steady} + tilt {tilt}",
                r.d[0]
            );
        }
        // ... and nearly the same at every ω: within 0.35 points up to
        // ω = 1 (measured 0.24; the periodicity error is below 0.1), within
        // 1.2 at ω = 2 (measured 0.95: second-order (Φ²) unsteady terms of
        // the VLM's mean lift, which depend on κ and which the linear closed
        // form lacks).
        let spread = |wmax: f64| {
            let v: Vec<f64> = rows
                .iter()
                .filter(|r| r.phi == PHI && r.a == a && r.omega <= wmax)
                .map(|r| r.d[0])
                .collect();
            let (lo, hi) = v
                .iter()
                .fold((f64::MAX, f64::MIN), |(l, h), &x| (l.min(x), h.max(x)));
            assert!(lo > 0.0, "A = {a}: the lifting line over-predicts the lift");
            hi - lo
        };
        assert!(spread(1.0) < 0.35, "A = {a}: {}", spread(1.0));
        assert!(spread(2.0) < 1.2, "A = {a}: {}", spread(2.0));

        for &k in &KAPPA {
            let d = |i: usize| -> Vec<f64> {
                OMEGA
                    .iter()
                    .map(|&w| find(rows, a, w, k).d[i].abs())
                    .collect()
            };
            // 2. The closed form is quasi-steady: its power error grows
            // with ω at every step up to ω = 1 (the wake's unsteady deficit
            // grows with the frequency), and its flapping-thrust error from
            // ω = 0.5 on (below, the Φ²ᾱ0² terms of 4 dominate it). At ω = 2
            // both are beyond 5 % and beyond their values at ω = 0.5: the
            // closed form has stopped. (|ΔP| need not grow from ω = 1 to 2:
            // at A = 6, κ = 0.9 it falls from 26 % to 19 %.)
            let p = d(2);
            assert!(
                p[..4].windows(2).all(|w| w[1] > w[0]),
                "A = {a}, κ = {k}: |ΔP| {p:?}"
            );
            let t = d(1);
            assert!(
                t[2..].windows(2).all(|w| w[1] > w[0]),
                "A = {a}, κ = {k}: |ΔT| {t:?}"
            );
            let last = OMEGA.len() - 1;
            assert!(
                t[last] > WITHIN.max(t[2]) && p[last] > WITHIN.max(p[2]),
                "A = {a}, κ = {k}"
            );
            // 3. In between, the efficiency, a ratio in which the lifting-
            // surface deficits of thrust and power largely cancel, stays
            // within 5 % at ω = 0.5 and 1 for the rigid and the half-twisted
            // wing (measured at most 4.3 %).
            if k < 0.9 {
                for i in [2, 3] {
                    let e = find(rows, a, OMEGA[i], k).d[3];
                    assert!(
                        e.abs() < WITHIN,
                        "A = {a}, κ = {k}, ω = {}: Δη {e}",
                        OMEGA[i]
                    );
                }
            }
            // 4. At the lowest ω the efficiency gap is large: the flapping
            // thrust (order ω²Φ²) no longer dominates terms of order Φ²ᾱ0²
            // that the closed form drops (see the test below); measured
            // 10–58 %.
            assert!(find(rows, a, w0, k).d[3].abs() > WITHIN);
        }
    }
    // The steady deficit is positive, shrinks as A grows, and lies within
    // vlm_steady's bounds (VLM at most 8.2 % and 3.3 % below the lifting
    // line at A = 6 and 12, i.e. closed form at most 8.93 % and 3.41 % above).
    assert!(
        deficits.windows(2).all(|w| w[1] < w[0]) && deficits[2] > 0.0,
        "{deficits:?}"
    );
    assert!(deficits[0] < 8.93 && deficits[2] < 3.41, "{deficits:?}");
    // 5. The unsteady error grows with the reduced frequency: at equal ω,
    // |ΔP| at ω = 2 is larger at A = 6 (k0 = 0.42) than at A = 12
    // (k0 = 0.21) for the rigid wing.
    let p = |a| find(rows, a, 2.0, 0.0).d[2].abs();
    assert!(p(6.0) > p(12.0), "{} {}", p(6.0), p(12.0));
    check_corrected(rows);
}

/// What the corrected model must show against the same VLM (issue #12).
fn check_corrected(rows: &[Row]) {
    for r in rows {
        let case = format!(
            "A = {}, Φ = {}, ω = {}, κ = {}",
            r.a, r.phi, r.omega, r.kappa
        );
        // 6. Mean lift: the finite-chord and finite-amplitude corrections
        // bring it within the goal of 4 % everywhere (measured at most
        // 3.7 %, at A = 6: Jones' E accounts for about half of the lattice's
        // deficit there), and closer than the paper in every case.
        assert!(r.dc[0].abs() <= GOAL[0], "{case}: ΔL {}", r.dc[0]);
        assert!(r.dc[0].abs() < r.d[0].abs(), "{case}");
        // 7. Power: closer than the paper in every case up to ω = 1.5 (at
        // ω = 2 not at A = 6, κ = 0.9: −28.3 % against +19.0 %).
        if r.omega <= GOAL_OMEGA.1 {
            assert!(
                r.dc[2].abs() < r.d[2].abs(),
                "{case}: ΔP {} vs {}",
                r.dc[2],
                r.d[2]
            );
        }
        if r.in_goal_region() {
            // 8. Within the goals everywhere in the goal region but at
            // A = 6, ω = 0.25, κ = 0 (measured ΔP +4.0 and +4.1 % at Φ = 0.2
            // and 0.35): the corrected wing's steady excess of power at
            // A = 6, +5.6 % at ω = 0.1 where every lag is small, that the
            // lag takes down only as ω grows. Allowed 4.5 % there.
            let corner = r.a == 6.0 && r.omega == 0.25 && r.kappa == 0.0;
            let p = if corner { 4.5 } else { GOAL[2] };
            assert!(r.dc[2].abs() <= p, "{case}: ΔP {}", r.dc[2]);
            assert!(r.dc[1].abs() <= GOAL[1], "{case}: ΔT* {}", r.dc[1]);
            assert_eq!(r.beyond_goal().is_empty(), !corner, "{case}");
        }
    }
}

#[test]
fn low_frequency_efficiency_gap_is_second_order_in_the_mean_angle() {
    // At ω = 0.1 the flapping thrust (order ω²Φ²) is small, so terms of
    // order Φ²ᾱ0² that the closed form drops (the flap angle tilting the
    // glide loads) matter: in the closed form ⟨T⟩ − T_glide does not depend
    // on ᾱ0 at all (exactly: the cross terms average out), while in the VLM
    // its excess over the ᾱ0 = 0 value must scale as ᾱ0² (ratio 4 between
    // ᾱ0 = 0.05 and 0.025; measured 4.00, allowed 3.6–4.4 for the
    // fourth-order terms), and with ᾱ0 = 0 the efficiency gap must be a
    // tenth of that at 0.05 or less (measured −0.4 % against −58 %).
    let (a, omega, kappa) = (6.0, 0.1, 0.9);
    let cfg = vlm_config(a, omega, MESH, cycles(omega));
    let at = |alpha: f64| {
        let kin = wingbeat(PHI, omega, kappa, alpha);
        (closed_form(a, &kin), vlm(&cfg, &kin))
    };
    let (cf0, v0) = at(0.0);
    let (cf1, v1) = at(0.025);
    let (cf2, v2) = at(0.05);
    for cf in [cf1, cf2] {
        assert!(close(cf.flap_thrust(), cf0.flap_thrust(), 1e-12));
    }
    let ratio = (v2.flap_thrust() - v0.flap_thrust()) / (v1.flap_thrust() - v0.flap_thrust());
    println!("VLM flapping-thrust excess ratio {ratio}");
    assert!((3.6..=4.4).contains(&ratio), "{ratio}");
    let gap0 = pct(cf0.efficiency(), v0.efficiency());
    let gap2 = pct(cf2.efficiency(), v2.efficiency());
    println!("Δη: {gap0} % at ᾱ0 = 0, {gap2} % at ᾱ0 = 0.05");
    assert!(gap0.abs() < gap2.abs() / 10.0, "{gap0} {gap2}");
}

#[test]
fn table_discretisation_is_converged() {
    // The table's mesh, step and cycles against 12 × 48 panels, 80 steps
    // per cycle and one more cycle, at the grid's corners (lowest and
    // highest ω, longest and shortest chord): the VLM's mean lift must move
    // by at most 0.2 %, its flapping thrust ⟨T⟩ − T_glide and power by at
    // most 2 %, its efficiency by at most 1 % (measured at most 0.04 %,
    // 1.2 %, 1.1 % and 0.25 %; the largest at A = 12, ω = 2, κ = 0.9 with
    // 12 × 48 panels and at A = 6, ω = 2 with 80 steps). Heavy: 6–11 s in
    // the test profile. Doubling the steps understates the step's error in
    // power, which converges as about √dt: at A = 6, ω = 0.25, 40 → 400
    // steps raise P by 0.18 % (tests/vlm_a6_convergence.rs).
    if !heavy() {
        println!("skipped: set VLM_HEAVY=1");
        return;
    }
    for (a, phi, omega, kappa) in [
        (6.0, PHI, 2.0, 0.0),
        (12.0, PHI, 2.0, 0.9),
        (6.0, PHI, 0.1, 0.0),
        (12.0, PHI, 0.1, 0.9),
        (6.0, PHI_LARGE, 1.5, 0.0),
    ] {
        let kin = wingbeat(phi, omega, kappa, ALPHA);
        let cyc = cycles(omega);
        let run = |mesh, cyc| vlm(&vlm_config(a, omega, mesh, cyc), &kin);
        let q = |m: Means| [m.lift, m.flap_thrust(), m.power, m.efficiency()];
        let base = q(run(MESH, cyc));
        let refined = [
            ((12, 48, MESH.2), cyc),
            ((MESH.0, MESH.1, 2 * MESH.2), cyc),
            (MESH, cyc + 1),
        ];
        for (mesh, cyc) in refined {
            let fine = q(run(mesh, cyc));
            let change: Vec<f64> = fine
                .iter()
                .zip(&base)
                .map(|(f, b)| 100.0 * (f / b - 1.0))
                .collect();
            println!(
                "A = {a}, Φ = {phi}, ω = {omega}, κ = {kappa}, {mesh:?}, {cyc} cycles: \
                 change of L, T_f, P, η {change:.3?} %"
            );
            assert!(change[0].abs() < 0.2, "{mesh:?}: {change:?}");
            assert!(
                change[1..3].iter().all(|c| c.abs() < 2.0),
                "{mesh:?}: {change:?}"
            );
            assert!(change[3].abs() < 1.0, "{mesh:?}: {change:?}");
        }
    }
}

#[test]
fn exact_geometry_cross_check() {
    // Issue #12 asks for a check beyond the small-amplitude lattice. Beside
    // the PteraSoftware case itself (tests/vlm_pterasoftware.rs, whose
    // body pitch is inferred), this uses the project's lattice in exact
    // geometry (mesh rebuilt from the exact rotations, wake fixed in the
    // air) on the table's mesh, steps and cycles, at the PteraSoftware
    // case's A = 8, Φ = 20° = 0.349 rad, ω = 0.5, with ᾱ_g0 = 0.05 and
    // κ = 0 and 0.5. The corrected model must be closer to it than the
    // paper's on mean lift and power, and within the goals there
    // (measured: paper ΔL +4.7/+5.0 %, ΔT* +7.6/+10.8 %, ΔP +11.1/+12.0 %;
    // corrected −1.2/−0.8 %, −2.1/+1.1 %, +1.7/+1.9 % at κ = 0/0.5).
    // Heavy: about 4 s in release.
    if !heavy() {
        println!("skipped: set VLM_HEAVY=1");
        return;
    }
    let (a, phi, omega) = (8.0, 20f64.to_radians(), 0.5);
    for kappa in [0.0, 0.5] {
        let kin = wingbeat(phi, omega, kappa, ALPHA);
        let cfg = VlmConfig {
            geometry: Geometry::Exact,
            ..vlm_config(a, omega, MESH, cycles(omega))
        };
        let exact = vlm(&cfg, &kin);
        let paper = differences(&closed_form(a, &kin), &exact, true);
        let corr = differences(
            &model_means(a, &kin, Model::Corrected(Corrections::ALL)),
            &exact,
            true,
        );
        println!(
            "A = {a}, Φ = {phi:.3}, ω = {omega}, κ = {kappa}, exact geometry: \
             paper ΔL {:+.2} ΔT* {:+.2} ΔP {:+.2} %; corrected ΔL {:+.2} ΔT* {:+.2} ΔP {:+.2} %",
            paper[0], paper[1], paper[2], corr[0], corr[1], corr[2]
        );
        assert!(corr[0].abs() < paper[0].abs() && corr[2].abs() < paper[2].abs());
        assert!(corr[0].abs() <= GOAL[0] && corr[1].abs() <= GOAL[1] && corr[2].abs() <= GOAL[2]);
    }
}
