//! Quantities and units: the typed values that fill the blanks of IEEE 1431-2004.
//!
//! A closed, hand-written unit table (`table`) with a small expression grammar (`expr`) covers every
//! unit the standard's blanks use — angular rates, scale factors per V, Hz or LSB, ppm and %, noise
//! coefficients per √h and √Hz, sensitivities per g, per °C and per (m/s²)²/Hz, temperatures, times,
//! electrical, mechanical and environmental units — with dimensions whose exponents may be half
//! (`dimension`); `print` and `eval` spell and compute a parsed expression. Values keep the writer's number text and unit for output and compute in SI
//! (`number`, `value`); ranges, nominal ± tolerance and statistic qualifiers parse from compact text
//! or from parts (`range`, `tolerance`, `statistic`). Errors say what was found and what was expected,
//! with a did-you-mean (`error`, `crate::suggest`).

mod dimension;
mod error;
mod eval;
mod expr;
mod number;
mod print;
mod range;
mod statistic;
mod table;
mod tolerance;
mod unit;
mod value;

pub use dimension::Dimension;
pub use error::{QuantityError, UnitError};
pub use number::{Number, format_shortest, format_sig};
pub use range::Range;
pub use statistic::Statistic;
pub(crate) use table::CELSIUS_OFFSET;
pub use table::{EARTH_RATE, STANDARD_GRAVITY};
pub use tolerance::Tolerance;
pub use unit::Unit;
pub use value::Quantity;
