//! Value ranges: for every float or integer value (per vector component) of
//! each function, bounds that contain every value it may take, and flags:
//! whether each bound is *evidence* (values there occur, because the bound
//! comes from the specification's bounds of a built-in input, a literal, a
//! `const`, a constant bound of `max`/`min`/`clamp`, a `glint: range`
//! annotation or the config), whether the range rests on an assumption
//! (texture lookups return unorm values), whether it may be NaN, whether it
//! is known not to be zero, and whether a vector is normalised or a scalar
//! is the dot product of two normalised vectors.
//!
//! The analysis walks the structured tree like `flow::uniformity`: the two
//! sides of an `if` (refined by simple conditions such as `x > 0.0`) meet at
//! its end, a side that leaves by `return`, `discard`, `break` or `continue`
//! does not, and a loop is walked again, with widening, until its entry state
//! stops changing. Functions are analysed one by one; a parameter, a call to
//! a user function and everything it may write become unknown. An unknown
//! value has unbounded bounds and no evidence: the rules never report it.
//!
//! What the rules read is [`Analysis::sites`]: each call of a built-in whose
//! result the specification leaves undefined for some arguments, and each
//! division, keyed by node, with the values of its operands in the state the
//! walk reached there, and [`Analysis::chain`] for why. `docs/numeric.md`
//! says what is sound and what is heuristic.

use std::collections::HashMap;

use crate::sema::ids::NodeId;
use crate::sema::numeric::{numeric_tables, Precision};
use crate::sema::resolve::{node_span, root_variable, Resolution};
use crate::sema::types::{Base, Ty};
use crate::syntax::ast;
use crate::syntax::keywords::Renames;
use crate::syntax::Span;

/// An index into [`Analysis::causes`].
pub type CauseId = usize;

/// One step of a chain that says where a range came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Cause {
    pub span: Span,
    pub text: String,
    pub from: Option<CauseId>,
}

/// What is known of one scalar component.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num {
    /// Bounds of every value the component may take (infinite when unbounded).
    pub lo: f64,
    pub hi: f64,
    /// Values at (or arbitrarily near) `lo` occur: the bound is evidence,
    /// not just a bound. `hi_known` likewise for `hi`.
    pub lo_known: bool,
    pub hi_known: bool,
    /// The range rests on an assumption (texture formats), not on the specification.
    pub assumed: bool,
    /// May be NaN.
    pub nan: bool,
    /// Known not to be zero (a refinement such as `x != 0.0` or `abs(x) > e`).
    pub nonzero: bool,
    /// The dot product of two normalised vectors: in `[-1, 1]` in exact
    /// arithmetic, but rounding may take it past either end.
    pub unit_dot: bool,
    /// Carries the rounding error of an operation (not an input, a literal
    /// or a constant folded exactly).
    pub rounded: bool,
    pub cause: Option<CauseId>,
}

impl Num {
    pub const UNKNOWN: Num = Num {
        lo: f64::NEG_INFINITY,
        hi: f64::INFINITY,
        lo_known: false,
        hi_known: false,
        assumed: false,
        nan: false,
        nonzero: false,
        unit_dot: false,
        rounded: false,
        cause: None,
    };

    pub fn point(x: f64) -> Num {
        Num {
            lo: x,
            hi: x,
            lo_known: true,
            hi_known: true,
            ..Num::UNKNOWN
        }
    }

    fn range(lo: f64, hi: f64, known: bool) -> Num {
        if lo.is_nan() || hi.is_nan() || lo > hi {
            return Num {
                nan: true,
                ..Num::UNKNOWN
            };
        }
        Num {
            lo,
            hi,
            lo_known: known,
            hi_known: known,
            ..Num::UNKNOWN
        }
    }

    /// Both bounds are evidence.
    pub fn known(&self) -> bool {
        self.lo_known && self.hi_known
    }

    /// Zero may occur, with evidence: a bound that is evidence is 0, or the
    /// range spans 0 between two bounds that are. Not for an assumed range.
    pub fn may_reach_zero(&self) -> bool {
        self.may_be_zero()
            && !self.assumed
            && ((self.lo == 0.0 && self.lo_known)
                || (self.hi == 0.0 && self.hi_known)
                || (self.lo_known && self.hi_known))
    }

    /// Values below `bound` occur, with evidence.
    pub fn may_go_below(&self, bound: f64) -> bool {
        self.lo < bound && self.lo_known && !self.assumed
    }

    /// Values above `bound` occur, with evidence.
    pub fn may_go_above(&self, bound: f64) -> bool {
        self.hi > bound && self.hi_known && !self.assumed
    }

    /// Zero is in the range and not excluded by a refinement.
    pub fn may_be_zero(&self) -> bool {
        self.lo <= 0.0 && self.hi >= 0.0 && !self.nonzero
    }

    /// The only value is zero.
    pub fn is_zero(&self) -> bool {
        self.lo == 0.0 && self.hi == 0.0
    }

    /// A range that counts as evidence for a possible hazard: known and not
    /// resting on an assumption.
    pub fn evidence(&self) -> bool {
        self.known() && !self.assumed
    }

    fn join(self, other: Num) -> Num {
        let lo_known = match self.lo.partial_cmp(&other.lo) {
            Some(std::cmp::Ordering::Less) => self.lo_known,
            Some(std::cmp::Ordering::Greater) => other.lo_known,
            _ => self.lo_known || other.lo_known,
        };
        let hi_known = match self.hi.partial_cmp(&other.hi) {
            Some(std::cmp::Ordering::Greater) => self.hi_known,
            Some(std::cmp::Ordering::Less) => other.hi_known,
            _ => self.hi_known || other.hi_known,
        };
        Num {
            lo: self.lo.min(other.lo),
            hi: self.hi.max(other.hi),
            lo_known,
            hi_known,
            assumed: self.assumed || other.assumed,
            nan: self.nan || other.nan,
            nonzero: self.nonzero && other.nonzero,
            unit_dot: self.unit_dot || other.unit_dot,
            rounded: self.rounded || other.rounded,
            cause: self.cause.or(other.cause),
        }
    }

    /// The flags of a result computed from `a` and `b`.
    fn from2(mut self, a: &Num, b: &Num) -> Num {
        let both = a.known() && b.known();
        self.lo_known &= both;
        self.hi_known &= both;
        self.assumed = a.assumed || b.assumed;
        self.nan = self.nan || a.nan || b.nan;
        self.cause = pick_cause(a, b);
        self
    }

    fn from1(mut self, a: &Num) -> Num {
        self.lo_known &= a.known();
        self.hi_known &= a.known();
        self.assumed = a.assumed;
        self.nan = self.nan || a.nan;
        self.cause = a.cause;
        self
    }

    /// Rounds the bounds outward to integers (integer results).
    fn truncated(mut self) -> Num {
        self.lo = self.lo.trunc();
        self.hi = self.hi.trunc();
        self
    }
}

/// The cause of a result: the operand that has one, the one whose range is
/// evidence first.
fn pick_cause(a: &Num, b: &Num) -> Option<CauseId> {
    match (a.cause, b.cause) {
        (Some(x), Some(y)) => Some(if a.known() || !b.known() { x } else { y }),
        (x, y) => x.or(y),
    }
}

/// What is known of one value: its components (none for what the analysis
/// does not model: matrices, structs, arrays, opaque types).
#[derive(Debug, Clone, PartialEq)]
pub struct Value {
    pub components: Vec<Num>,
    /// A vector of length 1, up to rounding (the result of `normalize`).
    pub unit: bool,
    /// A vector known not to be the zero vector (a refinement such as `length(v) > 0.0`).
    pub nonzero: bool,
    /// The precision the value is computed at (GLSL ES only; `None` for
    /// literals and constructors of them, and in desktop GLSL).
    pub precision: Option<Precision>,
    /// A fragment shader input interpolated across the primitive, read
    /// unchanged (not normalised since): the cause says where it is declared.
    pub interpolated: Option<CauseId>,
}

impl Value {
    fn scalar(num: Num) -> Value {
        Value::of(vec![num])
    }

    fn of(components: Vec<Num>) -> Value {
        Value {
            components,
            unit: false,
            nonzero: false,
            precision: None,
            interpolated: None,
        }
    }

    fn at_precision(mut self, precision: Option<Precision>) -> Value {
        self.precision = precision;
        self
    }

    fn unknown(width: usize) -> Value {
        Value::of(vec![Num::UNKNOWN; width])
    }

    fn opaque() -> Value {
        Value::of(Vec::new())
    }

    fn join(&self, other: &Value) -> Value {
        if self.components.len() != other.components.len() {
            return Value::unknown(0);
        }
        Value {
            components: self
                .components
                .iter()
                .zip(&other.components)
                .map(|(a, b)| a.join(*b))
                .collect(),
            unit: self.unit && other.unit,
            nonzero: self.nonzero && other.nonzero,
            precision: self.precision.max(other.precision),
            interpolated: self.interpolated.and(other.interpolated),
        }
    }

    /// Component `i`, broadcasting a scalar (unknown past the end).
    pub fn at(&self, i: usize) -> Num {
        match self.components.len() {
            0 => Num::UNKNOWN,
            1 => self.components[0],
            n if i < n => self.components[i],
            _ => Num::UNKNOWN,
        }
    }

    /// Every component may be zero at once (the zero vector is in the range).
    pub fn may_be_zero_vector(&self) -> bool {
        !self.nonzero
            && !self.components.is_empty()
            && self.components.iter().all(|c| c.lo <= 0.0 && c.hi >= 0.0)
    }
}

/// What a site is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SiteKind {
    /// A call of a built-in function, by name.
    Call(String),
    /// `a / b` or `a /= b` (operands: dividend, divisor).
    Divide,
    /// `a - b` or `a -= b` whose operands' ranges are evidence, of the same
    /// sign, one of them rounded: where cancellation may lose bits.
    Subtract,
    /// An arithmetic operator (`+`, `-`, `*`, `/`) computed at `mediump` or
    /// `lowp` in GLSL ES (its result is [`Site::result`]).
    Operation(&'static str),
}

impl SiteKind {
    /// Sites of different kinds may share a node (`a / b` is a division and
    /// a `mediump` operation).
    fn key(&self) -> u8 {
        match self {
            SiteKind::Call(_) => 0,
            SiteKind::Divide => 1,
            SiteKind::Subtract => 2,
            SiteKind::Operation(_) => 3,
        }
    }
}

/// An operation the hazard rules judge, with its operands' values.
#[derive(Debug, Clone, PartialEq)]
pub struct Site {
    pub node: NodeId,
    pub span: Span,
    pub kind: SiteKind,
    pub operands: Vec<Value>,
    /// The operands' spans.
    pub operand_spans: Vec<Span>,
    /// The operation's result (for the overflow and cancellation rules).
    pub result: Value,
}

#[derive(Debug, Clone, Default)]
pub struct Analysis {
    pub causes: Vec<Cause>,
    /// In the order the walk first reached them.
    pub sites: Vec<Site>,
}

