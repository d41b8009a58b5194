//! The limits that keep every pass bounded: how deep a tree glint analyses and
//! how far macros may expand. Past a limit the file gets one `resource-limit`
//! diagnostic and no analysis, instead of a stack overflow or a run without end.

use glsl_lang::ast;
use glsl_lang::visitor::{HostMut, Visit, VisitorMut};

use super::diagnostic::Diagnostic;
use super::meta::resource_limit::RESOURCE_LIMIT;
use crate::syntax::Span;

/// The deepest nesting analysed: of brackets in the text, and of operators in
/// one expression (`a+a+…+a` nests one level per `+`). The recursive passes
/// use well under 2 KB of stack a level, so this fits the checking threads'
/// stack (`guard::FILE_STACK_BYTES`) several times over.
pub const MAX_NESTING: usize = 25_000;

/// The factor of the default cap on preprocessed tokens: a file may expand to
/// this many times its own tokens (and those of the files it includes), plus
/// [`EXPANSION_ALLOWANCE`].
pub const DEFAULT_EXPANSION_FACTOR: u64 = 64;

/// Tokens every file may expand to whatever its size, so that a small file with
/// a few generous macros is never refused.
pub const EXPANSION_ALLOWANCE: u64 = 1 << 16;

/// The diagnostic for brackets nested deeper than [`MAX_NESTING`].
pub fn bracket_nesting(depth: usize, at: Span) -> Diagnostic {
    Diagnostic::new(
        &RESOURCE_LIMIT,
        at,
        format!("brackets nest {depth} deep, past glint's limit of {MAX_NESTING}"),
    )
    .note("glint did not analyse this file, so that its passes stay bounded")
    .help("split the nested code into functions")
}

/// The diagnostic for an expression nested deeper than [`MAX_NESTING`].
pub fn expression_nesting(depth: usize, at: Span) -> Diagnostic {
    Diagnostic::new(
        &RESOURCE_LIMIT,
        at,
        format!("an expression nests {depth} operators deep, past glint's limit of {MAX_NESTING}"),
    )
    .note("glint did not analyse this file, so that its passes stay bounded")
    .help("split the expression into several statements")
}

/// The diagnostic for a file whose preprocessing passes the token cap.
pub fn expansion(cap: u64, at: Span) -> Diagnostic {
    Diagnostic::new(
        &RESOURCE_LIMIT,
        at,
        format!("macro expansion exceeds {cap} tokens"),
    )
    .note("glint stopped preprocessing this file and did not analyse it")
    .help("check the macros and includes for repeated expansion, or raise `max-expansion` in `glint.toml`")
}

/// The deepest expression of `unit`, measured without recursion. Expressions
/// deeper than [`MAX_NESTING`] are taken apart iteratively, so that dropping
/// the tree cannot overflow the stack either; the caller must not analyse the
/// tree when the result is above the limit.
pub fn deepest_expression(unit: &mut ast::TranslationUnit) -> (usize, Option<Span>) {
    let mut measure = Measure {
        deepest: 0,
        at: None,
    };
    unit.visit_mut(&mut measure);
    (measure.deepest, measure.at)
}

struct Measure {
    deepest: usize,
    at: Option<Span>,
}

impl VisitorMut for Measure {
    fn visit_expr(&mut self, expr: &mut ast::Expr) -> Visit {
        let depth = expression_depth(expr);
        if depth > self.deepest {
            self.deepest = depth;
            self.at = expr.span.map(|s| {
                Span::new(
                    s.source_id().number(),
                    u32::from(s.start().offset) as usize,
                    u32::from(s.end().offset) as usize,
                )
            });
        }
        if depth > MAX_NESTING {
            let taken = std::mem::replace(expr, ast::Expr::new(ast::ExprData::IntConst(0), None));
            dismantle(taken);
        }
        // The depth of the sub-expressions is part of this one's.
        Visit::Parent
    }
}

fn children(expr: &ast::Expr) -> Vec<&ast::Expr> {
    use ast::ExprData::*;
    match &expr.content {
        Variable(_) | IntConst(_) | UIntConst(_) | BoolConst(_) | FloatConst(_)
        | DoubleConst(_) => Vec::new(),
        Unary(_, a) | Dot(a, _) | PostInc(a) | PostDec(a) => vec![a],
        Binary(_, a, b) | Assignment(a, _, b) | Bracket(a, b) | Comma(a, b) => vec![a, b],
        Ternary(a, b, c) => vec![a, b, c],
        FunCall(name, arguments) => {
            let mut all: Vec<&ast::Expr> = arguments.iter().collect();
            if let ast::FunIdentifierData::Expr(callee) = &name.content {
                all.push(callee);
            }
            all
        }
    }
}

