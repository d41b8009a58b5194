//! The persistent result cache, `.glint-cache/` beside the config (or in the
//! working directory). An entry's key hashes everything a file's result
//! depends on: glint's version, the run's settings (config text and
//! command-line options), the macros of the permutation, the file's path,
//! stage and bytes, and the bytes of every file it includes, found by the
//! static include scan (an include that cannot be found is part of the key as
//! missing, so creating it later changes the key). The entries live in one
//! pack file, read once at the start of a run and rewritten at its end
//! (through a temporary file renamed over it) when the run added entries;
//! an unreadable pack or entry is a miss.

use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use xxhash_rust::xxh3::Xxh3;

use crate::lint::{FileReport, Input, Settings};
use crate::syntax::includes;

pub const DIRECTORY: &str = ".glint-cache";

/// The pack's first bytes; a file without them is ignored.
const MAGIC: &[u8] = b"glint-cache-pack 1\n";
/// A pack keeps the entries of older runs until it reaches this size.
const PACK_LIMIT: usize = 64 << 20;

pub struct Cache {
    dir: PathBuf,
    fingerprint: u128,
    /// The pack as read at the start of the run, and where each entry is in it.
    pack: Vec<u8>,
    index: std::collections::HashMap<u128, (usize, usize)>,
    /// Entries this run used or made, for the next pack.
    touched: std::sync::Mutex<std::collections::HashMap<u128, String>>,
    added: AtomicUsize,
    /// Keys already computed this run, by (path, stage, defines): a program's
    /// link key needs the keys of files the run has just checked.
    keys: std::sync::Mutex<std::collections::HashMap<(PathBuf, String), u128>>,
    pub hits: AtomicUsize,
    pub misses: AtomicUsize,
}

impl Cache {
    /// The cache under `root`, for runs whose settings hash to `fingerprint`.
    pub fn open(root: &Path, fingerprint: u128) -> Cache {
        let dir = root
            .join(DIRECTORY)
            .join(format!("v{}", env!("CARGO_PKG_VERSION")));
        let pack = std::fs::read(dir.join("pack")).unwrap_or_default();
        let index = read_index(&pack);
        Cache {
            dir,
            fingerprint,
            pack,
            index,
            touched: std::sync::Mutex::new(std::collections::HashMap::new()),
            added: AtomicUsize::new(0),
            keys: std::sync::Mutex::new(std::collections::HashMap::new()),
            hits: AtomicUsize::new(0),
            misses: AtomicUsize::new(0),
        }
    }

    pub fn key(&self, input: &Input, settings: &Settings) -> u128 {
        let memo = (
            input.path.clone(),
            format!("{:?} {:?}", input.stage, settings.defines),
        );
        if let Some(key) = self.keys.lock().ok().and_then(|k| k.get(&memo).copied()) {
            return key;
        }
        let key = self.compute_key(input, settings);
        if let Ok(mut keys) = self.keys.lock() {
            keys.insert(memo, key);
        }
        key
    }

    fn compute_key(&self, input: &Input, settings: &Settings) -> u128 {
        let mut hasher = Xxh3::new();
        hasher.update(&self.fingerprint.to_le_bytes());
        hasher.update(format!("{:?}", settings.defines).as_bytes());
        hasher.update(input.path.as_os_str().as_encoded_bytes());
        hasher.update(format!("{:?}", input.stage).as_bytes());
        hasher.update(&(input.bytes.len() as u64).to_le_bytes());
        hasher.update(&input.bytes);
        let mut roots = vec![input.directory.clone()];
        roots.extend(settings.include_roots.iter().cloned());
        let mut seen = HashSet::new();
        hash_includes(
            &String::from_utf8_lossy(&input.bytes),
            &input.directory,
            &roots,
            &mut seen,
            &mut hasher,
        );
        hasher.digest128()
    }

    /// An entry's text, from this run or the pack.
    fn load(&self, key: u128) -> Option<String> {
        if let Some(text) = self.touched.lock().ok()?.get(&key) {
            return Some(text.clone());
        }
        let (start, len) = *self.index.get(&key)?;
        let text = std::str::from_utf8(self.pack.get(start..start + len)?)
            .ok()?
            .to_owned();
        if let Ok(mut touched) = self.touched.lock() {
            touched.insert(key, text.clone());
        }
        Some(text)
    }

