//! The Model Exchange state machine: every call in every state against an independent copy of the standard table; CS and ME instances refuse each other functions.

use super::*;

/// The ME states the tests reach, in this order.
const STATES: [&str; 6] = [
    "Instantiated",
    "InitializationMode",
    "EventMode",
    "ContinuousTimeMode",
    "Terminated",
    "Error",
];

/// FMI 2.0 section 3.2.3, written out independently of the operation table (`src/operations.rs`): one character per
/// state of [`STATES`], X legal.
fn legal(f: &str) -> &'static str {
    match f {
        "fmi2SetDebugLogging"
        | "fmi2Reset"
        | "fmi2GetFMUstate"
        | "fmi2SetFMUstate"
        | "fmi2FreeFMUstate"
        | "fmi2SerializedFMUstateSize"
        | "fmi2SerializeFMUstate"
        | "fmi2DeSerializeFMUstate" => "XXXXXX",
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => "X-----",
        "fmi2ExitInitializationMode" => "-X----",
        "fmi2Terminate" => "--XX--",
        "fmi2GetReal" | "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetString" => "-XXXXX",
        "fmi2SetReal" => "XXXX--",
        "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString" => "XXX---",
        "fmi2GetDirectionalDerivative" => "-XXXXX",
        "fmi2EnterEventMode" => "---X--",
        "fmi2NewDiscreteStates" | "fmi2EnterContinuousTimeMode" => "--X---",
        "fmi2CompletedIntegratorStep" | "fmi2SetContinuousStates" => "---X--",
        "fmi2SetTime" => "--XX--",
        "fmi2GetDerivatives" | "fmi2GetEventIndicators" | "fmi2GetContinuousStates" => "-XXXXX",
        "fmi2GetNominalsOfContinuousStates" => "XXXXXX",
        // Co-Simulation only
        "fmi2SetRealInputDerivatives"
        | "fmi2GetRealOutputDerivatives"
        | "fmi2DoStep"
        | "fmi2CancelStep"
        | "fmi2GetStatus"
        | "fmi2GetRealStatus"
        | "fmi2GetIntegerStatus"
        | "fmi2GetBooleanStatus"
        | "fmi2GetStringStatus" => "------",
        other => panic!("{other}"),
    }
}

fn me_state(name: &str) -> MachineState {
    match name {
        "Instantiated" => MachineState::Instantiated,
        "InitializationMode" => MachineState::InitializationMode,
        "EventMode" => MachineState::EventMode,
        "ContinuousTimeMode" => MachineState::ContinuousTimeMode,
        "Terminated" => MachineState::Terminated,
        _ => MachineState::Error,
    }
}

/// The functions that take an instance (all exports but these three).
fn instance_functions() -> impl Iterator<Item = &'static str> {
    EXPORTED_FUNCTIONS.iter().copied().filter(|f| {
        !matches!(
            *f,
            "fmi2Instantiate" | "fmi2GetVersion" | "fmi2GetTypesPlatform" | "fmi2FreeInstance"
        )
    })
}

#[test]
fn the_layers_me_table_is_the_standards() {
    for f in instance_functions() {
        let func: Function = *Function::ALL
            .iter()
            .find(|g| g.fmi2().name == f)
            .unwrap_or_else(|| panic!("{f} has no row"));
        for (i, s) in STATES.iter().enumerate() {
            assert_eq!(
                func.fmi2().me.contains(me_state(s)),
                legal(f).as_bytes()[i] == b'X',
                "{f} in {s}"
            );
        }
    }
}

/// Drives a fresh ME instance into `state`.
fn enter(inst: &mut Inst, state: &str) {
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi2Reset(inst.c), OK);
        match state {
            "Instantiated" => {}
            "InitializationMode" => {
                assert_eq!(fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0), OK);
                assert_eq!(fmi2EnterInitializationMode(inst.c), OK);
            }
            _ => {
                inst.init();
                match state {
                    "EventMode" => {}
                    "ContinuousTimeMode" => inst.enter_ctm(),
                    "Terminated" => assert_eq!(fmi2Terminate(inst.c), OK),
                    _ => assert_eq!(fmi2SetTime(inst.c, f64::NAN), ERROR),
                }
            }
        }
    }
}

