//! Annex B resonator physics of IEEE Std 1431-2004 at three fidelities.
//!
//! - [`analytic`]: the closed forms of Annex B (B.1, B.5, B.13–B.15, B.19–B.26, free decay).
//! - [`averaged`]: the slow-variable equations by the method of averaging ([`envelope`]).
//! - [`full`]: the second-order oscillator through every carrier cycle (exponential integrator).
//!
//! [`mechanization`] holds the open-loop, force-rebalance and whole-angle loops, [`scenes`] the
//! scenes that pick a fidelity from each one's error estimate, and [`products`] the resonator
//! quantities a specification's checks use. The resonator a specification states is read by
//! `device::resonator`, so this module knows nothing of documents.

pub mod analytic;
pub mod averaged;
pub mod envelope;
pub mod fidelity;
pub mod full;
pub mod mechanization;
pub mod parameters;
pub mod plant;
pub mod products;
pub mod scenes;
pub mod stimulus;

pub use parameters::{ParameterError, Resonator};
