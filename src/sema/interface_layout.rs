//! The layout of a stage's interface that the `component` and transform
//! feedback qualifiers give (GLSL 4.60 §4.4.1, §4.4.2 and §4.4.2.1, from
//! GL_ARB_enhanced_layouts): which components of a location a declaration
//! consumes, and which bytes of which transform feedback buffer each captured
//! output takes. The result is a list of typed problems, each a rule the
//! specification makes a compile-time error; the rules word them.
//!
//! Layout values may be constant expressions over implementation limits
//! (`xfb_buffer = gl_MaxTransformFeedbackBuffers`). The walk runs once with
//! each limit at its minimum (`rules/builtins/variables.toml`) and once with
//! every limit far larger, and keeps a problem only when both runs find it: a
//! problem that a larger implementation would not have is not one the
//! specification requires every compiler to report.

use std::collections::HashMap;

use crate::syntax::{ast, Span};

use super::consteval::{self, Value};
use super::resolve::node_span;

/// What a problem is about.
#[derive(Debug, Clone, PartialEq)]
pub enum Problem {
    /// `component` without `location` on the same declaration.
    ComponentWithoutLocation,
    /// `component` on a matrix, a structure, or an array of either.
    ComponentOnAggregate { matrix: bool },
    /// `component` on a `dvec3` or `dvec4`.
    ComponentOnWideDouble,
    /// A `double` or `dvec2` starting at component 1 or 3.
    OddDoubleComponent { component: i64 },
    /// Components `component` to `last` are used, past component 3.
    ComponentOverflow { component: i64, last: i64 },
    /// An `xfb_buffer` that is negative or not below
    /// `gl_MaxTransformFeedbackBuffers` (`last` counts the buffers an array of
    /// blocks needs).
    BufferOutOfRange { buffer: i64, last: i64 },
    /// A block member's `xfb_buffer` differs from its block's.
    MemberBuffer {
        member: i64,
        block: i64,
        block_span: Span,
    },
    /// A block member's `stream` differs from its block's (the block's own,
    /// or the current default stream of `layout(stream = N) out;`).
    MemberStream {
        member: i64,
        block: i64,
        block_span: Span,
    },
    /// A second, different `xfb_stride` for one buffer.
    StrideMismatch {
        buffer: i64,
        stride: i64,
        first: i64,
        first_span: Span,
    },
    /// A stride that is not a multiple of 4 (8 when the buffer captures doubles).
    StrideAlignment { stride: i64, multiple: i64 },
    /// A stride (declared, or implied by the captures) past
    /// `gl_MaxTransformFeedbackInterleavedComponents` × 4 bytes.
    StrideTooLarge {
        buffer: i64,
        stride: i64,
        declared: bool,
    },
    /// An `xfb_offset` that is not a multiple of its first component's size.
    OffsetAlignment { offset: i64, multiple: i64 },
    /// A capture that ends past its buffer's declared stride.
    Overflow {
        buffer: i64,
        end: i64,
        stride: i64,
        stride_span: Span,
    },
    /// Two captures that share bytes of one buffer.
    Overlap {
        buffer: i64,
        other: Span,
        other_name: String,
    },
}

/// One problem, at the qualifier or declaration it is about.
#[derive(Debug, Clone, PartialEq)]
pub struct Finding {
    pub span: Span,
    /// The declared name, when the problem is about a variable or member.
    pub name: Option<String>,
    pub problem: Problem,
}

impl Finding {
    /// Whether the problem is about `component` (the rest are transform feedback).
    pub fn is_component(&self) -> bool {
        matches!(
            self.problem,
            Problem::ComponentWithoutLocation
                | Problem::ComponentOnAggregate { .. }
                | Problem::ComponentOnWideDouble
                | Problem::OddDoubleComponent { .. }
                | Problem::ComponentOverflow { .. }
        )
    }
}

/// The problems of one translation unit, in source order.
pub fn analyse(unit: &ast::TranslationUnit) -> Vec<Finding> {
    let structs = structs(unit);
    let [low, high] = consteval::ImplementationLimits::FACTORS;
    let low = Walk::run(unit, &structs, low);
    let high = Walk::run(unit, &structs, high);
    low.into_iter()
        .filter(|finding| {
            high.iter().any(|other| {
                other.span == finding.span
                    && std::mem::discriminant(&other.problem)
                        == std::mem::discriminant(&finding.problem)
            })
        })
        .collect()
}

