//! Legacy identifiers that glsl-lang always treats as keywords.
//!
//! glsl-lang's lexer knows one keyword set for every version, so `sample` or
//! `filter` are rejected even under `#version 110`, where they are ordinary names.
//! Before parsing, each such word is replaced by an identifier of the same byte
//! length that does not occur in the text, so every span stays exact; the
//! replacements are recorded so that names can be mapped back.

use std::collections::{BTreeMap, HashSet};

/// The renames made in one text: replacement → original word.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Renames {
    map: BTreeMap<String, String>,
    /// Bit `n` is set when a replacement is `n` bytes long (63 for longer):
    /// every later layer asks for the original of almost every name it meets,
    /// and most names have a length no replacement has.
    lengths: u64,
}

impl Renames {
    /// The name as written in the shader.
    pub fn original<'a>(&'a self, name: &'a str) -> &'a str {
        if self.lengths & (1u64 << name.len().min(63)) == 0 {
            return name;
        }
        self.map.get(name).map(String::as_str).unwrap_or(name)
    }

    /// Replacement → original word, by replacement.
    pub fn map(&self) -> &BTreeMap<String, String> {
        &self.map
    }

    fn insert(&mut self, replacement: String, original: String) {
        self.lengths |= 1u64 << replacement.len().min(63);
        self.map.insert(replacement, original);
    }
}

/// Replaces whole-word occurrences of `words` in `text`, keeping byte offsets.
/// Whether `index` is on an `#include` line.
fn in_include_line(text: &str, index: usize) -> bool {
    let start = text[..index].rfind('\n').map_or(0, |i| i + 1);
    let line = text[start..index].trim_start();
    line.strip_prefix('#')
        .is_some_and(|rest| rest.trim_start().starts_with("include"))
}

pub fn mask_words(text: &mut String, words: &HashSet<&str>, renames: &mut Renames) {
    if words.is_empty() {
        return;
    }
    let bytes = text.as_bytes();
    // Every identifier of the file is a candidate; the first byte and the
    // length of the words rule most of them out before the set is hashed.
    let mut first_bytes = [false; 256];
    let mut lengths = 0u64;
    for word in words {
        if let Some(&first) = word.as_bytes().first() {
            first_bytes[usize::from(first)] = true;
        }
        lengths |= 1u64 << word.len().min(63);
    }
    let mut hits: Vec<(usize, usize)> = Vec::new();
    let mut index = 0;
    while index < bytes.len() {
        let byte = bytes[index];
        if byte.is_ascii_alphabetic() || byte == b'_' {
            let start = index;
            while index < bytes.len()
                && (bytes[index].is_ascii_alphanumeric() || bytes[index] == b'_')
            {
                index += 1;
            }
            if first_bytes[usize::from(byte)]
                && lengths & (1u64 << (index - start).min(63)) != 0
                && words.contains(&text[start..index])
            {
                hits.push((start, index));
            }
        } else if byte == b'"' || (byte == b'<' && in_include_line(text, index)) {
            // The path of an `#include` is a file name, not words of the language.
            let close = if byte == b'"' { b'"' } else { b'>' };
            index += 1;
            while index < bytes.len() && bytes[index] != close && bytes[index] != b'\n' {
                index += 1;
            }
            index += 1;
        } else if byte.is_ascii_digit() {
            while index < bytes.len()
                && (bytes[index].is_ascii_alphanumeric()
                    || bytes[index] == b'_'
                    || bytes[index] == b'.')
            {
                index += 1;
            }
        } else {
            index += 1;
        }
    }
    if hits.is_empty() {
        return;
    }
    // Original word → its replacement, in the order the words first occur.
    let mut chosen: Vec<(&str, String)> = Vec::new();
    let mut replacement_index: Vec<usize> = Vec::with_capacity(hits.len());
    for &(start, end) in &hits {
        let word = &text[start..end];
        let index = match chosen.iter().position(|(original, _)| *original == word) {
            Some(index) => index,
            None => {
                let replacement = replacement_for(word, text, &chosen, words);
                chosen.push((word, replacement));
                chosen.len() - 1
            }
        };
        replacement_index.push(index);
    }
    let mut out = text.as_bytes().to_vec();
    for (&(start, end), &index) in hits.iter().zip(&replacement_index) {
        out[start..end].copy_from_slice(chosen[index].1.as_bytes());
    }
    let chosen: Vec<(String, String)> = chosen
        .into_iter()
        .map(|(original, replacement)| (original.to_owned(), replacement))
        .collect();
    *text = String::from_utf8(out).expect("ASCII replaced by ASCII");
    for (original, replacement) in chosen {
        renames.insert(replacement, original);
    }
}

/// The one-word spelling under which a multi-word type name (`unsigned int`,
/// GL_EXT_gpu_shader4) is known to the lexer: its words joined by `_`.
pub fn joined_spelling(name: &str) -> String {
    name.split_whitespace().collect::<Vec<_>>().join("_")
}

