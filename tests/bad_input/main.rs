//! The bad-input matrix of both FMI faces: every exported function × every class of bad
//! argument that applies, on every FMU model, generated from tables (the model's variable
//! table, per function its pointer arguments, an independent copy of each version's state
//! table).
//!
//! What differs between FMI 2.0 and 3.0 is behind the [`face::Face`] trait (`fmi2/`,
//! `fmi3/`); the classes both versions share are written once and run for each face
//! (`pointers.rs`: component pointers that are not instances and NULL pointer arguments;
//! `states.rs`: every call in every state; `fmu_states.rs`: foreign FMU states and
//! images). The classes of one version only stay in its module (FMI 2.0: value references
//! with Strings, values of inputs and parameters, fmi2Instantiate arguments, scalar
//! arguments, input/output derivatives; FMI 3.0: every variable of the 3.0 view with arrays
//! and structural parameters).
//!
//! Each case asserts the exact status, that an error was logged (category logStatusError,
//! message starting with the function's name and naming the culprit), that the instance
//! then reports itself in state Error (the next DoStep / EnterContinuousTimeMode is an
//! "illegal call in state Error") and that after Reset a full initialisation and a short run
//! give finite outputs. Cases are counted per function; each test prints them and a total
//! per face ("FMI 2.0: ...", "FMI 3.0: ...").
//!
//! Not testable from C, hence not here: an `nvr` larger than the array really is (the FMU
//! cannot know an array's length; that is the caller's contract, as for every C API) — the
//! matrix instead passes large, valid arrays of unknown value references; dangling or freed
//! component / FMU-state pointers (undefined behaviour for any C library).

/// The classes both faces share, as tests of the face module it is invoked in.
macro_rules! shared_classes {
    ($face:ty) => {
        #[test]
        fn bad_component_pointers() {
            crate::pointers::bad_component_pointers::<$face>();
        }
        #[test]
        fn null_pointer_arguments() {
            crate::pointers::null_pointer_arguments::<$face>();
        }
        #[test]
        fn every_call_in_every_state() {
            crate::states::every_call_in_every_state::<$face>();
        }
        #[test]
        fn foreign_fmu_states_and_images() {
            crate::fmu_states::foreign_fmu_states_and_images::<$face>();
        }
        #[test]
        fn instantiate_arguments() {
            crate::instantiate::instantiate_arguments::<$face>();
        }
        #[test]
        fn unknown_value_references() {
            crate::value_refs::unknown_value_references::<$face>();
        }
        #[test]
        fn derivative_arguments() {
            crate::derivatives::derivative_arguments::<$face>();
        }
        #[test]
        fn scalar_arguments() {
            crate::scalars::scalar_arguments::<$face>();
        }
    };
}

mod derivatives;
mod face;
mod fmi2;
mod fmi3;
mod fmu_states;
mod instantiate;
mod pointers;
mod scalars;
mod states;
mod value_refs;
