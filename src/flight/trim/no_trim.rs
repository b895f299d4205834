//! Why no trim exists at a speed and climb angle, and what to change.

/// Why no trim exists at a speed and climb angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NoTrim {
    /// The flapping wing makes no thrust at this twist ratio (c_T ≤ 0).
    NoThrust,
    /// Less thrust is needed than the gliding wing gives: a descent steeper
    /// than the glide, where the wings need no flapping.
    SteeperThanGlide,
    /// The flight needs thrust, and the wings' sweep alone, with no
    /// flapping (Φ = 0), gives more (in free flight, where the body's
    /// response to the sweep adds to it): no flap amplitude trims the bird.
    SweepThrust,
    /// The flap amplitude needed [rad] is beyond π.
    Amplitude(f64),
    /// The corrected model's thrust jumps past the need at this flap
    /// amplitude [rad] (its root angle moves between branches of the lift's
    /// cubic there), so that no amplitude meets it.
    Jump(f64),
    /// The trim the model finds at this flap amplitude [rad] gives its
    /// thrust for less mean power than the thrust's own work, ⟨T⟩·v (a
    /// Froude efficiency ⟨T⟩/⟨P⟩ above 1, or a negative power), which no
    /// wing can: the corrected model's finite-amplitude terms beyond
    /// their range (measured on a randomised sweep of realistic birds:
    /// only at Φ ≥ 1.89 rad, and never in the paper's model).
    Energy(f64),
    /// No mean root angle within ±π/2 gives the corrected model the lift
    /// needed: its third-order angle terms cap the mean lift at each flap
    /// amplitude (and mean nothing beyond ±π/2; the paper's model has no
    /// such limit).
    Lift,
}

impl NoTrim {
    /// What it means and what to change, for a trim at `speed` [m/s] and
    /// `climb_angle` [rad].
    pub fn explain(&self, speed: f64, climb_angle: f64) -> String {
        let at = format!("no trim at speed {speed} m/s and climbAngle {climb_angle} rad");
        match self {
            NoTrim::NoThrust => format!(
                "{at}: the twist ratio leaves the flapping wing no thrust; use a smaller twistRatio"
            ),
            NoTrim::SteeperThanGlide => format!(
                "{at}: the descent is steeper than the glide, so the wings need no flapping; use a \
                 larger (less negative) climbAngle"
            ),
            NoTrim::SweepThrust => format!(
                "{at}: the sweep alone, with no flapping, gives more thrust than the flight needs, \
                 so no flap amplitude trims it; use a smaller sweepAmplitude or another sweepPhase"
            ),
            NoTrim::Lift => format!(
                "{at}: no mean root angle within ±π/2 gives the corrected model the lift needed \
                 (its third-order angle terms cap the lift); fly faster or lighter (speed, \
                 bird.massKg), or use model \"paper\""
            ),
            NoTrim::Jump(phi) => format!(
                "{at}: the corrected model's thrust jumps past the need at a flap amplitude of \
                 {phi:.3} rad (its root angle moves between branches there), so no amplitude \
                 meets it: far outside the model's small-angle range; fly slower or climb less \
                 (speed, climbAngle), or use model \"paper\""
            ),
            NoTrim::Energy(phi) => format!(
                "{at}: at the flap amplitude of {phi:.3} rad this trim needs, the model gives \
                 less power than the thrust's own work (a Froude efficiency above 1), which no \
                 wing can: it is far outside the model's small-angle range; fly slower or climb \
                 less (speed, climbAngle), or give the bird more thrust (a larger wingbeat \
                 frequencyHz, a smaller twistRatio)"
            ),
            NoTrim::Amplitude(phi) => format!(
                "{at}: the thrust needed takes a flap amplitude of {phi:.3} rad, beyond π; fly \
                 slower or climb less (speed, climbAngle), or give the bird more thrust (a larger \
                 wingbeat frequencyHz, a smaller twistRatio)"
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::NoTrim;
    use crate::flight::fixtures::{pigeon, stroke};
    use crate::flight::{Flight, Mode};
    use std::f64::consts::PI;

    #[test]
    fn no_trim_says_why() {
        // A dive steeper than the glide needs no flapping; a speed far past
        // the maximum needs a flap amplitude beyond π; each reason's advice
        // points the right way.
        for mode in [Mode::Tethered, Mode::Free] {
            let f = Flight::new(pigeon(), stroke(0.5), 1.225, mode).unwrap();
            assert_eq!(
                f.trim(10.0, -1.3),
                Err(NoTrim::SteeperThanGlide),
                "{mode:?}"
            );
            match f.trim(200.0, 0.0) {
                Err(NoTrim::Amplitude(phi)) => {
                    assert!(phi > PI, "{mode:?}: {phi}");
                    let text = NoTrim::Amplitude(phi).explain(200.0, 0.0);
                    assert!(text.contains("fly slower"), "{text}");
                }
                other => panic!("{mode:?}: {other:?}"),
            }
        }
        assert!(NoTrim::SteeperThanGlide
            .explain(10.0, -1.3)
            .contains("larger (less negative) climbAngle"));
    }
}
