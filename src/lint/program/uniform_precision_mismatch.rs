use crate::declare_rule;
use crate::link::interface::Precision;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::{same_type, ProgramContext, ProgramShader};
use crate::sema::qualifiers::Storage;
use crate::sema::resolve::SymbolKind;
use crate::sema::tables::tables;
use crate::sema::types::Ty;

declare_rule! {
    /// ## What it does
    /// Reports, in GLSL ES, two uniforms of the same name in two shaders of a
    /// program whose precisions differ: the precision written, or the default
    /// precision in effect where the uniform is declared (the vertex language
    /// predeclares `highp float`, the fragment language `mediump int`), struct
    /// members included. The versions come from `uniform_precision_must_match`
    /// in `rules/versions.toml`.
    ///
    /// ## Why is this bad?
    /// GLSL ES requires same-named uniforms to have the same precision, and
    /// drivers refuse to link the program. The usual cause is a uniform that
    /// the vertex shader declares without precision (so `highp`) and the
    /// fragment shader under `precision mediump float;`.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 100
    /// uniform float time;
    /// void main() { gl_Position = vec4(time); }
    /// // file: example.frag
    /// #version 100
    /// precision mediump float;
    /// uniform float time;
    /// void main() { gl_FragColor = vec4(time); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 100
    /// uniform mediump float time;
    /// void main() { gl_Position = vec4(time); }
    /// // file: example.frag
    /// #version 100
    /// precision mediump float;
    /// uniform float time;
    /// void main() { gl_FragColor = vec4(time); }
    /// ```
    ///
    /// ## References
    /// ESSL 1.00 §4.3.4 "Uniform" ("types and precisions of uniforms with the
    /// same name must match across all shaders") and §11.4 L0001; ESSL 3.00
    /// §4.3.5 and §4.5.3; ESSL 3.10 §9.2.1 (precision of default uniforms:
    /// "Yes"); ESSL 1.00 §4.5.3 and ESSL 3.20 §4.7.4 (default precisions).
    pub static UNIFORM_PRECISION_MISMATCH = {
        code: "GL0721",
        name: "uniform-precision-mismatch",
        category: Link,
        fix: None,
        program_check: check,
    }
}

/// The precision of each scalar part of a uniform: (path below the uniform, precision).
fn precisions(
    shader: &ProgramShader,
    path: String,
    ty: &Ty,
    precision: Option<Precision>,
    found: &mut Vec<(String, Option<Precision>)>,
    depth: usize,
) {
    match ty {
        Ty::Array(element, _) => precisions(shader, path, element, precision, found, depth),
        Ty::Named(name) if depth < 16 => {
            let Some(members) = shader.interface.structs.get(name) else {
                return;
            };
            for member in members {
                let below = format!("{path}.{}", member.name);
                precisions(
                    shader,
                    below,
                    &member.ty,
                    member.qualifiers.precision,
                    found,
                    depth + 1,
                );
            }
        }
        _ => found.push((path, precision)),
    }
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    let uniforms: Vec<(&ProgramShader, usize)> = context
        .shaders
        .iter()
        .filter(|s| {
            tables()
                .version(s.version.number, s.version.is_es())
                .is_some_and(|row| row.uniform_precision_must_match)
        })
        .flat_map(|s| {
            s.resolution
                .symbols
                .iter()
                .enumerate()
                .filter(|(i, symbol)| {
                    symbol.depth == 0
                        && symbol.kind == SymbolKind::Variable
                        && s.resolution.storage.get(i) == Some(&Storage::Uniform)
                        && s.global(*i).is_some()
                })
                .map(move |(i, _)| (s, i))
        })
        .collect();
    // Same-named uniforms side by side (a stable sort keeps their order),
    // so that only they are compared.
    let mut uniforms = uniforms;
    uniforms.sort_by(|(a, ai), (b, bi)| {
        a.resolution.symbols[*ai]
            .name
            .cmp(&b.resolution.symbols[*bi].name)
    });
    for (n, (a, ai)) in uniforms.iter().enumerate() {
        for (b, bi) in &uniforms[n + 1..] {
            let (sa, sb) = (&a.resolution.symbols[*ai], &b.resolution.symbols[*bi]);
            if sa.name != sb.name {
                break;
            }
            if a.file == b.file {
                continue;
            }
            // A type mismatch is `conflicting-global`'s.
            if same_type(a, &sa.ty, b, &sb.ty) != Some(true) {
                continue;
            }
            let (Some(ga), Some(gb)) = (a.global(*ai), b.global(*bi)) else {
                continue;
            };
            let (mut pa, mut pb) = (Vec::new(), Vec::new());
            precisions(
                a,
                sa.name.clone(),
                &sa.ty,
                ga.qualifiers.precision,
                &mut pa,
                0,
            );
            precisions(
                b,
                sb.name.clone(),
                &sb.ty,
                gb.qualifiers.precision,
                &mut pb,
                0,
            );
            let differing = pa
                .iter()
                .zip(&pb)
                .find_map(|((path, x), (_, y))| match (x, y) {
                    (Some(x), Some(y)) if x != y => Some((path, *x, *y)),
                    _ => None,
                });
            let Some((path, x, y)) = differing else {
                continue;
            };
            let row = tables().version(b.version.number, b.version.is_es());
            let what = if *path == sa.name {
                format!("the uniform `{path}`")
            } else {
                format!("the uniform member `{path}`")
            };
            let mut diagnostic = Diagnostic::new(
                &UNIFORM_PRECISION_MISMATCH,
                b.span(sb.span),
                format!(
                    "{what} is `{}` here but `{}` in `{}`",
                    y.keyword(),
                    x.keyword(),
                    a.shown
                ),
            )
            .label(a.span(sa.span), format!("`{}` here", x.keyword()));
            if let Some(row) = row {
                diagnostic = diagnostic.note(row.precision_spec.clone());
            }
            out.push(
                diagnostic
                    .note("a uniform without a precision qualifier takes the stage's default precision")
                    .help(format!(
                        "write the same precision qualifier on both declarations (`uniform {} …`)",
                        x.keyword()
                    )),
            );
        }
    }
}
