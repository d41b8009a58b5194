//! Bounds on preprocessing. glsl-lang-pp expands each macro call eagerly into
//! memory and follows includes without limit, so a macro that doubles at each
//! level or an unguarded include diamond would run for minutes and take
//! gigabytes. Two guards share one cap (a factor times the tokens of the file
//! and the files it includes, plus an allowance):
//!
//! - before preprocessing, [`estimate`] bounds the expansion from the `#define`
//!   lines, without expanding anything;
//! - while the parser pulls tokens, [`Capped`] counts them and ends the stream
//!   at the cap.

use std::cell::Cell;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

use rustc_hash::FxHashMap;

use glsl_lang::lexer::{HasLexerError, LangLexer, LangLexerIterator};
use glsl_lang::parse::ParseContext;
use glsl_lang::parse::ParseOptions;

/// The token cap for a file whose sources hold `source_tokens` tokens.
pub fn cap(source_tokens: u64, factor: u64, allowance: u64) -> u64 {
    source_tokens
        .saturating_mul(factor)
        .saturating_add(allowance)
}

/// The main file and every file its `#include`s reach, each once, with the
/// files each of them includes (by index, once per `#include` line).
pub struct Reachable {
    pub texts: Vec<String>,
    pub includes: Vec<Vec<usize>>,
}

pub fn reachable(main_text: &str, main_dir: &Path, roots: &[PathBuf]) -> Reachable {
    let mut texts = vec![main_text.to_owned()];
    let mut folders = vec![main_dir.to_path_buf()];
    let mut includes: Vec<Vec<usize>> = vec![Vec::new()];
    let mut index_of: HashMap<PathBuf, usize> = HashMap::new();
    let mut next = 0;
    while next < texts.len() {
        let scan = super::directives::scan(0, &texts[next]);
        for include in scan.includes.iter().filter(|i| !i.masked) {
            let Some(word) = &include.path else { continue };
            let Some(path) =
                super::includes::resolve(&folders[next], &word.text, include.angle, roots)
            else {
                continue;
            };
            let canonical = std::fs::canonicalize(&path).unwrap_or(path.clone());
            let target = match index_of.get(&canonical) {
                Some(&index) => index,
                None => {
                    let Some(bytes) = read_regular(&path) else {
                        continue;
                    };
                    texts.push(String::from_utf8_lossy(&bytes).into_owned());
                    folders.push(path.parent().map(Path::to_path_buf).unwrap_or_default());
                    includes.push(Vec::new());
                    index_of.insert(canonical, texts.len() - 1);
                    texts.len() - 1
                }
            };
            includes[next].push(target);
        }
        next += 1;
    }
    Reachable { texts, includes }
}

/// An include's bytes, when it is a regular file of at most 64 MB; anything
/// else is left to the preprocessor, which reports it.
fn read_regular(path: &Path) -> Option<Vec<u8>> {
    let metadata = std::fs::metadata(path).ok()?;
    if !metadata.is_file() || metadata.len() > 64 << 20 {
        return None;
    }
    std::fs::read(path).ok()
}

/// The number of tokens in `texts`, counted roughly (words, numbers and
/// punctuation; comments and white space skipped).
pub fn source_tokens(files: &Reachable) -> u64 {
    files
        .texts
        .iter()
        .map(|text| {
            let mut count = 0u64;
            for_each_line(text, |line| count += line.tokens.len() as u64);
            count
        })
        .sum()
}

/// An upper estimate of the tokens that preprocessing the files produces:
/// every `#define` of a name is assumed to be in force (the largest wins),
/// each call of a function-like macro costs its body with each parameter
/// replaced by its argument's expansion, and each file costs its tokens (and
/// [`INCLUDE_COST`]) each time an `#include` opens it, include guards or not,
/// since the preprocessor opens a guarded file again before skipping it.
/// Nested calls deeper than a thousand count as infinite.
pub fn estimate(files: &Reachable) -> f64 {
    measure(files).1
}

