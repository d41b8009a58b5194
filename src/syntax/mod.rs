//! The syntax layer: source files, stage detection, the directive scan, and the
//! glsl-lang preprocess and parse. It knows nothing of rules, and never fails:
//! it returns a tree (when it could build one) and syntax errors as data.

pub mod descent;
pub mod directives;
pub mod expansion;
pub mod extension_syntax;
pub mod includes;
pub mod keywords;
pub mod macros;
pub mod parse;
mod replay;
pub mod source;
pub mod stage;

pub use glsl_lang::ast;
pub use source::{LineCol, SourceFile, SourceMap, Span};
pub use stage::Stage;
