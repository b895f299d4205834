//! The climb by a search on full trims: the excess over the power and
//! stall limits as a function of the climb angle γ, its root, and which
//! limit binds there. The reference for every faster route of `climb.rs`
//! (and the route where they fail).

use super::{Climb, Limit, ANGLE_TOL, GAMMA_MAX};
use crate::flight::corrected_climb::{AtSpeed, FoldSearch};
use crate::flight::trim::NoTrim;
use crate::flight::Flight;
use crate::solve;

/// How far above a window's bottom the search on full trims is bracketed
/// from, relative to 1 + |γ| [-]: the bottom is solved to 1e-12 and the
/// limit falls by O(1) a radian there, so 1e-6 is well inside a window
/// (one narrower is no climb, a change of under 1e-6 rad).
const WINDOW_STEP: f64 = 1e-6;

impl Flight {
    /// The climb in either mode by root finding on full trims, over the
    /// whole bracket from the glide to the largest angle.
    pub(in crate::flight) fn climb_general(&self, v: f64) -> Option<Climb> {
        self.climb_general_at(v, AtSpeed::new(self, v).as_ref())
    }

    /// [`Flight::climb_general`] with the corrected model's set-up at v
    /// (`AtSpeed::new(self, v)`, None for the paper's model).
    pub(in crate::flight) fn climb_general_at(
        &self,
        v: f64,
        at: Option<&AtSpeed>,
    ) -> Option<Climb> {
        self.climb_general_probing(v, at, &[])
    }

    /// [`Flight::climb_general_at`], bracketed from the first of the angles
    /// `probes` [rad] that lies within the limits where the glide itself
    /// does not: a window of climbs can open above a glide past a limit.
    /// (With a sweep, which the tethered closed form does not model, the
    /// free glide's section lift swings with the sweep and can stall where
    /// the tethered glide does not, while a flatter descent's flapping
    /// relieves it.) The climb is then the window's top.
    pub(in crate::flight) fn climb_general_probing(
        &self,
        v: f64,
        at: Option<&AtSpeed>,
        probes: &[f64],
    ) -> Option<Climb> {
        let g0 = self.glide_angle(v).unwrap_or(-GAMMA_MAX);
        let excess = |g: f64| self.excess(v, g0, g, at);
        let lo = g0 + 1e-12 * (1.0 + g0.abs());
        let f_lo = excess(lo);
        let start = if f_lo > 0.0 {
            probes
                .iter()
                .filter(|&&g| g > lo && g < GAMMA_MAX)
                .map(|&g| (g, excess(g)))
                .find(|&(_, f)| f <= 0.0 && f != NO_TRIM_BELOW)?
        } else {
            (lo, f_lo)
        };
        self.climb_general_from(v, at, g0, start)
    }

    /// The climb above the bottom `g_b` [rad] of a window of climbs (where
    /// a limit binds as the angle falls: `AtSpeed::rises`): the largest
    /// sustained climb is the window's top, bracketed from WINDOW_STEP
    /// above the bottom, whether or not the glide holds the limits (below
    /// the window it can, up to a lower root). Where that angle is not
    /// within the limits, the search from the glide.
    pub(in crate::flight) fn climb_above_window(
        &self,
        v: f64,
        at: Option<&AtSpeed>,
        g_b: f64,
    ) -> Option<Climb> {
        let g0 = self.glide_angle(v).unwrap_or(-GAMMA_MAX);
        let inside = g_b + WINDOW_STEP * (1.0 + g_b.abs());
        let f = self.excess(v, g0, inside, at);
        if f <= 0.0 && f != NO_TRIM_BELOW && inside < GAMMA_MAX {
            self.climb_general_from(v, at, g0, (inside, f))
        } else {
            self.climb_general_at(v, at)
        }
    }

