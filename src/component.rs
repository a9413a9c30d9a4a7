//! What both faces share at the C boundary: the component behind an `*mut c_void` /
//! `fmi3Instance` (its use-after-free cookie, the instance, the FMU states it owns, the
//! scratch of aliased inputs), the guard every instance function goes through (cookie
//! check, `catch_unwind`, the instance's FMI version), and the bodies of the functions
//! both versions have in the same shape (debug logging, freeing, the FMU-state calls).
//! The pointer types are `*mut c_void`, as both standards declare them.
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(clippy::undocumented_unsafe_blocks)]
// the C arguments keep their names in the standards (`FMUstate`, `serializedState`)
#![allow(non_snake_case)]

use crate::fmi_core::args::{
    array_in, array_in_apart, array_out, bad_pointer, panic_message, pointer_out, OutPtr, Span,
};
use crate::fmi_core::face::Face;
use crate::fmi_core::instance::{FmiBoolean, Instance};
use crate::fmi_core::outcome::{Done, Outcome, Status};
use crate::fmi_core::snapshot::{Snapshot, SNAPSHOT_COOKIE};
use crate::operations::Function;
use std::ffi::{c_char, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

pub(crate) const COMPONENT_COOKIE: u64 = u64::from_le_bytes(*b"SRVOINST");

/// What an `*mut c_void` points to. `#[repr(C)]`: the cookie is the first word.
#[repr(C)]
pub(crate) struct Component {
    pub(crate) cookie: u64,
    pub(crate) instance: Instance,
    /// FMU states created by this instance (freed at the latest with the instance).
    pub(crate) owned_states: Vec<*mut Snapshot>,
    /// Copies of input arrays that overlap the call's output array
    /// ([`super::args::array_in_apart`]); empty until an importer passes overlapping arrays.
    pub(crate) scratch: Scratch,
}

/// The buffers of [`Component::scratch`]: one per input array of a call that has an output
/// array (value references, seeds, orders), grown on first use and kept.
#[derive(Default)]
pub(crate) struct Scratch {
    pub(crate) vr: Vec<u32>,
    pub(crate) vr2: Vec<u32>,
    pub(crate) real: Vec<f64>,
    pub(crate) int: Vec<i32>,
}

impl Component {
    /// A new component around `instance`; the pointer the master receives.
    pub(crate) fn boxed(instance: Instance) -> *mut std::ffi::c_void {
        Box::into_raw(Box::new(Component {
            cookie: COMPONENT_COOKIE,
            instance,
            owned_states: Vec::new(),
            scratch: Scratch::default(),
        })) as *mut std::ffi::c_void
    }

    /// Takes ownership of a new FMU state; the pointer the master receives.
    pub(crate) fn own(&mut self, s: Snapshot) -> *mut c_void {
        let p = Box::into_raw(Box::new(s));
        self.owned_states.push(p);
        p as *mut c_void
    }
}

impl Drop for Component {
    fn drop(&mut self) {
        for p in self.owned_states.drain(..) {
            // SAFETY: every pointer in `owned_states` came from `Box::into_raw` in this
            // module and is removed from the list when it is freed: live and owned here.
            drop(unsafe { Box::from_raw(p) });
        }
        // Clears the cookie so that a freed instance is refused while its memory is not
        // reused. A plain `self.cookie = 0` is a dead store (the memory is freed right
        // after) that the optimiser removes in the shipped library (fat LTO, opt-level 3);
        // a volatile store is kept. Checked on the release library by scripts/memcheck.sh
        // (tools/memcheck/freed_pointers.c under an allocator that never touches freed memory).
        crate::fmi_core::args::clear_cookie(&mut self.cookie);
    }
}

/// The component behind `c`, if `c` looks like one of ours.
///
/// # Safety
/// `c` is NULL or points to at least 8 readable bytes (FMI contract: a live instance).
pub(crate) unsafe fn component_ptr(c: *mut c_void) -> Option<*mut Component> {
    let p = c as *mut Component;
    if p.is_null() || !p.is_aligned() {
        return None;
    }
    // SAFETY: by the contract `c` is a live `Component`, whose first field (`repr(C)`) is
    // the u64 cookie; only that word is read before the cookie is confirmed.
    let cookie = unsafe { (c as *const u64).read() };
    (cookie == COMPONENT_COOKIE).then_some(p)
}

/// [`guard`] for the functions of one FMI version (also the FMI 3.0 face's): an instance
/// of the other version (an `*mut c_void` passed to an fmi3 function, or the reverse) is
/// refused with a logged Error.
///
/// # Safety
/// `c` is NULL or a live instance of this library, not used concurrently.
pub(crate) unsafe fn guard_version(
    c: *mut std::ffi::c_void,
    f: Function,
    face: &'static dyn Face,
    body: impl FnOnce(&mut Component) -> Outcome,
) -> Status {
    // SAFETY: forwarded contract.
    let Some(p) = (unsafe { component_ptr(c) }) else {
        return Status::Error;
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `p` is a live component, and FMI forbids concurrent calls on one
        // instance, so this is the only reference to it.
        let comp = unsafe { &mut *p };
        if comp.instance.face().version() != face.version() {
            let r: Outcome = Err(comp.instance.error(
                f,
                format_args!(
                    "called with an instance of FMI {} (from the other version's Instantiate function); nothing was done",
                    comp.instance.face().version()
                ),
            ));
            return r;
        }
        let outcome = body(comp);
        comp.instance.settle(&outcome);
        outcome
    }));
    match result {
        Ok(outcome) => Status::from(outcome),
        Err(payload) => {
            let _ = catch_unwind(AssertUnwindSafe(|| {
                // SAFETY: the closure's reference ended with the unwind; `p` is still live.
                let comp = unsafe { &mut *p };
                comp.instance.after_panic(f, panic_message(&*payload));
            }));
            Status::Error
        }
    }
}