/// The shape of a value for counting components and bytes.
#[derive(Debug, Clone)]
enum Shape {
    /// `count` components of `bytes` each (4, or 8 for doubles); a matrix
    /// counts all its components.
    Leaf {
        bytes: i64,
        count: i64,
        matrix: bool,
    },
    Array(Box<Shape>, Option<i64>),
    Struct(Vec<Shape>),
}

impl Shape {
    fn has_double(&self) -> bool {
        match self {
            Shape::Leaf { bytes, .. } => *bytes == 8,
            Shape::Array(element, _) => element.has_double(),
            Shape::Struct(members) => members.iter().any(Shape::has_double),
        }
    }

    fn first_component_bytes(&self) -> Option<i64> {
        match self {
            Shape::Leaf { bytes, .. } => Some(*bytes),
            Shape::Array(element, _) => element.first_component_bytes(),
            Shape::Struct(members) => members.first()?.first_component_bytes(),
        }
    }

    /// Where the value ends when its first component is placed at `offset`
    /// (each component aligned to its size, §4.4.2.1), or `None` when a size
    /// is unknown.
    fn end(&self, offset: i64) -> Option<i64> {
        let end = match self {
            Shape::Leaf { bytes, count, .. } => align(offset, *bytes) + bytes * count,
            Shape::Array(element, size) => {
                let mut at = offset;
                for _ in 0..(*size)? {
                    at = element.end(at)?;
                }
                at
            }
            Shape::Struct(members) => {
                let mut at = offset;
                for member in members {
                    at = member.end(at)?;
                }
                at
            }
        };
        Some(
            if self.has_double() && !matches!(self, Shape::Leaf { .. }) {
                align(end, 8)
            } else {
                end
            },
        )
    }
}

fn align(offset: i64, to: i64) -> i64 {
    offset.div_euclid(to) * to + if offset.rem_euclid(to) == 0 { 0 } else { to }
}

fn leaf(ty: &ast::TypeSpecifierNonArrayData) -> Option<Shape> {
    use ast::TypeSpecifierNonArrayData as T;
    let (bytes, count, matrix) = match ty {
        T::Float | T::Int | T::UInt | T::Bool => (4, 1, false),
        T::Double => (8, 1, false),
        T::Vec2 | T::IVec2 | T::UVec2 | T::BVec2 => (4, 2, false),
        T::Vec3 | T::IVec3 | T::UVec3 | T::BVec3 => (4, 3, false),
        T::Vec4 | T::IVec4 | T::UVec4 | T::BVec4 => (4, 4, false),
        T::DVec2 => (8, 2, false),
        T::DVec3 => (8, 3, false),
        T::DVec4 => (8, 4, false),
        T::Mat2 | T::Mat22 => (4, 4, true),
        T::Mat3 | T::Mat33 => (4, 9, true),
        T::Mat4 | T::Mat44 => (4, 16, true),
        T::Mat23 | T::Mat32 => (4, 6, true),
        T::Mat24 | T::Mat42 => (4, 8, true),
        T::Mat34 | T::Mat43 => (4, 12, true),
        T::DMat2 | T::DMat22 => (8, 4, true),
        T::DMat3 | T::DMat33 => (8, 9, true),
        T::DMat4 | T::DMat44 => (8, 16, true),
        T::DMat23 | T::DMat32 => (8, 6, true),
        T::DMat24 | T::DMat42 => (8, 8, true),
        T::DMat34 | T::DMat43 => (8, 12, true),
        _ => return None,
    };
    Some(Shape::Leaf {
        bytes,
        count,
        matrix,
    })
}

