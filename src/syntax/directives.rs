//! A light scan of the raw text, before the real preprocessor runs: the
//! `#version`, `#extension`, `#pragma` and `#include` lines with exact spans,
//! glint's suppression comments, and the deepest bracket nesting.
//!
//! The scan knows `#if 0` regions only; every other conditional counts as taken.

use super::source::Span;

#[derive(Debug, Clone, Default)]
pub struct DirectiveScan {
    pub version: Option<VersionDirective>,
    /// `#version` lines after the first.
    pub repeated_versions: Vec<Span>,
    /// The first token (not comment, not white space) that comes before `#version`.
    pub token_before_version: Option<Span>,
    pub extensions: Vec<ExtensionDirective>,
    pub stage_pragmas: Vec<Word>,
    /// The first word after `#pragma` of every pragma (`optimize`, `debug`,
    /// `STDGL`...), with its span.
    pub pragmas: Vec<Word>,
    pub includes: Vec<IncludeDirective>,
    pub suppressions: Vec<SuppressionComment>,
    /// Deepest nesting of `(`, `[` and `{`, and where it was reached.
    pub max_nesting: usize,
    pub max_nesting_at: Option<Span>,
    /// Span of the first token that is not part of a preprocessor directive.
    pub first_code_token: Option<Span>,
    /// `#if`, `#ifdef` and `#ifndef` lines that no `#endif` closes.
    pub unterminated_conditionals: Vec<Span>,
}

/// A word of a directive line, with its span.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Word {
    pub text: String,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct VersionDirective {
    /// The whole directive line.
    pub span: Span,
    pub number: Option<Word>,
    pub profile: Option<Word>,
    /// Words after the profile.
    pub extra: Vec<Word>,
    /// 0-based line of the `#`.
    pub line: usize,
}

#[derive(Debug, Clone)]
pub struct ExtensionDirective {
    pub span: Span,
    pub name: Option<Word>,
    /// `true` when a `:` follows the name.
    pub has_colon: bool,
    pub behavior: Option<Word>,
    /// Inside an `#if 0` region.
    pub masked: bool,
    /// The directive comes after the first non-preprocessor token.
    pub after_code: bool,
}

impl ExtensionDirective {
    /// Whether the line is handed on to the preprocessor: a name, `:` and a
    /// behaviour it knows, and not `all : require`/`all : enable`. The other
    /// lines are blanked before the parse, and their rules report them.
    pub fn reaches_the_preprocessor(&self) -> bool {
        let behavior = self.behavior.as_ref().map(|b| b.text.as_str());
        let behavior_ok = matches!(behavior, Some("require" | "enable" | "warn" | "disable"));
        let all_enabled = self.name.as_ref().is_some_and(|n| n.text == "all")
            && matches!(behavior, Some("require" | "enable"));
        self.has_colon && behavior_ok && !all_enabled
    }
}

#[derive(Debug, Clone)]
pub struct IncludeDirective {
    pub span: Span,
    /// The path between the quotes or angle brackets, and its span.
    pub path: Option<Word>,
    pub angle: bool,
    pub masked: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SuppressionKind {
    NextLine,
    Disable,
    Enable,
    File,
}

#[derive(Debug, Clone)]
pub struct SuppressionComment {
    pub kind: SuppressionKind,
    /// The codes or names listed; empty means every rule.
    pub codes: Vec<Word>,
    /// The whole comment.
    pub span: Span,
    /// 0-based line of the comment.
    pub line: usize,
}

impl DirectiveScan {
    /// The extensions the shader enables: named with `require`, `enable` or `warn`,
    /// outside `#if 0`.
    pub fn enabled_extensions(&self) -> std::collections::HashSet<String> {
        self.extensions
            .iter()
            .filter(|d| !d.masked)
            .filter(|d| {
                d.behavior
                    .as_ref()
                    .is_some_and(|b| matches!(b.text.as_str(), "require" | "enable" | "warn"))
            })
            .filter_map(|d| d.name.as_ref().map(|n| n.text.clone()))
            .collect()
    }