/// [`source_tokens`] and [`estimate`] from one tokenization of the files.
pub fn measure(files: &Reachable) -> (u64, f64) {
    // Words are borrowed from the texts and looked up with a cheap hash: every
    // word of every file is looked up, and this runs before every parse.
    let mut macros: FxHashMap<&str, Vec<Macro>> = FxHashMap::default();
    let mut code: Vec<Vec<Token>> = Vec::new();
    let mut source_tokens = 0u64;
    for text in &files.texts {
        let mut tokens = Vec::new();
        for_each_line(text, |line| {
            source_tokens += line.tokens.len() as u64;
            if !line.directive {
                tokens.extend_from_slice(&line.tokens);
            } else if let Some((name, definition)) = define(line) {
                macros.entry(name).or_default().push(definition);
            }
        });
        code.push(tokens);
    }
    let mut estimator = Estimator {
        macros: &macros,
        memo: FxHashMap::default(),
        stack: Vec::new(),
        depth: 0,
    };
    let own: Vec<f64> = code
        .iter()
        .map(|tokens| estimator.sequence(tokens, &[]).constant)
        .collect();
    // Each file's expansion with its includes, callees first (an include that
    // leads back into the chain is the cycle `includes::find_cycles` cuts).
    let mut total: Vec<Option<f64>> = vec![None; own.len()];
    let mut on_chain = vec![false; own.len()];
    let mut work: Vec<(usize, usize)> = vec![(0, 0)];
    on_chain[0] = true;
    while let Some(&mut (file, ref mut edge)) = work.last_mut() {
        if let Some(&target) = files.includes[file].get(*edge) {
            *edge += 1;
            if total[target].is_none() && !on_chain[target] {
                on_chain[target] = true;
                work.push((target, 0));
            }
            continue;
        }
        let sum = files.includes[file]
            .iter()
            .map(|&t| INCLUDE_COST as f64 + total[t].unwrap_or(0.0))
            .sum::<f64>();
        total[file] = Some(bounded(own[file] + sum));
        on_chain[file] = false;
        work.pop();
    }
    (source_tokens, total[0].unwrap_or(0.0))
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Token<'a> {
    Word(&'a str),
    Other(u8),
}

struct Line<'a> {
    directive: bool,
    tokens: Vec<Token<'a>>,
}

/// Calls `each` with the logical lines of `text` (continuations joined), as
/// tokens, one after the other in one reused line (a vector per line was a
/// third of the estimate's time).
fn for_each_line<'a>(text: &'a str, mut each: impl FnMut(&Line<'a>)) {
    let bytes = text.as_bytes();
    let mut current = Line {
        directive: false,
        tokens: Vec::new(),
    };
    let mut index = 0;
    while index < bytes.len() {
        let byte = bytes[index];
        match byte {
            b'\n' => {
                each(&current);
                current.directive = false;
                current.tokens.clear();
                index += 1;
            }
            b'\\' if bytes.get(index + 1) == Some(&b'\n') => index += 2,
            b'\\'
                if bytes.get(index + 1) == Some(&b'\r') && bytes.get(index + 2) == Some(&b'\n') =>
            {
                index += 3
            }
            b'/' if bytes.get(index + 1) == Some(&b'/') => {
                while index < bytes.len() && bytes[index] != b'\n' {
                    index += 1;
                }
            }
            b'/' if bytes.get(index + 1) == Some(&b'*') => {
                index += 2;
                while index < bytes.len()
                    && !(bytes[index] == b'*' && bytes.get(index + 1) == Some(&b'/'))
                {
                    index += 1;
                }
                index = (index + 2).min(bytes.len());
            }
            b'#' if current.tokens.is_empty() && !current.directive => {
                current.directive = true;
                index += 1;
            }
            _ if byte.is_ascii_whitespace() => index += 1,
            _ if byte.is_ascii_alphanumeric() || byte == b'_' || byte >= 0x80 => {
                let start = index;
                while index < bytes.len()
                    && (bytes[index].is_ascii_alphanumeric()
                        || bytes[index] == b'_'
                        || bytes[index] >= 0x80)
                {
                    index += 1;
                }
                // A word never ends inside a character: every byte of a
                // multi-byte character is at least 0x80.
                current.tokens.push(Token::Word(&text[start..index]));
            }
            _ => {
                current.tokens.push(Token::Other(byte));
                index += 1;
            }
        }
    }
    each(&current);
}

struct Macro<'a> {
    /// `None` for an object-like macro.
    parameters: Option<Vec<&'a str>>,
    body: Vec<Token<'a>>,
}

