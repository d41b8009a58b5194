//! Semantic rules beyond names: declarations, statements and entry points.

pub mod array_of_arrays;
pub mod block_not_available;
pub mod bool_interface;
pub mod discard_outside_fragment;
pub mod fragment_output_mix;
pub mod function_redeclaration;
pub mod invalid_layout_qualifier;
pub mod invalid_invariant;
pub mod invalid_vertex_input;
pub mod jump_outside_loop;
pub mod late_redeclaration;
pub mod local_function_declaration;
pub mod local_storage_qualifier;
pub mod location_aliasing;
pub mod main_signature;
pub mod missing_default_precision;
pub mod missing_sampler_precision;
pub mod opaque_storage;
mod order;
mod precision;
pub mod qualifier_not_available;
pub mod recursion;
pub mod redefinition;
pub mod unsized_array;
pub mod used_before_layout;
