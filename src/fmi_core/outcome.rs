//! Typed call outcomes (generic: the same five statuses exist in FMI 2.0 and 3.0).
//!
//! A call of the core returns [`Outcome`] = `Result<Done, Failure>`: `Ok(Done::Ok)` or
//! `Ok(Done::Warning)` when it did what was asked, `Err(Failure::Discard | Error | Fatal)`
//! when it did not. The only way to obtain a [`Failure`] is to log its reason
//! (`Instance::error`, `Instance::discard`), and a [`Failure`] can only travel in the
//! `Err` arm, so "an error that returns OK" cannot be written; `?` propagates failures.
//! [`Status`] is the flat form for the logger and the ABI (`fmi2Status`).
#![forbid(unsafe_code)]

use std::cmp::Ordering;

/// The call did what was asked (`fmi2OK`, `fmi2Warning`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Done {
    Ok,
    /// Done, and a logged message deserves the user's attention.
    Warning,
}

/// The call did not do what was asked (`fmi2Discard`, `fmi2Error`, `fmi2Fatal`). Created
/// only together with its logged reason.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Failure {
    /// The model could not complete the request (a step stopped at a barrier).
    Discard,
    /// The request was refused; the instance moves to state Error.
    Error,
    /// The instance is unusable (never produced: no state is shared between instances).
    Fatal,
}

/// The outcome of one call.
pub type Outcome<T = Done> = Result<T, Failure>;

impl Done {
    /// The worse of two successes.
    #[inline]
    pub fn worst(self, other: Done) -> Done {
        self.max(other)
    }
}

/// The flat status, ordered as in the standard: `Ok < Warning < Discard < Error < Fatal`.
/// (`fmi2Pending` is not a status of this FMU: it has no asynchronous steps.)
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

impl Status {
    /// Every status, best first.
    pub const ALL: [Status; 5] = [
        Status::Ok,
        Status::Warning,
        Status::Discard,
        Status::Error,
        Status::Fatal,
    ];

    /// The worse of two statuses.
    #[inline]
    pub fn worst(self, other: Status) -> Status {
        self.max(other)
    }

    /// The flat status of an outcome (whatever it carries besides).
    #[inline]
    pub fn of<T>(o: &Outcome<T>) -> Status {
        match o {
            Ok(_) => Status::Ok,
            Err(f) => Status::from(*f),
        }
    }
}

impl From<Done> for Status {
    #[inline]
    fn from(d: Done) -> Status {
        match d {
            Done::Ok => Status::Ok,
            Done::Warning => Status::Warning,
        }
    }
}

impl From<Failure> for Status {
    #[inline]
    fn from(f: Failure) -> Status {
        match f {
            Failure::Discard => Status::Discard,
            Failure::Error => Status::Error,
            Failure::Fatal => Status::Fatal,
        }
    }
}

impl From<Outcome> for Status {
    #[inline]
    fn from(o: Outcome) -> Status {
        match o {
            Ok(d) => d.into(),
            Err(f) => f.into(),
        }
    }
}

// Comparisons of an outcome with a flat status (`outcome == Status::Ok`, `<= Warning`):
// the tests and the bad-input matrix read best that way.
impl PartialEq<Status> for Outcome {
    fn eq(&self, other: &Status) -> bool {
        Status::from(*self) == *other
    }
}

impl PartialOrd<Status> for Outcome {
    fn partial_cmp(&self, other: &Status) -> Option<Ordering> {
        Some(Status::from(*self).cmp(other))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn status_order_is_the_standards() {
        // regression (issue 15, defect 2): Fatal is the worst status of all
        for s in Status::ALL {
            assert_eq!(Status::Fatal.worst(s), Status::Fatal, "{s:?}");
            assert_eq!(s.worst(Status::Ok), s);
        }
        for w in Status::ALL.windows(2) {
            assert!(w[0] < w[1], "{:?} < {:?}", w[0], w[1]);
        }
        assert_eq!(Done::Ok.worst(Done::Warning), Done::Warning);
    }

    #[test]
    fn outcomes_flatten() {
        assert_eq!(
            Status::from(Ok::<Done, Failure>(Done::Warning)),
            Status::Warning
        );
        assert_eq!(
            Status::from(Err::<Done, Failure>(Failure::Discard)),
            Status::Discard
        );
        let e: Outcome = Err(Failure::Error);
        assert!(e == Status::Error && e > Status::Warning);
        assert_eq!(Status::of(&Ok::<u8, Failure>(3)), Status::Ok);
    }
}
