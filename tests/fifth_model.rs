//! The worked example of docs/architecture.md through the C ABI: the model written
//! against the model layer only is instantiated by its GUID from a registry, initialized
//! and stepped with fmi2DoStep, and read with fmi2GetReal, like the four FMU models.

#[path = "../servo-model/tests/support/spring.rs"]
mod spring;

mod common;

use common::fmu::Fmu;
use servo_fmu::fmi2::types::fmi2Status;
use servo_model::fmus::{entry, ModelEntry};
use spring::Spring;

static SPRING: ModelEntry = entry::<Spring>();

#[test]
fn the_fifth_model_runs_through_the_c_abi() {
    let mut fmu = Fmu::new(&SPRING);
    let (k, c) = (fmu.vr_of("k"), fmu.vr_of("c"));
    assert_eq!(fmu.set_real(&[k, c], &[400.0, 0.0]), fmi2Status::fmi2OK);
    assert_eq!(fmu.setup(), fmi2Status::fmi2OK);
    assert_eq!(fmu.enter(), fmi2Status::fmi2OK);
    assert_eq!(fmu.exit(), fmi2Status::fmi2OK);
    for _ in 0..50 {
        assert_eq!(fmu.step(0.01), fmi2Status::fmi2OK);
    }
    // x(0.5) = x_start cos(20 * 0.5) for the undamped spring with k/m = 400
    let x = fmu.real(fmu.vr_of("x"));
    let exact = 0.01 * 10.0_f64.cos();
    assert!((x - exact).abs() < 1e-8, "x = {x} vs {exact}");
    // bad input is refused naming the variable, as for every model
    assert_eq!(
        fmu.set_real(&[fmu.vr_of("x")], &[1.0]),
        fmi2Status::fmi2Error
    );
    assert!(fmu.rec.contains("x"), "{:?}", fmu.rec.all());
}
