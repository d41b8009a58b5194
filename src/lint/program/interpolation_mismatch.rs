use crate::declare_rule;
use crate::link::interface::{BlockStorage, Interpolation, Qualifiers};
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::{producer_of, InterfaceVariable, ProgramContext};
use crate::sema::tables::tables;

declare_rule! {
    /// ## What it does
    /// Reports an output and the input it feeds whose interpolation
    /// qualifiers (`flat`, `noperspective`, `smooth`, or none, which means
    /// `smooth`) differ, in the versions whose specification requires them to
    /// match (`interpolation_must_match` in `rules/versions.toml`: GLSL 1.30
    /// to 4.30, GLSL ES 3.00 to 3.20); and, where the version also requires
    /// it (`auxiliary_must_match`: GLSL 1.20 to 4.10), whose auxiliary
    /// storage qualifiers (`centroid`, `sample`) differ.
    ///
    /// ## Why is this bad?
    /// Those versions make the mismatch a link error. GLSL 4.40 removed the
    /// requirement (the fragment shader's qualifier wins), and GLSL 4.20 and
    /// ESSL 3.10 let `centroid` differ, so the same program links on one
    /// driver and not on another depending on the version it declares.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 430 core
    /// flat out int id;
    /// void main() { id = gl_VertexID; gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 430 core
    /// in float id;
    /// out vec4 color;
    /// void main() { color = vec4(id); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 430 core
    /// flat out int id;
    /// void main() { id = gl_VertexID; gl_Position = vec4(0.0); }
    /// // file: example.frag
    /// #version 430 core
    /// flat in int id;
    /// out vec4 color;
    /// void main() { color = vec4(float(id)); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.20 and 4.30 §4.5 "Interpolation Qualifiers" ("the input and
    /// output don't match if their interpolation qualifiers (or lack thereof)
    /// are not the same"); GLSL 1.30–4.10 §4.3.9 ("the type and presence of
    /// the interpolation qualifiers and storage qualifiers and invariant
    /// qualifiers ... must match"); GLSL 1.20 changes ("use of invariant and
    /// centroid must match"); ESSL 3.00 §4.3.9; ESSL 3.10 §9.2.1; GLSL 4.40
    /// changes, bug 10990.
    pub static INTERPOLATION_MISMATCH = {
        code: "GL0717",
        name: "interpolation-mismatch",
        category: Link,
        fix: None,
        program_check: check,
    }
}

/// The qualifiers of an interface variable: the global's, or the block's.
fn qualifiers<'a>(variable: &InterfaceVariable<'a>, outputs: bool) -> Option<&'a Qualifiers> {
    let shader = variable.shader;
    match variable.name.strip_prefix("block ") {
        Some(block) => {
            let storage = if outputs {
                BlockStorage::Out
            } else {
                BlockStorage::In
            };
            shader
                .interface
                .block(block, storage)
                .map(|b| &b.qualifiers)
        }
        None => shader.global(variable.symbol).map(|g| &g.qualifiers),
    }
}

/// The first member of a matched pair of blocks whose interpolation differs:
/// (member, the output's, the input's).
fn member_interpolation(
    output: &InterfaceVariable<'_>,
    input: &InterfaceVariable<'_>,
) -> Option<(String, Interpolation, Interpolation)> {
    let name = input.name.strip_prefix("block ")?;
    let theirs = output.shader.interface.block(name, BlockStorage::Out)?;
    let ours = input.shader.interface.block(name, BlockStorage::In)?;
    let smooth = |i: Option<Interpolation>| i.unwrap_or(Interpolation::Smooth);
    theirs
        .members
        .iter()
        .zip(&ours.members)
        .filter(|(m, n)| m.name == n.name)
        .find(|(m, n)| smooth(m.qualifiers.interpolation) != smooth(n.qualifiers.interpolation))
        .map(|(m, n)| {
            (
                m.name.clone(),
                smooth(m.qualifiers.interpolation),
                smooth(n.qualifiers.interpolation),
            )
        })
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    for (producer, consumer) in context.pairs() {
        let outputs = context.interface(producer, true);
        for input in context.interface(consumer, false) {
            let Some(output) = producer_of(&outputs, &input) else {
                continue;
            };
            let rows: Vec<_> = [input.shader, output.shader]
                .into_iter()
                .filter_map(|s| tables().version(s.version.number, s.version.is_es()))
                .collect();
            let (Some(theirs), Some(ours)) = (qualifiers(output, true), qualifiers(&input, false))
            else {
                continue;
            };
            let interpolation = |q: &Qualifiers| q.interpolation.unwrap_or(Interpolation::Smooth);
            let (a, b) = (interpolation(theirs), interpolation(ours));
            if let Some(row) = rows.iter().find(|row| row.interpolation_must_match) {
                if let Some((member, x, y)) = member_interpolation(output, &input) {
                    out.push(
                        Diagnostic::new(
                            &INTERPOLATION_MISMATCH,
                            input.span,
                            format!(
                                "the member `{member}` of `{}` is `{}` here but `{}` in the {} output",
                                input.name,
                                y.keyword(),
                                x.keyword(),
                                producer.name()
                            ),
                        )
                        .label(
                            output.span,
                            format!("the {} output is declared here", producer.name()),
                        )
                        .note(row.interpolation_spec.clone())
                        .help(format!(
                            "qualify the member the same way in both blocks (`{}`)",
                            x.keyword()
                        )),
                    );
                    continue;
                }
                if a != b {
                    out.push(
                        Diagnostic::new(
                            &INTERPOLATION_MISMATCH,
                            input.span,
                            format!(
                                "`{}` is a `{}` input but a `{}` output",
                                input.name,
                                b.keyword(),
                                a.keyword()
                            ),
                        )
                        .label(
                            output.span,
                            format!("the {} output is declared here", producer.name()),
                        )
                        .note(row.interpolation_spec.clone())
                        .help(format!(
                            "qualify both `{}`, or both `{}`",
                            a.keyword(),
                            b.keyword()
                        )),
                    );
                    continue;
                }
            }
            if let Some(row) = rows.iter().find(|row| row.auxiliary_must_match) {
                // `flat` with `centroid` or `sample` means only `flat` (GLSL 4.60 §4.5).
                if theirs.auxiliary != ours.auxiliary && a != Interpolation::Flat {
                    let show = |q: &Qualifiers| match q.auxiliary {
                        Some(aux) => format!("is `{}`", aux.keyword()),
                        None => "has no auxiliary qualifier".to_owned(),
                    };
                    out.push(
                        Diagnostic::new(
                            &INTERPOLATION_MISMATCH,
                            input.span,
                            format!(
                                "the input `{}` {} but the {} output {}",
                                input.name,
                                show(ours),
                                producer.name(),
                                show(theirs)
                            ),
                        )
                        .label(
                            output.span,
                            format!("the {} output is declared here", producer.name()),
                        )
                        .note(row.auxiliary_spec.clone())
                        .help("give the output and the input the same `centroid` or `sample` qualifier"),
                    );
                }
            }
        }
    }
}
