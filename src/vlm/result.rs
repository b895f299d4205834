//! What a run gives: loads at an instant or over a cycle, their time
//! histories, and the result record.

use super::error::check;
use super::mesh::Planform;
use super::VlmError;
use serde::{Deserialize, Serialize};

/// Loads on the right wing at one instant, or their cycle mean.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct VlmLoads {
    /// Force along +z of C [ρSv²].
    pub lift: f64,
    /// Force along −x of C, positive forward [ρSv²].
    pub thrust: f64,
    /// Force along +y of C [ρSv²].
    pub side_force: f64,
    /// Rate of work done by the wing on the air, −Σ F·V_body [ρSv³].
    pub power: f64,
    /// Moment about the x axis of C through the root, positive right wing
    /// up [ρSv²s].
    pub roll_moment: f64,
    /// Moment about the y axis through the root, positive nose up [ρSv²s].
    pub pitch_moment: f64,
    /// Moment about the z axis through the root [ρSv²s].
    pub yaw_moment: f64,
}

impl VlmLoads {
    pub(super) fn add_scaled(&mut self, o: &VlmLoads, s: f64) {
        self.lift += s * o.lift;
        self.thrust += s * o.thrust;
        self.side_force += s * o.side_force;
        self.power += s * o.power;
        self.roll_moment += s * o.roll_moment;
        self.pitch_moment += s * o.pitch_moment;
        self.yaw_moment += s * o.yaw_moment;
    }

    /// Power minus thrust [ρSv³]: in a periodic state, the mean of this is
    /// the energy left in the wake per unit time (the induced drag).
    pub fn power_minus_thrust(&self) -> f64 {
        self.power - self.thrust
    }

    pub(super) fn finite(&self, t: f64) -> Result<(), VlmError> {
        let v = [
            self.lift,
            self.thrust,
            self.side_force,
            self.power,
            self.roll_moment,
            self.pitch_moment,
            self.yaw_moment,
        ];
        check(&v, t)
    }
}

/// Time histories of the right wing's loads, one sample per step.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct VlmHistory {
    /// Time of each sample [s/v].
    pub t: Vec<f64>,
    /// Lift [ρSv²].
    pub lift: Vec<f64>,
    /// Thrust, positive forward [ρSv²].
    pub thrust: Vec<f64>,
    /// Side force [ρSv²].
    pub side_force: Vec<f64>,
    /// Power done on the air [ρSv³].
    pub power: Vec<f64>,
    /// Roll moment about the root [ρSv²s].
    pub roll_moment: Vec<f64>,
    /// Pitch moment about the root [ρSv²s].
    pub pitch_moment: Vec<f64>,
    /// Yaw moment about the root [ρSv²s].
    pub yaw_moment: Vec<f64>,
}

impl VlmHistory {
    pub(super) fn push(&mut self, t: f64, l: &VlmLoads) {
        self.t.push(t);
        self.lift.push(l.lift);
        self.thrust.push(l.thrust);
        self.side_force.push(l.side_force);
        self.power.push(l.power);
        self.roll_moment.push(l.roll_moment);
        self.pitch_moment.push(l.pitch_moment);
        self.yaw_moment.push(l.yaw_moment);
    }

    /// The loads of sample `k`, if it exists.
    pub fn sample(&self, k: usize) -> Option<VlmLoads> {
        Some(VlmLoads {
            lift: *self.lift.get(k)?,
            thrust: *self.thrust.get(k)?,
            side_force: *self.side_force.get(k)?,
            power: *self.power.get(k)?,
            roll_moment: *self.roll_moment.get(k)?,
            pitch_moment: *self.pitch_moment.get(k)?,
            yaw_moment: *self.yaw_moment.get(k)?,
        })
    }
}

/// Output of [`solve`](super::solve).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VlmResult {
    /// Loads at every step (one sample at t = 0 when steady).
    pub history: VlmHistory,
    /// Means over the last full cycle (the single sample when steady).
    pub mean: VlmLoads,
    /// Start and end of the averaging window [s/v].
    pub window: (f64, f64),
    /// Steady runs only: induced drag of the right wing from the Trefftz
    /// plane (flat semi-infinite wake) [ρSv²].
    pub trefftz_drag: Option<f64>,
    /// Exact geometry with the far-wake treecode (`far_wake_theta` > 0):
    /// the largest, over the steps and the collocation, lead and side
    /// points, of the a-priori bound on the error of the wake-induced
    /// velocity that the treecode's multipoles make [v]; None when the
    /// whole wake was summed directly.
    #[serde(default)]
    pub far_wake_error_bound: Option<f64>,
    /// With `wake_energy` (unsteady runs): the kinetic energy of the flow
    /// gained over the last cycle divided by its period, the right wing's
    /// half [ρSv³]. Energy conservation makes it equal mean power − mean
    /// thrust.
    pub wake_energy_rate: Option<f64>,
    /// Mid-span stations of the spanwise strips [s].
    pub strip_y: Vec<f64>,
    /// Bound circulation of each strip (its trailing-edge ring) at the last
    /// step [vs].
    pub strip_circulation: Vec<f64>,
}

pub(super) fn strips(pf: &Planform, gam: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let ns = pf.ns;
    let y = (0..ns).map(|j| 0.5 * (pf.y[j] + pf.y[j + 1])).collect();
    (y, gam[(pf.nc - 1) * ns..].to_vec())
}
