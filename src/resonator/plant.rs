//! The resonator as the loops see it: something that advances under a held force phasor and whose
//! pickoffs demodulate to the envelope Z (Annex B, B.5: cx, sx, cy, sy).

use super::envelope::CVec2;

/// A resonator model at one fidelity, advanced one loop interval at a time.
pub trait Plant {
    /// Advances from the current time by `dt` (s) with the force phasor F held (nominal reference
    /// frame: f = Re(F·e^{iωr·t})).
    fn advance(&mut self, dt: f64, force: &CVec2);
    /// The demodulated envelope Z = (cx − i·sx, cy − i·sy) at the current time, nominal frame.
    fn envelope(&self) -> CVec2;
    /// The current time, s.
    fn time(&self) -> f64;
    /// How many integration steps the model has taken.
    fn steps(&self) -> u64;
}