/// Resolves an `*mut c_void` to a snapshot: one of this instance's own states, or a state
/// of another instance that carries the snapshot cookie (the GUID is checked by the core).
///
/// # Safety
/// `s` is non-NULL and, if not one of `comp`'s own states, a live state of this library.
pub(crate) unsafe fn resolve<'a>(
    comp: &mut Component,
    f: Function,
    s: *mut c_void,
) -> Outcome<&'a mut Snapshot> {
    let sp = s as *mut Snapshot;
    if comp.owned_states.contains(&sp) {
        // SAFETY: created and still owned by this instance: live; FMI forbids concurrent
        // use, so no other reference exists during this call.
        return Ok(unsafe { &mut *sp });
    }
    if !sp.is_aligned() {
        return Err(bad_pointer(
            &comp.instance,
            f,
            "FMUstate",
            "not an FMU state of this FMU",
        ));
    }
    // SAFETY: by the contract a foreign pointer is a live state of another instance of
    // this library; only its first word (the cookie, `repr(C)`) is read before checking.
    let cookie = unsafe { (s as *const u64).read() };
    if cookie != SNAPSHOT_COOKIE {
        return Err(bad_pointer(
            &comp.instance,
            f,
            "FMUstate",
            "not an FMU state of this FMU",
        ));
    }
    // SAFETY: the cookie identifies a `Snapshot` allocated by this module (contract above).
    Ok(unsafe { &mut *sp })
}

// ===== inquire platform and version =======================================================

