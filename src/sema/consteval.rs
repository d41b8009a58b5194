//! Constant expressions (GLSL 4.60 §4.3.3, ESSL 3.20 §4.3.3): whether an
//! expression is one, and, for scalars, its value folded with the types'
//! semantics (32-bit wrapping integers, single-precision floats). Array sizes,
//! constant indices and `const` initializers query this.

use crate::syntax::ast;
use crate::syntax::Span;

use super::resolve::node_span;

/// A folded scalar value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Bool(bool),
    Int(i32),
    UInt(u32),
    Float(f32),
    Double(f64),
}

impl Value {
    /// The value as an integer, when it is one.
    pub fn integer(self) -> Option<i64> {
        match self {
            Value::Int(n) => Some(n.into()),
            Value::UInt(n) => Some(n.into()),
            _ => None,
        }
    }

    fn as_f64(self) -> f64 {
        match self {
            Value::Bool(b) => f64::from(u8::from(b)),
            Value::Int(n) => n.into(),
            Value::UInt(n) => n.into(),
            Value::Float(x) => x.into(),
            Value::Double(x) => x,
        }
    }

    fn rank(self) -> u8 {
        match self {
            Value::Bool(_) => 0,
            Value::Int(_) => 1,
            Value::UInt(_) => 2,
            Value::Float(_) => 3,
            Value::Double(_) => 4,
        }
    }

    /// Converted to the base of `like` (the implicit conversions of §4.1.10).
    fn promote(self, like: Value) -> Value {
        match (self, like) {
            (Value::Int(n), Value::UInt(_)) => Value::UInt(n as u32),
            (v, Value::Float(_)) if !matches!(v, Value::Float(_)) => {
                Value::Float(v.as_f64() as f32)
            }
            (v, Value::Double(_)) => Value::Double(v.as_f64()),
            (v, _) => v,
        }
    }
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Bool(b) => write!(f, "{b}"),
            Value::Int(n) => write!(f, "{n}"),
            Value::UInt(n) => write!(f, "{n}u"),
            Value::Float(x) => write!(f, "{x:?}"),
            Value::Double(x) => write!(f, "{x:?}lf"),
        }
    }
}

/// What glint knows about an expression's constness.
#[derive(Debug, Clone, PartialEq)]
pub enum Const {
    /// A constant expression with this value.
    Value(Value),
    /// A constant expression whose value glint does not fold (a vector, a builtin
    /// function's result, an implementation-dependent builtin constant).
    Constant,
    /// Not a constant expression, because of the part at `span`.
    NotConstant { span: Span, why: String },
    /// Glint cannot tell (an unresolved name, an extension construct).
    Unknown,
}

impl Const {
    pub fn value(&self) -> Option<Value> {
        match self {
            Const::Value(v) => Some(*v),
            _ => None,
        }
    }

    fn not(span: Span, why: impl Into<String>) -> Const {
        Const::NotConstant {
            span,
            why: why.into(),
        }
    }
}

/// How names and calls are judged: the checker knows the symbols.
pub trait Env {
    /// The constness of a variable use.
    fn variable(&self, name: &ast::Identifier) -> Const;
    /// Whether a call of `name` is a call to a function the shader defines.
    fn user_function(&self, name: &ast::Identifier) -> bool;
    /// The size of the array an expression denotes, when known (for `.length()`).
    fn array_length(&self, expr: &ast::Expr) -> Option<u32>;
    /// Whether the version counts a sequence (`a, b`) of constant expressions as
    /// one (before GLSL 4.20 and GLSL ES 3.00).
    fn sequence_is_constant(&self) -> bool {
        false
    }
    /// Whether a builtin call with constant arguments is a constant
    /// expression (from GLSL 1.20; not in GLSL 1.10).
    fn builtin_calls_constant(&self) -> bool {
        true
    }
}

/// Builtin integer constants at their minimum values (`rules/builtins`)
/// times `factor`: folding a value twice, at factor 1 and at a large factor,
/// tells what holds whatever an implementation's limits are. Other names are
/// `Unknown`.
pub struct ImplementationLimits {
    pub factor: i64,
}

