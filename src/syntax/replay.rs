//! A recorded token stream, for recovery from syntax errors without running
//! the preprocessor again.
//!
//! Recovery blanks the statement around each syntax error and parses again
//! (`parse::parse`). Preprocessing and lexing cost about seven times the parse
//! itself, so each later attempt parses a recording of the first attempt's
//! token stream ([`Recording::attempt`]), with the blanked statements' tokens
//! left out ([`Recording::blank`]). The descent parser's first attempt keeps
//! a copy of every token and lexical error it reads ([`Tee`]) and, where it
//! gives up, the rest of the stream is read and kept too ([`record`]); a file
//! whose stream is too long for the copy runs the preprocessor once more.
//!
//! A replay hands the parser what the lexer would have handed it for the
//! blanked text, because it repeats the lexer's two dealings with the parse
//! context at the same token: a name is read as a type name or an identifier
//! when the parser asks for it (struct declarations add type names as the
//! parse goes), and braces open and close the context's scopes. The copy
//! keeps each name the first attempt's context made a type name as the
//! identifier the text has; the only type names in it are the
//! preprocessor's own (an enabled extension's types), which do not depend
//! on the context.
//!
//! Blanking a region of the text changes nothing but the tokens that start
//! inside it when the region holds no directive and no line continuation, no
//! comment crosses its edges, every macro call in it ends inside it (a
//! macro's tokens, its arguments' included, all stand at the macro's name),
//! and every other word and operator in it is a token of its own at its place
//! (not an argument of a call that began before it). [`Recording::blank`]
//! checks that and refuses otherwise; the caller then preprocesses the
//! blanked text again, as recovery did before the replay. The test
//! `tests/recovery_replay.rs` compares the two ways on every shared suite.

use std::collections::HashSet;

use glsl_lang::ast;
use glsl_lang::lexer::full::LexicalError;
use glsl_lang::lexer::{HasLexerError, LangLexer, LangLexerIterator, Token};
use glsl_lang::parse::{ParseContext, ParseOptions};
use lang_util::error::ParseError;
use lang_util::located::Located;
use lang_util::position::LexerPosition;

use super::parse::{ActiveDirectives, Files, LexError};

/// One item of the lexer's output.
enum Entry {
    Token(LexerPosition, Token, LexerPosition),
    Error(LexError),
}

pub(super) struct Item {
    /// The file and byte offset the item starts at: blanking goes by them.
    file: u32,
    start: u32,
    /// False once a blanked region covered the item.
    live: bool,
    entry: Entry,
}

/// The whole output of one run of the preprocessor and lexer.
pub(super) struct Recording {
    items: Vec<Item>,
    /// The files that run read (the main file is not among them), set by the
    /// caller once the run is over.
    pub(super) files: Files,
    pub(super) directives: Option<ActiveDirectives>,
    /// The macros the run defined or was given, by name: a blanked region
    /// may hold a call of one only when the whole call is inside it.
    macro_names: HashSet<String>,
}

/// Records every item `tokens` yields, to the end, after the `items` a
/// [`Tee`] kept of the same stream; `context` is the one the lexer reads
/// names through.
pub(super) fn record<I>(
    mut items: Vec<Item>,
    tokens: &mut I,
    context: &ParseContext,
    defines: &[(String, Option<String>)],
) -> Recording
where
    I: Iterator<Item = Result<(LexerPosition, Token, LexerPosition), LexError>>,
{
    items.extend(tokens.map(|output| as_lexed(&output, context)));
    items.shrink_to_fit();
    Recording {
        items,
        files: Files::default(),
        directives: None,
        macro_names: defines.iter().map(|(name, _)| name.clone()).collect(),
    }
}