impl Analysis {
    /// The steps of a cause chain, from the value back to where its range came from.
    pub fn chain(&self, start: Option<CauseId>) -> Vec<(Span, String)> {
        let mut steps: Vec<(Span, String)> = Vec::new();
        let mut current = start;
        while let Some(id) = current {
            if steps.len() >= 8 {
                break;
            }
            let cause = &self.causes[id];
            if !steps
                .iter()
                .any(|(span, text)| *span == cause.span && *text == cause.text)
            {
                steps.push((cause.span, cause.text.clone()));
            }
            current = cause.from.filter(|&from| from < id);
        }
        steps
    }
}

/// A range given for a global by name (an annotation or the config).
#[derive(Debug, Clone, PartialEq)]
pub struct GivenRange {
    pub name: String,
    pub lo: f64,
    pub hi: f64,
    /// Where it was given (for the cause chain): `glint.toml` or the comment.
    pub origin: String,
}

/// `// glint: range(NAME, LO, HI)` comments in a shader's text.
pub fn annotations(text: &str) -> Vec<GivenRange> {
    let mut out = Vec::new();
    for line in text.lines() {
        let Some(position) = line.find("glint: range(") else {
            continue;
        };
        if !line[..position].contains("//") && !line[..position].contains("/*") {
            continue;
        }
        let rest = &line[position + "glint: range(".len()..];
        let Some(end) = rest.find(')') else {
            continue;
        };
        let parts: Vec<&str> = rest[..end].split(',').map(str::trim).collect();
        if let [name, lo, hi] = parts[..] {
            let (Ok(lo), Ok(hi)) = (lo.parse::<f64>(), hi.parse::<f64>()) else {
                continue;
            };
            if lo <= hi && !name.is_empty() {
                out.push(GivenRange {
                    name: name.to_owned(),
                    lo,
                    hi,
                    origin: "the `glint: range` annotation".to_owned(),
                });
            }
        }
    }
    out
}

/// Nested `&&`, `||` and `!` a condition is refined through.
const REFINE_DEPTH: usize = 8;

/// Statement visits (and loop walks, by the size of their state) per shader
/// before the analysis gives up (no sites): far more than the largest
/// shaders of the corpora need.
const STATEMENT_BUDGET: usize = 200_000;

/// What the analysis needs to know of the shader beyond its tree: the
/// language (precisions count only in GLSL ES) and the stage (only fragment
/// inputs are interpolated).
#[derive(Debug, Clone, Copy, Default)]
pub struct ShaderFacts {
    pub es: bool,
    pub version: u16,
    pub stage: Option<crate::syntax::stage::Stage>,
}

/// Runs the analysis over every function of a parsed shader, as desktop
/// GLSL of an unknown stage.
pub fn analyse(
    unit: &ast::TranslationUnit,
    resolution: &Resolution,
    renames: &Renames,
    types: &crate::sema::ids::NodeMap<Ty>,
    given: &[GivenRange],
) -> Analysis {
    analyse_shader(
        unit,
        resolution,
        renames,
        types,
        given,
        ShaderFacts::default(),
    )
}

/// Runs the analysis over every function of a parsed shader.
pub fn analyse_shader(
    unit: &ast::TranslationUnit,
    resolution: &Resolution,
    renames: &Renames,
    types: &crate::sema::ids::NodeMap<Ty>,
    given: &[GivenRange],
    shader: ShaderFacts,
) -> Analysis {
    let stage_name = shader.stage.map(|s| s.name()).unwrap_or("");
    let mut walker = Walker {
        resolution,
        renames,
        types,
        shader,
        given: given.to_vec(),
        declared: HashMap::new(),
        interpolated_inputs: HashMap::new(),
        default_float: numeric_tables().default_precision(stage_name, "float"),
        default_int: numeric_tables().default_precision(stage_name, "int"),
        analysis: Analysis::default(),
        site_index: HashMap::new(),
        globals: HashMap::new(),
        builtin_causes: HashMap::new(),
        budget: STATEMENT_BUDGET,
        quiet: 0,
        loops: 0,
        accumulators: std::collections::HashSet::new(),
        user_functions: unit
            .0
            .iter()
            .filter_map(crate::sema::resolve::prototype_of)
            .map(|p| renames.original(&p.name.0).to_owned())
            .collect(),
    };
    // Globals: given ranges by name, `const` initializers, precisions (in
    // the order of the `precision` statements), interpolated inputs.
    let empty = State::default();
    let mut defaults_at_function = Vec::new();
    for external in &unit.0 {
        if let ast::ExternalDeclarationData::FunctionDefinition(definition) = &external.content {
            defaults_at_function.push((walker.default_float, walker.default_int));
            walker.parameters(&definition.prototype);
            continue;
        }
        let ast::ExternalDeclarationData::Declaration(declaration) = &external.content else {
            continue;
        };
        if let ast::DeclarationData::Precision(precision, ty) = &declaration.content {
            walker.precision_statement(precision, ty);
            continue;
        }
        let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content else {
            continue;
        };
        let qualifier = list.head.ty.qualifier.as_ref();
        let interpolated = walker.shader.stage == Some(crate::syntax::stage::Stage::Fragment)
            && qualifier.is_some_and(|q| {
                q.qualifiers.iter().any(|spec| {
                    matches!(&spec.content, ast::TypeQualifierSpecData::Storage(s)
                        if matches!(s.content, ast::StorageQualifierData::In | ast::StorageQualifierData::Varying))
                }) && !q.qualifiers.iter().any(|spec| {
                    matches!(&spec.content, ast::TypeQualifierSpecData::Interpolation(i)
                        if matches!(i.content, ast::InterpolationQualifierData::Flat))
                })
            });
        let is_const = list.head.ty.qualifier.as_ref().is_some_and(|q| {
            q.qualifiers.iter().any(|spec| {
                matches!(&spec.content, ast::TypeQualifierSpecData::Storage(s)
                    if matches!(s.content, ast::StorageQualifierData::Const))
            })
        });
        let mut declared: Vec<(&ast::Identifier, Option<&ast::Initializer>)> = Vec::new();
        if let Some(name) = &list.head.name {
            declared.push((name, list.head.initializer.as_ref()));
        }
        for rest in &list.tail {
            declared.push((&rest.ident.ident, rest.initializer.as_ref()));
        }
        for (name, initializer) in declared {
            let Some(index) = resolution.symbol_declared(name) else {
                continue;
            };
            let original = renames.original(&name.0);
            let symbol = &resolution.symbols[index];
            let width = symbol.ty.width().map_or(0, usize::from);
            if let Some(precision) = walker.declared_precision(qualifier, &symbol.ty) {
                walker.declared.insert(index, precision);
            }
            if interpolated && matches!(symbol.ty, Ty::Vector(Base::Float, 3)) {
                let cause = walker.cause(
                    symbol.span,
                    format!("`{original}` is interpolated across the primitive, which shortens unit vectors"),
                    None,
                );
                walker.interpolated_inputs.insert(index, cause);
            }
            if let Some(range) = given.iter().rev().find(|g| g.name == original) {
                if width > 0 {
                    let cause = walker.cause(
                        symbol.span,
                        format!(
                            "`{original}` is in {} by {}",
                            format_range(range.lo, range.hi),
                            range.origin
                        ),
                        None,
                    );
                    let num = Num {
                        cause: Some(cause),
                        ..Num::range(range.lo, range.hi, true)
                    };
                    walker.globals.insert(index, Value::of(vec![num; width]));
                }
                continue;
            }
            if is_const {
                if let Some(ast::InitializerData::Simple(expr)) = initializer.map(|i| &i.content) {
                    let mut state = empty.clone();
                    let value = walker.expr(expr, &mut state);
                    let value = walker.assigned(original, node_span(name), value);
                    walker.globals.insert(index, value);
                }
            }
        }
    }
    // Sites found while evaluating global initializers are not in a function.
    walker.analysis.sites.clear();
    walker.site_index.clear();
    let mut defaults = defaults_at_function.into_iter();
    for external in &unit.0 {
        if let ast::ExternalDeclarationData::FunctionDefinition(definition) = &external.content {
            if let Some((float, int)) = defaults.next() {
                walker.default_float = float;
                walker.default_int = int;
            }
            let mut state = State::default();
            for statement in &definition.statement.statement_list {
                walker.statement(statement, &mut state);
            }
        }
    }
    if walker.budget == 0 {
        return Analysis::default();
    }
    walker.analysis
}

/// The state the two sides of a branch fork and merge.
#[derive(Debug, Clone, Default, PartialEq)]
struct State {
    /// Values of the variables written so far, by symbol index.
    vars: HashMap<usize, Value>,
    /// Values of written built-in variables, by name.
    builtins: HashMap<String, Value>,
    /// No path reaches here (after `return`, `discard`, `break`, `continue`).
    dead: bool,
}

impl State {
    fn join(&self, other: &State) -> State {
        if self.dead {
            return other.clone();
        }
        if other.dead {
            return self.clone();
        }
        let mut vars = HashMap::new();
        for (k, v) in &self.vars {
            // A variable written on one side only keeps what the other side read.
            if let Some(w) = other.vars.get(k) {
                vars.insert(*k, v.join(w));
            } else {
                vars.insert(*k, Value::unknown(v.components.len()));
            }
        }
        for (k, v) in &other.vars {
            vars.entry(*k)
                .or_insert_with(|| Value::unknown(v.components.len()));
        }
        let mut builtins = HashMap::new();
        for (k, v) in &self.builtins {
            if let Some(w) = other.builtins.get(k) {
                builtins.insert(k.clone(), v.join(w));
            }
        }
        State {
            vars,
            builtins,
            dead: false,
        }
    }

    /// Keeps the bounds, but none is evidence any more.
    fn strip_evidence(&mut self) {
        for value in self.vars.values_mut().chain(self.builtins.values_mut()) {
            for c in &mut value.components {
                c.lo_known = false;
                c.hi_known = false;
            }
        }
    }

    /// Widening: a bound that moved since `old` goes to infinity.
    fn widened(&self, old: &State) -> State {
        let mut next = self.clone();
        for (k, value) in next.vars.iter_mut() {
            if let Some(previous) = old.vars.get(k) {
                if previous.components.len() == value.components.len() {
                    for (c, p) in value.components.iter_mut().zip(&previous.components) {
                        if c.lo < p.lo {
                            c.lo = f64::NEG_INFINITY;
                            c.lo_known = false;
                        }
                        if c.hi > p.hi {
                            c.hi = f64::INFINITY;
                            c.hi_known = false;
                        }
                    }
                }
            }
        }
        next
    }
}