/// The structures the unit declares, by name, as field specifiers.
fn structs(unit: &ast::TranslationUnit) -> HashMap<String, &ast::StructSpecifier> {
    let mut out = HashMap::new();
    for external in &unit.0 {
        let ast::ExternalDeclarationData::Declaration(declaration) = &external.content else {
            continue;
        };
        let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content else {
            continue;
        };
        if let ast::TypeSpecifierNonArrayData::Struct(specifier) = &list.head.ty.ty.ty.content {
            if let Some(name) = &specifier.name {
                out.insert(name.0.to_string(), specifier);
            }
        }
    }
    out
}

struct Walk<'a> {
    structs: &'a HashMap<String, &'a ast::StructSpecifier>,
    /// How much larger than their minimums the implementation limits are.
    factor: i64,
    findings: Vec<Finding>,
    default_buffer: i64,
    /// The stream of outputs declared without one (GLSL 4.60 §4.4.2.2).
    default_stream: i64,
    buffers: HashMap<i64, Buffer>,
}

#[derive(Default)]
struct Buffer {
    strides: Vec<(i64, Span)>,
    captures: Vec<Capture>,
}

struct Capture {
    start: i64,
    end: i64,
    double: bool,
    span: Span,
    name: String,
}

type Limits = consteval::ImplementationLimits;

/// The value of layout qualifier `wanted`, and the span of its id.
fn layout_value(
    qualifier: Option<&ast::TypeQualifier>,
    wanted: &str,
    limits: &Limits,
) -> Option<(Option<i64>, Span)> {
    let (id, value) = consteval::layout_id(qualifier?, wanted)?;
    let value = value.and_then(|e| consteval::eval(e, limits).value()?.integer());
    Some((value, node_span(id)))
}

fn is_output(qualifier: Option<&ast::TypeQualifier>) -> bool {
    direction(qualifier) == Some(true)
}

/// `Some(true)` for `out`, `Some(false)` for `in`.
fn direction(qualifier: Option<&ast::TypeQualifier>) -> Option<bool> {
    qualifier?.qualifiers.iter().find_map(|q| match &q.content {
        ast::TypeQualifierSpecData::Storage(s) => match s.content {
            ast::StorageQualifierData::In => Some(false),
            ast::StorageQualifierData::Out => Some(true),
            _ => None,
        },
        _ => None,
    })
}

impl<'a> Walk<'a> {
    fn run(
        unit: &ast::TranslationUnit,
        structs: &'a HashMap<String, &'a ast::StructSpecifier>,
        factor: i64,
    ) -> Vec<Finding> {
        let mut walk = Walk {
            structs,
            factor,
            findings: Vec::new(),
            default_buffer: 0,
            default_stream: 0,
            buffers: HashMap::new(),
        };
        for external in &unit.0 {
            let ast::ExternalDeclarationData::Declaration(declaration) = &external.content else {
                continue;
            };
            walk.declaration(declaration);
        }
        walk.finish();
        walk.findings
    }

    fn limits(&self) -> Limits {
        Limits {
            factor: self.factor,
        }
    }

    fn limit(&self, name: &str) -> Option<i64> {
        self.limits().limit(name)
    }

    fn shape(
        &self,
        specifier: &ast::TypeSpecifier,
        array: Option<&ast::ArraySpecifier>,
    ) -> Option<Shape> {
        self.shape_depth(specifier, array, 0)
    }

    fn shape_depth(
        &self,
        specifier: &ast::TypeSpecifier,
        array: Option<&ast::ArraySpecifier>,
        depth: usize,
    ) -> Option<Shape> {
        if depth > 16 {
            return None;
        }
        let mut shape = match &specifier.ty.content {
            ast::TypeSpecifierNonArrayData::TypeName(name) => {
                self.struct_shape(self.structs.get(name.0.as_str())?, depth)?
            }
            ast::TypeSpecifierNonArrayData::Struct(s) => self.struct_shape(s, depth)?,
            other => leaf(other)?,
        };
        for dimensions in [specifier.array_specifier.as_ref(), array]
            .into_iter()
            .flatten()
        {
            for dimension in dimensions.dimensions.iter().rev() {
                let size = match &dimension.content {
                    ast::ArraySpecifierDimensionData::Unsized => None,
                    ast::ArraySpecifierDimensionData::ExplicitlySized(e) => {
                        consteval::eval(e, &self.limits()).value()?.integer()
                    }
                };
                shape = Shape::Array(Box::new(shape), size);
            }
        }
        Some(shape)
    }

