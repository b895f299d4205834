//! The flight envelope: the level trims and climbs along a grid of
//! speeds, and the speed limits, minimum-power, maximum-range and
//! best-climb speeds, each solved rather than read off a grid.

use super::climb::{Climb, ClimbStart};
use super::corrected::TrimStart;
use super::corrected_climb::AtSpeed;
use super::trim::{NoTrim, Trim};
use super::{Flight, Limit};
use crate::solve;
use std::cell::RefCell;

mod best_climb;
mod limits;
use best_climb::{best_climb_crossing, best_toward_edge, is_peak, other_peaks};
use limits::NO_LEVEL_TRIM;

/// A speed and the limit that sets it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimitedSpeed {
    /// Airspeed [m/s].
    pub value: f64,
    /// The limit that sets it: power, stall, or amplitude where the level
    /// trims end there ([`Limit::Amplitude`]).
    pub limited_by: Limit,
}

/// The largest sustained climb over all speeds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BestClimb {
    /// Climb rate [m/s].
    pub rate: f64,
    /// The airspeed where it is reached [m/s].
    pub speed: f64,
}

/// The characteristic speeds of a bird.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Envelope {
    /// Minimum level speed, limited by stall or power.
    pub min_speed: Option<LimitedSpeed>,
    /// Maximum level speed, limited by power.
    pub max_speed: Option<LimitedSpeed>,
    /// Speed of minimum power required [m/s].
    pub min_power_speed: Option<f64>,
    /// Speed of minimum power per speed (maximum range) [m/s].
    pub max_range_speed: Option<f64>,
    /// The best climb and its speed.
    pub best_climb: Option<BestClimb>,
}

/// Speeds scanned for the envelope: 0.3 to 200 m/s, log spaced.
const SCAN_MIN: f64 = 0.3;
const SCAN_MAX: f64 = 200.0;
const SCAN_POINTS: usize = 96;
/// The envelope's scan ends after `HOPELESS_RUN` speeds in a row whose
/// level flight needs more than `HOPELESS` times both the power available
/// and the least level power found below (or that have no level trim,
/// once such a run has begun). Above the speed of least power the power
/// rises as v³ (parasite and profile drag), so no characteristic speed
/// lies past such a run: the maximum speed (power = available) is below
/// it, and so is the longest range, since P/v there is at least
/// 4/4^⅓ = 2.5 times the least power's over its speed. An assumption about
/// the power curve's shape, checked on a randomised sweep (see the README).
const HOPELESS: f64 = 4.0;
/// The run of hopeless speeds that ends the scan ([`HOPELESS`]).
const HOPELESS_RUN: usize = 3;
/// How far above the least power found (or power per speed) the scan's
/// value next to an edge of its trims may lie for the least to be sought
/// toward that edge [-] (see `Flight::envelope_scanning`).
const EDGE_REACH: f64 = 0.25;
/// Relative tolerance of the speed limits (roots of the margins).
pub(super) const SPEED_TOL: f64 = 1e-10;
/// Relative tolerance of the minimising speeds of smooth curves (least
/// power, longest range): a curve known to rounding (1e-16 relative) changes
/// by only f''·δv²/2 near its minimum, so it fixes the minimiser to about
/// √1e-16 = 1e-8, and a finer search spends evaluations on rounding. (The
/// corrected model's trims are iterated to steps of 1e-13, which fix these
/// speeds only to about √1e-13 ≈ 3e-7.)
pub(super) const MINIMISER_TOL: f64 = 1e-8;

impl Flight {
    /// The level trim ([`Flight::trim`] at γ = 0) and the climb
    /// ([`Flight::climbs`]) at each of `speeds` [m/s]: the same results (the
    /// corrected free trims to their 1e-13 tolerance), with each speed's
    /// set-up of the corrected model (the shed wake's lag at that
    /// frequency) built once for both, and the corrected free trims started
    /// from the last one.
    pub fn level_trims_and_climbs(
        &self,
        speeds: &[f64],
    ) -> Vec<(Result<Trim, NoTrim>, Option<Climb>)> {
        let (mut start, mut level) = (ClimbStart::default(), None);
        speeds
            .iter()
            .map(|&v| self.level_trim_and_climb(v, &mut start, &mut level))
            .collect()
    }