fn expression_depth(expr: &ast::Expr) -> usize {
    let mut deepest = 0;
    let mut stack = vec![(expr, 1usize)];
    while let Some((expr, depth)) = stack.pop() {
        deepest = deepest.max(depth);
        stack.extend(children(expr).into_iter().map(|c| (c, depth + 1)));
    }
    deepest
}

/// Drops `expr` with an explicit stack: each node loses its children before it
/// is dropped, so no drop recurses more than one level.
fn dismantle(expr: ast::Expr) {
    use ast::ExprData::*;
    let mut stack = vec![expr];
    while let Some(expr) = stack.pop() {
        match expr.content {
            Variable(_) | IntConst(_) | UIntConst(_) | BoolConst(_) | FloatConst(_)
            | DoubleConst(_) => {}
            Unary(_, a) | Dot(a, _) | PostInc(a) | PostDec(a) => stack.push(*a),
            Binary(_, a, b) | Assignment(a, _, b) | Bracket(a, b) | Comma(a, b) => {
                stack.push(*a);
                stack.push(*b);
            }
            Ternary(a, b, c) => {
                stack.push(*a);
                stack.push(*b);
                stack.push(*c);
            }
            FunCall(name, arguments) => {
                stack.extend(arguments);
                if let ast::FunIdentifierData::Expr(callee) = name.content {
                    stack.push(*callee);
                }
            }
        }
    }
}

/// Whether decoded text looks like a binary file rather than shader source:
/// in its first 8 KiB, at least 8 NUL or C0 control bytes (other than tab,
/// line breaks, vertical tab and form feed) and, with the bytes that were not
/// UTF-8, a tenth of it. A stray NUL in a text file, or Latin-1 comments,
/// stay ordinary `invalid-encoding` findings. Returns the first such byte.
pub fn binary_offset(text: &[u8]) -> Option<usize> {
    let mut end = text.len().min(8192);
    while end < text.len() && (text[end] & 0xc0) == 0x80 {
        end += 1;
    }
    let sample = &text[..end];
    let is_control =
        |b: u8| (b < 0x20 && !matches!(b, b'\t' | b'\n' | b'\r' | 0x0b | 0x0c)) || b == 0x7f;
    let controls = sample.iter().filter(|&&b| is_control(b)).count();
    let undecodable = String::from_utf8_lossy(sample).matches('\u{fffd}').count();
    if controls >= 8 && (controls + undecodable) * 10 >= sample.len() {
        sample.iter().position(|&b| is_control(b))
    } else {
        None
    }
}

/// The diagnostic for a binary file: one, instead of one per stray byte.
pub fn binary_file(at: Span) -> Diagnostic {
    Diagnostic::new(
        &crate::lint::syntax_rules::invalid_encoding::INVALID_ENCODING,
        at,
        "the file is binary, not shader source",
    )
    .note("it holds NUL or control bytes, which GLSL's character set does not have")
    .help("check that the path names a shader, or exclude it from the run")
}

/// The refusal a file gets before it is parsed: binary input, or brackets
/// nested past [`MAX_NESTING`].
pub fn before_parse(
    bytes: &[u8],
    scan: &crate::syntax::directives::DirectiveScan,
) -> Option<Diagnostic> {
    if let Some(offset) = binary_offset(bytes) {
        return Some(binary_file(Span::new(0, offset, offset + 1)));
    }
    if scan.max_nesting > MAX_NESTING {
        let at = scan.max_nesting_at.unwrap_or(Span::new(0, 0, 0));
        return Some(bracket_nesting(scan.max_nesting, at));
    }
    if let Some((operators, offset)) = longest_operator_chain(bytes) {
        if operators > MAX_NESTING {
            return Some(expression_nesting(
                operators,
                Span::new(0, offset, offset + 1),
            ));
        }
    }
    None
}