fn define<'a>(line: &Line<'a>) -> Option<(&'a str, Macro<'a>)> {
    let mut tokens = line.tokens.iter();
    if tokens.next() != Some(&Token::Word("define")) {
        return None;
    }
    let Some(&Token::Word(name)) = tokens.next() else {
        return None;
    };
    let rest: Vec<Token> = tokens.copied().collect();
    // Whether `(` touches the name is lost in the token list; a parameter list
    // of words and commas closed by `)` is taken as one, which can only
    // overestimate (a function-like macro never expands without a call).
    if rest.first() == Some(&Token::Other(b'(')) {
        if let Some(close) = rest.iter().position(|t| *t == Token::Other(b')')) {
            let list = &rest[1..close];
            let only_names = list.iter().all(|t| {
                matches!(t, Token::Word(_)) || *t == Token::Other(b',') || *t == Token::Other(b'.')
            });
            if only_names {
                let parameters = list
                    .iter()
                    .filter_map(|t| match t {
                        Token::Word(w) => Some(*w),
                        _ => None,
                    })
                    .collect();
                return Some((
                    name,
                    Macro {
                        parameters: Some(parameters),
                        body: rest[close + 1..].to_vec(),
                    },
                ));
            }
        }
    }
    Some((
        name,
        Macro {
            parameters: None,
            body: rest,
        },
    ))
}

/// A size linear in the sizes of the enclosing macro's arguments.
#[derive(Debug, Clone)]
struct Form {
    constant: f64,
    per_parameter: Vec<f64>,
}

impl Form {
    fn zero(parameters: usize) -> Form {
        Form {
            constant: 0.0,
            per_parameter: vec![0.0; parameters],
        }
    }

    fn add_scaled(&mut self, other: &Form, scale: f64) {
        self.constant = bounded(self.constant + scale * other.constant);
        for (mine, theirs) in self.per_parameter.iter_mut().zip(&other.per_parameter) {
            *mine = bounded(*mine + scale * theirs);
        }
    }
}

fn bounded(value: f64) -> f64 {
    value.min(1e30)
}

const MAX_CALL_DEPTH: usize = 1000;

struct Estimator<'m, 'a> {
    macros: &'m FxHashMap<&'a str, Vec<Macro<'a>>>,
    /// A macro's size over its own parameters.
    memo: FxHashMap<&'a str, Form>,
    stack: Vec<&'a str>,
    depth: usize,
}

impl<'a> Estimator<'_, 'a> {
    fn sequence(&mut self, tokens: &[Token<'a>], parameters: &[&'a str]) -> Form {
        let mut form = Form::zero(parameters.len());
        if self.depth > MAX_CALL_DEPTH {
            form.constant = 1e30;
            return form;
        }
        self.depth += 1;
        let mut index = 0;
        while index < tokens.len() {
            let Token::Word(word) = tokens[index] else {
                form.constant = bounded(form.constant + 1.0);
                index += 1;
                continue;
            };
            if let Some(position) = parameters.iter().position(|p| *p == word) {
                form.per_parameter[position] = bounded(form.per_parameter[position] + 1.0);
                index += 1;
                continue;
            }
            let function_like = self
                .macros
                .get(word)
                .filter(|_| !self.stack.contains(&word))
                .map(|definitions| definitions.iter().any(|d| d.parameters.is_some()));
            match function_like {
                None => {
                    form.constant = bounded(form.constant + 1.0);
                    index += 1;
                }
                Some(false) => {
                    let callee = self.macro_form(word);
                    form.add_scaled(&callee, 1.0);
                    index += 1;
                }
                Some(true) => {
                    if tokens.get(index + 1) != Some(&Token::Other(b'(')) {
                        form.constant = bounded(form.constant + 1.0);
                        index += 1;
                        continue;
                    }
                    let (arguments, next) = split_arguments(tokens, index + 1);
                    let callee = self.macro_form(word);
                    form.constant = bounded(form.constant + callee.constant);
                    for (argument, weight) in arguments.iter().zip(&callee.per_parameter) {
                        if *weight > 0.0 {
                            let size = self.sequence(argument, parameters);
                            form.add_scaled(&size, *weight);
                        }
                    }
                    index = next;
                }
            }
        }
        self.depth -= 1;
        form
    }

    fn macro_form(&mut self, name: &'a str) -> Form {
        if let Some(form) = self.memo.get(name) {
            return form.clone();
        }
        let macros = self.macros;
        let Some(definitions) = macros.get(name) else {
            return Form::zero(0);
        };
        self.stack.push(name);
        let mut largest: Option<Form> = None;
        for definition in definitions {
            let parameters = definition.parameters.clone().unwrap_or_default();
            let form = self.sequence(&definition.body, &parameters);
            largest = Some(match largest {
                None => form,
                Some(mut so_far) => {
                    so_far.constant = so_far.constant.max(form.constant);
                    if so_far.per_parameter.len() < form.per_parameter.len() {
                        so_far.per_parameter.resize(form.per_parameter.len(), 0.0);
                    }
                    for (a, b) in so_far.per_parameter.iter_mut().zip(&form.per_parameter) {
                        *a = a.max(*b);
                    }
                    so_far
                }
            });
        }
        self.stack.pop();
        let form = largest.unwrap_or_else(|| Form::zero(0));
        self.memo.insert(name, form.clone());
        form
    }
}

