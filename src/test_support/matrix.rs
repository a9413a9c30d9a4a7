//! The case counter of the bad-input matrix (tests/bad_input/, both FMI faces): cases per
//! function, failures collected and reported together at the end, and a total per face.

use std::collections::BTreeMap;
use std::fmt;
use std::sync::Mutex;

/// Per face: the classes finished so far and their cases.
static TALLY: Mutex<BTreeMap<String, (usize, usize)>> = Mutex::new(BTreeMap::new());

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
        self.print(title);
        self.check();
    }

    /// [`Matrix::finish`] of one of the `classes` classes of `face` ("FMI 2.0"): the class
    /// that finishes last also prints the face's total.
    pub fn finish_face(self, face: &str, classes: usize, title: &str) {
        self.print(&format!("{face}: {title}"));
        let cases: usize = self.counts.values().sum();
        let (done, total) = {
            let mut t = TALLY.lock().unwrap_or_else(|e| e.into_inner());
            let e = t.entry(face.to_owned()).or_default();
            *e = (e.0 + 1, e.1 + cases);
            *e
        };
        if done == classes {
            println!("\n{face}, all {classes} classes: {total} cases");
        }
        self.check();
    }

    fn print(&self, title: &str) {
        let total: usize = self.counts.values().sum();
        println!("\n{title}: {total} cases");
        for (f, n) in &self.counts {
            println!("  {f:<38} {n:>6}");
        }
        for f in &self.failures {
            println!("FAILED {f}");
        }
    }

    fn check(self) {
        let total: usize = self.counts.values().sum();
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
