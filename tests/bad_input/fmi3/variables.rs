//! FMI 3.0: every variable of the 3.0 view with every class of bad value: every wrong type,
//! Set where it is not settable (causality, variability, the structural rule), values just
//! outside min/max, NaN/inf, arrays one value short and one too many, inner element rows
//! (unknown value references: `value_refs.rs` of the crate).

use super::*;
use servo_fmu::test_support::matrix::Matrix;
use servo_model::arrays::{ArrayVar, Extent};
use servo_model::fmus::MODELS;
use servo_model::variables::{Causality, Initial, Value, VarMeta, VarType, Variability};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum T3 {
    Float64,
    Int32,
    Boolean,
    UInt64,
    Float32,
}

/// One variable of the FMI 3.0 view: a scalar row, an array (by element 0), a structural
/// parameter, time or an event indicator.
#[derive(Debug, Clone)]
pub(crate) struct V3 {
    pub(crate) vr: u32,
    /// The name to expect in messages (time and event indicators: their value reference).
    pub(crate) name: String,
    pub(crate) ty: T3,
    /// Number of values (an array's current size at the default configuration).
    pub(crate) n: usize,
    /// The rows of the elements (scalars: one): their metadata and start values.
    pub(crate) rows: Vec<(VarMeta, Option<Value>)>,
    pub(crate) array: Option<ArrayVar>,
    pub(crate) state: bool,
    pub(crate) structural: bool,
}

impl V3 {
    pub(crate) fn meta(&self) -> Option<&VarMeta> {
        self.rows.first().map(|r| &r.0)
    }
    pub(crate) fn output(&self) -> bool {
        self.ty == T3::Float64
            && self
                .meta()
                .is_some_and(|m| m.causality == Causality::Output)
    }
}

pub(crate) fn models() -> Vec<Model> {
    MODELS
        .iter()
        .map(|e| {
            let d = (e.describe)();
            let log = Log3::default();
            let c = instantiate_me(e, &log);
            let (mut nx, mut nz) = (0, 0);
            // SAFETY: live instance, freed once.
            unsafe {
                assert_eq!(fmi3GetNumberOfContinuousStates(c, &mut nx), OK);
                assert_eq!(fmi3GetNumberOfEventIndicators(c, &mut nz), OK);
                fmi3FreeInstance(c);
            }
            let vars = view(&d);
            Model { e, d, vars, nx, nz }
        })
        .collect()
}

pub(crate) fn start_int(d: &FmuDescriptor, vr: u32) -> u64 {
    match d
        .variables
        .iter()
        .find(|v| v.vr == vr)
        .and_then(|v| v.start)
    {
        Some(Value::Integer(i)) => i.max(0) as u64,
        _ => 0,
    }
}

/// The variables of the 3.0 view of `d`.
pub(crate) fn view(d: &FmuDescriptor) -> Vec<V3> {
    let l = &d.arrays;
    let states: Vec<u32> = d.me.states.iter().map(|s| s.state_vr).collect();
    let mut out = Vec::new();
    for v in &d.variables {
        if l.inner_element(v.vr).is_some() {
            continue;
        }
        let array = l.array(v.vr).copied();
        let n = match array.map(|a| a.extent) {
            None => 1,
            Some(Extent::Fixed(n)) => n as usize,
            Some(Extent::Structural(dims)) => {
                dims.iter().map(|&r| start_int(d, r)).product::<u64>() as usize
            }
        };
        let rows = (0..n as u32)
            .map(|k| {
                let r = d
                    .variables
                    .iter()
                    .find(|x| x.vr == v.vr + k)
                    .expect("element row");
                (r.meta, r.start)
            })
            .collect();
        let structural = l.is_structural(v.vr);
        out.push(V3 {
            vr: v.vr,
            name: v.meta.name.to_owned(),
            ty: match v.var_type {
                _ if structural => T3::UInt64,
                VarType::Real => T3::Float64,
                VarType::Integer => T3::Int32,
                VarType::Boolean => T3::Boolean,
            },
            n,
            rows,
            array,
            state: states.contains(&v.vr),
            structural,
        });
    }
    let t = d.trailing_vrs();
    for vr in
        std::iter::once(t.time).chain((0..t.event_indicators).map(|k| t.first_event_indicator + k))
    {
        out.push(V3 {
            vr,
            name: format!("= {vr}"),
            ty: T3::Float64,
            n: 1,
            rows: Vec::new(),
            array: None,
            state: false,
            structural: false,
        });
    }
    out
}

