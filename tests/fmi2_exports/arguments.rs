//! Pointers and arrays: NULL components, pointers that are not instances, nvr = 0 and NULL arrays.

use super::*;

#[test]
fn null_component_is_an_error_everywhere() {
    let c: fmi2Component = null_mut();
    let vr = [0u32];
    let mut r = [0.0];
    let mut i = [0];
    let mut s: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    let mut st = OK;
    let mut b = 0;
    let mut sp: fmi2String = null();
    unsafe {
        fmi2FreeInstance(c);
        assert_eq!(fmi2SetDebugLogging(c, 1, 0, null()), ERROR);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), ERROR);
        assert_eq!(fmi2EnterInitializationMode(c), ERROR);
        assert_eq!(fmi2ExitInitializationMode(c), ERROR);
        assert_eq!(fmi2Terminate(c), ERROR);
        assert_eq!(fmi2Reset(c), ERROR);
        assert_eq!(fmi2GetReal(c, vr.as_ptr(), 1, r.as_mut_ptr()), ERROR);
        assert_eq!(fmi2GetInteger(c, vr.as_ptr(), 1, i.as_mut_ptr()), ERROR);
        assert_eq!(fmi2GetBoolean(c, vr.as_ptr(), 1, i.as_mut_ptr()), ERROR);
        assert_eq!(fmi2GetString(c, vr.as_ptr(), 1, &mut sp), ERROR);
        assert_eq!(fmi2SetReal(c, vr.as_ptr(), 1, r.as_ptr()), ERROR);
        assert_eq!(fmi2SetInteger(c, vr.as_ptr(), 1, i.as_ptr()), ERROR);
        assert_eq!(fmi2SetBoolean(c, vr.as_ptr(), 1, i.as_ptr()), ERROR);
        assert_eq!(fmi2SetString(c, vr.as_ptr(), 1, &sp), ERROR);
        assert_eq!(fmi2GetFMUstate(c, &mut s), ERROR);
        assert_eq!(fmi2SetFMUstate(c, s), ERROR);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), ERROR);
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), ERROR);
        assert_eq!(fmi2SerializeFMUstate(c, s, null_mut(), 0), ERROR);
        assert_eq!(fmi2DeSerializeFMUstate(c, null(), 0, &mut s), ERROR);
        assert_eq!(
            fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut()),
            ERROR
        );
        assert_eq!(
            fmi2SetRealInputDerivatives(c, null(), 0, null(), null()),
            ERROR
        );
        assert_eq!(
            fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut()),
            ERROR
        );
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 0), ERROR);
        assert_eq!(fmi2CancelStep(c), ERROR);
        assert_eq!(fmi2GetStatus(c, fmi2DoStepStatus, &mut st), ERROR);
        assert_eq!(
            fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut r[0]),
            ERROR
        );
        assert_eq!(fmi2GetIntegerStatus(c, fmi2DoStepStatus, &mut i[0]), ERROR);
        assert_eq!(fmi2GetBooleanStatus(c, fmi2Terminated, &mut b), ERROR);
        assert_eq!(fmi2GetStringStatus(c, fmi2PendingStatus, &mut sp), ERROR);
    }
}

#[test]
fn a_pointer_that_is_not_an_instance_is_refused() {
    // valid memory that does not carry the instance cookie
    let mut fake = [0u64; 64];
    let c = fake.as_mut_ptr() as fmi2Component;
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 0), ERROR);
        assert_eq!(fmi2Reset(c), ERROR);
        fmi2FreeInstance(c);
    }
    assert!(fake.iter().all(|&w| w == 0), "nothing written");
}

