//! The export `wingbeat`: one standard wingbeat of the right wing, its
//! exact cycle means and histories (dimensionless, as the paper).

use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use super::wing::WingLoadsOutput;
use super::{from_js, js_err, to_js, whole_number};
use crate::lifting_line::Wing;
use crate::wingbeat::Kinematics;

#[wasm_bindgen(typescript_custom_section)]
const TS_WINGBEAT: &str = r#"
/** One standard wingbeat (dimensionless; angles in radians): ϕ = ϕ̄ + Φ cos ωt, α_g1 = ᾱ_g1 − κϕ', λ = λ̄ + Λ cos(ωt + ψ). */
export interface WingbeatInput {
  /** Aspect ratio A of the pair of wings [-]; 0.5 to 100. Required. */
  aspectRatio: number;
  /** Dimensionless flapping frequency ω = 2πfs/v [-] (not the wingbeat frequency f in Hz); 0 to 50. Required. */
  omega: number;
  /** Flap amplitude Φ [rad]. Required. */
  flapAmplitude: number;
  /** Twist ratio κ: 0 rigid, 1 cancels the flapping α1 [-]; −1 to 0.99 (as the bird-level wingbeat). Default 0. */
  twistRatio?: number;
  /** Mean root twist ᾱ_g0 [rad]. Default 0. */
  meanRootTwist?: number;
  /** Body pitch τ, positive nose up, with the flap axis pitched with the body (PteraSoftware's angle of attack) [rad]; −π/2 to π/2. Default 0. In the closed form it adds to the root twist (α0 = α_g0 + τ − h'); in exact geometry it also tilts the flap axis. */
  meanPitch?: number;
  /** Mean twist gradient ᾱ_g1 [rad per semi-span]. Default 0. */
  meanTwistGradient?: number;
  /** Mean flap angle ϕ̄, positive tip down [rad]. Default 0. */
  meanFlapAngle?: number;
  /** Mean sweep λ̄, positive aft [rad]. Default 0. */
  meanSweep?: number;
  /** Sweep amplitude Λ [rad]. Default 0. */
  sweepAmplitude?: number;
  /** Sweep phase ψ relative to the flap [rad]. Default 0. */
  sweepPhase?: number;
  /** Samples of the time history over one cycle; 2 to 10000. Default 64. */
  samples?: number;
  /** The aerodynamic model of the cycle means (the time history is the quasi-steady instantaneous one, on the corrected wing for "corrected"); default "paper". */
  model?: AeroModel;
}

/** Loads over one wingbeat, sampled at t_k = k·(2π/ω)/samples. */
export interface WingbeatHistory {
  /** Time [s/v]. */
  t: number[];
  /** Lift of the right wing [ρSv²]. */
  lift: number[];
  /** Thrust of the right wing [ρSv²]. */
  thrust: number[];
  /** Power of the right wing [ρSv³]. */
  power: number[];
  /** Induced drag of the right wing [ρSv²]. */
  inducedDrag: number[];
}

/** Cycle means and histories of one wingbeat. */
export interface WingbeatResult {
  /** Exact cycle means (alpha0, alpha1 are the mean angles). */
  mean: WingLoads;
  /** η = (⟨T⟩ − T_glide)/⟨P⟩, T_glide the thrust of the same wing at the same mean lift without flapping [-]; null if no power is spent. */
  efficiency: number | null;
  /** Historical efficiency ⟨T⟩/⟨P⟩ [-]; null if no power is spent. */
  efficiencyClassic: number | null;
  /** Largest section |c_l| over span and cycle [-]. */
  maxSectionLift: number;
  /** Time histories. */
  history: WingbeatHistory;
  /** Where the wingbeat leaves the model's validity region. */
  warnings: string[];
}
"#;

#[derive(Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub(super) struct WingbeatInput {
    aspect_ratio: f64,
    omega: f64,
    flap_amplitude: f64,
    #[serde(default)]
    twist_ratio: f64,
    #[serde(default)]
    mean_root_twist: f64,
    #[serde(default)]
    mean_pitch: f64,
    #[serde(default)]
    mean_twist_gradient: f64,
    #[serde(default)]
    mean_flap_angle: f64,
    #[serde(default)]
    mean_sweep: f64,
    #[serde(default)]
    sweep_amplitude: f64,
    #[serde(default)]
    sweep_phase: f64,
    samples: Option<f64>,
    #[serde(default)]
    model: super::bird::ModelInput,
}

impl WingbeatInput {
    /// The validated wing (of the model), wingbeat and its kinematics (at
    /// `meanPitch`).
    pub(super) fn core(&self) -> Result<(Wing, crate::wingbeat::Wingbeat, Kinematics), JsError> {
        let wing = crate::corrections::wing(self.aspect_ratio, self.model()).map_err(js_err)?;
        let beat = crate::wingbeat::Wingbeat {
            omega: self.omega,
            flap_amplitude: self.flap_amplitude,
            twist_ratio: self.twist_ratio,
            mean_root_twist: self.mean_root_twist,
            mean_twist_gradient: self.mean_twist_gradient,
            mean_flap_angle: self.mean_flap_angle,
            mean_sweep: self.mean_sweep,
            sweep_amplitude: self.sweep_amplitude,
            sweep_phase: self.sweep_phase,
        };
        beat.validate().map_err(js_err)?;
        let pitch = crate::spec::MEAN_PITCH
            .check(self.mean_pitch)
            .map_err(js_err)?;
        Ok((wing, beat, beat.kinematics_pitched(pitch)))
    }

    /// The aerodynamic model.
    pub(super) fn model(&self) -> crate::corrections::Model {
        self.model.into()
    }
}

#[derive(Debug, Serialize)]
#[serde(rename_all = "camelCase")]
struct HistoryOutput {
    t: Vec<f64>,
    lift: Vec<f64>,
    thrust: Vec<f64>,
    power: Vec<f64>,
    induced_drag: Vec<f64>,
}

#[derive(Debug, Serialize)]
#[serde(rename_all = "camelCase")]
struct WingbeatOutput {
    mean: WingLoadsOutput,
    efficiency: Option<f64>,
    efficiency_classic: Option<f64>,
    max_section_lift: f64,
    history: HistoryOutput,
    warnings: Vec<String>,
}

/// Cycle means, efficiency and time histories of one standard wingbeat.
#[wasm_bindgen(unchecked_return_type = "WingbeatResult")]
pub fn wingbeat(
    #[wasm_bindgen(unchecked_param_type = "WingbeatInput")] input: JsValue,
) -> Result<JsValue, JsError> {
    let i: WingbeatInput = from_js("wingbeat(input)", input)?;
    let samples = whole_number("samples", i.samples.unwrap_or(64.0), 2.0, 10000.0)?;
    let (wing, _, kin) = i.core()?;
    let c = crate::corrections::analyse(&wing, &kin, i.model());
    let h = crate::wingbeat::history(&wing, &kin, samples);
    let warnings = crate::wingbeat::validity_warnings(&wing, &kin, &c).texts();
    to_js(&WingbeatOutput {
        mean: WingLoadsOutput::new(c.mean_alpha.0, c.mean_alpha.1, &c.mean, warnings.clone()),
        efficiency: c.efficiency,
        efficiency_classic: c.efficiency_classic,
        max_section_lift: c.max_section_lift,
        history: HistoryOutput {
            t: h.t,
            lift: h.loads.lift,
            thrust: h.loads.thrust,
            power: h.loads.power,
            induced_drag: h.loads.induced_drag,
        },
        warnings,
    })
}
