//! Shared support for the fuzz targets: a byte reader that turns the fuzzer's input into
//! choices; the logger and the instantiate helper come from the library's test support
//! (feature `test-support`).
#![allow(clippy::missing_safety_doc)]

use servo_fmu::fmi2::types::*;
use servo_fmu::test_support::{self, Recorder};
use std::sync::LazyLock;

/// Reads choices from the fuzz input; past its end every read gives 0.
pub struct Bytes<'a> {
    data: &'a [u8],
}

impl<'a> Bytes<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Bytes { data }
    }
    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }
    pub fn u8(&mut self) -> u8 {
        match self.data.split_first() {
            Some((&b, rest)) => {
                self.data = rest;
                b
            }
            None => 0,
        }
    }
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }
    pub fn u64(&mut self) -> u64 {
        (u64::from(self.u32()) << 32) | u64::from(self.u32())
    }
    pub fn take(&mut self, n: usize) -> &'a [u8] {
        let n = n.min(self.data.len());
        let (a, b) = self.data.split_at(n);
        self.data = b;
        a
    }
    /// A float: mostly interesting values, sometimes raw bits.
    pub fn f64(&mut self) -> f64 {
        const SPECIAL: [f64; 16] = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            1e-4,
            1e-3,
            0.01,
            0.1,
            5e-324,
            1e-300,
            1e300,
            f64::MAX,
            f64::MIN,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        match self.u8() % 4 {
            0 => f64::from_bits(self.u64()),
            1 => (self.u8() as i8) as f64 * 10f64.powi((self.u8() % 24) as i32 - 12),
            _ => SPECIAL[(self.u8() % 16) as usize],
        }
    }
    /// A value reference: usually one of the model's (`n` variables), sometimes any u32.
    pub fn vr(&mut self, n: u32) -> u32 {
        match self.u8() % 8 {
            0 => self.u32(),
            1 => n + u32::from(self.u8() % 4),
            _ => u32::from(self.u8()) % n.max(1),
        }
    }
}

/// Panics inside the FMU that are known, reported and contained (the FMI layer's guard
/// turns them into fmi2Error with an "internal error (panic: ...)" message; the instance
/// works again after fmi2Reset). They do not stop the fuzzer; any other panic does
/// (libFuzzer's hook aborts). Remove an entry once its bug is fixed; `FUZZ_STRICT=1`
/// disables the list.
/// (Empty: the one entry it had, `TimeCache::next` out of range in a deserialized state,
/// is fixed; regression test `time_cache_index_from_a_foreign_image_cannot_panic`.)
pub const KNOWN_CONTAINED_PANICS: &[&str] = &[];

/// Installs (once) a panic hook that lets the known contained panics unwind into the FMI
/// guard and hands every other panic to the previous hook (libFuzzer's: abort).
pub fn allow_known_contained_panics() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        if std::env::var_os("FUZZ_STRICT").is_some() {
            return; // FUZZ_STRICT=1: every panic is a finding (to check a fix)
        }
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            let known = info
                .location()
                .is_some_and(|l| KNOWN_CONTAINED_PANICS.iter().any(|k| l.file().ends_with(k)));
            if !known {
                previous(info);
            }
        }));
    });
}

/// The master's logger of every fuzzed instance: the C recording logger of the library's
/// test support (a real C-variadic function), counting the messages and aborting on a
/// broken logging rule (undeclared category, unescaped `%`, NULL string, empty message).
static RECORDER: LazyLock<Recorder> = LazyLock::new(Recorder::strict_counter);

pub fn callbacks() -> fmi2CallbackFunctions {
    test_support::callbacks(&RECORDER)
}

/// The descriptions of the four models (`MODELS` order), built once: a description holds
/// the Model Exchange dependency lists (768 weights each), which cost about 0.1 s per input
/// in the instrumented build when rebuilt for every input.
pub fn descriptors() -> &'static [servo_model::fmus::FmuDescriptor] {
    static D: LazyLock<Vec<servo_model::fmus::FmuDescriptor>> =
        LazyLock::new(|| servo_model::fmus::MODELS.iter().map(|e| (e.describe)()).collect());
    &D
}

