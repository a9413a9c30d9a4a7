//! The worked example of docs/architecture.md, in the model layer: the variable table
//! drives Get and Set by value reference, validation names the variable, and the steps
//! follow the exact solution of the damped oscillator.

#[path = "support/spring.rs"]
mod spring;

use servo_model::dyn_model::DynModel;
use servo_model::fmus::{entry, ModelEntry};
use servo_model::model::{Model, ModelError};
use spring::Spring;

static SPRING: ModelEntry = entry::<Spring>();

#[test]
fn the_table_drives_get_and_set_by_value_reference() {
    let mut m: Box<dyn DynModel> = (SPRING.create)();
    let vr = |name: &str| {
        Spring::variables()
            .iter()
            .position(|v| v.meta.name == name)
            .unwrap() as u32
    };
    m.set_real(vr("k"), 400.0).unwrap();
    m.set_real(vr("c"), 0.0).unwrap();
    let mut out = [0.0; 2];
    m.get_reals(&[vr("k"), vr("c")], &mut out).unwrap();
    assert_eq!(out, [400.0, 0.0]);
    assert!(
        m.set_real(vr("x"), 1.0).is_err(),
        "an output is not settable"
    );
    assert!(SPRING.guid().starts_with('{'), "{}", SPRING.guid());
}

#[test]
fn validation_names_the_variable() {
    let s = Spring {
        m: -1.0,
        ..Spring::default()
    };
    match Model::validate(&s) {
        Err(ModelError::InvalidParameter { name, value, .. }) => {
            assert_eq!((name, value), ("m", -1.0))
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_undamped_spring_follows_its_exact_solution() {
    let mut s = Spring {
        c: 0.0,
        ..Spring::default()
    };
    Model::exit_initialization(&mut s, 0.0).unwrap();
    let (h, w) = (0.01, (s.k / s.m).sqrt());
    for k in 0..100 {
        Model::do_step(&mut s, k as f64 * h, h).unwrap();
    }
    let exact = s.x_start * (w * 1.0).cos();
    assert!((s.x - exact).abs() < 1e-9, "x(1) = {} vs {exact}", s.x);
}