struct Walker<'a> {
    resolution: &'a Resolution,
    renames: &'a Renames,
    types: &'a crate::sema::ids::NodeMap<Ty>,
    shader: ShaderFacts,
    /// Ranges given by name (annotations, the config): globals are set from
    /// them once; built-in inputs (`gl_FragCoord.xy`) on each read.
    given: Vec<GivenRange>,
    /// The declared precision of each variable (GLSL ES), by symbol index.
    declared: HashMap<usize, Precision>,
    /// Interpolated fragment inputs (`vec3`), by symbol index, with their cause.
    interpolated_inputs: HashMap<usize, CauseId>,
    /// The default precisions in scope (GLSL ES).
    default_float: Option<Precision>,
    default_int: Option<Precision>,
    analysis: Analysis,
    site_index: HashMap<(NodeId, u8), usize>,
    /// Values of globals at the start of every function (given ranges, constants).
    globals: HashMap<usize, Value>,
    /// One cause per built-in input row.
    builtin_causes: HashMap<String, CauseId>,
    budget: usize,
    user_functions: std::collections::HashSet<String>,
    /// Inside a refinement's evaluation: no sites are recorded.
    quiet: usize,
    /// Loops around the statement being walked.
    loops: usize,
    /// Variables a loop body updates with `+=` or `-=`, by symbol index.
    accumulators: std::collections::HashSet<usize>,
}

