use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::names;
use crate::sema::builtins::builtins;
use crate::sema::implicit_arrays::{Problem, WholeUse};

declare_rule! {
    /// ## What it does
    /// Reports an array declared without a size (`float weights[];`) that is
    /// used as if it had one before a later declaration gives it one:
    /// assigned whole, compared with `==` or `!=`, passed to a function,
    /// asked for its `.length()`, or indexed with an expression that is not
    /// constant. Also reports the later declaration when its size does not
    /// cover a constant index already used, or when it changes the element
    /// type. Builtin arrays predeclared without a size (`gl_ClipDistance`,
    /// `gl_CullDistance`, `gl_TexCoord`; `[[unsized_array]]` in
    /// `rules/builtins/variables.toml`) follow the same rules, as members of
    /// the per-vertex arrays too (`gl_in[i].gl_ClipDistance`, sized by a
    /// redeclaration of `gl_PerVertex`), and are also
    /// reported when sized or indexed past the limit that bounds them, as far
    /// as that holds whatever the implementation's limit is; so are constant
    /// indices of the builtin arrays whose size is a limit (`gl_FragData`,
    /// `gl_LightSource`, `gl_TextureMatrix`, `gl_SampleMask`...;
    /// `[[sized_array]]`), and of arrays the shader sizes with limits. Indices
    /// may name the shader's integer constants (`const int last =
    /// gl_MaxDrawBuffers;`). These bounds are judged in GLSL ES too, where
    /// arrays are never sized implicitly.
    ///
    /// Until it is sized, such an array may only be indexed with constant
    /// expressions; its size is then implied by the largest index. From GLSL
    /// 4.30, and with GL_ARB_shader_storage_buffer_object, `.length()` is
    /// allowed too, its value fixed when the program is linked
    /// (`unsized-array-length` in `rules/language.toml`).
    ///
    /// ## Why is this bad?
    /// The specification makes each of these a compile-time error: the
    /// compiler cannot copy, compare, pass or bound-check an array whose size
    /// it does not know yet.
    ///
    /// ## Example
    /// ```glsl
    /// #version 120
    /// uniform int count;
    /// void main() {
    ///     float weights[];
    ///     weights[0] = 0.25;
    ///     weights[1] = 0.75;
    ///     gl_FragColor = vec4(weights[count]);
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 120
    /// uniform int count;
    /// void main() {
    ///     float weights[2];
    ///     weights[0] = 0.25;
    ///     weights[1] = 0.75;
    ///     gl_FragColor = vec4(weights[count]);
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 1.20 §4.1.9 "Arrays" ("If an array is indexed with an expression that
    /// is not an integral constant expression, or if an array is passed as an
    /// argument to a function, then its size must be declared before any such
    /// use", "implicitly sized arrays cannot be assigned to", "The length method
    /// cannot be called on an array that has not been explicitly sized"), §4.2.7
    /// ("re-declared in the same scope as an array of the same base type") and
    /// §5.7 (comparison "require[s] explicitly sized arrays"); GLSL 4.60 §4.1.9.
    pub static UNSIZED_ARRAY_USE = {
        code: "GL0245",
        name: "unsized-array-use",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let target = names::target(context, &context.enabled_extensions);
    // Where arrays need a size when declared, `unsized-array` reports the
    // declaration; sizes and indices past a limit are judged everywhere.
    let implicit_sizes = builtins().feature("implicitly-sized-arrays", &target);
    let length_allowed = builtins().feature("unsized-array-length", &target);
    let renames = &context.parse.renames;
    for finding in context.implicit_arrays() {
        if length_allowed && finding.problem == Problem::Unsized(WholeUse::Length) {
            continue;
        }
        let about_limits = matches!(
            finding.problem,
            Problem::BeyondLimit { .. } | Problem::IndexBeyondSize
        );
        if !implicit_sizes && !about_limits {
            continue;
        }
        let name = renames.original(&finding.name);
        let diagnostic = match &finding.problem {
            Problem::Unsized(how) => {
                let what = match how {
                    WholeUse::Assignment => "assigned as a whole",
                    WholeUse::Comparison => "compared as a whole",
                    WholeUse::Argument => "passed to a function",
                    WholeUse::VariableIndex => "indexed with a non-constant expression",
                    WholeUse::Length => "asked for its `.length()`",
                    WholeUse::Other => "used as a whole",
                };
                Diagnostic::new(
                    &UNSIZED_ARRAY_USE,
                    finding.span,
                    format!("`{name}` has no size yet, and is {what}"),
                )
                .note(format!(
                    "`{name}` is declared without a size; until a declaration sizes it, it may only be indexed with constant expressions"
                ))
                .help(format!("give `{name}` a size where it is declared"))
            }
            Problem::TooSmall {
                size,
                index,
                index_span,
                first,
            } => Diagnostic::new(
                &UNSIZED_ARRAY_USE,
                finding.span,
                format!("`{name}` is sized {size}, but index {index} is already used"),
            )
            .label(*index_span, format!("index {index} is used here"))
            .label(*first, "declared without a size here")
            .note("the size must be larger than every constant index used before")
            .help(format!("declare it with a size of at least {}", index + 1)),
            Problem::BeyondLimit { limit, index } => Diagnostic::new(
                &UNSIZED_ARRAY_USE,
                finding.span,
                if *index {
                    format!("this index of `{name}` reaches `{limit}`")
                } else {
                    format!("`{name}` is sized past `{limit}`")
                },
            )
            .note(format!(
                "`{name}` holds at most `{limit}` elements, whatever that limit is on an implementation, so this size or index is more than any allows"
            ))
            .help(format!("keep its size, and its constant indices, below `{limit}`")),
            Problem::IndexBeyondSize => Diagnostic::new(
                &UNSIZED_ARRAY_USE,
                finding.span,
                format!("this index is past the end of `{name}`"),
            )
            .note(format!(
                "the size of `{name}` is written with implementation limits, and this index reaches it whatever their values"
            ))
            .help("use an index below the array's size"),
            Problem::ElementChanged { from, to, first } => Diagnostic::new(
                &UNSIZED_ARRAY_USE,
                finding.span,
                format!("`{name}` is redeclared as an array of `{to}`, but was an array of `{from}`"),
            )
            .label(*first, format!("declared as an array of `{from}` here"))
            .note("an array without a size may be redeclared only to give it a size, with the same element type")
            .help(format!("keep the element type `{from}`, or use another name")),
        };
        out.push(diagnostic);
    }
}
