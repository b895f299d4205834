//! The level-flight margins and the speed limits' bracketing and labels:
//! how far a level trim is from the power and stall limits, which limit
//! binds at a speed limit found, and the speed of level flight the limits
//! are bracketed from.

use super::super::corrected::TrimStart;
use super::super::trim::Trim;
use super::{LimitedSpeed, SPEED_TOL};
use crate::flight::{Flight, Limit};
use crate::solve;

/// The relative level margin where there is no level trim [-]: a marker,
/// not a margin (a trim's would need twice the power available, or twice
/// c_l,max, exactly), next to which the speed limits' root searches
/// bisect ([`Flight::margin_root`]).
pub(super) const NO_LEVEL_TRIM: f64 = -1.0;

/// The relative widths of a speed limit's bracket across a jump to no
/// level trim at which the speed where the level trims end is solved for
/// [-], one try at each (as the climbs' folds, `FOLD_BRACKETS`): from the
/// trim at the feasible end of the first the level fold's solve converges
/// at the rock pigeon's κ = 0.8 (measured: its tethered and free
/// envelopes −9 % each against 1e-6 alone), the second is for where it
/// does not.
const LEVEL_FOLD_BRACKETS: [f64; 2] = [1e-2, 1e-6];

impl Flight {
    /// Level-flight margins at v: power available − required [W] and
    /// c_l,max − largest |c_l| [-] (positive = feasible).
    pub(in crate::flight) fn level_margins(&self, v: f64) -> (f64, f64) {
        self.margins_of(self.trim_warm(v, 0.0, None, Some(&mut None)).ok().as_ref())
    }

    /// The margins of [`Flight::level_margins`] of the level trim `trim`
    /// (−1 each where there is none).
    pub(super) fn margins_of(&self, trim: Option<&Trim>) -> (f64, f64) {
        match trim {
            Some(t) => (
                self.bird.power_available_w - t.power_required,
                self.bird.max_lift_coefficient - t.max_section_lift,
            ),
            None => (-1.0, -1.0),
        }
    }

    /// Level-flight margin: the smaller of the relative power and stall
    /// margins (≥ 0 where level flight is possible), and which one it is,
    /// the trim started from `level` (updated); where there is no trim,
    /// the marker NO_LEVEL_TRIM and [`Limit::Amplitude`] (no flap
    /// amplitude up to π trims).
    pub(super) fn level_margin(&self, v: f64, level: &mut Option<TrimStart>) -> (f64, Limit) {
        self.level_margin_of(self.trim_warm(v, 0.0, None, Some(level)).ok().as_ref())
    }

    /// [`Flight::level_margin`] of the level trim `trim`, if any.
    pub(super) fn level_margin_of(&self, trim: Option<&Trim>) -> (f64, Limit) {
        match trim {
            Some(t) => self.relative_margin(self.margins_of(Some(t))),
            None => (NO_LEVEL_TRIM, Limit::Amplitude),
        }
    }

    /// A speed limit: the root of a level margin `m` (relative, as
    /// [`Flight::level_margin`]'s) between the speeds (v, m(v)) `a` and
    /// `b`, to SPEED_TOL. Next to a speed without a level trim the bracket
    /// is bisected, and once it is as narrow as the next of
    /// LEVEL_FOLD_BRACKETS the speed where the level trims end at a fold of
    /// ⟨T⟩(Φ) is solved for instead (`Flight::level_fold_speed`, the
    /// corrected model's), where that is where they end. Regula falsi had
    /// crept towards the jump to no trim: 40 trims to the rock pigeon's
    /// minimum speed at κ = 0.8 in free flight (measured).
    pub(super) fn margin_root(
        &self,
        m: impl FnMut(f64) -> f64,
        a: (f64, f64),
        b: (f64, f64),
    ) -> Option<f64> {
        let mut tries = 0;
        let known = |(x, no_x): (f64, bool), (y, no_y): (f64, bool)| {
            let width = *LEVEL_FOLD_BRACKETS.get(tries)?;
            if no_x == no_y || (x - y).abs() > width * x.abs().max(y.abs()) {
                return None;
            }
            tries += 1;
            let (inside, outside) = if no_x { (y, x) } else { (x, y) };
            self.level_fold_speed(inside, outside)
        };
        solve::root_across_jumps(m, a, b, SPEED_TOL, |m| m == NO_LEVEL_TRIM, known)
    }

    /// The limit that binds at the speed limit `v` found by a root search
    /// of the level margin (its trims started from `search`), `outward`
    /// the direction out of the envelope (−1 below it, +1 above). Where
    /// the margin at v is not a root (above 1e-6: a smooth margin at its
    /// root, solved to 1e-10 in speed, is far smaller) the trims end
    /// there, and the limit is the one just outside, by a trim 1e-9 out:
    /// [`Limit::Amplitude`] where there is none (the pigeon at twist ratio
    /// 0.8 in the corrected model, whose thrust at 12.157 m/s can no
    /// longer be met at any amplitude while its lift is 4 % short of
    /// stall).
    pub(super) fn limit_at(
        &self,
        v: f64,
        outward: f64,
        search: &mut Option<TrimStart>,
    ) -> LimitedSpeed {
        let (margin, limit) = self.level_margin(v, search);
        let limited_by = if margin.abs() <= 1e-6 {
            limit
        } else {
            self.level_margin(v * (1.0 + outward * 1e-9), search).1
        };
        LimitedSpeed {
            value: v,
            limited_by,
        }
    }