impl ImplementationLimits {
    /// The two factors a value is folded with: the limits at their minimums,
    /// and far larger.
    pub const FACTORS: [i64; 2] = [1, 64];

    /// The value of builtin constant `name` under this factor.
    pub fn limit(&self, name: &str) -> Option<i64> {
        super::builtins::builtins()
            .variable_rows(name)
            .find(|row| row.storage == "const" && row.ty == "int")
            .and_then(|row| row.value.as_ref()?.as_i64())
            .map(|v| v * self.factor)
    }
}

impl Env for ImplementationLimits {
    fn variable(&self, name: &ast::Identifier) -> Const {
        match self.limit(&name.0).and_then(|v| i32::try_from(v).ok()) {
            Some(v) => Const::Value(Value::Int(v)),
            None => Const::Unknown,
        }
    }
    fn user_function(&self, _: &ast::Identifier) -> bool {
        false
    }
    fn array_length(&self, _: &ast::Expr) -> Option<u32> {
        None
    }
}

/// An environment without names: every variable is `Unknown`. For values that
/// must be literals or folded without the shader's symbols (layout values).
pub struct NoNames;

impl Env for NoNames {
    fn variable(&self, _: &ast::Identifier) -> Const {
        Const::Unknown
    }
    fn user_function(&self, _: &ast::Identifier) -> bool {
        false
    }
    fn array_length(&self, _: &ast::Expr) -> Option<u32> {
        None
    }
}

/// The integer value of `expr` folded without names, if it has one.
/// Whether an expression is a literal, possibly negated (`2`, `-1.5`, `true`).
pub fn is_literal(expr: &ast::Expr) -> bool {
    match &expr.content {
        ast::ExprData::IntConst(_)
        | ast::ExprData::UIntConst(_)
        | ast::ExprData::BoolConst(_)
        | ast::ExprData::FloatConst(_)
        | ast::ExprData::DoubleConst(_) => true,
        ast::ExprData::Unary(op, operand) => {
            matches!(op.content, ast::UnaryOpData::Minus) && is_literal(operand)
        }
        _ => false,
    }
}

pub fn literal_integer(expr: &ast::Expr) -> Option<i64> {
    eval(expr, &NoNames).value().and_then(Value::integer)
}

/// Builtin functions whose calls are never constant expressions, even with
/// constant arguments (GLSL 4.60 §4.3.3 excepts "the texture lookup
/// functions"; the others read or write state).
fn never_constant(name: &str) -> bool {
    const PREFIXES: &[&str] = &[
        "texture",
        "shadow",
        "noise",
        "image",
        "atomic",
        "interpolate",
        "dFd",
        "fwidth",
        "Emit",
        "End",
        "barrier",
        "memoryBarrier",
        "groupMemoryBarrier",
        "subgroup",
        "anyInvocation",
        "allInvocations",
        "ftransform",
    ];
    PREFIXES.iter().any(|p| name.starts_with(p))
}

/// Combine the constness of several operands: not constant if any is not,
/// unknown if any is unknown, else constant.
fn all(parts: impl IntoIterator<Item = Const>) -> Const {
    let mut result = Const::Constant;
    for part in parts {
        match part {
            Const::NotConstant { .. } => return part,
            Const::Unknown => result = Const::Unknown,
            _ => {}
        }
    }
    result
}

