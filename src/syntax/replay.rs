//! A recorded token stream, for recovery from syntax errors without running
//! the preprocessor again.
//!
//! Recovery blanks the statement around each syntax error and parses again
//! (`parse::parse`). Preprocessing and lexing cost about seven times the parse
//! itself, so a file with syntax errors runs the preprocessor once more, to
//! the end, and records every token and lexical error it hands out
//! ([`record`]); each later attempt parses that record ([`Recording::attempt`]),
//! with the blanked statements' tokens left out ([`Recording::blank`]).
//!
//! A replay hands the parser what the lexer would have handed it for the
//! blanked text, because it repeats the lexer's two dealings with the parse
//! context at the same token: a name is read as a type name or an identifier
//! when the parser asks for it (struct declarations add type names as the
//! parse goes), and braces open and close the context's scopes. The
//! recording itself is lexed with a context that knows no type name, so the
//! only type names in it are the preprocessor's own (an enabled extension's
//! types), which do not depend on the context.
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

struct Item {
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

/// Records every item `tokens` yields, to the end.
pub(super) fn record<I>(tokens: &mut I, defines: &[(String, Option<String>)]) -> Recording
where
    I: Iterator<Item = Result<(LexerPosition, Token, LexerPosition), LexError>>,
{
    let mut items = Vec::new();
    for item in tokens {
        let (file, start, entry) = match item {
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
        items.push(Item {
            file,
            start,
            live: true,
            entry,
        });
    }
    items.shrink_to_fit();
    Recording {
        items,
        files: Files::default(),
        directives: None,
        macro_names: defines.iter().map(|(name, _)| name.clone()).collect(),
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
