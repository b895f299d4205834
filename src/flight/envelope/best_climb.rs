//! The envelope's best climb where it is the crossing of two limits (stall
//! below, power above): a kink, solved as the crossing of the two limits'
//! branches rather than closed in on by golden sections; the scan's other
//! peaks; and the climbs toward an edge of their speeds, where they can
//! rise unseen by the scan.

use super::{BestClimb, SPEED_TOL};
use crate::flight::climb::ClimbStart;
use crate::flight::{Climb, Flight, Limit};
use crate::solve;

/// The speed of the best climb where it is the crossing of two limits
/// [m/s]: the scan's best speed (the least of `scan`, the climb rates
/// negated) has neighbours on the grid `speeds` whose binding `limits`
/// differ, the best's own being one of them, and
/// [`solve::minimise_at_crossing`] finds the crossing from the three, each
/// step a climb by `climb_at` (None where it binds by a third limit). None
/// where there is no such crossing minimum.
pub(super) fn best_climb_crossing(
    speeds: &[f64],
    scan: &[f64],
    limits: &[Option<Limit>],
    mut climb_at: impl FnMut(f64) -> Option<Climb>,
) -> Option<f64> {
    let (k, best) = solve::least(scan)?;
    if !best.is_finite() || k == 0 || k + 1 >= scan.len() {
        return None;
    }
    let (below, above) = (limits[k - 1]?, limits[k + 1]?);
    if below == above || !(limits[k] == Some(below) || limits[k] == Some(above)) {
        return None;
    }
    let known: Vec<solve::Branched> = (k - 1..=k + 1)
        .map(|i| solve::Branched {
            x: speeds[i],
            value: scan[i],
            right: limits[i] == Some(above),
        })
        .collect();
    let step = |v: f64| {
        let c = climb_at(v)?;
        (c.limited_by == below || c.limited_by == above).then_some((-c.rate, c.limited_by == above))
    };
    solve::minimise_at_crossing(step, &known, SPEED_TOL).map(|p| p.x)
}

/// The most other peaks of the scan's climbs searched ([`other_peaks`]).
const MAX_OTHER_PEAKS: usize = 3;
/// How far a peak of the climbs may rise between the scan's speeds, in
/// steps of the scan next to it ([`other_peaks`]): an assumption. Where
/// the climb is a kink of two straight branches, the kink lies within one
/// spacing of the scan's speed before it, and rises above it by at most
/// about the rising branch's step (the spacing grows by 7 % a step, even
/// in log v); twice that allows for curved branches.
const PEAK_REACH: f64 = 2.0;

/// Whether `scan[i]` is a peak of the climbs: a local least of `scan`
/// (climb rates negated; ∞ where there is no climb), finite and no
/// greater than either neighbour (a missing neighbour counts as ∞).
pub(super) fn is_peak(scan: &[f64], i: usize) -> bool {
    let at = |j: Option<usize>| {
        j.and_then(|j| scan.get(j))
            .copied()
            .unwrap_or(f64::INFINITY)
    };
    let s = scan[i];
    s.is_finite() && s <= at(i.checked_sub(1)) && s <= at(Some(i + 1))
}

/// The scan's other peaks where a better best climb than the one found
/// around the scan's best `k` might lie, each as (its index, the least
/// negated climb rate it might reach), most promising first and at most
/// [`MAX_OTHER_PEAKS`]. A peak ([`is_peak`]) other than `k` might reach its
/// value less [`PEAK_REACH`] times its larger step to a neighbour with a
/// climb, or anything (−∞) where neither neighbour has one. A climb
/// curve can have two peaks (a smooth maximum, and a kink where the
/// stall and power limits cross), and the scan's speeds can fall on
/// either side of the kink's peak, so that the scan's best lies at the
/// other one.
pub(super) fn other_peaks(scan: &[f64], k: usize) -> Vec<(usize, f64)> {
    let mut peaks: Vec<(usize, f64)> = (0..scan.len())
        .filter(|&i| i != k && is_peak(scan, i))
        .map(|i| {
            let s = scan[i];
            let step = [i.checked_sub(1), Some(i + 1)]
                .into_iter()
                .filter_map(|j| scan.get(j?).copied())
                .filter(|x| x.is_finite())
                .map(|x| x - s)
                .fold(None, |m: Option<f64>, d| Some(m.map_or(d, |m| m.max(d))));
            (i, step.map_or(f64::NEG_INFINITY, |d| s - PEAK_REACH * d))
        })
        .collect();
    peaks.sort_by(|a, b| a.1.total_cmp(&b.1));
    peaks.truncate(MAX_OTHER_PEAKS);
    peaks
}

