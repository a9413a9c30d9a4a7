//! The case counter of the bad-input matrices (tests/reliability_matrix.rs for FMI 2.0,
//! tests/reliability_matrix3.rs for FMI 3.0): cases per function, failures collected and
//! reported together at the end.

use std::collections::BTreeMap;
use std::fmt;

/// Counts cases per function and collects failures.
#[derive(Default)]
pub struct Matrix {
    counts: BTreeMap<String, usize>,
    failures: Vec<String>,
}

impl Matrix {
    /// One case of function `func`: `r` is its outcome (`Err`: what went wrong).
    pub fn case(&mut self, func: &str, label: impl fmt::Display, r: Result<(), String>) {
        *self.counts.entry(func.to_owned()).or_default() += 1;
        if let Err(e) = r {
            self.failures.push(format!("{func} [{label}]: {e}"));
        }
    }

    /// Prints the cases per function (and every failure), then fails if any case failed.
    pub fn finish(self, title: &str) {
        let total: usize = self.counts.values().sum();
        println!("\n{title}: {total} cases");
        for (f, n) in &self.counts {
            println!("  {f:<38} {n:>6}");
        }
        for f in &self.failures {
            println!("FAILED {f}");
        }
        assert!(
            self.failures.is_empty(),
            "{} of {total} cases failed:\n{}",
            self.failures.len(),
            self.failures[..self.failures.len().min(80)].join("\n")
        );
    }
}

/// `Ok` if `ok`, else the message.
pub fn ensure(ok: bool, msg: impl FnOnce() -> String) -> Result<(), String> {
    if ok {
        Ok(())
    } else {
        Err(msg())
    }
}