#[test]
fn nvr_zero_is_ok_and_null_arrays_are_errors() {
    unsafe {
        let t = Toy::initialized();
        assert_eq!(fmi2GetReal(t.c, null(), 0, null_mut()), OK);
        assert_eq!(fmi2GetInteger(t.c, null(), 0, null_mut()), OK);
        assert_eq!(fmi2GetBoolean(t.c, null(), 0, null_mut()), OK);
        assert_eq!(fmi2GetString(t.c, null(), 0, null_mut()), OK);
        assert_eq!(fmi2SetReal(t.c, null(), 0, null()), OK);
        assert_eq!(fmi2SetInteger(t.c, null(), 0, null()), OK);
        assert_eq!(fmi2SetBoolean(t.c, null(), 0, null()), OK);
        assert_eq!(fmi2SetString(t.c, null(), 0, null()), OK);
        assert_eq!(fmi2SetDebugLogging(t.c, 1, 0, null()), OK);

        let vr = [vr::U];
        let mut out = [0.0];
        type Call = Box<dyn Fn(fmi2Component) -> fmi2Status>;
        let cases: Vec<(&str, Call)> = vec![
            (
                "fmi2GetReal: argument vr is NULL but nvr = 1",
                Box::new(|c| fmi2GetReal(c, null(), 1, [0.0].as_mut_ptr())),
            ),
            (
                "fmi2GetReal: argument value is NULL but nvr = 1",
                Box::new(move |c| fmi2GetReal(c, vr.as_ptr(), 1, null_mut())),
            ),
            (
                "fmi2GetInteger: argument value is NULL",
                Box::new(move |c| fmi2GetInteger(c, vr.as_ptr(), 1, null_mut())),
            ),
            (
                "fmi2GetBoolean: argument vr is NULL",
                Box::new(|c| fmi2GetBoolean(c, null(), 2, [0; 2].as_mut_ptr())),
            ),
            (
                "fmi2GetString: argument value is NULL",
                Box::new(move |c| fmi2GetString(c, vr.as_ptr(), 1, null_mut())),
            ),
            (
                "fmi2SetReal: argument value is NULL but nvr = 1",
                Box::new(move |c| fmi2SetReal(c, vr.as_ptr(), 1, null())),
            ),
            (
                "fmi2SetInteger: argument vr is NULL",
                Box::new(|c| fmi2SetInteger(c, null(), 1, [0].as_ptr())),
            ),
            (
                "fmi2SetBoolean: argument value is NULL",
                Box::new(move |c| fmi2SetBoolean(c, vr.as_ptr(), 1, null())),
            ),
            (
                "fmi2SetString: argument vr is NULL",
                Box::new(|c| fmi2SetString(c, null(), 1, [null()].as_ptr())),
            ),
            (
                "fmi2SetDebugLogging: argument categories is NULL but nCategories = 2",
                Box::new(|c| fmi2SetDebugLogging(c, 1, 2, null())),
            ),
            (
                "fmi2GetFMUstate: argument FMUstate is NULL",
                Box::new(|c| fmi2GetFMUstate(c, null_mut())),
            ),
            (
                "fmi2SetFMUstate: argument FMUstate is NULL",
                Box::new(|c| fmi2SetFMUstate(c, null_mut())),
            ),
            (
                "fmi2FreeFMUstate: argument FMUstate is NULL",
                Box::new(|c| fmi2FreeFMUstate(c, null_mut())),
            ),
            (
                "fmi2SerializedFMUstateSize: argument FMUstate is NULL",
                Box::new(|c| fmi2SerializedFMUstateSize(c, null_mut(), &mut 0)),
            ),
            (
                "fmi2DeSerializeFMUstate: argument serializedState is NULL but size = 4",
                Box::new(|c| fmi2DeSerializeFMUstate(c, null(), 4, &mut null_mut())),
            ),
            (
                "fmi2GetRealStatus: argument value is NULL",
                Box::new(|c| fmi2GetRealStatus(c, fmi2LastSuccessfulTime, null_mut())),
            ),
            (
                "fmi2GetBooleanStatus: argument value is NULL",
                Box::new(|c| fmi2GetBooleanStatus(c, fmi2Terminated, null_mut())),
            ),
            (
                "fmi2GetStatus: argument value is NULL",
                Box::new(|c| fmi2GetStatus(c, fmi2DoStepStatus, null_mut())),
            ),
        ];
        for (needle, call) in cases {
            let t = Toy::initialized();
            assert_eq!(call(t.c), ERROR, "{needle}");
            assert!(
                t.last().starts_with(needle),
                "expected '{needle}', got '{}'",
                t.last()
            );
            // an Error moves the instance to the Error state
            assert_eq!(fmi2DoStep(t.c, 0.0, 0.1, 0), ERROR);
            assert!(
                t.last().contains("illegal call in state Error"),
                "{}",
                t.last()
            );
        }
        // misaligned arrays are refused, not dereferenced
        let t = Toy::initialized();
        let raw = [0u8; 16];
        let mis = raw.as_ptr().add(1) as *mut f64;
        assert_eq!(fmi2GetReal(t.c, vr.as_ptr(), 1, mis), ERROR);
        assert!(t.last().contains("misaligned"));
        let _ = &mut out;
    }
}