/// Relative step from a scan speed toward an edge of the climbs at which
/// [`best_toward_edge`] compares the rate [-]: small beside the scan's
/// 7.1 % (so that the probe lies between the speed and the edge unless
/// the edge is that close) and large beside the climbs' noise (1e-11 of
/// the angle: a rate that changes by 0.05 m/s per m/s moves by 4e-5 of a
/// speed of 8 m/s).
const EDGE_PROBE: f64 = 1e-4;
/// Relative tolerance of an edge of the climbs in [`best_toward_edge`]
/// [-]: loose beside the searches' 1e-10, since about half its steps
/// fall where there is no climb, each a search on full trims that finds
/// none; next to the edge the rate changes by about 0.05 m/s per m/s, so
/// 1e-6 of 8 m/s moves it by 4e-7 m/s.
const EDGE_TOL: f64 = 1e-6;

/// The best climb between the scan speed `v_in` (negated climb rate
/// `f_in`) and an edge of the climbs on the way to `v_out` (no climb
/// there), each step a negated climb rate by `neg_climb` (∞ where there is
/// none): its speed [m/s] and value, where it is better than `f_in`.
/// The climbs can rise all the way to an edge, where their trims end at a
/// fold, and the scan's speeds then miss it (a 65 g passerine's climbs
/// rise from −0.7548 m/s at 8.1 m/s to −0.7428 at their edge, 7.626 m/s,
/// while the scan's best is the smooth peak at 8.84 m/s, −0.7474). Where
/// the rate a step [`EDGE_PROBE`] toward the edge is no higher, None:
/// an assumption, that the climbs do not turn again between the scan's
/// speed and the edge. Else the edge by bisection to [`EDGE_TOL`], then
/// Brent's minimiser between it and the probe, to `tol`; the least of
/// the edge's, the probe's and the minimiser's. The envelope uses it for
/// the level power and the power per speed too, toward the edges of the
/// scan's trims (`neg_climb` then the power, ∞ where there is no trim).
pub(super) fn best_toward_edge(
    v_in: f64,
    f_in: f64,
    v_out: f64,
    mut neg_climb: impl FnMut(f64) -> f64,
    tol: f64,
) -> Option<(f64, f64)> {
    let probe = v_in + EDGE_PROBE * v_in * (v_out - v_in).signum();
    let f_probe = neg_climb(probe);
    if f_probe >= f_in {
        return None;
    }
    let (mut inside, mut f_inside, mut outside) = (probe, f_probe, v_out);
    while (outside - inside).abs() > EDGE_TOL * inside {
        let mid = 0.5 * (inside + outside);
        let f_mid = neg_climb(mid);
        if f_mid.is_finite() {
            (inside, f_inside) = (mid, f_mid);
        } else {
            outside = mid;
        }
    }
    let brent = solve::minimise_with_value(&mut neg_climb, inside, probe, tol);
    let best = [(inside, f_inside), (probe, f_probe), brent]
        .into_iter()
        .fold((v_in, f_in), |m, x| if x.1 < m.1 { x } else { m });
    (best.1 < f_in).then_some(best)
}

