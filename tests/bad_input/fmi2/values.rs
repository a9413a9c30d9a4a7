//! FMI 2.0: values of every input and parameter (non-finite, denormal, huge, just outside
//! the declared bounds; Integers and Booleans), every outcome defined.

use super::*;
use servo_fmu::test_support::matrix::Matrix;
use servo_model::fmus::VarDescription as Variable;
use servo_model::variables::{Causality, VarType};

const NON_FINITE: [f64; 3] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
/// Legal floats that stress the models: denormals, huge, signed zero.
const EXTREME: [f64; 9] = [
    5e-324,
    -5e-324,
    1e-310,
    f64::MIN_POSITIVE,
    1e300,
    -1e300,
    f64::MAX,
    f64::MIN,
    -0.0,
];

fn below(x: f64) -> f64 {
    if x == 0.0 {
        -5e-324
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() - 1)
    } else {
        f64::from_bits(x.to_bits() + 1)
    }
}
fn above(x: f64) -> f64 {
    -below(-x)
}

/// After Set(vr = v) in state Instantiated (parameters) or StepComplete (inputs) succeeded:
/// initialise if needed and run; every outcome must be defined.
fn run_defined(fmu: &mut Fmu, initialised: bool, steps: usize) -> Result<(), String> {
    if !initialised {
        fmu.rec.clear();
        let s = [fmu.setup(), fmu.enter(), fmu.exit()];
        if s[2] == ERROR {
            let msg = fmu.rec.last().message;
            ensure(
                fmu.rec.last().status == ERROR && msg.starts_with("fmi2ExitInitializationMode: "),
                || format!("ExitInit Error without a message: {:?}", fmu.rec.all()),
            )?;
            if msg.contains("invalid parameter") {
                let names: Vec<&str> = fmu
                    .desc
                    .variables
                    .iter()
                    .filter(|v| v.meta.causality == Causality::Parameter)
                    .map(|v| v.meta.name)
                    .collect();
                ensure(names.iter().any(|n| msg.contains(n)), || {
                    format!("the message names no FMI parameter: '{msg}'")
                })?;
            }
            return face::in_error(fmu);
        }
        ensure(s.iter().all(|&s| s <= WARNING), || {
            format!("init gave {s:?}")
        })?;
        outputs_defined(fmu)?;
    }
    for k in 0..steps {
        fmu.rec.clear();
        let s = fmu.step(fmu.h);
        match s {
            OK | WARNING => {
                if s == WARNING {
                    ensure(fmu.rec.all().iter().any(|r| r.status == WARNING), || {
                        "Warning without a message".into()
                    })?;
                }
                let bad = fmu.non_finite_outputs();
                ensure(bad.is_empty(), || {
                    format!("step {k} gave {s:?} with non-finite outputs {bad:?}")
                })?;
            }
            DISCARD => {
                ensure(fmu.rec.all().iter().any(|r| r.status == DISCARD), || {
                    "Discard without a message".into()
                })?;
                ensure(fmu.terminated_flag() == Some(true), || {
                    "Discard without fmi2Terminated".into()
                })?;
                return outputs_defined(fmu);
            }
            _ => {
                ensure(
                    s == ERROR && fmu.rec.all().iter().any(|r| r.status == ERROR),
                    || format!("step {k}: {s:?} {:?}", fmu.rec.all()),
                )?;
                return Ok(());
            }
        }
    }
    Ok(())
}

/// GetReal of every output: non-finite values only with fmi2Warning and a message.
fn outputs_defined(fmu: &Fmu) -> Result<(), String> {
    let vrs = fmu.outputs();
    fmu.rec.clear();
    let (s, v) = fmu.get_real(&vrs);
    let bad: Vec<_> = vrs
        .iter()
        .zip(&v)
        .filter(|(_, x)| !x.is_finite())
        .map(|(&r, x)| format!("{} = {x}", fmu.name_of(r)))
        .collect();
    if bad.is_empty() {
        ensure(s <= WARNING, || {
            format!("GetReal of the outputs gave {s:?}")
        })
    } else {
        ensure(
            s == WARNING && fmu.rec.contains("is not a finite number"),
            || format!("non-finite outputs {bad:?} returned with {s:?} and no message"),
        )
    }
}

