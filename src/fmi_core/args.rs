//! Argument checks at the C boundary (generic: no FMI 2.0 function or type): C arrays and
//! out-pointers after NULL / alignment / length checks, each failure a logged Error that
//! names the function and the argument; and the panic message of a caught panic. Every
//! export of every face uses these.
//!
//! Aliasing: an importer may pass overlapping arrays or one variable for several
//! out-arguments (one dummy for every flag it ignores, a seed buffer reused for the
//! result); the standard does not forbid it. So no pointer of the importer becomes a Rust
//! reference that could alias another one:
//! - single out-arguments are [`OutPtr`]s, written with `ptr::write` (never a `&mut`): two
//!   of them may be the same variable, the later write wins;
//! - an input array that overlaps the call's output array is copied first
//!   ([`array_in_apart`], into a buffer the component keeps for it; disjoint arrays, the
//!   normal case and the step's hot path, are used in place without a copy), so the output
//!   `&mut [T]` never overlaps a live input;
//! - output arrays the call does not write are only checked ([`check_out`]), never
//!   borrowed.
//!
//! Input arrays as `&[T]` may overlap each other (shared references may alias). Arrays are
//! assumed not to overlap the FMU's own memory (the instance, its states), which an
//! importer cannot know.

use super::instance::Instance;
use super::outcome::{Failure, Outcome};
use crate::operations::Function;
use std::any::Any;

/// Clears a use-after-free cookie right before its memory is freed. Volatile: a plain
/// store there is dead and the optimiser removes it from the release library; a volatile
/// one stays (checked on the release library by scripts/memcheck.sh, a freed-pointer
/// harness under an allocator that never touches freed memory).
pub(crate) fn clear_cookie(cookie: &mut u64) {
    // SAFETY: `cookie` is a live, aligned, exclusively borrowed u64.
    unsafe { std::ptr::write_volatile(cookie, 0) };
}

/// The text of a caught panic.
pub(crate) fn panic_message(payload: &(dyn Any + Send)) -> &str {
    payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("non-string panic payload")
}

/// Why `n > 0` elements at `p` cannot be an array (NULL, misaligned, longer than the
/// address space allows), if they cannot: the one check of every array argument, read or
/// written.
fn array_fault<T>(p: *const T, n: usize) -> Result<(), &'static str> {
    pointer_fault(p)?;
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err("too long");
    }
    Ok(())
}

/// Why `p` cannot be a pointer to a `T` (NULL, misaligned), if it cannot.
fn pointer_fault<T>(p: *const T) -> Result<(), &'static str> {
    if p.is_null() {
        return Err("NULL");
    }
    if !p.is_aligned() {
        return Err("misaligned");
    }
    Ok(())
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
    array_fault(p, n)?;
    // SAFETY: non-NULL, aligned, size fits isize; validity for `n` elements is the contract.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// An output array of `n` elements.
///
/// # Safety
/// If `p` is non-NULL and `n > 0`, it points to `n` writable `T`s, not aliased for `'a`
/// (the exports copy overlapping inputs apart first: [`array_in_apart`]).
unsafe fn slice_out<'a, T>(p: *mut T, n: usize) -> Result<&'a mut [T], &'static str> {
    if n == 0 {
        return Ok(&mut []);
    }
    array_fault(p, n)?;
    // SAFETY: as in `slice_in`, plus exclusive access is the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A checked single out-argument (non-NULL, aligned), written and read through the raw
/// pointer only: no `&mut` is ever formed, so two `OutPtr`s (or an `OutPtr` and an input
/// array) may name the same memory.
pub(crate) struct OutPtr<T> {
    p: *mut T,
}

impl<T: Copy> OutPtr<T> {
    /// Writes `v` (the previous value is not read or dropped).
    pub(crate) fn write(&self, v: T) {
        // SAFETY: `p` is non-NULL, aligned and writable for `T` for the whole call
        // ([`pointer_out`]'s contract); a raw write asserts no exclusivity.
        unsafe { self.p.write(v) }
    }

    /// Reads the current value (in/out arguments such as `*FMUstate`).
    pub(crate) fn read(&self) -> T {
        // SAFETY: as in `write`; by the FMI contract an in/out argument is initialised.
        unsafe { self.p.read() }
    }
}

/// A single output value: non-NULL and aligned, else why not.
fn out_ptr<T>(p: *mut T) -> Result<OutPtr<T>, &'static str> {
    pointer_fault(p)?;
    Ok(OutPtr { p })
}

/// The bytes an array of `n` elements at `p` occupies (addresses only; nothing is read).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Span {
    start: usize,
    end: usize,
}

impl Span {
    pub(crate) fn of<T>(p: *const T, n: usize) -> Span {
        let start = p as usize;
        let len = n.saturating_mul(std::mem::size_of::<T>());
        Span {
            start,
            end: start.saturating_add(len),
        }
    }