impl Walker<'_> {
    /// A declaration's precision: its qualifier, or the default in scope for
    /// its type (GLSL ES only).
    fn declared_precision(
        &self,
        qualifier: Option<&ast::TypeQualifier>,
        ty: &Ty,
    ) -> Option<Precision> {
        if !self.shader.es {
            return None;
        }
        let explicit = qualifier.and_then(|q| {
            q.qualifiers.iter().find_map(|spec| match &spec.content {
                ast::TypeQualifierSpecData::Precision(p) => Some(precision_of(p)),
                _ => None,
            })
        });
        explicit.or(match ty.base() {
            Some(Base::Float) => self.default_float,
            Some(Base::Int | Base::UInt) => self.default_int,
            _ => None,
        })
    }

    /// `precision mediump float;`: the default for later declarations.
    fn precision_statement(
        &mut self,
        precision: &ast::PrecisionQualifier,
        ty: &ast::TypeSpecifier,
    ) {
        match &ty.ty.content {
            ast::TypeSpecifierNonArrayData::Float => {
                self.default_float = Some(precision_of(precision))
            }
            ast::TypeSpecifierNonArrayData::Int => self.default_int = Some(precision_of(precision)),
            _ => {}
        }
    }

    /// The precisions of a function's parameters.
    fn parameters(&mut self, prototype: &ast::FunctionPrototype) {
        for parameter in &prototype.parameters {
            if let ast::FunctionParameterDeclarationData::Named(qualifier, declarator) =
                &parameter.content
            {
                let Some(index) = self.resolution.symbol_declared(&declarator.ident.ident) else {
                    continue;
                };
                let ty = self.resolution.symbols[index].ty.clone();
                if let Some(precision) = self.declared_precision(qualifier.as_ref(), &ty) {
                    self.declared.insert(index, precision);
                }
            }
        }
    }

    fn cause(&mut self, span: Span, text: String, from: Option<CauseId>) -> CauseId {
        self.analysis.causes.push(Cause { span, text, from });
        self.analysis.causes.len() - 1
    }

    fn ty(&self, expr: &ast::Expr) -> Ty {
        self.types
            .get(&NodeId::of(expr))
            .cloned()
            .unwrap_or(Ty::Unknown)
    }

    fn width(&self, expr: &ast::Expr) -> usize {
        self.ty(expr).width().map_or(0, usize::from)
    }

    fn is_integer(&self, expr: &ast::Expr) -> bool {
        matches!(self.ty(expr).base(), Some(Base::Int | Base::UInt))
    }

    fn record(&mut self, expr: &ast::Expr, site: Site) {
        if self.quiet > 0 {
            return;
        }
        let node = (NodeId::of(expr), site.kind.key());
        match self.site_index.get(&node) {
            // A loop's later walks start from a wider state: they win.
            Some(&i) => self.analysis.sites[i] = site,
            None => {
                self.site_index.insert(node, self.analysis.sites.len());
                self.analysis.sites.push(site);
            }
        }
    }

    /// The value stored in `name` at `span`, with a step for the chain.
    fn assigned(&mut self, name: &str, span: Span, mut value: Value) -> Value {
        let width = value.components.len();
        for i in 0..width {
            let c = value.components[i];
            if c.lo_known || c.hi_known {
                // No range in the text: a loop's later walks widen it.
                let text = if width == 1 {
                    format!("`{name}` is assigned here")
                } else {
                    format!(
                        "`{name}.{}` is assigned here",
                        ["x", "y", "z", "w"][i.min(3)]
                    )
                };
                value.components[i].cause = Some(self.cause(span, text, c.cause));
            }
        }
        value
    }

    fn statement(&mut self, statement: &ast::Statement, state: &mut State) {
        if self.budget == 0 {
            return;
        }
        self.budget -= 1;
        match &statement.content {
            ast::StatementData::Compound(compound) => {
                for statement in &compound.statement_list {
                    self.statement(statement, state);
                }
            }
            ast::StatementData::Expression(expression) => {
                if let Some(expr) = &expression.0 {
                    self.expr(expr, state);
                }
            }
            ast::StatementData::Declaration(declaration) => {
                if let ast::DeclarationData::Precision(precision, ty) = &declaration.content {
                    self.precision_statement(precision, ty);
                }
                self.declaration(declaration, state);
            }
            ast::StatementData::Selection(selection) => {
                self.expr(&selection.cond, state);
                let mut then_state = state.clone();
                let mut else_state = state.clone();
                self.refine(&selection.cond, true, &mut then_state);
                self.refine(&selection.cond, false, &mut else_state);
                match &selection.rest.content {
                    ast::SelectionRestStatementData::Statement(then) => {
                        self.statement(then, &mut then_state);
                    }
                    ast::SelectionRestStatementData::Else(then, otherwise) => {
                        self.statement(then, &mut then_state);
                        self.statement(otherwise, &mut else_state);
                    }
                }
                *state = then_state.join(&else_state);
            }
            ast::StatementData::Switch(switch) => {
                self.expr(&switch.head, state);
                let entry = state.clone();
                let mut current = entry.clone();
                current.dead = true;
                let mut ends = State {
                    dead: true,
                    ..State::default()
                };
                for statement in &switch.body {
                    if let ast::StatementData::CaseLabel(_) = &statement.content {
                        current = current.join(&entry);
                        continue;
                    }
                    if matches!(
                        &statement.content,
                        ast::StatementData::Jump(jump) if matches!(jump.content, ast::JumpStatementData::Break)
                    ) {
                        ends = ends.join(&current);
                        current.dead = true;
                        continue;
                    }
                    self.statement(statement, &mut current);
                }
                // Without a `default` the head may match no label.
                *state = ends.join(&current).join(&entry);
            }
            ast::StatementData::CaseLabel(_) => {}
            ast::StatementData::Iteration(iteration) => self.iteration(iteration, state),
            ast::StatementData::Jump(jump) => {
                if let ast::JumpStatementData::Return(Some(value)) = &jump.content {
                    self.expr(value, state);
                }
                state.dead = true;
            }
        }
    }

    fn iteration(&mut self, iteration: &ast::IterationStatement, state: &mut State) {
        if let ast::IterationStatementData::For(init, _, _) = &iteration.content {
            match &init.content {
                ast::ForInitStatementData::Expression(Some(expr)) => {
                    self.expr(expr, state);
                }
                ast::ForInitStatementData::Expression(None) => {}
                ast::ForInitStatementData::Declaration(declaration) => {
                    self.declaration(declaration, state);
                }
            }
        }
        let mut entry = state.clone();
        let mut exit = State {
            dead: true,
            ..State::default()
        };
        for walk in 0..12 {
            // A walk costs in proportion to the state it copies and joins:
            // loops nested deep re-walk their bodies many times.
            if self.budget == 0 {
                break;
            }
            self.budget = self
                .budget
                .saturating_sub(entry.vars.len() + entry.builtins.len() + 1);
            let mut current = entry.clone();
            // The state where the condition is false leaves the loop.
            let condition: Option<&ast::Expr> = match &iteration.content {
                ast::IterationStatementData::While(condition, _) => match &condition.content {
                    ast::ConditionData::Expr(expr) => Some(expr),
                    ast::ConditionData::Assignment(..) => None,
                },
                ast::IterationStatementData::For(_, rest, _) => {
                    rest.condition.as_ref().and_then(|c| match &c.content {
                        ast::ConditionData::Expr(expr) => Some(expr),
                        ast::ConditionData::Assignment(..) => None,
                    })
                }
                ast::IterationStatementData::DoWhile(..) => None,
            };
            if let Some(condition) = condition {
                self.expr(condition, &mut current);
                // The loop leaves without running only at its first test;
                // later exits are taken after a walk of the body (below).
                if walk == 0 {
                    let mut leaving = current.clone();
                    self.refine(condition, false, &mut leaving);
                    let mut entering = current.clone();
                    self.refine(condition, true, &mut entering);
                    if !entering.dead {
                        // A loop is written to run: that it may not (a bound
                        // glint does not know) is no evidence of the values
                        // it leaves behind.
                        leaving.strip_evidence();
                    }
                    exit = exit.join(&leaving);
                }
                self.refine(condition, true, &mut current);
            } else {
                // `while (float x = ...)`: the declared variable is unknown.
                let declared: Option<&ast::Condition> = match &iteration.content {
                    ast::IterationStatementData::While(condition, _) => Some(condition),
                    ast::IterationStatementData::For(_, rest, _) => rest.condition.as_ref(),
                    ast::IterationStatementData::DoWhile(..) => None,
                };
                if let Some(condition) = declared {
                    if let ast::ConditionData::Assignment(_, name, _) = &condition.content {
                        if let Some(index) = self.resolution.symbol_declared(name) {
                            current.vars.insert(index, Value::opaque());
                        }
                        exit = exit.join(&current);
                    }
                }
            }
            let body = match &iteration.content {
                ast::IterationStatementData::While(_, body)
                | ast::IterationStatementData::For(_, _, body)
                | ast::IterationStatementData::DoWhile(body, _) => body,
            };
            let mut body_state = current.clone();
            self.loops += 1;
            self.body(body, &mut body_state, &mut exit);
            self.loops -= 1;
            match &iteration.content {
                ast::IterationStatementData::For(_, rest, _) => {
                    if let Some(post) = &rest.post_expr {
                        self.expr(post, &mut body_state);
                    }
                }
                ast::IterationStatementData::DoWhile(_, condition) => {
                    self.expr(condition, &mut body_state);
                    let mut leaving = body_state.clone();
                    self.refine(condition, false, &mut leaving);
                    exit = exit.join(&leaving);
                    self.refine(condition, true, &mut body_state);
                }
                ast::IterationStatementData::While(..) => {}
            }
            if let Some(condition) = condition {
                let mut leaving = body_state.clone();
                self.quiet(condition, &mut leaving);
                self.refine(condition, false, &mut leaving);
                exit = exit.join(&leaving);
            }
            let mut next = entry.join(&body_state);
            if walk >= 1 {
                next = next.widened(&entry);
            }
            if next == entry {
                break;
            }
            entry = next;
        }
        // A loop with no condition leaves by `break` only. A running sum is
        // zero at the exit only if every term was, or no iteration added
        // one: neither is evidence.
        for index in &self.accumulators {
            if let Some(value) = exit.vars.get_mut(index) {
                for c in &mut value.components {
                    c.lo_known = false;
                    c.hi_known = false;
                }
            }
        }
        if self.loops == 0 {
            self.accumulators.clear();
        }
        *state = exit;
    }

    /// Walks a loop body: `break` goes to `exit`, `continue` to the next iteration.
    fn body(&mut self, body: &ast::Statement, state: &mut State, exit: &mut State) {
        let mut breaks = Vec::new();
        let mut continues = Vec::new();
        self.loop_statement(body, state, &mut breaks, &mut continues);
        for b in breaks {
            *exit = exit.join(&b);
        }
        for c in continues {
            *state = state.join(&c);
        }
    }

    /// Like `statement`, but collects the states at this loop's `break`s and `continue`s.
    fn loop_statement(
        &mut self,
        statement: &ast::Statement,
        state: &mut State,
        breaks: &mut Vec<State>,
        continues: &mut Vec<State>,
    ) {
        if self.budget == 0 {
            return;
        }
        match &statement.content {
            ast::StatementData::Compound(compound) => {
                self.budget -= 1;
                for statement in &compound.statement_list {
                    self.loop_statement(statement, state, breaks, continues);
                }
            }
            ast::StatementData::Selection(selection) => {
                self.budget -= 1;
                self.expr(&selection.cond, state);
                let mut then_state = state.clone();
                let mut else_state = state.clone();
                self.refine(&selection.cond, true, &mut then_state);
                self.refine(&selection.cond, false, &mut else_state);
                match &selection.rest.content {
                    ast::SelectionRestStatementData::Statement(then) => {
                        self.loop_statement(then, &mut then_state, breaks, continues);
                    }
                    ast::SelectionRestStatementData::Else(then, otherwise) => {
                        self.loop_statement(then, &mut then_state, breaks, continues);
                        self.loop_statement(otherwise, &mut else_state, breaks, continues);
                    }
                }
                *state = then_state.join(&else_state);
            }
            ast::StatementData::Jump(jump)
                if matches!(
                    jump.content,
                    ast::JumpStatementData::Break | ast::JumpStatementData::Continue
                ) =>
            {
                self.budget -= 1;
                if !state.dead {
                    if matches!(jump.content, ast::JumpStatementData::Break) {
                        breaks.push(state.clone());
                    } else {
                        continues.push(state.clone());
                    }
                }
                state.dead = true;
            }
            // Nested loops and switches own their `break`s.
            _ => self.statement(statement, state),
        }
    }

    fn declaration(&mut self, declaration: &ast::Declaration, state: &mut State) {
        let ast::DeclarationData::InitDeclaratorList(list) = &declaration.content else {
            return;
        };
        let mut declared: Vec<(&ast::Identifier, Option<&ast::Initializer>)> = Vec::new();
        if let Some(name) = &list.head.name {
            declared.push((name, list.head.initializer.as_ref()));
        }
        for rest in &list.tail {
            declared.push((&rest.ident.ident, rest.initializer.as_ref()));
        }
        for (name, initializer) in declared {
            let Some(index) = self.resolution.symbol_declared(name) else {
                continue;
            };
            let ty = self.resolution.symbols[index].ty.clone();
            if let Some(precision) = self.declared_precision(list.head.ty.qualifier.as_ref(), &ty) {
                self.declared.insert(index, precision);
            }
            let width = ty.width().map_or(0, usize::from);
            let value = match initializer.map(|i| &i.content) {
                Some(ast::InitializerData::Simple(expr)) => {
                    let value = self.expr(expr, state);
                    if value.components.len() == width {
                        value
                    } else {
                        Value::unknown(width)
                    }
                }
                Some(ast::InitializerData::List(_)) => Value::opaque(),
                None => Value::unknown(width),
            };
            let original = self.renames.original(&name.0).to_owned();
            let value = self.assigned(&original, node_span(name), value);
            state.vars.insert(index, value);
        }
    }

    /// Narrows `state` by what holds where `condition` is `truth`.
    fn refine(&mut self, condition: &ast::Expr, truth: bool, state: &mut State) {
        self.refine_within(condition, truth, state, 0);
    }

    /// `refine`, through at most `REFINE_DEPTH` nested `&&`, `||` and `!`:
    /// a long chain is refined by its last terms only, and stays linear.
    fn refine_within(
        &mut self,
        condition: &ast::Expr,
        truth: bool,
        state: &mut State,
        depth: usize,
    ) {
        if depth > REFINE_DEPTH {
            return;
        }
        match &condition.content {
            ast::ExprData::Binary(op, left, right) => {
                use ast::BinaryOpData as B;
                match (&op.content, truth) {
                    (B::And, true) | (B::Or, false) => {
                        self.refine_within(left, truth, state, depth + 1);
                        self.refine_within(right, truth, state, depth + 1);
                        return;
                    }
                    (B::And | B::Or, _) => return,
                    _ => {}
                }
                let relation = match op.content {
                    B::Lt => Relation::Less,
                    B::Lte => Relation::AtMost,
                    B::Gt => Relation::Greater,
                    B::Gte => Relation::AtLeast,
                    B::Equal => Relation::Equal,
                    B::NonEqual => Relation::NotEqual,
                    _ => return,
                };
                let relation = if truth { relation } else { relation.negated() };
                // The constant side is evaluated without writes.
                let mut scratch = state.clone();
                let right_value = self.quiet(right, &mut scratch);
                let left_value = self.quiet(left, &mut scratch);
                self.narrow(left, relation, &right_value, state);
                self.narrow(right, relation.flipped(), &left_value, state);
            }
            ast::ExprData::Unary(op, operand) if matches!(op.content, ast::UnaryOpData::Not) => {
                self.refine_within(operand, !truth, state, depth + 1);
            }
            _ => {}
        }
    }

    /// Evaluates an expression for a refinement, without recording sites.
    fn quiet(&mut self, expr: &ast::Expr, state: &mut State) -> Value {
        self.quiet += 1;
        let value = self.expr(expr, state);
        self.quiet -= 1;
        value
    }

    /// `target relation bound` holds: narrows the variable `target` reads
    /// (also through `abs(v)`, `length(v)` and `dot(v, v)`).
    fn narrow(&mut self, target: &ast::Expr, relation: Relation, bound: &Value, state: &mut State) {
        let [b] = bound.components[..] else {
            return;
        };
        if !b.known() || b.lo != b.hi {
            return;
        }
        let c = b.lo;
        // `abs(x) > c`, `length(v) > c`, `dot(v, v) > c` with c >= 0: not zero.
        if let ast::ExprData::FunCall(function, arguments) = &target.content {
            let name = match &function.content {
                ast::FunIdentifierData::Expr(callee) => match &callee.content {
                    ast::ExprData::Variable(name) => self.renames.original(&name.0).to_owned(),
                    _ => return,
                },
                ast::FunIdentifierData::TypeSpecifier(_) => return,
            };
            let excludes_zero = match relation {
                Relation::Greater => c >= 0.0,
                Relation::AtLeast => c > 0.0,
                Relation::NotEqual => c == 0.0,
                _ => false,
            };
            let squared = name == "dot"
                && arguments.len() == 2
                && match (&arguments[0].content, &arguments[1].content) {
                    (ast::ExprData::Variable(a), ast::ExprData::Variable(b)) => {
                        let (a, b) = (
                            self.resolution.symbol_used(a),
                            self.resolution.symbol_used(b),
                        );
                        a.is_some() && a == b
                    }
                    _ => false,
                };
            if excludes_zero && (name == "abs" || name == "length" || squared) {
                if let Some((variable, base, component)) = arguments.first().and_then(place) {
                    let mut value = self.read_variable(variable, base, state);
                    match (name.as_str(), component) {
                        ("abs", Some(i)) if i < value.components.len() => {
                            value.components[i].nonzero = true;
                        }
                        ("abs", None) => {
                            for c in &mut value.components {
                                c.nonzero = true;
                            }
                        }
                        (_, None) => value.nonzero = true,
                        _ => return,
                    }
                    self.store(variable, value, state);
                }
            }
            return;
        }
        let Some((variable, base, component)) = place(target) else {
            return;
        };
        let integer = self.is_integer(target);
        let mut value = self.read_variable(variable, base, state);
        let index = match (component, value.components.len()) {
            (None, 1) => 0,
            (Some(i), n) if i < n => i,
            _ => return,
        };
        let mut num = value.components[index];
        // For floats a strict bound excludes the point only: keep it closed,
        // but a strict bound at 0 excludes zero.
        let step = if integer { 1.0 } else { 0.0 };
        match relation {
            Relation::Less => {
                num.hi = num.hi.min(c - step);
                if c <= 0.0 {
                    num.nonzero = true;
                }
            }
            Relation::AtMost => {
                num.hi = num.hi.min(c);
                if c < 0.0 {
                    num.nonzero = true;
                }
            }
            Relation::Greater => {
                num.lo = num.lo.max(c + step);
                if c >= 0.0 {
                    num.nonzero = true;
                }
            }
            Relation::AtLeast => {
                num.lo = num.lo.max(c);
                if c > 0.0 {
                    num.nonzero = true;
                }
            }
            Relation::Equal => {
                if num.lo <= c && c <= num.hi {
                    num.lo = c;
                    num.hi = c;
                }
            }
            Relation::NotEqual => {
                if c == 0.0 {
                    num.nonzero = true;
                }
            }
        }
        if num.lo > num.hi {
            // No value satisfies the condition: the branch does not run.
            state.dead = true;
            return;
        }
        value.components[index] = num;
        value.unit = false;
        self.store(variable, value, state);
    }

    fn read_variable(&mut self, name: &ast::Identifier, expr: &ast::Expr, state: &State) -> Value {
        match self.resolution.symbol_used(name) {
            Some(index) => {
                let value = match state.vars.get(&index) {
                    Some(value) => value.clone(),
                    None => self.initial(index, expr),
                };
                // A variable holds its declared precision, whatever was stored.
                let precision = self.declared.get(&index).copied();
                value.at_precision(precision)
            }
            None => {
                let original = self.renames.original(&name.0).to_owned();
                let value = match state.builtins.get(&original) {
                    Some(value) => value.clone(),
                    None => self.builtin_input(&original, node_span(name), expr),
                };
                let precision = if self.shader.es {
                    numeric_tables().es_input_precision(&original, self.shader.version)
                } else {
                    None
                };
                value.at_precision(precision)
            }
        }
    }

    fn store(&mut self, name: &ast::Identifier, value: Value, state: &mut State) {
        match self.resolution.symbol_used(name) {
            Some(index) => {
                state.vars.insert(index, value);
            }
            None => {
                let original = self.renames.original(&name.0).to_owned();
                state.builtins.insert(original, value);
            }
        }
    }

    /// A symbol's value before the function writes it.
    fn initial(&mut self, index: usize, expr: &ast::Expr) -> Value {
        let mut value = match self.globals.get(&index) {
            Some(value) => value.clone(),
            None => {
                let width = self.resolution.symbols[index]
                    .ty
                    .width()
                    .map_or_else(|| self.width(expr), usize::from);
                Value::unknown(width)
            }
        };
        value.interpolated = self.interpolated_inputs.get(&index).copied();
        value
    }

    /// A built-in input, with the table's bounds, narrowed by given ranges
    /// (`glint: range(gl_FragCoord.xy, 0, 1920)`: the viewport).
    fn builtin_input(&mut self, name: &str, span: Span, expr: &ast::Expr) -> Value {
        let mut value = self.builtin_input_from_table(name, span, expr);
        let given: Vec<GivenRange> = self
            .given
            .iter()
            .filter(|g| {
                g.name == name
                    || g.name
                        .strip_prefix(name)
                        .is_some_and(|rest| rest.starts_with('.'))
            })
            .cloned()
            .collect();
        for range in given {
            let components = range.name[name.len()..].trim_start_matches('.');
            let indices: Vec<usize> = if components.is_empty() {
                (0..value.components.len()).collect()
            } else {
                swizzle_indices(components).unwrap_or_default()
            };
            let cause = self.cause(
                span,
                format!(
                    "`{}` is in {} by {}",
                    range.name,
                    format_range(range.lo, range.hi),
                    range.origin
                ),
                None,
            );
            for i in indices {
                if let Some(c) = value.components.get_mut(i) {
                    // The specification's bounds still hold.
                    let lo = range.lo.max(c.lo);
                    let hi = range.hi.min(c.hi);
                    if lo <= hi {
                        *c = Num {
                            cause: Some(cause),
                            ..Num::range(lo, hi, true)
                        };
                    }
                }
            }
        }
        value
    }

    fn builtin_input_from_table(&mut self, name: &str, span: Span, expr: &ast::Expr) -> Value {
        let width = self.width(expr);
        let rows: Vec<_> = numeric_tables().input(name).cloned().collect();
        if rows.is_empty() {
            return Value::unknown(width);
        }
        let mut value = Value::unknown(width.max(1));
        for row in rows {
            let lo = row.min.unwrap_or(f64::NEG_INFINITY);
            let hi = row.max.unwrap_or(f64::INFINITY);
            let key = format!("{name}.{}", row.components);
            let cause = match self.builtin_causes.get(&key) {
                Some(&id) => id,
                None => {
                    let shown = if row.components.is_empty() {
                        name.to_owned()
                    } else {
                        format!("{name}.{}", row.components)
                    };
                    let section = row.spec.split(" (").next().unwrap_or(&row.spec).to_owned();
                    let id = self.cause(
                        span,
                        format!("`{shown}` is in {} ({section})", format_range(lo, hi)),
                        None,
                    );
                    self.builtin_causes.insert(key, id);
                    id
                }
            };
            let num = Num {
                cause: Some(cause),
                ..Num::range(lo, hi, true)
            };
            if row.components.is_empty() {
                value.components = vec![num];
            } else {
                for letter in row.components.chars() {
                    let i = "xyzw".find(letter).unwrap_or(0);
                    if i < value.components.len() {
                        value.components[i] = num;
                    }
                }
            }
        }
        value
    }

    fn expr(&mut self, expr: &ast::Expr, state: &mut State) -> Value {
        match &expr.content {
            ast::ExprData::Variable(name) => self.read_variable(name, expr, state),
            ast::ExprData::IntConst(n) => Value::scalar(Num::point(f64::from(*n))),
            ast::ExprData::UIntConst(n) => Value::scalar(Num::point(f64::from(*n))),
            ast::ExprData::BoolConst(b) => Value::scalar(Num::point(f64::from(u8::from(*b)))),
            ast::ExprData::FloatConst(x) => Value::scalar(Num::point(f64::from(*x))),
            ast::ExprData::DoubleConst(x) => Value::scalar(Num::point(*x)),
            ast::ExprData::Unary(op, operand) => {
                let value = self.expr(operand, state);
                match op.content {
                    ast::UnaryOpData::Minus => Value {
                        components: value.components.iter().map(negate).collect(),
                        ..value
                    },
                    ast::UnaryOpData::Add => value,
                    ast::UnaryOpData::Inc | ast::UnaryOpData::Dec => {
                        let one = Value::scalar(Num::point(1.0));
                        let op = if matches!(op.content, ast::UnaryOpData::Inc) {
                            Arith::Add
                        } else {
                            Arith::Sub
                        };
                        let new = self.arith(op, &value, &one, false);
                        self.write(operand, new.clone(), state);
                        new
                    }
                    _ => Value::unknown(self.width(expr)),
                }
            }
            ast::ExprData::PostInc(operand) | ast::ExprData::PostDec(operand) => {
                let value = self.expr(operand, state);
                let one = Value::scalar(Num::point(1.0));
                let op = if matches!(expr.content, ast::ExprData::PostInc(_)) {
                    Arith::Add
                } else {
                    Arith::Sub
                };
                let new = self.arith(op, &value, &one, false);
                self.write(operand, new, state);
                value
            }
            ast::ExprData::Binary(op, left, right)
                if matches!(op.content, ast::BinaryOpData::And | ast::BinaryOpData::Or) =>
            {
                self.expr(left, state);
                // The right operand runs where the left one did not decide.
                let mut right_state = state.clone();
                let and = matches!(op.content, ast::BinaryOpData::And);
                self.refine(left, and, &mut right_state);
                self.expr(right, &mut right_state);
                *state = state.join(&right_state);
                Value::scalar(Num::range(0.0, 1.0, false))
            }
            ast::ExprData::Binary(..) => self.binary_chain(expr, state),
            ast::ExprData::Ternary(condition, then, otherwise) => {
                self.expr(condition, state);
                let mut then_state = state.clone();
                let mut else_state = state.clone();
                self.refine(condition, true, &mut then_state);
                self.refine(condition, false, &mut else_state);
                let a = self.expr(then, &mut then_state);
                let b = self.expr(otherwise, &mut else_state);
                *state = then_state.join(&else_state);
                a.join(&b)
            }
            ast::ExprData::Assignment(target, op, value) => {
                let right = self.expr(value, state);
                let new = match op.content {
                    ast::AssignmentOpData::Equal => right,
                    ref other => {
                        let left = self.expr(target, state);
                        let integer = self.is_integer(target);
                        let arith = match other {
                            ast::AssignmentOpData::Add => Some(Arith::Add),
                            ast::AssignmentOpData::Sub => Some(Arith::Sub),
                            ast::AssignmentOpData::Mult => Some(Arith::Mul),
                            ast::AssignmentOpData::Div => Some(Arith::Div),
                            _ => None,
                        };
                        if matches!(other, ast::AssignmentOpData::Div) {
                            self.divide_site(expr, &left, &right, target, value);
                        }
                        match arith {
                            Some(arith) if self.elementwise(target, value) => {
                                let mut sum = self.arith(arith, &left, &right, integer);
                                self.operation_sites(
                                    expr,
                                    arith,
                                    [&left, &right],
                                    [target, value],
                                    &sum,
                                    integer,
                                );
                                // A running sum in a loop is zero only if every term is:
                                // its bounds are no evidence.
                                if self.loops > 0 && matches!(arith, Arith::Add | Arith::Sub) {
                                    if let Some(index) = root_variable(target)
                                        .and_then(|root| self.resolution.symbol_used(root))
                                    {
                                        self.accumulators.insert(index);
                                    }
                                    for c in &mut sum.components {
                                        c.lo_known = false;
                                        c.hi_known = false;
                                    }
                                }
                                sum
                            }
                            _ => Value::unknown(self.width(target)),
                        }
                    }
                };
                self.write(target, new.clone(), state);
                new
            }
            ast::ExprData::Bracket(base, index) => {
                let base_value = self.expr(base, state);
                self.expr(index, state);
                let width = self.width(expr);
                // A vector's component, at a constant index or any of them.
                if width == 1 && !base_value.components.is_empty() && self.width(base) > 1 {
                    match crate::sema::consteval::literal_integer(index) {
                        Some(i) if (i as usize) < base_value.components.len() => {
                            Value::scalar(base_value.components[i as usize])
                                .at_precision(base_value.precision)
                        }
                        _ => {
                            let joined = base_value
                                .components
                                .iter()
                                .copied()
                                .reduce(Num::join)
                                .unwrap_or(Num::UNKNOWN);
                            Value::scalar(joined).at_precision(base_value.precision)
                        }
                    }
                } else {
                    Value::unknown(width)
                }
            }
            ast::ExprData::Dot(base, field) => {
                let base_value = self.expr(base, state);
                let width = self.width(expr);
                match swizzle_indices(&field.0) {
                    Some(indices)
                        if !base_value.components.is_empty()
                            && self.width(base) > 0
                            && indices.iter().all(|&i| i < base_value.components.len())
                            && indices.len() == width =>
                    {
                        Value::of(indices.iter().map(|&i| base_value.components[i]).collect())
                            .at_precision(base_value.precision)
                    }
                    _ => Value::unknown(width),
                }
            }
            ast::ExprData::Comma(first, second) => {
                self.expr(first, state);
                self.expr(second, state)
            }
            ast::ExprData::FunCall(function, arguments) => {
                self.call(expr, function, arguments, state)
            }
        }
    }

    /// Whether a binary operation is component-wise with broadcasting (not a
    /// matrix product).
    fn elementwise(&self, left: &ast::Expr, right: &ast::Expr) -> bool {
        let a = self.ty(left);
        let b = self.ty(right);
        matches!(a, Ty::Scalar(_) | Ty::Vector(..)) && matches!(b, Ty::Scalar(_) | Ty::Vector(..))
    }

    fn binary_chain(&mut self, expr: &ast::Expr, state: &mut State) -> Value {
        // Long operator chains nest deeply: walk the left spine with a loop.
        let mut spine: Vec<&ast::Expr> = Vec::new();
        let mut current = expr;
        while let ast::ExprData::Binary(op, left, _) = &current.content {
            if matches!(op.content, ast::BinaryOpData::And | ast::BinaryOpData::Or) {
                break;
            }
            spine.push(current);
            current = left;
        }
        let mut value = self.expr(current, state);
        let mut left_expr = current;
        for node in spine.into_iter().rev() {
            let ast::ExprData::Binary(op, _, right) = &node.content else {
                continue;
            };
            let right_value = self.expr(right, state);
            value = self.binary(node, &op.content, left_expr, &value, right, &right_value);
            left_expr = node;
        }
        value
    }

    fn binary(
        &mut self,
        node: &ast::Expr,
        op: &ast::BinaryOpData,
        left_expr: &ast::Expr,
        left: &Value,
        right_expr: &ast::Expr,
        right: &Value,
    ) -> Value {
        use ast::BinaryOpData as B;
        let integer = self.is_integer(node);
        let arith = match op {
            B::Add => Arith::Add,
            B::Sub => Arith::Sub,
            B::Mult => Arith::Mul,
            B::Div => {
                self.divide_site(node, left, right, left_expr, right_expr);
                Arith::Div
            }
            B::Equal | B::NonEqual | B::Lt | B::Gt | B::Lte | B::Gte | B::And | B::Or | B::Xor => {
                return Value::scalar(Num::range(0.0, 1.0, false));
            }
            _ => return Value::unknown(self.width(node)),
        };
        if !self.elementwise(left_expr, right_expr) {
            return Value::unknown(self.width(node));
        }
        let result = self.arith(arith, left, right, integer);
        self.operation_sites(
            node,
            arith,
            [left, right],
            [left_expr, right_expr],
            &result,
            integer,
        );
        result
    }

    /// Records the cancellation site of a subtraction, and the `mediump` or
    /// `lowp` operation site of a float operator (GLSL ES).
    fn operation_sites(
        &mut self,
        node: &ast::Expr,
        arith: Arith,
        [left, right]: [&Value; 2],
        [left_expr, right_expr]: [&ast::Expr; 2],
        result: &Value,
        integer: bool,
    ) {
        if integer || self.quiet > 0 {
            return;
        }
        let site = |kind: SiteKind| Site {
            node: NodeId::of(node),
            span: node_span(node),
            kind,
            operands: vec![left.clone(), right.clone()],
            operand_spans: vec![node_span(left_expr), node_span(right_expr)],
            result: result.clone(),
        };
        if matches!(arith, Arith::Sub) {
            let width = left.components.len().max(right.components.len());
            let close = (0..width).any(|i| {
                let (a, b) = (left.at(i), right.at(i));
                a.evidence()
                    && b.evidence()
                    && a.lo.is_finite()
                    && a.hi.is_finite()
                    && b.lo.is_finite()
                    && b.hi.is_finite()
                    && (a.rounded || b.rounded)
                    && !(is_point(&a) && is_point(&b))
                    && ((a.lo > 0.0 && b.lo > 0.0) || (a.hi < 0.0 && b.hi < 0.0))
            });
            if close {
                self.record(node, site(SiteKind::Subtract));
            }
        }
        if self.shader.es && matches!(result.precision, Some(Precision::Mediump | Precision::Lowp))
        {
            let symbol = match arith {
                Arith::Add => "+",
                Arith::Sub => "-",
                Arith::Mul => "*",
                Arith::Div => "/",
            };
            self.record(node, site(SiteKind::Operation(symbol)));
        }
    }

    fn divide_site(
        &mut self,
        node: &ast::Expr,
        left: &Value,
        right: &Value,
        left_expr: &ast::Expr,
        right_expr: &ast::Expr,
    ) {
        let site = Site {
            node: NodeId::of(node),
            span: node_span(node),
            kind: SiteKind::Divide,
            operands: vec![left.clone(), right.clone()],
            operand_spans: vec![node_span(left_expr), node_span(right_expr)],
            result: Value::opaque(),
        };
        self.record(node, site);
    }

    fn arith(&mut self, op: Arith, left: &Value, right: &Value, integer: bool) -> Value {
        let width = left.components.len().max(right.components.len());
        if left.components.is_empty() || right.components.is_empty() {
            return Value::unknown(width);
        }
        let components = (0..width)
            .map(|i| {
                let (a, b) = (left.at(i), right.at(i));
                let result = match op {
                    Arith::Add => Num {
                        lo_known: a.lo_known && b.lo_known,
                        hi_known: a.hi_known && b.hi_known,
                        ..Num::range(a.lo + b.lo, a.hi + b.hi, true)
                    },
                    Arith::Sub => Num {
                        lo_known: a.lo_known && b.hi_known,
                        hi_known: a.hi_known && b.lo_known,
                        ..Num::range(a.lo - b.hi, a.hi - b.lo, true)
                    },
                    Arith::Mul => {
                        let corners = [
                            (mul(a.lo, b.lo), a.lo_known && b.lo_known),
                            (mul(a.lo, b.hi), a.lo_known && b.hi_known),
                            (mul(a.hi, b.lo), a.hi_known && b.lo_known),
                            (mul(a.hi, b.hi), a.hi_known && b.hi_known),
                        ];
                        let mut num = extremes(&corners);
                        num.nonzero = a.nonzero && b.nonzero;
                        num
                    }
                    Arith::Div => {
                        if b.may_be_zero() || b.lo.is_infinite() || b.hi.is_infinite() {
                            // Reported at the division; what follows is not judged.
                            Num {
                                nan: b.may_be_zero(),
                                ..Num::UNKNOWN
                            }
                        } else {
                            let corners = [
                                (a.lo / b.lo, a.lo_known && b.lo_known),
                                (a.lo / b.hi, a.lo_known && b.hi_known),
                                (a.hi / b.lo, a.hi_known && b.lo_known),
                                (a.hi / b.hi, a.hi_known && b.hi_known),
                            ];
                            let mut num = extremes(&corners);
                            num.nonzero = a.nonzero;
                            num
                        }
                    }
                };
                let result = Num {
                    assumed: a.assumed || b.assumed,
                    nan: result.nan || a.nan || b.nan,
                    rounded: !(integer || is_point(&a) && is_point(&b)),
                    cause: pick_cause(&a, &b),
                    ..result
                };
                if integer {
                    result.truncated()
                } else {
                    result
                }
            })
            .collect();
        Value::of(components).at_precision(left.precision.max(right.precision))
    }

    /// Writes `value` to the variable an l-value names.
    fn write(&mut self, target: &ast::Expr, value: Value, state: &mut State) {
        let Some(root) = root_variable(target) else {
            return;
        };
        let name = self.renames.original(&root.0).to_owned();
        let span = node_span(target);
        match &target.content {
            ast::ExprData::Variable(variable) => {
                let value = self.assigned(&name, span, value);
                self.store(variable, value, state);
            }
            ast::ExprData::Dot(base, field) => {
                if let ast::ExprData::Variable(variable) = &base.content {
                    let mut old = self.read_variable(variable, base, state);
                    if let Some(indices) = swizzle_indices(&field.0) {
                        if !old.components.is_empty()
                            && indices.iter().all(|&i| i < old.components.len())
                            && (value.components.len() == indices.len()
                                || value.components.len() == 1)
                        {
                            let value = self.assigned(&name, span, value);
                            for (k, &i) in indices.iter().enumerate() {
                                old.components[i] = value.at(k);
                            }
                            old.unit = false;
                            old.nonzero = false;
                            self.store(variable, old, state);
                            return;
                        }
                    }
                }
                self.forget(root, target, state);
            }
            _ => self.forget(root, target, state),
        }
    }

    /// The variable under `root` becomes unknown (a write glint does not follow).
    fn forget(&mut self, root: &ast::Identifier, expr: &ast::Expr, state: &mut State) {
        let old = self.read_variable(root, expr, state);
        let width = old.components.len();
        self.store(root, Value::unknown(width), state);
    }

    fn call(
        &mut self,
        expr: &ast::Expr,
        function: &ast::FunIdentifier,
        arguments: &[ast::Expr],
        state: &mut State,
    ) -> Value {
        let values: Vec<Value> = arguments.iter().map(|a| self.expr(a, state)).collect();
        let mut width = self.width(expr);
        let name = match &function.content {
            ast::FunIdentifierData::TypeSpecifier(_) => {
                return self.construct(expr, arguments, &values);
            }
            ast::FunIdentifierData::Expr(callee) => match &callee.content {
                ast::ExprData::Variable(name) => self.renames.original(&name.0).to_owned(),
                // `a.length()`.
                _ => return Value::scalar(Num::range(0.0, f64::INFINITY, false)),
            },
        };
        if self.user_functions.contains(&name) {
            // A user function may write every global and its `out` arguments.
            state
                .vars
                .retain(|index, _| self.resolution.symbols[*index].depth > 0);
            state.builtins.clear();
            for argument in arguments {
                if let Some(root) = root_variable(argument) {
                    if self.resolution.symbol_used(root).is_some() {
                        self.forget(root, argument, state);
                    }
                }
            }
            return Value::unknown(width);
        }
        let tables = numeric_tables();
        if width == 0 && matches!(self.ty(expr), Ty::Unknown) {
            // Typed only where builtin overloads are judged: infer the width.
            width = match name.as_str() {
                "length" | "distance" | "dot" => 1,
                _ if tables.is_lookup(&name) => 4,
                _ if tables.function(&name).is_some() => {
                    values.iter().map(|v| v.components.len()).max().unwrap_or(0)
                }
                _ => 0,
            };
        }
        if tables.is_lookup(&name) {
            let num = Num {
                assumed: true,
                ..Num::range(tables.texture.min, tables.texture.max, true)
            };
            return Value::of(vec![num; width]);
        }
        let precision = values.iter().map(|v| v.precision).max().flatten();
        let mut result = self.builtin(&name, &values, width);
        // Clamp to the table's bounds.
        if let Some(row) = tables.function(&name) {
            for c in &mut result.components {
                if let Some(min) = row.min {
                    c.lo = c.lo.max(min);
                }
                if let Some(max) = row.max {
                    c.hi = c.hi.min(max);
                }
                if c.lo > c.hi {
                    *c = Num::UNKNOWN;
                }
            }
        }
        if result.components.len() != width {
            result = Value::unknown(width);
        }
        // Exact built-ins pass their arguments' rounding on; the others round.
        let exact = matches!(
            name.as_str(),
            "abs"
                | "min"
                | "max"
                | "clamp"
                | "floor"
                | "ceil"
                | "trunc"
                | "round"
                | "roundEven"
                | "sign"
                | "step"
        );
        let rounded_argument = values
            .iter()
            .any(|v| v.components.iter().any(|c| c.rounded));
        for c in &mut result.components {
            c.rounded = if exact {
                rounded_argument
            } else {
                !is_point(c)
            };
        }
        // A step for the chain when the result is evidence.
        let span = node_span(expr);
        for i in 0..result.components.len() {
            let c = result.components[i];
            if c.lo_known || c.hi_known {
                let text = format!(
                    "`{name}(...)` returns a value in {}",
                    format_range(c.lo, c.hi)
                );
                result.components[i].cause = Some(self.cause(span, text, c.cause));
            }
        }
        let result = result.at_precision(precision);
        if let Some(row) = tables.function(&name) {
            let low = self.shader.es
                && matches!(precision, Some(Precision::Mediump | Precision::Lowp))
                && matches!(self.ty(expr).base(), Some(Base::Float) | None);
            if !row.undefined.is_empty()
                || row.overflows
                || !row.unit_arguments.is_empty()
                || matches!(name.as_str(), "dot" | "length" | "distance")
                || low
            {
                let site = Site {
                    node: NodeId::of(expr),
                    span,
                    kind: SiteKind::Call(name.clone()),
                    operands: values.clone(),
                    operand_spans: arguments.iter().map(node_span).collect(),
                    result: result.clone(),
                };
                self.record(expr, site);
            }
        }
        result
    }

    /// A constructor: `vec3(0.0)`, `vec4(v, 1.0)`, `float(i)`, at its
    /// arguments' highest precision.
    fn construct(&mut self, expr: &ast::Expr, arguments: &[ast::Expr], values: &[Value]) -> Value {
        let precision = values.iter().map(|v| v.precision).max().flatten();
        self.construct_value(expr, arguments, values)
            .at_precision(precision)
    }

    fn construct_value(
        &mut self,
        expr: &ast::Expr,
        arguments: &[ast::Expr],
        values: &[Value],
    ) -> Value {
        let ty = self.ty(expr);
        let (Some(base), Some(width)) = (ty.base(), ty.width()) else {
            return Value::opaque();
        };
        if matches!(ty, Ty::Matrix(..)) {
            return Value::opaque();
        }
        let width = usize::from(width);
        let mut flat: Vec<Num> = Vec::new();
        for (argument, value) in arguments.iter().zip(values) {
            if value.components.is_empty()
                || !matches!(self.ty(argument), Ty::Scalar(_) | Ty::Vector(..))
            {
                return Value::unknown(width);
            }
            flat.extend(value.components.iter().copied());
        }
        let convert = |num: Num| match base {
            Base::Int | Base::UInt => num.truncated(),
            Base::Bool => Num {
                lo: 0.0,
                hi: 1.0,
                lo_known: false,
                hi_known: false,
                ..num
            },
            _ => num,
        };
        if flat.len() == 1 {
            let mut value = Value::of(vec![convert(flat[0]); width]);
            value.nonzero = flat[0].nonzero;
            return value;
        }
        if flat.len() < width {
            return Value::unknown(width);
        }
        let components: Vec<Num> = flat.into_iter().take(width).map(convert).collect();
        let nonzero = components
            .iter()
            .any(|c| c.lo > 0.0 || c.hi < 0.0 || c.nonzero);
        Value {
            nonzero,
            ..Value::of(components)
        }
    }

    /// A built-in's result from its arguments' values.
    fn builtin(&mut self, name: &str, values: &[Value], width: usize) -> Value {
        let arg = |i: usize| values.get(i).cloned().unwrap_or_else(|| Value::unknown(0));
        let per = |f: &dyn Fn(&[Num]) -> Num| -> Value {
            if values.iter().any(|v| v.components.is_empty()) {
                return Value::unknown(width);
            }
            Value::of(
                (0..width)
                    .map(|i| {
                        let nums: Vec<Num> = values.iter().map(|v| v.at(i)).collect();
                        f(&nums)
                    })
                    .collect(),
            )
        };
        match name {
            "abs" => per(&|n| {
                let a = n[0];
                let (lo, hi, lo_known, hi_known) = if a.lo >= 0.0 {
                    (a.lo, a.hi, a.lo_known, a.hi_known)
                } else if a.hi <= 0.0 {
                    (-a.hi, -a.lo, a.hi_known, a.lo_known)
                } else if -a.lo > a.hi {
                    (0.0, -a.lo, a.known(), a.lo_known)
                } else {
                    (0.0, a.hi, a.known(), a.hi_known)
                };
                Num {
                    nonzero: a.nonzero,
                    lo_known,
                    hi_known,
                    assumed: a.assumed,
                    nan: a.nan,
                    cause: a.cause,
                    ..Num::range(lo, hi, true)
                }
            }),
            "min" | "max" if values.len() == 2 => per(&|n| {
                let (a, b) = (n[0], n[1]);
                let pick = |x: f64, xk: bool, y: f64, yk: bool| -> (f64, bool) {
                    let take_x = if name == "min" { x < y } else { x > y };
                    if x == y {
                        (x, xk || yk)
                    } else if take_x {
                        (x, xk)
                    } else {
                        (y, yk)
                    }
                };
                // A constant bound is attained whatever the other operand.
                let (lo, lo_known) = pick(a.lo, a.lo_known, b.lo, b.lo_known);
                let (hi, hi_known) = pick(a.hi, a.hi_known, b.hi, b.hi_known);
                let mut num = Num {
                    lo_known,
                    hi_known,
                    assumed: a.assumed || b.assumed,
                    nan: a.nan || b.nan,
                    ..Num::range(lo, hi, true)
                };
                if name == "max" && (a.lo > 0.0 || b.lo > 0.0) {
                    num.nonzero = true;
                }
                num.cause = if is_point(&b) {
                    a.cause.or(b.cause)
                } else {
                    pick_cause(&a, &b)
                };
                num
            }),
            "clamp" if values.len() == 3 => per(&|n| {
                let (x, l, h) = (n[0], n[1], n[2]);
                let lo = x.lo.max(l.lo).min(h.lo);
                let hi = x.hi.max(l.hi).min(h.hi);
                let bound_known = |v: f64, from_x: bool| {
                    if v == l.lo || v == l.hi {
                        l.known()
                    } else if v == h.lo || v == h.hi {
                        h.known()
                    } else {
                        from_x
                    }
                };
                let mut num = Num::range(lo.min(hi), hi.max(lo), true);
                num.lo_known = bound_known(num.lo, x.lo_known);
                num.hi_known = bound_known(num.hi, x.hi_known);
                num.assumed = x.assumed || l.assumed || h.assumed;
                num.cause = x.cause.or(l.cause).or(h.cause);
                num.nonzero = lo > 0.0 || hi < 0.0;
                num
            }),
            "mix" if values.len() == 3 => per(&|n| {
                let (x, y, a) = (n[0], n[1], n[2]);
                if a.lo >= 0.0 && a.hi <= 1.0 {
                    let mut num = x.join(y);
                    num.lo_known &= a.known();
                    num.hi_known &= a.known();
                    num.nonzero = false;
                    num.unit_dot = false;
                    num
                } else {
                    Num::UNKNOWN
                }
            }),
            "smoothstep" | "step" => per(&|n| {
                let mut num = Num::range(0.0, 1.0, n.iter().all(Num::known));
                num.assumed = n.iter().any(|c| c.assumed);
                num.cause = n.iter().find_map(|c| c.cause);
                num
            }),
            "fract" => per(&|n| Num::range(0.0, 1.0, true).from1(&n[0])),
            "sin" | "cos" | "tan" => per(&|n| {
                let a = n[0];
                if is_point(&a) {
                    let f = match name {
                        "sin" => f64::sin,
                        "cos" => f64::cos,
                        _ => f64::tan,
                    };
                    return Num {
                        cause: a.cause,
                        ..Num::point(f(a.lo))
                    };
                }
                if name == "tan" {
                    return Num::UNKNOWN;
                }
                let (lo, hi) = periodic_bounds(name == "cos", a.lo, a.hi);
                let mut num = Num::range(lo, hi, true).from1(&a);
                num.nan = false;
                num
            }),
            "floor" | "ceil" | "trunc" | "round" | "roundEven" => per(&|n| {
                let a = n[0];
                Num::range(a.lo.floor(), a.hi.ceil(), true).from1(&a)
            }),
            "sign" => per(&|n| {
                let a = n[0];
                let lo = if a.lo > 0.0 {
                    1.0
                } else if a.lo == 0.0 {
                    0.0
                } else {
                    -1.0
                };
                let hi = if a.hi < 0.0 {
                    -1.0
                } else if a.hi == 0.0 {
                    0.0
                } else {
                    1.0
                };
                Num::range(lo, hi, true).from1(&a)
            }),
            "exp" | "exp2" | "sqrt" | "log" | "log2" | "inversesqrt" | "asin" | "acos" | "tanh"
            | "radians" | "degrees" | "acosh" | "atanh" => per(&|n| {
                let a = n[0];
                let (f, domain): (fn(f64) -> f64, (f64, f64)) = match name {
                    "exp" => (f64::exp, (f64::NEG_INFINITY, f64::INFINITY)),
                    "exp2" => (f64::exp2, (f64::NEG_INFINITY, f64::INFINITY)),
                    "sqrt" => (f64::sqrt, (0.0, f64::INFINITY)),
                    "log" => (f64::ln, (f64::MIN_POSITIVE, f64::INFINITY)),
                    "log2" => (f64::log2, (f64::MIN_POSITIVE, f64::INFINITY)),
                    "inversesqrt" => (|x: f64| 1.0 / x.sqrt(), (f64::MIN_POSITIVE, f64::INFINITY)),
                    "asin" => (f64::asin, (-1.0, 1.0)),
                    "acos" => (f64::acos, (-1.0, 1.0)),
                    "tanh" => (f64::tanh, (f64::NEG_INFINITY, f64::INFINITY)),
                    "radians" => (f64::to_radians, (f64::NEG_INFINITY, f64::INFINITY)),
                    "degrees" => (f64::to_degrees, (f64::NEG_INFINITY, f64::INFINITY)),
                    "acosh" => (f64::acosh, (1.0, f64::INFINITY)),
                    _ => (f64::atanh, (-1.0, 1.0 - f64::EPSILON)),
                };
                if a.lo < domain.0 || a.hi > domain.1 {
                    // Outside the domain: reported at the call; not judged after.
                    return Num {
                        nan: true,
                        ..Num::UNKNOWN
                    };
                }
                let decreasing = numeric_tables().function(name).is_some_and(|row| {
                    row.monotonic == crate::sema::numeric::Monotonic::Decreasing
                });
                let (x, y) = (f(a.lo), f(a.hi));
                let (lo, hi, lo_known, hi_known) = if decreasing {
                    (y, x, a.hi_known, a.lo_known)
                } else {
                    (x, y, a.lo_known, a.hi_known)
                };
                Num {
                    lo_known,
                    hi_known,
                    assumed: a.assumed,
                    nan: a.nan,
                    cause: a.cause,
                    ..Num::range(lo, hi, true)
                }
            }),
            "pow" if values.len() == 2 => per(&|n| {
                let (x, y) = (n[0], n[1]);
                if x.lo < 0.0 || (x.lo == 0.0 && y.lo <= 0.0) {
                    return Num {
                        nan: true,
                        ..Num::UNKNOWN
                    };
                }
                let corners = [
                    x.lo.powf(y.lo),
                    x.lo.powf(y.hi),
                    x.hi.powf(y.lo),
                    x.hi.powf(y.hi),
                ];
                if corners.iter().any(|c| c.is_nan()) {
                    return Num::UNKNOWN;
                }
                Num::range(
                    corners.iter().copied().fold(f64::INFINITY, f64::min),
                    corners.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                    true,
                )
                .from2(&x, &y)
            }),
            "mod" if values.len() == 2 => per(&|n| {
                let (x, y) = (n[0], n[1]);
                if y.lo > 0.0 {
                    let mut num = Num::range(0.0, y.hi, true).from2(&x, &y);
                    if x.lo >= 0.0 && x.hi < y.lo {
                        num.lo = x.lo;
                        num.hi = x.hi;
                    }
                    num
                } else {
                    Num::UNKNOWN
                }
            }),
            "length" | "distance" => {
                let v = if name == "distance" && values.len() == 2 {
                    self.arith(Arith::Sub, &arg(0), &arg(1), false)
                } else {
                    arg(0)
                };
                if v.components.is_empty() {
                    return Value::unknown(width);
                }
                let mut lo2 = 0.0;
                let mut hi2 = 0.0;
                let mut known = true;
                let mut assumed = false;
                let mut cause = None;
                for c in &v.components {
                    let (l, h) = if c.lo >= 0.0 {
                        (c.lo * c.lo, c.hi * c.hi)
                    } else if c.hi <= 0.0 {
                        (c.hi * c.hi, c.lo * c.lo)
                    } else {
                        (0.0, (c.lo * c.lo).max(c.hi * c.hi))
                    };
                    lo2 += l;
                    hi2 += h;
                    known &= c.known();
                    assumed |= c.assumed;
                    cause = cause.or(c.cause);
                }
                let mut num = Num::range(lo2.sqrt(), hi2.sqrt(), known);
                num.assumed = assumed;
                num.cause = cause;
                num.nonzero = v.nonzero || lo2 > 0.0;
                if v.unit {
                    num = Num {
                        lo: 1.0,
                        hi: 1.0,
                        nonzero: true,
                        ..num
                    };
                }
                Value::scalar(num)
            }
            "normalize" => {
                let v = arg(0);
                if v.components.is_empty() {
                    return Value::unknown(width);
                }
                // An unknown vector is not judged: its normalisation is taken as a unit vector.
                let zero = v.may_be_zero_vector() && v.components.iter().all(Num::known);
                let length = v.components.iter().map(|c| c.lo * c.lo).sum::<f64>().sqrt();
                let exact = v.components.iter().all(is_point) && length > 0.0;
                let components = v
                    .components
                    .iter()
                    .map(|c| {
                        if exact {
                            return Num {
                                cause: c.cause,
                                ..Num::point(c.lo / length)
                            };
                        }
                        // A component reaches ±1 only when the others are 0
                        // together: those bounds are never evidence.
                        let (lo, lo_known) = if c.lo >= 0.0 {
                            (0.0, c.lo == 0.0 && c.lo_known)
                        } else {
                            (-1.0, false)
                        };
                        let (hi, hi_known) = if c.hi <= 0.0 {
                            (0.0, c.hi == 0.0 && c.hi_known)
                        } else {
                            (1.0, false)
                        };
                        Num {
                            lo_known: lo_known && !zero,
                            hi_known: hi_known && !zero,
                            nonzero: c.lo > 0.0 || c.hi < 0.0 || c.nonzero,
                            nan: zero || c.nan,
                            assumed: c.assumed,
                            cause: c.cause,
                            ..Num::range(lo, hi, true)
                        }
                    })
                    .collect();
                Value {
                    unit: !zero,
                    nonzero: !zero,
                    ..Value::of(components)
                }
            }
            "dot" if values.len() == 2 => {
                let (a, b) = (arg(0), arg(1));
                if a.components.is_empty() || b.components.is_empty() {
                    return Value::unknown(width);
                }
                let products = self.arith(Arith::Mul, &a, &b, false);
                let sum = products
                    .components
                    .iter()
                    .copied()
                    .reduce(|x, y| Num::range(x.lo + y.lo, x.hi + y.hi, true).from2(&x, &y))
                    .unwrap_or(Num::UNKNOWN);
                let mut sum = sum;
                if a.unit && b.unit {
                    sum.lo = sum.lo.max(-1.0);
                    sum.hi = sum.hi.min(1.0);
                    sum.unit_dot = true;
                    sum.lo_known = true;
                    sum.hi_known = true;
                }
                Value::scalar(sum)
            }
            "atan" => per(&|n| {
                let mut num = if n.len() == 1 {
                    Num::range(
                        -std::f64::consts::FRAC_PI_2,
                        std::f64::consts::FRAC_PI_2,
                        true,
                    )
                } else {
                    Num::range(-std::f64::consts::PI, std::f64::consts::PI, true)
                };
                let known = n.iter().all(Num::known);
                num.lo_known = known;
                num.hi_known = known;
                num.cause = n.iter().find_map(|c| c.cause);
                num
            }),
            _ => Value::unknown(width),
        }
    }
}