fn item(output: Result<(LexerPosition, Token, LexerPosition), LexError>) -> Item {
    let (file, start, entry) = match output {
        Ok((start, token, end)) => (
            start.source_id.number(),
            u32::from(start.offset),
            Entry::Token(start, token, end),
        ),
        Err(error) => {
            let (at, _) = lang_util::error::LexicalError::location(&error);
            (
                at.source_id.number(),
                u32::from(at.offset),
                Entry::Error(error),
            )
        }
    };
    Item {
        file,
        start,
        live: true,
        entry,
    }
}

/// How many items a [`Tee`] keeps before it gives up keeping (about 4 MB):
/// a file that big records its stream in a run of its own if it fails.
const TEE_ITEMS: usize = 1 << 16;

/// Hands a parser the items of `inner` and keeps a copy of each, so that a
/// parse that gives up can be replayed without preprocessing the file again.
/// A name the parse's context made a type name is kept as the identifier the
/// lexer read (the replay reads it again); the preprocessor's own type names
/// stay type names.
pub(super) struct Tee<'a, I> {
    inner: &'a mut I,
    context: ParseContext,
    /// `None` once more than [`TEE_ITEMS`] came.
    kept: Option<Vec<Item>>,
}

impl<'a, I> Tee<'a, I> {
    pub(super) fn new(inner: &'a mut I, context: ParseContext) -> Self {
        Tee {
            inner,
            context,
            kept: Some(Vec::new()),
        }
    }

    /// What was kept, unless there was too much.
    pub(super) fn into_kept(self) -> Option<Vec<Item>> {
        self.kept
    }
}

impl<I> Iterator for Tee<'_, I>
where
    I: Iterator<Item = Result<(LexerPosition, Token, LexerPosition), LexError>>,
{
    type Item = Result<(LexerPosition, Token, LexerPosition), LexError>;

    fn next(&mut self) -> Option<Self::Item> {
        let output = self.inner.next()?;
        if let Some(kept) = &mut self.kept {
            if kept.len() >= TEE_ITEMS {
                self.kept = None;
            } else {
                kept.push(as_lexed(&output, &self.context));
            }
        }
        Some(output)
    }
}

impl Recording {
    /// Adds the macros the run defined to the ones a blanked region may call.
    pub(super) fn set_directives(&mut self, directives: ActiveDirectives) {
        self.macro_names
            .extend(directives.macros.iter().map(|m| m.name.clone()));
        self.directives = Some(directives);
    }

    /// Leaves out the tokens of `region` of `file` (whose parse text is
    /// `text`), as blanking the text would; false, with nothing changed, when
    /// blanking the text could change more than those tokens.
    pub(super) fn blank(&mut self, file: u32, text: &str, region: std::ops::Range<usize>) -> bool {
        let end = region.end.min(text.len());
        let start = region.start.min(end);
        if !self.blanks_plainly(file, text, start..end) {
            return false;
        }
        for item in &mut self.items {
            if item.file == file && (start..end).contains(&(item.start as usize)) {
                item.live = false;
            }
        }
        true
    }

