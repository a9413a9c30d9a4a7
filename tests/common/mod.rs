//! The integration tests use the library's one test harness (feature `test-support`,
//! switched on by the dev-dependency on this crate).
#![allow(unused_imports)]

pub use servo_fmu::test_support::*;
