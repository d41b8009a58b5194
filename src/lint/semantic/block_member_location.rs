use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::interface_layout::block_locations;
use crate::sema::qualifiers::per_vertex_interface;

declare_rule! {
    /// ## What it does
    /// Reports `location` qualifiers on the members of an input or output
    /// block where the specification forbids them:
    /// - a block without a block-level `location` in which some members have
    ///   a `location` and others have none;
    /// - from GLSL 4.50 and ESSL 3.20, any member `location` in a block
    ///   declared as an array (`out Block { … } b[2];`), after the per-vertex
    ///   array of a tessellation or geometry interface is set aside.
    ///
    /// ## Why is this bad?
    /// A member without a `location` takes the location after the previous
    /// member's, so in a block without a block-level `location` a first member
    /// without one has nothing to follow. In an array of blocks each element
    /// needs locations of its own, which a member's single `location` cannot
    /// give. The specification makes both compile-time errors.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 450 core
    /// out Vertex {
    ///     vec4 colour;
    ///     layout(location = 1) vec2 uv;
    /// } vertex;
    /// void main() { vertex.colour = vec4(1.0); vertex.uv = vec2(0.0); gl_Position = vec4(0.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 450 core
    /// layout(location = 0) out Vertex {
    ///     vec4 colour;
    ///     layout(location = 1) vec2 uv;
    /// } vertex;
    /// void main() { vertex.colour = vec4(1.0); vertex.uv = vec2(0.0); gl_Position = vec4(0.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.40 §4.4.1 and ESSL 3.20 §4.4.1 ("If a block has no block-level
    /// location layout qualifier, it is required that either all or none of
    /// its members have a location layout qualifier, or a compile-time error
    /// results"); GLSL 4.50 §4.4.1 ("When a block is declared as an array
    /// where additional locations are needed for each member for each block
    /// array element, it is a compile-time error to specify locations on the
    /// block members"); ESSL 3.20 §4.4.1, §4.4.2; `rules/language.toml`
    /// (`no-member-locations-in-block-arrays`).
    pub static BLOCK_MEMBER_LOCATION = {
        code: "GL0254",
        name: "block-member-location",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let (Some(unit), Some(stage)) = (&context.parse.unit, context.stage) else {
        return;
    };
    let target = crate::lint::names::target(context, &context.enabled_extensions);
    let arrays_checked =
        crate::sema::builtins::builtins().feature("no-member-locations-in-block-arrays", &target);
    for block in block_locations(unit, &context.parse.renames) {
        let with = block.members.iter().find(|m| m.location.is_some());
        let Some(with) = with else { continue };
        let per_vertex = per_vertex_interface(stage, !block.output, block.output, block.patch);
        let dimensions = block.dimensions.saturating_sub(usize::from(per_vertex));
        if arrays_checked && dimensions > 0 {
            let at = with.location.unwrap_or(with.span);
            out.push(
                Diagnostic::new(
                    &BLOCK_MEMBER_LOCATION,
                    at,
                    format!(
                        "`location` on the member `{}` of the block `{}`, which is declared as an array",
                        with.name, block.name
                    ),
                )
                .label(block.name_span, format!("`{}` is declared as an array of blocks", block.name))
                .note("each element of an array of blocks needs locations of its own, so only the block may have a `location`")
                .help("remove the members' `location`s and put one `location` on the block"),
            );
            continue;
        }
        if block.block_location.is_some() {
            continue;
        }
        if let Some(without) = block.members.iter().find(|m| m.location.is_none()) {
            out.push(
                Diagnostic::new(
                    &BLOCK_MEMBER_LOCATION,
                    without.span,
                    format!(
                        "the member `{}` of the block `{}` has no `location`, but `{}` has one",
                        without.name, block.name, with.name
                    ),
                )
                .label(with.location.unwrap_or(with.span), format!("`{}` has a `location`", with.name))
                .note("a block without a block-level `location` gives either every member a `location` or none")
                .help(format!(
                    "give `{}` a `location` too, or put one `location` on the block",
                    without.name
                )),
            );
        }
    }
}
