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
use best_climb::{best_climb_crossing, is_peak, other_peaks};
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
            scan.push(c.map_or(f64::INFINITY, |c| -c.rate));
            if let Some(k) = scan.len().checked_sub(2).filter(|&k| is_peak(&scan, k)) {
                peak_starts.push((k, start));
            }
            if let Some(k) = scan.len().checked_sub(2) {
                match (scan[k].is_finite(), c.is_some()) {
                    (false, true) => edges.push((k + 1, k, start)),
                    (true, false) => edges.push((k, k + 1, before)),
                    _ => {}
                }
            }
            limits.push(c.map(|c| c.limited_by));
            climbs.extend(c.map(|c| (v, c)));
            margins.push(self.level_margin_of(t.as_ref()).0);
        }
        let ranges: Vec<f64> = speeds.iter().zip(&powers).map(|(v, p)| p / v).collect();
        let (mut search_p, mut search_r) = (None, None);
        let min_power_speed =
            solve::minimise_on_values(&speeds, &powers, |v| power(v, &mut search_p), MINIMISER_TOL);
        let max_range_speed = solve::minimise_on_values(
            &speeds,
            &ranges,
            |v| power(v, &mut search_r) / v,
            MINIMISER_TOL,
        );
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
mod tests {
    use super::super::fixtures::{pigeon, stroke};
    use super::*;
    use crate::flight::{Bird, Mode, G};
    use std::f64::consts::PI;

    #[test]
    fn shared_set_up_changes_no_trim_or_climb() {
        // The level trims and climbs with each speed's set-up shared are
        // the separate trims and climbs along the same grid (both models,
        // both modes; the set-up is deterministic): bit for bit, but for
        // the corrected trims, which start from the last speed's trim and
        // stop below 1e-13 in ᾱ_g0 and Φ (allowed 1e-10 relative on Φ,
        // ᾱ_g0 and the power, whose slopes in them are O(1)).
        use crate::corrections::{Corrections, Model};
        let speeds: Vec<f64> = (0..40).map(|k| 5.0 + 0.5 * k as f64).collect();
        let cases = [Mode::Tethered, Mode::Free]
            .into_iter()
            .flat_map(|mode| [0.0, 0.5, 0.9].map(|kappa| (mode, kappa)));
        for (mode, kappa) in cases {
            for model in [Model::Paper, Model::Corrected(Corrections::ALL)] {
                let f = Flight::new(pigeon(), stroke(kappa), 1.225, mode)
                    .unwrap()
                    .with_model(model)
                    .unwrap();
                let shared = f.level_trims_and_climbs(&speeds);
                let climbs = f.climbs(&speeds);
                let both = shared.iter().filter(|(t, c)| t.is_ok() && c.is_some());
                // At κ = 0.9 the corrected model has no level trim here
                // (its best climb is a descent): only its climbs compare.
                let level = kappa < 0.9 || model == Model::Paper;
                assert!(both.count() >= 20 || !level, "{mode:?} κ={kappa} {model:?}");
                let warm = model != Model::Paper;
                for ((&v, (t, c)), alone) in speeds.iter().zip(&shared).zip(&climbs) {
                    let cold = f.trim(v, 0.0);
                    let at = format!("{mode:?} κ={kappa} {model:?} v = {v}");
                    match (t, &cold) {
                        (Ok(t), Ok(cold)) if warm => {
                            let close = |x: f64, y: f64| (x - y).abs() <= 1e-10 * y.abs().max(1e-3);
                            assert!(close(t.flap_amplitude, cold.flap_amplitude), "{at}");
                            assert!(close(t.root_angle, cold.root_angle), "{at}");
                            assert!(close(t.power_required, cold.power_required), "{at}");
                        }
                        _ => assert_eq!(t, &cold, "{at}"),
                    }
                    assert_eq!(c, alone, "{at}");
                }
            }
        }
    }