/// FMI 3.0's default `initial` (section 2.4.7.5) where none is given.
pub(crate) fn initial(m: &VarMeta) -> Option<Initial> {
    use Causality as C;
    m.initial.or(match (m.causality, m.variability) {
        (C::Parameter, _) => Some(Initial::Exact),
        (C::CalculatedParameter, _) => Some(Initial::Calculated),
        (C::Output | C::Local, Variability::Constant) => Some(Initial::Exact),
        (C::Output | C::Local, _) => Some(Initial::Calculated),
        (C::Input | C::Independent, _) => None,
    })
}

/// Whether `v` can be set in `s` (FMI 3.0.2: the "Allowed Function Calls" of each state).
pub(crate) fn settable(v: &V3, s: St) -> bool {
    let Some(m) = v.meta() else {
        return false; // time, event indicators
    };
    if v.structural || s == St::Cfg {
        return v.structural && s == St::Cfg;
    }
    let input = m.causality == Causality::Input;
    let not_const = m.variability != Variability::Constant;
    match s {
        St::Inst => {
            input || (not_const && matches!(initial(m), Some(Initial::Exact | Initial::Approx)))
        }
        St::Init => input || (not_const && initial(m) == Some(Initial::Exact)),
        // 4.2.1 (Step Mode): inputs and tunable parameters
        St::Step => {
            input || (m.causality == Causality::Parameter && m.variability == Variability::Tunable)
        }
        // 2.3.5: also the continuous-time states with reinit = false (no state declares
        // reinit, whose default is false)
        St::Ev => {
            input
                || (m.causality == Causality::Parameter && m.variability == Variability::Tunable)
                || v.state
        }
        // 3.2.1: continuous inputs and the continuous-time states
        St::Ctm => (input && m.variability == Variability::Continuous) || v.state,
        St::Cfg | St::Term => false,
    }
}

pub(crate) fn type_name(t: T3) -> &'static str {
    match t {
        T3::Float64 => "Float64",
        T3::Int32 => "Int32",
        T3::Boolean => "Boolean",
        T3::UInt64 => "UInt64",
        T3::Float32 => "Float32",
    }
}

/// One value per element of `v` as f64 (start values; 1 where there is none).
pub(crate) fn starts(v: &V3) -> Vec<f64> {
    let mut x: Vec<f64> = v
        .rows
        .iter()
        .map(|(_, s)| match s {
            Some(Value::Real(x)) => *x,
            Some(Value::Integer(i)) => f64::from(*i),
            Some(Value::Boolean(b)) => f64::from(u8::from(*b)),
            None => 1.0,
        })
        .collect();
    x.resize(v.n, 1.0);
    x
}

/// Get of type `t` with `n` values.
pub(crate) fn get_as(c: fmi3Instance, t: T3, vr: &[u32], n: usize) -> (fmi3Status, Vec<f64>) {
    // SAFETY: live instance; the buffers hold n values.
    unsafe {
        match t {
            T3::Float64 => get_f64(c, vr, n),
            T3::Int32 => {
                let mut v = vec![0i32; n];
                let s = fmi3GetInt32(c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), n);
                (s, v.into_iter().map(f64::from).collect())
            }
            T3::Boolean => {
                let mut v = vec![0u8; n];
                let s = fmi3GetBoolean(c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), n);
                (s, v.into_iter().map(f64::from).collect())
            }
            T3::UInt64 => {
                let mut v = vec![0u64; n];
                let s = fmi3GetUInt64(c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), n);
                (s, v.into_iter().map(|x| x as f64).collect())
            }
            T3::Float32 => {
                let mut v = vec![0f32; n];
                let s = fmi3GetFloat32(c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), n);
                (s, v.into_iter().map(f64::from).collect())
            }
        }
    }
}

/// Set of type `t` with the values `x` (converted).
pub(crate) fn set_as(c: fmi3Instance, t: T3, vr: &[u32], x: &[f64]) -> fmi3Status {
    let n = x.len();
    // SAFETY: live instance; the buffers hold n values.
    unsafe {
        match t {
            T3::Float64 => fmi3SetFloat64(c, vr.as_ptr(), vr.len(), x.as_ptr(), n),
            T3::Int32 => {
                let v: Vec<i32> = x.iter().map(|&v| v as i32).collect();
                fmi3SetInt32(c, vr.as_ptr(), vr.len(), v.as_ptr(), n)
            }
            T3::Boolean => {
                let v: Vec<u8> = x.iter().map(|&v| u8::from(v != 0.0)).collect();
                fmi3SetBoolean(c, vr.as_ptr(), vr.len(), v.as_ptr(), n)
            }
            T3::UInt64 => {
                let v: Vec<u64> = x.iter().map(|&v| v as u64).collect();
                fmi3SetUInt64(c, vr.as_ptr(), vr.len(), v.as_ptr(), n)
            }
            T3::Float32 => {
                let v: Vec<f32> = x.iter().map(|&v| v as f32).collect();
                fmi3SetFloat32(c, vr.as_ptr(), vr.len(), v.as_ptr(), n)
            }
        }
    }
}