    /// The extensions whose last `#extension` line says `disable`.
    pub fn disabled_extensions(&self) -> std::collections::HashSet<String> {
        let mut last = std::collections::HashMap::new();
        for d in self.extensions.iter().filter(|d| !d.masked) {
            if let (Some(name), Some(behavior)) = (&d.name, &d.behavior) {
                last.insert(name.text.clone(), behavior.text == "disable");
            }
        }
        last.into_iter()
            .filter_map(|(name, disabled)| disabled.then_some(name))
            .collect()
    }
}

/// Whether the scan must look at `byte` when it comes in the middle of a
/// line, after the first code token: line ends and continuations, comments,
/// brackets (the nesting), and anything not ASCII (a character's width).
fn matters_mid_line(byte: u8) -> bool {
    matches!(
        byte,
        b'\n' | b'\\' | b'/' | b'(' | b'[' | b'{' | b')' | b']' | b'}'
    ) || byte >= 0x80
}

/// Scans `text` (file `file` of the source map).
pub fn scan(file: u32, text: &str) -> DirectiveScan {
    Scanner {
        file,
        text,
        bytes: text.as_bytes(),
        position: 0,
        line: 0,
        scan: DirectiveScan::default(),
        if_stack: Vec::new(),
        masked_conditionals: 0,
        depth: 0,
    }
    .run()
}

struct Scanner<'a> {
    file: u32,
    text: &'a str,
    bytes: &'a [u8],
    position: usize,
    line: usize,
    scan: DirectiveScan,
    /// For each open `#if`: whether it is an `#if 0` (masked).
    /// Per open conditional: whether it is an `#if 0` region, and its line.
    if_stack: Vec<(bool, Span)>,
    /// How many entries of `if_stack` are `#if 0` regions: `masked` is asked
    /// for every character, and conditionals nest deep in real shaders.
    masked_conditionals: usize,
    depth: usize,
}

