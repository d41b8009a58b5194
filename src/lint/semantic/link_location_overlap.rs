use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::builtins::builtins;

declare_rule! {
    /// ## What it does
    /// Reports two inputs, or two outputs, of one shader whose explicit
    /// locations overlap (two fragment outputs at the same location and
    /// index), in the versions where the specification makes that a link
    /// error of the program and not a compile error: desktop GLSL before
    /// 4.30, with `GL_ARB_explicit_attrib_location` or
    /// `GL_ARB_separate_shader_objects` for the locations. From GLSL 4.30 and
    /// in ESSL a compiler may reject the shader itself, and
    /// `location-aliasing` reports it.
    ///
    /// ## Why is this bad?
    /// Two variables cannot be stored in one interface slot: "A program will
    /// fail to link if any two fragment shader output variables are assigned
    /// to the same location", and the same holds for the inputs of a stage
    /// after the vertex stage and the outputs of a stage before the fragment
    /// stage. The shader compiles; every program it is linked into fails.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.frag
    /// #version 330 core
    /// layout(location = 0) out vec4 colour;
    /// layout(location = 0) out vec4 glow;
    /// void main() { colour = vec4(1.0); glow = vec4(0.5); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.frag
    /// #version 330 core
    /// layout(location = 0) out vec4 colour;
    /// layout(location = 1) out vec4 glow;
    /// void main() { colour = vec4(1.0); glow = vec4(0.5); }
    /// ```
    ///
    /// ## References
    /// GLSL 3.30 §4.3.8.2 and GLSL 4.10 §4.3.8.1–§4.3.8.2 ("A program will fail to link if any two fragment
    /// shader output variables are assigned to the same location"); GLSL 4.30 §4.4.2 ("Compile-time errors
    /// may also be given if at compile time it is known the link will fail"); ARB_explicit_attrib_location.txt
    /// ("LinkProgram will fail ... if more than one varying out variable is bound to the same number and index").
    pub static LINK_LOCATION_OVERLAP = {
        code: "GL0253",
        name: "link-location-overlap",
        category: Link,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let target = crate::lint::names::target(context, &context.enabled_extensions);
    if builtins().feature("location-overlap-compile-error", &target) {
        return;
    }
    let mut found = Vec::new();
    super::location_aliasing::overlaps(context, &LINK_LOCATION_OVERLAP, &mut found);
    out.extend(found.into_iter().map(|diagnostic| {
        diagnostic.note(format!(
            "{} makes this an error of the link, not of the compile: the shader compiles, and every program it is linked into fails",
            crate::lint::names::spelled(context)
        ))
    }));
}
