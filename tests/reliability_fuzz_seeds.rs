//! The committed seed images of the fuzz corpora (`fuzz/corpus/deserialize/`) still decode:
//! a change of a model's state layout must come with regenerated seeds
//! (`cargo run --release --example fuzz_seeds`).

mod common;

use common::fmu::*;
use std::ffi::c_char;
use std::path::Path;
use std::ptr::null_mut;

fn corpus(target: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/corpus")
        .join(target)
}

#[test]
fn committed_image_seeds_still_decode() {
    let dir = corpus("deserialize");
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return;
    };
    for e in entries {
        let path = e.unwrap().path();
        let bytes = std::fs::read(&path).unwrap();
        let (i, img) = bytes.split_first().unwrap();
        let mut f = Fmu::new(&real_models()[*i as usize % real_models().len()]);
        let mut s: servo_fmu::fmi2::types::fmi2FMUstate = null_mut();
        // SAFETY: live instance; `img` holds img.len() bytes.
        let st = unsafe {
            servo_fmu::fmi2::fmi2DeSerializeFMUstate(
                f.c,
                img.as_ptr() as *const c_char,
                img.len(),
                &mut s,
            )
        };
        assert_eq!(
            st,
            OK,
            "{}: {:?} (regenerate with `cargo run --release --example fuzz_seeds`)",
            path.display(),
            f.rec.all()
        );
        f.free();
    }
}
