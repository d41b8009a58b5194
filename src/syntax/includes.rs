//! A static look at the `#include` graph before preprocessing. glsl-lang-pp
//! follows includes without limit, so a cycle that no include guard breaks would
//! never end; such a cycle is found here and reported at the main file's `#include`.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use super::directives;

/// An `#include` of the main file that leads into an unguarded cycle.
#[derive(Debug, Clone)]
pub struct IncludeCycle {
    /// Byte range of the `#include` line in the main file.
    pub directive: std::ops::Range<usize>,
    /// The files of the cycle, in include order, the first repeated at the end.
    pub chain: Vec<PathBuf>,
}

pub fn resolve(
    including_dir: &Path,
    name: &str,
    angle: bool,
    roots: &[PathBuf],
) -> Option<PathBuf> {
    let path = Path::new(name);
    let mut candidates = Vec::new();
    if path.is_absolute() {
        candidates.push(path.to_path_buf());
        let relative: PathBuf = path
            .components()
            .filter(|c| matches!(c, std::path::Component::Normal(_)))
            .collect();
        candidates.extend(roots.iter().map(|r| r.join(&relative)));
    } else {
        if !angle {
            candidates.push(including_dir.join(path));
        }
        candidates.extend(roots.iter().map(|r| r.join(path)));
    }
    candidates
        .into_iter()
        .find_map(|c| std::fs::canonicalize(c).ok().filter(|c| c.is_file()))
}

fn has_include_guard(text: &str) -> bool {
    let mut lines = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with("//"));
    let first = lines.next().unwrap_or("");
    if first.starts_with("#pragma") && first.contains("once") {
        return true;
    }
    let Some(guard) = first.strip_prefix("#ifndef").map(str::trim) else {
        return false;
    };
    lines
        .next()
        .and_then(|l| l.strip_prefix("#define"))
        .is_some_and(|l| l.split_whitespace().next() == Some(guard))
}

pub fn find_cycles(main_text: &str, main_dir: &Path, roots: &[PathBuf]) -> Vec<IncludeCycle> {
    let scan = directives::scan(0, main_text);
    let mut cycles = Vec::new();
    for include in scan.includes.iter().filter(|i| !i.masked) {
        let Some(name) = &include.path else { continue };
        let Some(target) = resolve(main_dir, &name.text, include.angle, roots) else {
            continue;
        };
        let mut stack = vec![target.clone()];
        let mut visited = HashSet::new();
        if let Some(chain) = walk(&target, roots, &mut stack, &mut visited) {
            cycles.push(IncludeCycle {
                directive: include.span.range(),
                chain,
            });
        }
    }
    cycles
}

fn walk(
    file: &Path,
    roots: &[PathBuf],
    stack: &mut Vec<PathBuf>,
    visited: &mut HashSet<PathBuf>,
) -> Option<Vec<PathBuf>> {
    if !visited.insert(file.to_path_buf()) || stack.len() > 64 {
        return None;
    }
    let bytes = std::fs::read(file).ok()?;
    let text = String::from_utf8_lossy(&bytes);
    if has_include_guard(&text) {
        return None;
    }
    let dir = file.parent().unwrap_or(Path::new("."));
    for include in directives::scan(0, &text)
        .includes
        .iter()
        .filter(|i| !i.masked)
    {
        let Some(name) = &include.path else { continue };
        let Some(target) = resolve(dir, &name.text, include.angle, roots) else {
            continue;
        };
        if let Some(position) = stack.iter().position(|p| *p == target) {
            let mut chain = stack[position..].to_vec();
            chain.push(target);
            return Some(chain);
        }
        stack.push(target.clone());
        if let Some(chain) = walk(&target, roots, stack, visited) {
            return Some(chain);
        }
        stack.pop();
    }
    None
}