/// The longest chain of binary operators of one precedence level in one
/// expression of the text (`a+a+…+a`), and where it starts (its first
/// operator): a
/// lower bound on the depth of the tree glsl-lang would build, since each
/// operator of such a chain nests the ones before it. The parser's tree for
/// a chain past [`MAX_NESTING`] takes about 70 bytes a source byte before
/// [`after_parse`] could refuse it; this scan refuses it first.
///
/// It counts only what the parser will certainly see: `None` for a file with
/// conditional directives (`#if`, `#ifdef`…), whose text may not be compiled;
/// directive lines and comments are skipped; a `+` or `-` after an operator,
/// an opening bracket, a separator or a keyword that ends no operand is a
/// sign, not a binary operator. Separators (`;` `,` `?` `:` braces and the
/// assignments) end every chain; a looser operator ends the tighter chains
/// (`a*b + c*d`: two chains of one `*`, one of one `+`).
pub fn longest_operator_chain(text: &[u8]) -> Option<(usize, usize)> {
    // Precedence levels of GLSL 4.60 §5.1, tightest first: * / %, + -,
    // << >>, < > <= >=, == !=, &, ^, |, &&, ^^, ||.
    const LEVELS: usize = 11;
    // Per open bracket: each level's chain length, and its first operator.
    let mut levels: Vec<[(usize, usize); LEVELS]> = vec![[(0, 0); LEVELS]];
    let mut longest = (0usize, 0usize);
    // Whether the last token ended an operand (so `+`/`-` is binary).
    let mut after_operand = false;
    let mut at_line_start = true;
    let mut index = 0;
    let length = text.len();
    while index < length {
        let byte = text[index];
        // Directive lines, with their continuations.
        if at_line_start && byte == b'#' {
            let mut end = index + 1;
            while end < length && (text[end] == b' ' || text[end] == b'\t') {
                end += 1;
            }
            if text[end..].starts_with(b"if") || text[end..].starts_with(b"el") {
                return None;
            }
            while end < length && text[end] != b'\n' {
                if text[end] == b'\\' && end + 1 < length && text[end + 1] == b'\n' {
                    end += 1;
                }
                end += 1;
            }
            index = end;
            continue;
        }
        // Comments are spaces (a directive may follow one on its line).
        if byte == b'/' && text.get(index + 1) == Some(&b'/') {
            while index < length && text[index] != b'\n' {
                index += 1;
            }
            continue;
        }
        if byte == b'/' && text.get(index + 1) == Some(&b'*') {
            index += 2;
            while index < length && !(text[index] == b'*' && text.get(index + 1) == Some(&b'/')) {
                index += 1;
            }
            index += 2;
            continue;
        }
        match byte {
            b'\n' => {
                at_line_start = true;
                index += 1;
                continue;
            }
            b' ' | b'\t' | b'\r' | 0x0b | 0x0c => {
                index += 1;
                continue;
            }
            _ => at_line_start = false,
        }
        if byte.is_ascii_alphanumeric() || byte == b'_' || byte == b'.' {
            let start = index;
            while index < length
                && (text[index].is_ascii_alphanumeric()
                    || text[index] == b'_'
                    || text[index] == b'.')
            {
                // An exponent's sign belongs to the number: `1e+5`.
                if matches!(text[index], b'e' | b'E')
                    && text[start].is_ascii_digit()
                    && matches!(text.get(index + 1), Some(b'+' | b'-'))
                {
                    index += 1;
                }
                index += 1;
            }
            let word = &text[start..index];
            after_operand = !matches!(word, b"return" | b"case" | b"else" | b"do");
            continue;
        }
        let next = text.get(index + 1).copied();
        let third = text.get(index + 2).copied();
        // (token length, precedence level or a kind)
        enum Token {
            Binary(usize),
            Separator,
            Open,
            Close,
            Postfix,
            Prefix,
        }
        let (size, token) = match (byte, next, third) {
            (b'<', Some(b'<'), Some(b'=')) | (b'>', Some(b'>'), Some(b'=')) => {
                (3, Token::Separator)
            }
            (b'+', Some(b'+'), _) | (b'-', Some(b'-'), _) => (
                2,
                if after_operand {
                    Token::Postfix
                } else {
                    Token::Prefix
                },
            ),
            (b'*' | b'/' | b'%' | b'+' | b'-' | b'&' | b'|' | b'^', Some(b'='), _) => {
                (2, Token::Separator)
            }
            (b'=' | b'!', Some(b'='), _) => (2, Token::Binary(4)),
            (b'<' | b'>', Some(b'='), _) => (2, Token::Binary(3)),
            (b'<', Some(b'<'), _) | (b'>', Some(b'>'), _) => (2, Token::Binary(2)),
            (b'&', Some(b'&'), _) => (2, Token::Binary(8)),
            (b'^', Some(b'^'), _) => (2, Token::Binary(9)),
            (b'|', Some(b'|'), _) => (2, Token::Binary(10)),
            (b'*' | b'/' | b'%', _, _) => (1, Token::Binary(0)),
            (b'+' | b'-', _, _) if after_operand => (1, Token::Binary(1)),
            (b'+' | b'-' | b'!' | b'~', _, _) => (1, Token::Prefix),
            (b'<' | b'>', _, _) => (1, Token::Binary(3)),
            (b'&', _, _) => (1, Token::Binary(5)),
            (b'^', _, _) => (1, Token::Binary(6)),
            (b'|', _, _) => (1, Token::Binary(7)),
            (b'(' | b'[', _, _) => (1, Token::Open),
            (b')' | b']', _, _) => (1, Token::Close),
            _ => (1, Token::Separator),
        };
        match token {
            Token::Binary(level) => {
                let chains = levels.last_mut().expect("never empty");
                chains[..level].fill((0, 0));
                let chain = &mut chains[level];
                if chain.0 == 0 {
                    chain.1 = index;
                }
                chain.0 += 1;
                if chain.0 > longest.0 {
                    longest = *chain;
                }
                after_operand = false;
            }
            Token::Separator => {
                levels.last_mut().expect("never empty").fill((0, 0));
                after_operand = false;
            }
            Token::Open => {
                levels.push([(0, 0); LEVELS]);
                after_operand = false;
            }
            Token::Close => {
                if levels.len() > 1 {
                    levels.pop();
                }
                after_operand = true;
            }
            Token::Postfix => after_operand = true,
            Token::Prefix => after_operand = false,
        }
        index += size;
    }
    Some(longest)
}