    fn store(&self, key: u128, text: String) {
        if let Ok(mut touched) = self.touched.lock() {
            touched.insert(key, text);
            self.added.fetch_add(1, Ordering::Relaxed);
        }
    }

    pub fn get(&self, key: u128, input: &Input) -> Option<Vec<FileReport>> {
        let found = self
            .load(key)
            .and_then(|text| crate::report::cache::decode(&text, &input.path, &input.bytes));
        match found {
            Some(_) => self.hits.fetch_add(1, Ordering::Relaxed),
            None => self.misses.fetch_add(1, Ordering::Relaxed),
        };
        found
    }

    /// Stores an entry; a cache that cannot be written is skipped silently
    /// (the run's results do not depend on it).
    pub fn put(&self, key: u128, reports: &[FileReport]) {
        self.store(key, crate::report::cache::encode(reports));
    }

    /// The token hash of a file under a permutation's settings, through the cache.
    pub fn token_hash(&self, input: &Input, settings: &Settings) -> u128 {
        let key = self.key(input, settings) ^ 0x746f_6b65_6e73;
        if let Some(hash) = self
            .load(key)
            .and_then(|t| u128::from_str_radix(t.trim(), 16).ok())
        {
            return hash;
        }
        let hash = crate::lint::engine::token_hash(input, settings);
        self.store(key, format!("{hash:032x}"));
        hash
    }

    /// A linked program through the cache: keyed by its name, host and the
    /// keys of its files under its settings.
    pub fn link(
        &self,
        program: &crate::link::Program,
        settings: &Settings,
    ) -> crate::link::LinkReport {
        let mut hasher = Xxh3::new();
        hasher.update(b"program\0");
        hasher.update(program.name.as_bytes());
        hasher.update(format!("{:?}", program.host).as_bytes());
        for input in &program.inputs {
            hasher.update(&self.key(input, settings).to_le_bytes());
        }
        let key = hasher.digest128();
        if let Some(first) = program.inputs.first() {
            if let Some(mut reports) = self
                .load(key)
                .and_then(|text| crate::report::cache::decode(&text, &first.path, &first.bytes))
            {
                if reports.len() == 1 {
                    self.hits.fetch_add(1, Ordering::Relaxed);
                    return crate::link::LinkReport {
                        name: program.name.clone(),
                        files: program.inputs.iter().map(|i| i.path.clone()).collect(),
                        report: reports.remove(0),
                        checks: Vec::new(),
                    };
                }
            }
        }
        self.misses.fetch_add(1, Ordering::Relaxed);
        let report = crate::link::link_program(program, settings);
        self.put(key, std::slice::from_ref(&report.report));
        report
    }

    /// Writes the pack when the run added entries: this run's entries, then
    /// older ones while the pack stays under its size limit. A cache that
    /// cannot be written is skipped silently (results do not depend on it).
    pub fn finish(&self) {
        if self.added.load(Ordering::Relaxed) == 0 {
            return;
        }
        let Ok(touched) = self.touched.lock() else {
            return;
        };
        let mut out = MAGIC.to_vec();
        let push = |out: &mut Vec<u8>, key: u128, text: &[u8]| {
            out.extend_from_slice(&key.to_le_bytes());
            out.extend_from_slice(&(text.len() as u32).to_le_bytes());
            out.extend_from_slice(text);
        };
        let mut keys: Vec<&u128> = touched.keys().collect();
        keys.sort();
        for key in keys {
            push(&mut out, *key, touched[key].as_bytes());
        }
        let mut older: Vec<(&u128, &(usize, usize))> = self
            .index
            .iter()
            .filter(|(key, _)| !touched.contains_key(key))
            .collect();
        older.sort();
        for (key, (start, len)) in older {
            if out.len() + len + 20 > PACK_LIMIT {
                break;
            }
            push(&mut out, *key, &self.pack[*start..start + len]);
        }
        if std::fs::create_dir_all(&self.dir).is_err() {
            return;
        }
        let temporary = self.dir.join(format!(".pack.{}.tmp", std::process::id()));
        if std::fs::write(&temporary, &out).is_ok()
            && std::fs::rename(&temporary, self.dir.join("pack")).is_err()
        {
            let _ = std::fs::remove_file(&temporary);
        }
    }

