//! The paper's model's free climb: the excess of a frozen cycle (the
//! body's response held at one mean state) solved for its root, the cycle
//! frozen again there, until the angle stays put; along a grid from the
//! free angle's offset from the tethered one, with a check from the
//! tethered angle where that offset holds a lower root.

use super::search::{excess_of, root_near};
use super::{Track, GAMMA_MAX};
use crate::flight::free::{FreeCycle, Frozen};
use crate::flight::trim::amplitude_for;
use crate::flight::{Climb, Flight};

/// How far a free climb angle found from the last speeds may fall below
/// the tethered closed form's before it is checked from that one [rad]:
/// 0.05, eight times the largest offset of a free climb from the tethered
/// one under the same limit measured over the presets at twist ratios
/// 0–0.8 and 3–28 m/s (0.0063 rad).
const BRANCH_GAP: f64 = 0.05;

impl Flight {
    /// The free climb of the paper's model, from the tethered climb angle
    /// γ_t: the excess of a [`Frozen`] cycle (the body's response held at
    /// the mean α0 of the last angle, the mean state exact) is solved for
    /// its root, the cycle frozen again there, until the angle stays put.
    /// The response depends on α0 only weakly, so two or three rounds do;
    /// at the fixed point the frozen excess is the free trim's. None if a
    /// round finds no root (the caller searches the whole range then).
    ///
    /// Along a grid the first round starts from γ_t plus the free angle's
    /// offset from it extrapolated from the last three speeds (`offset`,
    /// updated), with a bracket a thousandth of the offset's last change
    /// (widened eightfold as needed): a root of the same excess in fewer
    /// evaluations; from γ_t where that finds none, and also from γ_t
    /// where it lies more than [`BRANCH_GAP`] below γ_t (the larger root
    /// is the climb). Where a stall window moved the tethered climb below
    /// the angle where its first limits bound (`above`), the rounds also
    /// start from that angle, and the larger root is the climb.
    pub(super) fn climb_free_frozen(
        &self,
        v: f64,
        g0: f64,
        g_t: f64,
        above: Option<f64>,
        offset: &mut Track,
    ) -> Option<Climb> {
        let lo = g0 + 1e-12 * (1.0 + g0.abs());
        let omega = self.omega(v);
        let pa = self.bird.power_available_w.max(1e-12);
        let cmax = self.bird.max_lift_coefficient;
        let rho_sv3 = self.density * self.one_wing * v.powi(3);
        // With the response independent of the mean α0 the frozen cycle is
        // exact at every angle and one round is the answer.
        let exact = self.response_is_fixed();
        // The rounds' first bracket width about an angle g with no
        // history (γ_t, or the angle a stall window moved the climb from).
        let width_at = |g: f64| 1e-4 + 1e-3 * g.abs();
        let cold = (g_t, width_at(g_t));
        let warm = offset.predict(v).map(|d| {
            let moved = offset.last.map_or(0.0, |(_, last)| (d - last).abs());
            // Within the angles searched: the first round freezes the
            // cycle at this angle (`root_near` keeps its own start there).
            let g = (g_t + d).max(lo).min(GAMMA_MAX);
            (g, (1e-3 * moved).max(1e-10 * (1.0 + g_t.abs())))
        });
        // The rounds from angle g and bracket width `width` to the fixed
        // point, with the excesses there; None where a round finds no root
        // (with `retry`, a first round that finds none starts again from
        // γ_t) or eight rounds do not settle.
        let rounds = |mut g: f64, mut width: f64, retry: bool| {
            let mut first = true;
            for _ in 0..8 {
                let (lift, _) = self.requirements(v, g);
                let frozen =
                    Frozen::new(self, &FreeCycle::new(self, omega, self.mean_alpha0(lift)));
                let excesses = |g: f64| {
                    let (lift, thrust) = self.requirements(v, g);
                    let a0 = self.mean_alpha0(lift);
                    let (c2, c1, c0) = frozen.thrust(a0);
                    let phi = amplitude_for((c2, c1, c0 - thrust))?;
                    let power = 2.0 * frozen.power(a0, phi) * rho_sv3;
                    let cl = frozen.max_section_lift(self, a0, phi);
                    Ok(((power - pa) / pa, cl / cmax - 1.0))
                };
                let excess = |x| excess_of(excesses(x), g0, x);
                let next = match root_near(excess, g, width, lo, |_, _| None) {
                    None if first && retry => root_near(excess, cold.0, cold.1, lo, |_, _| None)?,
                    other => other?,
                };
                first = false;
                let change = (next - g).abs();
                g = next;
                if exact || change <= 1e-10 * g.abs().max(1e-3) {
                    return Some((g, excesses(g).ok()));
                }
                width = (4.0 * change).max(1e-12 * (1.0 + g.abs()));
            }
            None
        };
        let found = match warm {
            Some((g, width)) => {
                // Where the rounds from the last speeds' offset fail after
                // a first root (the offset extrapolated from far speeds, as
                // in the envelope's searches after its scan, can start them
                // on a root that later rounds lose), those from γ_t decide.
                let found = rounds(g, width, true).or_else(|| rounds(cold.0, cold.1, false));
                // A climb found from the last speeds far below the tethered
                // one is checked from γ_t: where the stall limit holds only
                // outside a window of angles (at a twist ratio near 1), the
                // offset extrapolated along the grid can hold the root at
                // the window's lower edge past the speed where the window
                // drops below the power limit's angle; the climb is the
                // largest feasible angle.
                found.map(|found| {
                    match (g_t - found.0 > BRANCH_GAP).then(|| rounds(cold.0, cold.1, false)) {
                        Some(Some(c)) if c.0 > found.0 => c,
                        _ => found,
                    }
                })
            }
            None => rounds(cold.0, cold.1, false),
        };
        let from_above = above.and_then(|a| rounds(a, width_at(a), false));
        let (g, excesses) = match (found, from_above) {
            (Some(f), Some(a)) if a.0 > f.0 => a,
            (found, from_above) => found.or(from_above)?,
        };
        offset.push(v, g - g_t);
        Some(self.classify_from(v, g, excesses))
    }
}

