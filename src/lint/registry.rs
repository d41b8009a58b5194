//! Every registered rule, in code order. A rule is registered here once it works
//! on its fixtures.

use super::cost::{
    costly_divergence::COSTLY_DIVERGENCE, divergent_loop_exit::DIVERGENT_LOOP_EXIT,
    nested_divergence::NESTED_DIVERGENCE,
};
use super::deprecated::{
    deprecated_builtin::DEPRECATED_BUILTIN, legacy_geometry_extension::LEGACY_GEOMETRY_EXTENSION,
};
use super::extensions::{
    extension_all_behavior::EXTENSION_ALL_BEHAVIOR, extension_warn_use::EXTENSION_WARN_USE,
    invalid_extension_behavior::INVALID_EXTENSION_BEHAVIOR,
    misplaced_extension::MISPLACED_EXTENSION, needless_extension::NEEDLESS_EXTENSION,
    unknown_extension::UNKNOWN_EXTENSION, unknown_extension_required::UNKNOWN_EXTENSION_REQUIRED,
};
use super::flow::{
    dead_value::DEAD_VALUE, missing_return::MISSING_RETURN,
    uninitialized_variable::UNINITIALIZED_VARIABLE, unused_function::UNUSED_FUNCTION,
    unused_variable::UNUSED_VARIABLE,
};
use super::meta::{
    internal_error::INTERNAL_ERROR, oracle_disagreement::ORACLE_DISAGREEMENT,
    unknown_stage::UNKNOWN_STAGE, unused_suppression::UNUSED_SUPPRESSION,
};
use super::names::{
    undeclared_function::UNDECLARED_FUNCTION, undeclared_identifier::UNDECLARED_IDENTIFIER,
};
use super::program::{
    builtin_varying_not_written::BUILTIN_VARYING_NOT_WRITTEN,
    conflicting_global::CONFLICTING_GLOBAL,
    duplicate_function::DUPLICATE_FUNCTION,
    incompatible_versions::INCOMPATIBLE_VERSIONS,
    interface_type_mismatch::INTERFACE_TYPE_MISMATCH,
    interpolation_mismatch::INTERPOLATION_MISMATCH,
    loop_beyond_scene_lights::LOOP_BEYOND_SCENE_LIGHTS,
    main_per_stage::MAIN_PER_STAGE,
    missing_vertex_stage::MISSING_VERTEX_STAGE,
    position_required::{POSITION_REQUIRED, POSITION_UNDEFINED},
    tess_control_without_evaluation::TESS_CONTROL_WITHOUT_EVALUATION,
    undefined_function::UNDEFINED_FUNCTION,
    unlinkable_shader::UNLINKABLE_SHADER,
    unmatched_input::UNMATCHED_INPUT,
    unprovided_by_host::UNPROVIDED_BY_HOST,
    unused_input::UNUSED_INPUT,
    unused_library_function::UNUSED_LIBRARY_FUNCTION,
    unused_output::UNUSED_OUTPUT,
    unused_uniform::UNUSED_UNIFORM,
};
use super::rule::Rule;
use super::semantic::{
    block_not_available::BLOCK_NOT_AVAILABLE, bool_interface::BOOL_INTERFACE,
    discard_outside_fragment::DISCARD_OUTSIDE_FRAGMENT, fragment_output_mix::FRAGMENT_OUTPUT_MIX,
    function_redeclaration::FUNCTION_REDECLARATION,
    invalid_layout_qualifier::INVALID_LAYOUT_QUALIFIER, jump_outside_loop::JUMP_OUTSIDE_LOOP,
    late_redeclaration::LATE_REDECLARATION, location_aliasing::LOCATION_ALIASING,
    main_signature::MAIN_SIGNATURE, missing_default_precision::MISSING_DEFAULT_PRECISION,
    missing_sampler_precision::MISSING_SAMPLER_PRECISION,
    qualifier_not_available::QUALIFIER_NOT_AVAILABLE, recursion::RECURSION,
    redefinition::REDEFINITION, unsized_array::UNSIZED_ARRAY,
    used_before_layout::USED_BEFORE_LAYOUT,
};
use super::stages::{
    barrier_placement::BARRIER_PLACEMENT, beyond_minimum_limit::BEYOND_MINIMUM_LIMIT,
    conflicting_stage_layout::CONFLICTING_STAGE_LAYOUT,
    early_tests_frag_depth::EARLY_TESTS_FRAG_DEPTH, emit_count::TOO_MANY_VERTICES,
    frag_depth_some_paths::FRAG_DEPTH_SOME_PATHS, interface_array_size::INTERFACE_ARRAY_SIZE,
    missing_stage_layout::MISSING_STAGE_LAYOUT, output_after_emit::OUTPUT_AFTER_EMIT,
    position_not_written::POSITION_NOT_WRITTEN, tcs_output_index::TCS_OUTPUT_INDEX,
    tess_coord_z::TESS_COORD_Z, tess_level_every_invocation::TESS_LEVEL_EVERY_INVOCATION,
};
use super::syntax_rules::{
    byte_order_mark::BYTE_ORDER_MARK, include_cycle::INCLUDE_CYCLE,
    include_not_found::INCLUDE_NOT_FOUND, include_outside_roots::INCLUDE_OUTSIDE_ROOTS,
    invalid_encoding::INVALID_ENCODING, preprocessor_error::PREPROCESSOR_ERROR,
    syntax_error::SYNTAX_ERROR,
};
use super::types::{
    argument_storage::ARGUMENT_STORAGE, constant_argument::CONSTANT_ARGUMENT,
    index_out_of_range::INDEX_OUT_OF_RANGE, invalid_array_size::INVALID_ARRAY_SIZE,
    invalid_member::INVALID_MEMBER, invalid_operands::INVALID_OPERANDS,
    invalid_switch::INVALID_SWITCH, lossy_conversion::LOSSY_CONVERSION,
    no_matching_overload::NO_MATCHING_OVERLOAD, non_constant_initializer::NON_CONSTANT_INITIALIZER,
    read_only_assignment::READ_ONLY_ASSIGNMENT, type_mismatch::TYPE_MISMATCH,
};
use super::uniformity::{
    divergent_emit::DIVERGENT_EMIT, divergent_patch_write::DIVERGENT_PATCH_WRITE,
    non_uniform_barrier::NON_UNIFORM_BARRIER, non_uniform_derivative::NON_UNIFORM_DERIVATIVE,
    non_uniform_texture::NON_UNIFORM_TEXTURE,
};
use super::version::{
    invalid_profile::INVALID_PROFILE, minimum_version::MINIMUM_VERSION,
    missing_version::MISSING_VERSION, repeated_version::REPEATED_VERSION,
    unknown_version::UNKNOWN_VERSION, version_not_first::VERSION_NOT_FIRST,
};

