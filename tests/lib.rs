//! Cross-crate validation tests of the gyrostab workspace.
//!
//! The tests themselves live in `tests/*.rs` beside this file; each checks a
//! layer against another layer or against an independent result.
//!
//! The end-to-end tests of the `gyrostab` command, in `tests/cli/`, run the
//! built binary. Cargo gives a binary's path only to the integration tests
//! of the package that builds it, so they are declared as `gyrostab-cli`'s
//! tests (`cargo test -p gyrostab-cli`), though they live here.
