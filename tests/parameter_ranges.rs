//! Physical bounds on every parameter (issue 14, item 3; docs/fmus.md, "Parameter ranges").
//!
//! Every Real and Integer parameter of the four FMUs declares a finite range [min, max]
//! in its table row; every default and every preset lies inside; the edges of every range
//! are generated from the tables: at min and at max the value is accepted at `fmi2Set*` and
//! by the range check of `fmi2ExitInitializationMode`, one ulp (Integer: one) outside it is
//! refused at both, with a message naming the FMI variable, the value and the range.

mod common;

use common::fmu::*;
use servo_fmu::fmi_core::step::MAX_INTERNAL_STEPS;
use servo_model::fmus::rows::SOLVER_STEP_RANGE;
use servo_model::fmus::{HydraulicServo, ModelEntry, PaperExample, ServoLoop, TvblfController};
use servo_model::model::{Model, ModelError};
use servo_model::presets::{self, Preset};
use servo_model::variables::{check_parameter_ranges, Causality, VarMeta, VarType};

/// The ranged parameters (Real and Integer) of a model: (vr, meta, type).
fn ranged(e: &ModelEntry) -> Vec<(u32, VarMeta, VarType)> {
    (e.describe)()
        .variables
        .into_iter()
        .filter(|v| v.meta.causality == Causality::Parameter && v.var_type != VarType::Boolean)
        .map(|v| (v.vr, v.meta, v.var_type))
        .collect()
}

/// A value at or just outside one edge of a range.
#[derive(Debug, Clone, Copy)]
struct Edge {
    value: f64,
    /// `None`: inside; `Some("below its min" | "above its max")`.
    outside: Option<&'static str>,
}

/// The four edges of a range: min, max, the neighbour below min and above max (the next
/// float for Reals, the next integer for Integers).
fn edges(meta: &VarMeta, ty: VarType) -> [Edge; 4] {
    let (lo, hi) = (meta.min.unwrap(), meta.max.unwrap());
    let (below, above) = match ty {
        VarType::Integer => (lo - 1.0, hi + 1.0),
        _ => (next_down(lo), -next_down(-hi)),
    };
    [
        Edge {
            value: lo,
            outside: None,
        },
        Edge {
            value: hi,
            outside: None,
        },
        Edge {
            value: below,
            outside: Some("below its min"),
        },
        Edge {
            value: above,
            outside: Some("above its max"),
        },
    ]
}

/// The largest float below `x` (finite `x`; `f64::next_down` needs Rust 1.86, the MSRV is 1.80).
fn next_down(x: f64) -> f64 {
    if x == 0.0 {
        -f64::from_bits(1)
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() - 1)
    } else {
        f64::from_bits(x.to_bits() + 1)
    }
}

fn range_text(meta: &VarMeta) -> String {
    format!("[{}, {}]", meta.min.unwrap(), meta.max.unwrap())
}

#[test]
fn every_parameter_has_a_finite_range_containing_its_default() {
    let mut n = 0;
    for e in real_models() {
        let desc = (e.describe)();
        for v in desc.variables.iter() {
            let m = &v.meta;
            if m.causality != Causality::Parameter || v.var_type == VarType::Boolean {
                continue;
            }
            n += 1;
            let (Some(lo), Some(hi)) = (m.min, m.max) else {
                panic!("{}: {} has no range", e.model_identifier, m.name);
            };
            assert!(
                lo.is_finite() && hi.is_finite() && lo < hi,
                "{}: {}",
                e.model_identifier,
                m.name
            );
            if v.var_type == VarType::Integer {
                assert!(lo.fract() == 0.0 && hi.fract() == 0.0, "{}", m.name);
            }
        }
        let model = (e.create)();
        model
            .validate()
            .unwrap_or_else(|err| panic!("{}: default: {err}", e.model_identifier));
    }
    assert!(n > 100, "only {n} ranged parameters");
}