#[cfg(test)]
mod tests {
    use crate::flight::Stroke;

    #[test]
    fn warm_free_climbs_take_the_largest_feasible_angle() {
        // A 12 g passerine at 19.9 Hz and twist ratio 0.944 (from a
        // randomised sweep of realistic birds): near 7 m/s its largest
        // section lift passes c_l,max only in a window of climb angles
        // (about 0.66–0.82 rad at 7.0125 m/s), and the climb jumps from the
        // window's lower edge (stall, 4.1 m/s) to the power limit above it
        // (5.2 m/s) at about 7.007 m/s. Along an ascending grid the free
        // climbs had kept the window's edge past the jump (4.16–4.38 m/s
        // where a cold climb gives 5.21, stall where it is power); they
        // must agree with cold climbs, and the envelope's best climb is the
        // jump's top (the envelope had 5.2057 at 7.0211 m/s, and 5.2075 at
        // 7.0120 before the best climb's crossing search).
        use crate::physiology::BirdType;
        let s = Stroke {
            frequency_hz: 19.9047,
            twist_ratio: 0.94418,
            mean_twist_gradient: 0.027313,
            mean_flap_angle: 0.0,
            sweep_amplitude: -0.073664,
            sweep_phase: -2.82705,
        };
        let f = crate::flight::fixtures::swept_bird(
            BirdType::Passerine,
            (0.011844, 0.23370, 0.0054892),
            s,
        );
        let speeds: Vec<f64> = (0..=12).map(|k| 6.99 + 0.0025 * k as f64).collect();
        let mut limits = std::collections::BTreeSet::new();
        for (&v, warm) in speeds.iter().zip(f.climbs(&speeds)) {
            let (warm, cold) = (warm.unwrap(), f.climb(v).unwrap());
            assert_eq!(warm.limited_by, cold.limited_by, "{v} m/s");
            assert!(
                (warm.rate - cold.rate).abs() < 1e-9,
                "{v} m/s: {warm:?} {cold:?}"
            );
            limits.insert(cold.limited_by.name());
        }
        assert_eq!(limits.len(), 2, "the grid crosses the jump");
        // The best climb against cold climbs 1e-4 m/s apart: the power
        // branch falls by about 2e-5 m/s over one such step, and the jump
        // lies within a step below the first of them on that branch.
        let best = f.envelope().best_climb.unwrap();
        let (v_fine, fine) = (0..=400)
            .map(|k| 6.99 + 1e-4 * k as f64)
            .map(|v| (v, f.climb(v).unwrap().rate))
            .fold((0.0, f64::MIN), |a, b| if b.1 > a.1 { b } else { a });
        assert!(
            best.rate >= fine - 1e-9 && best.rate < fine + 4e-5,
            "{best:?}: {fine} at {v_fine}"
        );
        assert!(
            best.speed < v_fine && best.speed > v_fine - 2e-4,
            "{best:?}: {fine} at {v_fine}"
        );
    }

