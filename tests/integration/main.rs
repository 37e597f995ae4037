//! All integration tests in one binary (one link instead of many).

mod bad_inputs;
mod common;
mod consistency;
mod new_template;
mod resonator_rules;
mod readme;
mod sarif_junit;
mod schema;
mod spec_check;
mod testability;
