//! Rules over paths through a function: definite assignment and reachability
//! (`sema::definite`), and what is never used.

pub mod dead_value;
pub mod missing_return;
pub mod uninitialized_variable;
pub mod unused_function;
pub mod unused_variable;