    #[test]
    fn closed_form_power_curve_minimum() {
        // With ᾱ_g1 = 0 in tethered flight η is constant, and
        // P = (D + D_i,glide)v/η = (a v³ + c/v)/η with D_i,glide from the
        // elliptic wing: the minimum-power speed is v⁴ = c/(3a), the
        // maximum-range speed v⁴ = c/a (classical result; e.g. Pennycuick
        // 2008, ch. 3). The lift-dependent profile drag k_p·C_L² adds
        // k_p·W²/(½ρv²·area) to c, a constant c_d0 and the body drag make a.
        for kp in [0.0, 0.03, 0.2] {
            let b = Bird {
                profile_drag_lift_factor: kp,
                ..pigeon()
            };
            let f = Flight::new(b, stroke(0.5), 1.225, Mode::Tethered).unwrap();
            let c_d0 = 0.02;
            assert_eq!(b.profile_drag, crate::flight::ProfileDrag::Constant(c_d0));
            let q = 0.5 * 1.225;
            let a_coef =
                q * (b.body_frontal_area_m2 * b.body_drag_coefficient + b.wing_area_m2 * c_d0);
            // Induced drag of both wings, elliptic: C_Di = C_L²/(πA) on the
            // area of both wings, so D_i = W²/(½ρv²·π·span²).
            let w = b.mass_kg * G;
            let c_coef =
                w * w / (q * PI * b.wing_span_m.powi(2)) + kp * w * w / (q * b.wing_area_m2);
            let env = f.envelope();
            let vmp = (c_coef / (3.0 * a_coef)).powf(0.25);
            let vmr = (c_coef / a_coef).powf(0.25);
            assert!(
                (env.min_power_speed.unwrap() / vmp - 1.0).abs() < 1e-7,
                "k_p {kp}: {:?} vs {vmp}",
                env.min_power_speed
            );
            assert!(
                (env.max_range_speed.unwrap() / vmr - 1.0).abs() < 1e-7,
                "k_p {kp}: {:?} vs {vmr}",
                env.max_range_speed
            );
        }
    }

    #[test]
    fn climb_is_zero_at_max_level_speed_and_min_speed_on_a_boundary() {
        for kappa in [0.0, 0.5, 0.8] {
            let f = Flight::new(pigeon(), stroke(kappa), 1.225, Mode::Tethered).unwrap();
            let env = f.envelope();
            let vmax = env.max_speed.unwrap();
            assert_eq!(vmax.limited_by, Limit::Power);
            let c = f.climb(vmax.value).unwrap();
            assert!(c.rate.abs() < 1e-7, "κ={kappa}: climb {} at vmax", c.rate);
            let vmin = env.min_speed.unwrap();
            let (p, s) = f.level_margins(vmin.value);
            match vmin.limited_by {
                Limit::Stall => assert!(s.abs() < 1e-8 && p >= -1e-9, "{s} {p}"),
                Limit::Power => assert!(p.abs() < 1e-8 * f.bird.power_available_w && s >= -1e-9),
                Limit::Angle | Limit::Amplitude => panic!("not a speed limit"),
            }
            // Just inside the envelope level flight is feasible, just outside not.
            let inside = f.level_margins(vmin.value * (1.0 + 1e-6));
            assert!(inside.0 >= 0.0 && inside.1 >= 0.0);
            let best = env.best_climb.unwrap();
            assert!(best.rate > 0.0 && best.speed > vmin.value && best.speed < vmax.value);
        }
    }

    #[test]
    fn more_power_raises_max_speed_and_climb() {
        let mut prev = (0.0, 0.0);
        for pa in [5.0, 6.0, 8.0, 12.0] {
            let b = Bird {
                power_available_w: pa,
                ..pigeon()
            };
            let env = Flight::new(b, stroke(0.5), 1.225, Mode::Tethered)
                .unwrap()
                .envelope();
            let vmax = env.max_speed.unwrap().value;
            let climb = env.best_climb.unwrap().rate;
            assert!(vmax > prev.0 && climb > prev.1, "P_a = {pa}");
            prev = (vmax, climb);
        }
    }

    #[test]
    fn twist_raises_max_speed_and_climb_and_lowers_min_speed() {
        // The paper's central result (seed abstract).
        let envs: Vec<Envelope> = [0.0, 0.4, 0.8]
            .iter()
            .map(|&k| {
                Flight::new(pigeon(), stroke(k), 1.225, Mode::Tethered)
                    .unwrap()
                    .envelope()
            })
            .collect();
        for w in envs.windows(2) {
            assert!(w[1].max_speed.unwrap().value > w[0].max_speed.unwrap().value);
            assert!(w[1].best_climb.unwrap().rate > w[0].best_climb.unwrap().rate);
            assert!(w[1].min_speed.unwrap().value <= w[0].min_speed.unwrap().value);
        }
    }

