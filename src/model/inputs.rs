//! The operating point at which the 8.3 model equation is evaluated, in SI.

/// The vibration levels of the environmentally sensitive drift E (8.3), each a PSD level in
/// (m/s²)²/Hz in its frequency band.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VibrationLevels {
    /// aVR, around a resonance (coning).
    pub resonance: f64,
    /// aVΔF, around the difference frequency.
    pub difference_frequency: f64,
    /// aVD, around the drive frequency.
    pub drive: f64,
    /// aVP, around the pickoff frequency.
    pub pickoff: f64,
    /// aVSR, around a structural resonance.
    pub structural_resonance: f64,
    /// aVOF, around the operating frequency (with a cross-axis rate).
    pub operating_frequency: f64,
    /// aVBB, broadband.
    pub broadband: f64,
}

/// How DRBB·aVBB is scaled before it is added to E (8.3): by √(mission time) in open loop mode, by
/// √(vibration input bandwidth) in whole angle mode.
#[derive(Clone, Debug, PartialEq)]
pub enum BroadbandScaling {
    /// Open loop mode: multiply by √(mission time), the time in s.
    MissionTime(f64),
    /// Whole angle mode: multiply by √(vibration input bandwidth), the bandwidth in Hz.
    Bandwidth(f64),
}

impl BroadbandScaling {
    /// The factor √(time) or √(bandwidth).
    pub fn factor(&self) -> f64 {
        match *self {
            BroadbandScaling::MissionTime(t) => t.sqrt(),
            BroadbandScaling::Bandwidth(b) => b.sqrt(),
        }
    }
}

/// The inputs of one evaluation of the model equation.
#[derive(Clone, Debug, PartialEq)]
pub struct Inputs {
    /// ωIRA, ωXRA, ωYRA: the inertial input rate resolved on the gyro reference axes (rad/s).
    pub omega: [f64; 3],
    /// ΔT, temperature change from the nominal (calibration) temperature (K).
    pub delta_temperature: f64,
    /// ∇T, the temperature gradient along the direction its sensitivity refers to (K/m).
    pub temperature_gradient: f64,
    /// Ṫ, the time rate of change of temperature (K/s).
    pub temperature_rate: f64,
    /// a, the applied acceleration resolved on IRA, XRA, YRA (m/s²).
    pub acceleration: [f64; 3],
    /// The vibration levels.
    pub vibration: VibrationLevels,
    /// How the broadband term is scaled.
    pub broadband_scaling: BroadbandScaling,
    /// Vp, the power supply voltage (V); used by the ratiometric form only.
    pub supply_voltage: Option<f64>,
    /// The pickoff angle (rad); used by the whole-angle bias harmonics only.
    pub pickoff_angle: f64,
    /// DR, the random drift at this instant (rad/s); zero in a deterministic evaluation.
    pub random_drift: f64,
    /// The turn-on bias transient at this instant (rad/s, see
    /// [`super::TurnOnTransient`]); zero once settled.
    pub turn_on_drift: f64,
}

impl Default for Inputs {
    fn default() -> Inputs {
        Inputs {
            omega: [0.0; 3],
            delta_temperature: 0.0,
            temperature_gradient: 0.0,
            temperature_rate: 0.0,
            acceleration: [0.0; 3],
            vibration: VibrationLevels::default(),
            broadband_scaling: BroadbandScaling::MissionTime(0.0),
            supply_voltage: None,
            pickoff_angle: 0.0,
            random_drift: 0.0,
            turn_on_drift: 0.0,
        }
    }
}
