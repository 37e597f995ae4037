//! cvgspec: IEEE Std 1431-2004 (Coriolis vibratory gyros) made executable.
//!
//! The standard is data (`standard`), the writer's specification is typed (`spec`), and everything the
//! tool produces is derived from those two. See ARCHITECTURE.md for the module map.

pub mod cli;
pub mod quantity;
pub mod resonator;