    fn struct_shape(&self, specifier: &ast::StructSpecifier, depth: usize) -> Option<Shape> {
        let mut members = Vec::new();
        for field in &specifier.fields {
            for ident in &field.identifiers {
                members.push(self.shape_depth(&field.ty, ident.array_spec.as_ref(), depth + 1)?);
            }
        }
        Some(Shape::Struct(members))
    }

    fn push(&mut self, span: Span, name: Option<&ast::Identifier>, problem: Problem) {
        self.findings.push(Finding {
            span,
            name: name.map(|n| n.0.to_string()),
            problem,
        });
    }

    fn declaration(&mut self, declaration: &ast::Declaration) {
        match &declaration.content {
            ast::DeclarationData::TypeOnly(qualifier) => {
                if !is_output(Some(qualifier)) {
                    return;
                }
                let limits = self.limits();
                match layout_value(Some(qualifier), "stream", &limits) {
                    Some((Some(stream), _)) => self.default_stream = stream,
                    Some((None, _)) => self.default_stream = -1,
                    None => {}
                }
                let explicit = layout_value(Some(qualifier), "xfb_buffer", &limits);
                let buffer = match explicit {
                    Some((Some(b), span)) => {
                        self.check_buffer(b, 1, span);
                        self.default_buffer = b;
                        b
                    }
                    Some((None, _)) => return,
                    None => self.default_buffer,
                };
                self.stride(Some(qualifier), buffer);
            }
            ast::DeclarationData::InitDeclaratorList(list) => {
                let qualifier = list.head.ty.qualifier.as_ref();
                self.components(
                    qualifier,
                    None,
                    &list.head.ty.ty,
                    list.head.array_specifier.as_ref(),
                    list.head.name.as_ref(),
                );
                if !is_output(qualifier) {
                    return;
                }
                let limits = self.limits();
                let buffer = match layout_value(qualifier, "xfb_buffer", &limits) {
                    Some((Some(b), span)) => {
                        self.check_buffer(b, 1, span);
                        b
                    }
                    Some((None, _)) => return,
                    None => self.default_buffer,
                };
                self.stride(qualifier, buffer);
                if let Some((Some(offset), span)) = layout_value(qualifier, "xfb_offset", &limits) {
                    let Some(name) = &list.head.name else {
                        return;
                    };
                    let Some(shape) =
                        self.shape(&list.head.ty.ty, list.head.array_specifier.as_ref())
                    else {
                        return;
                    };
                    self.capture(buffer, offset, Some(span), &shape, name);
                }
            }
            ast::DeclarationData::Block(block) => self.block(block),
            _ => {}
        }
    }

    /// Members with a `stream` other than their block's. A stream folded to
    /// nothing (`-1`: unknown) is not judged.
    fn member_streams(&mut self, block: &ast::Block, limits: &Limits) {
        let (stream, block_span) = match layout_value(Some(&block.qualifier), "stream", limits) {
            Some((Some(s), span)) => (s, span),
            Some((None, _)) => return,
            None => (self.default_stream, node_span(&block.name)),
        };
        if stream < 0 {
            return;
        }
        for field in &block.fields {
            if let Some((Some(member), span)) =
                layout_value(field.qualifier.as_ref(), "stream", limits)
            {
                if member != stream {
                    self.push(
                        span,
                        field.identifiers.first().map(|i| &i.ident),
                        Problem::MemberStream {
                            member,
                            block: stream,
                            block_span,
                        },
                    );
                }
            }
        }
    }

