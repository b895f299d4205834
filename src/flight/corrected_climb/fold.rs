//! The corrected climbs that end at the largest thrust: where the thrust
//! needed is more than ⟨T⟩(Φ) reaches, the trims end at a fold of
//! ⟨T⟩(Φ), ⟨T⟩ = need and ∂⟨T⟩/∂Φ = 0. Along a grid the fold is solved
//! from the last one by Broyden's method, as the other limits are (the
//! parent module), and checked with one full trim either side of it; the
//! first is found by the search on full trims, whose bracket finds the
//! last window of thrust by its maximum (`corrected::bracketed_amplitude`).

use super::{AtSpeed, CorrectedStart, Point, Points, FD_STEP, STEPS, STEP_TOL};
use crate::flight::climb::{Climb, Limit, GAMMA_MAX};
use crate::flight::corrected::TrimStart;
use crate::flight::{Flight, NoTrim, Trim};
use crate::solve;

/// Relative step of the central difference ∂⟨T⟩/∂Φ at a fold [-]: its
/// truncation error (∝ step²) and rounding (1e-16/step) both below 1e-10
/// relative.
const FOLD_STEP: f64 = 1e-5;
/// Relative step either side of a fold at which ⟨T⟩ must be smaller [-].
const FOLD_CURVE: f64 = 1e-3;
/// The angle either side of a fold at which the full trims are checked
/// [rad per (1 + |γ|)]: a hundred times the search's tolerance, as the
/// trims' roots merge at the fold (a double root) and are ill-conditioned
/// next to it.
const FOLD_CHECK: f64 = 1e-7;
/// How far the fold solved from a search's climb may lie from it [rad]:
/// the search places the jump to 1e-11 rad (measured: the two agree to
/// 1e-12 at κ = 0.9; a fold farther away is another branch's).
const FOLD_SEED: f64 = 1e-8;
/// The widths of a search's bracket of climb angles across a jump to no
/// trim at which the fold is solved for instead [rad per (1 + |γ|)]
/// ([`FoldSearch`]), one try at each: bisection to the search's 1e-11
/// would take some 27 trims from the first; from its trim at the feasible
/// end the fold's Broyden solve converges at the rock pigeon's κ = 0.8
/// and 0.9 (measured: 1e-3 against 1e-6 alone, −5 % and −10 % of the
/// tethered and free work), and the second is for where it does not.
const FOLD_BRACKETS: [f64; 2] = [1e-3, 1e-6];

