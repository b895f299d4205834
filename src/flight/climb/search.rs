//! The climb by a search on full trims: the excess over the power and
//! stall limits as a function of the climb angle γ, its root, and which
//! limit binds there. The reference for every faster route of `climb.rs`
//! (and the route where they fail).

use super::{Climb, Limit, ANGLE_TOL, GAMMA_MAX};
use crate::flight::corrected_climb::AtSpeed;
use crate::flight::trim::NoTrim;
use crate::flight::Flight;
use crate::solve;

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
        let g0 = self.glide_angle(v).unwrap_or(-GAMMA_MAX);
        let lo = g0 + 1e-12 * (1.0 + g0.abs());
        let excess = |g: f64| self.excess(v, g0, g, at);
        if excess(lo) > 0.0 {
            return None;
        }
        if excess(GAMMA_MAX) <= 0.0 {
            return Some(self.limited_climb(v, GAMMA_MAX, Limit::Angle));
        }
        let g = solve::root(excess, lo, GAMMA_MAX, ANGLE_TOL)?;
        self.classify_root(v, g, at)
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
    /// needed, just below) to past a limit or to no trim (just above):
    /// there even the glide is beyond a limit, or untrimmable (no root
    /// angle within ±π/2 gives the lift).
    pub(super) fn classify_root(&self, v: f64, g: f64, at: Option<&AtSpeed>) -> Option<Climb> {
        let d = 1e-9 * (1.0 + g.abs());
        if let Err(NoTrim::SteeperThanGlide) = self.excesses(v, g - d, at) {
            if !self
                .excesses(v, g + d, at)
                .is_ok_and(|(p, s)| p.max(s) <= 1e-6)
            {
                return None;
            }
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
/// lies, `width` away and then eightfold wider, within [lo, GAMMA_MAX];
/// None if six widenings, or the end of that range, find no sign change.
pub(super) fn root_near(
    mut excess: impl FnMut(f64) -> f64,
    g: f64,
    width: f64,
    lo: f64,
) -> Option<f64> {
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
            return solve::root_from(excess, a, b, ANGLE_TOL);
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
/// quasi-steady closed form) and infeasible otherwise (no flap amplitude up
/// to π will do). The trim's own verdict counts for the corrected model,
/// whose glide is not the closed form's.
pub(super) fn excess_of(excesses: Result<(f64, f64), NoTrim>, g0: f64, g: f64) -> f64 {
    match excesses {
        Ok((p, s)) => p.max(s),
        Err(NoTrim::SteeperThanGlide) => -1.0,
        Err(_) if g < g0 => -1.0,
        Err(_) => 1.0,
    }
}