/// Non-finite values: refused in every phase where the variable is settable; a refused Set
/// changes nothing.
fn real_non_finite(m: &mut Matrix, fmu: &mut Fmu, v: &Variable) {
    let name = v.meta.name;
    let input = v.meta.causality == Causality::Input;
    let phases: &[&str] = if input {
        &["Instantiated", "StepComplete"]
    } else {
        &["Instantiated"]
    };
    for &x in &NON_FINITE {
        for phase in phases {
            fmu.reset();
            if *phase == "StepComplete" {
                fmu.init();
            }
            let before = if *phase == "StepComplete" {
                fmu.get_real(&[v.vr]).1[0]
            } else {
                0.0
            };
            fmu.rec.clear();
            let s = fmu.set_real(&[v.vr], &[x]);
            let mut r = ensure(s == ERROR, || format!("{s:?}")).and_then(|_| {
                logged_error(
                    fmu,
                    "fmi2SetReal",
                    &format!("{name} (vr {}) = {x}: not a finite number", v.vr),
                )
            });
            if r.is_ok() && *phase == "StepComplete" {
                let after = fmu.get_real(&[v.vr]).1[0];
                r = ensure(after.to_bits() == before.to_bits(), || {
                    format!("changed to {after}")
                });
            }
            let r = r
                .and_then(|_| face::in_error(fmu))
                .and_then(|_| fmu.usable(2));
            m.case(
                "fmi2SetReal",
                format!("{} {name} = {x} in {phase}", fmu.id()),
                r,
            );
        }
    }
}

/// Legal extreme floats (a defined outcome) and the floats just outside the bounds
/// (refused).
fn real_legal_and_bounds(m: &mut Matrix, fmu: &mut Fmu, v: &Variable) {
    let name = v.meta.name;
    let input = v.meta.causality == Causality::Input;
    let mut values: Vec<f64> = EXTREME.to_vec();
    values.extend(v.meta.min.map(|x| [x, below(x)]).into_iter().flatten());
    values.extend(v.meta.max.map(|x| [x, above(x)]).into_iter().flatten());
    for x in values {
        fmu.reset();
        if input {
            fmu.init();
        }
        fmu.rec.clear();
        let s = fmu.set_real(&[v.vr], &[x]);
        let low = v.meta.min.is_some_and(|lo| x < lo);
        let out_of_bounds = low || v.meta.max.is_some_and(|hi| x > hi);
        let r = if out_of_bounds {
            let bound = if low {
                "below its min"
            } else {
                "above its max"
            };
            refused(
                fmu,
                s,
                "fmi2SetReal",
                &format!("{name} (vr {}) = {x} is {bound}", v.vr),
            )
        } else {
            ensure(s == OK, || format!("Set gave {s:?}: {:?}", fmu.rec.all()))
                .and_then(|_| run_defined(fmu, input, 10))
        };
        let r = r.and_then(|_| fmu.usable(2));
        let f = if out_of_bounds {
            "fmi2SetReal"
        } else {
            "fmi2ExitInitializationMode+fmi2DoStep"
        };
        m.case(f, format!("{} {name} = {x:e}", fmu.id()), r);
    }
}

fn integer(m: &mut Matrix, fmu: &mut Fmu, v: &Variable) {
    let name = v.meta.name;
    for x in [0, -1, 1, 2, 256, 257, 1 << 20, i32::MAX, i32::MIN] {
        fmu.reset();
        fmu.rec.clear();
        let s = fmu.set_integer(&[v.vr], &[x]);
        let xf = f64::from(x);
        let below = v.meta.min.is_some_and(|lo| xf < lo);
        let above = v.meta.max.is_some_and(|hi| xf > hi);
        let r = if below || above {
            let bound = if below {
                "below its min"
            } else {
                "above its max"
            };
            refused(
                fmu,
                s,
                "fmi2SetInteger",
                &format!("{name} (vr {}) = {x} is {bound}", v.vr),
            )
        } else {
            ensure(s == OK, || format!("Set gave {s:?}")).and_then(|_| run_defined(fmu, false, 3))
        };
        let r = r.and_then(|_| fmu.usable(2));
        m.case("fmi2SetInteger", format!("{} {name} = {x}", fmu.id()), r);
    }
}

fn boolean(m: &mut Matrix, fmu: &mut Fmu, v: &Variable) {
    for x in [0, 1, 2, -1, i32::MIN] {
        fmu.reset();
        let s = fmu.set_boolean(&[v.vr], &[x]);
        let r = ensure(s == OK, || format!("Set gave {s:?}"))
            .and_then(|_| run_defined(fmu, false, 3))
            .and_then(|_| fmu.usable(2));
        m.case(
            "fmi2SetBoolean",
            format!("{} {} = {x}", fmu.id(), v.meta.name),
            r,
        );
    }
}

#[test]
fn values_of_every_input_and_parameter() {
    let mut m = Matrix::default();
    for e in real_models() {
        let mut fmu = Fmu::new(e);
        let vars: Vec<_> = fmu.desc.variables.clone();
        for v in &vars {
            if !matches!(v.meta.causality, Causality::Input | Causality::Parameter) {
                continue;
            }
            match v.var_type {
                VarType::Real => {
                    real_non_finite(&mut m, &mut fmu, v);
                    real_legal_and_bounds(&mut m, &mut fmu, v);
                }
                VarType::Integer => integer(&mut m, &mut fmu, v),
                VarType::Boolean => boolean(&mut m, &mut fmu, v),
            }
        }
    }
    m.finish_face(
        Fmu::VERSION,
        Fmu::CLASSES,
        "values of every input and parameter (non-finite, denormal, huge, bounds)",
    );
}
