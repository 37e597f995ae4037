//! All integration tests in one binary (one link instead of many).

mod common;
mod device;
mod new_template;
mod schema;
mod spec_check;
