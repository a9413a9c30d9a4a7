//! Communication time without drift: `time = anchor + k * h` while the step size stays the
//! same, re-anchored when it changes (checklist pitfall 10, importers.md surprise 2).
#![forbid(unsafe_code)]

use serde::{Deserialize, Serialize};

/// The instance's communication time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Clock {
    anchor: f64,
    step: f64,
    count: u64,
}

/// Two step sizes closer than this (relative) count as the same step, so a master whose
/// `h` jitters in the last bits (fmpy sends 0.10000000000000003 and 0.09999999999999998)
/// does not re-anchor every step.
const SAME_STEP_REL: f64 = 1e-12;

impl Clock {
    pub fn new(start: f64) -> Clock {
        Clock {
            anchor: start,
            step: 0.0,
            count: 0,
        }
    }

    /// The current communication time.
    #[inline]
    pub fn now(&self) -> f64 {
        if self.count == 0 {
            self.anchor
        } else {
            self.anchor + self.count as f64 * self.step
        }
    }

    /// Advances by one communication step `h` (> 0, finite).
    #[inline]
    pub fn advance(&mut self, h: f64) {
        if self.count > 0 && (h - self.step).abs() <= SAME_STEP_REL * self.step {
            self.count += 1;
        } else {
            self.anchor = self.now();
            self.step = h;
            self.count = 1;
        }
    }

    /// Whether the fields are plausible (used on decoded snapshots).
    pub fn is_valid(&self) -> bool {
        self.anchor.is_finite()
            && self.step.is_finite()
            && self.step >= 0.0
            && (self.count == 0 || self.step > 0.0)
            && self.now().is_finite()
    }
}

/// How far `currentCommunicationPoint` may be from the FMU's time, and `tc + h` beyond the
/// stop time, for a step `h` at time `t`: relative 1e-9 plus absolute 1e-12 of the step,
/// with a floor of 1e-9 * max(1, |t|) for the master's accumulated rounding; never more than
/// a quarter step (so a skipped or repeated step is always caught) and never less than a few
/// ulps of `t`.
pub fn time_tolerance(t: f64, h: f64) -> f64 {
    let tol = (1e-9 * h + 1e-12).max(1e-9 * t.abs().max(1.0));
    tol.min(0.25 * h).max(4.0 * f64::EPSILON * t.abs())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_million_steps_do_not_drift() {
        let mut c = Clock::new(0.0);
        let mut naive = 0.0_f64;
        for _ in 0..1_000_000 {
            c.advance(1e-4);
            naive += 1e-4;
        }
        assert!((c.now() - 100.0).abs() < 1e-9, "clock {}", c.now());
        // The naive sum is what we avoid (informative: it drifts by ~1e-9..1e-8).
        eprintln!("naive sum error: {:e}", naive - 100.0);
    }

    #[test]
    fn jitter_in_h_keeps_the_anchor() {
        let mut c = Clock::new(1.0);
        for k in 0..1000 {
            let h = if k % 2 == 0 {
                0.10000000000000003
            } else {
                0.09999999999999998
            };
            c.advance(h);
        }
        assert!((c.now() - 101.0).abs() < 1e-9, "{}", c.now());
        assert_eq!(c.count, 1000);
    }

    #[test]
    fn reanchors_when_h_changes() {
        let mut c = Clock::new(0.0);
        for _ in 0..10 {
            c.advance(0.1);
        }
        for _ in 0..4 {
            c.advance(0.25);
        }
        assert!((c.now() - 2.0).abs() < 1e-12);
        assert_eq!(c.count, 4);
        c.advance(0.05);
        assert!((c.now() - 2.05).abs() < 1e-12);
    }

    #[test]
    fn start_time_is_kept() {
        let c = Clock::new(-3.5);
        assert_eq!(c.now(), -3.5);
        assert!(c.is_valid());
        let bad = Clock {
            anchor: 0.0,
            step: f64::NAN,
            count: 2,
        };
        assert!(!bad.is_valid());
    }

    #[test]
    fn tolerance_catches_a_whole_step_and_accepts_rounding() {
        for &(t, h) in &[
            (0.0, 1e-4),
            (100.0, 1e-4),
            (1e6, 1e-2),
            (0.0, 1e-12),
            (5.0, 10.0),
        ] {
            let tol = time_tolerance(t, h);
            assert!(tol < 0.5 * h, "t={t} h={h} tol={tol}");
            assert!(tol > 0.0);
        }
        // rounding of a master at t = 100 with h = 1e-4 is accepted
        assert!(time_tolerance(100.0, 1e-4) >= 1e-7);
        // a relative 1e-5 epsilon (Reference FMUs) would swallow a whole step at t=1e3, h=1e-2:
        assert!(time_tolerance(1e3, 1e-2) < 1e-2 / 4.0 + 1e-18);
    }
}
