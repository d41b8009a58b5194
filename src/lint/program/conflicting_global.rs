use crate::declare_rule;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::{same_type, ProgramContext, ProgramShader};
use crate::sema::consteval::Value;
use crate::sema::qualifiers::Storage;
use crate::sema::tables::tables;
use crate::sema::types::Ty;

declare_rule! {
    /// ## What it does
    /// Reports a global declared by two shaders of a program with different
    /// types (struct types compared member by member): a shared global of one
    /// stage, or a uniform of the same name in two stages (in desktop GLSL
    /// when both read it; in GLSL ES whenever both declare it); and uniforms
    /// of the same name with different `location`s, `binding`s or
    /// initializers, and uniforms of different names whose explicit
    /// locations overlap.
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
    /// (different bindings for the same opaque-uniform name); GLSL 4.60 §4.4.3
    /// ("default-block uniform variable declarations sharing the same location
    /// linked in the program have to match by name, type, qualifiers and
    /// arrayness"); ESSL 1.00 §4.3.4
    /// and §11.4 L0001, ESSL 3.00 §4.3.5 (every uniform of the name).
    pub static CONFLICTING_GLOBAL = {
        code: "GL0704",
        name: "conflicting-global",
        category: Link,
        fix: None,
        program_check: check,
    }
}

/// How many uniform locations a uniform of this type takes (GLSL 4.60 §4.4.3:
/// array elements and struct members take consecutive locations), when known.
fn location_count(shader: &ProgramShader, ty: &Ty, depth: usize) -> Option<i64> {
    match ty {
        Ty::Scalar(_) | Ty::Vector(..) | Ty::Matrix(..) | Ty::Opaque(_) => Some(1),
        Ty::Array(element, Some(n)) => {
            Some(i64::from(*n) * location_count(shader, element, depth)?)
        }
        Ty::Named(name) if depth < 16 => {
            let members = shader.interface.structs.get(name)?;
            members
                .iter()
                .map(|m| location_count(shader, &m.ty, depth + 1))
                .sum()
        }
        _ => None,
    }
}

/// Uniforms of different names whose explicit locations overlap.
fn overlapping_locations(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    let mut placed: Vec<(&ProgramShader, usize, i64, i64)> = Vec::new();
    for shader in context.shaders {
        for (index, storage) in shader.globals() {
            let symbol = &shader.resolution.symbols[index];
            if storage != Storage::Uniform || symbol.name.starts_with("gl_") {
                continue;
            }
            let Some(location) = shader.global(index).and_then(|g| g.qualifiers.location) else {
                continue;
            };
            let Some(count) = location_count(shader, &symbol.ty, 0) else {
                continue;
            };
            placed.push((shader, index, location, location + count));
        }
    }
    for (n, (a, ai, a_start, a_end)) in placed.iter().enumerate() {
        for (b, bi, b_start, b_end) in &placed[n + 1..] {
            let (sa, sb) = (&a.resolution.symbols[*ai], &b.resolution.symbols[*bi]);
            if sa.name == sb.name || a_start >= b_end || b_start >= a_end {
                continue;
            }
            let at = (*a_start).max(*b_start);
            out.push(
                Diagnostic::new(
                    &CONFLICTING_GLOBAL,
                    b.span(sb.span),
                    format!(
                        "the uniforms `{}` and `{}` share location {at}",
                        sb.name, sa.name
                    ),
                )
                .label(a.span(sa.span), format!("`{}` takes location {at} here", sa.name))
                .note("uniforms that share a location must be one uniform: the same name, type and qualifiers")
                .help("give one of them another location"),
            );
        }
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    overlapping_locations(context, out);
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
                .map(move |(i, _)| (s, i, r.storage.get(&i).copied()))
        })
        .collect();
    // Same-named globals side by side (a stable sort keeps their order).
    let mut globals = globals;
    globals.sort_by(|(a, ai, _), (b, bi, _)| {
        a.resolution.symbols[*ai]
            .name
            .cmp(&b.resolution.symbols[*bi].name)
    });
    for (n, (a, ai, a_storage)) in globals.iter().enumerate() {
        for (b, bi, b_storage) in &globals[n + 1..] {
            let (sa, sb) = (&a.resolution.symbols[*ai], &b.resolution.symbols[*bi]);
            if sa.name != sb.name {
                break;
            }
            if a.file == b.file || a_storage != b_storage {
                continue;
            }
            let uniform = *a_storage == Some(Storage::Uniform);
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
