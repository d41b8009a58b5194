use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::interface_layout::Problem;

declare_rule! {
    /// ## What it does
    /// Reports a `component` layout qualifier that the specification forbids:
    /// - without a `location` on the same declaration (or its block);
    /// - on a matrix, a structure, or an array of either;
    /// - on a `dvec3` or `dvec4`, which can only start at component 0 of a
    ///   location and so take no `component`;
    /// - at component 1 or 3 for a `double` or `dvec2`, which take two
    ///   components each;
    /// - where the value would run past component 3 of its location
    ///   (`layout(location = 0, component = 2) out vec3 v;`).
    ///
    /// Component aliasing between declarations is `location-aliasing`'s.
    ///
    /// ## Why is this bad?
    /// A location holds four 32-bit components. The specification makes each
    /// of these a compile-time error: the value cannot be placed where the
    /// qualifier asks.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 440 core
    /// layout(location = 0, component = 2) out vec3 normal;
    /// void main() { normal = vec3(0.0); gl_Position = vec4(0.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 440 core
    /// layout(location = 0, component = 1) out vec3 normal;
    /// void main() { normal = vec3(0.0); gl_Position = vec4(0.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.4.1 "Input Layout Qualifiers" ("It is a compile-time error
    /// to use component without also specifying the location qualifier", "if
    /// this sequence of components gets larger than 3", "A dvec3 or dvec4 can
    /// only be declared without specifying a component", "to apply the
    /// component qualifier to a matrix, a structure, a block, or an array
    /// containing any of these", "to use component 1 or 3 as the beginning of
    /// a double or dvec2"); §4.4.2 "Output Layout Qualifiers";
    /// GL_ARB_enhanced_layouts.
    pub static INVALID_COMPONENT = {
        code: "GL0243",
        name: "invalid-component",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let renames = &context.parse.renames;
    for finding in context
        .interface_layout()
        .iter()
        .filter(|f| f.is_component())
    {
        let subject = finding
            .name
            .as_deref()
            .map(|n| format!("`{}`", renames.original(n)))
            .unwrap_or_else(|| "the value".to_owned());
        let (message, note, help) = match &finding.problem {
            Problem::ComponentWithoutLocation => (
                format!("`component` without `location` on {subject}"),
                "a component is a part of a location, so `component` needs `location` on the same declaration".to_owned(),
                "add `location = N` to the same `layout`".to_owned(),
            ),
            Problem::ComponentOnAggregate { matrix } => (
                format!(
                    "`component` on {subject}, {}",
                    if *matrix { "a matrix" } else { "a structure" }
                ),
                "only scalars, vectors and arrays of them can start at a component".to_owned(),
                "remove `component`, or split the value into vectors".to_owned(),
            ),
            Problem::ComponentOnWideDouble => (
                format!("`component` on {subject}, a `dvec3` or `dvec4`"),
                "a `dvec3` or `dvec4` fills the first location whole, so it takes no `component`".to_owned(),
                "remove `component`".to_owned(),
            ),
            Problem::OddDoubleComponent { component } => (
                format!("{subject} is double-precision and starts at component {component}"),
                "a `double` takes two components, so a `double` or `dvec2` starts at component 0 or 2".to_owned(),
                "use `component = 0` or `component = 2`".to_owned(),
            ),
            Problem::ComponentOverflow { component, last } => (
                format!("{subject} runs past component 3 of its location"),
                format!("starting at component {component}, it takes components {component} to {last}, and a location has components 0 to 3"),
                "start it at a lower component, or give it a location of its own".to_owned(),
            ),
            _ => continue,
        };
        out.push(
            Diagnostic::new(&INVALID_COMPONENT, finding.span, message)
                .note(note)
                .help(help),
        );
    }
}
