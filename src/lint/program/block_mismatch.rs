use crate::declare_rule;
use crate::link::interface::{Block, BlockStorage, Member};
use crate::lint::diagnostic::Diagnostic;
use crate::lint::program::{same_type, ProgramContext, ProgramShader};
use crate::sema::qualifiers::Storage;
use crate::sema::resolve::SymbolKind;
use crate::sema::tables::tables;
use crate::sema::types::Ty;

declare_rule! {
    /// ## What it does
    /// Reports uniform and buffer blocks of the same block name in two shaders
    /// of a program that do not match: other members (number, order, names or
    /// types), another array size, an instance name in one and none in the
    /// other, different `binding`s, different explicit block layouts
    /// (`std140`, `shared`...), different explicit `row_major` /
    /// `column_major` on a member, or, where the version requires it
    /// (`block_member_precision_must_match`: GLSL ES 3.00), different member
    /// precisions. Also reports a uniform outside blocks that has the name of
    /// a member of a block without instance name in another shader (or an
    /// input or output named as a member of such a block on the other side of
    /// a stage boundary), and a
    /// built-in block (`gl_PerVertex`) redeclared with other members on the
    /// two sides of a stage boundary.
    ///
    /// ## Why is this bad?
    /// A block name identifies one block of the program's uniform (or buffer)
    /// interface: the application binds it by name, and every shader must lay
    /// it out the same way. The specification makes any mismatch a link error.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// uniform Lights { vec4 position; vec4 color; };
    /// void main() { gl_Position = position; }
    /// // file: example.frag
    /// #version 330 core
    /// uniform Lights { vec4 color; vec4 position; };
    /// out vec4 o;
    /// void main() { o = color; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 330 core
    /// uniform Lights { vec4 position; vec4 color; };
    /// void main() { gl_Position = position; }
    /// // file: example.frag
    /// #version 330 core
    /// uniform Lights { vec4 position; vec4 color; };
    /// out vec4 o;
    /// void main() { o = color; }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.3.9 "Interface Blocks" ("matched block names within a
    /// shader interface ... must match in terms of having the same number of
    /// declarations with the same sequence of types and the same sequence of
    /// member names, as well as having matching member-wise layout
    /// qualification"; "all be lacking an instance name or all having an
    /// instance name"; array sizes; a variable outside a block with the name
    /// of a member of a block without instance name); GLSL 4.60 §4.4.5
    /// (`binding`); ESSL 3.00 §4.3.7 ("the same sequence of types,
    /// precisions"); ESSL 3.10 §9.2.1; GLSL 4.60 §7.1 ("if multiple shaders
    /// using members of a built-in block belonging to the same interface are
    /// linked together ... they must all redeclare the built-in block in the
    /// same way").
    pub static BLOCK_MISMATCH = {
        code: "GL0722",
        name: "block-mismatch",
        category: Link,
        fix: None,
        program_check: check,
    }
}

/// Whether `row_major`/`column_major` applies: a matrix, or an array of them.
fn is_matrix(ty: &Ty) -> bool {
    match ty {
        Ty::Matrix(..) => true,
        Ty::Array(element, _) => is_matrix(element),
        _ => false,
    }
}

fn show(members: &[Member]) -> String {
    members
        .iter()
        .map(|m| format!("{} {}", m.ty, m.name))
        .collect::<Vec<_>>()
        .join("; ")
}

