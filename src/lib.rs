//! servo_fmu: the FMI layer. It serves the models of the `servo-model` crate (which knows
//! nothing of FMI) as FMI 2.0 and FMI 3.0 FMUs, Co-Simulation and Model Exchange, over the
//! C ABI: this crate is the `cdylib` every archive ships.
//!
//! - [`fmi_core`]: the generic core: one instance (state machine, time keeping,
//!   settability, stepping, FMU states, logging, argument checks, the array view) over any
//!   model of the model layer.
//! - [`operations`]: the one operation table (the `Function` enum, and per FMI version the
//!   C names and the states in which each operation is legal).
//! - [`fmi2`] and [`fmi3`]: the two faces: each its C types, state machines, face policy
//!   ([`fmi_core::face::Face`]) and exported functions, over the core.
//!
//! The `unsafe` code of the crate is in the exported functions of the faces, the raw-pointer
//! helpers of the core and the call of the importer's C logger; each block has a
//! `// SAFETY:` comment.
#![deny(unsafe_code)]
// model.md equation numbers such as [M7] are citations, not links
#![allow(rustdoc::broken_intra_doc_links)]

#[allow(unsafe_code)]
pub mod component;
#[allow(unsafe_code)]
pub mod fmi2;
#[allow(unsafe_code)]
pub mod fmi3;
pub mod fmi_core;
pub mod operations;

/// The test harness (feature `test-support`): a toy model, the recording C logger,
/// instantiation helpers and a safe `Fmu` wrapper; never part of a shipped FMU.
#[cfg(any(test, feature = "test-support"))]
#[allow(unsafe_code)]
pub mod test_support;
