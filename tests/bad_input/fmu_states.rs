//! Shared class: FMU states that are not this instance's (another model's, another
//! instance's, zeroed memory, misaligned) and serialized images that are not one of this
//! model (another model's, empty, truncated, extended, corrupted), and buffers too small.

use crate::face::{refused, Face, Status};
use servo_fmu::test_support::matrix::{ensure, Matrix};
use std::ffi::c_void;
use std::ptr::null_mut;

pub fn foreign_fmu_states_and_images<F: Face>() {
    let mut m = Matrix::default();
    let models = F::models();
    for (i, model) in models.iter().enumerate() {
        let mode = F::modes()[0];
        let mut twin = F::open(model, mode);
        let mut other = F::open(&models[(i + 1) % models.len()], mode);
        twin.initialize();
        other.initialize();
        let mut twin_args = twin.args();
        let mut other_args = other.args();
        let twin_state = F::fmu_state(&mut twin_args).state;
        let other_state = F::fmu_state(&mut other_args);
        let other_image = (other_state.state, other_state.image.clone());
        foreign_states::<F>(&mut m, model, twin_state, &other_image);
        foreign_images::<F>(&mut m, model, &other_image.1);
    }
    m.finish_face(F::VERSION, F::CLASSES, "foreign FMU states and images");
}

fn foreign_states<F: Face>(
    m: &mut Matrix,
    model: &F::Model,
    twin_state: *mut c_void,
    (other_state, other_image): &(*mut c_void, Vec<u8>),
) {
    let id = F::model_id(model);
    let mut fake = vec![0u64; 64];
    let fake_state = fake.as_mut_ptr() as *mut c_void;
    // SAFETY: one byte into a live allocation.
    let misaligned = unsafe { (fake.as_mut_ptr() as *mut u8).add(1) } as *mut c_void;
    let [_, _, free, _, serialize, _] = F::FMU_STATE_FNS;
    let mut k = F::open(model, F::modes()[0]);
    for f in F::FMU_STATE_FNS {
        let another_model = if f == free {
            "another instance"
        } else {
            "another model"
        };
        for (label, state, needle) in [
            ("of another model", *other_state, another_model),
            ("zeroed memory", fake_state, "not an FMU state of this FMU"),
            ("misaligned", misaligned, "not an FMU state of this FMU"),
            ("of another instance", twin_state, ""),
        ] {
            k.initialize();
            let mut a = k.args();
            let st = F::fmu_state(&mut a);
            st.state = state;
            st.slot = state; // Get and Deserialize overwrite the state given
            if f == serialize && label == "of another model" {
                st.image = vec![0; other_image.len()];
                st.size = other_image.len();
            }
            let from = k.mark();
            let s = k.call(f, &mut a);
            let r = if label == "of another instance" {
                // other instances of the same model may use (not free) a state
                if f == free {
                    refused(&mut k, from, s, f, &["created by another instance"])
                } else {
                    ensure(s == Status::Ok, || format!("{s:?}")).and_then(|_| k.recover())
                }
            } else {
                refused(&mut k, from, s, f, &[needle])
            };
            m.case(f, format!("{id} state {label}"), r);
        }
    }
    assert!(
        fake.iter().all(|&w| w == 0),
        "nothing written into the fake state"
    );
}

fn bad_images(own: &[u8], other: &[u8]) -> Vec<(String, Vec<u8>, &'static str)> {
    let mut images: Vec<(String, Vec<u8>, &str)> = vec![
        ("of another model".into(), other.to_vec(), "another model"),
        (
            "empty".into(),
            vec![],
            "refused a serialized state of 0 bytes",
        ),
        (
            "one byte more".into(),
            [own, &[0]].concat(),
            "length mismatch",
        ),
        ("junk".into(), vec![0xa5; own.len()], "bad magic"),
    ];
    for cut in [1, 8, 12, 16, 40, own.len() / 2, own.len() - 1] {
        images.push((format!("first {cut} bytes"), own[..cut].to_vec(), "refused"));
    }
    for at in [0, 9, 13, 20, own.len() / 2, own.len() - 1] {
        let mut bad = own.to_vec();
        bad[at] ^= 0x10;
        images.push((format!("byte {at} flipped"), bad, "refused"));
    }
    images
}

fn foreign_images<F: Face>(m: &mut Matrix, model: &F::Model, other: &[u8]) {
    let id = F::model_id(model);
    let [_, _, _, _, serialize, deserialize] = F::FMU_STATE_FNS;
    let mut k = F::open(model, F::modes()[0]);
    k.initialize();
    let own = F::fmu_state(&mut k.args()).image.clone();
    for (label, image, needle) in bad_images(&own, other) {
        k.initialize();
        let mut a = k.args();
        let st = F::fmu_state(&mut a);
        st.size = image.len();
        st.image = image;
        st.slot = null_mut();
        let from = k.mark();
        let s = k.call(deserialize, &mut a);
        let created = F::fmu_state(&mut a).slot;
        let r = refused(&mut k, from, s, deserialize, &[needle])
            .and_then(|_| ensure(created.is_null(), || "a state was created".into()));
        m.case(deserialize, format!("{id} image {label}"), r);
    }
    // Serialize into a buffer smaller than the state (a larger one is accepted:
    // tests/c_boundary.rs)
    for delta in [1, 8] {
        k.initialize();
        let mut a = k.args();
        let st = F::fmu_state(&mut a);
        st.size -= delta;
        st.image.truncate(st.size);
        let from = k.mark();
        let s = k.call(serialize, &mut a);
        let r = refused(
            &mut k,
            from,
            s,
            serialize,
            &["is smaller than the serialized state"],
        );
        m.case(serialize, format!("{id} size -{delta}"), r);
    }
}
