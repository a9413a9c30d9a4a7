//! servo-fmu: a nonlinear hydraulic servo and its adaptive RBF-NN backstepping controller
//! with time-varying barrier Lyapunov functions (model.md), as FMI 2.0 Co-Simulation FMUs.
//!
//! Layout: the physics and control core (`plant`, `controller`, `closed_loop`, `presets`,
//! `ode`) is plain safe Rust that knows nothing of FMI. `fmus` wraps the core into the four
//! FMU models, each with one variable table (`variables`). The FMI layer, `fmi2` (the
//! generic core and the FMI 2.0 face) and `fmi3` (the FMI 3.0 face over that core), is the
//! only code with `unsafe`: the C ABI, the state machines, logging and snapshots (and the
//! test support behind the feature `test-support`). `signals` holds what plant and controller exchange.
#![deny(unsafe_code)]
// model.md equation numbers such as [M7] are citations, not links
#![allow(rustdoc::broken_intra_doc_links)]

pub mod arrays;
pub mod closed_loop;
pub mod controller;
pub mod dual;
pub mod dyn_model;
#[allow(unsafe_code)]
pub mod fmi2;
#[allow(unsafe_code)]
pub mod fmi3;
pub mod fmus;
pub mod math;
pub mod model;
pub mod ode;
pub mod plant;
pub mod presets;
pub mod signals;
pub mod summary;
pub mod variables;

/// The test harness (feature `test-support`): see [`fmi2::test_support`].
#[cfg(any(test, feature = "test-support"))]
pub use fmi2::test_support;

/// Version of this crate (the FMUs' `version` in modelDescription.xml).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
/// License of this crate (the FMUs' `license` in modelDescription.xml).
pub const LICENSE: &str = env!("CARGO_PKG_LICENSE");
