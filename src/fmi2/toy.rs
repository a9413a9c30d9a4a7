//! The toy model of `tests/common/toy.rs`, compiled into the unit tests.
#![allow(dead_code)]
use crate as servo_fmu;
include!("../../tests/common/toy.rs");