impl AtSpeed<'_> {
    /// The fold of the trims near `x`: the (γ, Φ) where the thrust
    /// balance holds and ⟨T⟩ is largest over Φ, ⟨T⟩ − need = 0 and
    /// ∂⟨T⟩/∂Φ = 0 ([`AtSpeed::fold_residual`]), by Broyden's method; the
    /// trims exist below it and not above it in γ. None where the solve
    /// fails or the point is not a maximum of ⟨T⟩ over Φ.
    fn fold(&self, x: Point) -> Option<Point> {
        if x.a.is_finite() {
            self.guess.set(x.a);
        }
        let residual = |[g, phi]: [f64; 2]| {
            if g.is_nan() || g.abs() >= GAMMA_MAX {
                return None;
            }
            self.fold_residual(g, phi)
        };
        let h = [FD_STEP * x.g.abs().max(1e-2), FD_STEP * x.phi];
        let tol = |[g, phi]: [f64; 2]| [STEP_TOL * g.abs().max(1e-3), 1e-9 * phi];
        let ([g, phi], _) = solve::broyden(residual, [x.g, x.phi], None, h, tol, STEPS)?;
        let a = self.guess.get();
        self.is_top(g, phi).then_some(Point { g, phi, a })
    }

    /// [`AtSpeed::fold`] from climb angle `g` [rad] with the Φ and root
    /// angle of the trim `t`.
    fn fold_from(&self, t: &Trim, g: f64) -> Option<Point> {
        self.fold(Point {
            g,
            phi: t.flap_amplitude,
            a: t.root_angle,
        })
    }

    /// The fold's residuals at climb angle γ and flap amplitude Φ [rad]:
    /// ⟨T⟩ − need [ρSv²] and ∂⟨T⟩/∂Φ [ρSv² per rad], by a central
    /// difference of ±FOLD_STEP·Φ.
    pub(super) fn fold_residual(&self, g: f64, phi: f64) -> Option<[f64; 2]> {
        let thrust = |phi: f64| self.state(g, phi).map(|s| s.thrust);
        let h = FOLD_STEP * phi;
        let (up, down) = (thrust(phi + h)?, thrust(phi - h)?);
        Some([thrust(phi)?, (up - down) / (2.0 * h)])
    }

    /// Whether the trim at the point `p` (its root angle the start) is
    /// within the power available and c_l,max.
    fn holds_limits(&self, p: &Point) -> bool {
        if p.a.is_finite() {
            self.guess.set(p.a);
        }
        self.state(p.g, p.phi)
            .is_some_and(|s| s.power <= 0.0 && s.stall <= 0.0)
    }

    /// Whether ⟨T⟩ at climb angle γ is largest over Φ at `phi` [rad]: it
    /// falls FOLD_CURVE·Φ either side.
    pub(super) fn is_top(&self, g: f64, phi: f64) -> bool {
        let thrust = |phi: f64| self.state(g, phi).map(|s| s.thrust);
        let side = FOLD_CURVE * phi;
        let top = thrust(phi);
        top.is_some_and(|t| {
            thrust(phi + side).is_some_and(|u| u < t) && thrust(phi - side).is_some_and(|d| d < t)
        })
    }
}

/// A climb's search on full trims in the corrected model
/// (`solve::root_across_jumps`) that closes in on a jump to no trim: once
/// its bracket, feasible below and without a trim above, is as narrow as
/// the next of FOLD_BRACKETS, the fold solved from the trim at the
/// feasible end, where it lies in the bracket (to FOLD_SEED) and is the
/// trims' limit (`Flight::is_trims_fold`). Where it fails the search
/// bisects on.
pub(in crate::flight) struct FoldSearch<'s, 'a> {
    at: Option<&'s AtSpeed<'a>>,
    tries: usize,
    found: Option<Point>,
}

impl<'s, 'a> FoldSearch<'s, 'a> {
    /// A search at the speed of `at` (None: the paper's model, no folds).
    pub(in crate::flight) fn new(at: Option<&'s AtSpeed<'a>>) -> Self {
        FoldSearch {
            at,
            tries: 0,
            found: None,
        }
    }

    /// `solve::root_across_jumps`' `known` for the bracket from `lo`
    /// (feasible where not marked) to `hi` (no trim where marked) [rad]:
    /// the fold's climb angle, where found.
    pub(in crate::flight) fn known(
        &mut self,
        flight: &Flight,
        (lo, lo_marked): (f64, bool),
        (hi, hi_marked): (f64, bool),
    ) -> Option<f64> {
        let at = self.at?;
        let width = *FOLD_BRACKETS.get(self.tries)?;
        if lo_marked || !hi_marked || hi - lo > width * (1.0 + lo.abs()) {
            return None;
        }
        self.tries += 1;
        let t = flight.trim_using(at.v, lo, Some(at)).ok()?;
        let inside = |p: &Point| p.g >= lo - FOLD_SEED && p.g <= hi + FOLD_SEED;
        let p = at.fold_from(&t, lo).filter(inside)?;
        self.found = flight.is_trims_fold(at, &p).then_some(p);
        self.found.map(|p| p.g)
    }

    /// The climb at the fold found, if the search ended there.
    pub(in crate::flight) fn climb(&self) -> Option<Climb> {
        let (at, p) = (self.at?, self.found?);
        Some(Climb {
            rate: at.v * p.g.sin(),
            angle: p.g,
            limited_by: Limit::Amplitude,
        })
    }

