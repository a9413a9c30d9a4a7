//! Writes the seed corpora of the fuzz targets: valid FMU-state images and payloads of every
//! model (so that the fuzzer starts past the checksum), call sequences that run a model
//! through its life cycle, and resource URIs.
//!
//! `cargo run --release --example fuzz_seeds [DIR]` (default DIR: `fuzz/corpus`, the
//! committed seeds); scripts/fuzz.sh writes fresh ones to target/fuzz-corpus before every
//! run, so a change of a model's state layout never sends the fuzzer back to the checksum.

#[path = "../tests/common/mod.rs"]
mod common;

use common::fmu::*;
use std::ffi::c_char;
use std::path::{Path, PathBuf};
use std::ptr::null_mut;

/// `<DIR>/<target>`: DIR from the first argument, default `fuzz/corpus` (the committed seeds).
fn corpus(target: &str) -> PathBuf {
    let dir = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus"));
    dir.join(target)
}

/// The image of model `i` after initialisation and `steps` steps.
fn image(i: usize, steps: usize) -> Vec<u8> {
    let mut f = Fmu::new(&real_models()[i]);
    f.init();
    for _ in 0..steps {
        assert!(f.step(f.h) <= WARNING);
    }
    let mut s: servo_fmu::fmi2::types::fmi2FMUstate = null_mut();
    let mut size = 0;
    // SAFETY: live instance and state; buffer of `size` bytes.
    unsafe {
        assert_eq!(servo_fmu::fmi2::fmi2GetFMUstate(f.c, &mut s), OK);
        assert_eq!(
            servo_fmu::fmi2::fmi2SerializedFMUstateSize(f.c, s, &mut size),
            OK
        );
        let mut out = vec![0u8; size];
        assert_eq!(
            servo_fmu::fmi2::fmi2SerializeFMUstate(f.c, s, out.as_mut_ptr() as *mut c_char, size),
            OK
        );
        out
    }
}

fn payload(i: usize, img: &[u8]) -> Vec<u8> {
    let guid_len = real_models()[i].guid().len();
    img[40 + guid_len..].to_vec()
}

/// A call sequence for the `fmi_calls` target (see its decoder): instantiate model `m` in
/// slot 0, set up, initialise, step, take / serialize / deserialize / restore a state.
fn life_cycle(m: u8) -> Vec<u8> {
    let mut v = vec![0, 0, m, 1, 1, 2, 0, 0, 0, 0, 0, 0, 0, 3, 0, 4, 0];
    for _ in 0..5 {
        v.extend_from_slice(&[7, 0, 2, 1, 0]);
    }
    v.extend_from_slice(&[
        16, 0, 1, 19, 0, 0, 1, 20, 0, 1, 0, 1, 1, 17, 0, 0, 6, 0, 5, 0,
    ]);
    v
}

fn main() {
    for (t, _) in [
        ("deserialize", 0),
        ("deserialize_payload", 0),
        ("fmi_calls", 0),
        ("uri", 0),
    ] {
        std::fs::create_dir_all(corpus(t)).unwrap();
    }
    for i in 0..real_models().len() {
        for steps in [0, 20] {
            let img = image(i, steps);
            let id = real_models()[i].model_identifier;
            std::fs::write(
                corpus("deserialize").join(format!("{id}-{steps}")),
                [&[i as u8][..], &img].concat(),
            )
            .unwrap();
            std::fs::write(
                corpus("deserialize_payload").join(format!("{id}-{steps}")),
                [&[i as u8][..], &payload(i, &img)].concat(),
            )
            .unwrap();
        }
        std::fs::write(
            corpus("fmi_calls").join(format!("life-cycle-{i}")),
            life_cycle(i as u8),
        )
        .unwrap();
    }
    for (n, u) in [
        ("plain", "file:///tmp/fmu/resources"),
        ("short", "file:/tmp/x"),
        ("localhost", "file://localhost/tmp/x/"),
        ("windows", "file:///C:/Users/a%20b/resources"),
        ("encoded", "file:///tmp/%7Bguid%7D/r%C3%A9s%23x?q#f"),
        ("bad", "file:///bad%zz"),
    ] {
        std::fs::write(corpus("uri").join(n), u).unwrap();
    }
}