/// Calls `f` with harmless arguments (`nvr = 0`, state arrays of the right size).
fn call(inst: &mut Inst, f: &str, state: fmi2FMUstate, image: &[u8]) -> fmi2Status {
    let c = inst.c;
    let mut x = vec![0.0; inst.nx()];
    let x0 = vec![0.0; inst.nx()];
    let mut z = vec![0.0; inst.nz()];
    let (mut i, mut r, mut st) = (0i32, 0.0f64, OK);
    let mut sp: fmi2String = null();
    let mut slot: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    let mut info = fmi2EventInfo::default();
    let mut img = image.to_vec();
    // SAFETY: every pointer points to live memory with room for the announced counts.
    unsafe {
        match f {
            "fmi2SetDebugLogging" => fmi2SetDebugLogging(c, 1, 0, null()),
            "fmi2SetupExperiment" => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
            "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
            "fmi2Terminate" => fmi2Terminate(c),
            "fmi2Reset" => fmi2Reset(c),
            "fmi2GetReal" => fmi2GetReal(c, null(), 0, null_mut()),
            "fmi2GetInteger" => fmi2GetInteger(c, null(), 0, null_mut()),
            "fmi2GetBoolean" => fmi2GetBoolean(c, null(), 0, null_mut()),
            "fmi2GetString" => fmi2GetString(c, null(), 0, null_mut()),
            "fmi2SetReal" => fmi2SetReal(c, null(), 0, null()),
            "fmi2SetInteger" => fmi2SetInteger(c, null(), 0, null()),
            "fmi2SetBoolean" => fmi2SetBoolean(c, null(), 0, null()),
            "fmi2SetString" => fmi2SetString(c, null(), 0, null()),
            "fmi2GetFMUstate" => {
                let s = fmi2GetFMUstate(c, &mut slot);
                if !slot.is_null() {
                    fmi2FreeFMUstate(c, &mut slot);
                }
                s
            }
            "fmi2SetFMUstate" => fmi2SetFMUstate(c, state),
            "fmi2FreeFMUstate" => fmi2FreeFMUstate(c, &mut slot), // NULL slot: no-op
            "fmi2SerializedFMUstateSize" => fmi2SerializedFMUstateSize(c, state, &mut size),
            "fmi2SerializeFMUstate" => {
                fmi2SerializeFMUstate(c, state, img.as_mut_ptr() as *mut c_char, img.len())
            }
            "fmi2DeSerializeFMUstate" => {
                let s =
                    fmi2DeSerializeFMUstate(c, img.as_ptr() as *const c_char, img.len(), &mut slot);
                if !slot.is_null() {
                    fmi2FreeFMUstate(c, &mut slot);
                }
                s
            }
            "fmi2GetDirectionalDerivative" => {
                fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut())
            }
            "fmi2SetRealInputDerivatives" => {
                fmi2SetRealInputDerivatives(c, null(), 0, null(), null())
            }
            "fmi2GetRealOutputDerivatives" => {
                fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut())
            }
            "fmi2DoStep" => fmi2DoStep(c, 0.0, 1e-3, 0),
            "fmi2CancelStep" => fmi2CancelStep(c),
            "fmi2GetStatus" => fmi2GetStatus(c, fmi2DoStepStatus, &mut st),
            "fmi2GetRealStatus" => fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut r),
            "fmi2GetIntegerStatus" => fmi2GetIntegerStatus(c, fmi2DoStepStatus, &mut i),
            "fmi2GetBooleanStatus" => fmi2GetBooleanStatus(c, fmi2Terminated, &mut i),
            "fmi2GetStringStatus" => fmi2GetStringStatus(c, fmi2DoStepStatus, &mut sp),
            "fmi2EnterEventMode" => fmi2EnterEventMode(c),
            "fmi2NewDiscreteStates" => fmi2NewDiscreteStates(c, &mut info),
            "fmi2EnterContinuousTimeMode" => fmi2EnterContinuousTimeMode(c),
            "fmi2CompletedIntegratorStep" => {
                let mut e = 0;
                fmi2CompletedIntegratorStep(c, 1, &mut e, &mut i)
            }
            "fmi2SetTime" => fmi2SetTime(c, 0.0),
            "fmi2SetContinuousStates" => fmi2SetContinuousStates(c, x0.as_ptr(), x0.len()),
            "fmi2GetContinuousStates" => fmi2GetContinuousStates(c, x.as_mut_ptr(), x.len()),
            "fmi2GetDerivatives" => fmi2GetDerivatives(c, x.as_mut_ptr(), x.len()),
            "fmi2GetNominalsOfContinuousStates" => {
                fmi2GetNominalsOfContinuousStates(c, x.as_mut_ptr(), x.len())
            }
            "fmi2GetEventIndicators" => fmi2GetEventIndicators(c, z.as_mut_ptr(), z.len()),
            other => panic!("no call for {other}"),
        }
    }
}