/// What differs between two declarations of one block, first difference only.
fn difference(
    a: &ProgramShader,
    x: &Block,
    b: &ProgramShader,
    y: &Block,
) -> Option<(String, String)> {
    let members_differ = x.members.len() != y.members.len()
        || x.members
            .iter()
            .zip(&y.members)
            .any(|(m, n)| m.name != n.name || same_type(a, &m.ty, b, &n.ty) == Some(false));
    if members_differ {
        return Some((
            format!(
                "the block `{}` has other members here than in `{}`",
                y.name, a.shown
            ),
            format!(
                "here: `{{ {} }}`; in `{}`: `{{ {} }}`",
                show(&y.members),
                a.shown,
                show(&x.members)
            ),
        ));
    }
    if x.array != y.array {
        let size = |array: Option<Option<u32>>| match array {
            None => "not an array".to_owned(),
            Some(Some(n)) => format!("an array of {n}"),
            Some(None) => "an array".to_owned(),
        };
        let known = !matches!(
            (x.array, y.array),
            (Some(None), Some(_)) | (Some(_), Some(None))
        );
        if known {
            return Some((
                format!(
                    "the block `{}` is {} here but {} in `{}`",
                    y.name,
                    size(y.array),
                    size(x.array),
                    a.shown
                ),
                "a matched block declared as an array must have the same size everywhere".into(),
            ));
        }
    }
    if matches!(x.storage, BlockStorage::Uniform | BlockStorage::Buffer)
        && x.instance.is_some() != y.instance.is_some()
    {
        let has = |block: &Block| match &block.instance {
            Some(name) => format!("has the instance name `{name}`"),
            None => "has no instance name".to_owned(),
        };
        return Some((
            format!("the block `{}` {} here but {} in `{}`", y.name, has(y), has(x), a.shown),
            "matched uniform and buffer blocks must all have an instance name or all lack one, which puts their members in the same scope".into(),
        ));
    }
    if let (Some(p), Some(q)) = (x.qualifiers.binding, y.qualifiers.binding) {
        if p != q {
            return Some((
                format!(
                    "the block `{}` has binding {q} here but {p} in `{}`",
                    y.name, a.shown
                ),
                "one block has one binding point".into(),
            ));
        }
    }
    if let (Some(p), Some(q)) = (x.qualifiers.packing, y.qualifiers.packing) {
        if p != q {
            return Some((
                format!(
                    "the block `{}` is `{}` here but `{}` in `{}`",
                    y.name,
                    q.keyword(),
                    p.keyword(),
                    a.shown
                ),
                "one block has one memory layout".into(),
            ));
        }
    }
    for (m, n) in x.members.iter().zip(&y.members) {
        if let (Some(p), Some(q)) = (m.qualifiers.matrix, n.qualifiers.matrix) {
            if p != q && is_matrix(&m.ty) {
                return Some((
                    format!(
                        "the member `{}` of the block `{}` is `{}` here but `{}` in `{}`",
                        n.name,
                        y.name,
                        q.keyword(),
                        p.keyword(),
                        a.shown
                    ),
                    "member-wise layout qualification must match".into(),
                ));
            }
        }
    }
    let precision_row = [a, b]
        .into_iter()
        .filter_map(|s| tables().version(s.version.number, s.version.is_es()))
        .find(|row| row.block_member_precision_must_match);
    if let Some(row) = precision_row {
        for (m, n) in x.members.iter().zip(&y.members) {
            if let (Some(p), Some(q)) = (m.qualifiers.precision, n.qualifiers.precision) {
                if p != q {
                    return Some((
                        format!(
                            "the member `{}` of the block `{}` is `{}` here but `{}` in `{}`",
                            n.name,
                            y.name,
                            q.keyword(),
                            p.keyword(),
                            a.shown
                        ),
                        row.precision_spec.clone(),
                    ));
                }
            }
        }
    }
    None
}