pub fn eval(expr: &ast::Expr, env: &dyn Env) -> Const {
    match &expr.content {
        ast::ExprData::IntConst(n) => Const::Value(Value::Int(*n)),
        ast::ExprData::UIntConst(n) => Const::Value(Value::UInt(*n)),
        ast::ExprData::BoolConst(b) => Const::Value(Value::Bool(*b)),
        ast::ExprData::FloatConst(x) => Const::Value(Value::Float(*x)),
        ast::ExprData::DoubleConst(x) => Const::Value(Value::Double(*x)),
        ast::ExprData::Variable(name) => env.variable(name),
        ast::ExprData::Unary(op, operand) => {
            if matches!(op.content, ast::UnaryOpData::Inc | ast::UnaryOpData::Dec) {
                return Const::not(
                    node_span(expr),
                    "an increment or decrement writes a variable",
                );
            }
            match eval(operand, env) {
                Const::Value(v) => unary(&op.content, v).map_or(Const::Constant, Const::Value),
                other => other,
            }
        }
        ast::ExprData::Binary(op, left, right) => {
            let (l, r) = (eval(left, env), eval(right, env));
            match (&l, &r) {
                (Const::Value(a), Const::Value(b)) => {
                    binary(&op.content, *a, *b).map_or(Const::Constant, Const::Value)
                }
                _ => all([l, r]),
            }
        }
        ast::ExprData::Ternary(condition, yes, no) => {
            let c = eval(condition, env);
            let (y, n) = (eval(yes, env), eval(no, env));
            match c {
                Const::Value(Value::Bool(true)) if !matches!(n, Const::NotConstant { .. }) => y,
                Const::Value(Value::Bool(false)) if !matches!(y, Const::NotConstant { .. }) => n,
                c => all([c, y, n]),
            }
        }
        ast::ExprData::Assignment(..) => Const::not(
            node_span(expr),
            "an assignment is not a constant expression",
        ),
        ast::ExprData::Comma(first, second) if env.sequence_is_constant() => {
            match (eval(first, env), eval(second, env)) {
                (Const::NotConstant { span, why }, _) => Const::NotConstant { span, why },
                (_, value) => value,
            }
        }
        ast::ExprData::Comma(..) => Const::not(
            node_span(expr),
            "the sequence operator `,` is not part of a constant expression",
        ),
        ast::ExprData::Bracket(base, index) => all([eval(base, env), eval(index, env)]),
        ast::ExprData::Dot(base, _) => match eval(base, env) {
            Const::Value(_) | Const::Constant => Const::Constant,
            other => other,
        },
        ast::ExprData::PostInc(_) | ast::ExprData::PostDec(_) => Const::not(
            node_span(expr),
            "an increment or decrement writes a variable",
        ),
        ast::ExprData::FunCall(function, arguments) => call(expr, function, arguments, env),
    }
}

fn call(
    expr: &ast::Expr,
    function: &ast::FunIdentifier,
    arguments: &[ast::Expr],
    env: &dyn Env,
) -> Const {
    match &function.content {
        ast::FunIdentifierData::TypeSpecifier(specifier) => {
            let values: Vec<Const> = arguments.iter().map(|a| eval(a, env)).collect();
            // Scalar conversions fold; other constructors are constant when their arguments are.
            if let ([Const::Value(v)], None) = (values.as_slice(), &specifier.array_specifier) {
                if let Some(converted) = convert(&specifier.ty, *v) {
                    return Const::Value(converted);
                }
            }
            all(values)
        }
        ast::FunIdentifierData::Expr(callee) => match &callee.content {
            ast::ExprData::Variable(name) => {
                if env.user_function(name) {
                    return Const::not(
                        node_span(expr),
                        format!("`{}` is a user-defined function; only builtin functions make constant expressions", name.0),
                    );
                }
                if never_constant(&name.0) {
                    return Const::not(
                        node_span(expr),
                        format!(
                            "`{}` is not a constant expression even with constant arguments",
                            name.0
                        ),
                    );
                }
                if !env.builtin_calls_constant() {
                    return Const::not(
                        node_span(expr),
                        format!(
                            "`{}` is a function call, which is never a constant expression in this version",
                            name.0
                        ),
                    );
                }
                all(arguments.iter().map(|a| eval(a, env)))
            }
            ast::ExprData::Dot(object, method) if method.0 == "length" => {
                match env.array_length(object) {
                    Some(n) => Const::Value(Value::Int(n as i32)),
                    None => Const::Unknown,
                }
            }
            _ => Const::Unknown,
        },
    }
}

