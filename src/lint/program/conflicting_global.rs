use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::{same_type, ProgramContext};
use crate::sema::consteval::Value;
use crate::sema::tables::tables;

declare_rule! {
    /// ## What it does
    /// Reports a global declared by two shaders of a program with different
    /// types (struct types compared member by member): a shared global of one
    /// stage, or a uniform of the same name in two stages (in desktop GLSL
    /// when both read it; in GLSL ES whenever both declare it); and uniforms
    /// of the same name with different `location`s, `binding`s or
    /// initializers.
    ///
    /// ## Why is this bad?
    /// The shaders of a stage share one global name space, and every stage
    /// shares one uniform name space: such globals are one variable, and the
    /// specification makes a type mismatch a link error.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// uniform vec3 tint;
    /// out vec3 c;
    /// void main() { c = tint; gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 330 core
    /// uniform vec4 tint;
    /// in vec3 c;
    /// out vec4 color;
    /// void main() { color = tint * vec4(c, 1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// uniform vec3 tint;
    /// out vec3 c;
    /// void main() { c = tint; gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 330 core
    /// uniform vec3 tint;
    /// in vec3 c;
    /// out vec4 color;
    /// void main() { color = vec4(tint * c, 1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.2 "Scoping" (shared globals "must be declared with the same
    /// type"); GLSL 4.60 §4.3.5 "Uniform Variables" ("the types, initializers,
    /// and any location specifiers of all statically used uniform variables
    /// with the same name must match across all shaders"); GLSL 4.60 §4.4.6
    /// (different bindings for the same opaque-uniform name); ESSL 1.00 §4.3.4
    /// and §11.4 L0001, ESSL 3.00 §4.3.5 (every uniform of the name).
    pub static CONFLICTING_GLOBAL = {
        code: "GL0704",
        name: "conflicting-global",
        category: Link,
        fix: None,
        program_check: check,
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    // (shader, symbol, storage) of every global with a storage qualifier.
    let globals: Vec<_> = context
        .shaders
        .iter()
        .flat_map(|s| {
            let r = &s.resolution;
            r.symbols
                .iter()
                .enumerate()
                .filter(|(_, symbol)| {
                    symbol.depth == 0
                        && symbol.kind == crate::sema::resolve::SymbolKind::Variable
                        && !symbol.name.starts_with("gl_")
                })
                .map(move |(i, _)| (s, i, r.storage.get(&i).copied().unwrap_or("")))
        })
        .collect();
    for (n, (a, ai, a_storage)) in globals.iter().enumerate() {
        for (b, bi, b_storage) in &globals[n + 1..] {
            let (sa, sb) = (&a.resolution.symbols[*ai], &b.resolution.symbols[*bi]);
            if sa.name != sb.name || a.file == b.file || a_storage != b_storage {
                continue;
            }
            let uniform = *a_storage == "uniform";
            let same_stage = a.stage == b.stage;
            // GLSL ES states the rule for every declared uniform; desktop GLSL
            // for the statically used ones.
            let declared = [a, b].into_iter().find_map(|s| {
                tables()
                    .version(s.version.number, s.version.is_es())
                    .filter(|row| row.uniforms_match_when_declared)
            });
            let both_read =
                uniform && (declared.is_some() || (a.used.contains(ai) && b.used.contains(bi)));
            if !(same_stage || both_read) {
                continue;
            }
            let name = &sa.name;
            if same_type(a, &sa.ty, b, &sb.ty) == Some(false) {
                let mut diagnostic = Diagnostic::new(
                    &CONFLICTING_GLOBAL,
                    b.span(sb.span),
                    format!(
                        "`{name}` is a `{}` here but a `{}` in `{}`",
                        sb.ty, sa.ty, a.shown
                    ),
                )
                .label(a.span(sa.span), format!("declared `{}` here", sa.ty))
                .note(if uniform {
                    "uniforms of one name are one variable across the program's stages"
                } else {
                    "globals of one name are one variable across the shaders of a stage"
                });
                if sa.ty == sb.ty {
                    diagnostic = diagnostic.note(format!(
                        "the struct `{}` is defined with other members in `{}`",
                        sa.ty, a.shown
                    ));
                }
                if let Some(row) = declared.filter(|_| !a.used.contains(ai) || !b.used.contains(bi))
                {
                    diagnostic = diagnostic.note(row.uniforms_match_spec.clone());
                }
                out.push(
                    diagnostic.help("declare it with the same type everywhere, or rename one"),
                );
                continue;
            }
            if !uniform {
                continue;
            }
            let (Some(ga), Some(gb)) = (a.global(*ai), b.global(*bi)) else {
                continue;
            };
            let layouts = [
                ("location", ga.qualifiers.location, gb.qualifiers.location),
                ("binding", ga.qualifiers.binding, gb.qualifiers.binding),
            ];
            for (what, la, lb) in layouts {
                if let (Some(la), Some(lb)) = (la, lb) {
                    if la != lb {
                        out.push(
                            Diagnostic::new(
                                &CONFLICTING_GLOBAL,
                                b.span(sb.span),
                                format!(
                                    "the uniform `{name}` has {what} {lb} here but {la} in `{}`",
                                    a.shown
                                ),
                            )
                            .label(a.span(sa.span), format!("{what} {la} here"))
                            .help(format!(
                                "give the uniform one {what}, or declare it in one place"
                            )),
                        );
                    }
                }
            }
            if let (Some(ia), Some(ib)) = (&ga.initializer, &gb.initializer) {
                let number = |v: &Value| match *v {
                    Value::Bool(x) => f64::from(u8::from(x)),
                    Value::Int(x) => f64::from(x),
                    Value::UInt(x) => f64::from(x),
                    Value::Float(x) => f64::from(x),
                    Value::Double(x) => x,
                };
                let differ =
                    ia.len() == ib.len() && ia.iter().zip(ib).any(|(x, y)| number(x) != number(y));
                if differ {
                    out.push(
                        Diagnostic::new(
                            &CONFLICTING_GLOBAL,
                            b.span(sb.span),
                            format!(
                                "the uniform `{name}` has another initializer here than in `{}`",
                                a.shown
                            ),
                        )
                        .label(a.span(sa.span), "initialized differently here")
                        .note("the initializers of one uniform must be the same in every shader")
                        .help("initialize the uniform in one shader only, or with the same value"),
                    );
                }
            }
        }
    }
}
