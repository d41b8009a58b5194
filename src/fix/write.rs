//! Writing a file that the user owns (a fixed or migrated shader, an output
//! named on the command line) so that no byte and no link is lost:
//!
//! - a symbolic link is resolved and its target written; the link stays;
//! - a file with several hard links is refused (a rename would give this
//!   name a new inode and leave the other names with the old text); with
//!   `--force` it is written in place through its inode, after a copy of the
//!   old contents is made beside it and synced, and that copy is removed once
//!   the new contents are synced;
//! - a read-only file is refused unless `--force`, as an editor would;
//! - otherwise the new contents go to a temporary sibling,
//!   `.glint-fix-<pid>-<random>.tmp` (made with `O_EXCL`, mode 0600), which
//!   is synced, given the file's permissions, renamed over the file, with
//!   the folder synced before and after the rename. Temporaries that a killed run left (its process is gone)
//!   are removed the next time glint writes into that folder.

use std::collections::HashSet;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The prefix of every temporary file glint makes beside a user's file.
pub const TEMPORARY_PREFIX: &str = ".glint-fix-";
const TEMPORARY_SUFFIX: &str = ".tmp";
/// The old contents of a file being written in place (`--force` on a file
/// with hard links); left only when that write was interrupted.
const BACKUP_SUFFIX: &str = ".bak";

#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    /// Writing would lose something (a link, a read-only mark); nothing was written.
    #[error("{0}")]
    Refused(String),
    #[error("{0}")]
    Io(#[from] std::io::Error),
}

/// What may be overridden with `--force`.
#[derive(Debug, Clone, Copy, Default)]
pub struct WriteOptions {
    pub force: bool,
}

/// Where a write to `path` would go and how, or why it is refused. Nothing
/// is written: `migrate` asks this of every file of a program before it
/// writes any of them.
pub fn plan(path: &Path, options: WriteOptions) -> Result<Plan, WriteError> {
    use std::os::unix::fs::MetadataExt;
    let link = std::fs::symlink_metadata(path)?;
    let target = if link.file_type().is_symlink() {
        std::fs::canonicalize(path).map_err(|e| {
            WriteError::Refused(format!(
                "it is a symbolic link whose target cannot be resolved ({e})"
            ))
        })?
    } else {
        path.to_path_buf()
    };
    let metadata = std::fs::metadata(&target)?;
    if !metadata.is_file() {
        return Err(WriteError::Refused("it is not a regular file".into()));
    }
    if metadata.permissions().readonly() && !options.force {
        return Err(WriteError::Refused(
            "it is read-only; pass `--force` to write it anyway".into(),
        ));
    }
    let links = metadata.nlink();
    if links > 1 && !options.force {
        return Err(WriteError::Refused(format!(
            "it has {links} hard links, which a rewrite would separate; pass `--force` to write it in place through all of them"
        )));
    }
    Ok(Plan {
        target,
        in_place: links > 1,
    })
}

/// How [`write_atomically`] writes a file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Plan {
    /// The file written: the path, or the file its symbolic link names.
    pub target: PathBuf,
    /// Written through its inode (it has hard links), not renamed over.
    pub in_place: bool,
}

/// Replaces `path`'s contents with `bytes` without ever leaving a partial
/// file, keeping its links and permissions (see the module documentation).
pub fn write_atomically(
    path: &Path,
    bytes: &[u8],
    options: WriteOptions,
) -> Result<(), WriteError> {
    let plan = plan(path, options)?;
    let folder = folder_of(&plan.target);
    remove_stale_temporaries(&folder);
    if plan.in_place {
        write_in_place(&plan.target, &folder, bytes)
    } else {
        replace(&plan.target, &folder, bytes)
    }
}

/// Writes a new file (an output that does not exist yet) the same way, or
/// replaces an existing one with [`write_atomically`].
pub fn write_output(path: &Path, bytes: &[u8], options: WriteOptions) -> Result<(), WriteError> {
    match std::fs::symlink_metadata(path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            let folder = folder_of(path);
            remove_stale_temporaries(&folder);
            replace(path, &folder, bytes)
        }
        _ => write_atomically(path, bytes, options),
    }
}

