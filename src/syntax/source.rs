//! Source files as glint sees them: decoded text, a line index that counts
//! characters, and spans that point into one file of a [`SourceMap`].

use std::path::{Path, PathBuf};

/// A byte range inside one file of a [`SourceMap`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Span {
    pub file: u32,
    pub start: u32,
    pub end: u32,
}

impl Span {
    pub fn new(file: u32, start: usize, end: usize) -> Span {
        Span {
            file,
            start: start as u32,
            end: end.max(start) as u32,
        }
    }

    pub fn range(&self) -> std::ops::Range<usize> {
        self.start as usize..self.end as usize
    }
}

/// A problem found while decoding bytes into text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum EncodingProblem {
    /// Bytes that are not UTF-8; the span covers the replacement character.
    InvalidUtf8 { start: usize, end: usize },
    /// A NUL byte.
    Nul { offset: usize },
    /// A UTF-8 byte-order mark at the start of the file.
    ByteOrderMark,
}

/// One decoded file.
#[derive(Debug, Clone)]
pub struct SourceFile {
    /// The path as the user gave it (or as the include named it).
    pub path: PathBuf,
    /// The decoded text. Invalid UTF-8 is replaced by U+FFFD.
    pub text: String,
    pub encoding_problems: Vec<EncodingProblem>,
    line_starts: Vec<u32>,
}

/// 1-based line and column; the column counts characters, a tab is one column.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct LineCol {
    pub line: u32,
    pub column: u32,
}

impl SourceFile {
    pub fn from_bytes(path: impl Into<PathBuf>, bytes: &[u8]) -> SourceFile {
        let mut problems = Vec::new();
        let text = match std::str::from_utf8(bytes) {
            Ok(text) => text.to_owned(),
            Err(_) => decode_lossy(bytes, &mut problems),
        };
        if text.starts_with('\u{feff}') {
            problems.insert(0, EncodingProblem::ByteOrderMark);
        }
        for (offset, _) in text.match_indices('\0') {
            problems.push(EncodingProblem::Nul { offset });
        }
        SourceFile::with_problems(path.into(), text, problems)
    }

    pub fn from_text(path: impl Into<PathBuf>, text: impl Into<String>) -> SourceFile {
        let text = text.into();
        SourceFile::from_bytes(path, text.as_bytes())
    }

    fn with_problems(path: PathBuf, text: String, problems: Vec<EncodingProblem>) -> SourceFile {
        let mut line_starts = vec![0u32];
        for (index, byte) in text.bytes().enumerate() {
            if byte == b'\n' {
                line_starts.push(index as u32 + 1);
            }
        }
        SourceFile {
            path,
            text,
            encoding_problems: problems,
            line_starts,
        }
    }

    pub fn line_count(&self) -> usize {
        self.line_starts.len()
    }

    /// Byte offset of the start of 0-based `line`.
    pub fn line_start(&self, line: usize) -> usize {
        self.line_starts
            .get(line)
            .map(|&s| s as usize)
            .unwrap_or(self.text.len())
    }

    /// The text of 0-based `line`, without its line break.
    pub fn line_text(&self, line: usize) -> &str {
        let start = self.line_start(line);
        let end = self
            .line_starts
            .get(line + 1)
            .map(|&s| s as usize)
            .unwrap_or(self.text.len());
        self.text[start..end].trim_end_matches(['\n', '\r'])
    }

    /// 0-based line of a byte offset.
    pub fn line_of(&self, offset: usize) -> usize {
        match self.line_starts.binary_search(&(offset as u32)) {
            Ok(line) => line,
            Err(next) => next - 1,
        }
    }

    /// 1-based line and character column of a byte offset (clamped to the text).
    pub fn line_col(&self, offset: usize) -> LineCol {
        let offset = floor_char_boundary(&self.text, offset.min(self.text.len()));
        let line = self.line_of(offset);
        let start = self.line_start(line);
        let mut column = self.text[start..offset].chars().count() as u32 + 1;
        if line == 0 && self.text.starts_with('\u{feff}') && offset > 0 {
            column -= 1;
        }
        LineCol {
            line: line as u32 + 1,
            column,
        }
    }
}

fn floor_char_boundary(text: &str, mut offset: usize) -> usize {
    while offset > 0 && !text.is_char_boundary(offset) {
        offset -= 1;
    }
    offset
}

fn decode_lossy(bytes: &[u8], problems: &mut Vec<EncodingProblem>) -> String {
    let mut text = String::with_capacity(bytes.len());
    for chunk in bytes.utf8_chunks() {
        text.push_str(chunk.valid());
        if !chunk.invalid().is_empty() {
            let start = text.len();
            text.push('\u{fffd}');
            problems.push(EncodingProblem::InvalidUtf8 {
                start,
                end: text.len(),
            });
        }
    }
    text
}

/// The main file of an analysis and the files it includes. File 0 is the main file.
#[derive(Debug, Clone, Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
}

impl SourceMap {
    pub fn new(main: SourceFile) -> SourceMap {
        SourceMap { files: vec![main] }
    }

    pub fn add(&mut self, file: SourceFile) -> u32 {
        self.files.push(file);
        self.files.len() as u32 - 1
    }

    pub fn main(&self) -> &SourceFile {
        &self.files[0]
    }

    pub fn get(&self, id: u32) -> &SourceFile {
        &self.files[id as usize]
    }

    pub fn files(&self) -> &[SourceFile] {
        &self.files
    }

    pub fn find(&self, path: &Path) -> Option<u32> {
        self.files
            .iter()
            .position(|f| f.path == path)
            .map(|i| i as u32)
    }

    pub fn text(&self, span: Span) -> &str {
        let file = self.get(span.file);
        file.text.get(span.range()).unwrap_or("")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_count_characters_not_bytes() {
        let file = SourceFile::from_text("a.frag", "// é\n\tvoid é x;\n");
        assert_eq!(file.line_col(0), LineCol { line: 1, column: 1 });
        let x = file.text.find('x').unwrap();
        assert_eq!(file.line_col(x), LineCol { line: 2, column: 9 });
    }

    #[test]
    fn invalid_utf8_is_replaced_and_recorded() {
        let file = SourceFile::from_bytes("a.frag", b"void\xff main");
        assert!(file.text.contains('\u{fffd}'));
        assert_eq!(file.encoding_problems.len(), 1);
    }

    #[test]
    fn crlf_line_text_has_no_carriage_return() {
        let file = SourceFile::from_text("a.frag", "a\r\nb\r\n");
        assert_eq!(file.line_text(0), "a");
        assert_eq!(file.line_col(3), LineCol { line: 2, column: 1 });
    }
}
