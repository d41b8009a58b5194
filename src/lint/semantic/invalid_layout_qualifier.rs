use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::names;
use crate::sema::builtins::{builtins, LayoutRow, Missing};
use crate::sema::consteval;
use crate::sema::resolve::node_span;
use crate::sema::suggest;
use crate::syntax::{ast, Stage};

declare_rule! {
    /// ## What it does
    /// Reports a `layout(...)` qualifier that is not legal where it is written:
    /// an identifier that is no layout qualifier, one in the wrong position
    /// (`equal_spacing` on a variable instead of `layout(equal_spacing) in;`),
    /// in the wrong stage, or in a version or profile without it (`binding`
    /// in GLSL ES 3.00, `location` on a fragment input in GLSL ES 3.00, `offset`
    /// on a block member before 4.40), a qualifier that needs a value and has
    /// none (or the reverse), a value below or above the range the
    /// specification states (`local_size_x = 0`), and the Vulkan-only
    /// qualifiers (`set`, `push_constant`, `constant_id`,
    /// `input_attachment_index`) unless the target is Vulkan
    /// (`--target-env vulkan`).
    ///
    /// Where each qualifier may appear, from which version or extension, is in
    /// `rules/layout.toml`, one row per qualifier and position, each citing
    /// the specification.
    ///
    /// ## Why is this bad?
    /// The specification makes each of these a compile error; drivers that
    /// accept them do so by extension, and the next driver rejects the shader.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.tese
    /// #version 400 core
    /// layout(triangles) in;
    /// layout(equal_spacing) in vec3 weights[];
    /// void main() { gl_Position = vec4(weights[0], 1.0); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.tese
    /// #version 400 core
    /// layout(triangles, equal_spacing) in;
    /// in vec3 weights[];
    /// void main() { gl_Position = vec4(weights[0], 1.0); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.4 "Layout Qualifiers" and its subsections; ESSL 3.00 §4.3.8,
    /// ESSL 3.20 §4.4; GL_KHR_vulkan_glsl. Each row of `rules/layout.toml` cites its own.
    pub static INVALID_LAYOUT_QUALIFIER = {
        code: "GL0221",
        name: "invalid-layout-qualifier",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

/// Where a layout qualifier is written, in the words of `rules/layout.toml`.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Position {
    /// `in`, `out`, `in block`, `uniform member`, `in default`...
    At(String),
    /// A `const` declaration (specialization constants).
    Const,
    /// A global declaration with no storage qualifier.
    Bare,
}

impl Position {
    fn describe(&self) -> String {
        match self {
            Position::Const => "a `const` declaration".into(),
            Position::Bare => "a global without storage qualifier".into(),
            Position::At(words) => describe(words),
        }
    }

    fn matches(&self, row: &LayoutRow) -> bool {
        match self {
            Position::At(words) => row.positions.iter().any(|p| p == words),
            Position::Const => row.positions.is_empty(),
            Position::Bare => false,
        }
    }
}

fn describe(words: &str) -> String {
    match words.split_once(' ') {
        None => format!("an `{words}` declaration")
            .replace("an `uniform`", "a `uniform`")
            .replace("an `buffer`", "a `buffer`")
            .replace("an `varying`", "a `varying`"),
        Some((storage, "block")) => format!("`{storage}` blocks"),
        Some((storage, "member")) => format!("members of `{storage}` blocks"),
        Some((storage, _)) => format!("`layout(...) {storage};`"),
    }
}

/// The storage word of a qualifier, as the table names positions.
fn storage(qualifier: &ast::TypeQualifier, stage: Option<Stage>) -> Option<Position> {
    use ast::StorageQualifierData as S;
    for spec in &qualifier.qualifiers {
        let ast::TypeQualifierSpecData::Storage(storage) = &spec.content else {
            continue;
        };
        // `attribute` and `varying` are positions of their own: a layout
        // stands with `in`/`out` (GLSL 3.30 §4.3.8), and only ESSL 1.00's
        // GL_EXT_separate_shader_objects gives these two one.
        let word = match storage.content {
            S::In => "in",
            S::Attribute => "attribute",
            S::Out => "out",
            S::Uniform => "uniform",
            S::Buffer => "buffer",
            S::Varying if matches!(stage, Some(Stage::Vertex | Stage::Fragment)) => "varying",
            S::Const => return Some(Position::Const),
            // Auxiliary words qualify `in`/`out`; look on.
            S::Centroid | S::Patch | S::Sample => continue,
            // `inout` outputs, `shared`, memory qualifiers: not judged here.
            S::InOut | S::Shared => return None,
            _ => continue,
        };
        return Some(Position::At(word.to_owned()));
    }
    None
}

fn layouts(qualifier: &ast::TypeQualifier) -> impl Iterator<Item = &ast::LayoutQualifier> {
    qualifier
        .qualifiers
        .iter()
        .filter_map(|spec| match &spec.content {
            ast::TypeQualifierSpecData::Layout(layout) => Some(layout),
            _ => None,
        })
}

struct Judge<'c, 'a> {
    context: &'c LintContext<'a>,
    out: &'c mut Vec<Diagnostic>,
    /// The variable the qualifier declares, when it declares one.
    declared: Option<String>,
    /// Whether layout values may be constant expressions
    /// (`layout-constant-expressions` in `rules/language.toml`).
    expressions: bool,
}

impl Judge<'_, '_> {
    fn qualifier(&mut self, qualifier: &ast::TypeQualifier, position: &Position) {
        for layout in layouts(qualifier) {
            for id in &layout.ids {
                let (name, value, span) = match &id.content {
                    // `shared` is a name before GLSL 4.30, so it reaches the
                    // tree renamed; the layout keyword is the original word.
                    ast::LayoutQualifierSpecData::Identifier(name, value) => (
                        self.context.parse.renames.original(&name.0).to_owned(),
                        value.as_deref(),
                        node_span(name),
                    ),
                    ast::LayoutQualifierSpecData::Shared => {
                        ("shared".to_owned(), None, node_span(id))
                    }
                };
                self.one(&name, value, span, position);
            }
        }
        self.requirements(qualifier, position);
    }

    /// Identifiers that need another in the same qualifier (`requires` in
    /// `rules/layout.toml`: `index` needs `location`).
    fn requirements(&mut self, qualifier: &ast::TypeQualifier, position: &Position) {
        let names: Vec<(String, crate::syntax::Span)> = layouts(qualifier)
            .flat_map(|layout| &layout.ids)
            .filter_map(|id| match &id.content {
                ast::LayoutQualifierSpecData::Identifier(name, _) => Some((
                    self.context.parse.renames.original(&name.0).to_owned(),
                    node_span(name),
                )),
                ast::LayoutQualifierSpecData::Shared => None,
            })
            .collect();
        for (name, span) in &names {
            let Some(row) = builtins()
                .layouts
                .iter()
                .find(|row| row.name.eq_ignore_ascii_case(name) && position.matches(row))
            else {
                continue;
            };
            for required in &row.requires {
                if !names.iter().any(|(n, _)| n.eq_ignore_ascii_case(required)) {
                    self.out.push(
                        Diagnostic::new(
                            &INVALID_LAYOUT_QUALIFIER,
                            *span,
                            format!("`{name}` is given without `{required}`"),
                        )
                        .note(format!(
                            "on {}, `{name}` needs `{required}` in the same declaration ({})",
                            position.describe(),
                            row.presence.spec
                        ))
                        .help(format!("add `{required} = ...`, or remove `{name}`")),
                    );
                }
            }
        }
    }

    fn one(
        &mut self,
        name: &str,
        value: Option<&ast::Expr>,
        span: crate::syntax::Span,
        position: &Position,
    ) {
        let context = self.context;
        let es = context.version.is_es();
        let same = |row: &&LayoutRow| {
            if es {
                row.name == name
            } else {
                row.name.eq_ignore_ascii_case(name)
            }
        };
        let all = &builtins().layouts;
        let rows: Vec<&LayoutRow> = all.iter().filter(same).collect();
        if rows.is_empty() {
            if names::uncatalogued_extension(&context.enabled_extensions).is_some() {
                return;
            }
            let mut diagnostic = Diagnostic::new(
                &INVALID_LAYOUT_QUALIFIER,
                span,
                format!("`{name}` is not a layout qualifier"),
            )
            .note("no GLSL or GLSL ES version, and no extension glint knows, defines it");
            if let Some(close) = suggest::closest(name, all.iter().map(|r| r.name.as_str())) {
                diagnostic = diagnostic.help(format!("did you mean `{close}`?"));
            }
            self.out.push(diagnostic);
            return;
        }
        let here: Vec<&LayoutRow> = rows
            .iter()
            .copied()
            .filter(|r| position.matches(r))
            .collect();
        if here.is_empty() {
            let mut places: Vec<String> = rows
                .iter()
                .flat_map(|r| r.positions.iter())
                .map(|p| describe(p))
                .collect();
            places.sort();
            places.dedup();
            let shown = rows[0].name.as_str();
            let mut diagnostic = Diagnostic::new(
                &INVALID_LAYOUT_QUALIFIER,
                span,
                format!("`{shown}` cannot qualify {}", position.describe()),
            );
            if places.is_empty() {
                diagnostic =
                    diagnostic.note(format!("`{shown}` qualifies `const` declarations only"));
            } else {
                diagnostic = diagnostic.note(format!("`{shown}` qualifies {}", places.join(", ")));
            }
            if places.iter().any(|p| p.starts_with("`layout("))
                && rows
                    .iter()
                    .all(|r| r.positions.iter().all(|p| p.ends_with("default")))
            {
                let storage = match position {
                    Position::At(words) => words.split(' ').next().unwrap_or("in").to_owned(),
                    _ => "in".to_owned(),
                };
                diagnostic = diagnostic.help(format!(
                    "declare it on its own: `layout({shown}) {storage};`"
                ));
            }
            self.out.push(diagnostic);
            return;
        }
        let stage = context.stage.map(Stage::name);
        let staged: Vec<&LayoutRow> = here
            .iter()
            .copied()
            .filter(|r| {
                stage.is_none_or(|s| {
                    r.presence.stages.is_empty() || r.presence.stages.iter().any(|x| x == s)
                })
            })
            .collect();
        if staged.is_empty() {
            let mut stages: Vec<String> = here
                .iter()
                .flat_map(|r| r.presence.stages.iter().cloned())
                .collect();
            stages.sort();
            stages.dedup();
            let shown = here[0].name.as_str();
            self.out.push(
                Diagnostic::new(
                    &INVALID_LAYOUT_QUALIFIER,
                    span,
                    format!(
                        "`{shown}` cannot qualify {} in a {} shader",
                        position.describe(),
                        stage.unwrap_or("this")
                    ),
                )
                .note(format!(
                    "there it exists only in {} shaders",
                    stages.join(" and ")
                )),
            );
            return;
        }
        let target = names::target(context, &context.enabled_extensions);
        let mut reasons: Vec<Missing> = Vec::new();
        let mut vulkan_only = None;
        let mut legal = None;
        for row in &staged {
            match row.presence.available(&target) {
                Ok(()) if row.vulkan_only && !context.settings.vulkan => vulkan_only = Some(*row),
                Ok(()) => {
                    legal = Some(*row);
                    break;
                }
                Err(missing) => reasons.push(missing),
            }
        }
        let Some(row) = legal else {
            let shown = staged[0].name.as_str();
            if let Some(row) = vulkan_only.filter(|_| reasons.is_empty()) {
                self.out.push(
                    Diagnostic::new(
                        &INVALID_LAYOUT_QUALIFIER,
                        span,
                        format!("`{}` exists only when compiling for Vulkan", row.name),
                    )
                    .note("GL_KHR_vulkan_glsl defines it; OpenGL compilers reject it")
                    .help("pass `--target-env vulkan` (or set `target-env = \"vulkan\"` in `glint.toml`) if these shaders are for Vulkan"),
                );
                return;
            }
            // An uncatalogued extension may bring it (no false errors).
            if names::uncatalogued_extension(&context.enabled_extensions).is_some() {
                return;
            }
            // Desktop GLSL's layouts stand with `in`/`out` (GLSL 3.30 §4.3.8).
            let legacy = match &position {
                Position::At(word)
                    if !context.version.is_es() && (word == "attribute" || word == "varying") =>
                {
                    Some(word.as_str())
                }
                _ => None,
            };
            if let Some(word) = legacy {
                let instead = if word == "attribute"
                    || context.stage == Some(crate::syntax::Stage::Fragment)
                {
                    "in"
                } else {
                    "out"
                };
                self.out.push(
                    Diagnostic::new(
                        &INVALID_LAYOUT_QUALIFIER,
                        span,
                        format!("`{shown}` on {}", position.describe()),
                    )
                    .note("a layout qualifier stands with `in`, `out`, `uniform` or `buffer`, never with `attribute` or `varying`")
                    .help(format!("declare it `{instead}`")),
                );
                return;
            }
            let diagnostic = Diagnostic::new(
                &INVALID_LAYOUT_QUALIFIER,
                span,
                format!(
                    "`{shown}` on {} is not available in {}",
                    position.describe(),
                    names::spelled(context)
                ),
            );
            let mut extensions: Vec<String> = staged
                .iter()
                .flat_map(|r| r.presence.extensions.iter().cloned())
                .collect();
            extensions.sort();
            extensions.dedup();
            reasons.dedup();
            self.out.push(names::explain_missing(
                diagnostic,
                shown,
                &reasons,
                context,
                &extensions,
            ));
            return;
        };
        if let Some(only) = &row.only_on {
            if self.declared.as_deref() != Some(only.as_str()) {
                self.out.push(
                    Diagnostic::new(
                        &INVALID_LAYOUT_QUALIFIER,
                        span,
                        format!("`{}` qualifies only a redeclaration of `{only}`", row.name),
                    )
                    .note(row.presence.spec.clone())
                    .help(format!("put it on a redeclaration of `{only}`")),
                );
                return;
            }
        }
        self.value(row, value, span);
    }

    fn value(&mut self, row: &LayoutRow, value: Option<&ast::Expr>, span: crate::syntax::Span) {
        let name = row.name.as_str();
        match (row.value.as_str(), value) {
            ("int", None) => self.out.push(
                Diagnostic::new(
                    &INVALID_LAYOUT_QUALIFIER,
                    span,
                    format!("`{name}` needs a value"),
                )
                .help(format!("write `{name} = N`")),
            ),
            ("none", Some(expr)) => self.out.push(
                Diagnostic::new(
                    &INVALID_LAYOUT_QUALIFIER,
                    node_span(expr),
                    format!("`{name}` takes no value"),
                )
                .help(format!("write `{name}` alone")),
            ),
            ("int", Some(expr)) => {
                if matches!(
                    expr.content,
                    ast::ExprData::FloatConst(_)
                        | ast::ExprData::DoubleConst(_)
                        | ast::ExprData::BoolConst(_)
                ) {
                    self.out.push(
                        Diagnostic::new(
                            &INVALID_LAYOUT_QUALIFIER,
                            node_span(expr),
                            format!("`{name}` needs an integer value"),
                        )
                        .note(format!(
                            "layout values are integers ({})",
                            row.presence.spec
                        ))
                        .help(format!("write `{name} = N` with an integer `N`")),
                    );
                    return;
                }
                // Float and boolean literals were refused above.
                if !consteval::is_literal(expr) && !self.expressions {
                    self.out.push(
                        Diagnostic::new(
                            &INVALID_LAYOUT_QUALIFIER,
                            node_span(expr),
                            format!("`{name}` is given an expression, not an integer literal"),
                        )
                        .note("layout values are integer literals before GLSL 4.40 (and in GLSL ES); constant expressions arrive with GLSL 4.40 and GL_ARB_enhanced_layouts")
                        .help("write the value as an integer literal, or enable `GL_ARB_enhanced_layouts`"),
                    );
                    return;
                }
                // A constant expression is judged by its folded value.
                let folded = || {
                    self.context
                        .folded
                        .get(&crate::sema::ids::NodeId::of(expr))
                        .and_then(|v| v.integer())
                };
                let literal = consteval::literal_integer(expr);
                let Some(n) = literal.or_else(folded) else {
                    return;
                };
                let low = row.min.is_some_and(|min| n < min);
                let high = row.max.is_some_and(|max| n > max);
                if low || high {
                    let range = match (row.min, row.max) {
                        (Some(min), Some(max)) => format!("from {min} to {max}"),
                        (Some(min), None) => format!("at least {min}"),
                        (None, Some(max)) => format!("at most {max}"),
                        (None, None) => unreachable!("a bound was crossed"),
                    };
                    self.out.push(
                        Diagnostic::new(
                            &INVALID_LAYOUT_QUALIFIER,
                            node_span(expr),
                            match literal {
                                Some(_) => format!("`{name} = {n}` is out of range"),
                                None => format!(
                                    "`{name} = {}` is {n}, out of range",
                                    self.context.text_at(node_span(expr))
                                ),
                            },
                        )
                        .note(format!("`{name}` must be {range} ({})", row.presence.spec)),
                    );
                }
            }
            _ => {}
        }
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(unit) = &context.parse.unit else {
        return;
    };
    let stage = context.stage;
    let target = names::target(context, &context.enabled_extensions);
    let expressions =
        crate::sema::builtins::builtins().feature("layout-constant-expressions", &target);
    let mut judge = Judge {
        context,
        out,
        declared: None,
        expressions,
    };
    for external in &unit.0 {
        let ast::ExternalDeclarationData::Declaration(declaration) = &external.content else {
            continue;
        };
        match &declaration.content {
            ast::DeclarationData::InitDeclaratorList(list) => {
                let Some(qualifier) = &list.head.ty.qualifier else {
                    continue;
                };
                if layouts(qualifier).next().is_none() {
                    continue;
                }
                let position = if qualifier
                    .qualifiers
                    .iter()
                    .any(|q| matches!(q.content, ast::TypeQualifierSpecData::Storage(_)))
                {
                    match storage(qualifier, stage) {
                        Some(position) => position,
                        None => continue,
                    }
                } else if list.head.name.is_none() {
                    // `layout(...) gl_FragCoord;`-style redeclarations without storage.
                    continue;
                } else {
                    Position::Bare
                };
                judge.declared = list
                    .head
                    .name
                    .as_ref()
                    .map(|n| context.parse.renames.original(&n.0).to_owned());
                judge.qualifier(qualifier, &position);
                judge.declared = None;
            }
            ast::DeclarationData::TypeOnly(qualifier) => {
                if let Some(Position::At(word)) = storage(qualifier, stage) {
                    judge.qualifier(qualifier, &Position::At(format!("{word} default")));
                }
            }
            ast::DeclarationData::Block(block) => {
                let Some(Position::At(word)) = storage(&block.qualifier, stage) else {
                    continue;
                };
                judge.qualifier(&block.qualifier, &Position::At(format!("{word} block")));
                for field in &block.fields {
                    if let Some(qualifier) = &field.qualifier {
                        judge.qualifier(qualifier, &Position::At(format!("{word} member")));
                    }
                }
            }
            _ => {}
        }
    }
}