    fn block(&mut self, block: &ast::Block) {
        let qualifier = Some(&block.qualifier);
        let limits = self.limits();
        let block_location = layout_value(qualifier, "location", &limits).is_some();
        for field in &block.fields {
            for ident in &field.identifiers {
                self.components(
                    field.qualifier.as_ref(),
                    Some(block_location),
                    &field.ty,
                    ident.array_spec.as_ref(),
                    Some(&ident.ident),
                );
            }
        }
        if !is_output(qualifier) {
            return;
        }
        self.member_streams(block, &limits);
        let instances = match block
            .identifier
            .as_ref()
            .and_then(|i| i.array_spec.as_ref())
        {
            None => Some(1),
            Some(array) => match array.dimensions.first().map(|d| &d.content) {
                Some(ast::ArraySpecifierDimensionData::ExplicitlySized(e)) => {
                    consteval::eval(e, &limits).value().and_then(Value::integer)
                }
                _ => None,
            },
        };
        let (buffer, block_span) = match layout_value(qualifier, "xfb_buffer", &limits) {
            Some((Some(b), span)) => {
                self.check_buffer(b, instances.unwrap_or(1), span);
                (b, span)
            }
            Some((None, _)) => return,
            None => (self.default_buffer, node_span(&block.name)),
        };
        self.stride(qualifier, buffer);
        // The block's offset places its first member (and is judged there).
        let mut pending = match layout_value(qualifier, "xfb_offset", &limits) {
            Some((Some(offset), span)) => Some((offset, span)),
            Some((None, _)) => return,
            None => None,
        };
        // Without an offset on the block, only members with their own are captured.
        let whole = pending.is_some();
        let mut next: Option<i64> = None;
        for field in &block.fields {
            let member_qualifier = field.qualifier.as_ref();
            if let Some((Some(member), span)) =
                layout_value(member_qualifier, "xfb_buffer", &limits)
            {
                if member != buffer {
                    self.push(
                        span,
                        field.identifiers.first().map(|i| &i.ident),
                        Problem::MemberBuffer {
                            member,
                            block: buffer,
                            block_span,
                        },
                    );
                }
            }
            self.stride(member_qualifier, buffer);
            match layout_value(member_qualifier, "xfb_offset", &limits) {
                Some((Some(offset), span)) => pending = Some((offset, span)),
                Some((None, _)) => return,
                None => {}
            }
            for ident in &field.identifiers {
                let Some(shape) = self.shape(&field.ty, ident.array_spec.as_ref()) else {
                    return;
                };
                let (start, judged) = match pending.take() {
                    Some((offset, span)) => (offset, Some(span)),
                    None => match next {
                        Some(at) if whole => {
                            (align(at, shape.first_component_bytes().unwrap_or(4)), None)
                        }
                        _ => continue,
                    },
                };
                let mut end = None;
                for instance in 0..instances.unwrap_or(1) {
                    let judged = if instance == 0 { judged } else { None };
                    end = self.capture(buffer + instance, start, judged, &shape, &ident.ident);
                }
                next = end;
            }
        }
    }

    /// Records `shape` captured at `offset` of `buffer`; returns where it ends.
    /// `judged` is the span of an explicit offset, whose alignment is checked.
    fn capture(
        &mut self,
        buffer: i64,
        offset: i64,
        judged: Option<Span>,
        shape: &Shape,
        name: &ast::Identifier,
    ) -> Option<i64> {
        let double = shape.has_double();
        if let Some(span) = judged {
            let multiple = if double {
                8
            } else {
                shape.first_component_bytes().unwrap_or(4)
            };
            if offset.rem_euclid(multiple) != 0 {
                self.push(
                    span,
                    Some(name),
                    Problem::OffsetAlignment { offset, multiple },
                );
                return None;
            }
        }
        let end = shape.end(offset)?;
        self.buffers
            .entry(buffer)
            .or_default()
            .captures
            .push(Capture {
                start: offset,
                end,
                double,
                span: node_span(name),
                name: name.0.to_string(),
            });
        Some(end)
    }

    fn check_buffer(&mut self, buffer: i64, count: i64, span: Span) {
        let Some(max) = self.limit("gl_MaxTransformFeedbackBuffers") else {
            return;
        };
        let last = buffer + count - 1;
        if buffer < 0 || last >= max {
            self.push(span, None, Problem::BufferOutOfRange { buffer, last });
        }
    }

    fn stride(&mut self, qualifier: Option<&ast::TypeQualifier>, buffer: i64) {
        if let Some((Some(stride), span)) = layout_value(qualifier, "xfb_stride", &self.limits()) {
            self.buffers
                .entry(buffer)
                .or_default()
                .strides
                .push((stride, span));
        }
    }