/// Every preset of model.md section 4 inside the ranges of the FMUs that can carry it, and
/// the Python sweep's +-30 % around the defaults too.
#[test]
fn every_preset_lies_inside_the_ranges() {
    let loop_with = |p: Preset| {
        let mut m = ServoLoop::default();
        m.preset = p;
        m
    };
    let plant_with = |p: Preset| {
        let mut m = HydraulicServo::default();
        m.plant = p.plant;
        m.start = [p.x0, p.v0, p.p1_0, p.p2_0];
        m.step = p.step;
        m.w_amp = p.w_amp;
        m
    };
    let ctrl_with = |p: Preset| {
        let mut m = TvblfController::default();
        m.ctrl = p.controller;
        m.step = p.step;
        m
    };
    let si = [
        ("physical", presets::physical()),
        ("physical_gaussian", presets::physical_gaussian()),
        ("physical_split", presets::physical_split()),
    ];
    for (name, p) in si {
        let l = loop_with(p);
        check_parameter_ranges(ServoLoop::variables(), &l)
            .unwrap_or_else(|e| panic!("ServoLoop {name}: {e}"));
        Model::validate(&l).unwrap_or_else(|e| panic!("ServoLoop {name}: {e}"));
        let h = plant_with(p);
        check_parameter_ranges(HydraulicServo::variables(), &h)
            .unwrap_or_else(|e| panic!("HydraulicServo {name}: {e}"));
        let c = ctrl_with(p);
        check_parameter_ranges(TvblfController::variables(), &c)
            .unwrap_or_else(|e| panic!("TvblfController {name}: {e}"));
    }
    let mut paper = PaperExample::default();
    paper.preset = presets::paper();
    check_parameter_ranges(PaperExample::variables(), &paper).unwrap();
    Model::validate(&paper).unwrap();
    // the ranges of length-valued controller parameters follow PaperExample's mm
    let row = |name: &str| {
        PaperExample::variables()
            .iter()
            .find(|v| v.meta.name == name)
            .unwrap()
            .meta
    };
    let si_row = |name: &str| {
        ServoLoop::variables()
            .iter()
            .find(|v| v.meta.name == name)
            .unwrap()
            .meta
    };
    for name in [
        "constraint.c1",
        "constraint.D3",
        "reference.Ad",
        "net.scale_x2",
    ] {
        assert_eq!(
            row(name).max.unwrap(),
            1e3 * si_row(name).max.unwrap(),
            "{name}"
        );
    }
    // tests/python/test_sweep.py varies these by +-30 % around ServoLoop's defaults
    for e in real_models() {
        let model = (e.create)();
        for (vr, meta, ty) in ranged(e) {
            if !["load.m", "oil.Bv", "valve.Kf", "supply.Ps"].contains(&meta.name) {
                continue;
            }
            assert_eq!(ty, VarType::Real);
            let x = model.get_real(vr).unwrap();
            for f in [0.7, 1.3] {
                let y = f * x;
                assert!(
                    meta.min.unwrap() <= y && y <= meta.max.unwrap(),
                    "{} {} = {y}",
                    e.model_identifier,
                    meta.name
                );
            }
        }
    }
}

/// The smallest solver step keeps a 1 s communication step within the FMI layer's budget.
#[test]
fn the_smallest_solver_step_fits_the_internal_step_budget() {
    let (lo, hi) = SOLVER_STEP_RANGE;
    assert!(1.0 / lo <= MAX_INTERNAL_STEPS, "{lo}");
    assert!(lo < hi);
    for e in real_models() {
        let (_, meta, _) = ranged(e)
            .into_iter()
            .find(|(_, m, _)| m.name == "solver.step")
            .unwrap();
        assert_eq!(
            (meta.min, meta.max),
            (Some(lo), Some(hi)),
            "{}",
            e.model_identifier
        );
    }
}

fn set(fmu: &mut Fmu, vr: u32, ty: VarType, x: f64) -> servo_fmu::fmi2::types::fmi2Status {
    match ty {
        VarType::Integer => fmu.set_integer(&[vr], &[x as i32]),
        _ => fmu.set_real(&[vr], &[x]),
    }
}

/// The value as the FMI layer shows it (Integer without a fraction).
fn shown(ty: VarType, x: f64) -> String {
    match ty {
        VarType::Integer => (x as i32).to_string(),
        _ => x.to_string(),
    }
}

/// fmi2SetReal / fmi2SetInteger at every edge of every range, in the state after
/// instantiation: min and max are set (and fmi2ExitInitializationMode's range check passes
/// them: any refusal there is a cross-parameter requirement, not the range), one step
/// outside is refused with a message naming the variable, the value and the range, and
/// nothing is set.
#[test]
fn edges_at_set() {
    let mut cases = 0;
    let mut initialised = 0;
    for e in real_models() {
        let mut fmu = Fmu::new(e);
        for (vr, meta, ty) in ranged(e) {
            for edge in edges(&meta, ty) {
                cases += 1;
                let what = format!("{} {} = {}", e.model_identifier, meta.name, edge.value);
                assert!(fmu.reset() <= WARNING, "{what}");
                fmu.rec.clear();
                let s = set(&mut fmu, vr, ty, edge.value);
                match edge.outside {
                    Some(bound) => {
                        assert_eq!(s, ERROR, "{what}: {:?}", fmu.rec.all());
                        let msg = fmu.rec.last().text;
                        let want = format!(
                            "{} (vr {vr}) = {} is {bound}",
                            meta.name,
                            shown(ty, edge.value)
                        );
                        assert!(msg.contains(&want), "{what}: {msg}");
                        assert!(
                            msg.contains(&format!("(range {})", range_text(&meta))),
                            "{what}: {msg}"
                        );
                        assert!(msg.contains("nothing was set"), "{what}: {msg}");
                        // nothing was set: the default is still there and initialises
                        let fresh = (e.create)();
                        let now = match ty {
                            VarType::Integer => {
                                let (mut v, vrs) = ([0], [vr]);
                                // SAFETY: live instance, arrays of one element.
                                let st = unsafe {
                                    servo_fmu::fmi2::fmi2GetInteger(
                                        fmu.c,
                                        vrs.as_ptr(),
                                        1,
                                        v.as_mut_ptr(),
                                    )
                                };
                                assert_eq!(st, OK);
                                assert_eq!(v[0], fresh.get_integer(vr).unwrap(), "{what}");
                                continue;
                            }
                            _ => fmu.get_real(&[vr]).1[0],
                        };
                        assert_eq!(
                            now.to_bits(),
                            fresh.get_real(vr).unwrap().to_bits(),
                            "{what}"
                        );
                    }
                    None => {
                        assert_eq!(s, OK, "{what}: {:?}", fmu.rec.all());
                        fmu.rec.clear();
                        let st = [fmu.setup(), fmu.enter(), fmu.exit()];
                        let log = fmu.rec.all();
                        assert!(
                            !log.iter().any(|r| r.text.contains("outside its range")),
                            "{what}: {log:?}"
                        );
                        if st.iter().all(|&s| s <= WARNING) {
                            initialised += 1;
                        } else {
                            // refused by a cross-parameter requirement of the model (e.g.
                            // A stroke < V01, c - |a| - D > 0) or an infeasible start
                            assert_eq!(st[2], ERROR, "{what}: {st:?} {log:?}");
                            let msg = fmu.rec.last().text;
                            assert!(
                                msg.contains("invalid parameter")
                                    || msg.contains("infeasible start"),
                                "{what}: {log:?}"
                            );
                        }
                    }
                }
            }
        }
    }
    eprintln!("{cases} edge cases, {initialised} in-range edges initialised");
    assert!(initialised > 0);
}