/// The body of `fmi2SetDebugLogging` and `fmi3SetDebugLogging`: the category names (a NULL
/// entry is reported by the core), then the core's [`Instance::set_debug_logging`].
///
/// # Safety
/// `categories` holds `n` pointers, each NULL or a NUL-terminated string.
pub(crate) unsafe fn set_debug_logging(
    comp: &mut Component,
    f: Function,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Outcome {
    // SAFETY: contract: `categories` holds `n` pointers.
    let cats = unsafe {
        array_in(
            &comp.instance,
            f,
            "categories",
            categories,
            "nCategories",
            n,
        )
    }?;
    let names: Vec<Option<&[u8]>> = cats
        .iter()
        .map(|&p| {
            // SAFETY: contract: each non-NULL entry is a NUL-terminated string.
            (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_bytes())
        })
        .collect();
    comp.instance.set_debug_logging(on, &names)
}

/// Frees the component behind `c` if its state table allows it (FreeInstance is legal in
/// every state but one that is mid-call); NULL or a foreign pointer: nothing.
///
/// # Safety
/// `c` is NULL or a live instance of this library, not used afterwards.
pub(crate) unsafe fn free_component(c: *mut std::ffi::c_void) {
    // SAFETY: forwarded contract.
    let Some(p) = (unsafe { component_ptr(c) }) else {
        return;
    };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `p` is live and exclusively ours during this call.
        if unsafe { &mut *p }
            .instance
            .begin(Function::FreeInstance)
            .is_ok()
        {
            // SAFETY: `p` came from `Box::into_raw` in `instantiate_checked`; the master
            // gives it up with this call.
            drop(unsafe { Box::from_raw(p) });
        }
    }));
}

// ===== getting and setting values =========================================================

