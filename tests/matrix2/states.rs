//! Class 5 of the FMI 2.0 bad-input matrix: every call in every state.
//! (A module of `tests/reliability_matrix.rs`.)

use super::*;

// ===== class 5: every call in every state =================================================

const STATES: [&str; 6] = [
    "Instantiated",
    "InitializationMode",
    "StepComplete",
    "StepFailed",
    "Terminated",
    "Error",
];

/// The checklist's state table (section 2), written out independently of `state.rs`:
/// one character per state of [`STATES`]: X legal, - illegal.
fn legal(f: &str) -> &'static str {
    match f {
        "fmi2SetDebugLogging" | "fmi2FreeInstance" | "fmi2Reset" => "XXXXXX",
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => "X-----",
        "fmi2ExitInitializationMode" => "-X----",
        "fmi2Terminate" => "--XX--",
        "fmi2GetReal" | "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetString" => "-XXXXX",
        "fmi2SetReal" | "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString" => "XXX---",
        "fmi2GetFMUstate"
        | "fmi2SetFMUstate"
        | "fmi2FreeFMUstate"
        | "fmi2SerializedFMUstateSize"
        | "fmi2SerializeFMUstate"
        | "fmi2DeSerializeFMUstate" => "XXXXXX",
        "fmi2GetDirectionalDerivative" => "-XXXXX",
        "fmi2SetRealInputDerivatives" => "XXX---",
        "fmi2GetRealOutputDerivatives" => "--XXXX",
        "fmi2DoStep" => "--X---",
        "fmi2CancelStep" => "------",
        "fmi2GetStatus"
        | "fmi2GetRealStatus"
        | "fmi2GetIntegerStatus"
        | "fmi2GetBooleanStatus"
        | "fmi2GetStringStatus" => "--XXX-",
        "fmi2GetTypesPlatform" => "XXXXXX",
        // Model Exchange functions: legal in no Co-Simulation state (the ME table is
        // checked in tests/me_model_exchange.rs)
        "fmi2EnterEventMode"
        | "fmi2NewDiscreteStates"
        | "fmi2EnterContinuousTimeMode"
        | "fmi2CompletedIntegratorStep"
        | "fmi2SetTime"
        | "fmi2SetContinuousStates"
        | "fmi2GetDerivatives"
        | "fmi2GetEventIndicators"
        | "fmi2GetContinuousStates"
        | "fmi2GetNominalsOfContinuousStates" => "------",
        _ => panic!("{f}"),
    }
}

/// Drives `fmu` into a StepFailed state: the models' own failure modes with extreme (legal)
/// inputs or gains.
fn enter_step_failed(fmu: &mut Fmu) -> bool {
    fmu.reset();
    let find = |fmu: &Fmu, n: &str| {
        fmu.desc
            .variables
            .iter()
            .find(|v| v.meta.name == n)
            .map(|v| v.vr)
    };
    let input = ["F_load", "x_meas"].into_iter().find_map(|n| find(fmu, n));
    if let Some(vr) = input {
        fmu.init();
        fmu.set_real(&[vr], &[1e300]);
        return (0..50).any(|_| fmu.step(fmu.h) == DISCARD);
    }
    // no input: a legal but extreme parameter (at the max of its declared range: a flow
    // error or a reference far beyond the constraints) drives an error across its barrier
    for n in [
        "disturbance.w_amp",
        "reference.Ad",
        "adapt.Theta1",
        "gain.gamma1",
    ] {
        let Some(vr) = find(fmu, n) else { continue };
        let x = fmu.desc.variables[vr as usize].meta.max.unwrap_or(1e300);
        fmu.reset();
        fmu.set_real(&[vr], &[x]);
        if [fmu.setup(), fmu.enter(), fmu.exit()]
            .iter()
            .all(|&s| s <= WARNING)
            && (0..50).any(|_| fmu.step(fmu.h) == DISCARD)
        {
            return true;
        }
    }
    false
}

fn enter(fmu: &mut Fmu, state: &str) {
    fmu.reset();
    match state {
        "Instantiated" => {}
        "InitializationMode" => {
            fmu.setup();
            fmu.enter();
        }
        "StepFailed" => assert!(enter_step_failed(fmu), "{}: no StepFailed", fmu.id()),
        _ => {
            fmu.init();
            fmu.step(fmu.h);
            match state {
                "Terminated" => assert_eq!(fmu.terminate(), OK),
                "Error" => assert_eq!(fmu.step(-1.0), ERROR),
                _ => {}
            }
        }
    }
}

