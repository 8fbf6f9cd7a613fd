//! What the end-to-end test files share: running the built `gyrostab`
//! binary in a folder and reading its output, and the folder's files.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

/// The binary under test (Cargo builds it for this package's tests).
pub fn gyrostab() -> Command {
    Command::new(env!("CARGO_BIN_EXE_gyrostab"))
}

/// Runs `gyrostab args…` in `directory`.
pub fn run_in(directory: &Path, args: &[&str]) -> Output {
    gyrostab()
        .args(args)
        .current_dir(directory)
        .output()
        .expect("the binary runs")
}

/// The one JSON document on standard output of a successful run.
pub fn stdout_json(output: &Output) -> Value {
    assert!(
        output.status.success(),
        "exit {:?}, stderr: {}",
        output.status.code(),
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("standard output is one JSON document")
}

/// Standard error, as text.
pub fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// Writes `text` to the file `name` in `directory`; its path.
pub fn write(directory: &Path, name: &str, text: &str) -> PathBuf {
    let path = directory.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// The names in `directory`, sorted (none if it does not exist).
pub fn entries(directory: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(directory)
        .map(|entries| {
            entries
                .map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}
