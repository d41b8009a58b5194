//! The progress bar of a long `check` (indicatif, on stderr): shown for more
//! than [`MANY_FILES`] files at once, or after [`SLOW`] for fewer; only for
//! the human format and only when stderr is a terminal, so that machine
//! formats, pipes, files and CI logs never get it.

use std::sync::mpsc;
use std::time::Duration;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::Format;

/// More files than this: the bar shows from the start.
pub const MANY_FILES: usize = 500;
/// A run still going after this shows the bar.
pub const SLOW: Duration = Duration::from_secs(1);

/// Whether a run may draw a bar at all.
pub fn allowed(format: Format, stderr_is_terminal: bool) -> bool {
    format == Format::Human && stderr_is_terminal
}

pub struct Progress {
    bar: Option<ProgressBar>,
    finished: Option<mpsc::Sender<()>>,
    reveal: Option<std::thread::JoinHandle<()>>,
}

impl Progress {
    /// A bar over `total` files, hidden unless `allowed`.
    pub fn start(total: usize, allowed: bool) -> Progress {
        if !allowed || total == 0 {
            return Progress {
                bar: None,
                finished: None,
                reveal: None,
            };
        }
        let bar = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::hidden());
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} shaders {elapsed}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        if total > MANY_FILES {
            bar.set_draw_target(ProgressDrawTarget::stderr());
            return Progress {
                bar: Some(bar),
                finished: None,
                reveal: None,
            };
        }
        // Shown after `SLOW` unless the run ends first.
        let (finished, until) = mpsc::channel::<()>();
        let shown = bar.clone();
        let reveal = std::thread::spawn(move || {
            if let Err(mpsc::RecvTimeoutError::Timeout) = until.recv_timeout(SLOW) {
                shown.set_draw_target(ProgressDrawTarget::stderr());
            }
        });
        Progress {
            bar: Some(bar),
            finished: Some(finished),
            reveal: Some(reveal),
        }
    }

    /// One file done.
    pub fn advance(&self) {
        if let Some(bar) = &self.bar {
            bar.inc(1);
        }
    }

    /// Removes the bar before the results are printed.
    pub fn finish(mut self) {
        drop(self.finished.take());
        if let Some(reveal) = self.reveal.take() {
            let _ = reveal.join();
        }
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_human_format_on_a_terminal_draws() {
        assert!(allowed(Format::Human, true));
        for format in [Format::Short, Format::Json, Format::Sarif, Format::Github] {
            assert!(!allowed(format, true));
        }
        assert!(!allowed(Format::Human, false));
    }
}
