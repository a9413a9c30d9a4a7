//! FMI 2.0: the scalar arguments of its own (the shared ones: `scalars.rs` of the crate):
//! steps that would take too many internal steps, every status kind.

use super::*;
use servo_fmu::test_support::matrix::Matrix;

/// A step so long (or a solver step so short) that it would not return for hours.
fn long_steps(m: &mut Matrix, fmu: &mut Fmu) {
    // a step so long (or a solver step so short) that it would not return for hours:
    // solver.step cannot go below its declared min any more (1e-300 is refused at
    // fmi2SetReal), so the shortest legal solver step with a long communication step
    let smallest = fmu
        .desc
        .variables
        .iter()
        .find(|v| v.meta.name == "solver.step")
        .and_then(|v| v.meta.min)
        .expect("solver.step has a min");
    for (h, step) in [
        (1e12, None),
        (f64::MAX, None),
        (1e3, Some(smallest)),
        (1e12 * smallest, Some(smallest)),
    ] {
        fmu.reset();
        if let Some(st) = step {
            let vr = fmu
                .desc
                .variables
                .iter()
                .find(|v| v.meta.name == "solver.step")
                .unwrap()
                .vr;
            assert_eq!(fmu.set_real(&[vr], &[st]), OK);
        }
        fmu.rec.clear();
        let r = match [fmu.setup(), fmu.enter(), fmu.exit()] {
            [OK, OK, OK | WARNING] => {
                let s = fmu.step(h);
                refused(fmu, s, "fmi2DoStep", "internal steps")
            }
            s => ensure(s[2] == ERROR && fmu.rec.contains("solver.step"), || {
                format!("{s:?}")
            })
            .and_then(|_| fmu.usable(2)),
        };
        m.case(
            "fmi2DoStep",
            format!("{} h = {h:e}, solver.step = {step:?}", fmu.id()),
            r,
        );
    }
}

/// Every status kind through every status function.
fn status_kinds(m: &mut Matrix, fmu: &mut Fmu) {
    // status kinds
    for f in [
        "fmi2GetStatus",
        "fmi2GetRealStatus",
        "fmi2GetIntegerStatus",
        "fmi2GetBooleanStatus",
        "fmi2GetStringStatus",
    ] {
        for kind in [
            fmi2DoStepStatus,
            fmi2PendingStatus,
            fmi2LastSuccessfulTime,
            fmi2Terminated,
            -1,
            4,
            i32::MAX,
            i32::MIN,
        ] {
            fmu.init();
            fmu.step(fmu.h);
            let mut a = Args::valid(fmu);
            a.kind = kind;
            fmu.rec.clear();
            let s = call::call(fmu.c, fmu.t, f, &mut a);
            let available = (f == "fmi2GetRealStatus" && kind == fmi2LastSuccessfulTime)
                || (f == "fmi2GetBooleanStatus" && kind == fmi2Terminated);
            let r = if available {
                ensure(s == OK, || format!("{s:?}"))
            } else {
                ensure(
                    s == DISCARD
                        && fmu
                            .rec
                            .all()
                            .iter()
                            .any(|r| r.status == DISCARD && r.message.starts_with(f)),
                    || format!("{s:?} {:?}", fmu.rec.all()),
                )
            };
            m.case(
                f,
                format!("{} kind {kind}", fmu.id()),
                r.and_then(|_| fmu.usable(2)),
            );
        }
    }
}

#[test]
fn long_steps_and_status_kinds() {
    let mut m = Matrix::default();
    for e in real_models() {
        let mut fmu = Fmu::new(e);
        long_steps(&mut m, &mut fmu);
        status_kinds(&mut m, &mut fmu);
    }
    m.finish_face(Fmu::VERSION, Fmu::CLASSES, "long steps and status kinds");
}