fn folder_of(path: &Path) -> PathBuf {
    path.parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
        .to_path_buf()
}

fn temporary(folder: &Path, suffix: &str) -> std::io::Result<tempfile::NamedTempFile> {
    tempfile::Builder::new()
        .prefix(&format!("{TEMPORARY_PREFIX}{}-", std::process::id()))
        .suffix(suffix)
        .tempfile_in(folder)
}

fn sync_folder(folder: &Path) -> std::io::Result<()> {
    std::fs::File::open(folder)?.sync_all()
}

fn replace(target: &Path, folder: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    let mut file = temporary(folder, TEMPORARY_SUFFIX)?;
    file.write_all(bytes)?;
    if let Ok(metadata) = std::fs::metadata(target) {
        std::fs::set_permissions(file.path(), metadata.permissions())?;
    }
    file.as_file().sync_all()?;
    // The temporary's entry is on disk before the rename, and the rename after.
    sync_folder(folder)?;
    file.persist(target).map_err(|e| e.error)?;
    sync_folder(folder)?;
    Ok(())
}

fn write_in_place(target: &Path, folder: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    use std::io::{Seek, SeekFrom};
    // Opened first: a file that cannot be written leaves no copy behind.
    let mut file = std::fs::OpenOptions::new().write(true).open(target)?;
    let old = std::fs::read(target)?;
    let mut backup = temporary(folder, BACKUP_SUFFIX)?;
    backup.write_all(&old)?;
    backup.as_file().sync_all()?;
    sync_folder(folder)?;
    // Keep the copy on disk if anything below fails: it is the old text.
    let (_, backup_path) = backup.keep().map_err(|e| e.error)?;
    file.set_len(0)?;
    file.seek(SeekFrom::Start(0))?;
    file.write_all(bytes)?;
    file.sync_all()?;
    std::fs::remove_file(&backup_path)?;
    sync_folder(folder)?;
    Ok(())
}

/// Removes, once per folder and run, the `.glint-fix-<pid>-….tmp` files of
/// runs whose process is gone (a kill during a write). An interrupted
/// in-place write's `.bak` copy is kept, with a warning: it may be the only
/// copy of the old text.
fn remove_stale_temporaries(folder: &Path) {
    static DONE: Mutex<Option<HashSet<PathBuf>>> = Mutex::new(None);
    if let Ok(mut done) = DONE.lock() {
        if !done
            .get_or_insert_with(HashSet::new)
            .insert(folder.to_path_buf())
        {
            return;
        }
    }
    let Ok(entries) = std::fs::read_dir(folder) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(name) = name.to_str() else { continue };
        let Some(rest) = name.strip_prefix(TEMPORARY_PREFIX) else {
            continue;
        };
        let is_file = entry.file_type().is_ok_and(|t| t.is_file());
        if !is_file {
            continue;
        }
        let Some(pid) = rest.split('-').next().and_then(|p| p.parse::<i32>().ok()) else {
            // An older glint's `.glint-fix-XXXXXX`, which names no process:
            // stale once it is an hour old.
            let old = entry
                .metadata()
                .and_then(|m| m.modified())
                .ok()
                .and_then(|t| t.elapsed().ok())
                .is_some_and(|age| age > std::time::Duration::from_secs(3600));
            if old && !rest.contains('.') {
                let _ = std::fs::remove_file(entry.path());
            }
            continue;
        };
        if process_alive(pid) {
            continue;
        }
        if name.ends_with(TEMPORARY_SUFFIX) {
            let _ = std::fs::remove_file(entry.path());
        } else if name.ends_with(BACKUP_SUFFIX) {
            eprintln!(
                "glint: warning: `{}` holds the old contents of a file that an interrupted `--force` write was rewriting in place; compare and remove it",
                crate::report::escape_controls(&entry.path().display().to_string())
            );
        }
    }
}

fn process_alive(pid: i32) -> bool {
    if pid <= 0 {
        return false;
    }
    if pid as u32 == std::process::id() {
        return true;
    }
    // SAFETY: signal 0 only checks that the process exists.
    let result = unsafe { libc::kill(pid, 0) };
    result == 0 || std::io::Error::last_os_error().raw_os_error() == Some(libc::EPERM)
}
