use glsl_lang::visitor::{Host, Visit, Visitor};

use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::lint::names;
use crate::sema::builtins::builtins;
use crate::sema::resolve::node_span;
use crate::syntax::keywords::Renames;
use crate::syntax::{ast, Span, Stage};

declare_rule! {
    /// ## What it does
    /// Reports an array declared without a size where the specification
    /// requires one:
    /// - in GLSL ES, any array without a size or an initializer to take it
    ///   from, except the last member of a `buffer` block (sized at run
    ///   time) and the per-vertex inputs and outputs of tessellation and
    ///   geometry shaders (sized by their layout);
    /// - in every version, an inner dimension of an array of arrays
    ///   (`float a[2][]`): only the outermost may lack a size;
    /// - in every version, an array parameter of a function, an array
    ///   member of a struct, and an array captured with `xfb_offset`.
    ///
    /// Desktop GLSL lets an outermost dimension stay unsized until a later
    /// redeclaration or constant indexing sizes it (`rules/language.toml`,
    /// `implicitly-sized-arrays`).
    ///
    /// ## Why is this bad?
    /// The specification makes each of these a compile error: the compiler
    /// must know the array's size to lay it out.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.frag
    /// #version 300 es
    /// precision mediump float;
    /// uniform vec4 weights[];
    /// out vec4 color;
    /// void main() { color = weights[0]; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.frag
    /// #version 300 es
    /// precision mediump float;
    /// uniform vec4 weights[4];
    /// out vec4 color;
    /// void main() { color = weights[0]; }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.4.2 "Transform Feedback Layout Qualifiers" (`xfb_offset`: "(sized) arrays"); GLSL 4.60 §4.1.9 "Arrays" ("only the outer-most dimension can be lacking a size";
    /// "arrays declared as formal parameters ... must specify a size"); ESSL 3.00 §4.1.9,
    /// ESSL 3.20 §4.1.9 ("an array declaration sized at compile-time which leaves the size of
    /// the array unspecified is an error").
    pub static UNSIZED_ARRAY = {
        code: "GL0223",
        name: "unsized-array",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn unsized_dimensions(
    array: Option<&ast::ArraySpecifier>,
) -> impl Iterator<Item = (usize, Span)> + '_ {
    array.into_iter().flat_map(|a| {
        a.dimensions
            .iter()
            .enumerate()
            .filter(|&(_, d)| matches!(d.content, ast::ArraySpecifierDimensionData::Unsized))
            .map(|(i, d)| (i, node_span(d)))
    })
}

/// Whether a declaration with this qualifier is a per-vertex interface array,
/// sized by the input primitive or the output patch (or a builtin redeclaration).
fn per_vertex(qualifier: Option<&ast::TypeQualifier>, stage: Option<Stage>) -> bool {
    use ast::StorageQualifierData as S;
    let Some(qualifier) = qualifier else {
        return false;
    };
    let storage = |wanted: fn(&S) -> bool| {
        qualifier.qualifiers.iter().any(|q| match &q.content {
            ast::TypeQualifierSpecData::Storage(s) => wanted(&s.content),
            _ => false,
        })
    };
    if storage(|s| matches!(s, S::Patch)) {
        return false;
    }
    let input = storage(|s| matches!(s, S::In | S::Varying));
    let output = storage(|s| matches!(s, S::Out));
    match stage {
        Some(stage) => crate::sema::qualifiers::per_vertex_interface(stage, input, output, false),
        // Unknown stage: do not judge interface arrays.
        None => input || output,
    }
}

struct Finder<'a> {
    renames: &'a Renames,
    stage: Option<Stage>,
    /// GLSL ES: every compile-time array needs its size.
    sized_only: bool,
    found: Vec<(Span, String, String)>,
}

impl Finder<'_> {
    fn declarator(
        &mut self,
        name: &ast::Identifier,
        arrays: [Option<&ast::ArraySpecifier>; 2],
        initialised: bool,
        exempt_outer: bool,
    ) {
        let shown = self.renames.original(&name.0).to_owned();
        if shown.starts_with("gl_") {
            return;
        }
        // The name's dimensions come first (outermost), then the type's.
        let dimensions: Vec<(usize, Span)> = {
            let first = arrays[0].map_or(0, |a| a.dimensions.len());
            unsized_dimensions(arrays[0])
                .chain(unsized_dimensions(arrays[1]).map(|(i, s)| (first + i, s)))
                .collect()
        };
        for (index, span) in dimensions {
            if index > 0 {
                self.found.push((
                    span,
                    format!("only the outermost dimension of `{shown}` may be unsized"),
                    "an array of arrays gets its inner sizes from its declaration; only the outermost can come from a redeclaration, an initializer or the buffer (GLSL 4.60 §4.1.9)".into(),
                ));
            } else if self.sized_only && !initialised && !exempt_outer {
                self.found.push((
                    span,
                    format!("`{shown}` is declared without a size"),
                    "GLSL ES sizes arrays at compile time, from the brackets or an initializer; only the last member of a `buffer` block may be unsized (ESSL 3.20 §4.1.9)".into(),
                ));
            }
        }
    }

    fn block(&mut self, block: &ast::Block) {
        use ast::StorageQualifierData as S;
        let buffer = block.qualifier.qualifiers.iter().any(|q| {
            matches!(&q.content, ast::TypeQualifierSpecData::Storage(s) if matches!(s.content, S::Buffer))
        });
        let last = block.fields.len().saturating_sub(1);
        for (i, field) in block.fields.iter().enumerate() {
            let ids = field.identifiers.len();
            for (j, identifier) in field.identifiers.iter().enumerate() {
                let runtime = buffer && i == last && j + 1 == ids;
                self.declarator(
                    &identifier.ident,
                    [
                        identifier.array_spec.as_ref(),
                        field.ty.array_specifier.as_ref(),
                    ],
                    false,
                    runtime,
                );
            }
        }
        if let Some(instance) = &block.identifier {
            let exempt = per_vertex(Some(&block.qualifier), self.stage);
            self.declarator(
                &instance.ident,
                [instance.array_spec.as_ref(), None],
                false,
                exempt,
            );
        }
    }
}

