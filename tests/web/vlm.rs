//! The lattice's exports at the JS boundary: `vlmWingbeat`'s round trip
//! and errors, and `VlmRun` in slices against one call.

use serde::Deserialize;
use wasm_bindgen_test::*;

use super::{message, obj, V};
use flapline::wasm;

#[wasm_bindgen_test]
fn vlm_wingbeat_round_trip_and_errors() {
    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase")]
    struct Means {
        lift: f64,
        power: f64,
        efficiency: Option<f64>,
    }
    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase")]
    struct Diff {
        lift: Option<f64>,
    }
    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase")]
    struct Hist {
        t: Vec<f64>,
        lift: Vec<f64>,
        closed_form_lift: Vec<f64>,
    }
    #[derive(Deserialize)]
    #[serde(rename_all = "camelCase")]
    struct Cmp {
        vlm: Means,
        closed_form: Means,
        relative_difference: Diff,
        history: Hist,
    }
    let base = [
        ("aspectRatio", V::N(8.0)),
        ("omega", V::N(0.3)),
        ("flapAmplitude", V::N(0.2)),
        ("meanRootTwist", V::N(0.05)),
        ("chordwisePanels", V::N(2.0)),
        ("spanwisePanels", V::N(8.0)),
        ("stepsPerCycle", V::N(12.0)),
        ("cycles", V::N(2.0)),
    ];
    let c: Cmp = serde_wasm_bindgen::from_value(wasm::vlm_wingbeat(obj(&base)).unwrap()).unwrap();
    assert!(c.vlm.lift > 0.0 && c.vlm.power > 0.0 && c.closed_form.lift > 0.0);
    assert!(c.vlm.efficiency.is_some() && c.closed_form.efficiency.is_some());
    // A coarse lattice at low frequency: within 15 % of the closed form
    // (the lifting-surface deficit at A = 8 alone is about 4 %).
    assert!(c.relative_difference.lift.unwrap().abs() < 0.15);
    assert_eq!(c.history.t.len(), c.history.lift.len());
    assert_eq!(c.history.t.len(), c.history.closed_form_lift.len());
    assert!(!c.history.t.is_empty() && c.history.t[0].abs() < 1e-9);

    let with = |k: &'static str, v: V| {
        let mut p: Vec<(&'static str, V)> = base.to_vec();
        p.retain(|(key, _)| *key != k);
        p.push((k, v));
        message(wasm::vlm_wingbeat(obj(&p)).unwrap_err())
    };
    assert!(with("chordwisePanels", V::N(0.0)).contains("chordwisePanels = 0"));
    assert!(with("spanwisePanels", V::N(2.5)).contains("spanwisePanels = 2.5"));
    assert!(with("geometry", V::S("curved")).contains("curved"));
    assert!(with("chordwisePanel", V::N(4.0)).contains("unknown field `chordwisePanel`"));
    assert!(with("omega", V::N(0.0)).contains("omega = 0"));
    assert!(wasm::vlm_wingbeat(obj(&base)).is_ok());
}

#[wasm_bindgen_test]
fn vlm_run_in_slices_matches_one_call() {
    let input = || {
        obj(&[
            ("aspectRatio", V::N(7.0)),
            ("omega", V::N(0.4)),
            ("flapAmplitude", V::N(0.15)),
            ("meanRootTwist", V::N(0.04)),
            ("twistRatio", V::N(0.5)),
            ("chordwisePanels", V::N(2.0)),
            ("spanwisePanels", V::N(6.0)),
            ("stepsPerCycle", V::N(10.0)),
            ("cycles", V::N(2.0)),
        ])
    };
    let mut run = wasm::VlmRun::new(input()).unwrap();
    let early = message(run.result().unwrap_err());
    assert!(early.contains("not finished (0 of"), "{early}");
    let mut last = 0.0;
    let mut calls = 0;
    loop {
        let f = run.advance(3.0).unwrap();
        assert!(f >= last && f <= 1.0);
        last = f;
        calls += 1;
        if f == 1.0 {
            break;
        }
        assert!(calls < 100);
    }
    assert!(calls > 2, "sliced into {calls} calls");
    let sliced = run.result().unwrap();
    assert!(message(run.result().unwrap_err()).contains("already given its result"));
    let whole = wasm::vlm_wingbeat(input()).unwrap();
    // Same steps in the same order: identical numbers.
    let (a, b): (serde_json_like::Cmp, serde_json_like::Cmp) = (
        serde_wasm_bindgen::from_value(sliced).unwrap(),
        serde_wasm_bindgen::from_value(whole).unwrap(),
    );
    assert_eq!(a, b);
    assert!(message(run.advance(1.0).unwrap_err()).contains("already"));
}

mod serde_json_like {
    use serde::Deserialize;
    #[derive(Deserialize, Debug, PartialEq)]
    #[serde(rename_all = "camelCase")]
    pub struct M {
        pub lift: f64,
        pub thrust: f64,
        pub power: f64,
        pub roll_moment: f64,
        pub efficiency: Option<f64>,
    }
    #[derive(Deserialize, Debug, PartialEq)]
    #[serde(rename_all = "camelCase")]
    pub struct Cmp {
        pub vlm: M,
        pub closed_form: M,
    }
}
