//! A progress bar on standard error for runs that take a while, drawn only
//! when standard output is a terminal (a person is watching): piped or
//! redirected output, and tests, see nothing of it.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// A bar of `total` steps labelled `message`, hidden unless standard
/// output is a terminal.
pub fn bar(total: u64, message: &'static str) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(Some(total), target(std::io::stdout().is_terminal()));
    if let Ok(style) = ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} ({elapsed})") {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(message);
    bar
}

/// A bar of `total` evaluations with the time left (ETA), for the design
/// study; hidden unless standard output is a terminal. Its message says
/// which stage runs.
pub fn bar_with_eta(total: u64, message: &'static str) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(Some(total), target(std::io::stdout().is_terminal()));
    if let Ok(style) =
        ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} ({elapsed}, ETA {eta})")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(message);
    bar
}

fn target(visible: bool) -> ProgressDrawTarget {
    if visible {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_a_terminal_gets_a_bar() {
        assert!(target(false).is_hidden());
        // Tests run with captured output: no bar.
        let bar = bar(3, "test");
        bar.inc(3);
        assert!(bar.is_hidden() || std::io::stdout().is_terminal());
        assert_eq!(bar.position(), 3);
    }
}
