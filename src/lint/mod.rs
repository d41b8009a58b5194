//! The rule engine and every rule, one rule a file under `lint/<domain>/`.

pub mod context;
pub mod diagnostic;
pub mod engine;
pub mod guard;
pub mod limits;
pub mod minimum;
pub mod program;
pub mod registry;
pub mod rule;
pub mod settings;
pub mod suppression;

mod cost;
pub(crate) mod deprecated;
mod extensions;
mod flow;
mod meta;
pub(crate) mod names;
mod numeric;
mod semantic;
mod stages;
mod types;
mod uniformity;

mod syntax_rules;
mod version;

pub use diagnostic::{Diagnostic, Severity};
pub use engine::{check_source, FileReport, Input, Verdict};
pub use meta::oracle_disagreement::{
    cross_check_file, cross_check_program, file_disagrees, program_disagrees, ORACLE_DISAGREEMENT,
};
pub use rule::{Category, Rule};
pub use settings::Settings;