    fn finish(&mut self) {
        let Some(max_components) = self.limit("gl_MaxTransformFeedbackInterleavedComponents")
        else {
            return;
        };
        let mut numbers: Vec<i64> = self.buffers.keys().copied().collect();
        numbers.sort_unstable();
        let mut found = Vec::new();
        for number in numbers {
            let buffer = &self.buffers[&number];
            let double = buffer.captures.iter().any(|c| c.double);
            let declared = buffer.strides.first().copied();
            for &(stride, span) in &buffer.strides {
                if let Some((first, first_span)) = declared {
                    if stride != first {
                        found.push(Finding {
                            span,
                            name: None,
                            problem: Problem::StrideMismatch {
                                buffer: number,
                                stride,
                                first,
                                first_span,
                            },
                        });
                        continue;
                    }
                }
                // "A compile-time or link-time error": a buffer this unit does
                // not capture into is judged when the program is linked.
                let multiple = if double { 8 } else { 4 };
                if stride.rem_euclid(multiple) != 0 && !buffer.captures.is_empty() {
                    found.push(Finding {
                        span,
                        name: None,
                        problem: Problem::StrideAlignment { stride, multiple },
                    });
                } else if stride > max_components * 4 && Some(span) == declared.map(|d| d.1) {
                    found.push(Finding {
                        span,
                        name: None,
                        problem: Problem::StrideTooLarge {
                            buffer: number,
                            stride,
                            declared: true,
                        },
                    });
                }
            }
            for (i, capture) in buffer.captures.iter().enumerate() {
                if let Some((stride, stride_span)) = declared {
                    if capture.end > stride {
                        found.push(Finding {
                            span: capture.span,
                            name: Some(capture.name.clone()),
                            problem: Problem::Overflow {
                                buffer: number,
                                end: capture.end,
                                stride,
                                stride_span,
                            },
                        });
                        continue;
                    }
                }
                if let Some(other) = buffer.captures[..i]
                    .iter()
                    .find(|o| capture.start < o.end && o.start < capture.end)
                {
                    found.push(Finding {
                        span: capture.span,
                        name: Some(capture.name.clone()),
                        problem: Problem::Overlap {
                            buffer: number,
                            other: other.span,
                            other_name: other.name.clone(),
                        },
                    });
                }
            }
            if declared.is_none() {
                if let Some(widest) = buffer.captures.iter().max_by_key(|c| c.end) {
                    let stride = if double {
                        align(widest.end, 8)
                    } else {
                        widest.end
                    };
                    if stride > max_components * 4 {
                        found.push(Finding {
                            span: widest.span,
                            name: Some(widest.name.clone()),
                            problem: Problem::StrideTooLarge {
                                buffer: number,
                                stride,
                                declared: false,
                            },
                        });
                    }
                }
            }
        }
        self.findings.extend(found);
    }