/// The largest float below `x`.
pub(crate) fn next_down(x: f64) -> f64 {
    if x == 0.0 {
        -f64::from_bits(1)
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() - 1)
    } else {
        f64::from_bits(x.to_bits() + 1)
    }
}

/// A case on a fresh instance in state `s`: `body` gets it and the log position.
pub(crate) fn on(
    model: &'static Model,
    s: St,
    body: impl FnOnce(&mut Case, usize) -> Result<(), String>,
) -> Result<(), String> {
    let iface = if matches!(s, St::Ev | St::Ctm) {
        Iface::Me
    } else {
        Iface::Cs { event_mode: false }
    };
    let mut k = Case::new(model, iface);
    k.reach(s)?;
    let from = k.log.len();
    body(&mut k, from)
}

/// After a refused Set: the variable still has the values `before` (read in state Error).
pub(crate) fn unchanged(k: &Case, v: &V3, before: &[f64]) -> Result<(), String> {
    let (s, now) = get_as(k.c, v.ty, &[v.vr], v.n);
    ensure(
        s == OK
            && now
                .iter()
                .zip(before)
                .all(|(a, b)| a.to_bits() == b.to_bits()),
        || {
            format!(
                "a refused Set changed {}: {before:?} -> {now:?} ({s:?})",
                v.name
            )
        },
    )
}

/// One variable of a model under test, with its start values and its Set function.
struct Var<'a> {
    model: &'static Model,
    v: &'a V3,
    id: &'static str,
    name: &'a str,
    x: Vec<f64>,
    set: String,
}

impl<'a> Var<'a> {
    fn new(model: &'static Model, v: &'a V3) -> Var<'a> {
        Var {
            model,
            v,
            id: model.e.model_identifier,
            name: v.name.as_str(),
            x: starts(v),
            set: format!("fmi3Set{}", type_name(v.ty)),
        }
    }
}

/// Every other type: Get in Initialization Mode, Set in Instantiated.
fn wrong_types(m: &mut Matrix, c: &Var) {
    let (model, v, id, name, x) = (c.model, c.v, c.id, c.name, &c.x);
    let vr_named = format!("= {}", v.vr);
    for t in [T3::Float64, T3::Int32, T3::Boolean, T3::UInt64, T3::Float32] {
        if t == v.ty {
            continue;
        }
        let get = format!("fmi3Get{}", type_name(t));
        let r = on(model, St::Init, |k, from| {
            let s = get_as(k.c, t, &[v.vr], v.n).0;
            k.refused(from, s, &get, &[&vr_named])
        });
        m.case(&get, format_args!("{id} {name} as {t:?}"), r);
        let set = format!("fmi3Set{}", type_name(t));
        let r = on(model, St::Inst, |k, from| {
            let s = set_as(k.c, t, &[v.vr], x);
            k.refused(from, s, &set, &[&vr_named])
        });
        m.case(&set, format_args!("{id} {name} as {t:?}"), r);
    }
}

/// Set of the start values in every state: OK where settable, else refused.
fn set_in_every_state(m: &mut Matrix, c: &Var) {
    let (model, v, id, name, x, set) = (c.model, c.v, c.id, c.name, &c.x, &c.set);
    let cfg = !model.d.arrays.structural.is_empty();
    let set_states: Vec<St> = [St::Inst, St::Cfg, St::Init, St::Step, St::Ev, St::Ctm]
        .into_iter()
        .filter(|&s| cfg || s != St::Cfg)
        .collect();
    for &s in &set_states {
        let ok = settable(v, s);
        let r = on(model, s, |k, from| {
            let st = set_as(k.c, v.ty, &[v.vr], x);
            if ok {
                ensure(st == OK, || {
                    format!("settable, but {st:?} {:?}", k.errors(from))
                })
            } else {
                k.refused(from, st, set, &[name])
            }
        });
        m.case(
            set,
            format_args!("{id} {name} in {} (settable: {ok})", s.name()),
            r,
        );
    }
}

