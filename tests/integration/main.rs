//! All integration tests in one binary (one link instead of many).

mod common;
mod new_template;
mod render;
mod schema;
mod spec_check;
