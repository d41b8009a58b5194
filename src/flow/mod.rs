//! The flow layer: analyses over the control flow of each function. It sits
//! between `sema` and `lint`, produces data and emits no diagnostics; the
//! rules under `lint/uniformity/` turn its findings into diagnostics.

pub mod tables;
pub mod uniformity;