/// The C names of a typed Get's or Set's arguments in one version, for the messages: the
/// value references, their count, the values, their count.
pub(crate) type ValueArgs = [&'static str; 4];

/// The body of every typed Get of both versions: the value references (copied first where
/// they overlap the values) and the output array checked, then `serve` on the instance.
///
/// # Safety
/// `vr.0` holds `vr.1` value references, `values.0` has room for `values.1` values.
#[inline(always)]
pub(crate) unsafe fn get_values<T>(
    comp: &mut Component,
    f: Function,
    names: ValueArgs,
    vr: (*const u32, usize),
    values: (*mut T, usize),
    serve: impl FnOnce(&mut Instance, &[u32], &mut [T]) -> Outcome,
) -> Outcome {
    let [vr_arg, nvr_arg, values_arg, n_arg] = names;
    let apart = Span::of(values.0, values.1);
    let (i, scratch) = (&comp.instance, &mut comp.scratch.vr);
    // SAFETY: contract (copied first if they overlap the values).
    let vr = unsafe { array_in_apart(i, f, vr_arg, vr.0, nvr_arg, vr.1, apart, scratch) }?;
    // SAFETY: contract; no input left in use overlaps the values.
    let out = unsafe { array_out(i, f, values_arg, values.0, n_arg, values.1) }?;
    serve(&mut comp.instance, vr, out)
}

/// The body of every typed Set of both versions: both input arrays checked, then `serve`
/// on the instance.
///
/// # Safety
/// `vr.0` holds `vr.1` value references, `values.0` holds `values.1` values.
#[inline(always)]
pub(crate) unsafe fn set_values<T>(
    comp: &mut Component,
    f: Function,
    names: ValueArgs,
    vr: (*const u32, usize),
    values: (*const T, usize),
    serve: impl FnOnce(&mut Instance, &[u32], &[T]) -> Outcome,
) -> Outcome {
    let [vr_arg, nvr_arg, values_arg, n_arg] = names;
    let i = &comp.instance;
    // SAFETY: contract.
    let vr = unsafe { array_in(i, f, vr_arg, vr.0, nvr_arg, vr.1) }?;
    // SAFETY: contract.
    let values = unsafe { array_in(i, f, values_arg, values.0, n_arg, values.1) }?;
    serve(&mut comp.instance, vr, values)
}

// ===== Model Exchange =====================================================================

/// The body of `fmi2CompletedIntegratorStep` and `fmi3CompletedIntegratorStep`: the two
/// flags, written as the face's C boolean `B` in argument order (with one variable for
/// both, it holds `terminateSimulation`).
///
/// # Safety
/// `enterEventMode` and `terminateSimulation` are NULL or writable (they may be one
/// variable: they become `OutPtr`s).
pub(crate) unsafe fn completed_integrator_step<B: FmiBoolean>(
    comp: &mut Component,
    f: Function,
    enterEventMode: *mut B,
    terminateSimulation: *mut B,
) -> Outcome {
    // SAFETY: contract (this and the next).
    let enter = unsafe { pointer_out(&comp.instance, f, "enterEventMode", enterEventMode) }?;
    // SAFETY: as above.
    let term = unsafe {
        pointer_out(
            &comp.instance,
            f,
            "terminateSimulation",
            terminateSimulation,
        )
    }?;
    let (mut e, mut t) = (false, false);
    let status = comp.instance.completed_integrator_step(&mut e, &mut t)?;
    enter.write(B::from(e));
    term.write(B::from(t));
    Ok(status)
}

// ===== simulation setup ===================================================================

/// The bodies of the FMU-state functions, shared by the FMI 2.0 and FMI 3.0 exports (the
/// argument names of messages through the instance's face).
pub(crate) mod fmu_state {
    use super::*;

    /// The in/out argument `FMUstate` of Get and Free (named as the instance's face names
    /// it), checked, with the state it holds now.
    ///
    /// # Safety
    /// `FMUstate` is NULL or points to a readable and writable state pointer.
    unsafe fn state_slot(
        comp: &Component,
        f: Function,
        FMUstate: *mut *mut c_void,
    ) -> Outcome<(OutPtr<*mut c_void>, *mut c_void)> {
        let state_arg = comp.instance.face().arg("FMUstate");
        // SAFETY: contract.
        let slot = unsafe { pointer_out(&comp.instance, f, state_arg, FMUstate) }?;
        let current = slot.read();
        Ok((slot, current))
    }

    /// The body of `fmi2GetFMUstate` (and of its FMI 3.0 twin).
    ///
    /// # Safety
    /// As for `fmi2GetFMUstate`.
    pub(crate) unsafe fn get(
        comp: &mut Component,
        f: Function,
        FMUstate: *mut *mut c_void,
    ) -> Outcome {
        // SAFETY: forwarded contract.
        let (slot, current) = unsafe { state_slot(comp, f, FMUstate) }?;
        if current.is_null() {
            let s = comp.instance.get_fmu_state()?;
            slot.write(comp.own(s));
            Ok(Done::Ok)
        } else {
            // SAFETY: contract: a non-NULL state is a live state of this FMU.
            let s = unsafe { resolve(comp, f, current) }?;
            comp.instance.get_fmu_state_into(s)
        }
    }

    /// The body of `fmi2SetFMUstate` (and of its FMI 3.0 twin).
    ///
    /// # Safety
    /// As for `fmi2SetFMUstate`.
    pub(crate) unsafe fn set(comp: &mut Component, f: Function, FMUstate: *mut c_void) -> Outcome {
        let state_arg = comp.instance.face().arg("FMUstate");
        if FMUstate.is_null() {
            return Err(bad_pointer(&comp.instance, f, state_arg, "NULL"));
        }
        // SAFETY: contract.
        let s = unsafe { resolve(comp, f, FMUstate) }?;
        comp.instance.set_fmu_state(s)
    }

    /// The body of `fmi2FreeFMUstate` (and of its FMI 3.0 twin).
    ///
    /// # Safety
    /// As for `fmi2FreeFMUstate`.
    pub(crate) unsafe fn free(
        comp: &mut Component,
        f: Function,
        FMUstate: *mut *mut c_void,
    ) -> Outcome {
        // SAFETY: forwarded contract.
        let (slot, current) = unsafe { state_slot(comp, f, FMUstate) }?;
        if current.is_null() {
            comp.instance.begin(f)?;
            return Ok(Done::Ok);
        }
        let sp = current as *mut Snapshot;
        let Some(pos) = comp.owned_states.iter().position(|&p| p == sp) else {
            // SAFETY: contract.
            unsafe { resolve(comp, f, current) }?;
            return Err(comp.instance.error(
                f,
                format_args!(
                    "the FMU state was created by another instance; free it through that instance"
                ),
            ));
        };
        // SAFETY: owned by this instance, hence live.
        let status = comp.instance.free_fmu_state(unsafe { &*sp });
        if status.is_ok() {
            comp.owned_states.swap_remove(pos);
            // SAFETY: created by `Box::into_raw` here, removed from the owner list just now.
            drop(unsafe { Box::from_raw(sp) });
            slot.write(ptr::null_mut());
        }
        status
    }

    /// The body of `fmi2SerializedFMUstateSize` (and of its FMI 3.0 twin).
    ///
    /// # Safety
    /// As for `fmi2SerializedFMUstateSize`.
    pub(crate) unsafe fn size(
        comp: &mut Component,
        f: Function,
        FMUstate: *mut c_void,
        size: *mut usize,
    ) -> Outcome {
        let state_arg = comp.instance.face().arg("FMUstate");
        if FMUstate.is_null() {
            return Err(bad_pointer(&comp.instance, f, state_arg, "NULL"));
        }
        // SAFETY: contract.
        let size = unsafe { pointer_out(&comp.instance, f, "size", size) }?;
        // SAFETY: contract.
        let s = unsafe { resolve(comp, f, FMUstate) }?;
        size.write(comp.instance.serialize_fmu_state(f, s)?.len());
        Ok(Done::Ok)
    }

    /// The body of `fmi2SerializeFMUstate` (and of its FMI 3.0 twin).
    ///
    /// # Safety
    /// As for `fmi2SerializeFMUstate`.
    pub(crate) unsafe fn serialize(
        comp: &mut Component,
        f: Function,
        FMUstate: *mut c_void,
        serializedState: *mut c_char,
        size: usize,
    ) -> Outcome {
        let state_arg = comp.instance.face().arg("FMUstate");
        if FMUstate.is_null() {
            return Err(bad_pointer(&comp.instance, f, state_arg, "NULL"));
        }
        // SAFETY: contract: room for `size` bytes.
        let out = unsafe {
            array_out(
                &comp.instance,
                f,
                "serializedState",
                serializedState as *mut u8,
                "size",
                size,
            )
        }?;
        // SAFETY: contract.
        let s = unsafe { resolve(comp, f, FMUstate) }?;
        let bytes = comp.instance.serialize_fmu_state(f, s)?;
        // FMI 2.0.4 section 2.1.8 / FMI 3.0.2 section 2.2.6.4: the environment provides a
        // buffer of length `size`; the image needs the size that SerializedFMUstateSize
        // reported. A larger buffer is fine (the image's own length field says where it
        // ends; the bytes after it are not touched), a smaller one is refused.
        if size < bytes.len() {
            return Err(comp.instance.error(
                f,
                format_args!(
                    "size = {size} is smaller than the serialized state ({} bytes, as {} reports); nothing was written",
                    bytes.len(),
                    comp.instance.fname(Function::SerializedFMUstateSize)
                ),
            ));
        }
        out[..bytes.len()].copy_from_slice(&bytes);
        Ok(Done::Ok)
    }

    /// The body of `fmi2DeSerializeFMUstate` (and of its FMI 3.0 twin).
    ///
    /// # Safety
    /// As for `fmi2DeSerializeFMUstate`.
    pub(crate) unsafe fn deserialize(
        comp: &mut Component,
        f: Function,
        serializedState: *const c_char,
        size: usize,
        FMUstate: *mut *mut c_void,
    ) -> Outcome {
        let state_arg = comp.instance.face().arg("FMUstate");
        // SAFETY: contract: `size` readable bytes.
        let bytes = unsafe {
            array_in(
                &comp.instance,
                f,
                "serializedState",
                serializedState as *const u8,
                "size",
                size,
            )
        }?;
        // SAFETY: contract.
        let slot = unsafe { pointer_out(&comp.instance, f, state_arg, FMUstate) }?;
        let current = slot.read();
        if current.is_null() {
            let s = comp.instance.deserialize_fmu_state(bytes)?;
            // `bytes` is not used after this point: the slot may lie inside the image
            slot.write(comp.own(s));
            Ok(Done::Ok)
        } else {
            // SAFETY: contract.
            let s = unsafe { resolve(comp, f, current) }?;
            comp.instance.deserialize_fmu_state_into(bytes, s)
        }
    }
}
