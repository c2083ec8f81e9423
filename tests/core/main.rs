//! Unit and property tests of the control core, with no server: the classic solver, the
//! general problem, the time field, the other criteria, the jerk-limited model and the
//! closed-loop simulation. One binary, one module per model or job.

mod axes;
mod compare;
mod crane;
mod field;
mod general;
mod jerk;
mod oscillator;
mod simulate;
mod solver;

use proptest::test_runner::{Config, FileFailurePersistence};

/// `cases` random cases, and the failures proptest has recorded replayed first. They are
/// kept beside each module (`general.rs` has `general.proptest-regressions`): proptest's
/// default would look for them in a `tests/proptest-regressions/` folder, since this
/// folder has a `main.rs`.
fn persisted(cases: u32) -> Config {
    Config {
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource(
            "proptest-regressions",
        ))),
        ..Config::with_cases(cases)
    }
}