#[test]
fn every_call_in_every_me_state() {
    let mut failures = Vec::new();
    let mut cases = 0;
    for &e in archives() {
        let mut inst = Inst::me(e);
        // a state and its image, taken in EventMode (valid in every state)
        inst.init();
        let mut state: fmi2FMUstate = null_mut();
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2GetFMUstate(inst.c, &mut state) }, OK);
        let mut size = 0;
        // SAFETY: live state.
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(inst.c, state, &mut size) },
            OK
        );
        let mut image = vec![0u8; size];
        // SAFETY: buffer of `size` bytes.
        assert_eq!(
            unsafe {
                fmi2SerializeFMUstate(inst.c, state, image.as_mut_ptr() as *mut c_char, size)
            },
            OK
        );
        let d = (e.describe)();
        let orders = (d.input_derivative_order, d.output_derivative_order);
        for f in instance_functions() {
            for (k, s) in STATES.iter().enumerate() {
                enter(&mut inst, s);
                inst.rec.clear();
                let status = call(&mut inst, f, state, &image);
                cases += 1;
                let is_legal = legal(f).as_bytes()[k] == b'X';
                let illegal_logged = inst.rec.contains("illegal call in state");
                // the derivative functions: not offered by some models (their metadata);
                // where offered they are Co-Simulation functions, illegal in every ME state
                let unsupported = match f {
                    "fmi2GetDirectionalDerivative" => !d.directional_derivatives,
                    "fmi2CancelStep" => true,
                    "fmi2SetRealInputDerivatives" => orders.0 == 0,
                    "fmi2GetRealOutputDerivatives" => orders.1 == 0,
                    _ => false,
                };
                let ok = if unsupported {
                    // capabilities not offered: fmi2Error in every state, as in CS
                    status == ERROR
                        && inst
                            .rec
                            .contains(&format!("{f}: not supported by this FMU"))
                } else if is_legal {
                    !illegal_logged
                        && (status <= WARNING
                            || (f == "fmi2ExitInitializationMode" && status == ERROR))
                } else {
                    let m = inst
                        .rec
                        .all()
                        .last()
                        .map(|r| r.message.clone())
                        .unwrap_or_default();
                    status == ERROR && m.starts_with(&format!("{f}: illegal call in state {s}"))
                };
                if !ok {
                    failures.push(format!(
                        "{} {f} in {s} (legal {is_legal}): {status:?} {:?}",
                        e.model_identifier,
                        inst.rec.all().last()
                    ));
                }
            }
        }
        // SAFETY: live state of this instance.
        unsafe { fmi2FreeFMUstate(inst.c, &mut state) };
    }
    assert!(
        failures.is_empty(),
        "{} of {cases}:\n{}",
        failures.len(),
        failures.join("\n")
    );
    println!("{cases} ME state cases");
}

#[test]
fn cs_instances_refuse_the_me_functions_and_me_instances_the_cs_ones() {
    for &e in archives() {
        let mut cs = Inst::new(e, fmi2CoSimulation);
        cs.init();
        cs.rec.clear();
        let mut d = vec![0.0; cs.nx()];
        // SAFETY: room for nx values.
        let s = unsafe { fmi2GetDerivatives(cs.c, d.as_mut_ptr(), d.len()) };
        assert_eq!(s, ERROR);
        assert!(
            cs.rec.contains("fmi2GetDerivatives: illegal call in state StepComplete: not a function of the interface this instance was instantiated for (fmi2CoSimulation)"),
            "{:?}",
            cs.rec.all()
        );
        let mut me = Inst::me(e);
        me.init();
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2DoStep(me.c, 0.0, 1e-3, 0) }, ERROR);
        assert!(me.rec.contains("fmi2DoStep: illegal call in state EventMode: not a function of the interface this instance was instantiated for (fmi2ModelExchange)"));
    }
}

// ===== life cycle, sizes, nominals ========================================================
