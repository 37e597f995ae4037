//! The output-stage flags shared by `simulate` and `eval`: the 8.3 output type and what its form
//! needs (S0; Vref and Kr of a ratiometric output), and the ideal device they describe.

use clap::Args;

use super::simulate::quantity;
use crate::model::text;
use crate::model::{Coefficients, OutputType};
use crate::quantity::Dimension;

/// The output stage of an explicit device (without `--spec`).
#[derive(Debug, Args)]
pub struct OutputStageArgs {
    /// Output type: analog, digital, frequency, ratiometric, whole-angle, incremental-angle, or rate
    /// (an ideal rate output, no output stage) [default: rate].
    #[arg(long)]
    pub output_type: Option<String>,
    /// S0, the nominal scale factor, e.g. "0.1 (deg/s)/V", "0.01 (deg/s)/LSB", "1e-4 deg/LSB".
    #[arg(long)]
    pub scale_factor: Option<String>,
    /// Vref of a ratiometric output, e.g. "5 V".
    #[arg(long)]
    pub reference_voltage: Option<String>,
    /// Kr of a ratiometric output.
    #[arg(long, default_value = "0")]
    pub kr: String,
}

impl OutputStageArgs {
    /// The ideal device of `--output-type` and `--scale-factor`; `interval` is the Δt between
    /// output words of a whole-angle output. The error names the flag.
    pub fn ideal_device(&self, interval: f64) -> Result<Coefficients, String> {
        let si = |flag: &str, t: &str, d: Dimension, u: &str| {
            quantity(flag, t, d, u).map(|q| q.si_difference())
        };
        let vref = match &self.reference_voltage {
            Some(t) => Some(si("reference-voltage", t, Dimension::VOLTAGE, "V")?),
            None => None,
        };
        let kr = si("kr", &self.kr, Dimension::DIMENSIONLESS, "1")?;
        let output_type = self.output_type.as_deref().unwrap_or("rate");
        let output = OutputType::from_name(output_type, vref, kr, interval)
            .map_err(|e| format!("--output-type: {e}"))?;
        let s0 = match (&output, &self.scale_factor) {
            (OutputType::Rate, None) => 1.0,
            (_, Some(t)) => {
                text::scale_factor(&output, t).map_err(|e| format!("--scale-factor: {e}"))?
            }
            (_, None) => {
                return Err(format!(
                    "--scale-factor is required for a {output_type} output"
                ));
            }
        };
        Ok(Coefficients::ideal(output, s0))
    }
}
