//! fuzzylite's FLL and MATLAB's FIS text formats for the general [`Engine`](crate::engine::Engine)
//! (feature `alloc`).
//!
//! * [`fll`]: `from_fll` / `to_fll` (fuzzylite 8's FuzzyLite Language);
//! * [`fis`]: `from_fis` / `to_fis` (MATLAB Fuzzy Logic Toolbox `.fis`, Sugeno systems);
//! * [`rule_text`]: fuzzylite's rule syntax (`if ... then ... with w`);
//! * [`number`]: numbers as both formats read and write them (shortest round trip).
//!
//! Errors are [`EngineError`](crate::engine::EngineError)s naming the 1-based line and what
//! was expected there. Writing an engine and reading it back gives the same engine, so
//! the outputs of the round trip are bit-identical. docs/fuzzy_engines.md lists where
//! fuzzylite and MATLAB differ and what the FIS importer does about each.

pub mod fis;
mod fis_write;
pub mod fll;
mod fll_write;
pub mod number;
pub mod rule_text;

pub use fis::from_fis;
pub use fis_write::to_fis;
pub use fll::from_fll;
pub use fll_write::to_fll;