    /// The climb by the search on full trims from `(lo, f_lo)`, an angle
    /// [rad] within the limits and its excess, to the largest angle
    /// searched; g0 the closed form's glide [rad].
    fn climb_general_from(
        &self,
        v: f64,
        at: Option<&AtSpeed>,
        g0: f64,
        (lo, f_lo): (f64, f64),
    ) -> Option<Climb> {
        let excess = |g: f64| self.excess(v, g0, g, at);
        // The largest angle searched binds where a trim there is within
        // the limits. Where the sweep alone gives more thrust than even
        // that climb needs there is no trim at any angle up to it, and
        // the power of such flight is not known: no climb.
        let f_hi = match self.excesses(v, GAMMA_MAX, at) {
            Err(NoTrim::SweepThrust) => return None,
            e => excess_of(e, g0, GAMMA_MAX),
        };
        if f_hi <= 0.0 {
            return Some(self.limited_climb(v, GAMMA_MAX, Limit::Angle));
        }
        let ends = ((lo, f_lo), (GAMMA_MAX, f_hi));
        let mut fold = FoldSearch::new(at);
        let known = |a, b| fold.known(self, a, b);
        let g = solve::root_across_jumps(excess, ends.0, ends.1, ANGLE_TOL, is_no_trim, known)?;
        fold.climb().or_else(|| self.classify_root(v, g, at))
    }

    /// Relative excesses over the power and stall limits at speed v and
    /// climb angle γ (positive past a limit): both grow with γ, and the
    /// binding one reaches zero first. Why there is no trim, where there
    /// is none.
    pub(in crate::flight) fn excesses(
        &self,
        v: f64,
        g: f64,
        at: Option<&AtSpeed>,
    ) -> Result<(f64, f64), NoTrim> {
        let pa = self.bird.power_available_w.max(1e-12);
        let cmax = self.bird.max_lift_coefficient;
        self.trim_using(v, g, at).map(|t| {
            (
                (t.power_required - pa) / pa,
                t.max_section_lift / cmax - 1.0,
            )
        })
    }

    /// The larger excess at γ ([`excess_of`]).
    pub(super) fn excess(&self, v: f64, g0: f64, g: f64, at: Option<&AtSpeed>) -> f64 {
        excess_of(self.excesses(v, g, at), g0, g)
    }

    /// The climb at the root γ of the excess, with the limit that binds
    /// there.
    pub(in crate::flight) fn classify(&self, v: f64, g: f64, at: Option<&AtSpeed>) -> Climb {
        self.classify_from(v, g, self.excesses(v, g, at).ok())
    }

    /// The climb at a root γ of the excess found by a search on full
    /// trims, or None where the root is the jump from gliding (no flapping
    /// needed, just below), or from the sweep's surplus thrust, to past a
    /// limit or to no trim (just above): there even the glide is beyond a
    /// limit, or untrimmable (no root angle within ±π/2 gives the lift).
    /// None too where the trim just below is past a limit (the excess does
    /// not change sign there: the search closed in on an isolated failed
    /// trim; the corrected free trims, where the sweep's surplus thrust
    /// meets trims far past the limits, fail at single angles), or where
    /// there is none just below (a jump between two kinds of no trim).
    pub(super) fn classify_root(&self, v: f64, g: f64, at: Option<&AtSpeed>) -> Option<Climb> {
        let d = 1e-9 * (1.0 + g.abs());
        let within = |(p, s): (f64, f64)| p.max(s) <= 1e-6;
        match self.excesses(v, g - d, at) {
            Err(NoTrim::SteeperThanGlide | NoTrim::SweepThrust)
                if !self.excesses(v, g + d, at).is_ok_and(within) =>
            {
                return None
            }
            Err(NoTrim::SteeperThanGlide | NoTrim::SweepThrust) => {}
            Ok(below) if !within(below) => return None,
            Ok(_) => {}
            Err(_) => return None,
        }
        Some(self.classify(v, g, at))
    }

    /// The climb at the root γ given the excesses there (a root at the jump
    /// to "no trim" is the flap-amplitude limit).
    pub(super) fn classify_from(&self, v: f64, g: f64, excesses: Option<(f64, f64)>) -> Climb {
        let limited_by = match excesses {
            Some((p, s)) if p.max(s) > -1e-6 => {
                if p >= s {
                    Limit::Power
                } else {
                    Limit::Stall
                }
            }
            _ => Limit::Amplitude,
        };
        self.limited_climb(v, g, limited_by)
    }

    pub(super) fn limited_climb(&self, v: f64, angle: f64, limited_by: Limit) -> Climb {
        Climb {
            rate: v * angle.sin(),
            angle,
            limited_by,
        }
    }
}