impl Flight {
    /// [`best_toward_edge`] from the scan's speed `v_in` (negated climb
    /// rate `f_in`) toward `v_out`, each step's climb from the last one
    /// found, the first from `start` (the climbs' start after `v_in`): the
    /// best climb there, where it is better than `v_in`'s.
    pub(super) fn best_climb_toward_edge(
        &self,
        v_in: f64,
        f_in: f64,
        v_out: f64,
        mut start: ClimbStart,
    ) -> Option<BestClimb> {
        let mut found = Vec::new();
        let neg_climb = |v: f64| {
            let mut s = start;
            let c = self.climb_from(v, &mut s);
            if let Some(c) = c {
                start = s;
                found.push((v, c));
            }
            c.map_or(f64::INFINITY, |c| -c.rate)
        };
        let (v, _) = best_toward_edge(v_in, f_in, v_out, neg_climb, SPEED_TOL)?;
        let (_, c) = found.iter().rev().find(|(u, _)| *u == v)?;
        Some(BestClimb {
            rate: c.rate,
            speed: v,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::flight::{Flight, Mode};

    /// The best of cold climbs (`Flight::climb`) at `from` + k·`step` for
    /// k = 0…`n` [m/s]: its rate [m/s] and speed [m/s].
    fn best_cold_climb(f: &Flight, from: f64, step: f64, n: usize) -> (f64, f64) {
        (0..=n)
            .map(|i| from + step * i as f64)
            .filter_map(|v| f.climb(v).map(|c| (c.rate, v)))
            .fold((f64::MIN, 0.0), |m, x| if x.0 > m.0 { x } else { m })
    }

    #[test]
    fn best_climb_at_a_crossing_of_limits_is_the_kink() {
        // The paper's bird at 6 Hz: its best climb is where the stall limit
        // (below) gives way to the power limit (above). Checked without the
        // crossing search: the climbs 1e-8 either side are limited by the
        // two, the rate there is the largest of the three (to the climbs'
        // 1e-11), and Brent's minimiser on the climb alone over the scan's
        // bracket finds the same speed to its 1e-10 (golden sections close
        // in on a kink to that tolerance; the crossing search lands within
        // its own 1e-10 of the kink). Paper and corrected, both modes.
        use crate::corrections::{Corrections, Model};
        use crate::flight::fixtures::{pigeon, stroke};
        for mode in [Mode::Tethered, Mode::Free] {
            for model in [Model::Paper, Model::Corrected(Corrections::ALL)] {
                let f = Flight::new(pigeon(), stroke(0.5), 1.225, mode)
                    .unwrap()
                    .with_model(model)
                    .unwrap();
                let best = f.envelope().best_climb.unwrap();
                let v = best.speed;
                let (lo, hi) = (
                    f.climb(v * (1.0 - 1e-8)).unwrap(),
                    f.climb(v * (1.0 + 1e-8)).unwrap(),
                );
                let at = format!("{mode:?} {}", model.name());
                assert_eq!(
                    (lo.limited_by, hi.limited_by),
                    (Limit::Stall, Limit::Power),
                    "{at}"
                );
                let tol = 1e-11 * best.rate;
                assert!(best.rate >= lo.rate.max(hi.rate) - tol, "{at}");
                let rate = |v: f64| -f.climb(v).map_or(f64::NEG_INFINITY, |c| c.rate);
                let brent = solve::minimise(rate, 0.93 * v, 1.07 * v, SPEED_TOL);
                assert!(
                    (brent - v).abs() < 2.0 * SPEED_TOL * v,
                    "{at}: {brent} vs {v}"
                );
            }
        }
    }

    #[test]
    fn a_best_climb_below_the_minimum_level_speed() {
        // Climbing relieves this bird's stall (the lift needed falls as
        // cos γ), so its best climb (8.499 m/s) lies below its minimum
        // level speed (8.578 m/s); the speed limits had been bracketed from
        // the best climb's speed as if level flight were possible there,
        // and the minimum speed came out as that speed. Checked by level
        // trims: the best climb's speed cannot fly level, and the minimum
        // speed is the margin's root (a trim 1e-6 below stalls, one 1e-6
        // above does not; the root is solved to 1e-10). The best climb
        // against Brent's minimiser on cold climbs, to the minimisers'
        // 1e-10 relative in speed (a kink: the rate to 1e-9).
        let f = crate::flight::fixtures::relieved_stall_passerine();
        let e = f.envelope();
        let (best, min) = (e.best_climb.unwrap(), e.min_speed.unwrap());
        let margin = |v: f64| f.relative_margin(f.level_margins(v)).0;
        assert!(margin(best.speed) < 0.0, "{best:?}");
        assert_eq!(min.limited_by, Limit::Stall);
        assert!(margin(min.value * (1.0 - 1e-6)) < 0.0, "{min:?}");
        assert!(margin(min.value * (1.0 + 1e-6)) > 0.0, "{min:?}");
        let rate = |v: f64| -f.climb(v).map_or(f64::NEG_INFINITY, |c| c.rate);
        let brent = solve::minimise(rate, 8.3, 8.7, SPEED_TOL);
        assert!(
            (brent - best.speed).abs() < 4.0 * SPEED_TOL * brent,
            "{best:?}: {brent}"
        );
        assert!((best.rate + rate(brent)).abs() < 1e-9, "{best:?}: {brent}");
    }

    #[test]
    fn the_best_climb_is_one_found_and_no_less_than_the_scans() {
        // Where the search ends at one of the scan's speeds, its climb is
        // the scan's: a climb started afresh there had been reported (the
        // bat's 0.2576 m/s at 10.54 m/s, where the scan's climb, from the
        // speeds below, is 0.3528). Checked against the scan's climbs along
        // the same grid (which `Flight::climbs` repeats, to 1e-12 relative:
        // the same solves from the same starts, the set-up shared or not).
        use crate::flight::envelope::scan_grid;
        let f = crate::flight::fixtures::two_branch_bat();
        let best = f.envelope().best_climb.unwrap();
        let scan = f.climbs(&scan_grid());
        let top = scan
            .iter()
            .flatten()
            .map(|c| c.rate)
            .fold(f64::MIN, f64::max);
        assert!(
            best.rate >= top * (1.0 - 1e-12),
            "{best:?}: the scan's {top}"
        );
    }

    #[test]
    fn the_best_climb_is_searched_at_each_peak_of_the_scan() {
        // The bat's climbs peak twice, and the scan's best is the lower
        // peak: its speeds step over the kink of the higher one. Checked
        // against cold climbs (`Flight::climb`) every 5 cm/s over 5 to
        // 30 m/s: none is better than the best climb by more than the
        // climbs' 1e-9, and the best climb holds both limits where it is
        // (its trim's c_l and power within 1e-9 of their bounds).
        let f = crate::flight::fixtures::two_peaked_bat();
        let best = f.envelope().best_climb.unwrap();
        let top = best_cold_climb(&f, 5.0, 0.05, 500);
        assert!(best.rate >= top.0 - 1e-9, "{best:?}: cold {top:?}");
        crate::flight::fixtures::assert_best_climb_holds_its_limits(&f, &best, 1e-9, "bat");
    }

    #[test]
    fn the_best_climb_is_searched_toward_the_edges_of_the_climbs() {
        // The passerine's climbs rise to the edge where they end (7.626
        // m/s), between the scan's speeds 7.485 (no climb) and 8.016 m/s,
        // whose climb is below the scan's best at 8.583 m/s; the best
        // climb had been the smooth peak, −0.7492 m/s at 8.78 m/s. Checked
        // against cold climbs (`Flight::climb`) every 1 cm/s over 7.5 to
        // 9.5 m/s: none is better than the best climb by more than the
        // climbs' 1e-9, and the best climb is within 4·EDGE_TOL of the
        // edge (no climb that far below it: the bisection's tolerance,
        // with room for Brent's closing in from the probe).
        let f = crate::flight::fixtures::edge_climbing_passerine();
        let best = f.envelope().best_climb.unwrap();
        let top = best_cold_climb(&f, 7.5, 0.01, 200);
        assert!(top.1 < 7.7, "the fixture's climbs: {top:?}");
        assert!(best.rate >= top.0 - 1e-9, "{best:?}: cold {top:?}");
        // Warm climbs along speeds falling to it (a cold climb can miss
        // the last few 1e-5 m/s before the edge: 7.6262 m/s has none).
        let v = best.speed;
        let warm = f.climbs(&[7.7, 7.65, v, v * (1.0 - 4.0 * EDGE_TOL)]);
        assert!(warm[..3].iter().all(Option::is_some), "{best:?}: {warm:?}");
        assert!(warm[3].is_none(), "{best:?}: {warm:?}");
    }

    #[test]
    fn a_smooth_peak_next_to_a_crossing_of_limits_is_not_taken_for_it() {
        // The scan's speeds 19.51 and 20.8974 m/s (stall) and 22.38 m/s
        // (amplitude) looked like a kink between a falling and a rising
        // limit; the stall-limited climbs peak at 20.60 m/s between the
        // first two, and the crossing search had reported the kink,
        // −0.7908 m/s. Checked against cold climbs every 1 cm/s over 19.5
        // to 22 m/s (none better than the best climb by more than the
        // climbs' 1e-9), and the best climb is a smooth peak (the climbs
        // 1e-4 either side no better).
        let f = crate::flight::fixtures::peak_before_kink_bird();
        let best = f.envelope().best_climb.unwrap();
        let top = best_cold_climb(&f, 19.5, 0.01, 250);
        assert!(best.rate >= top.0 - 1e-9, "{best:?}: cold {top:?}");
        for side in [-1e-4, 1e-4] {
            let c = f.climb(best.speed * (1.0 + side)).unwrap();
            assert_eq!(c.limited_by, Limit::Stall, "{best:?}");
            assert!(c.rate <= best.rate + 1e-12, "{best:?}: {c:?}");
        }
    }

    #[test]
    fn the_search_toward_an_edge_finds_a_least_at_the_edge() {
        // f = v above the edge at 1, none below: from 1.07 toward 0.93 the
        // least is the edge, to EDGE_TOL; f = −v falls away from the
        // edge, so there is nothing to find (the probe is no lower).
        let inf = f64::INFINITY;
        let rising = |v: f64| if v >= 1.0 { v } else { inf };
        let (v, fv) = best_toward_edge(1.07, 1.07, 0.93, rising, SPEED_TOL).unwrap();
        assert!(v >= 1.0 && v - 1.0 < 2.0 * EDGE_TOL, "{v}");
        assert_eq!(fv, v);
        let falling = |v: f64| if v >= 1.0 { -v } else { inf };
        assert_eq!(
            best_toward_edge(1.07, -1.07, 0.93, falling, SPEED_TOL),
            None
        );
    }

    #[test]
    fn other_peaks_are_the_scans_other_local_leasts() {
        // Negated climbs: the best (−2) at 2; a second peak (−1.6) at 5,
        // its larger step 0.6 (to −1.0), so it might reach −1.6 − 2·0.6;
        // an island (no climb either side) at 8 might reach anything; the
        // ends and the points on a slope are no peaks.
        let inf = f64::INFINITY;
        let scan = [-1.0, -1.5, -2.0, -1.5, -1.2, -1.6, -1.0, inf, -0.5, inf];
        let peaks = other_peaks(&scan, 2);
        assert_eq!(peaks.len(), 2, "{peaks:?}");
        assert_eq!(peaks[0], (8, f64::NEG_INFINITY));
        assert_eq!(peaks[1].0, 5);
        assert!(
            (peaks[1].1 - (-1.6 - PEAK_REACH * 0.6)).abs() < 1e-12,
            "{peaks:?}"
        );
        // Ten islands besides the best: at most MAX_OTHER_PEAKS of them.
        let many: Vec<f64> = (0..20)
            .map(|i| if i % 2 == 0 { -(i as f64) } else { inf })
            .collect();
        let peaks = other_peaks(&many, 18);
        let at: Vec<usize> = peaks.iter().map(|p| p.0).collect();
        assert_eq!(at.len(), MAX_OTHER_PEAKS, "{peaks:?}");
        assert!(at.iter().all(|&i| i != 18 && i % 2 == 0), "{peaks:?}");
    }
}
