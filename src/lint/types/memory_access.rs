use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::typecheck::ProblemKind;

declare_rule! {
    /// ## What it does
    /// Reports uses that the memory qualifiers (`coherent`, `volatile`,
    /// `restrict`, `readonly`, `writeonly`) forbid:
    /// - a read of a `writeonly` buffer variable (`x = b.value;`, and also
    ///   `b.value += 1.0`, `b.value++` and `inout` arguments, which read it);
    /// - an image built-in that reads a `writeonly` image (`imageLoad`,
    ///   `imageAtomic*`) or writes a `readonly` one (`imageStore`,
    ///   `imageAtomic*`), from the table `rules/builtins/memory_access.toml`;
    /// - a load or atomic on an image declared without a format layout qualifier;
    /// - an image passed to a user function whose parameter drops one of its
    ///   `coherent`, `volatile`, `readonly` or `writeonly` qualifiers;
    /// - a memory qualifier on a declaration that takes none: anything but an
    ///   image, a buffer variable or a shader storage block (a uniform block
    ///   member, a plain uniform, a local).
    ///
    /// `.length()` and `imageSize()` are queries, not reads, and are accepted on
    /// a `readonly writeonly` variable.
    ///
    /// ## Why is this bad?
    /// The specification makes each a compile-time error: the qualifiers are
    /// promises the compiler relies on to cache, reorder or skip memory
    /// accesses.
    ///
    /// ## Example
    /// ```glsl
    /// // file: histogram.comp
    /// #version 430
    /// layout(local_size_x = 64) in;
    /// layout(std430) buffer Bins { writeonly uint bins[]; };
    /// layout(r32f) writeonly uniform image2D source;
    /// void main() {
    ///     uint i = gl_GlobalInvocationID.x;
    ///     bins[i] = bins[i] + uint(imageLoad(source, ivec2(i, 0)).r * 255.0);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: histogram.comp
    /// #version 430
    /// layout(local_size_x = 64) in;
    /// layout(std430) buffer Bins { uint bins[]; };
    /// layout(r32f) readonly uniform image2D source;
    /// void main() {
    ///     uint i = gl_GlobalInvocationID.x;
    ///     bins[i] = bins[i] + uint(imageLoad(source, ivec2(i, 0)).r * 255.0);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.10 "Memory Qualifiers" ("It is a compile-time error to pass
    /// an image variable qualified with readonly to imageStore() or other
    /// built-in functions that modify image memory"; "... qualified with
    /// writeonly to imageLoad() or other built-in functions that read image
    /// memory"; "It is a compile-time error to assign to a buffer variable
    /// qualified with readonly or to read from a buffer variable qualified with
    /// writeonly"; "Memory qualifiers are only supported in the declarations of
    /// image variables, buffer variables, and shader storage blocks"; "only
    /// restrict can be taken away from an opaque-type calling argument");
    /// §4.4.8 (loads and atomics need a format); ESSL 3.10 §4.9.
    pub static MEMORY_ACCESS = {
        code: "GL0248",
        name: "memory-access",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    super::report(
        context,
        out,
        &MEMORY_ACCESS,
        ProblemKind::Memory,
        "declare the variable with the qualifiers its uses need, or drop the access",
    );
    let Some(placement) = context.placement() else {
        return;
    };
    for &(span, qualifier) in &placement.misplaced_memory {
        out.push(
            Diagnostic::new(
                &MEMORY_ACCESS,
                span,
                format!("`{}` qualifies a declaration that is not an image, a buffer variable or a storage block", qualifier.keyword()),
            )
            .note("memory qualifiers are only supported on images, buffer variables and shader storage blocks")
            .help(format!("remove `{}`", qualifier.keyword())),
        );
    }
}
