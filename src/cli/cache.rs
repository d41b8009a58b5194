//! The persistent result cache, `.glint-cache/` beside the config (or in the
//! working directory; in `$XDG_CACHE_HOME/glint/projects/` when that folder
//! cannot be written). An entry's key is a keyed hash (SipHash-2-4, 128 bits)
//! of everything a file's result depends on: glint's build, the run's
//! settings (config text and command-line options), the working directory,
//! the macros of the permutation, the file's path, stage and bytes, and the
//! bytes of every file it includes, found by the static include scan (an
//! include that cannot be found is part of the key as missing, so creating it
//! later changes the key). The entries live in one pack file, read once at
//! the start of a run and rewritten at its end (through a temporary file
//! renamed over it) when the run added entries.
//!
//! A cache is an optimisation and never changes an answer: every entry
//! carries a MAC under a secret key kept outside the project
//! (`$XDG_CACHE_HOME/glint/secret`, 0600), and is validated again when
//! decoded (spans inside the files they name, only files the key covers).
//! The pack is opened only when it is a regular file (never through a
//! symlink, never a FIFO or device) under the size cap. Anything odd is a
//! miss, and one warning on stderr says the cache was ignored.

use std::collections::{HashMap, HashSet};
use std::hash::Hasher;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use siphasher::sip128::{Hasher128, SipHasher24};

use crate::lint::{FileReport, Input, Settings};
use crate::syntax::includes;

pub const DIRECTORY: &str = ".glint-cache";

/// The pack's first bytes; a file without them is ignored.
const MAGIC: &[u8] = b"glint-cache-pack 2\n";
/// A pack keeps the entries of older runs until it reaches this size, and a
/// pack larger than this is not read at all.
pub const PACK_LIMIT: usize = 64 << 20;
/// Key, length and MAC before each entry's text.
const ENTRY_HEADER: usize = 16 + 4 + 16;
/// The secret key's file in the user cache folder.
const SECRET_FILE: &str = "secret";

/// A keyed 128-bit hash: cache keys and entry MACs.
#[derive(Clone)]
struct KeyedHash(SipHasher24);

impl KeyedHash {
    fn new(secret: &[u8; 16], domain: &[u8]) -> KeyedHash {
        let mut hasher = SipHasher24::new_with_key(secret);
        hasher.write(&(domain.len() as u64).to_le_bytes());
        hasher.write(domain);
        KeyedHash(hasher)
    }

    /// Length-prefixed, so that no two sequences of parts hash alike.
    fn part(&mut self, bytes: &[u8]) {
        self.0.write(&(bytes.len() as u64).to_le_bytes());
        self.0.write(bytes);
    }

    fn finish(&self) -> u128 {
        self.0.finish128().as_u128()
    }
}

/// Where a project's cache lives, and whether it is the user-level one.
#[derive(Debug, Clone)]
pub struct Location {
    /// The folder of the pack (`…/v<version>`).
    pub dir: PathBuf,
    /// The `.glint-cache` folder in the project, or the user-level folder
    /// that stands for it.
    pub top: PathBuf,
    pub user_level: bool,
}

