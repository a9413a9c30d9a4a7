//! The postcard decoder and validation behind the image checks: the fuzz payload is wrapped
//! in a valid header (magic, version, the model's GUID, length, checksum), so every input
//! reaches `decode_payload` and `DynModel::deserialize_from`.
#![no_main]

use libfuzzer_sys::fuzz_target;
use servo_fmu::fmi_core::snapshot::encode_image;
use servo_fmu_fuzz::check_image;

fuzz_target!(|data: &[u8]| {
    let Some((&m, payload)) = data.split_first() else {
        return;
    };
    let models = servo_model::fmus::MODELS;
    let entry = &models[m as usize % models.len()];
    let image = encode_image(entry.guid(), payload);
    check_image(m as usize, &image);
});