    /// Record the fold found, if any, as a start for
    /// [`Flight::climb_at_fold`]; whether there was one.
    pub(in crate::flight) fn record(&self, start: &mut CorrectedStart) -> bool {
        match (self.at, self.found) {
            (Some(at), Some(p)) => {
                start.folds.push(at.v, p);
                true
            }
            _ => false,
        }
    }
}

impl Flight {
    /// The corrected climb that ends at the largest thrust, by
    /// [`AtSpeed::fold`] from the last such climbs along the grid (None at
    /// the first, or where the solve fails or is not the trims' limit: the
    /// caller then searches). The fold is the trims' limit where the full
    /// trim exists just below it (by FOLD_CHECK rad) and not just above:
    /// checked, with one trim each side.
    pub(in crate::flight) fn climb_at_fold(
        &self,
        at: &AtSpeed,
        start: &mut CorrectedStart,
    ) -> Option<Climb> {
        let x = start.folds.predict(at.v)?;
        let p = at.fold(x);
        let Some(p) = p.filter(|p| self.is_trims_fold(at, p)) else {
            start.folds = Points::default();
            return None;
        };
        start.folds.push(at.v, p);
        Some(Climb {
            rate: at.v * p.g.sin(),
            angle: p.g,
            limited_by: Limit::Amplitude,
        })
    }

    /// Whether the fold `p` at the speed of `at` is where the full trims
    /// end within the limits: they hold at the fold itself (its state,
    /// [`AtSpeed::holds_limits`]) and at the full trim just below it, and
    /// there is none above it. The first catches a stall or power limit
    /// that comes to bind closer below the fold than the trims' check
    /// (FOLD_CHECK): the climb is then that limit's, not the fold's.
    fn is_trims_fold(&self, at: &AtSpeed, p: &Point) -> bool {
        let d = FOLD_CHECK * (1.0 + p.g.abs());
        let trim = |g: f64| self.trim_from_top(at.v, g, Some(at), p.phi);
        at.holds_limits(p) && self.trims_end(trim, p.g - d, p.g + d)
    }

    /// The trim at speed v [m/s] and climb angle γ [rad] next to a fold
    /// whose top is Φ = `top` [rad] (`TrimStart::Fold`), with the speed's
    /// set-up `at` if built.
    pub(super) fn trim_from_top(
        &self,
        v: f64,
        g: f64,
        at: Option<&AtSpeed>,
        top: f64,
    ) -> Result<Trim, NoTrim> {
        self.trim_warm(v, g, at, Some(&mut Some(TrimStart::Fold { top })))
    }

    /// Whether the trims by `trim` (at a climb angle or a speed) end
    /// between `inside` and `outside`: there is one within the power
    /// available and c_l,max at `inside`, and none at `outside`.
    pub(super) fn trims_end(
        &self,
        trim: impl Fn(f64) -> Result<Trim, NoTrim>,
        inside: f64,
        outside: f64,
    ) -> bool {
        let within = |t: Trim| {
            t.power_required <= self.bird.power_available_w
                && t.max_section_lift <= self.bird.max_lift_coefficient
        };
        trim(inside).is_ok_and(within) && trim(outside).is_err()
    }