    /// Checks a file through the cache.
    pub fn check(&self, input: &Input, settings: &Settings) -> Vec<FileReport> {
        let key = self.key(input, settings);
        if let Some(reports) = self.get(key, input) {
            return reports;
        }
        let reports = crate::lint::check_source(input, settings);
        // A crash inside glint is not a result worth keeping.
        if !reports
            .iter()
            .flat_map(|r| &r.diagnostics)
            .any(|d| d.rule.code == "GL0999")
        {
            self.put(key, &reports);
        }
        reports
    }
}

/// The entries of a pack: key → (start, length) of its text.
fn read_index(pack: &[u8]) -> std::collections::HashMap<u128, (usize, usize)> {
    let mut index = std::collections::HashMap::new();
    let Some(mut rest) = pack.strip_prefix(MAGIC) else {
        return index;
    };
    let mut at = MAGIC.len();
    while rest.len() >= 20 {
        let key = u128::from_le_bytes(rest[..16].try_into().expect("16 bytes"));
        let len = u32::from_le_bytes(rest[16..20].try_into().expect("4 bytes")) as usize;
        if rest.len() < 20 + len {
            break;
        }
        index.insert(key, (at + 20, len));
        rest = &rest[20 + len..];
        at += 20 + len;
    }
    index
}

/// Where an include is found, as `syntax::includes::resolve` looks (the
/// including folder unless `<...>`, then the roots), with lexical paths: the
/// key hashes the bytes found, so symlinks need not be resolved.
fn resolve(directory: &Path, name: &str, angle: bool, roots: &[PathBuf]) -> Option<PathBuf> {
    let path = Path::new(name);
    if path.is_absolute() {
        return includes::resolve(directory, name, angle, roots);
    }
    let own = (!angle).then(|| directory.join(path));
    own.into_iter()
        .chain(roots.iter().map(|r| r.join(path)))
        .map(|candidate| super::programs::normal(&candidate))
        .find(|candidate| candidate.is_file())
}

/// Hashes the bytes of every file `text` includes, recursively, in order.
fn hash_includes(
    text: &str,
    directory: &Path,
    roots: &[PathBuf],
    seen: &mut HashSet<PathBuf>,
    hasher: &mut Xxh3,
) {
    // Most shaders include nothing: skip the scan.
    if !text.contains("include") {
        return;
    }
    // A line scan, a superset of what the preprocessor includes (a commented
    // or `#if 0` include is hashed too, which never makes a result stale).
    for line in text.lines() {
        let Some(rest) = line.trim_start().strip_prefix('#') else {
            continue;
        };
        let Some(rest) = rest.trim_start().strip_prefix("include") else {
            continue;
        };
        let rest = rest.trim();
        let (angle, close) = match rest.chars().next() {
            Some('"') => (false, '"'),
            Some('<') => (true, '>'),
            _ => continue,
        };
        let Some(name) = rest[1..].split(close).next() else {
            continue;
        };
        match resolve(directory, name, angle, roots) {
            None => {
                hasher.update(b"missing:");
                hasher.update(name.as_bytes());
            }
            Some(target) => {
                hasher.update(target.as_os_str().as_encoded_bytes());
                if !seen.insert(target.clone()) {
                    continue;
                }
                let bytes = std::fs::read(&target).unwrap_or_default();
                hasher.update(&(bytes.len() as u64).to_le_bytes());
                hasher.update(&bytes);
                let parent = target.parent().unwrap_or(Path::new(".")).to_path_buf();
                hash_includes(
                    &String::from_utf8_lossy(&bytes),
                    &parent,
                    roots,
                    seen,
                    hasher,
                );
            }
        }
    }
}
