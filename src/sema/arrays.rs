//! Array shapes the tree declares: where a type or a declaration has more
//! than one array dimension (an array of arrays), which versions before
//! GLSL 4.30 and ESSL 3.10 forbid unless GL_ARB_arrays_of_arrays is enabled
//! (the `arrays-of-arrays` row of `rules/language.toml`).
//!
//! One dimension may come from the type (`vec4[2] x`) and one from the
//! declarator (`x[2]`): both count. A type specifier with several dimensions
//! is found wherever it stands (declarations, parameters, members, return
//! types, constructors).

use glsl_lang::visitor::{Host, Visit, Visitor};

use super::resolve::node_span;
use crate::syntax::{ast, Span};

/// Each place (the declarator, or the type) that declares an array of arrays.
pub fn arrays_of_arrays(unit: &ast::TranslationUnit) -> Vec<Span> {
    let mut finder = Finder { found: Vec::new() };
    unit.visit(&mut finder);
    finder.found
}

struct Finder {
    found: Vec<Span>,
}

fn dimensions(array: Option<&ast::ArraySpecifier>) -> usize {
    array.map_or(0, |a| a.dimensions.len())
}

impl Finder {
    /// A declarator of a type with `type_dimensions` dimensions.
    fn declarator(
        &mut self,
        type_dimensions: usize,
        identifier: &ast::Identifier,
        array: Option<&ast::ArraySpecifier>,
    ) {
        // A type with several dimensions is reported once, as a type.
        if type_dimensions <= 1 && type_dimensions + dimensions(array) > 1 {
            self.found.push(node_span(identifier));
        }
    }
}

impl Visitor for Finder {
    fn visit_type_specifier(&mut self, ty: &ast::TypeSpecifier) -> Visit {
        if dimensions(ty.array_specifier.as_ref()) > 1 {
            self.found.push(node_span(ty));
        }
        Visit::Children
    }

    fn visit_init_declarator_list(&mut self, list: &ast::InitDeclaratorList) -> Visit {
        let type_dimensions = dimensions(list.head.ty.ty.array_specifier.as_ref());
        if let Some(name) = &list.head.name {
            self.declarator(type_dimensions, name, list.head.array_specifier.as_ref());
        }
        for rest in &list.tail {
            self.declarator(
                type_dimensions,
                &rest.ident.ident,
                rest.ident.array_spec.as_ref(),
            );
        }
        Visit::Children
    }

    fn visit_struct_field_specifier(&mut self, field: &ast::StructFieldSpecifier) -> Visit {
        let type_dimensions = dimensions(field.ty.array_specifier.as_ref());
        for identifier in &field.identifiers {
            self.declarator(
                type_dimensions,
                &identifier.ident,
                identifier.array_spec.as_ref(),
            );
        }
        Visit::Children
    }

    fn visit_function_parameter_declarator(
        &mut self,
        declarator: &ast::FunctionParameterDeclarator,
    ) -> Visit {
        let type_dimensions = dimensions(declarator.ty.array_specifier.as_ref());
        self.declarator(
            type_dimensions,
            &declarator.ident.ident,
            declarator.ident.array_spec.as_ref(),
        );
        Visit::Children
    }

    fn visit_block(&mut self, block: &ast::Block) -> Visit {
        if let Some(identifier) = &block.identifier {
            self.declarator(0, &identifier.ident, identifier.array_spec.as_ref());
        }
        Visit::Children
    }
}