    /// Whether blanking the region of the text removes exactly the tokens
    /// that start inside it.
    fn blanks_plainly(&self, file: u32, text: &str, region: std::ops::Range<usize>) -> bool {
        let bytes = text.as_bytes();
        if bytes[region.clone()].contains(&b'\\') {
            return false;
        }
        // A comment may cross the region's edges only where a `/` or `*` meets one.
        let before = region.start.checked_sub(1).map(|i| bytes[i]);
        let after = bytes.get(region.end).copied();
        if before == Some(b'/') || after == Some(b'/') || after == Some(b'*') {
            return false;
        }
        let starts: HashSet<usize> = self
            .items
            .iter()
            .filter(|item| item.live && item.file == file)
            .map(|item| item.start as usize)
            .filter(|start| region.contains(start))
            .collect();
        let word_byte = |b: u8| b.is_ascii_alphanumeric() || b == b'_' || !b.is_ascii();
        // A token starts at `at`, or one or two bytes before it (an operator
        // of two or three characters), inside the region.
        let covered =
            |at: usize| (at.saturating_sub(2).max(region.start)..=at).any(|i| starts.contains(&i));
        let mut index = region.start;
        while index < region.end {
            let byte = bytes[index];
            let pair = bytes.get(index..(index + 2).min(region.end));
            // A comment wholly inside the region goes with it; one that ends
            // past it, or a `*/` whose comment began before it, would not.
            if pair == Some(b"//") {
                match bytes[index..region.end].iter().position(|&b| b == b'\n') {
                    Some(newline) => index += newline + 1,
                    None => return false,
                }
                continue;
            }
            if pair == Some(b"/*") {
                match bytes[index + 2..region.end]
                    .windows(2)
                    .position(|w| w == b"*/")
                {
                    Some(close) => index += 2 + close + 2,
                    None => return false,
                }
                continue;
            }
            if pair == Some(b"*/") || byte == b'#' {
                return false;
            }
            if byte.is_ascii_whitespace() {
                index += 1;
                continue;
            }
            let number = byte.is_ascii_digit()
                || (byte == b'.' && bytes.get(index + 1).is_some_and(u8::is_ascii_digit));
            if !(number || word_byte(byte)) {
                // Punctuation: part of a token of the region's own, not of a
                // macro call's arguments (whose tokens stand at the call).
                if !covered(index) {
                    return false;
                }
                index += 1;
                continue;
            }
            let mut next = index + 1;
            while next < region.end {
                let b = bytes[next];
                let exponent_sign =
                    number && matches!(b, b'+' | b'-') && matches!(bytes[next - 1], b'e' | b'E');
                if word_byte(b) || (number && b == b'.') || exponent_sign {
                    next += 1;
                } else {
                    break;
                }
            }
            let Some(word) = text.get(index..next) else {
                return false;
            };
            if !number && self.macro_names.contains(word) {
                // A macro's tokens all stand at its name, arguments included:
                // the call must end inside the region. (Empty, it has none.)
                match call_end(bytes, next, region.end) {
                    Some(end) => index = end,
                    None => return false,
                }
                continue;
            }
            // Every other word is a token of its own at its place.
            if !starts.contains(&index) {
                return false;
            }
            index = next;
        }
        true
    }

    /// One parse of the live items by glsl-lang's parser, whose verdict and
    /// error are recovery's reference. (glint's descent parser is not tried:
    /// it accepts grammar that glsl-lang's parser lacks, and a file would then
    /// get glsl-lang's errors for some of it and not for the rest.)
    pub(super) fn attempt(
        &self,
        context: &ParseContext,
        options: &ParseOptions,
    ) -> Result<ast::TranslationUnit, Box<ParseError<LexError>>> {
        glsl_lang::parse::ParseBuilder::<Replay<'_>, ast::TranslationUnit>::new(self)
            .opts(options)
            .context(context)
            .parse()
            .map(|(unit, _, _)| unit)
            .map_err(Box::new)
    }
}

/// The lexer over a recording, for glsl-lang's parser.
struct Replay<'r>(&'r Recording);

struct ReplayIter<'r> {
    items: &'r [Item],
    next: usize,
    context: ParseContext,
}

impl HasLexerError for Replay<'_> {
    type Error = LexError;
}

impl<'r> LangLexer<'r> for Replay<'r> {
    type Input = &'r Recording;
    type Iter = ReplayIter<'r>;

    fn new(source: Self::Input, _: &ParseOptions) -> Self {
        Replay(source)
    }

    fn run(self, context: ParseContext) -> Self::Iter {
        ReplayIter {
            items: &self.0.items,
            next: 0,
            context,
        }
    }
}

impl HasLexerError for ReplayIter<'_> {
    type Error = LexError;
}

