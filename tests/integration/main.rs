//! All integration tests in one binary (one link instead of many).

mod common;
mod consistency;
mod new_template;
mod resonator_rules;
mod schema;
mod spec_check;
mod testability;
