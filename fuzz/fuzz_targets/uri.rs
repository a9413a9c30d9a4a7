//! The resource-URI parser on arbitrary bytes: never panics; whatever it accepts is an
//! absolute path without NUL, and percent-encoding that path again parses to the same path.
#![no_main]

use libfuzzer_sys::fuzz_target;
use servo_fmu::fmi_core::uri::parse_file_uri;

fuzz_target!(|data: &[u8]| {
    // a C string ends at its first NUL: that is all the FMU ever sees
    let data = data.split(|&b| b == 0).next().unwrap_or_default();
    let Ok(p) = parse_file_uri(data) else {
        return;
    };
    let path = p.as_bytes();
    assert!(path.starts_with(b"/"), "not absolute: {path:?}");
    assert!(!path.contains(&0), "NUL in {path:?}");
    let _ = p.to_native();
    let _ = p.windows_form();
    // round trip: encode every byte that is not unreserved or '/', ':'
    let mut uri = b"file://".to_vec();
    for &b in path {
        if b.is_ascii_alphanumeric() || b"-._~/:".contains(&b) {
            uri.push(b);
        } else {
            uri.extend_from_slice(format!("%{b:02X}").as_bytes());
        }
    }
    let again = parse_file_uri(&uri).unwrap_or_else(|e| panic!("{uri:?} from {path:?}: {e}"));
    assert_eq!(again.as_bytes(), path, "round trip of {uri:?}");
});