    /// Whether the two byte ranges share a byte (empty ranges share none).
    pub(crate) fn overlaps(self, o: Span) -> bool {
        self.start < self.end && o.start < o.end && self.start < o.end && o.start < self.end
    }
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

/// A single out-argument: an [`OutPtr`], or a logged Error naming the argument.
///
/// # Safety
/// If `p` is non-NULL it points to a `T` writable (and readable, for in/out arguments) for
/// the rest of the call. It may alias other arguments.
pub(crate) unsafe fn pointer_out<T>(
    inst: &Instance,
    f: Function,
    name: &str,
    p: *mut T,
) -> Outcome<OutPtr<T>> {
    out_ptr(p).map_err(|why| bad_pointer(inst, f, name, why))
}

/// An input array that may overlap the output array `out`: as [`array_in`] where the two
/// are disjoint (no copy), else a copy in `scratch` (grown once, kept by the component),
/// so that the output can be written while the input is read. Out of memory for the copy
/// is a logged Error.
///
/// # Safety
/// As for [`array_in`]; in addition the returned slice must not be used after the memory
/// of `out` was written — it is not, if it is the copy, and by the overlap check the
/// original is disjoint from `out`.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn array_in_apart<'a, T: Copy>(
    inst: &Instance,
    f: Function,
    name: &str,
    p: *const T,
    count: &str,
    n: usize,
    out: Span,
    scratch: &'a mut Vec<T>,
) -> Outcome<&'a [T]> {
    // SAFETY: forwarded contract.
    let input: &'a [T] = unsafe { array_in(inst, f, name, p, count, n) }?;
    if !Span::of(input.as_ptr(), input.len()).overlaps(out) {
        return Ok(input);
    }
    scratch.clear();
    if scratch.try_reserve(n).is_err() {
        return Err(inst.error(
            f,
            format_args!(
                "argument {name} ({count} = {n}) overlaps the output array and cannot be copied apart: out of memory"
            ),
        ));
    }
    scratch.extend_from_slice(input);
    Ok(&scratch[..])
}

/// An output array the call does not write (a type without variables): checked as
/// [`array_out`] checks, but not borrowed.
pub(crate) fn check_out<T>(
    inst: &Instance,
    f: Function,
    name: &str,
    p: *mut T,
    count: &str,
    n: usize,
) -> Outcome<()> {
    if n == 0 {
        return Ok(());
    }
    array_fault(p, n).map_err(|why| bad_array(inst, f, name, why, count, n))
}

pub(crate) fn bad_pointer(inst: &Instance, f: Function, name: &str, why: &str) -> Failure {
    inst.error(f, format_args!("argument {name} is {why}"))
}

#[cfg(test)]
mod tests {
    use super::{out_ptr, Span};
    use crate::fmi_core::layer::LayerState;
    use crate::fmi_core::snapshot::Snapshot;
    use servo_model::dyn_model::DynModel;
    use std::mem::ManuallyDrop;

    #[test]
    fn a_dropped_snapshot_fails_the_cookie_check() {
        // the cookie must not survive the drop (`clear_cookie`, a volatile store)
        let model: Box<dyn DynModel> = Box::new(crate::test_support::toy::Lag::default());
        let guid = "{01234567-89ab-cdef-0123-456789abcdef}";
        let mut s = ManuallyDrop::new(Snapshot::new(guid.into(), LayerState::default(), model));
        assert!(s.cookie_ok());
        // (`ManuallyDrop` is transparent; `Snapshot` is `#[repr(C)]` with the u64 cookie as
        // its first field; the pointer is taken afresh after the drop's `&mut`)
        macro_rules! first_word {
            () => {
                std::ptr::addr_of!(s).cast::<u64>()
            };
        }
        // SAFETY: the value is live on the stack; its first word is the cookie.
        assert_ne!(unsafe { first_word!().read() }, 0);
        // SAFETY: dropped exactly once; afterwards only the plain u64 cookie of the still
        // allocated (stack) memory is read, as the export layer's check would.
        unsafe { ManuallyDrop::drop(&mut s) };
        // SAFETY: the memory is live (ManuallyDrop on the stack); the cookie is the u64 that
        // `drop` wrote last.
        assert_eq!(unsafe { first_word!().read() }, 0);
    }

    #[test]
    fn spans_overlap_when_they_share_a_byte() {
        let buf = [0u64; 4];
        let p = buf.as_ptr();
        let words = |i: usize, n: usize| Span::of(p.wrapping_add(i), n);
        assert!(words(0, 2).overlaps(words(1, 2)));
        assert!(words(1, 2).overlaps(words(0, 2)));
        assert!(words(0, 4).overlaps(words(2, 1)));
        assert!(!words(0, 2).overlaps(words(2, 2)), "adjacent");
        assert!(!words(0, 0).overlaps(words(0, 4)), "empty");
        // 4-byte references inside an 8-byte value array
        let vr = Span::of(p.cast::<u32>().wrapping_add(1), 1);
        assert!(vr.overlaps(words(0, 1)));
        assert!(!vr.overlaps(words(1, 1)));
        // a count that would overflow the address space saturates
        assert!(Span::of(p, usize::MAX).overlaps(words(3, 1)));
    }

    #[test]
    fn out_pointers_to_one_variable_keep_the_last_write() {
        let mut x = 0u8;
        let p: *mut u8 = &mut x;
        let (a, b) = (out_ptr(p).unwrap(), out_ptr(p).unwrap());
        a.write(1);
        b.write(2);
        assert_eq!(a.read(), 2);
        assert_eq!(x, 2);
        assert!(out_ptr(std::ptr::null_mut::<u8>()).is_err());
        let mut w = [0u64; 2];
        let odd = (w.as_mut_ptr() as *mut u8).wrapping_add(1) as *mut u64;
        assert_eq!(out_ptr(odd).err(), Some("misaligned"));
    }
}