/// Parameters: min/max just outside, per element (nothing is set).
fn just_outside_bounds(m: &mut Matrix, c: &Var) {
    let (model, v, id, x, set) = (c.model, c.v, c.id, &c.x, &c.set);
    let cfg = !model.d.arrays.structural.is_empty();
    let first_settable = [St::Cfg, St::Inst]
        .into_iter()
        .find(|&s| (cfg || s != St::Cfg) && settable(v, s));
    let param = v
        .meta()
        .is_some_and(|m| m.causality == Causality::Parameter)
        || v.structural;
    if let (Some(s), true) = (first_settable, param) {
        for (e, (meta, _)) in v.rows.iter().enumerate() {
            let mut bad = Vec::new();
            if let Some(lo) = meta.min {
                bad.push(if v.ty == T3::Float64 {
                    next_down(lo)
                } else {
                    lo - 1.0
                });
            }
            if let Some(hi) = meta.max {
                bad.push(if v.ty == T3::Float64 {
                    -next_down(-hi)
                } else {
                    hi + 1.0
                });
            }
            for b in bad {
                if (v.ty == T3::UInt64 && b < 0.0)
                    || (v.ty == T3::Int32 && (b < f64::from(i32::MIN) || b > f64::from(i32::MAX)))
                {
                    continue;
                }
                let mut y = x.clone();
                y[e] = b;
                let r = on(model, s, |k, from| {
                    let st = set_as(k.c, v.ty, &[v.vr], &y);
                    ensure(st == ERROR, || format!("{st:?}"))
                        .and_then(|_| unchanged(k, v, x))
                        .and_then(|_| k.refused(from, st, set, &[meta.name, "nothing was set"]))
                });
                m.case(set, format_args!("{id} {} = {b:e}", meta.name), r);
            }
        }
    }
}

/// Settable Float64 variables: NaN and inf in every state where settable (nothing is set).
fn non_finite(m: &mut Matrix, c: &Var) {
    let (model, v, id, name, x, set) = (c.model, c.v, c.id, c.name, &c.x, &c.set);
    if v.ty == T3::Float64 {
        for s in [St::Inst, St::Init, St::Step, St::Ev, St::Ctm] {
            if !settable(v, s) {
                continue;
            }
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let r = on(model, s, |k, from| {
                    let before = if s == St::Inst {
                        x.clone()
                    } else {
                        get_f64(k.c, &[v.vr], v.n).1
                    };
                    let mut y = before.clone();
                    y[0] = bad;
                    let st = set_as(k.c, v.ty, &[v.vr], &y);
                    let named = v.rows[0].0.name;
                    ensure(st == ERROR, || format!("{st:?}"))
                        .and_then(|_| unchanged(k, v, &before))
                        .and_then(|_| k.refused(from, st, set, &[named, "not a finite number"]))
                });
                m.case(set, format_args!("{id} {name} = {bad} in {}", s.name()), r);
            }
        }
    }
}

/// Arrays: nValues one too few and one too many; the inner element rows.
fn arrays(m: &mut Matrix, c: &Var) {
    let (model, v, id, name, x, set) = (c.model, c.v, c.id, c.name, &c.x, &c.set);
    // arrays: nValues one too few and one too many; the inner element rows
    if let Some(a) = v.array {
        let get = format!("fmi3Get{}", type_name(v.ty));
        for n in [v.n - 1, v.n + 1] {
            let needles = [format!("nValues = {n}"), format!("hold {} values", v.n)];
            let needles: Vec<&str> = needles.iter().map(|s| s.as_str()).collect();
            let r = on(model, St::Init, |k, from| {
                let st = get_as(k.c, v.ty, &[v.vr], n).0;
                k.refused(from, st, &get, &needles)
            });
            m.case(&get, format_args!("{id} {name} with nValues {n}"), r);
            let mut y = x.clone();
            y.resize(n, 1.0);
            let r = on(model, St::Inst, |k, from| {
                let st = set_as(k.c, v.ty, &[v.vr], &y);
                k.refused(from, st, set, &needles)
            });
            m.case(set, format_args!("{id} {name} with nValues {n}"), r);
        }
        let of = format!("of the array {}", a.name);
        for e in 1..a.capacity {
            let r = on(model, St::Init, |k, from| {
                let st = get_as(k.c, v.ty, &[v.vr + e], 1).0;
                k.refused(from, st, &get, &[&of])
            });
            m.case(&get, format_args!("{id} element row {e} of {}", a.name), r);
            if e == 1 || e == a.capacity - 1 {
                let r = on(model, St::Inst, |k, from| {
                    let st = set_as(k.c, v.ty, &[v.vr + e], &[1.0]);
                    k.refused(from, st, set, &[&of])
                });
                m.case(set, format_args!("{id} element row {e} of {}", a.name), r);
            }
        }
    }
}

#[test]
fn every_variable_with_every_bad_value() {
    let mut m = Matrix::default();
    for model in all_models() {
        for v in &model.vars {
            let c = Var::new(model, v);
            wrong_types(&mut m, &c);
            set_in_every_state(&mut m, &c);
            just_outside_bounds(&mut m, &c);
            non_finite(&mut m, &c);
            arrays(&mut m, &c);
        }
    }
    m.finish_face(
        Case::VERSION,
        Case::CLASSES,
        "every variable with every bad value",
    );
}