/// glsl-lang has no multi-word type names. Each occurrence of one of `types`
/// whose words are separated by blanks on one line (`unsigned  int`) becomes its
/// [`joined_spelling`], padded with spaces to the same byte length, so spans stay
/// exact and the extension registry can know it as a type name.
pub fn join_type_words(text: &mut String, types: &[&str]) {
    let mut hits: Vec<(usize, usize, String)> = Vec::new();
    for name in types {
        let words: Vec<&str> = name.split_whitespace().collect();
        if words.len() < 2 {
            continue;
        }
        let bytes = text.as_bytes();
        let is_word = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
        let word_at = |at: usize, word: &str| {
            bytes[at..].starts_with(word.as_bytes())
                && bytes.get(at + word.len()).is_none_or(|&b| !is_word(b))
        };
        let mut search = 0;
        while let Some(offset) = text[search..].find(words[0]) {
            let start = search + offset;
            search = start + words[0].len();
            if (start > 0 && is_word(bytes[start - 1])) || !word_at(start, words[0]) {
                continue;
            }
            let mut end = start + words[0].len();
            let mut matched = true;
            for word in &words[1..] {
                let blanks = bytes[end..]
                    .iter()
                    .take_while(|&&b| b == b' ' || b == b'\t')
                    .count();
                if blanks == 0 || !word_at(end + blanks, word) {
                    matched = false;
                    break;
                }
                end += blanks + word.len();
            }
            if matched {
                hits.push((start, end, joined_spelling(name)));
                search = end;
            }
        }
    }
    if hits.is_empty() {
        return;
    }
    let mut out = std::mem::take(text).into_bytes();
    for (start, end, joined) in hits {
        out[start..start + joined.len()].copy_from_slice(joined.as_bytes());
        for byte in &mut out[start + joined.len()..end] {
            *byte = b' ';
        }
    }
    *text = String::from_utf8(out).expect("ASCII replaced by ASCII");
}

fn replacement_for(
    word: &str,
    text: &str,
    taken: &[(&str, String)],
    words: &HashSet<&str>,
) -> String {
    const FILL: &[u8] = b"qzjxkvQZJXKV";
    let length = word.len();
    for position in 0..length {
        for &fill in FILL {
            let mut candidate = word.as_bytes().to_vec();
            candidate[position] = fill;
            if position == 0 && !fill.is_ascii_alphabetic() {
                continue;
            }
            let candidate = String::from_utf8(candidate).expect("ASCII");
            if candidate != word
                && !text.contains(&candidate)
                && !taken.iter().any(|(_, v)| *v == candidate)
                && !words.contains(candidate.as_str())
            {
                return candidate;
            }
        }
    }
    // Every single-letter change is taken; fall back to a counter spelling.
    for counter in 0u64.. {
        let suffix = counter.to_string();
        if suffix.len() >= length {
            break;
        }
        let candidate = format!("q{}{}", &word[1..length - suffix.len()], suffix);
        if !text.contains(&candidate) && !taken.iter().any(|(_, v)| *v == candidate) {
            return candidate;
        }
    }
    word.to_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masks_whole_words_with_same_length() {
        let mut text = String::from("float sample = 1.0; // GL_ARB_sample_shading\nsample2D;");
        let words: HashSet<&str> = ["sample"].into_iter().collect();
        let mut renames = Renames::default();
        let before = text.len();
        mask_words(&mut text, &words, &mut renames);
        assert_eq!(text.len(), before);
        assert!(!text.contains("float sample "));
        assert!(text.contains("GL_ARB_sample_shading"));
        assert!(text.contains("sample2D"));
        let replacement = renames.map().keys().next().unwrap().clone();
        assert_eq!(renames.original(&replacement), "sample");
    }

    #[test]
    fn joins_multi_word_type_names_in_place() {
        let mut text =
            String::from("uniform unsigned  int a;\nunsigned int b = 0u; unsigned intx;\n");
        let before = text.len();
        join_type_words(&mut text, &["unsigned int"]);
        assert_eq!(text.len(), before);
        assert_eq!(
            text,
            "uniform unsigned_int  a;\nunsigned_int b = 0u; unsigned intx;\n"
        );
        assert_eq!(joined_spelling("unsigned int"), "unsigned_int");
    }

    #[test]
    fn include_paths_are_not_words() {
        let mut text = String::from(
            "#include \"../shared/common.glsl\"\n#include <shared/x.glsl>\nfloat shared = 1.0;\nbool b = 1 < 2 && shared > 0.0;\n",
        );
        let words: HashSet<&str> = ["shared"].into_iter().collect();
        mask_words(&mut text, &words, &mut Renames::default());
        assert!(text.contains("\"../shared/common.glsl\""), "{text}");
        assert!(text.contains("<shared/x.glsl>"), "{text}");
        assert!(!text.contains("float shared"), "{text}");
        assert!(!text.contains("&& shared"), "{text}");
    }
}