#[derive(Debug, Clone, Copy)]
enum Arith {
    Add,
    Sub,
    Mul,
    Div,
}

#[derive(Debug, Clone, Copy)]
enum Relation {
    Less,
    AtMost,
    Greater,
    AtLeast,
    Equal,
    NotEqual,
}

impl Relation {
    fn negated(self) -> Relation {
        match self {
            Relation::Less => Relation::AtLeast,
            Relation::AtMost => Relation::Greater,
            Relation::Greater => Relation::AtMost,
            Relation::AtLeast => Relation::Less,
            Relation::Equal => Relation::NotEqual,
            Relation::NotEqual => Relation::Equal,
        }
    }

    /// `a R b` as `b R' a`.
    fn flipped(self) -> Relation {
        match self {
            Relation::Less => Relation::Greater,
            Relation::AtMost => Relation::AtLeast,
            Relation::Greater => Relation::Less,
            Relation::AtLeast => Relation::AtMost,
            other => other,
        }
    }
}

/// Bounds of `sin` (or `cos`) over `[lo, hi]`: the values at the ends, and
/// ±1 where a crest or trough lies inside.
fn periodic_bounds(cosine: bool, lo: f64, hi: f64) -> (f64, f64) {
    use std::f64::consts::{FRAC_PI_2, PI, TAU};
    if !lo.is_finite() || !hi.is_finite() || hi - lo >= TAU {
        return (-1.0, 1.0);
    }
    // cos(x) = sin(x + pi/2).
    let shift = if cosine { FRAC_PI_2 } else { 0.0 };
    let (a, b) = ((lo + shift).sin(), (hi + shift).sin());
    let contains = |phase: f64| {
        // A point phase + 2 pi k inside [lo + shift, hi + shift].
        let k = ((lo + shift - phase) / TAU).ceil();
        phase + k * TAU <= hi + shift
    };
    let top = if contains(FRAC_PI_2) { 1.0 } else { a.max(b) };
    let bottom = if contains(-FRAC_PI_2) || contains(PI + FRAC_PI_2) {
        -1.0
    } else {
        a.min(b)
    };
    (bottom, top)
}

