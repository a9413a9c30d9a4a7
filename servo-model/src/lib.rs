//! servo-model: the nonlinear hydraulic servo and its adaptive RBF-NN backstepping
//! controller with time-varying barrier Lyapunov functions (docs/model.md), and the four
//! FMU models built from them, with no FMI in it.
//!
//! Layout: the physics and control core (`plant`, `controller`, `closed_loop`, `presets`,
//! `ode`, `math`, `dual`, `signals`, `summary`) knows nothing of FMUs. The model layer
//! (`model`: the `Model` and `ModelExchange` traits; `variables`: one variable table per
//! model; `arrays`: how a table's rows group into arrays; `dyn_model`: the object-safe view
//! of any `Model`) describes a model so that an FMI layer can serve it and an exporter can
//! describe it. `fmus` holds the four FMU models and their registry.
//!
//! The FMI crate (`servo_fmu`, the cdylib) serves these models over the C ABI; the exporter
//! (`build-fmu`) reads their metadata from here. Neither is a dependency of this crate.
#![forbid(unsafe_code)]
// model.md equation numbers such as [M7] are citations, not links
#![allow(rustdoc::broken_intra_doc_links)]

pub mod array_rows;
pub mod arrays;
pub mod closed_loop;
pub mod controller;
pub mod dual;
pub mod dyn_model;
pub mod fmus;
pub mod math;
pub mod model;
pub mod ode;
pub mod plant;
pub mod presets;
pub mod signals;
pub mod summary;
pub mod variables;

/// Version of the models (the FMUs' `version` in modelDescription.xml).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
/// License of the models (the FMUs' `license` in modelDescription.xml).
pub const LICENSE: &str = env!("CARGO_PKG_LICENSE");