#[test]
fn every_call_in_every_state() {
    // the independent table agrees with the layer's table
    let by_name = |n: &str| {
        Function::ALL
            .iter()
            .copied()
            .find(|f| f.fmi2().name == n && !f.fmi2().cs.is_empty())
    };
    let ms = [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepComplete,
        MachineState::StepFailed,
        MachineState::Terminated,
        MachineState::Error,
    ];
    for f in funcs() {
        if let Some(func) = by_name(f) {
            let func: Function = func;
            for (i, s) in ms.iter().enumerate() {
                assert_eq!(
                    func.fmi2().cs.contains(*s),
                    legal(f).as_bytes()[i] == b'X',
                    "{f} in {s}"
                );
            }
        }
    }
    let mut m = Matrix::default();
    let mut models: Vec<&'static ModelEntry> = real_models().iter().collect();
    models.push(&TOY);
    for e in models {
        let mut fmu = Fmu::new(e);
        for f in funcs() {
            for (i, state) in STATES.iter().enumerate() {
                if std::ptr::eq(e, &TOY) && *state == "StepFailed" {
                    // the toy's barrier: y_max small
                    fmu.reset();
                    fmu.set_real(&[vr::Y_MAX], &[0.01]);
                    fmu.init();
                    fmu.set_real(&[vr::U], &[50.0]);
                    assert_eq!(fmu.step(0.1), DISCARD, "{:?}", fmu.rec.all());
                } else {
                    fmu.init();
                    fmu.step(fmu.h);
                    // a state and its image taken in StepComplete, valid in every state
                    let mut a = Args::valid(&mut fmu);
                    enter(&mut fmu, state);
                    run_state_case(
                        &mut m,
                        &mut fmu,
                        f,
                        state,
                        legal(f).as_bytes()[i] == b'X',
                        &mut a,
                    );
                    continue;
                }
                let mut a = Args::valid(&mut fmu);
                run_state_case(
                    &mut m,
                    &mut fmu,
                    f,
                    state,
                    legal(f).as_bytes()[i] == b'X',
                    &mut a,
                );
            }
        }
    }
    m.finish("every call in every state");
}

fn run_state_case(
    m: &mut Matrix,
    fmu: &mut Fmu,
    f: &'static str,
    state: &str,
    is_legal: bool,
    a: &mut Args,
) {
    a.nvr = 0; // legality only; values are class 3 and 4
    a.kind = if f == "fmi2GetBooleanStatus" {
        fmi2Terminated
    } else {
        fmi2LastSuccessfulTime
    };
    let label = format!("{} in {state}", fmu.id());
    fmu.rec.clear();
    let s = call(fmu.c, fmu.t, f, a);
    if f == "fmi2FreeInstance" {
        fmu.c = null_mut();
        *fmu = Fmu::new(fmu.entry);
        m.case(f, label, Ok(()));
        return;
    }
    let illegal_logged = fmu.rec.contains("illegal call in state");
    // the derivative functions: capabilities of some models only (their metadata)
    let unsupported = match f {
        "fmi2GetDirectionalDerivative" => !fmu.desc.directional_derivatives,
        "fmi2CancelStep" => true,
        "fmi2SetRealInputDerivatives" => fmu.desc.input_derivative_order == 0,
        "fmi2GetRealOutputDerivatives" => fmu.desc.output_derivative_order == 0,
        _ => false,
    };
    let r = if unsupported {
        // capabilities this FMU does not offer: fmi2Error in every state (the state check
        // would not make the answer more useful)
        logged_error(fmu, f, "not supported by this FMU")
            .and_then(|_| ensure(s == ERROR, || format!("{s:?}")))
            .and_then(|_| in_error_state(fmu))
    } else if is_legal {
        let expected: &[fmi2Status] = match f {
            "fmi2GetStatus" | "fmi2GetIntegerStatus" | "fmi2GetStringStatus" => &[DISCARD],
            "fmi2ExitInitializationMode" | "fmi2DoStep" => &[OK, WARNING],
            _ => &[OK],
        };
        ensure(!illegal_logged && expected.contains(&s), || {
            format!("legal call gave {s:?}: {:?}", fmu.rec.all())
        })
        .and_then(|_| {
            if s == ERROR {
                logged_error(fmu, f, "not supported")
            } else {
                Ok(())
            }
        })
    } else {
        ensure(s == ERROR, || format!("illegal call gave {s:?}"))
            .and_then(|_| logged_error(fmu, f, &format!("illegal call in state {state}")))
            .and_then(|_| in_error_state(fmu))
    };
    m.case(f, label, r.and_then(|_| fmu.usable(2)));
}
