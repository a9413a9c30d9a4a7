//! Shared classes: component pointers that are not instances, and NULL pointer arguments
//! (each run for both faces).

use crate::face::{refused, Face, Status};
use servo_fmu::test_support::matrix::{ensure, Matrix};
use std::ffi::c_void;
use std::ptr::null_mut;

/// Every function that takes an instance, called on NULL, zeroed memory and a misaligned
/// address: Error (no instance to log to: status only), the free function a no-op, nothing
/// written into the fake instance, and the real instance whose arguments were used intact.
pub fn bad_component_pointers<F: Face>() {
    let mut m = Matrix::default();
    let mut zeros = vec![0u64; 512];
    let base = zeros.as_mut_ptr();
    let kinds: [(&str, *mut c_void); 3] = [
        ("NULL", null_mut()),
        ("zeroed memory", base as *mut c_void),
        // SAFETY: one byte into a live allocation: a valid, misaligned address.
        ("misaligned", unsafe { (base as *mut u8).add(1) }
            as *mut c_void),
    ];
    // an instance only for building valid arguments (an FMU state, an image)
    let models = F::models();
    let mut owner = F::open(&models[0], F::modes()[0]);
    owner.initialize();
    for f in F::functions() {
        if F::INSTANCE_FREE.contains(&f) {
            continue;
        }
        for (kind, c) in kinds {
            let mut a = owner.args();
            let s = F::call_on(c, f, &mut a);
            let expected = if f == F::FREE {
                Status::Ok
            } else {
                Status::Error
            };
            m.case(f, kind, ensure(s == expected, || format!("{s:?}")));
        }
    }
    assert!(
        zeros.iter().all(|&w| w == 0),
        "written into the fake instance"
    );
    owner.recover().unwrap();
    m.finish_face(
        F::VERSION,
        F::CLASSES,
        "component pointers that are not instances (no instance to log to: status only)",
    );
}

/// Every pointer argument of every function passed as NULL with n > 0: Error naming the
/// function and the argument, state Error, usable after Reset; NULL arrays with n = 0 are
/// fine (nothing is read), and freeing NULL is a no-op.
pub fn null_pointer_arguments<F: Face>() {
    let mut m = Matrix::default();
    for model in F::models() {
        let id = F::model_id(&model);
        let mut k = F::open(&model, F::modes()[0]);
        for f in F::functions() {
            let mut k = F::open(&model, F::mode_for(f));
            for &arg in F::pointer_args(f) {
                k.initialize();
                let mut a = k.args();
                F::null_arg(f, arg, &mut a);
                let from = k.mark();
                let s = k.call(f, &mut a);
                let r = refused(&mut k, from, s, f, &[&format!("argument {arg} is NULL")]);
                m.case(f, format!("{id} {arg} = NULL"), r);
            }
        }
        for &f in F::zero_length_functions() {
            k.initialize();
            let mut a = k.args();
            F::zero_length(&mut a);
            let s = k.call(f, &mut a);
            let r = ensure(s == Status::Ok, || format!("{s:?}")).and_then(|_| k.recover());
            m.case(f, format!("{id} n = 0, arrays NULL"), r);
        }
        let s = F::call_on(null_mut(), F::FREE, &mut k.args());
        m.case(
            F::FREE,
            "NULL",
            ensure(s == Status::Ok, || format!("{s:?}")),
        );
    }
    m.finish_face(F::VERSION, F::CLASSES, "NULL pointer arguments");
}