impl Visitor for Finder<'_> {
    fn visit_init_declarator_list(&mut self, list: &ast::InitDeclaratorList) -> Visit {
        let qualifier = list.head.ty.qualifier.as_ref();
        let exempt = per_vertex(qualifier, self.stage);
        let type_array = list.head.ty.ty.array_specifier.as_ref();
        let captured = qualifier.is_some_and(|q| {
            q.qualifiers.iter().any(|spec| match &spec.content {
                ast::TypeQualifierSpecData::Layout(layout) => layout.ids.iter().any(|id| {
                    matches!(&id.content, ast::LayoutQualifierSpecData::Identifier(n, _)
                        if n.0.eq_ignore_ascii_case("xfb_offset"))
                }),
                _ => false,
            })
        });
        if let (true, Some(name)) = (captured, &list.head.name) {
            let arrays = [list.head.array_specifier.as_ref(), type_array];
            if let Some((_, span)) = unsized_dimensions(arrays[0])
                .chain(unsized_dimensions(arrays[1]))
                .next()
            {
                self.found.push((
                    span,
                    format!("`{}` is captured with `xfb_offset` but has no size", self.renames.original(&name.0)),
                    "transform feedback captures scalars, vectors, matrices, structures and sized arrays of these (GLSL 4.60 §4.4.2, transform feedback layout qualifiers)".into(),
                ));
                return Visit::Children;
            }
        }
        if let Some(name) = &list.head.name {
            self.declarator(
                name,
                [list.head.array_specifier.as_ref(), type_array],
                list.head.initializer.is_some(),
                exempt,
            );
        }
        for rest in &list.tail {
            self.declarator(
                &rest.ident.ident,
                [rest.ident.array_spec.as_ref(), type_array],
                rest.initializer.is_some(),
                exempt,
            );
        }
        Visit::Children
    }

    fn visit_block(&mut self, block: &ast::Block) -> Visit {
        self.block(block);
        Visit::Parent
    }

    fn visit_struct_field_specifier(&mut self, field: &ast::StructFieldSpecifier) -> Visit {
        for identifier in &field.identifiers {
            let arrays = [
                identifier.array_spec.as_ref(),
                field.ty.array_specifier.as_ref(),
            ];
            for (_, span) in unsized_dimensions(arrays[0]).chain(unsized_dimensions(arrays[1])) {
                self.found.push((
                    span,
                    format!(
                        "the struct member `{}` must have a size",
                        self.renames.original(&identifier.ident.0)
                    ),
                    "arrays in structure members must specify a size (GLSL 4.60 §4.1.8)".into(),
                ));
            }
        }
        Visit::Children
    }

    fn visit_function_prototype(&mut self, prototype: &ast::FunctionPrototype) -> Visit {
        for (_, span) in unsized_dimensions(prototype.ty.ty.array_specifier.as_ref()) {
            self.found.push((
                span,
                format!(
                    "the array that `{}` returns must have a size",
                    self.renames.original(&prototype.name.0)
                ),
                "a function's array return type must specify a size (GLSL 4.60 §6.1)".into(),
            ));
        }
        Visit::Children
    }

    fn visit_function_parameter_declaration(
        &mut self,
        parameter: &ast::FunctionParameterDeclaration,
    ) -> Visit {
        let (name, arrays) = match &parameter.content {
            ast::FunctionParameterDeclarationData::Named(_, declarator) => (
                Some(&declarator.ident.ident),
                [
                    declarator.ident.array_spec.as_ref(),
                    declarator.ty.array_specifier.as_ref(),
                ],
            ),
            ast::FunctionParameterDeclarationData::Unnamed(_, ty) => {
                (None, [ty.array_specifier.as_ref(), None])
            }
        };
        for (_, span) in unsized_dimensions(arrays[0]).chain(unsized_dimensions(arrays[1])) {
            let what = name.map_or("an array parameter".to_owned(), |n| {
                format!("the array parameter `{}`", self.renames.original(&n.0))
            });
            self.found.push((
                span,
                format!("{what} must have a size"),
                "arrays declared as function parameters must specify a size (GLSL 4.60 §4.1.9)"
                    .into(),
            ));
        }
        Visit::Parent
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(unit) = &context.parse.unit else {
        return;
    };
    let target = names::target(context, &context.enabled_extensions);
    let mut finder = Finder {
        renames: &context.parse.renames,
        stage: context.stage,
        sized_only: !builtins().feature("implicitly-sized-arrays", &target),
        found: Vec::new(),
    };
    unit.visit(&mut finder);
    for (span, message, note) in finder.found {
        out.push(
            Diagnostic::new(&UNSIZED_ARRAY, span, message)
                .note(note)
                .help(
                "write the size in the brackets, or initialise the array so that its size is known",
            ),
        );
    }
}