/// Messages with status >= fmi2Error logged so far.
pub fn errors_logged() -> u64 {
    RECORDER.errors()
}

/// Statuses the FMU may return (never Pending: no asynchronous steps).
pub fn valid_status(s: fmi2Status) -> bool {
    (0..=4).contains(&(s as i32))
}

use servo_fmu::fmi2::*;
use std::ffi::{c_char, CString};
use std::ptr::null_mut;

/// An instance of model `m` (index into `MODELS`, modulo).
pub fn instantiate(m: usize, name: &CString) -> fmi2Component {
    let models = servo_model::fmus::MODELS;
    let name = name.to_str().expect("UTF-8 instance name");
    let c = test_support::instantiate(&models[m % models.len()], name, &RECORDER);
    assert!(!c.is_null());
    c
}

/// Reset + initialise + a few steps must work (the instance is usable).
///
/// # Safety
/// `c` is a live instance.
pub unsafe fn assert_usable(c: fmi2Component, h: f64) {
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi2Reset(c), fmi2Status::fmi2OK);
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
        assert!(fmi2ExitInitializationMode(c) as i32 <= 1);
        for k in 0..2 {
            let s = fmi2DoStep(c, k as f64 * h, h, 0);
            assert!(s as i32 <= 1, "step {k}: {s:?}");
        }
    }
}

fn serialize(c: fmi2Component, s: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    // SAFETY: live instance and state; buffer of `size` bytes.
    unsafe {
        assert_eq!(
            fmi2SerializedFMUstateSize(c, s, &mut size),
            fmi2Status::fmi2OK
        );
        let mut out = vec![0u8; size];
        assert_eq!(
            fmi2SerializeFMUstate(c, s, out.as_mut_ptr() as *mut c_char, size),
            fmi2Status::fmi2OK
        );
        out
    }
}

/// Deserializes `image` into an instance of model `m` and checks the outcome.
pub fn check_image(m: usize, image: &[u8]) {
    allow_known_contained_panics();
    let name = CString::new("fuzz").unwrap();
    let c = instantiate(m, &name);
    let mut slot: fmi2FMUstate = null_mut();
    let errors = errors_logged();
    // SAFETY: live instance; `image` holds image.len() bytes.
    let s = unsafe {
        fmi2DeSerializeFMUstate(c, image.as_ptr() as *const c_char, image.len(), &mut slot)
    };
    if s == fmi2Status::fmi2OK {
        assert!(!slot.is_null());
        // serializing the decoded state and decoding that again is a fixed point
        let again = serialize(c, slot);
        let mut slot2: fmi2FMUstate = null_mut();
        // SAFETY: as above.
        unsafe {
            assert_eq!(
                fmi2DeSerializeFMUstate(
                    c,
                    again.as_ptr() as *const c_char,
                    again.len(),
                    &mut slot2
                ),
                fmi2Status::fmi2OK
            );
        }
        assert_eq!(
            serialize(c, slot2),
            again,
            "re-serialization is not a fixed point"
        );
        // SAFETY: live instance and states of it.
        unsafe {
            assert_eq!(fmi2SetFMUstate(c, slot), fmi2Status::fmi2OK);
            let mut t = 0.0;
            let _ = fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t);
            for h in [1e-4, 1e-3] {
                let st = fmi2DoStep(c, t, h, 0);
                assert!(valid_status(st));
                t += h;
            }
            let n = 128u32;
            let vrs: Vec<u32> = (0..n).collect();
            let mut v = vec![0.0; vrs.len()];
            for r in vrs {
                let st = fmi2GetReal(c, &r, 1, v.as_mut_ptr());
                assert!(valid_status(st));
            }
            assert_eq!(fmi2FreeFMUstate(c, &mut slot2), fmi2Status::fmi2OK);
        }
    } else {
        assert_eq!(s, fmi2Status::fmi2Error);
        assert!(slot.is_null());
        assert!(errors_logged() > errors, "refused without an error message");
    }
    // SAFETY: live instance, freed once (with the state in `slot`).
    unsafe {
        assert_usable(c, 1e-3);
        fmi2FreeInstance(c);
    }
}