fn check(context: &ProgramContext<'_>, out: &mut Vec<Diagnostic>) {
    let blocks: Vec<(&ProgramShader, &Block)> = context
        .shaders
        .iter()
        .flat_map(|s| s.interface.blocks.iter().map(move |b| (s, b)))
        .filter(|(_, b)| matches!(b.storage, BlockStorage::Uniform | BlockStorage::Buffer))
        .filter(|(_, b)| !b.name.starts_with("gl_"))
        .collect();
    // Same-named blocks side by side (a stable sort keeps their order).
    let mut blocks = blocks;
    blocks.sort_by(|(_, x), (_, y)| x.name.cmp(&y.name));
    for (n, (a, x)) in blocks.iter().enumerate() {
        for (b, y) in &blocks[n + 1..] {
            if x.name != y.name {
                break;
            }
            if x.storage != y.storage || a.file == b.file {
                continue;
            }
            if let Some((message, note)) = difference(a, x, b, y) {
                out.push(
                    Diagnostic::new(&BLOCK_MISMATCH, b.span(y.span), message)
                        .label(a.span(x.span), "the other declaration")
                        .note(note)
                        .help("declare the block the same way in every shader, or rename one"),
                );
            }
        }
    }
    // Built-in blocks redeclared on both sides of a stage boundary (GLSL 4.60
    // §7.1: "they must all redeclare the built-in block in the same way").
    for (producer, consumer) in context.pairs() {
        for a in context.of_stage(producer) {
            for b in context.of_stage(consumer) {
                for x in a
                    .interface
                    .blocks
                    .iter()
                    .filter(|x| x.storage == BlockStorage::Out)
                {
                    let Some(y) = b.interface.block(&x.name, BlockStorage::In) else {
                        continue;
                    };
                    if !x.name.starts_with("gl_") {
                        continue;
                    }
                    let differ = x.members.len() != y.members.len()
                        || x.members.iter().zip(&y.members).any(|(m, n)| {
                            m.name != n.name || same_type(a, &m.ty, b, &n.ty) == Some(false)
                        });
                    if !differ {
                        continue;
                    }
                    out.push(
                        Diagnostic::new(
                            &BLOCK_MISMATCH,
                            b.span(y.span),
                            format!(
                                "the built-in block `{}` is redeclared with other members than in the {} stage",
                                y.name,
                                producer.name()
                            ),
                        )
                        .label(a.span(x.span), format!("redeclared here in the {} stage", producer.name()))
                        .note(format!(
                            "here: `{{ {} }}`; in the {} stage: `{{ {} }}`",
                            show(&y.members),
                            producer.name(),
                            show(&x.members)
                        ))
                        .note("shaders that redeclare a built-in block across an interface must redeclare it the same way")
                        .help("redeclare the block with the same members on both sides"),
                    );
                }
            }
        }
    }
    // An output or input named as a member of a block without instance name
    // on the other side of a stage boundary: one name, two objects.
    for (producer, consumer) in context.pairs() {
        for (a, b, outputs) in [(producer, consumer, true), (consumer, producer, false)] {
            let storage = if outputs {
                BlockStorage::Out
            } else {
                BlockStorage::In
            };
            let other = if outputs { Storage::In } else { Storage::Out };
            for x in context.of_stage(a) {
                for block in x.interface.blocks.iter().filter(|k| {
                    k.storage == storage && k.instance.is_none() && !k.name.starts_with("gl_")
                }) {
                    for member in &block.members {
                        for y in context.of_stage(b) {
                            let clash = y.resolution.symbols.iter().enumerate().find(|(i, s)| {
                                s.depth == 0
                                    && s.kind == SymbolKind::Variable
                                    && s.name == member.name
                                    && y.resolution.storage.get(i) == Some(&other)
                                    && y.global(*i).is_some()
                            });
                            let Some((_, symbol)) = clash else {
                                continue;
                            };
                            out.push(
                                Diagnostic::new(
                                    &BLOCK_MISMATCH,
                                    y.span(symbol.span),
                                    format!(
                                        "`{}` is a variable here but a member of the block `{}` in the {} stage",
                                        member.name, block.name, a.name()
                                    ),
                                )
                                .label(x.span(member.span), "the block member")
                                .note("across a stage boundary a variable matches a variable and a block matches the block of its name")
                                .help(format!("declare `{}` the same way on both sides", member.name)),
                            );
                        }
                    }
                }
            }
        }
    }
    // A uniform outside blocks named as a member of a block without instance name.
    for (a, x) in &blocks {
        if x.instance.is_some() || x.storage != BlockStorage::Uniform {
            continue;
        }
        for member in &x.members {
            for b in context.shaders {
                if b.file == a.file {
                    continue;
                }
                let clash = b.resolution.symbols.iter().enumerate().find(|(i, s)| {
                    s.depth == 0
                        && s.kind == SymbolKind::Variable
                        && s.name == member.name
                        && b.resolution.storage.get(i) == Some(&Storage::Uniform)
                        && b.global(*i).is_some()
                });
                let Some((_, symbol)) = clash else {
                    continue;
                };
                out.push(
                    Diagnostic::new(
                        &BLOCK_MISMATCH,
                        b.span(symbol.span),
                        format!(
                            "the uniform `{}` is also a member of the block `{}` in `{}`",
                            member.name, x.name, a.shown
                        ),
                    )
                    .label(a.span(member.span), "the block member")
                    .note("a block without instance name puts its members in the program's uniform name space")
                    .help("rename one, or give the block an instance name"),
                );
            }
        }
    }
}
