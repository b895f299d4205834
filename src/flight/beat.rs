//! One trimmed wingbeat in SI units: the loads of both wings over the cycle
//! and the motion of the right wing and the body, as flown in the trim's
//! mode (in free flight with the body's heave and pitch response).

use std::f64::consts::PI;

use super::{Flight, Mode, Trim};
use crate::error::Error;
use crate::free_flight::{self, Response};
use crate::kinematics::WingState;
use crate::wingbeat::{Cycle, Kinematics, Signal};

/// Loads of both wings: lift [N], thrust [N], power [W].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BeatLoads {
    /// Lift, up [N].
    pub lift: f64,
    /// Thrust, forward [N].
    pub thrust: f64,
    /// Aerodynamic power spent by the wings [W].
    pub power: f64,
}

/// The wing and the body at one phase of the wingbeat.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BeatFrame {
    /// Phase ωt, 0 at the bottom of the stroke [rad].
    pub phase: f64,
    /// The right wing's state, in the wing model's units (flap rate in v/s,
    /// heave rate in v); pitch and heave rate are zero when tethered.
    pub state: WingState,
    /// Heave z of the centre of mass about its mean, positive up [m]; zero
    /// when tethered.
    pub heave: f64,
}

/// One trimmed wingbeat, sampled: see [`Flight::beat`].
#[derive(Debug, Clone, PartialEq)]
pub struct Beat {
    /// The wing's kinematics as flown (body response included in free
    /// flight), dimensionless.
    pub kinematics: Kinematics,
    /// The body's heave [s] and pitch [rad] response; zero when tethered.
    pub response: Response,
    /// The cycle analysis of those kinematics (dimensionless, one wing).
    pub cycle: Cycle,
    /// Wingbeat period 1/f [s].
    pub period: f64,
    /// Weight m·g [N].
    pub weight: f64,
    /// First-harmonic amplitude of the heave of the centre of mass [m];
    /// zero when tethered.
    pub heave_amplitude: f64,
    /// First-harmonic amplitude of the body pitch [rad]; zero when tethered.
    pub pitch_amplitude: f64,
    /// Exact cycle means, both wings.
    pub mean: BeatLoads,
    /// Sample times t_k = k·period/samples [s].
    pub time: Vec<f64>,
    /// Phase ωt at those times [rad].
    pub phase: Vec<f64>,
    /// Loads of both wings at those times.
    pub loads: Vec<BeatLoads>,
    /// The wing and body at ωt = 2πk/frames.
    pub frames: Vec<BeatFrame>,
}

impl Flight {
    /// The wingbeat of trim `t` as flown: the tethered kinematics, or in free
    /// flight those with the body's periodic heave and pitch response.
    pub fn trimmed_kinematics(&self, t: &Trim) -> (Kinematics, Response) {
        let kin = self
            .wingbeat(t.omega, t.root_angle, t.flap_amplitude)
            .kinematics();
        match self.mode {
            Mode::Tethered => {
                let still = Response {
                    heave: Signal::default(),
                    pitch: Signal::default(),
                };
                (kin, still)
            }
            Mode::Free => {
                let (response, free) = free_flight::respond(&self.wing, &self.body(), &kin);
                (free, response)
            }
        }
    }

    /// The wingbeat of trim `t` in SI units, both wings: loads at `samples`
    /// times over one period and the motion at `frames` phases; or, where
    /// the trim's wingbeat lies outside the range the wingbeat model accepts
    /// ([`Wingbeat::validate`](crate::wingbeat::Wingbeat::validate): at low
    /// speed a mean root angle beyond π/2 or ω beyond 50), why not, as
    /// [`Error::NoTrim`] on `speed`.
    pub fn beat(&self, t: &Trim, samples: usize, frames: usize) -> Result<Beat, Error> {
        let accepted = self
            .wingbeat(t.omega, t.root_angle, t.flap_amplitude)
            .validate();
        if let Err(e) = accepted {
            return Err(Error::NoTrim {
                field: "speed".into(),
                message: format!(
                    "no trimmed wingbeat at speed {} m/s: its wingbeat leaves the range of the \
                     wingbeat model ({e}); fly faster (speed)",
                    t.speed
                ),
            });
        }
        let (kin, response) = self.trimmed_kinematics(t);
        let cycle = crate::corrections::analyse(&self.wing, &kin, self.model);
        let v = t.speed;
        // One wing's ρSv² and ρSv³ to both wings' N and W.
        let scale = super::si_scale(self.density, self.bird.wing_area_m2, v);
        let si = |lift: f64, thrust: f64, power: f64| BeatLoads {
            lift: scale.force_n * lift,
            thrust: scale.force_n * thrust,
            power: scale.power_w * power,
        };
        let w = kin.omega;
        // Time in s/v; one period lasts 2π/ω of it, 1/f seconds.
        let seconds = self.semi_span / v;
        let at = |phase: f64| if w > 0.0 { phase / w } else { 0.0 };
        let mut beat = Beat {
            period: 1.0 / self.stroke.frequency_hz,
            weight: self.weight,
            heave_amplitude: response.heave.amplitude() * self.semi_span,
            pitch_amplitude: response.pitch.amplitude(),
            mean: si(cycle.mean.lift, cycle.mean.thrust, cycle.mean.power),
            time: Vec::with_capacity(samples),
            phase: Vec::with_capacity(samples),
            loads: Vec::with_capacity(samples),
            frames: Vec::with_capacity(frames),
            kinematics: kin,
            response,
            cycle,
        };
        for k in 0..samples {
            let phase = 2.0 * PI * k as f64 / samples as f64;
            let l = self.wing.loads(&kin.state_at(at(phase)));
            beat.time.push(at(phase) * seconds);
            beat.phase.push(phase);
            beat.loads.push(si(l.lift, l.thrust, l.power));
        }
        for k in 0..frames {
            let phase = 2.0 * PI * k as f64 / frames as f64;
            beat.frames.push(BeatFrame {
                phase,
                state: kin.state_at(at(phase)),
                heave: response.heave.at(w, at(phase)) * self.semi_span,
            });
        }
        Ok(beat)
    }
}
