//! The semantic layer: the version and extension tables (loaded from `rules/`),
//! the shader's resolved version, and the preprocessor registry built from them.

pub mod builtins;
pub mod calls;
pub mod consteval;
pub mod dead;
pub mod definite;
pub mod effects;
pub mod emits;
pub mod ids;
pub mod implicit_arrays;
pub mod interface_layout;
pub mod memory;
pub mod numeric;
pub mod overloads;
pub mod placement;
pub mod qualifiers;
pub mod registry;
pub mod resolve;
pub mod suggest;
pub mod tables;
pub mod typecheck;
pub mod types;
pub mod version;