/// The root of `excess` (≤ 0 below, > 0 above) near γ = `g`: `g` is one end
/// of the bracket and the other is searched for on the side where the root
/// lies, `width` away and then eightfold wider, within [lo, GAMMA_MAX]
/// (a `g` outside it, extrapolated along a grid, is moved to its end);
/// None if six widenings, or the end of that range, find no sign change.
/// Next to a jump to no trim the root may be known another way (`known`,
/// as in `solve::root_across_jumps`).
pub(super) fn root_near(
    mut excess: impl FnMut(f64) -> f64,
    g: f64,
    width: f64,
    lo: f64,
    known: impl FnMut((f64, bool), (f64, bool)) -> Option<f64>,
) -> Option<f64> {
    let g = g.max(lo).min(GAMMA_MAX);
    let fg = excess(g);
    let above = fg <= 0.0;
    let mut width = width;
    for _ in 0..6 {
        let other = if above {
            (g + width).min(GAMMA_MAX)
        } else {
            (g - width).max(lo)
        };
        let f_other = excess(other);
        if (f_other > 0.0) == above {
            let (a, b) = if above {
                ((g, fg), (other, f_other))
            } else {
                ((other, f_other), (g, fg))
            };
            return solve::root_across_jumps(excess, a, b, ANGLE_TOL, is_no_trim, known);
        }
        if other == GAMMA_MAX || other == lo {
            return None;
        }
        width *= 8.0;
    }
    None
}

/// The larger of the power and stall excesses at γ; where there is no trim,
/// feasible where the descent is steeper than the glide (no flapping is
/// needed: the trim says so, or γ is below the glide angle γ0 of the
/// quasi-steady closed form) or the sweep alone gives more thrust than
/// needed (a steeper climb needs more), and infeasible otherwise (no flap
/// amplitude up to π will do). The trim's own verdict counts for the corrected model,
/// whose glide is not the closed form's.
pub(super) fn excess_of(excesses: Result<(f64, f64), NoTrim>, g0: f64, g: f64) -> f64 {
    match excesses {
        Ok((p, s)) => p.max(s),
        Err(NoTrim::SteeperThanGlide | NoTrim::SweepThrust) => NO_TRIM_BELOW,
        Err(_) if g < g0 => NO_TRIM_BELOW,
        Err(_) => NO_TRIM_ABOVE,
    }
}

/// The excess [`excess_of`] gives where there is no trim, feasible (no
/// flapping needed, below the glide) and infeasible [-]: markers, not
/// excesses (the root searches bisect next to them, `is_no_trim`).
const NO_TRIM_BELOW: f64 = -1.0;
const NO_TRIM_ABOVE: f64 = 1.0;