    /// The level trim and the climb at speed v [m/s], the climb started
    /// from `start` and the trim from `level` (both updated), sharing the
    /// corrected model's set-up at v.
    pub(super) fn level_trim_and_climb(
        &self,
        v: f64,
        start: &mut ClimbStart,
        level: &mut Option<TrimStart>,
    ) -> (Result<Trim, NoTrim>, Option<Climb>) {
        let at = AtSpeed::new(self, v);
        (
            self.trim_warm(v, 0.0, at.as_ref(), Some(level)),
            self.climb_from_at(v, start, at.as_ref()),
        )
    }

    /// The characteristic speeds, each solved (not read off a grid): the
    /// speed limits and the best climb to 1e-10 relative, the speeds of
    /// least power and longest range to 1e-8 (`MINIMISER_TOL`). The best
    /// climb is found first; the speed limits are the roots of the level
    /// margin on either side of it, or of a scan speed of level flight
    /// where the best climb's speed cannot fly level (climbing can relieve
    /// a stall, so a best climb can lie below the minimum level speed).
    pub fn envelope(&self) -> Envelope {
        self.envelope_scanning(HOPELESS)
    }

    /// [`Flight::envelope`] with the scan's end at `hopeless_factor` times
    /// the power ([`HOPELESS`]; infinite for the whole scan).
    fn envelope_scanning(&self, hopeless_factor: f64) -> Envelope {
        let speeds = scan_grid();
        // The level power at v, the trim started from `level`: each search
        // below keeps its own, its speeds closing in on its answer (the
        // corrected trims then start from the search's last three).
        let power = |v: f64, level: &mut Option<TrimStart>| {
            self.trim_warm(v, 0.0, None, Some(level))
                .ok()
                .map_or(f64::INFINITY, |t| t.power_required)
        };
        // The level trims and the climbs along the scan (sharing each
        // speed's set-up), then the minimisations; the climbs each
        // started from the roots of the one before. The level margins
        // come from the scan's trims.
        let (mut start, mut level) = (ClimbStart::default(), None);
        let (mut powers, mut scan, mut margins) = (Vec::new(), Vec::new(), Vec::new());
        let (mut limits, mut climbs) = (Vec::new(), Vec::new());
        // The climbs' start after the speed that follows each peak of the
        // scan's climbs (`best_climb::is_peak`), by the peak's index (see
        // the best climb below).
        let mut peak_starts: Vec<(usize, ClimbStart)> = Vec::new();
        // Each edge of the scan's climbs: the index of its speed with a
        // climb, the neighbour's without, and the climbs' start after the
        // first.
        let mut edges: Vec<(usize, usize, ClimbStart)> = Vec::new();
        // Each edge of the scan's level trims: the index of its speed with
        // a trim and the neighbour's without.
        let mut trim_edges: Vec<(usize, usize)> = Vec::new();
        // The least level power so far [W] and the run of hopeless speeds
        // (see `HOPELESS`) that ends the scan.
        let (mut least, mut hopeless) = (f64::INFINITY, 0);
        let pa = self.bird.power_available_w;
        for &v in &speeds {
            if hopeless >= HOPELESS_RUN {
                // Past the scan's end: no level trim and no climb.
                powers.push(f64::INFINITY);
                scan.push(f64::INFINITY);
                limits.push(None);
                margins.push(NO_LEVEL_TRIM);
                continue;
            }
            let before = start;
            let (t, c) = self.level_trim_and_climb(v, &mut start, &mut level);
            let t = t.ok();
            let bound = hopeless_factor * pa.max(least);
            hopeless = match t.map(|t| t.power_required) {
                Some(p) if p > bound => hopeless + 1,
                None if hopeless > 0 => hopeless + 1,
                _ => 0,
            };
            least = least.min(t.map_or(f64::INFINITY, |t| t.power_required));
            powers.push(t.map_or(f64::INFINITY, |t| t.power_required));
            trim_edges.extend(last_edge(&powers));
            scan.push(c.map_or(f64::INFINITY, |c| -c.rate));
            if let Some(k) = scan.len().checked_sub(2).filter(|&k| is_peak(&scan, k)) {
                peak_starts.push((k, start));
            }
            if let Some((i, out)) = last_edge(&scan) {
                // The climbs' start after speed i: this speed's or the last.
                edges.push((i, out, if i > out { start } else { before }));
            }
            limits.push(c.map(|c| c.limited_by));
            climbs.extend(c.map(|c| (v, c)));
            margins.push(self.level_margin_of(t.as_ref()).0);
        }
        let ranges: Vec<f64> = speeds.iter().zip(&powers).map(|(v, p)| p / v).collect();
        let (mut search_p, mut search_r) = (None, None);
        let mut min_power = solve::minimise_on_values_with_value(
            &speeds,
            &powers,
            |v| power(v, &mut search_p),
            MINIMISER_TOL,
        );
        let mut max_range = solve::minimise_on_values_with_value(
            &speeds,
            &ranges,
            |v| power(v, &mut search_r) / v,
            MINIMISER_TOL,
        );
        // Then toward each edge of the scan's trims.
        for edge in trim_edges {
            least_toward_edge(
                &speeds,
                &powers,
                edge,
                power,
                &mut min_power,
                &mut max_range,
            );
        }
        let (min_power_speed, max_range_speed) = (min_power.map(|x| x.0), max_range.map(|x| x.0));
        // The best climb is often where two limits cross (stall below,
        // power above): a kink, which fixes the speed to the search's
        // tolerance, so it is searched to the limits' 1e-10. Where the
        // limits differ either side of a peak of the scan, the crossing is
        // solved for (`solve::minimise_at_crossing`); elsewhere, or where
        // that finds no crossing minimum, Brent's minimiser searches. It is
        // searched around the scan's best, then around each other peak of
        // the scan that might be better (`best_climb::other_peaks`).
        let last_start = start;
        let mut search = |k: usize| {
            // The search starts from the scan's climbs up to the speed
            // after the peak (roots next to theirs), not from its last
            // speed's: a corrected climb started from 200 m/s fails there,
            // and the search on full trims that follows costs about 40
            // times a warm climb.
            let mut start = match peak_starts.iter().find(|(i, _)| *i == k) {
                Some(&(_, s)) => s,
                None => last_start,
            };
            // The scan's speeds next to the peak, which bracket it.
            let near = k.saturating_sub(1)..(k + 2).min(SCAN_POINTS);
            // The climbs of the scan and of the searches, to take the best
            // one's from (the searches return a speed they evaluated or a
            // scan speed; a climb started afresh there can land on another
            // branch).
            let mut climb_at = |v: f64| {
                let c = self.climb_from(v, &mut start);
                if let Some(c) = c {
                    climbs.push((v, c));
                }
                c
            };
            let (speeds, scan) = (&speeds[near.clone()], &scan[near.clone()]);
            let v =
                best_climb_crossing(speeds, scan, &limits[near], &mut climb_at).or_else(|| {
                    let neg_climb = |v: f64| climb_at(v).map_or(f64::INFINITY, |c| -c.rate);
                    solve::minimise_on_values(speeds, scan, neg_climb, SPEED_TOL)
                })?;
            climbs
                .iter()
                .rev()
                .find(|(u, _)| *u == v)
                .map(|(_, c)| *c)
                .or_else(|| self.climb(v))
                .map(|c| BestClimb {
                    rate: c.rate,
                    speed: v,
                })
        };
        let scan_best = solve::least(&scan).map(|(k, _)| k);
        let mut best_climb = scan_best.and_then(&mut search);
        for (i, reach) in scan_best.map_or_else(Vec::new, |k| other_peaks(&scan, k)) {
            if best_climb.is_some_and(|b| reach >= -b.rate) {
                continue;
            }
            if let Some(c) = search(i).filter(|c| best_climb.is_none_or(|b| c.rate > b.rate)) {
                best_climb = Some(c);
            }
        }
        // Then toward each edge of the scan's climbs.
        for (i, out, start) in edges {
            let c = self.best_climb_toward_edge(speeds[i], scan[i], speeds[out], start);
            if let Some(c) = c.filter(|c| best_climb.is_none_or(|b| c.rate > b.rate)) {
                best_climb = Some(c);
            }
        }
        let (mut min_speed, mut max_speed) = (None, None);
        if let Some(BestClimb {
            rate,
            speed: v_best,
        }) = best_climb
        {
            if rate >= 0.0 {
                let v_in = self.level_anchor(v_best, &speeds, &margins);
                // The scan's last speed on each side of v_in (a speed of
                // level flight) where level flight is not possible
                // brackets each limit, with the scan's next speed inward
                // (its margin known) where that is short of v_in, else
                // with v_in; each limit's root search keeps its own trims
                // to start from.
                let (below, above) = (RefCell::new(None), RefCell::new(None));
                let margin_below = |v: f64| self.level_margin(v, &mut below.borrow_mut()).0;
                let margin_above = |v: f64| self.level_margin(v, &mut above.borrow_mut()).0;
                // Which limit binds at the speed found, by a trim started
                // from that search's last ones (it closed in on the speed).
                let below_at = |v: f64| self.limit_at(v, -1.0, &mut below.borrow_mut());
                let above_at = |v: f64| self.limit_at(v, 1.0, &mut above.borrow_mut());
                let known = |i: usize| (speeds[i], margins[i]);
                let ends = |m: &dyn Fn(f64) -> f64, a: f64, b: f64| ((a, m(a)), (b, m(b)));
                min_speed = Some(
                    match (0..SCAN_POINTS).rposition(|i| speeds[i] < v_in && margins[i] < 0.0) {
                        Some(i) => if i + 1 < SCAN_POINTS && speeds[i + 1] < v_in {
                            self.margin_root(margin_below, known(i), known(i + 1))
                        } else {
                            let (a, b) = ends(&margin_below, speeds[i], v_in);
                            self.margin_root(margin_below, a, b)
                        }
                        .map_or_else(|| below_at(v_in), below_at),
                        None => below_at(speeds[0]),
                    },
                );
                max_speed = Some(
                    match (0..SCAN_POINTS).position(|i| speeds[i] > v_in && margins[i] < 0.0) {
                        Some(j) => if j > 0 && speeds[j - 1] > v_in {
                            self.margin_root(margin_above, known(j - 1), known(j))
                        } else {
                            let (a, b) = ends(&margin_above, v_in, speeds[j]);
                            self.margin_root(margin_above, a, b)
                        }
                        .map_or_else(|| above_at(v_in), above_at),
                        None => above_at(speeds[SCAN_POINTS - 1]),
                    },
                );
            }
        }
        Envelope {
            min_speed,
            max_speed,
            min_power_speed,
            max_range_speed,
            best_climb,
        }
    }
}