fn convert(ty: &ast::TypeSpecifierNonArray, v: Value) -> Option<Value> {
    Some(match &ty.content {
        ast::TypeSpecifierNonArrayData::Int => Value::Int(match v {
            Value::Bool(b) => i32::from(b),
            Value::Int(n) => n,
            Value::UInt(n) => n as i32,
            Value::Float(x) => x as i32,
            Value::Double(x) => x as i32,
        }),
        ast::TypeSpecifierNonArrayData::UInt => Value::UInt(match v {
            Value::Bool(b) => u32::from(b),
            Value::Int(n) => n as u32,
            Value::UInt(n) => n,
            // Negative floats convert to uint undefined (§5.4.1): do not fold.
            Value::Float(x) if x >= 0.0 => x as u32,
            Value::Double(x) if x >= 0.0 => x as u32,
            _ => return None,
        }),
        ast::TypeSpecifierNonArrayData::Float => Value::Float(v.as_f64() as f32),
        ast::TypeSpecifierNonArrayData::Double => Value::Double(v.as_f64()),
        ast::TypeSpecifierNonArrayData::Bool => Value::Bool(v.as_f64() != 0.0),
        _ => return None,
    })
}

fn unary(op: &ast::UnaryOpData, v: Value) -> Option<Value> {
    Some(match (op, v) {
        (ast::UnaryOpData::Add, v) => v,
        (ast::UnaryOpData::Minus, Value::Int(n)) => Value::Int(n.wrapping_neg()),
        (ast::UnaryOpData::Minus, Value::UInt(n)) => Value::UInt(n.wrapping_neg()),
        (ast::UnaryOpData::Minus, Value::Float(x)) => Value::Float(-x),
        (ast::UnaryOpData::Minus, Value::Double(x)) => Value::Double(-x),
        (ast::UnaryOpData::Not, Value::Bool(b)) => Value::Bool(!b),
        (ast::UnaryOpData::Complement, Value::Int(n)) => Value::Int(!n),
        (ast::UnaryOpData::Complement, Value::UInt(n)) => Value::UInt(!n),
        _ => return None,
    })
}

fn binary(op: &ast::BinaryOpData, a: Value, b: Value) -> Option<Value> {
    use ast::BinaryOpData as Op;
    if let (Value::Bool(x), Value::Bool(y)) = (a, b) {
        return Some(Value::Bool(match op {
            Op::And => x && y,
            Op::Or => x || y,
            Op::Xor => x != y,
            Op::Equal => x == y,
            Op::NonEqual => x != y,
            _ => return None,
        }));
    }
    // Shifts keep the left operand's type; other operators convert to the wider one.
    if matches!(op, Op::LShift | Op::RShift) {
        let amount = b.integer()?;
        if !(0..32).contains(&amount) {
            return None; // undefined (§5.9)
        }
        return Some(match (a, op) {
            (Value::Int(n), Op::LShift) => Value::Int(n.wrapping_shl(amount as u32)),
            (Value::Int(n), _) => Value::Int(n >> amount),
            (Value::UInt(n), Op::LShift) => Value::UInt(n.wrapping_shl(amount as u32)),
            (Value::UInt(n), _) => Value::UInt(n >> amount),
            _ => return None,
        });
    }
    let (a, b) = if a.rank() >= b.rank() {
        (a, b.promote(a))
    } else {
        (a.promote(b), b)
    };
    let compare = |ordering: Option<std::cmp::Ordering>| -> Option<Value> {
        let ordering = ordering?;
        Some(Value::Bool(match op {
            Op::Lt => ordering.is_lt(),
            Op::Gt => ordering.is_gt(),
            Op::Lte => ordering.is_le(),
            Op::Gte => ordering.is_ge(),
            Op::Equal => ordering.is_eq(),
            Op::NonEqual => ordering.is_ne(),
            _ => return None,
        }))
    };
    match (a, b) {
        (Value::Int(x), Value::Int(y)) => Some(match op {
            Op::Add => Value::Int(x.wrapping_add(y)),
            Op::Sub => Value::Int(x.wrapping_sub(y)),
            Op::Mult => Value::Int(x.wrapping_mul(y)),
            // Division by zero is undefined (§5.9): not folded.
            Op::Div if y != 0 => Value::Int(x.wrapping_div(y)),
            Op::Mod if y != 0 => Value::Int(x.wrapping_rem(y)),
            Op::BitAnd => Value::Int(x & y),
            Op::BitOr => Value::Int(x | y),
            Op::BitXor => Value::Int(x ^ y),
            _ => return compare(Some(x.cmp(&y))),
        }),
        (Value::UInt(x), Value::UInt(y)) => Some(match op {
            Op::Add => Value::UInt(x.wrapping_add(y)),
            Op::Sub => Value::UInt(x.wrapping_sub(y)),
            Op::Mult => Value::UInt(x.wrapping_mul(y)),
            Op::Div if y != 0 => Value::UInt(x / y),
            Op::Mod if y != 0 => Value::UInt(x % y),
            Op::BitAnd => Value::UInt(x & y),
            Op::BitOr => Value::UInt(x | y),
            Op::BitXor => Value::UInt(x ^ y),
            _ => return compare(Some(x.cmp(&y))),
        }),
        (Value::Float(x), Value::Float(y)) => Some(match op {
            Op::Add => Value::Float(x + y),
            Op::Sub => Value::Float(x - y),
            Op::Mult => Value::Float(x * y),
            Op::Div => Value::Float(x / y),
            _ => return compare(x.partial_cmp(&y)),
        }),
        (Value::Double(x), Value::Double(y)) => Some(match op {
            Op::Add => Value::Double(x + y),
            Op::Sub => Value::Double(x - y),
            Op::Mult => Value::Double(x * y),
            Op::Div => Value::Double(x / y),
            _ => return compare(x.partial_cmp(&y)),
        }),
        _ => None,
    }
}

