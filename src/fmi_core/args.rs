//! Argument checks at the C boundary (generic: no FMI 2.0 function or type): C arrays and
//! out-pointers to slices and references after NULL / alignment / length checks, each
//! failure a logged Error that names the function and the argument; and the panic message
//! of a caught panic. Every export of every face uses these.

use super::instance::Instance;
use super::outcome::{Failure, Outcome};
use crate::operations::Function;
use std::any::Any;

/// The text of a caught panic.
pub(crate) fn panic_message(payload: &(dyn Any + Send)) -> &str {
    payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("non-string panic payload")
}

/// An input array of `n` elements (`n = 0`: empty, the pointer is not looked at).
///
/// # Safety
/// If `p` is non-NULL and `n > 0`, it points to `n` initialised `T`s that stay valid and
/// unmodified for `'a`.
unsafe fn slice_in<'a, T>(p: *const T, n: usize) -> Result<&'a [T], &'static str> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err("NULL");
    }
    if !p.is_aligned() {
        return Err("misaligned");
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err("too long");
    }
    // SAFETY: non-NULL, aligned, size fits isize; validity for `n` elements is the contract.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// An output array of `n` elements.
///
/// # Safety
/// If `p` is non-NULL and `n > 0`, it points to `n` writable `T`s, not aliased for `'a`.
unsafe fn slice_out<'a, T>(p: *mut T, n: usize) -> Result<&'a mut [T], &'static str> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err("NULL");
    }
    if !p.is_aligned() {
        return Err("misaligned");
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err("too long");
    }
    // SAFETY: as in `slice_in`, plus exclusive access is the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A single output value.
///
/// # Safety
/// If `p` is non-NULL it points to a writable, unaliased `T`.
unsafe fn out_ref<'a, T>(p: *mut T) -> Result<&'a mut T, &'static str> {
    if p.is_null() {
        return Err("NULL");
    }
    if !p.is_aligned() {
        return Err("misaligned");
    }
    // SAFETY: non-NULL and aligned; validity is the caller's contract.
    Ok(unsafe { &mut *p })
}

fn bad_array(
    inst: &Instance,
    f: Function,
    name: &str,
    why: &str,
    count: &str,
    n: usize,
) -> Failure {
    inst.error(
        f,
        format_args!("argument {name} is {why} but {count} = {n}"),
    )
}

/// An input array argument: [`slice_in`], or a logged Error naming the argument.
///
/// # Safety
/// As for [`slice_in`].
pub(crate) unsafe fn array_in<'a, T>(
    inst: &Instance,
    f: Function,
    name: &str,
    p: *const T,
    count: &str,
    n: usize,
) -> Outcome<&'a [T]> {
    // SAFETY: forwarded contract.
    unsafe { slice_in(p, n) }.map_err(|why| bad_array(inst, f, name, why, count, n))
}

/// An output array argument: [`slice_out`], or a logged Error naming the argument.
///
/// # Safety
/// As for [`slice_out`].
pub(crate) unsafe fn array_out<'a, T>(
    inst: &Instance,
    f: Function,
    name: &str,
    p: *mut T,
    count: &str,
    n: usize,
) -> Outcome<&'a mut [T]> {
    // SAFETY: forwarded contract.
    unsafe { slice_out(p, n) }.map_err(|why| bad_array(inst, f, name, why, count, n))
}

/// A single output value: [`out_ref`], or a logged Error naming the argument.
///
/// # Safety
/// As for [`out_ref`].
pub(crate) unsafe fn pointer_out<'a, T>(
    inst: &Instance,
    f: Function,
    name: &str,
    p: *mut T,
) -> Outcome<&'a mut T> {
    // SAFETY: forwarded contract.
    unsafe { out_ref(p) }.map_err(|why| bad_pointer(inst, f, name, why))
}

pub(crate) fn bad_pointer(inst: &Instance, f: Function, name: &str, why: &str) -> Failure {
    inst.error(f, format_args!("argument {name} is {why}"))
}
