//! Running another program with a deadline: a child process that does not
//! finish in time is killed, and the caller gets [`ProcessError::Timeout`].

use std::io::Read;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// What a finished child left behind.
#[derive(Debug)]
pub struct Finished {
    /// The exit code; `None` when a signal ended the child.
    pub code: Option<i32>,
    pub stdout: String,
    pub stderr: String,
    pub elapsed: Duration,
}

#[derive(Debug, thiserror::Error)]
pub enum ProcessError {
    #[error("cannot run `{program}`: {source}")]
    Spawn {
        program: String,
        source: std::io::Error,
    },
    #[error("`{program}` did not finish within {} s and was killed", timeout.as_secs_f64())]
    Timeout { program: String, timeout: Duration },
}

/// Kills the child's process group (the child leads it), or the child alone
/// where there are no process groups.
fn kill_group(child: &mut std::process::Child) {
    #[cfg(unix)]
    {
        if let Ok(group) = i32::try_from(child.id()) {
            // SAFETY: kill(2) with a negative pid signals that process group; it
            // touches no memory of ours.
            unsafe {
                libc::kill(-group, libc::SIGKILL);
            }
            return;
        }
    }
    let _ = child.kill();
}

/// A private folder for one oracle call: mode 0700, a name nobody can
/// predict (so no other user can plant or read files in it), removed when
/// dropped.
pub fn private_dir() -> std::io::Result<tempfile::TempDir> {
    use std::os::unix::fs::PermissionsExt;
    tempfile::Builder::new()
        .prefix("glint-oracle-")
        .permissions(std::fs::Permissions::from_mode(0o700))
        .tempdir()
}

/// Runs `command` with stdin closed, collecting its output, and kills it when
/// it outlives `timeout`. Unless the caller chose one, its working directory
/// is a fresh [`private_dir`], removed afterwards: whatever a tool writes
/// beside itself (glslang's `frag.spv`) never lands in the user's folder.
/// Paths in its arguments must therefore be absolute.
pub fn run_with_timeout(
    command: &mut Command,
    timeout: Duration,
) -> Result<Finished, ProcessError> {
    let program = command.get_program().to_string_lossy().into_owned();
    let _scratch = match command.get_current_dir() {
        Some(_) => None,
        None => {
            let dir = private_dir().map_err(|source| ProcessError::Spawn {
                program: program.clone(),
                source,
            })?;
            command.current_dir(dir.path());
            Some(dir)
        }
    };
    let start = Instant::now();
    // Its own process group, so that a timeout kills whatever it started too.
    #[cfg(unix)]
    std::os::unix::process::CommandExt::process_group(&mut *command, 0);
    let mut child = command
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|source| ProcessError::Spawn {
            program: program.clone(),
            source,
        })?;
    // Pipes are drained on their own threads, so a chatty child never blocks on a full pipe.
    let drain = |pipe: Option<Box<dyn Read + Send>>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            if let Some(mut pipe) = pipe {
                let _ = pipe.read_to_end(&mut bytes);
            }
            String::from_utf8_lossy(&bytes).into_owned()
        })
    };
    let stdout = drain(
        child
            .stdout
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    );
    let stderr = drain(
        child
            .stderr
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    );
    let mut pause = Duration::from_millis(1);
    let status = loop {
        match child.try_wait() {
            Ok(Some(status)) => break Some(status),
            Ok(None) if start.elapsed() >= timeout => {
                kill_group(&mut child);
                let _ = child.wait();
                break None;
            }
            Ok(None) => {
                std::thread::sleep(pause);
                pause = (pause * 2).min(Duration::from_millis(20));
            }
            Err(_) => {
                let _ = child.kill();
                break child.wait().ok();
            }
        }
    };
    let Some(status) = status else {
        // A killed child's grandchildren may hold the pipes open: do not wait for them.
        return Err(ProcessError::Timeout { program, timeout });
    };
    let stdout = stdout.join().unwrap_or_default();
    let stderr = stderr.join().unwrap_or_default();
    Ok(Finished {
        code: status.code(),
        stdout,
        stderr,
        elapsed: start.elapsed(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_child_that_outlives_its_timeout_is_killed() {
        let start = Instant::now();
        let result = run_with_timeout(Command::new("sleep").arg("30"), Duration::from_millis(200));
        assert!(matches!(result, Err(ProcessError::Timeout { .. })));
        assert!(start.elapsed() < Duration::from_secs(5));
    }

    #[test]
    fn output_and_exit_code_are_collected() {
        let finished = run_with_timeout(
            Command::new("sh").args(["-c", "echo out; echo err >&2; exit 3"]),
            Duration::from_secs(10),
        )
        .unwrap();
        assert_eq!(finished.code, Some(3));
        assert_eq!(finished.stdout, "out\n");
        assert_eq!(finished.stderr, "err\n");
    }

    #[test]
    fn a_timeout_kills_the_grandchildren_too() {
        let dir = tempfile::tempdir().unwrap();
        let marker = dir.path().join("pid");
        let script = format!("sleep 30 & echo $! > {}; wait", marker.display());
        let result = run_with_timeout(
            Command::new("sh").args(["-c", &script]),
            Duration::from_millis(300),
        );
        assert!(matches!(result, Err(ProcessError::Timeout { .. })));
        let pid: i32 = std::fs::read_to_string(&marker)
            .unwrap()
            .trim()
            .parse()
            .unwrap();
        // The grandchild is gone (or a zombie of init) shortly after.
        std::thread::sleep(Duration::from_millis(200));
        let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
        let alive = status
            .lines()
            .find(|l| l.starts_with("State:"))
            .is_some_and(|l| !l.contains('Z'));
        assert!(!alive, "the grandchild {pid} outlived the timeout");
    }
}