impl Scanner<'_> {
    fn run(mut self) -> DirectiveScan {
        let mut at_line_start = true;
        if self.text.starts_with('\u{feff}') {
            self.position = '\u{feff}'.len_utf8();
        }
        while self.position < self.bytes.len() {
            let byte = self.bytes[self.position];
            match byte {
                b'\n' => {
                    self.line += 1;
                    self.position += 1;
                    at_line_start = true;
                }
                b' ' | b'\t' | b'\r' | 0x0b | 0x0c => self.position += 1,
                b'\\' if self.bytes.get(self.position + 1) == Some(&b'\n') => {
                    self.position += 2;
                    self.line += 1;
                }
                b'/' if self.bytes.get(self.position + 1) == Some(&b'/') => self.line_comment(),
                b'/' if self.bytes.get(self.position + 1) == Some(&b'*') => self.block_comment(),
                b'#' if at_line_start => {
                    self.directive();
                    at_line_start = true;
                }
                _ => {
                    at_line_start = false;
                    let start = self.position;
                    let len = if byte < 0x80 {
                        1
                    } else {
                        self.text[start..].chars().next().map_or(1, char::len_utf8)
                    };
                    self.position += len;
                    let masked = self.masked();
                    if !masked {
                        self.code_token(start, byte);
                    }
                    if masked || self.scan.first_code_token.is_some() {
                        // Bytes that change nothing here (not at a line start:
                        // a `#` is then an ordinary character) are skipped in one go.
                        while self
                            .bytes
                            .get(self.position)
                            .is_some_and(|&b| !matters_mid_line(b))
                        {
                            self.position += 1;
                        }
                    }
                }
            }
        }
        self.scan.unterminated_conditionals = self.if_stack.iter().map(|&(_, span)| span).collect();
        self.scan
    }

    fn masked(&self) -> bool {
        self.masked_conditionals > 0
    }

    fn span(&self, start: usize, end: usize) -> Span {
        Span::new(self.file, start, end)
    }

    fn code_token(&mut self, start: usize, byte: u8) {
        let span = self.span(start, self.position);
        if self.scan.first_code_token.is_none() {
            self.scan.first_code_token = Some(span);
        }
        if self.scan.version.is_none() && self.scan.token_before_version.is_none() {
            self.scan.token_before_version = Some(span);
        }
        match byte {
            b'(' | b'[' | b'{' => {
                self.depth += 1;
                if self.depth > self.scan.max_nesting {
                    self.scan.max_nesting = self.depth;
                    self.scan.max_nesting_at = Some(span);
                }
            }
            b')' | b']' | b'}' => self.depth = self.depth.saturating_sub(1),
            _ => {}
        }
    }

    fn line_comment(&mut self) {
        let start = self.position;
        let mut end = start;
        // A `\` at the end of a `//` comment continues the comment on the next line.
        while end < self.bytes.len() {
            if self.bytes[end] == b'\n' {
                let continued = end > 0 && self.bytes[end - 1] == b'\\'
                    || end > 1 && self.bytes[end - 1] == b'\r' && self.bytes[end - 2] == b'\\';
                if !continued {
                    break;
                }
                self.line += 1;
            }
            end += 1;
        }
        let body = &self.text[start + 2..end];
        self.suppression(body, start + 2, self.span(start, end));
        self.position = end;
    }

    fn block_comment(&mut self) {
        let start = self.position;
        let line = self.line;
        let body_start = start + 2;
        // An unterminated comment runs to the end of the file: its body has no `*/`
        // to leave out, and the last character may be wider than one byte.
        let (end, body_end) = match self.text[body_start..].find("*/") {
            Some(offset) => (body_start + offset + 2, body_start + offset),
            None => (self.bytes.len(), self.bytes.len()),
        };
        self.line += self.text[start..end].matches('\n').count();
        let body = &self.text[body_start..body_end];
        let saved = self.line;
        self.line = line;
        self.suppression(body, body_start, self.span(start, end));
        self.line = saved;
        self.position = end;
    }

    fn suppression(&mut self, body: &str, body_offset: usize, span: Span) {
        let trimmed = body.trim_start();
        let lead = body.len() - trimmed.len();
        let kinds = [
            ("glint-disable-next-line", SuppressionKind::NextLine),
            ("glint-disable-file", SuppressionKind::File),
            ("glint-disable", SuppressionKind::Disable),
            ("glint-enable", SuppressionKind::Enable),
        ];
        for (keyword, kind) in kinds {
            let Some(rest) = trimmed.strip_prefix(keyword) else {
                continue;
            };
            if rest.starts_with(|c: char| c.is_alphanumeric() || c == '-') {
                continue;
            }
            let rest_offset = body_offset + lead + keyword.len();
            let mut codes = Vec::new();
            let mut word_start = None;
            for (index, ch) in rest
                .char_indices()
                .chain(std::iter::once((rest.len(), ' ')))
            {
                let is_word = ch.is_alphanumeric() || ch == '-' || ch == '_';
                match (is_word, word_start) {
                    (true, None) => word_start = Some(index),
                    (false, Some(s)) => {
                        codes.push(Word {
                            text: rest[s..index].to_owned(),
                            span: self.span(rest_offset + s, rest_offset + index),
                        });
                        word_start = None;
                    }
                    _ => {}
                }
                if !is_word && ch != ',' && !ch.is_whitespace() {
                    break;
                }
            }
            self.scan.suppressions.push(SuppressionComment {
                kind,
                codes,
                span,
                line: self.line,
            });
            return;
        }
    }

    /// Reads one logical directive line, `#` to the end of line (joined continuations),
    /// with comments removed, as words with spans.
    fn directive(&mut self) {
        let start = self.position;
        let line = self.line;
        let mut words: Vec<Word> = Vec::new();
        let mut position = start + 1;
        let mut end = position;
        let mut word_start: Option<usize> = None;
        let (file, text) = (self.file, self.text);
        let flush = |words: &mut Vec<Word>, word_start: &mut Option<usize>, at: usize| {
            if let Some(s) = word_start.take() {
                words.push(Word {
                    text: text[s..at].to_owned(),
                    span: Span::new(file, s, at),
                });
            }
        };
        while position < self.bytes.len() {
            let byte = self.bytes[position];
            if byte == b'\n' {
                break;
            }
            if byte == b'\\' && self.bytes.get(position + 1) == Some(&b'\n') {
                flush(&mut words, &mut word_start, position);
                position += 2;
                self.line += 1;
                continue;
            }
            if byte == b'\\'
                && self.bytes.get(position + 1) == Some(&b'\r')
                && self.bytes.get(position + 2) == Some(&b'\n')
            {
                flush(&mut words, &mut word_start, position);
                position += 3;
                self.line += 1;
                continue;
            }
            if byte == b'/' && self.bytes.get(position + 1) == Some(&b'/') {
                flush(&mut words, &mut word_start, position);
                let comment_start = position;
                while position < self.bytes.len() && self.bytes[position] != b'\n' {
                    position += 1;
                }
                let body = self.text[comment_start + 2..position].to_owned();
                let saved = self.line;
                self.suppression(
                    &body,
                    comment_start + 2,
                    Span::new(self.file, comment_start, position),
                );
                self.line = saved;
                break;
            }
            if byte == b'/' && self.bytes.get(position + 1) == Some(&b'*') {
                flush(&mut words, &mut word_start, position);
                let close = self.text[position + 2..]
                    .find("*/")
                    .map_or(self.bytes.len(), |o| position + 2 + o + 2);
                self.line += self.text[position..close].matches('\n').count();
                position = close;
                continue;
            }
            if byte == b'"' || byte == b'<' && words.first().is_some_and(|w| w.text == "include") {
                flush(&mut words, &mut word_start, position);
                let close_byte = if byte == b'"' { b'"' } else { b'>' };
                let mut close = position + 1;
                while close < self.bytes.len()
                    && self.bytes[close] != close_byte
                    && self.bytes[close] != b'\n'
                {
                    close += 1;
                }
                let stop = (close + 1).min(self.bytes.len());
                let stop = if close < self.bytes.len() && self.bytes[close] == close_byte {
                    stop
                } else {
                    close
                };
                words.push(Word {
                    text: self.text[position..stop].to_owned(),
                    span: Span::new(self.file, position, stop),
                });
                position = stop;
                end = position;
                continue;
            }
            let is_word = byte.is_ascii_alphanumeric() || byte == b'_' || byte >= 0x80;
            let is_space = matches!(byte, b' ' | b'\t' | b'\r' | 0x0b | 0x0c);
            if is_word {
                if word_start.is_none() {
                    word_start = Some(position);
                }
            } else {
                flush(&mut words, &mut word_start, position);
                if !is_space {
                    words.push(Word {
                        text: (byte as char).to_string(),
                        span: Span::new(self.file, position, position + 1),
                    });
                }
            }
            position += if byte >= 0x80 {
                self.text[position..]
                    .chars()
                    .next()
                    .map_or(1, char::len_utf8)
            } else {
                1
            };
            if !is_space {
                end = position;
            }
        }
        flush(&mut words, &mut word_start, position);
        self.position = position;
        let span = self.span(start, end.max(start + 1));
        self.handle_directive(span, line, words);
    }

    fn handle_directive(&mut self, span: Span, line: usize, words: Vec<Word>) {
        let Some(name) = words.first() else {
            return;
        };
        if name.text != "version"
            && self.scan.version.is_none()
            && self.scan.token_before_version.is_none()
        {
            self.scan.token_before_version = Some(span);
        }
        let masked = self.masked();
        match name.text.as_str() {
            "if" | "ifdef" | "ifndef" => {
                let is_zero = name.text == "if" && words.len() == 2 && words[1].text == "0";
                self.if_stack.push((is_zero, span));
                self.masked_conditionals += usize::from(is_zero);
                return;
            }
            "else" | "elif" => {
                if let Some(top) = self.if_stack.last_mut() {
                    self.masked_conditionals -= usize::from(top.0);
                    top.0 = false;
                }
                return;
            }
            "endif" => {
                if let Some((was_zero, _)) = self.if_stack.pop() {
                    self.masked_conditionals -= usize::from(was_zero);
                }
                return;
            }
            _ => {}
        }
        if masked {
            if name.text == "extension" {
                self.scan.extensions.push(ExtensionDirective {
                    span,
                    name: words.get(1).cloned(),
                    has_colon: false,
                    behavior: None,
                    masked: true,
                    after_code: false,
                });
            }
            return;
        }
        if name.text == "pragma" {
            if let Some(pragma) = words.get(1) {
                self.scan.pragmas.push(pragma.clone());
            }
        }
        match name.text.as_str() {
            "version" => {
                if self.scan.version.is_some() {
                    self.scan.repeated_versions.push(span);
                    return;
                }
                let mut rest = words[1..].iter().cloned();
                let number = rest.next();
                let profile = rest.next();
                self.scan.version = Some(VersionDirective {
                    span,
                    number,
                    profile,
                    extra: rest.collect(),
                    line,
                });
            }
            "extension" => {
                let colon = words.get(2).is_some_and(|w| w.text == ":");
                self.scan.extensions.push(ExtensionDirective {
                    span,
                    name: words.get(1).cloned(),
                    has_colon: colon,
                    behavior: if colon {
                        words.get(3).cloned()
                    } else {
                        words.get(2).cloned()
                    },
                    masked: false,
                    after_code: self.scan.first_code_token.is_some(),
                });
            }
            "pragma"
                if words.get(1).is_some_and(|w| w.text == "shader_stage")
                    && words.get(2).is_some_and(|w| w.text == "(") =>
            {
                if let Some(stage) = words.get(3) {
                    self.scan.stage_pragmas.push(stage.clone());
                }
            }
            "include" => {
                let path = words.get(1).and_then(|w| {
                    let angle = w.text.starts_with('<');
                    let quoted = w.text.starts_with('"') || angle;
                    let closed =
                        w.text.len() >= 2 && (w.text.ends_with('"') || w.text.ends_with('>'));
                    (quoted && closed).then(|| Word {
                        text: w.text[1..w.text.len() - 1].to_owned(),
                        span: Span::new(
                            self.file,
                            w.span.start as usize + 1,
                            w.span.end as usize - 1,
                        ),
                    })
                });
                let angle = words.get(1).is_some_and(|w| w.text.starts_with('<'));
                self.scan.includes.push(IncludeDirective {
                    span,
                    path,
                    angle,
                    masked,
                });
            }
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_version_profile_and_extensions() {
        let text = "// c\n#version 150 core\n#extension GL_ARB_foo : enable // x\nvoid main(){}\n#extension GL_B : warn\n";
        let scan = scan(0, text);
        let version = scan.version.unwrap();
        assert_eq!(version.number.unwrap().text, "150");
        assert_eq!(version.profile.unwrap().text, "core");
        assert_eq!(scan.extensions.len(), 2);
        assert_eq!(scan.extensions[0].behavior.as_ref().unwrap().text, "enable");
        assert!(!scan.extensions[0].after_code);
        assert!(scan.extensions[1].after_code);
        assert!(scan.token_before_version.is_none());
    }

    #[test]
    fn if_zero_masks_and_nesting_is_measured() {
        let text = "#if 0\n#extension GL_X : require\n#endif\nvoid main(){ f((1)); }";
        let scan = scan(0, text);
        assert!(scan.extensions[0].masked);
        assert_eq!(scan.max_nesting, 3);
    }

    #[test]
    fn suppression_comments() {
        let text = "// glint-disable-next-line GL0001, GL0002\nx\n/* glint-disable-file */";
        let scan = scan(0, text);
        assert_eq!(scan.suppressions.len(), 2);
        assert_eq!(scan.suppressions[0].codes.len(), 2);
        assert_eq!(scan.suppressions[1].kind, SuppressionKind::File);
    }
}