    /// Record the climb `c` found by the search on full trims at the speed
    /// of `at` as a start for [`Flight::climb_at_fold`] if it ends at the
    /// largest thrust: the fold solved from the trim just below it.
    pub(in crate::flight) fn seed_fold(&self, at: &AtSpeed, c: &Climb, start: &mut CorrectedStart) {
        if c.limited_by != Limit::Amplitude {
            return;
        }
        let g = c.angle - FOLD_CHECK * (1.0 + c.angle.abs());
        let Ok(t) = self.trim_using(at.v, g, Some(at)) else {
            return;
        };
        if let Some(p) = at
            .fold_from(&t, c.angle)
            .filter(|p| (p.g - c.angle).abs() <= FOLD_SEED)
        {
            start.folds.push(at.v, p);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::corrected_pigeons;
    use super::*;

    #[test]
    fn climbs_at_the_fold_are_the_searches_climbs() {
        // At κ = 0.9 the corrected bird's climbs end at the largest thrust
        // over Φ. Seeded by the search's climb at 10 m/s, the fold solve
        // from the last fold gives the climb at each next speed; each is
        // the search on full trims from scratch (`Flight::climb`) to the
        // search's 1e-11 (allowed 1e-9 rad). And `climbs` along the grid
        // agrees with both.
        for (mode, kappa, f) in corrected_pigeons() {
            if kappa != 0.9 {
                continue;
            }
            let speeds: Vec<f64> = (0..12).map(|k| 10.0 + 1.0 * k as f64).collect();
            let mut start = CorrectedStart::default();
            let first = f.climb(speeds[0]).unwrap();
            assert_eq!(first.limited_by, Limit::Amplitude);
            f.seed_fold(&AtSpeed::new(&f, speeds[0]).unwrap(), &first, &mut start);
            let along = f.climbs(&speeds);
            for (&v, grid) in speeds.iter().zip(&along).skip(1) {
                let at = AtSpeed::new(&f, v).unwrap();
                let fold = f.climb_at_fold(&at, &mut start);
                let alone = f.climb(v);
                let (Some(fold), Some(alone), Some(grid)) = (fold, alone, grid) else {
                    panic!("{mode:?} v={v}: {fold:?} {alone:?} {grid:?}");
                };
                for c in [fold, *grid] {
                    assert_eq!(c.limited_by, alone.limited_by, "{mode:?} v={v}");
                    assert!(
                        (c.angle - alone.angle).abs() < 1e-9,
                        "{mode:?} v={v}: {c:?} vs {alone:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn trims_that_know_the_folds_top_are_the_cold_trims() {
        // Next to each fold along the grid (κ = 0.9, both modes), the
        // trims that start from its top (`TrimStart::Fold`: the bracket
        // alone, the hump's largest excess taken at the top) are the cold
        // trims (`Flight::trim`: the secants first, the bracket searching
        // for the top) to the searches' 1e-13 in Φ (allowed 1e-11
        // relative: the root is near a double one there), just below the
        // fold, and fail with them just above it.
        for (mode, kappa, f) in corrected_pigeons() {
            if kappa != 0.9 {
                continue;
            }
            let mut start = CorrectedStart::default();
            let first = f.climb(10.0).unwrap();
            f.seed_fold(&AtSpeed::new(&f, 10.0).unwrap(), &first, &mut start);
            for v in [12.0, 14.0, 16.0, 18.0, 20.0] {
                let at = AtSpeed::new(&f, v).unwrap();
                let x = start.folds.predict(v).unwrap();
                let Some(p) = at.fold(x) else {
                    panic!("{mode:?} v={v}: no fold from {x:?}");
                };
                start.folds.push(v, p);
                let d = FOLD_CHECK * (1.0 + p.g.abs());
                let known = |g: f64| f.trim_from_top(v, g, Some(&at), p.phi);
                let (below, cold) = (known(p.g - d), f.trim(v, p.g - d));
                let (Ok(a), Ok(b)) = (&below, &cold) else {
                    panic!("{mode:?} v={v}: {below:?} vs {cold:?}");
                };
                let e = (a.flap_amplitude / b.flap_amplitude - 1.0).abs();
                assert!(e < 1e-11, "{mode:?} v={v}: {a:?} vs {b:?}");
                let (above, cold) = (known(p.g + d), f.trim(v, p.g + d));
                assert!(
                    above.is_err() && cold.is_err(),
                    "{mode:?} v={v}: {above:?} vs {cold:?}"
                );
            }
        }
    }
}