impl Iterator for ReplayIter<'_> {
    type Item = Result<(LexerPosition, Token, LexerPosition), LexError>;

    fn next(&mut self) -> Option<Self::Item> {
        loop {
            let item = self.items.get(self.next)?;
            self.next += 1;
            if !item.live {
                continue;
            }
            return Some(match &item.entry {
                Entry::Token(start, token, end) => {
                    // What the lexer does with the context as it hands a token out.
                    let token = match token {
                        // The recording's context knew no type name, so a
                        // recorded `TypeName` is one the preprocessor made (an
                        // extension's type), as it would make it again.
                        Token::Identifier(name) => {
                            if self.context.is_type_name(name) {
                                Token::TypeName(name.clone())
                            } else {
                                Token::Identifier(name.clone())
                            }
                        }
                        Token::LeftBrace => {
                            self.context.push_scope();
                            Token::LeftBrace
                        }
                        Token::RightBrace => {
                            self.context.pop_scope();
                            Token::RightBrace
                        }
                        other => other.clone(),
                    };
                    Ok((*start, token, *end))
                }
                Entry::Error(error) => Err(copy_error(error)),
            });
        }
    }
}

impl LangLexerIterator for ReplayIter<'_> {
    fn resolve_err(
        &self,
        error: lalrpop_util::ParseError<LexerPosition, Token, Self::Error>,
    ) -> ParseError<Self::Error> {
        super::parse::resolve_error_with(error, |raw| {
            let (file, position) = lang_util::error::error_location(&raw);
            ParseError::<LexError>::builder()
                .pos(position)
                .current_file(file)
                .finish(raw.into())
        })
    }
}

/// Where a macro call whose name ends at `from` ends: after its
/// parenthesised arguments when a `(` follows, which must close before
/// `limit`; `None` when they do not.
fn call_end(bytes: &[u8], from: usize, limit: usize) -> Option<usize> {
    let mut index = from;
    while index < limit && bytes[index].is_ascii_whitespace() {
        index += 1;
    }
    if index >= limit {
        // The text past the region could still open the arguments.
        return bytes.get(limit..).and_then(|rest| {
            let next = rest.iter().find(|b| !b.is_ascii_whitespace());
            (next != Some(&b'(')).then_some(limit)
        });
    }
    if bytes[index] != b'(' {
        return Some(from);
    }
    let mut depth = 0usize;
    for (offset, &byte) in bytes[index..limit].iter().enumerate() {
        match byte {
            b'(' => depth += 1,
            b')' => {
                depth -= 1;
                if depth == 0 {
                    return Some(index + offset + 1);
                }
            }
            b'/' | b'#' => return None,
            _ => {}
        }
    }
    None
}

/// A copy of a lexer's item as the lexer read it from the text: a name that
/// `context` (the one the lexer reads names through) makes a type name is
/// the identifier it was (a replay reads it again through its own); the
/// preprocessor's own type names, which `context` does not hold, stay.
fn as_lexed(
    output: &Result<(LexerPosition, Token, LexerPosition), LexError>,
    context: &ParseContext,
) -> Item {
    item(match output {
        Ok((start, Token::TypeName(name), end)) if context.is_type_name(name) => {
            Ok((*start, Token::Identifier(name.clone()), *end))
        }
        Ok((start, token, end)) => Ok((*start, token.clone(), *end)),
        Err(error) => Err(copy_error(error)),
    })
}

/// The same error again (glsl-lang's lexical errors are not `Clone`).
fn copy_error(error: &LexError) -> LexError {
    match error {
        LexicalError::Token { kind, pos } => LexicalError::Token {
            kind: *kind,
            pos: *pos,
        },
        LexicalError::Processor(error) => LexicalError::Processor(error.clone()),
        LexicalError::Io(located) => {
            let builder = Located::<()>::builder().pos(located.pos());
            let builder = match located.current_file() {
                Some(file) => builder.current_file(file),
                None => builder,
            };
            LexicalError::Io(builder.finish(located.inner().clone()))
        }
    }
}
