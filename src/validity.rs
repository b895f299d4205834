//! Warnings for inputs that leave the model's validity region (MODEL.md,
//! "Validity") or a bird's limits. One type for every producer (wing state,
//! wingbeat, trimmed flight); its text is made only on demand, so checking
//! thousands of speeds formats nothing.

use std::fmt;

/// Below this aspect ratio the lifting line (A⁻¹ small) is questionable [-].
pub const ASPECT_RATIO_VALID: f64 = 4.0;
/// Above this magnitude an angle or rate is no longer small [rad].
pub const SMALL_ANGLE: f64 = 0.3;
/// Above this ω the quasi-steady wake assumption of seed §4.1 is strained [-].
pub const OMEGA_VALID: f64 = 3.0;
/// Section lift coefficient beyond which attached flow is unlikely, for
/// states without a bird's own c_l,max [-].
pub const SECTION_LIFT_WARN: f64 = 1.6;

/// One way in which a computed state leaves the model's validity region.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Warning {
    /// The aspect ratio is below the lifting-line range.
    AspectRatio(f64),
    /// ω is far beyond order one.
    Omega(f64),
    /// An angle or rate (named) beyond the small-angle range [rad].
    SmallAngle(&'static str, f64),
    /// The largest section |c_l| exceeds the generic attached-flow limit.
    AttachedFlow(f64),
    /// The largest section |c_l| exceeds the bird's c_l,max (value, c_l,max).
    Stall(f64, f64),
    /// Power required exceeds power available (required, available) [W].
    Power(f64, f64),
    /// The free body's heave and pitch motion diverges; the growth of a
    /// disturbance per wingbeat (in e-folds) [-].
    Unstable(f64),
    /// The sweep (its amplitude [rad]) is not modelled in tethered flight:
    /// the tethered closed forms and the corrected tethered means have none.
    TetheredSweep(f64),
}

impl Warning {
    /// Whether two warnings are of the same kind ([`Warning::kind`]), by
    /// their variant (and name, for small angles) rather than by comparing
    /// texts.
    pub fn same_kind(&self, other: &Warning) -> bool {
        match (self, other) {
            (Warning::SmallAngle(a, _), Warning::SmallAngle(b, _)) => a == b,
            _ => std::mem::discriminant(self) == std::mem::discriminant(other),
        }
    }

    /// What the warning is about, the same for every value.
    pub fn kind(&self) -> &'static str {
        match self {
            Warning::AspectRatio(_) => "aspect ratio",
            Warning::Omega(_) => "frequency",
            Warning::SmallAngle(name, _) => name,
            Warning::AttachedFlow(_) => "attached flow",
            Warning::Stall(..) => "stall",
            Warning::Power(..) => "power",
            Warning::Unstable(_) => "stability",
            Warning::TetheredSweep(_) => "sweep",
        }
    }
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Warning::AspectRatio(a) => write!(
                f,
                "aspect ratio A = {a:.3} is below {ASPECT_RATIO_VALID}: \
                 lifting-line theory assumes 1/A small"
            ),
            Warning::Omega(w) => write!(
                f,
                "frequency ω = {w:.3} is far beyond order one (above {OMEGA_VALID}): \
                 the wake is no longer quasi-steady"
            ),
            Warning::SmallAngle(name, v) => write!(
                f,
                "{name} = {v:.3} rad exceeds {SMALL_ANGLE} rad: \
                 the model is linearised in small angles and rates"
            ),
            Warning::AttachedFlow(cl) => write!(
                f,
                "largest section lift coefficient |c_l| = {cl:.3} exceeds \
                 {SECTION_LIFT_WARN}: attached flow (no stall) is unlikely"
            ),
            Warning::Stall(cl, cmax) => write!(
                f,
                "largest section |c_l| = {cl:.3} exceeds c_l,max = {cmax}: the wing stalls"
            ),
            Warning::Unstable(g) => write!(
                f,
                "free flight is unstable: the body's pitch and heave motion diverges, a \
                 disturbance growing e-fold in {:.3} wingbeats (a wing root ahead of the \
                 centre of mass does this; the tail, which could stabilise it, is not \
                 modelled), so the periodic response shown does not hold; move rootAftM aft \
                 or use the tethered mode",
                1.0 / g
            ),
            Warning::TetheredSweep(a) => write!(
                f,
                "sweepAmplitude = {a:.3} rad is not modelled in tethered flight (its closed \
                 forms have no sweep), so it changes nothing here; use mode \"free\""
            ),
            Warning::Power(p, pa) => {
                write!(
                    f,
                    "power required {p:.3} W exceeds power available {pa:.3} W"
                )
            }
        }
    }
}

/// Collects warnings, checking each condition where it is stated.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Warnings(pub Vec<Warning>);

impl Warnings {
    /// A warning if the aspect ratio is below the lifting-line range.
    pub fn aspect_ratio(&mut self, a: f64) -> &mut Self {
        if a < ASPECT_RATIO_VALID {
            self.0.push(Warning::AspectRatio(a));
        }
        self
    }

    /// A warning if ω is far beyond order one.
    pub fn omega(&mut self, w: f64) -> &mut Self {
        if w > OMEGA_VALID {
            self.0.push(Warning::Omega(w));
        }
        self
    }

    /// A warning for each named angle or rate beyond the small-angle range.
    pub fn small_angles(&mut self, checks: &[(&'static str, f64)]) -> &mut Self {
        for &(name, v) in checks {
            if v.abs() > SMALL_ANGLE {
                self.0.push(Warning::SmallAngle(name, v));
            }
        }
        self
    }

    /// Add a warning when `condition` holds.
    pub fn when(&mut self, condition: bool, w: Warning) -> &mut Self {
        if condition {
            self.0.push(w);
        }
        self
    }

    /// The messages, for the JS boundary.
    pub fn texts(&self) -> Vec<String> {
        self.0.iter().map(ToString::to_string).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_kind_agrees_with_kind() {
        let all = [
            Warning::AspectRatio(3.0),
            Warning::Omega(4.0),
            Warning::SmallAngle("flap amplitude Φ", 0.4),
            Warning::SmallAngle("climb angle γ", 0.5),
            Warning::SmallAngle("flap amplitude Φ", 0.7),
            Warning::AttachedFlow(1.7),
            Warning::Stall(2.0, 1.6),
            Warning::Power(9.0, 6.0),
            Warning::Unstable(0.1),
            Warning::Unstable(0.3),
        ];
        for a in &all {
            for b in &all {
                assert_eq!(a.same_kind(b), a.kind() == b.kind(), "{a:?} {b:?}");
            }
        }
    }
}
