//! cvgspec: IEEE Std 1431-2004 (Coriolis vibratory gyros) made executable.
//!
//! The standard is data (`standard`), the writer's specification is bound to it (`spec`), and
//! everything the tool produces is derived from those two. See ARCHITECTURE.md for the module map.

pub mod analysis;
pub mod check;
pub mod cli;
pub mod data;
pub mod device;
pub mod diagnostic;
pub mod export;
pub mod model;
pub mod output;
pub mod quantity;
pub mod render;
pub mod report;
pub mod resonator;
pub mod schema;
pub mod sim;
pub mod spec;
pub mod standard;
pub mod suggest;
pub mod template;
pub mod trace;
