//! `fmi2DoStep` and `fmi2GetReal` (and Set) do not allocate on their success path.
//! A counting global allocator (per thread, so parallel tests do not interfere).

mod common;

use common::*;
use servo_fmu::fmi2::types::*;
use servo_fmu::fmi2::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> u64 {
    ALLOCATIONS.with(|c| c.get())
}

#[test]
fn do_step_get_real_set_real_do_not_allocate_toy() {
    let rec = Recorder::default();
    // logging on: the success path must not even format a message it would not log
    let c = instantiate_logging(&TOY, "alloc", &rec, true);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
        let vrs = [vr::Y, vr::E];
        let mut out = [0.0; 2];
        let before = allocations();
        let h = 1e-3;
        for k in 0..10_000 {
            let t = k as f64 * h;
            assert_eq!(
                fmi2SetReal(c, [vr::U].as_ptr(), 1, [0.1].as_ptr()),
                fmi2Status::fmi2OK
            );
            assert_eq!(fmi2DoStep(c, t, h, 1), fmi2Status::fmi2OK);
            assert_eq!(
                fmi2GetReal(c, vrs.as_ptr(), 2, out.as_mut_ptr()),
                fmi2Status::fmi2OK
            );
        }
        assert_eq!(allocations() - before, 0, "allocations on the success path");
        // sanity: the counter does count (an error message allocates)
        let before = allocations();
        assert_eq!(fmi2DoStep(c, 99.0, h, 1), fmi2Status::fmi2Error);
        assert!(allocations() > before);
        fmi2FreeInstance(c);
    }
}

#[test]
fn do_step_get_real_set_real_do_not_allocate_real_models() {
    for e in servo_model::fmus::MODELS {
        let rec = Recorder::default();
        let c = instantiate_logging(e, "alloc", &rec, true);
        let d = (e.describe)();
        let reals: Vec<u32> = d
            .variables
            .iter()
            .filter(|v| v.var_type == servo_model::variables::VarType::Real)
            .map(|v| v.vr)
            .collect();
        let inputs: Vec<u32> = d
            .variables
            .iter()
            .filter(|v| {
                v.var_type == servo_model::variables::VarType::Real
                    && v.meta.causality == servo_model::variables::Causality::Input
            })
            .map(|v| v.vr)
            .collect();
        let mut out = vec![0.0; reals.len()];
        let mut held = vec![0.0; inputs.len()];
        let h = d.info.default_experiment.step_size;
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
            assert!(fmi2ExitInitializationMode(c) <= fmi2Status::fmi2Warning);
            // warm-up (models may raise an edge-triggered warning early on)
            for k in 0..20 {
                fmi2DoStep(c, k as f64 * h, h, 1);
            }
            let before = allocations();
            for k in 20..220 {
                // SetReal of every input (with their current values, which keep every model
                // inside its barriers)
                assert_eq!(
                    fmi2GetReal(c, inputs.as_ptr(), inputs.len(), held.as_mut_ptr()),
                    fmi2Status::fmi2OK
                );
                let st0 = fmi2SetReal(c, inputs.as_ptr(), inputs.len(), held.as_ptr());
                assert_eq!(st0, fmi2Status::fmi2OK, "{} SetReal", e.model_identifier);
                let st = fmi2DoStep(c, k as f64 * h, h, 1);
                let st2 = fmi2GetReal(c, reals.as_ptr(), reals.len(), out.as_mut_ptr());
                if st != fmi2Status::fmi2OK || st2 != fmi2Status::fmi2OK {
                    panic!(
                        "{} step {k}: {st:?} {st2:?} {:?}",
                        e.model_identifier,
                        rec.all()
                    );
                }
            }
            assert_eq!(
                allocations() - before,
                0,
                "{}: allocations on the success path",
                e.model_identifier
            );
            fmi2FreeInstance(c);
        }
    }
}
