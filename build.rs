//! Builds the C recording logger of the test support (feature `test-support` only; the
//! shipped library has no C code).
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    #[cfg(feature = "test-support")]
    {
        const LOGGER: &str = "src/test_support/recording_logger.c";
        println!("cargo:rerun-if-changed={LOGGER}");
        cc::Build::new()
            .file(LOGGER)
            .warnings(true)
            .compile("servo_test_logger");
    }
}