/// The arguments of a call whose `(` is at `open`, and the index after its `)`.
fn split_arguments<'t, 'a>(tokens: &'t [Token<'a>], open: usize) -> (Vec<&'t [Token<'a>]>, usize) {
    let mut arguments = Vec::new();
    let mut depth = 0usize;
    let mut start = open + 1;
    let mut index = open;
    while index < tokens.len() {
        match tokens[index] {
            Token::Other(b'(') => depth += 1,
            Token::Other(b')') => {
                depth -= 1;
                if depth == 0 {
                    arguments.push(&tokens[start..index]);
                    return (arguments, index + 1);
                }
            }
            Token::Other(b',') if depth == 1 => {
                arguments.push(&tokens[start..index]);
                start = index + 1;
            }
            _ => {}
        }
        index += 1;
    }
    arguments.push(&tokens[start.min(tokens.len())..]);
    (arguments, tokens.len())
}

thread_local! {
    /// The token cap of the parse running on this thread, the tokens handed out
    /// so far, and whether the cap ended the stream.
    static CAP: Cell<u64> = const { Cell::new(u64::MAX) };
    static COUNT: Cell<u64> = const { Cell::new(0) };
    static HIT: Cell<bool> = const { Cell::new(false) };
}

/// Sets the cap for the next parse on this thread; returns a guard that resets it.
pub fn limit_stream(cap: u64) -> StreamLimit {
    CAP.with(|c| c.set(cap));
    COUNT.with(|c| c.set(0));
    HIT.with(|c| c.set(false));
    StreamLimit
}

/// Resets the stream cap when dropped; [`StreamLimit::hit`] says whether the cap ended the stream.
pub struct StreamLimit;

impl StreamLimit {
    pub fn hit(&self) -> bool {
        HIT.with(Cell::get)
    }
}

impl Drop for StreamLimit {
    fn drop(&mut self) {
        CAP.with(|c| c.set(u64::MAX));
        COUNT.with(|c| c.set(0));
    }
}

/// What opening one `#include` costs against the cap, in tokens: glsl-lang-pp
/// copies its whole macro state at each include, so an include diamond that
/// expands few tokens still costs time in proportion to its opened includes.
pub const INCLUDE_COST: u64 = 64;

/// Counts an opened `#include` against the stream's cap.
pub fn charge_include() {
    COUNT.with(|c| c.set(c.get().saturating_add(INCLUDE_COST)));
}

/// A lexer that hands out at most the thread's cap of tokens, then ends.
pub struct Capped<L>(L);

/// The iterator of [`Capped`].
pub struct CappedIter<I>(I);

impl<L: HasLexerError> HasLexerError for Capped<L> {
    type Error = L::Error;
}

impl<'i, L: LangLexer<'i>> LangLexer<'i> for Capped<L> {
    type Input = L::Input;
    type Iter = CappedIter<L::Iter>;

    fn new(source: Self::Input, options: &ParseOptions) -> Self {
        Capped(L::new(source, options))
    }

    fn run(self, context: ParseContext) -> Self::Iter {
        CappedIter(self.0.run(context))
    }
}

impl<I: HasLexerError> HasLexerError for CappedIter<I> {
    type Error = I::Error;
}

impl<I> CappedIter<I> {
    /// The lexer's iterator, for what it collected (the active directives).
    pub fn into_inner(self) -> I {
        self.0
    }
}

impl<I: LangLexerIterator> Iterator for CappedIter<I> {
    type Item = I::Item;

    fn next(&mut self) -> Option<Self::Item> {
        let count = COUNT.with(|c| {
            let next = c.get() + 1;
            c.set(next);
            next
        });
        if count > CAP.with(Cell::get) {
            HIT.with(|c| c.set(true));
            return None;
        }
        self.0.next()
    }
}

impl<I: LangLexerIterator> LangLexerIterator for CappedIter<I> {
    fn resolve_err(
        &self,
        error: lalrpop_util::ParseError<
            lang_util::position::LexerPosition,
            glsl_lang::lexer::Token,
            Self::Error,
        >,
    ) -> lang_util::error::ParseError<Self::Error> {
        super::parse::resolve_error(&self.0, error)
    }
}
