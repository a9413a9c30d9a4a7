//! fmi2DeSerializeFMUstate on arbitrary bytes (first byte: which model). Whatever is
//! accepted can be restored, stepped and serialized again; whatever is refused leaves the
//! instance usable after Reset. The seed corpus holds valid images, so the fuzzer starts
//! past the checksum; `deserialize_payload` fuzzes the decoder behind it directly.
#![no_main]

use libfuzzer_sys::fuzz_target;
use servo_fmu_fuzz::check_image;

fuzz_target!(|data: &[u8]| {
    let Some((&m, image)) = data.split_first() else {
        return;
    };
    check_image(m as usize, image);
});