fn precision_of(precision: &ast::PrecisionQualifier) -> Precision {
    match precision.content {
        ast::PrecisionQualifierData::High => Precision::Highp,
        ast::PrecisionQualifierData::Medium => Precision::Mediump,
        ast::PrecisionQualifierData::Low => Precision::Lowp,
    }
}

fn is_point(num: &Num) -> bool {
    num.known() && num.lo == num.hi
}

/// The range of corner values, each bound as well known as the corner it comes from.
fn extremes(corners: &[(f64, bool)]) -> Num {
    if corners.iter().any(|(v, _)| v.is_nan()) {
        return Num {
            nan: true,
            ..Num::UNKNOWN
        };
    }
    let (mut lo, mut lo_known) = corners[0];
    let (mut hi, mut hi_known) = corners[0];
    for &(v, k) in &corners[1..] {
        if v < lo || (v == lo && k) {
            lo_known = if v == lo { lo_known || k } else { k };
            lo = v;
        }
        if v > hi || (v == hi && k) {
            hi_known = if v == hi { hi_known || k } else { k };
            hi = v;
        }
    }
    Num {
        lo_known,
        hi_known,
        ..Num::range(lo, hi, true)
    }
}

fn negate(num: &Num) -> Num {
    Num {
        lo: -num.hi,
        hi: -num.lo,
        lo_known: num.hi_known,
        hi_known: num.lo_known,
        ..*num
    }
}