    /// The smaller of the relative margins of `(power, stall)` margins
    /// ([`Flight::level_margins`]) and which one it is.
    pub(super) fn relative_margin(&self, (p, s): (f64, f64)) -> (f64, Limit) {
        let p = p / self.bird.power_available_w.max(1e-12);
        let s = s / self.bird.max_lift_coefficient;
        if p <= s {
            (p, Limit::Power)
        } else {
            (s, Limit::Stall)
        }
    }

    /// A speed where level flight is possible, to bracket the speed limits
    /// from: the best climb's `v_best` where it is, else the scan's speed
    /// (`speeds`, their relative level `margins`) of the largest margin,
    /// where that is not negative, else `v_best`. Climbing can relieve a
    /// stall that level flight meets (the lift needed falls as cos γ), so a
    /// bird's best climb can lie below its minimum level speed. Where the
    /// scan's speeds either side of `v_best` can fly level, no trim is
    /// needed to tell.
    pub(super) fn level_anchor(&self, v_best: f64, speeds: &[f64], margins: &[f64]) -> f64 {
        let i = speeds.partition_point(|&v| v < v_best);
        let flies = |k: usize| margins.get(k).is_some_and(|&m| m >= 0.0);
        if (i > 0 && flies(i - 1) && flies(i)) || self.level_margin(v_best, &mut None).0 >= 0.0 {
            return v_best;
        }
        match margins.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)) {
            Some((k, &m)) if m >= 0.0 => speeds[k],
            _ => v_best,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::corrections::{Corrections, Model};
    use crate::flight::fixtures::{corrected_pigeon, pigeon, stroke};
    use crate::flight::{Flight, Limit, Mode, NoTrim};

    #[test]
    fn a_speed_limit_where_the_level_trims_end_is_solved_at_the_fold() {
        // The same pigeon (κ = 0.8, corrected): its minimum speed, where
        // the level trims end at a fold of ⟨T⟩(Φ), by `margin_root` (the
        // level fold solved once the bracket is 1e-2 wide) against the same
        // bracket bisected to the limits' 1e-10 alone: the same speed to
        // 2e-10 relative (measured 5e-11), in at least twenty level trims
        // fewer, the fold's own three (at the bracket's end and either side
        // of the fold) counted (measured 3 and 3 against 29). The fold's
        // solve alone from the bracket's feasible end gives it too, to
        // 1e-11 (the solve stops at steps of 1e-12 in speed; measured
        // 1.5e-12 from the two starts).
        for mode in [Mode::Tethered, Mode::Free] {
            let f = corrected_pigeon(0.8, mode);
            let (lo, hi) = (12.0, 12.6);
            let calls = std::cell::Cell::new(0);
            let margin = |v: f64| {
                calls.set(calls.get() + 1);
                f.level_margin(v, &mut None).0
            };
            let (a, b) = ((lo, margin(lo)), (hi, margin(hi)));
            assert_eq!(a.1, NO_LEVEL_TRIM, "{mode:?}");
            calls.set(0);
            let no_trim = |m: f64| m == NO_LEVEL_TRIM;
            let tol = SPEED_TOL;
            let bisected = solve::root_across_jumps(margin, a, b, tol, no_trim, |_, _| None);
            let bisected = bisected.unwrap();
            let trims = calls.replace(0);
            let solved = f.margin_root(margin, a, b).unwrap();
            assert!(
                (solved / bisected - 1.0).abs() < 2e-10,
                "{mode:?}: {solved} vs {bisected}"
            );
            assert!(
                calls.get() + 3 + 20 <= trims,
                "{mode:?}: {} trims against {trims}",
                calls.get()
            );
            let alone = f.level_fold_speed(hi, lo).unwrap();
            assert!((alone / solved - 1.0).abs() < 1e-11, "{mode:?}: {alone}");
        }
    }

    #[test]
    fn a_speed_limit_where_the_level_trims_end_is_the_amplitude_limit() {
        // The pigeon at twist ratio 0.8 in the corrected model: below its
        // minimum speed no flap amplitude up to π gives the thrust (the
        // thrust's fold falls short), while at it the lift is 4 % short of
        // stall and the power 40 % short of the power available. It had
        // been labelled a stall limit (the smaller relative margin of the
        // trim inside). Checked by trims 1e-6 either side: none below (by
        // amplitude), both margins positive above. The paper's model at the
        // same twist ratio ends at the stall limit, a root of the margin.
        for mode in [Mode::Tethered, Mode::Free] {
            let f = Flight::new(pigeon(), stroke(0.8), 1.225, mode).unwrap();
            assert_eq!(f.envelope().min_speed.unwrap().limited_by, Limit::Stall);
            let f = f.with_model(Model::Corrected(Corrections::ALL)).unwrap();
            let min = f.envelope().min_speed.unwrap();
            assert_eq!(min.limited_by, Limit::Amplitude, "{mode:?}: {min:?}");
            let below = f.trim(min.value * (1.0 - 1e-6), 0.0);
            assert!(
                matches!(below, Err(NoTrim::Amplitude(_))),
                "{mode:?}: {below:?}"
            );
            let (p, s) = f.level_margins(min.value * (1.0 + 1e-6));
            assert!(
                p > 0.3 * f.bird().power_available_w && s > 0.02,
                "{mode:?}: {p} {s}"
            );
        }
    }
}