pub static RULES: &[&Rule] = &[
    &SYNTAX_ERROR,
    &INVALID_ENCODING,
    &BYTE_ORDER_MARK,
    &PREPROCESSOR_ERROR,
    &INCLUDE_NOT_FOUND,
    &INCLUDE_OUTSIDE_ROOTS,
    &INCLUDE_CYCLE,
    &MISSING_VERSION,
    &VERSION_NOT_FIRST,
    &UNKNOWN_VERSION,
    &INVALID_PROFILE,
    &REPEATED_VERSION,
    &MINIMUM_VERSION,
    &UNKNOWN_EXTENSION,
    &UNKNOWN_EXTENSION_REQUIRED,
    &MISPLACED_EXTENSION,
    &INVALID_EXTENSION_BEHAVIOR,
    &EXTENSION_ALL_BEHAVIOR,
    &NEEDLESS_EXTENSION,
    &EXTENSION_WARN_USE,
    &UNDECLARED_IDENTIFIER,
    &UNDECLARED_FUNCTION,
    &REDEFINITION,
    &FUNCTION_REDECLARATION,
    &BLOCK_NOT_AVAILABLE,
    &FRAGMENT_OUTPUT_MIX,
    &MISSING_STAGE_LAYOUT,
    &CONFLICTING_STAGE_LAYOUT,
    &BARRIER_PLACEMENT,
    &TOO_MANY_VERTICES,
    &TESS_COORD_Z,
    &POSITION_NOT_WRITTEN,
    &TCS_OUTPUT_INDEX,
    &INTERFACE_ARRAY_SIZE,
    &FRAG_DEPTH_SOME_PATHS,
    &EARLY_TESTS_FRAG_DEPTH,
    &OUTPUT_AFTER_EMIT,
    &TESS_LEVEL_EVERY_INVOCATION,
    &BEYOND_MINIMUM_LIMIT,
    &NON_UNIFORM_BARRIER,
    &NON_UNIFORM_DERIVATIVE,
    &NON_UNIFORM_TEXTURE,
    &DIVERGENT_EMIT,
    &DIVERGENT_PATCH_WRITE,
    &COSTLY_DIVERGENCE,
    &NESTED_DIVERGENCE,
    &DIVERGENT_LOOP_EXIT,
    &DISCARD_OUTSIDE_FRAGMENT,
    &MAIN_SIGNATURE,
    &BOOL_INTERFACE,
    &MISSING_DEFAULT_PRECISION,
    &JUMP_OUTSIDE_LOOP,
    &QUALIFIER_NOT_AVAILABLE,
    &TYPE_MISMATCH,
    &INVALID_OPERANDS,
    &INVALID_MEMBER,
    &INDEX_OUT_OF_RANGE,
    &INVALID_ARRAY_SIZE,
    &NO_MATCHING_OVERLOAD,
    &RECURSION,
    &READ_ONLY_ASSIGNMENT,
    &INVALID_SWITCH,
    &MISSING_SAMPLER_PRECISION,
    &NON_CONSTANT_INITIALIZER,
    &INVALID_LAYOUT_QUALIFIER,
    &LOCATION_ALIASING,
    &UNSIZED_ARRAY,
    &CONSTANT_ARGUMENT,
    &ARGUMENT_STORAGE,
    &USED_BEFORE_LAYOUT,
    &LATE_REDECLARATION,
    &UNINITIALIZED_VARIABLE,
    &MISSING_RETURN,
    &UNUSED_VARIABLE,
    &UNUSED_FUNCTION,
    &DEAD_VALUE,
    &LOSSY_CONVERSION,
    &DEPRECATED_BUILTIN,
    &LEGACY_GEOMETRY_EXTENSION,
    &UNLINKABLE_SHADER,
    &MAIN_PER_STAGE,
    &UNDEFINED_FUNCTION,
    &DUPLICATE_FUNCTION,
    &CONFLICTING_GLOBAL,
    &UNMATCHED_INPUT,
    &INTERFACE_TYPE_MISMATCH,
    &UNUSED_OUTPUT,
    &INCOMPATIBLE_VERSIONS,
    &MISSING_VERTEX_STAGE,
    &TESS_CONTROL_WITHOUT_EVALUATION,
    &POSITION_REQUIRED,
    &POSITION_UNDEFINED,
    &UNUSED_UNIFORM,
    &UNUSED_INPUT,
    &UNPROVIDED_BY_HOST,
    &UNUSED_LIBRARY_FUNCTION,
    &INTERPOLATION_MISMATCH,
    &BUILTIN_VARYING_NOT_WRITTEN,
    &LOOP_BEYOND_SCENE_LIGHTS,
    &ORACLE_DISAGREEMENT,
    &UNUSED_SUPPRESSION,
    &UNKNOWN_STAGE,
    &INTERNAL_ERROR,
];

/// A rule by code, name, or an old code that redirects to it.
pub fn find(key: &str) -> Option<&'static Rule> {
    RULES
        .iter()
        .copied()
        .find(|r| r.code.eq_ignore_ascii_case(key) || r.name == key)
}