/// The edge between the last two of the scan's `values` (∞ where there is
/// none), if they are one: the index of the one with a value and of the
/// one without.
fn last_edge(values: &[f64]) -> Option<(usize, usize)> {
    let k = values.len().checked_sub(2)?;
    match (values[k].is_finite(), values[k + 1].is_finite()) {
        (false, true) => Some((k + 1, k)),
        (true, false) => Some((k, k + 1)),
        _ => None,
    }
}

/// The least power and power per speed toward the edge `(i, out)` of the
/// scan's trims (at `speeds` [m/s], their `powers` [W], ∞ where there is
/// none; `power` a level trim's power from a start), each taking the
/// place of `min_power` or `max_range` (speed [m/s], value) where lower.
/// Where the power, or the power per speed, falls from the scan's speed
/// toward the edge, its least can lie there, where the trims end (the
/// common starling preset 20 % heavier in air of 1.1 kg/m³ at κ = −0.5,
/// whose trims begin at 5.7275 m/s with 2.233 W, below the smooth
/// minimum's 2.333 W at 9.04 m/s; `fixtures::edge_least_power_starling`).
/// The edge is found to 1e-6 of the speed (`best_toward_edge`). One trim a
/// step toward the edge where neither falls (its probe, shared by the
/// two).
fn least_toward_edge(
    speeds: &[f64],
    powers: &[f64],
    (i, out): (usize, usize),
    power: impl Fn(f64, &mut Option<TrimStart>) -> f64,
    min_power: &mut Option<(f64, f64)>,
    max_range: &mut Option<(f64, f64)>,
) {
    let mut level = None;
    let mut evaluated: Vec<(f64, f64)> = Vec::new();
    let mut power_at = |v: f64| match evaluated.iter().find(|(u, _)| *u == v) {
        Some(&(_, p)) => p,
        None => {
            let p = power(v, &mut level);
            evaluated.push((v, p));
            p
        }
    };
    let (v_in, v_out) = (speeds[i], speeds[out]);
    // Skipped where the minimum found lies between the scan's speed
    // and the one without a trim, which the minimiser searched (an
    // assumption, that the power does not turn down again between a
    // minimum and the edge next to it: the rock pigeon preset's
    // least power at κ = 0.8 lies 0.32 m/s from where its trims
    // end, and the search toward the edge cost 5–10 % of the
    // corrected `flightPerformance` at κ = 0.8 to find it again);
    // and where the scan's value next to the edge is more than
    // EDGE_REACH above the minimum found (an assumption, that the
    // power does not fall that much over the last step to an edge:
    // the starling's falls by 6 %; the search cost 5 % of the
    // corrected free `twistStudy`, its 19 envelopes, and found no
    // better minimum).
    let skip = |best: &Option<(f64, f64)>, f_in: f64| {
        best.is_some_and(|b| (b.0 - v_in) * (b.0 - v_out) < 0.0 || f_in > (1.0 + EDGE_REACH) * b.1)
    };
    let lower = |found: Option<(f64, f64)>, best: &mut Option<(f64, f64)>| {
        if let Some(x) = found.filter(|x| best.is_none_or(|b| x.1 < b.1)) {
            *best = Some(x);
        }
    };
    let tol = MINIMISER_TOL;
    if !skip(min_power, powers[i]) {
        let p = best_toward_edge(v_in, powers[i], v_out, &mut power_at, tol);
        lower(p, min_power);
    }
    if !skip(max_range, powers[i] / v_in) {
        let r = best_toward_edge(v_in, powers[i] / v_in, v_out, |v| power_at(v) / v, tol);
        lower(r, max_range);
    }
}

