//! All integration tests in one binary (one link instead of many).

mod bad_corpus;
mod bad_inputs;
mod common;
mod consistency;
mod device;
mod new_template;
mod readme;
mod render;
mod resonator_rules;
mod sarif_junit;
mod schema;
mod simulate_bench;
mod simulate_bench_bias;
mod simulate_bench_rate_limits;
mod simulate_bench_sensitivity;
mod spec_check;
mod testability;