/// Whether an excess is [`excess_of`]'s marker of no trim.
fn is_no_trim(e: f64) -> bool {
    e == NO_TRIM_BELOW || e == NO_TRIM_ABOVE
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::flight::fixtures::{corrected_pigeon, swept_corrected_bird};
    use crate::flight::{Flight, Mode, NoTrim, Stroke};
    use crate::physiology::BirdType;

    #[test]
    fn a_window_of_climbs_above_a_stalled_glide_is_found() {
        // The bat's free glide stalls at 7.85–7.88 m/s (its sweep: without
        // it, the free glide's stall excess is the tethered one's, −10 %)
        // and its climbs lie in a window above it. The cold climb must find
        // the window's top: the climb warm from the speeds below (which
        // finds it) agrees, and no angle above it on a fine grid holds
        // the limits.
        let f = crate::flight::fixtures::stalled_glide_bat();
        for v in [7.85, 7.873040107788466, 7.88] {
            let cold = f.climb(v).expect("a climb");
            let warm = f.climbs(&[7.80, 7.82, v])[2].expect("a warm climb");
            assert!(
                (cold.rate - warm.rate).abs() < 1e-9,
                "{v}: {cold:?} {warm:?}"
            );
            crate::flight::fixtures::assert_holds_its_limits(&f, v, cold.angle, 1e-9, "cold");
            // Every 5e-4 rad up to 0.2 rad above the climb.
            let g0 = f.glide_angle(v).unwrap();
            let feasible = |g: f64| f.excess(v, g0, g, None) <= 0.0;
            assert!((1..=400).all(|k| !feasible(cold.angle + 5e-4 * k as f64)));
            assert!(!feasible(g0 + 1e-12), "{v}: the glide stalls");
        }
    }

    #[test]
    fn a_search_that_closes_in_on_a_fold_solves_for_it() {
        // The corrected pigeon at κ = 0.9, whose climbs end at the fold of
        // ⟨T⟩(Φ) (the trims end there: a jump to no trim). The search from
        // the tethered climb's angle, bisecting across the jump to its
        // 1e-11, against the same search that solves for the fold once its
        // bracket is narrow enough (`FoldSearch`, from 1e-3 rad): the same
        // climb angle (allowed 1e-9 rad, the fold's own test's tolerance;
        // measured 4e-13), in at least 25 trims fewer, the fold's own three
        // (one at the bracket's end, one either side of the fold) counted:
        // measured 11–14 and 3 against 42–44.
        for mode in [Mode::Tethered, Mode::Free] {
            let f = corrected_pigeon(0.9, mode);
            for v in [10.0, 14.0, 18.0] {
                let at = AtSpeed::new(&f, v);
                let g0 = f.glide_angle(v).unwrap();
                let lo = g0 + 1e-12 * (1.0 + g0.abs());
                let calls = std::cell::Cell::new(0);
                let excess = |g: f64| {
                    calls.set(calls.get() + 1);
                    f.excess(v, g0, g, at.as_ref())
                };
                let g_t = f.climb_tethered(v, &mut Default::default()).unwrap().angle;
                let width = 1e-4 + 1e-3 * g_t.abs();
                let bisected = root_near(excess, g_t, width, lo, |_, _| None).unwrap();
                let trims = calls.replace(0);
                let mut fold = FoldSearch::new(at.as_ref());
                let known = |a, b| fold.known(&f, a, b);
                let solved = root_near(excess, g_t, width, lo, known).unwrap();
                let at_fold = fold.climb().expect("a fold");
                assert_eq!(at_fold.angle, solved);
                assert!(
                    (solved - bisected).abs() < 1e-9,
                    "{mode:?} v={v}: {solved} vs {bisected}"
                );
                assert!(
                    calls.get() + 3 + 25 <= trims,
                    "{mode:?} v={v}: {} trims against {trims}",
                    calls.get()
                );
            }
        }
    }

    #[test]
    fn the_sweeps_surplus_thrust_is_no_trim_and_no_climb() {
        // A 0.55 kg seabird sweeping by 0.24 rad: at 160 m/s the corrected
        // wing gives with no flapping at all (Φ = 0) 18 times the thrust
        // that level flight needs (the body's response to the sweep adds
        // to it), at a power of about 22 kW (measured). That was read as a
        // descent steeper than the glide, feasible with no power: every
        // angle up to 1.4 rad passed, and the envelope reported a best
        // climb of 197 m/s at 200 m/s. The paper's model gives 0.90 m/s
        // at 12.0 m/s.
        let stroke = Stroke {
            frequency_hz: 4.49,
            twist_ratio: 0.296,
            mean_twist_gradient: -0.064,
            mean_flap_angle: 0.157,
            sweep_amplitude: -0.238,
            sweep_phase: 0.004,
        };
        let f = swept_corrected_bird(BirdType::Seabird, (0.546, 1.153, 0.1444), stroke);
        assert_eq!(f.trim(160.0, 0.0), Err(NoTrim::SweepThrust));
        assert!(NoTrim::SweepThrust
            .explain(160.0, 0.0)
            .contains("smaller sweepAmplitude"));
        assert_eq!(f.climb(160.0), None);
        let e = f.envelope();
        let (lo, hi) = (e.min_speed.unwrap().value, e.max_speed.unwrap().value);
        let best = e.best_climb.unwrap();
        assert!(best.rate > 0.0 && best.rate < 2.0, "{best:?}");
        assert!(best.speed > lo && best.speed < hi, "{best:?} {lo} {hi}");
        // Without the sweep, less thrust than the glide gives is the glide's
        // verdict, as before.
        let still = Flight::new(
            *f.bird(),
            Stroke {
                sweep_amplitude: 0.0,
                ..stroke
            },
            1.225,
            Mode::Free,
        )
        .unwrap()
        .with_model(f.model())
        .unwrap();
        assert_eq!(still.trim(20.0, -1.2), Err(NoTrim::SteeperThanGlide));
    }

    #[test]
    fn a_search_closed_on_an_isolated_failed_trim_is_no_climb() {
        // A 0.22 kg seabird sweeping by 0.27 rad, at 47 m/s: below 1.16 rad
        // the sweep alone gives more thrust than needed; above, the trims
        // need 94 times the power available, and at single angles between
        // them the trim fails (measured). The search closed in on one of
        // those, where the excess does not change sign, and reported a
        // climb of 43 m/s limited by the flap amplitude.
        let stroke = Stroke {
            frequency_hz: 3.2675,
            twist_ratio: -0.0846,
            mean_twist_gradient: 0.189,
            mean_flap_angle: 0.0,
            sweep_amplitude: -0.2738,
            sweep_phase: -0.409,
        };
        let f = swept_corrected_bird(BirdType::Seabird, (0.2157, 0.888, 0.0550), stroke);
        for v in [40.0, 47.05, 60.0] {
            assert_eq!(f.climb(v), None, "{v} m/s");
        }
        // A 15 g bird sweeping by 0.20 rad, at 54.5 m/s: the sweep's
        // surplus thrust below about 0.64 rad, trims at a jump of ⟨T⟩(Φ)
        // above (`NoTrim::Jump`): the search found the boundary between
        // the two kinds of no trim and reported a climb of 32.6 m/s, and
        // the envelope made it both speed limits and the best climb. Its
        // level flight is from 8.3 to 13.9 m/s (measured).
        let stroke = Stroke {
            frequency_hz: 24.757,
            twist_ratio: -0.15631,
            mean_twist_gradient: -0.28062,
            mean_flap_angle: 0.20374,
            sweep_amplitude: -0.20440,
            sweep_phase: 2.27919,
        };
        let f = swept_corrected_bird(BirdType::Other, (0.015249, 0.17667, 0.010908), stroke);
        assert_eq!(f.climb(54.48), None);
        let e = f.envelope();
        let (lo, hi) = (e.min_speed.unwrap().value, e.max_speed.unwrap().value);
        let best = e.best_climb.unwrap();
        assert!(hi < 20.0 && best.speed > lo && best.speed < hi, "{e:?}");
    }

    #[test]
    fn trims_that_miss_their_thrust_or_beat_energy_are_no_trims() {
        // Two birds of the same sweep, where the corrected model's trims
        // reach Φ ≈ 2.5 rad (far outside its small-angle range).
        // A 37 g bat: its level trim at 36.5 m/s was a bracket's root at a
        // jump of ⟨T⟩(Φ), where the root angle moves between branches of
        // the lift's cubic: its cycle gave 149 times the thrust needed
        // (0.805 against 0.0054 ρSv², measured), and the trim was returned.
        let bat = Stroke {
            frequency_hz: 10.455,
            twist_ratio: 0.86574,
            mean_twist_gradient: 0.15130,
            mean_flap_angle: -0.20340,
            sweep_amplitude: -0.25601,
            sweep_phase: 1.31077,
        };
        let f = swept_corrected_bird(BirdType::Bat, (0.037116, 0.24635, 0.019033), bat);
        let jump = f.trim(36.513, 0.0);
        assert!(
            matches!(jump, Err(NoTrim::Jump(phi)) if phi > 2.0),
            "{jump:?}"
        );
        assert!(NoTrim::Jump(2.5)
            .explain(36.5, 0.0)
            .contains("model \"paper\""));
        // At 44.1 m/s its trim at Φ ≈ 2.9 rad cost −30 W (measured), with
        // thrust: a negative power.
        let energy = f.trim(44.09, 0.0);
        assert!(
            matches!(energy, Err(NoTrim::Energy(phi)) if phi > 2.0),
            "{energy:?}"
        );
        assert!(NoTrim::Energy(2.9)
            .explain(44.1, 0.0)
            .contains("Froude efficiency above 1"));
        // A 1.66 kg bat climbing at 1.4 rad at 200 m/s: a trim at
        // Φ = 2.47 rad of −35 kW (a jump's root, with negative power),
        // which the climb search took as within the power available
        // (40 W): a best climb of 197 m/s at 200 m/s.
        let big = Stroke {
            frequency_hz: 5.9279,
            twist_ratio: 0.21627,
            mean_twist_gradient: 0.0,
            mean_flap_angle: 0.0,
            sweep_amplitude: -0.28141,
            sweep_phase: 0.21847,
        };
        let f = swept_corrected_bird(BirdType::Bat, (1.6603, 1.1177, 0.20209), big);
        let steep = f.trim(200.0, 1.4);
        assert!(
            matches!(steep, Err(NoTrim::Jump(_) | NoTrim::Energy(_))),
            "{steep:?}"
        );
        assert_eq!(f.climb(200.0), None);
        let best = f.envelope().best_climb;
        assert!(best.is_none_or(|b| b.rate < 10.0), "{best:?}");
    }
}