    #[test]
    fn more_mass_raises_min_power_speed_and_lowers_climb() {
        let light = Flight::new(pigeon(), stroke(0.5), 1.225, Mode::Tethered)
            .unwrap()
            .envelope();
        let heavy_bird = Bird {
            mass_kg: 0.45,
            ..pigeon()
        };
        let heavy = Flight::new(heavy_bird, stroke(0.5), 1.225, Mode::Tethered)
            .unwrap()
            .envelope();
        assert!(heavy.min_power_speed.unwrap() > light.min_power_speed.unwrap());
        assert!(heavy.best_climb.unwrap().rate < light.best_climb.unwrap().rate);
    }

    #[test]
    fn free_flight_differs_little_from_tethered() {
        // Seed abstract: "under most circumstances, the difference in
        // performance between tethered and free flights is small".
        let b = Bird {
            root_aft_m: 0.01,
            ..pigeon()
        };
        let t = Flight::new(b, stroke(0.5), 1.225, Mode::Tethered).unwrap();
        let f = t.with_mode(Mode::Free);
        for v in [8.0, 12.0, 18.0] {
            let (pt, pf) = (t.trim(v, 0.0).unwrap(), f.trim(v, 0.0).unwrap());
            let d = (pf.power_required - pt.power_required).abs() / pt.power_required;
            assert!(d < 0.05, "v = {v}: {d}");
        }
    }

    #[test]
    fn free_envelope_is_close_to_tethered() {
        // Root at the centre of mass: the body barely moves, so every
        // characteristic speed and the best climb agree within 3 %. (This
        // once caught a climb search that took "no trim" for feasible.)
        let t = Flight::new(pigeon(), stroke(0.5), 1.225, Mode::Tethered).unwrap();
        let (et, ef) = (t.envelope(), t.with_mode(Mode::Free).envelope());
        let close = |a: f64, b: f64| (a - b).abs() < 0.03 * a.abs();
        assert!(close(
            et.min_speed.unwrap().value,
            ef.min_speed.unwrap().value
        ));
        assert!(close(
            et.max_speed.unwrap().value,
            ef.max_speed.unwrap().value
        ));
        assert!(close(
            et.min_power_speed.unwrap(),
            ef.min_power_speed.unwrap()
        ));
        assert!(close(
            et.best_climb.unwrap().rate,
            ef.best_climb.unwrap().rate
        ));
        assert!(close(
            et.best_climb.unwrap().speed,
            ef.best_climb.unwrap().speed
        ));
    }

    #[test]
    fn the_scans_end_changes_no_envelope() {
        // The scan ends past a run of speeds needing four times the power
        // (`HOPELESS`): an assumption about the power curve's shape. The
        // envelopes must be those of the whole scan, bit for bit, for the
        // pigeon at twist ratios 0–0.9 in both models and modes (the
        // randomised sweep in the README checks more birds).
        use crate::corrections::{Corrections, Model};
        for mode in [Mode::Tethered, Mode::Free] {
            for kappa in [0.0, 0.5, 0.8, 0.9] {
                for model in [Model::Paper, Model::Corrected(Corrections::ALL)] {
                    let f = Flight::new(pigeon(), stroke(kappa), 1.225, mode)
                        .unwrap()
                        .with_model(model)
                        .unwrap();
                    let whole = f.envelope_scanning(f64::INFINITY);
                    assert_eq!(f.envelope(), whole, "{mode:?} κ={kappa} {}", model.name());
                }
            }
        }
    }

    #[test]
    fn with_twist_ratio_equals_a_new_flight() {
        let base = Flight::new(pigeon(), stroke(0.2), 1.225, Mode::Tethered).unwrap();
        let fresh = Flight::new(pigeon(), stroke(0.7), 1.225, Mode::Tethered).unwrap();
        let reused = base.with_twist_ratio(0.7).unwrap();
        assert_eq!(reused.trim(12.0, 0.05).ok(), fresh.trim(12.0, 0.05).ok());
        assert_eq!(reused.climb(10.0), fresh.climb(10.0));
        assert!(base.with_twist_ratio(1.5).is_err());
    }
}