    /// The `component` rules of one variable or block member. `block_location`
    /// is `Some(whether the block has a location)` for members.
    fn components(
        &mut self,
        qualifier: Option<&ast::TypeQualifier>,
        block_location: Option<bool>,
        specifier: &ast::TypeSpecifier,
        array: Option<&ast::ArraySpecifier>,
        name: Option<&ast::Identifier>,
    ) {
        let limits = self.limits();
        let Some((component, span)) = layout_value(qualifier, "component", &limits) else {
            return;
        };
        if block_location.is_none() && direction(qualifier).is_none() {
            return;
        }
        if layout_value(qualifier, "location", &limits).is_none() && block_location != Some(true) {
            self.push(span, name, Problem::ComponentWithoutLocation);
            return;
        }
        let Some(shape) = self.shape(specifier, array) else {
            return;
        };
        let mut element = &shape;
        while let Shape::Array(inner, _) = element {
            element = inner;
        }
        let (bytes, count) = match element {
            Shape::Leaf { matrix: true, .. } => {
                self.push(span, name, Problem::ComponentOnAggregate { matrix: true });
                return;
            }
            Shape::Struct(_) => {
                self.push(span, name, Problem::ComponentOnAggregate { matrix: false });
                return;
            }
            Shape::Leaf { bytes, count, .. } => (*bytes, *count),
            Shape::Array(..) => return,
        };
        let Some(component) = component else {
            return;
        };
        if !(0..4).contains(&component) {
            // Out of range: `invalid-layout-qualifier` reports the value.
            return;
        }
        if bytes == 8 && count > 2 {
            self.push(span, name, Problem::ComponentOnWideDouble);
        } else if bytes == 8 && component % 2 == 1 {
            self.push(span, name, Problem::OddDoubleComponent { component });
        } else {
            let last = component + count * bytes / 4 - 1;
            if last > 3 {
                self.push(span, name, Problem::ComponentOverflow { component, last });
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn align_rounds_up_to_the_multiple() {
        assert_eq!(align(0, 8), 0);
        assert_eq!(align(4, 8), 8);
        assert_eq!(align(12, 4), 12);
        assert_eq!(align(13, 4), 16);
    }

    #[test]
    fn struct_with_a_double_pads_to_eight() {
        let shape = Shape::Struct(vec![
            Shape::Leaf {
                bytes: 4,
                count: 1,
                matrix: false,
            },
            Shape::Leaf {
                bytes: 8,
                count: 1,
                matrix: false,
            },
            Shape::Leaf {
                bytes: 4,
                count: 1,
                matrix: false,
            },
        ]);
        // float at 0, double at 8..16, float at 16..20, padded to 24.
        assert_eq!(shape.end(0), Some(24));
    }
}

/// The `location`s of one input or output block (GLSL 4.60 §4.4.1, §4.4.2):
/// on the block, and on each member.
#[derive(Debug, Clone, PartialEq)]
pub struct BlockLocations {
    /// The block's name as written.
    pub name: String,
    pub name_span: Span,
    pub output: bool,
    /// Qualified `patch`.
    pub patch: bool,
    /// The array dimensions of the instance name (`b[2][3]`: 2).
    pub dimensions: usize,
    /// The block-level `location`.
    pub block_location: Option<Span>,
    /// Each member's name with its `location` id, in declaration order.
    pub members: Vec<MemberLocation>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct MemberLocation {
    pub name: String,
    pub span: Span,
    /// The member's `location` id.
    pub location: Option<Span>,
}

/// The input and output blocks of a translation unit, in source order.
pub fn block_locations(
    unit: &ast::TranslationUnit,
    renames: &crate::syntax::keywords::Renames,
) -> Vec<BlockLocations> {
    use super::qualifiers::Storage;
    let location = |qualifier: Option<&ast::TypeQualifier>| {
        qualifier
            .and_then(|q| consteval::layout_id(q, "location"))
            .map(|(id, _)| node_span(id))
    };
    let mut out = Vec::new();
    for external in &unit.0 {
        let ast::ExternalDeclarationData::Declaration(declaration) = &external.content else {
            continue;
        };
        let ast::DeclarationData::Block(block) = &declaration.content else {
            continue;
        };
        let output = match Storage::of(Some(&block.qualifier)) {
            Some(Storage::In) => false,
            Some(Storage::Out) => true,
            _ => continue,
        };
        let patch = block.qualifier.qualifiers.iter().any(|q| {
            matches!(
                &q.content,
                ast::TypeQualifierSpecData::Storage(s)
                    if s.content == ast::StorageQualifierData::Patch
            )
        });
        let members = block
            .fields
            .iter()
            .flat_map(|field| {
                let at = location(field.qualifier.as_ref());
                field
                    .identifiers
                    .iter()
                    .map(move |identifier| MemberLocation {
                        name: renames.original(&identifier.ident.0).to_owned(),
                        span: node_span(&identifier.ident),
                        location: at,
                    })
            })
            .collect();
        out.push(BlockLocations {
            name: renames.original(&block.name.0).to_owned(),
            name_span: node_span(&block.name),
            output,
            patch,
            dimensions: block
                .identifier
                .as_ref()
                .and_then(|i| i.array_spec.as_ref())
                .map_or(0, |a| a.dimensions.len()),
            block_location: location(Some(&block.qualifier)),
            members,
        });
    }
    out
}