    #[test]
    fn warm_free_climbs_that_fail_start_again_from_the_tethered_angle() {
        // A 0.40 kg passerine at twist ratio 0.85 with a sweep (from a
        // randomised sweep of realistic birds). After the envelope's scan
        // (up to 200 m/s) the offsets extrapolated from its last climbs
        // started the rounds at 8.4–8.8 m/s on a root that later rounds
        // lost, and no climb was reported where a cold climb gives
        // 1.1953 m/s (stall) at 8.44 m/s; the envelope's best climb was
        // then 1.28767 at 8.742 m/s, where Brent's search on cold climbs
        // finds 1.29258 at 8.4992 (the stall and power limits' crossing).
        // Warm climbs after the scan must agree with cold ones (to 1e-9:
        // both solve the same roots to 1e-10 in angle).
        use crate::flight::envelope::scan_grid;
        let f = crate::flight::fixtures::relieved_stall_passerine();
        let probes = [8.44, 8.5, 8.6, 8.8];
        let speeds: Vec<f64> = scan_grid().into_iter().chain(probes).collect();
        let warm = f.climbs(&speeds);
        for (&v, warm) in probes.iter().zip(&warm[speeds.len() - probes.len()..]) {
            let cold = f.climb(v).unwrap();
            let warm = warm.unwrap_or_else(|| panic!("no warm climb at {v} m/s: {cold:?}"));
            assert!(
                (warm.rate - cold.rate).abs() < 1e-9,
                "{v} m/s: {warm:?} {cold:?}"
            );
        }
    }

    #[test]
    fn warm_free_climbs_stay_within_the_angles_searched() {
        // Along the envelope's scan the offset from the tethered angle,
        // extrapolated from the last speeds (0.92 rad at 5.3 m/s, where
        // the climb is stall-limited far below γ_t), started the rounds at
        // 2.2 rad, past the largest angle searched (1.4 rad), and the
        // climb found there (4.585 m/s, stall) was taken at 5.693 m/s,
        // where a cold climb gives 4.713 (power). The envelope's best
        // climb was then 4.7133 at 5.693 where Brent's search on cold
        // climbs finds 4.7215 at 5.645 (the jump's top). Warm climbs along
        // the scan must agree with cold ones, to 1e-9 (both solve the same
        // roots to 1e-10 in angle).
        //
        // At the jump's top the feasible window of angles (stall below,
        // power above) closes: at 5.644801 m/s it is 0.9903–0.9908 rad. A
        // cold climb searched from γ_t steps over so thin a window, and
        // Brent's search on cold climbs ends 7.5e-6 m/s above the
        // envelope's best climb. So the best climb must be at least
        // Brent's (to the climbs' 1e-9), flyable (its trim within the
        // limits, to the root's 1e-7 relative), and within 1e-5 m/s of
        // Brent's (the power branch falls 0.17 m/s per m/s there).
        use crate::flight::envelope::scan_grid;
        let f = crate::flight::fixtures::windowed_seabird();
        let speeds = scan_grid();
        for (&v, warm) in speeds.iter().zip(f.climbs(&speeds)) {
            if !(4.0..=8.0).contains(&v) {
                continue;
            }
            let (warm, cold) = (warm.unwrap(), f.climb(v).unwrap());
            assert!(
                (warm.rate - cold.rate).abs() < 1e-9,
                "{v} m/s: {warm:?} {cold:?}"
            );
        }
        let best = f.envelope().best_climb.unwrap();
        let rate = |v: f64| -f.climb(v).map_or(f64::NEG_INFINITY, |c| c.rate);
        let brent = crate::solve::minimise(rate, 5.5, 5.8, 1e-10);
        let (cold, at) = (-rate(brent), format!("{best:?}: Brent's {brent}"));
        assert!(best.rate >= cold - 1e-9 && best.rate < cold + 1e-5, "{at}");
        crate::flight::fixtures::assert_best_climb_holds_its_limits(&f, &best, 1e-7, &at);
    }
}