/// `$XDG_CACHE_HOME`, or `~/.cache` (an unset or relative value is ignored,
/// as the XDG base directory specification says).
pub fn user_cache_home() -> Option<PathBuf> {
    std::env::var_os("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .filter(|p| p.is_absolute())
        .or_else(|| {
            std::env::var_os("HOME")
                .map(PathBuf::from)
                .filter(|p| p.is_absolute())
                .map(|home| home.join(".cache"))
        })
        .map(|base| base.join("glint"))
}

fn writable(path: &Path) -> bool {
    use std::os::unix::ffi::OsStrExt;
    let Ok(name) = std::ffi::CString::new(path.as_os_str().as_bytes()) else {
        return false;
    };
    // SAFETY: a valid NUL-terminated path; access(2) only reads it.
    unsafe { libc::access(name.as_ptr(), libc::W_OK) == 0 }
}

/// The cache folder for a project rooted at `root`: `root/.glint-cache`, or,
/// when neither it nor `root` can be written, a user-level folder named by a
/// hash of the project's canonical path.
pub fn locate(root: &Path) -> Location {
    let top = root.join(DIRECTORY);
    let version = format!("v{}", env!("CARGO_PKG_VERSION"));
    let project_writable = match std::fs::symlink_metadata(&top) {
        Ok(metadata) if metadata.is_dir() => writable(&top),
        // Something else has the name: the project cache cannot be made.
        Ok(_) => false,
        Err(_) => writable(root),
    };
    if !project_writable {
        if let Some(home) = user_cache_home() {
            let canonical = std::fs::canonicalize(root).unwrap_or_else(|_| root.to_path_buf());
            let name = format!(
                "{:016x}",
                xxhash_rust::xxh3::xxh3_64(canonical.as_os_str().as_encoded_bytes())
            );
            let top = home.join("projects").join(name);
            return Location {
                dir: top.join(version),
                top,
                user_level: true,
            };
        }
    }
    Location {
        dir: top.join(version),
        top,
        user_level: false,
    }
}

/// Where a run's cache belongs: beside the config, or in the working directory.
pub fn project_root(config_path: Option<&Path>) -> PathBuf {
    match config_path.and_then(Path::parent) {
        Some(dir) if !dir.as_os_str().is_empty() => dir.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// What the caller's fingerprint leaves out: the working directory (input
/// paths and the included files an entry names are relative to it) and the
/// identity of glint's binary (a rebuild may judge differently under the
/// same version number).
fn run_identity() -> u128 {
    use std::os::unix::fs::MetadataExt;
    let mut hasher = xxhash_rust::xxh3::Xxh3::new();
    if let Ok(cwd) = std::env::current_dir() {
        hasher.update(cwd.as_os_str().as_encoded_bytes());
    }
    hasher.update(b"\0");
    if let Some((exe, metadata)) = std::env::current_exe()
        .ok()
        .and_then(|exe| std::fs::metadata(&exe).ok().map(|m| (exe, m)))
    {
        hasher.update(exe.as_os_str().as_encoded_bytes());
        for number in [
            metadata.dev(),
            metadata.ino(),
            metadata.size(),
            metadata.mtime() as u64,
            metadata.mtime_nsec() as u64,
            metadata.ctime() as u64,
            metadata.ctime_nsec() as u64,
        ] {
            hasher.update(&number.to_le_bytes());
        }
    }
    hasher.digest128()
}

/// `glint cache info` and `glint cache clean`.
#[derive(clap::Subcommand, Debug)]
pub enum CacheAction {
    /// Where the cache is, its size and how many entries it holds.
    Info {
        #[command(flatten)]
        common: super::CommonArgs,
    },
    /// Remove the cache (the project's, and its user-level stand-in).
    Clean {
        #[command(flatten)]
        common: super::CommonArgs,
    },
}

pub fn run(action: CacheAction) -> Result<std::process::ExitCode, super::ToolError> {
    use std::io::Write;
    let common = match &action {
        CacheAction::Info { common } | CacheAction::Clean { common } => common,
    };
    let (_, config_path) = super::settings(common)?;
    let root = project_root(config_path.as_deref());
    let shown = |path: &Path| crate::report::escape_controls(&path.display().to_string());
    let mut stdout = std::io::stdout().lock();
    match action {
        CacheAction::Info { .. } => {
            let info = info(&root);
            let _ = writeln!(
                stdout,
                "location: {}{}",
                shown(&info.location.dir),
                if info.location.user_level {
                    " (user-level: the project folder cannot be written)"
                } else {
                    ""
                }
            );
            let _ = match info.pack_bytes {
                Some(bytes) => writeln!(stdout, "size: {bytes} bytes (limit {PACK_LIMIT})"),
                None => writeln!(stdout, "size: 0 bytes (no pack yet)"),
            };
            let _ = writeln!(stdout, "entries: {} ({} valid)", info.entries, info.valid);
            if let Some(problem) = info.problem {
                let _ = writeln!(stdout, "problem: {problem}");
            }
        }
        CacheAction::Clean { .. } => {
            let removed = clean(&root)
                .map_err(|e| super::ToolError::Io(format!("cannot remove the cache: {e}")))?;
            if removed.is_empty() {
                let _ = writeln!(stdout, "no cache to remove");
            }
            for top in removed {
                let _ = writeln!(stdout, "removed {}", shown(&top));
            }
        }
    }
    Ok(std::process::ExitCode::SUCCESS)
}

/// Why a file was not read.
#[derive(Debug)]
pub enum Unreadable {
    Missing,
    Refused(String),
}

/// Reads `path` only if it is a regular file of at most `limit` bytes: never
/// through a symlink, never blocking on a FIFO, never more than `limit`
/// bytes even if the file grows while it is read.
pub fn read_regular(path: &Path, limit: usize) -> Result<Vec<u8>, Unreadable> {
    use std::os::unix::fs::OpenOptionsExt;
    let file = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NOFOLLOW | libc::O_NONBLOCK | libc::O_CLOEXEC)
        .open(path);
    let file = match file {
        Ok(file) => file,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Err(Unreadable::Missing),
        Err(e) if e.raw_os_error() == Some(libc::ELOOP) => {
            return Err(Unreadable::Refused("it is a symbolic link".into()))
        }
        Err(e) => return Err(Unreadable::Refused(format!("it cannot be opened ({e})"))),
    };
    let metadata = file
        .metadata()
        .map_err(|e| Unreadable::Refused(format!("it cannot be examined ({e})")))?;
    if !metadata.file_type().is_file() {
        return Err(Unreadable::Refused("it is not a regular file".into()));
    }
    if metadata.len() > limit as u64 {
        return Err(Unreadable::Refused(format!(
            "it is {} bytes, over the limit of {limit}",
            metadata.len()
        )));
    }
    let mut bytes = Vec::with_capacity(metadata.len() as usize);
    file.take(limit as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| Unreadable::Refused(format!("it cannot be read ({e})")))?;
    if bytes.len() > limit {
        return Err(Unreadable::Refused(format!(
            "it grew past the limit of {limit} bytes while it was read"
        )));
    }
    Ok(bytes)
}

/// The secret key of entry MACs: 16 random bytes in the user cache folder,
/// made on first use, readable by the user alone. Without a user cache folder
/// (or when the file is not the user's own, or readable by others), a key
/// derived from glint's binary, which still ties entries to this build.
fn secret() -> [u8; 16] {
    if let Some(key) = user_cache_home().and_then(|home| user_secret(&home)) {
        return key;
    }
    let mut hasher = xxhash_rust::xxh3::Xxh3::new();
    if let Ok(exe) = std::env::current_exe() {
        hasher.update(exe.as_os_str().as_encoded_bytes());
        if let Ok(bytes) = read_regular(&exe, 1 << 30) {
            hasher.update(&bytes);
        }
    }
    hasher.digest128().to_le_bytes()
}

fn user_secret(home: &Path) -> Option<[u8; 16]> {
    use std::io::Write;
    use std::os::unix::fs::{DirBuilderExt, MetadataExt, OpenOptionsExt};
    let path = home.join(SECRET_FILE);
    let trusted = |path: &Path| -> Option<[u8; 16]> {
        let metadata = std::fs::symlink_metadata(path).ok()?;
        // SAFETY: geteuid has no preconditions.
        let me = unsafe { libc::geteuid() };
        if metadata.uid() != me || metadata.mode() & 0o077 != 0 {
            return None;
        }
        read_regular(path, 16).ok()?.try_into().ok()
    };
    if let Some(key) = trusted(&path) {
        return Some(key);
    }
    if path.symlink_metadata().is_ok() {
        return None;
    }
    std::fs::DirBuilder::new()
        .recursive(true)
        .mode(0o700)
        .create(home)
        .ok()?;
    let mut key = [0u8; 16];
    std::fs::File::open("/dev/urandom")
        .and_then(|mut f| f.read_exact(&mut key))
        .ok()?;
    let temporary = home.join(format!(".secret.{}.tmp", std::process::id()));
    let written = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .mode(0o600)
        .open(&temporary)
        .and_then(|mut f| {
            f.write_all(&key)?;
            f.sync_all()
        });
    // Two runs may race to make the key: the first one's stays.
    let linked = written.is_ok() && std::fs::hard_link(&temporary, &path).is_ok();
    let _ = std::fs::remove_file(&temporary);
    if linked {
        return Some(key);
    }
    trusted(&path)
}

pub struct Cache {
    location: Location,
    secret: [u8; 16],
    fingerprint: u128,
    /// The pack as read at the start of the run, and where each entry is in it.
    pack: Vec<u8>,
    index: HashMap<u128, Stored>,
    /// Entries this run used or made, for the next pack.
    touched: Mutex<HashMap<u128, String>>,
    added: AtomicUsize,
    /// Keys already computed this run, by (path, stage, defines), with the
    /// included files each covers: a program's link key needs the keys of
    /// files the run has just checked.
    keys: Mutex<HashMap<(PathBuf, String), Keyed>>,
    /// Why the pack was not read, or entries that failed validation.
    ignored: Mutex<Option<String>>,
    rejected: AtomicUsize,
    pub hits: AtomicUsize,
    pub misses: AtomicUsize,
}

#[derive(Clone, Copy)]
struct Stored {
    start: usize,
    len: usize,
    mac: u128,
}

#[derive(Clone)]
struct Keyed {
    key: u128,
    /// The canonical paths of the files the key hashed (besides the main one).
    included: HashSet<PathBuf>,
}

impl Cache {
    /// The cache under `root`, for runs whose settings hash to `fingerprint`.
    pub fn open(root: &Path, fingerprint: u128) -> Cache {
        let location = locate(root);
        let pack_path = location.dir.join("pack");
        let (pack, ignored) = match read_regular(&pack_path, PACK_LIMIT) {
            Ok(bytes) if bytes.starts_with(MAGIC) => (bytes, None),
            // An older glint's pack: replaced at the end of the run.
            Ok(bytes) if bytes.starts_with(b"glint-cache-pack ") => (Vec::new(), None),
            Ok(_) => (Vec::new(), Some("it is not a glint cache pack".to_owned())),
            Err(Unreadable::Missing) => (Vec::new(), None),
            Err(Unreadable::Refused(why)) => (Vec::new(), Some(why)),
        };
        let ignored = ignored.map(|why| {
            format!(
                "ignoring the cache pack `{}`: {why}",
                crate::report::escape_controls(&pack_path.display().to_string())
            )
        });
        let index = read_index(&pack);
        Cache {
            location,
            secret: secret(),
            fingerprint: fingerprint ^ run_identity(),
            pack,
            index,
            touched: Mutex::new(HashMap::new()),
            added: AtomicUsize::new(0),
            keys: Mutex::new(HashMap::new()),
            ignored: Mutex::new(ignored),
            rejected: AtomicUsize::new(0),
            hits: AtomicUsize::new(0),
            misses: AtomicUsize::new(0),
        }
    }

    fn keyed(&self, input: &Input, settings: &Settings) -> Keyed {
        let memo = (
            input.path.clone(),
            format!("{:?} {:?}", input.stage, settings.defines),
        );
        if let Some(keyed) = self.keys.lock().ok().and_then(|k| k.get(&memo).cloned()) {
            return keyed;
        }
        let keyed = self.compute_key(input, settings);
        if let Ok(mut keys) = self.keys.lock() {
            keys.insert(memo, keyed.clone());
        }
        keyed
    }

    pub fn key(&self, input: &Input, settings: &Settings) -> u128 {
        self.keyed(input, settings).key
    }

    fn compute_key(&self, input: &Input, settings: &Settings) -> Keyed {
        let mut hasher = KeyedHash::new(&self.secret, b"file");
        hasher.part(&self.fingerprint.to_le_bytes());
        hasher.part(format!("{:?}", settings.defines).as_bytes());
        hasher.part(input.path.as_os_str().as_encoded_bytes());
        hasher.part(format!("{:?}", input.stage).as_bytes());
        hasher.part(&input.bytes);
        let included = hash_included(input, settings, &mut hasher);
        Keyed {
            key: hasher.finish(),
            included,
        }
    }

    /// The canonical paths of the files `input` includes, which its key covers
    /// (`check --watch` re-checks a file when one of them changes).
    pub fn included(&self, input: &Input, settings: &Settings) -> HashSet<PathBuf> {
        self.keyed(input, settings).included
    }

    fn mac(&self, key: u128, text: &[u8]) -> u128 {
        let mut hasher = KeyedHash::new(&self.secret, b"entry");
        hasher.part(&key.to_le_bytes());
        hasher.part(text);
        hasher.finish()
    }

    fn reject(&self) {
        self.rejected.fetch_add(1, Ordering::Relaxed);
    }

    /// An entry's text, from this run or the pack; a pack entry whose MAC
    /// does not match is a miss.
    fn load(&self, key: u128) -> Option<String> {
        if let Some(text) = self.touched.lock().ok()?.get(&key) {
            return Some(text.clone());
        }
        let stored = *self.index.get(&key)?;
        let bytes = self.pack.get(stored.start..stored.start + stored.len)?;
        if self.mac(key, bytes) != stored.mac {
            self.reject();
            return None;
        }
        let Ok(text) = std::str::from_utf8(bytes) else {
            self.reject();
            return None;
        };
        let text = text.to_owned();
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

    /// Decodes an entry for `input`, accepting only files that `included`
    /// covers; an entry that does not decode is dropped from this run.
    fn decode(
        &self,
        key: u128,
        text: &str,
        input: &Input,
        included: &HashSet<PathBuf>,
    ) -> Option<Vec<FileReport>> {
        let decoded = crate::report::cache::decode(text, &input.path, &input.bytes, &|path| {
            std::fs::canonicalize(path)
                .ok()
                .filter(|canonical| included.contains(canonical))
                .and_then(|canonical| read_regular(&canonical, 1 << 30).ok())
        });
        if decoded.is_none() {
            self.reject();
            if let Ok(mut touched) = self.touched.lock() {
                touched.remove(&key);
                // The entry is rewritten by this run's check.
                self.added.fetch_add(1, Ordering::Relaxed);
            }
        }
        decoded
    }

    pub fn get(&self, key: u128, input: &Input, settings: &Settings) -> Option<Vec<FileReport>> {
        let included = self.keyed(input, settings).included;
        let found = self
            .load(key)
            .and_then(|text| self.decode(key, &text, input, &included));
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
        let mut hasher = KeyedHash::new(&self.secret, b"program");
        hasher.part(program.name.as_bytes());
        hasher.part(format!("{:?}", program.host).as_bytes());
        let mut included = HashSet::new();
        for input in &program.inputs {
            let keyed = self.keyed(input, settings);
            hasher.part(&keyed.key.to_le_bytes());
            included.extend(keyed.included);
            if let Ok(canonical) = std::fs::canonicalize(&input.path) {
                included.insert(canonical);
            }
        }
        let key = hasher.finish();
        if let Some(first) = program.inputs.first() {
            if let Some(mut reports) = self
                .load(key)
                .and_then(|text| self.decode(key, &text, first, &included))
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
    /// older ones (whose MAC still matches) while the pack stays under its
    /// size limit. A cache that cannot be written is skipped silently
    /// (results do not depend on it). Says once on stderr when the cache was
    /// ignored in part or whole.
    pub fn finish(&self) {
        self.warn();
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
            out.extend_from_slice(&self.mac(key, text).to_le_bytes());
            out.extend_from_slice(text);
        };
        let mut keys: Vec<&u128> = touched.keys().collect();
        keys.sort();
        for key in keys {
            push(&mut out, *key, touched[key].as_bytes());
        }
        let mut older: Vec<(&u128, &Stored)> = self
            .index
            .iter()
            .filter(|(key, _)| !touched.contains_key(key))
            .collect();
        older.sort_by_key(|(key, _)| **key);
        for (key, stored) in older {
            if out.len() + stored.len + ENTRY_HEADER > PACK_LIMIT {
                break;
            }
            let text = &self.pack[stored.start..stored.start + stored.len];
            if self.mac(*key, text) == stored.mac {
                push(&mut out, *key, text);
            }
        }
        let _ = write_pack(&self.location, &out);
    }

    fn warn(&self) {
        let ignored = self.ignored.lock().ok().and_then(|mut i| i.take());
        if let Some(why) = ignored {
            eprintln!("glint: warning: {why}; checking without it");
        }
        let rejected = self.rejected.swap(0, Ordering::Relaxed);
        if rejected > 0 {
            eprintln!(
                "glint: warning: ignored {rejected} cache entr{} in `{}` that failed validation; the files were checked again",
                if rejected == 1 { "y" } else { "ies" },
                crate::report::escape_controls(&self.location.dir.display().to_string())
            );
        }
    }

    /// Checks a file through the cache.
    pub fn check(&self, input: &Input, settings: &Settings) -> Vec<FileReport> {
        let key = self.key(input, settings);
        if let Some(reports) = self.get(key, input, settings) {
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

/// The entries of a pack: key → where its text is, and its MAC.
fn read_index(pack: &[u8]) -> HashMap<u128, Stored> {
    let mut index = HashMap::new();
    let Some(mut rest) = pack.strip_prefix(MAGIC) else {
        return index;
    };
    let mut at = MAGIC.len();
    while rest.len() >= ENTRY_HEADER {
        let key = u128::from_le_bytes(rest[..16].try_into().expect("16 bytes"));
        let len = u32::from_le_bytes(rest[16..20].try_into().expect("4 bytes")) as usize;
        let mac = u128::from_le_bytes(rest[20..36].try_into().expect("16 bytes"));
        if rest.len() < ENTRY_HEADER + len {
            break;
        }
        index.insert(
            key,
            Stored {
                start: at + ENTRY_HEADER,
                len,
                mac,
            },
        );
        rest = &rest[ENTRY_HEADER + len..];
        at += ENTRY_HEADER + len;
    }
    index
}

/// Replaces the pack: a temporary file in its folder (made with `O_EXCL`),
/// synced, then renamed over the old pack.
fn write_pack(location: &Location, bytes: &[u8]) -> std::io::Result<()> {
    use std::io::Write;
    use std::os::unix::fs::DirBuilderExt;
    std::fs::DirBuilder::new()
        .recursive(true)
        .mode(if location.user_level { 0o700 } else { 0o777 })
        .create(&location.dir)?;
    // The cache's own folders, not links to somewhere else to write into.
    for folder in [&location.top, &location.dir] {
        if std::fs::symlink_metadata(folder)?.file_type().is_symlink() {
            return Err(std::io::Error::other("a cache folder is a symbolic link"));
        }
    }
    let mut temporary = tempfile::Builder::new()
        .prefix(".pack.")
        .suffix(".tmp")
        .tempfile_in(&location.dir)?;
    temporary.write_all(bytes)?;
    temporary.as_file().sync_all()?;
    temporary
        .persist(location.dir.join("pack"))
        .map_err(|e| e.error)?;
    Ok(())
}

/// What `glint cache info` shows.
pub struct Info {
    pub location: Location,
    pub pack_bytes: Option<u64>,
    pub entries: usize,
    pub valid: usize,
    pub problem: Option<String>,
}

/// The cache of the project rooted at `root`, examined.
pub fn info(root: &Path) -> Info {
    let location = locate(root);
    let pack_path = location.dir.join("pack");
    let mut result = Info {
        location,
        pack_bytes: None,
        entries: 0,
        valid: 0,
        problem: None,
    };
    match read_regular(&pack_path, PACK_LIMIT) {
        Ok(bytes) => {
            result.pack_bytes = Some(bytes.len() as u64);
            if !bytes.starts_with(MAGIC) {
                result.problem = Some("the pack is not one this glint reads".into());
            }
            let index = read_index(&bytes);
            let secret = secret();
            let mac = |key: u128, text: &[u8]| {
                let mut hasher = KeyedHash::new(&secret, b"entry");
                hasher.part(&key.to_le_bytes());
                hasher.part(text);
                hasher.finish()
            };
            result.entries = index.len();
            result.valid = index
                .iter()
                .filter(|(key, s)| mac(**key, &bytes[s.start..s.start + s.len]) == s.mac)
                .count();
        }
        Err(Unreadable::Missing) => {}
        Err(Unreadable::Refused(why)) => {
            result.problem = Some(format!("the pack is ignored: {why}"))
        }
    }
    result
}

/// Removes the project's cache (the project folder's and the user-level
/// one that stands for it). Returns the folders removed.
pub fn clean(root: &Path) -> std::io::Result<Vec<PathBuf>> {
    let mut removed = Vec::new();
    let mut tops = vec![root.join(DIRECTORY)];
    let location = locate(root);
    if location.user_level {
        tops.push(location.top);
    }
    for top in tops {
        // Only a folder is glint's: a file or link of that name is left alone
        // (and a link is never followed).
        match std::fs::symlink_metadata(&top) {
            Ok(m) if m.is_dir() => std::fs::remove_dir_all(&top)?,
            _ => continue,
        }
        removed.push(top);
    }
    Ok(removed)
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

/// Hashes every file `input` includes into `hasher`; their canonical paths.
fn hash_included(input: &Input, settings: &Settings, hasher: &mut KeyedHash) -> HashSet<PathBuf> {
    let mut roots = vec![input.directory.clone()];
    roots.extend(settings.include_roots.iter().cloned());
    let mut seen = HashSet::new();
    hash_includes(
        &String::from_utf8_lossy(&input.bytes),
        &input.directory,
        &roots,
        &mut seen,
        hasher,
    );
    seen.iter()
        .filter_map(|p| std::fs::canonicalize(p).ok())
        .collect()
}

/// The canonical paths of the files `input` includes, found as a cache key
/// finds them, for runs without a cache.
pub fn included_files(input: &Input, settings: &Settings) -> HashSet<PathBuf> {
    hash_included(input, settings, &mut KeyedHash::new(&[0; 16], b"file"))
}

/// Hashes the bytes of every file `text` includes, recursively, in order.
fn hash_includes(
    text: &str,
    directory: &Path,
    roots: &[PathBuf],
    seen: &mut HashSet<PathBuf>,
    hasher: &mut KeyedHash,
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
                hasher.part(b"missing");
                hasher.part(name.as_bytes());
            }
            Some(target) => {
                hasher.part(b"found");
                hasher.part(target.as_os_str().as_encoded_bytes());
                if !seen.insert(target.clone()) {
                    continue;
                }
                // Included files may be links: the file they name is read.
                let read = std::fs::canonicalize(&target)
                    .map_err(|_| Unreadable::Missing)
                    .and_then(|real| read_regular(&real, 1 << 30));
                match read {
                    Ok(bytes) => {
                        hasher.part(b"bytes");
                        hasher.part(&bytes);
                        let parent = target.parent().unwrap_or(Path::new(".")).to_path_buf();
                        hash_includes(
                            &String::from_utf8_lossy(&bytes),
                            &parent,
                            roots,
                            seen,
                            hasher,
                        );
                    }
                    // Unreadable now: a result from it is never kept.
                    Err(_) => hasher.part(&std::process::id().to_le_bytes()),
                }
            }
        }
    }
}
