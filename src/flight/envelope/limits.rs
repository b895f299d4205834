//! The level-flight margins and the speed limits' bracketing and labels:
//! how far a level trim is from the power and stall limits, which limit
//! binds at a speed limit found, and the speed of level flight the limits
//! are bracketed from.

use super::super::corrected::TrimStart;
use super::super::trim::Trim;
use super::LimitedSpeed;
use crate::flight::{Flight, Limit};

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
    /// the margins of [`Flight::margins_of`] and [`Limit::Amplitude`] (no
    /// flap amplitude up to π trims).
    pub(super) fn level_margin(&self, v: f64, level: &mut Option<TrimStart>) -> (f64, Limit) {
        let trim = self.trim_warm(v, 0.0, None, Some(level)).ok();
        let margin = self.relative_margin(self.margins_of(trim.as_ref()));
        match trim {
            Some(_) => margin,
            None => (margin.0, Limit::Amplitude),
        }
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
    use crate::corrections::{Corrections, Model};
    use crate::flight::fixtures::{pigeon, stroke};
    use crate::flight::{Flight, Limit, Mode, NoTrim};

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