/// A product of bounds where 0 times infinity is 0 (the bound, not IEEE's NaN).
fn mul(a: f64, b: f64) -> f64 {
    if a == 0.0 || b == 0.0 {
        0.0
    } else {
        a * b
    }
}

/// The variable a condition's operand reads, and the component for `v.x`.
fn place(expr: &ast::Expr) -> Option<(&ast::Identifier, &ast::Expr, Option<usize>)> {
    match &expr.content {
        ast::ExprData::Variable(variable) => Some((variable, expr, None)),
        ast::ExprData::Dot(base, field) => match (&base.content, swizzle_indices(&field.0)) {
            (ast::ExprData::Variable(variable), Some(indices)) if indices.len() == 1 => {
                Some((variable, base, Some(indices[0])))
            }
            _ => None,
        },
        _ => None,
    }
}

fn swizzle_indices(field: &str) -> Option<Vec<usize>> {
    if field.is_empty() || field.len() > 4 {
        return None;
    }
    for set in ["xyzw", "rgba", "stpq"] {
        let indices: Option<Vec<usize>> = field.chars().map(|c| set.find(c)).collect();
        if let Some(indices) = indices {
            return Some(indices);
        }
    }
    None
}

/// `[0, 1]`, `[0, inf)`, `(-inf, inf)`.
pub fn format_range(lo: f64, hi: f64) -> String {
    let left = if lo == f64::NEG_INFINITY {
        "(-inf".to_owned()
    } else {
        format!("[{}", format_number(lo))
    };
    let right = if hi == f64::INFINITY {
        "inf)".to_owned()
    } else {
        format!("{}]", format_number(hi))
    };
    format!("{left}, {right}")
}