/// The refusal a file gets once parsed: preprocessing past the token cap, or an
/// expression nested past [`MAX_NESTING`] (whose tree is then dropped safely).
pub fn after_parse(parsed: &mut crate::syntax::parse::ParseOutput) -> Option<Diagnostic> {
    if let Some(cap) = parsed.expansion_cap {
        return Some(expansion(cap, Span::new(0, 0, 0)));
    }
    let unit = parsed.unit.as_mut()?;
    let (depth, at) = deepest_expression(unit);
    if depth > MAX_NESTING {
        parsed.unit = None;
        return Some(expression_nesting(depth, at.unwrap_or(Span::new(0, 0, 0))));
    }
    None
}

/// Parses `request` for the debug views and `glint cost`, with the limits of a
/// check: the refusal instead of a tree past them.
pub fn parse_within_limits(
    input: &super::engine::Input,
    request: &crate::syntax::parse::ParseRequest<'_>,
) -> Result<crate::syntax::parse::ParseOutput, Box<Diagnostic>> {
    let text = String::from_utf8_lossy(&input.bytes);
    let scan = crate::syntax::directives::scan(0, &text);
    if let Some(refusal) = before_parse(text.as_bytes(), &scan) {
        return Err(Box::new(refusal));
    }
    let mut parsed = crate::syntax::parse::parse(request);
    match after_parse(&mut parsed) {
        Some(refusal) => Err(Box::new(refusal)),
        None => Ok(parsed),
    }
}

#[cfg(test)]
mod tests {
    use super::longest_operator_chain;

    fn chain(text: &str) -> Option<usize> {
        longest_operator_chain(text.as_bytes()).map(|(length, _)| length)
    }

    #[test]
    fn chains_count_operators_of_one_level_in_one_expression() {
        assert_eq!(chain("float x = a+a+a+a;"), Some(3));
        // A looser operator ends the tighter chains; brackets open their own.
        assert_eq!(chain("x = a*b + c*d + e*f;"), Some(2));
        assert_eq!(chain("x = (a+b+c) * (d+e);"), Some(2));
        assert_eq!(chain("f(a+b, c+d+e);"), Some(2));
        // Signs and increments are not binary operators.
        assert_eq!(chain("x = - - - -a; y = a++ + ++b; return -a-b;"), Some(1));
        assert_eq!(chain("x = 1e+5 + 2.0e-3;"), Some(1));
        // Separators end chains: statements, assignments, commas.
        assert_eq!(chain("a+b; c+d; x += a+b;"), Some(1));
        // Comments and directives are not code; conditionals are not scanned.
        assert_eq!(
            chain("// a+b+c+d\n/* a+b+c */ #define X a+b+c+d\nx = a;"),
            Some(0)
        );
        assert_eq!(chain("#ifdef X\nx = a+b+c;\n#endif\n"), None);
    }

    #[test]
    fn the_chain_starts_at_its_first_operator() {
        assert_eq!(longest_operator_chain(b"x = a + b + c;"), Some((2, 6)));
    }
}