/// The range check of fmi2ExitInitializationMode (`DynModel::exit_initialization`, the
/// function the FMI layer calls) at every edge: values that got into the model without
/// fmi2Set* (the raw setters; a loaded state goes through the same check) are refused
/// outside the range with `ModelError::OutOfRange` naming variable, value and range; at
/// min and max the range check passes.
#[test]
fn edges_at_exit_initialization() {
    for e in real_models() {
        for (vr, meta, ty) in ranged(e) {
            for edge in edges(&meta, ty) {
                let what = format!("{} {} = {}", e.model_identifier, meta.name, edge.value);
                let mut m = (e.create)();
                match ty {
                    VarType::Integer => m.set_integer(vr, edge.value as i32).unwrap(),
                    _ => m.set_real(vr, edge.value).unwrap(),
                }
                let r = m.exit_initialization(0.0);
                match (edge.outside, r) {
                    (
                        Some(_),
                        Err(
                            err @ ModelError::OutOfRange {
                                name,
                                value,
                                min,
                                max,
                            },
                        ),
                    ) => {
                        assert_eq!(name, meta.name, "{what}");
                        assert_eq!((min, max), (meta.min, meta.max), "{what}");
                        // the integer setters clamp negative counts to 0: still outside
                        assert!(
                            value < meta.min.unwrap() || value > meta.max.unwrap(),
                            "{what}"
                        );
                        let msg = err.to_string();
                        assert!(
                            msg.contains(&format!("{} = {value:e}", meta.name)),
                            "{what}: {msg}"
                        );
                        assert!(msg.contains(&range_text(&meta)), "{what}: {msg}");
                    }
                    (Some(_), other) => panic!("{what}: {other:?}"),
                    (None, Err(ModelError::OutOfRange { .. })) => {
                        panic!("{what}: refused by the range")
                    }
                    (None, _) => {}
                }
                if edge.outside.is_some() {
                    // the same check guards validation (tunable changes, loaded states)
                    let v = m.validate();
                    assert!(
                        matches!(v, Err(ModelError::OutOfRange { .. })),
                        "{what}: {v:?}"
                    );
                }
            }
        }
    }
}

/// A solver step that makes the run take minutes (1e-7 s: 5e8 internal steps over the
/// default 0..50 s) is warned of once, at fmi2ExitInitializationMode, with the figures;
/// the default step is not.
#[test]
fn a_slow_configuration_is_warned_of_at_exit_initialization() {
    use servo_fmu::fmi2::types::fmi2Status;
    for e in real_models() {
        let mut fmu = Fmu::new(e);
        let vr = fmu.vr_of("solver.step");
        assert_eq!(fmu.set_real(&[vr], &[1e-7]), fmi2Status::fmi2OK);
        assert_eq!(fmu.setup(), fmi2Status::fmi2OK);
        assert_eq!(fmu.enter(), fmi2Status::fmi2OK);
        assert_eq!(
            fmu.exit(),
            fmi2Status::fmi2Warning,
            "{}",
            e.model_identifier
        );
        let log: Vec<String> = fmu.rec.all().into_iter().map(|r| r.text).collect();
        let warned: Vec<_> = log
            .iter()
            .filter(|m| m.contains("slow configuration"))
            .collect();
        assert_eq!(warned.len(), 1, "{}: {log:?}", e.model_identifier);
        assert!(
            warned[0].contains("fmi2ExitInitializationMode")
                && warned[0].contains("internal solver step 1e-7 s")
                && warned[0].contains("5.000e8 steps to the stop time 50 s"),
            "{}",
            warned[0]
        );
        let mut fresh = Fmu::new(e);
        fresh.init();
        assert!(
            !fresh.rec.contains("slow configuration"),
            "{}",
            e.model_identifier
        );
    }
}
