//! The speed where the corrected level trims end at a fold of ⟨T⟩(Φ): a
//! speed limit (the rock pigeon's minimum speed at twist ratio 0.8), the
//! level counterpart of the climbs' folds (`fold.rs`), solved over
//! (v, Φ) once the limit's root search has closed in on it.

use super::{AtSpeed, FD_STEP, STEPS};
use crate::flight::Flight;
use crate::solve;
use std::cell::Cell;

/// The relative step either side of a level fold's speed at which the
/// level trims are checked [-]: ten times the speed limits' tolerance
/// (`envelope::SPEED_TOL`), the step `Flight::limit_at` labels a limit by.
const LEVEL_CHECK: f64 = 1e-9;

impl Flight {
    /// The speed [m/s] between `inside` (a level trim there) and `outside`
    /// (none) where the level trims end at a fold of ⟨T⟩(Φ): ⟨T⟩ = need
    /// and ∂⟨T⟩/∂Φ = 0 at γ = 0 (`AtSpeed::fold_residual`), solved over
    /// (v, Φ) by Broyden's method from the level trim at `inside`, each
    /// step with the set-up of its speed (`AtSpeed::new`). Kept where it
    /// lies between the two (to LEVEL_CHECK), ⟨T⟩ is largest over Φ there,
    /// and the level trims, each started from the fold's top, exist within
    /// the limits LEVEL_CHECK inside it and not LEVEL_CHECK outside. None
    /// for the paper's model (whose ⟨T⟩ is a quadratic in Φ, without a
    /// fold), or where any of that fails.
    pub(in crate::flight) fn level_fold_speed(&self, inside: f64, outside: f64) -> Option<f64> {
        if self.model.is_quadratic() {
            return None;
        }
        let t = self.trim(inside, 0.0).ok()?;
        let guess = Cell::new(t.root_angle);
        let at = |v: f64| {
            let at = AtSpeed::new(self, v)?;
            at.guess.set(guess.get());
            Some(at)
        };
        let residual = |[v, phi]: [f64; 2]| {
            if !(v > 0.0 && v.is_finite()) {
                return None;
            }
            let at = at(v)?;
            let r = at.fold_residual(0.0, phi);
            guess.set(at.guess.get());
            r
        };
        let x0 = [inside, t.flap_amplitude];
        let h = [FD_STEP * inside, FD_STEP * t.flap_amplitude];
        let tol = |[v, phi]: [f64; 2]| [1e-12 * v, 1e-9 * phi];
        let ([v, phi], _) = solve::broyden(residual, x0, None, h, tol, STEPS)?;
        let d = LEVEL_CHECK * v;
        if v < inside.min(outside) - d || v > inside.max(outside) + d {
            return None;
        }
        let fold = at(v)?;
        if !fold.is_top(0.0, phi) {
            return None;
        }
        let out = (outside - inside).signum();
        let trim = |u: f64| self.trim_from_top(u, 0.0, at(u).as_ref(), phi);
        self.trims_end(trim, v - out * d, v + out * d).then_some(v)
    }
}
