//! Macro expansions in source positions. Every token the preprocessor
//! produces from a macro carries the span of the invocation (the macro's
//! name, or for a function-like macro the name through its closing
//! parenthesis), so a span whose text starts with the name of a macro
//! defined there is an expansion: the tokens it stands for are the macro's,
//! not the text under the span.
//!
//! This is data for the layers above: the lint engine adds a note that names
//! the macro and its definition to a diagnostic inside an expansion, and a
//! fix never edits an expansion's text (the edit would rewrite the
//! invocation, not the code the diagnostic is about).

use super::parse::{MacroDirective, MacroDirectiveKind};
use super::source::{SourceMap, Span};

/// An invocation of a macro.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Expansion<'a> {
    /// The invocation's `#define`.
    pub definition: &'a MacroDirective,
}

/// The macros of one parse, for looking up expansions by span.
pub struct Expansions<'a> {
    directives: &'a [MacroDirective],
    sources: &'a SourceMap,
}

fn is_identifier_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

impl<'a> Expansions<'a> {
    pub fn new(directives: &'a [MacroDirective], sources: &'a SourceMap) -> Expansions<'a> {
        Expansions {
            directives,
            sources,
        }
    }

    /// The macro whose expansion `span` is, if it is one.
    pub fn at(&self, span: Span) -> Option<Expansion<'a>> {
        if self.directives.is_empty() || span.file as usize >= self.sources.files().len() {
            return None;
        }
        let text = &self.sources.get(span.file).text;
        let start = span.start as usize;
        let rest = text.get(start..)?;
        let length = rest
            .find(|c: char| !is_identifier_char(c))
            .unwrap_or(rest.len());
        let name = &rest[..length];
        if name.is_empty()
            || name.starts_with(|c: char| c.is_ascii_digit())
            || text[..start].ends_with(is_identifier_char)
        {
            return None;
        }
        let definition = self.latest(name, span)?;
        let MacroDirectiveKind::Define { parameters, .. } = &definition.kind else {
            return None;
        };
        // A function-like macro's name is expanded only when a `(` follows.
        if parameters.is_some() && !rest[length..].trim_start().starts_with('(') {
            return None;
        }
        Some(Expansion { definition })
    }

    /// The `#define` or `#undef` of `name` in force at `span`: the last one
    /// before it in its own file, or else the last one in another (an
    /// included) file.
    fn latest(&self, name: &str, span: Span) -> Option<&'a MacroDirective> {
        let named = || self.directives.iter().filter(|d| d.name == name);
        named()
            .rfind(|d| d.span.file == span.file && d.span.end <= span.start)
            .or_else(|| named().rfind(|d| d.span.file != span.file))
    }

    /// Whether `span` overlaps an expansion: a fix that edits it would
    /// rewrite a macro invocation.
    pub fn overlaps(&self, span: Span) -> bool {
        if self.directives.is_empty() || span.file as usize >= self.sources.files().len() {
            return false;
        }
        let text = &self.sources.get(span.file).text;
        let (start, end) = (span.start as usize, (span.end as usize).min(text.len()));
        if !text.is_char_boundary(start) {
            return false;
        }
        // Every identifier the edit touches, and the one it starts inside.
        let mut from = start;
        while from > 0 && text[..from].ends_with(is_identifier_char) {
            from -= 1;
        }
        let mut at = from;
        while at < end.max(from + 1) && at < text.len() {
            let rest = &text[at..];
            let c = rest.chars().next().unwrap_or(' ');
            if is_identifier_char(c) {
                let length = rest
                    .find(|c: char| !is_identifier_char(c))
                    .unwrap_or(rest.len());
                let here = Span::new(span.file, at, at + length);
                if self.at(here).is_some() {
                    return true;
                }
                at += length;
            } else {
                at += c.len_utf8();
            }
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::syntax::source::SourceFile;

    fn define(name: &str, at: (usize, usize), parameters: Option<Vec<String>>) -> MacroDirective {
        MacroDirective {
            name: name.into(),
            span: Span::new(0, at.0, at.1),
            kind: MacroDirectiveKind::Define {
                parameters,
                body: String::new(),
            },
        }
    }

    #[test]
    fn an_expansion_is_a_span_that_starts_with_a_defined_name() {
        let text = "#define B x\n#define F(a) a\nB F(1) F BB\n#undef B\nB\n";
        let sources = SourceMap::new(SourceFile::from_text("a.frag", text));
        let directives = vec![
            define("B", (0, 11), None),
            define("F", (12, 26), Some(vec!["a".into()])),
            MacroDirective {
                name: "B".into(),
                span: Span::new(0, 39, 47),
                kind: MacroDirectiveKind::Undef,
            },
        ];
        let expansions = Expansions::new(&directives, &sources);
        let name = |start: usize| expansions.at(Span::new(0, start, start + 1));
        assert_eq!(name(27).map(|e| e.definition.name.as_str()), Some("B"));
        assert_eq!(name(29).map(|e| e.definition.name.as_str()), Some("F"));
        // `F` without `(`, a longer name, and `B` after its `#undef`.
        assert_eq!(name(34), None);
        assert_eq!(name(36), None);
        assert_eq!(name(48), None);
        assert!(expansions.overlaps(Span::new(0, 28, 30)));
        assert!(!expansions.overlaps(Span::new(0, 33, 38)));
    }
}