pub fn format_number(x: f64) -> String {
    if x == x.trunc() && x.abs() < 1e15 {
        return format!("{}", x as i64);
    }
    let text = format!("{x:.6}");
    text.trim_end_matches('0').trim_end_matches('.').to_owned()
}

/// `glint debug ranges`-style text of the sites, for tests and debugging.
pub fn render_sites(analysis: &Analysis, line_col: &dyn Fn(Span) -> (u32, u32)) -> String {
    let mut out = String::new();
    for site in &analysis.sites {
        let (line, column) = line_col(site.span);
        let kind = match &site.kind {
            SiteKind::Call(name) => format!("call `{name}`"),
            SiteKind::Divide => "division".to_owned(),
            SiteKind::Subtract => "subtraction".to_owned(),
            SiteKind::Operation(op) => format!("operation `{op}`"),
        };
        let operands: Vec<String> = site
            .operands
            .iter()
            .map(|value| {
                let parts: Vec<String> = value
                    .components
                    .iter()
                    .map(|c| {
                        let mut text = format_range(c.lo, c.hi);
                        if !c.lo_known {
                            text.insert(0, '?');
                        }
                        if !c.hi_known {
                            text.push('?');
                        }
                        if c.assumed {
                            text.push('~');
                        }
                        if c.nonzero {
                            text.push_str("!=0");
                        }
                        if c.unit_dot {
                            text.push_str(" unit-dot");
                        }
                        text
                    })
                    .collect();
                let mut text = parts.join(" ");
                if value.unit {
                    text.push_str(" unit");
                }
                if value.nonzero {
                    text.push_str(" nonzero");
                }
                text
            })
            .collect();
        out.push_str(&format!(
            "{line}:{column} {kind}: {}\n",
            operands.join("; ")
        ));
    }
    out
}