impl Flight {
    /// A speed range that shows this bird's power curve [m/s]: 0.45 to 3
    /// times the steady stall speed of the whole wing, √(2mg/(ρ·area·c_l,max))
    /// (c_l,max at least 0.3), widened to take in every characteristic speed
    /// of `env` with a margin, within 0.1 to 300 m/s.
    pub fn auto_speed_range(&self, env: &Envelope) -> (f64, f64) {
        let b = &self.bird;
        let vref = (2.0 * self.weight
            / (self.density * b.wing_area_m2 * b.max_lift_coefficient.max(0.3)))
        .sqrt();
        let lo = (0.45 * vref).clamp(0.1, 200.0);
        let hi = (3.0 * vref).max(2.0 * lo);
        let speeds = [
            env.min_speed.map(|s| s.value),
            env.max_speed.map(|s| s.value),
            env.min_power_speed,
            env.max_range_speed,
            env.best_climb.map(|c| c.speed),
        ];
        let (need_lo, need_hi) = speeds
            .iter()
            .flatten()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
        (
            lo.min(0.8 * need_lo).max(0.1),
            hi.max(1.15 * need_hi).min(300.0),
        )
    }
}

/// The speeds the envelope scans before it solves for its characteristic
/// speeds: 96, log spaced from 0.3 to 200 m/s [m/s] (7.1 % apart).
pub fn scan_grid() -> Vec<f64> {
    let ratio = (SCAN_MAX / SCAN_MIN).powf(1.0 / (SCAN_POINTS - 1) as f64);
    (0..SCAN_POINTS)
        .map(|k| SCAN_MIN * ratio.powi(k as i32))
        .collect()
}

/// Minimise f over `grid` to the minimisers' tolerance
/// ([`solve::minimise_on_grid`]).
pub(super) fn minimise_on_grid(grid: &[f64], f: impl Fn(f64) -> f64) -> Option<f64> {
    solve::minimise_on_grid(grid, f, MINIMISER_TOL)
}

#[cfg(test)]
mod tests;