/// The value of `layout(wanted = N)` in a qualifier: `None` when absent,
/// `Some(None)` when present without a literal integer value.
pub fn layout_integer(qualifier: &ast::TypeQualifier, wanted: &str) -> Option<Option<i64>> {
    layout_id(qualifier, wanted).map(|(_, value)| value.and_then(literal_integer))
}

/// The first `layout` id named `wanted` (case-insensitively) and its value.
pub fn layout_id<'q>(
    qualifier: &'q ast::TypeQualifier,
    wanted: &str,
) -> Option<(&'q ast::LayoutQualifierSpec, Option<&'q ast::Expr>)> {
    qualifier
        .qualifiers
        .iter()
        .filter_map(|spec| match &spec.content {
            ast::TypeQualifierSpecData::Layout(layout) => Some(layout),
            _ => None,
        })
        .flat_map(|layout| &layout.ids)
        .find_map(|id| match &id.content {
            ast::LayoutQualifierSpecData::Identifier(name, value)
                if name.0.eq_ignore_ascii_case(wanted) =>
            {
                Some((id, value.as_deref()))
            }
            _ => None,
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integer_arithmetic_wraps_at_32_bits() {
        let max = Value::Int(i32::MAX);
        assert_eq!(
            binary(&ast::BinaryOpData::Add, max, Value::Int(1)),
            Some(Value::Int(i32::MIN))
        );
        assert_eq!(binary(&ast::BinaryOpData::Div, max, Value::Int(0)), None);
    }

    #[test]
    fn floats_fold_in_single_precision() {
        let third = binary(
            &ast::BinaryOpData::Div,
            Value::Float(1.0),
            Value::Float(3.0),
        );
        assert_eq!(third, Some(Value::Float(1.0f32 / 3.0f32)));
        // Mixed int and float converts the int (§4.1.10).
        assert_eq!(
            binary(&ast::BinaryOpData::Mult, Value::Int(2), Value::Float(0.5)),
            Some(Value::Float(1.0))
        );
    }

    #[test]
    fn shifts_out_of_range_are_not_folded() {
        assert_eq!(
            binary(&ast::BinaryOpData::LShift, Value::Int(1), Value::Int(32)),
            None
        );
        assert_eq!(
            binary(&ast::BinaryOpData::LShift, Value::UInt(1), Value::Int(31)),
            Some(Value::UInt(1 << 31))
        );
    }
}
