//! Shared class: every function in every state of every interface, against each face's
//! independent state table (`Face::expected`).

use crate::face::{errors_since, in_error, refused, Exp, Face, Status};
use servo_fmu::test_support::matrix::{ensure, Matrix};

pub fn every_call_in_every_state<F: Face>() {
    let mut m = Matrix::default();
    for model in F::state_models() {
        let id = F::model_id(&model);
        for mode in F::modes() {
            // one instance per interface (Reset between cases: `reach` starts with one),
            // a new one after the free function
            let mut k = F::open(&model, mode);
            for s in F::states(&model, mode) {
                for f in F::functions() {
                    let want = k.expected(mode, f, s);
                    let r = k.reach(s, f).and_then(|mut a| {
                        let from = k.mark();
                        let status = k.call(f, &mut a);
                        check(&mut k, f, s, want, from, status)
                    });
                    let label = format!("{id} {mode:?} {} ({want:?})", F::state_name(s));
                    m.case(f, label, r);
                    if f == F::FREE {
                        k = F::open(&model, mode);
                    }
                }
            }
        }
    }
    m.finish_face(F::VERSION, F::CLASSES, "every call in every state");
}

/// The outcome of `f` in `s` against `want`; then the instance must be usable after Reset.
fn check<F: Face>(
    k: &mut F,
    f: &str,
    s: F::State,
    want: Exp,
    from: usize,
    status: Status,
) -> Result<(), String> {
    if f == F::FREE {
        return Ok(()); // the instance is gone: nothing left to look at
    }
    let errs = errors_since(k, from);
    let illegal = errs
        .iter()
        .any(|e| e.message.contains("illegal call in state"));
    match want {
        Exp::Illegal => {
            let msg = format!("illegal call in state {}", F::state_name(s));
            return refused(k, from, status, f, &[&msg]);
        }
        Exp::Unsupported => return refused(k, from, status, f, &["not supported by this FMU"]),
        Exp::Legal(statuses) => {
            ensure(!illegal, || {
                format!("a legal call refused as illegal: {status:?} {errs:?}")
            })?;
            if let Some(ok) = statuses {
                ensure(ok.contains(&status), || {
                    format!("legal call gave {status:?}, expected one of {ok:?}: {errs:?}")
                })?;
            }
        }
        Exp::Either => {}
    }
    if status == Status::Error {
        in_error(k)?;
    }
    k.recover()
}
