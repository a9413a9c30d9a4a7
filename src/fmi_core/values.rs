//! Get and Set of variable values: lengths, types, settability (the phases and the face's
//! rules), finiteness, ranges, all-or-nothing Set with revalidation of tunable changes,
//! lazy direct feedthrough, and the trailing value references (time, event indicators).
#![forbid(unsafe_code)]

use super::instance::{FmiBoolean, Instance};
use super::outcome::{Done, Outcome};
use super::state::{settable, MachineState};
use crate::operations::Function;
use servo_model::dyn_model::{AccessError, DynModel, TrailingVrs};
use servo_model::variables::{check_range, Causality, VarMeta, VarType};
use std::fmt;

impl Instance {
    // ----- Get ---------------------------------------------------------------------------

    /// `fmi2GetReal`. Allocates nothing unless it logs.
    pub fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Outcome {
        let f = Function::GetReal;
        self.call(f, |this| {
            this.lengths(f, vr.len(), out.len())?;
            let status = this.refresh(f)?;
            let n = this.model.variable_count();
            if this.face.trailing_vrs() && vr.iter().any(|&r| r as usize >= n) {
                this.get_with_trailing(f, vr, out)?;
            } else if let Err((i, e)) = this.model.get_reals(vr, out) {
                return Err(this.access_error(f, i, vr[i], VarType::Real, e));
            }
            // a non-finite value (e.g. outputs after a failed step) comes with a Warning
            let bad = vr.iter().zip(out.iter()).find(|(_, v)| !v.is_finite());
            if let Some((&r, &v)) = bad {
                let name = this.model.variable(r).map_or("?", |(m, _)| m.name);
                let w = this.warning(
                    f,
                    format_args!(
                        "{name} (vr {r}) = {v} is not a finite number (state {}, t = {} s; see the previous messages)",
                        this.layer.machine,
                        this.time()
                    ),
                );
                return Ok(status.worst(w));
            }
            Ok(status)
        })
    }

    /// The value references after the variables (faces with trailing value references):
    /// time and the event indicators.
    pub fn trailing_vrs(&self) -> TrailingVrs {
        TrailingVrs::of(self.model.variable_count(), self.model.me_sizes().1)
    }

    /// The name of a trailing value reference, if the face has them and `vr` is one.
    pub(crate) fn trailing_name(&self, vr: u32) -> Option<String> {
        if !self.face.trailing_vrs() {
            return None;
        }
        let t = self.trailing_vrs();
        if vr == t.time {
            Some(TrailingVrs::TIME_NAME.to_owned())
        } else {
            t.event_indicator(vr).map(TrailingVrs::event_indicator_name)
        }
    }

    /// Get of Real values with time and event indicators among them.
    pub(super) fn get_with_trailing(
        &self,
        f: Function,
        vr: &[u32],
        out: &mut [f64],
    ) -> Outcome<()> {
        let t = self.trailing_vrs();
        let mut z: Option<Vec<f64>> = None;
        for (i, (&r, o)) in vr.iter().zip(out.iter_mut()).enumerate() {
            if r == t.time {
                *o = self.time();
            } else if let Some(k) = t.event_indicator(r) {
                if z.is_none() {
                    let mut v = vec![0.0; t.event_indicators as usize];
                    if let Err(e) = self.model.me_event_indicators(&mut v) {
                        return Err(self.error(
                            f,
                            format_args!("event indicators at t = {} s: {e}", self.time()),
                        ));
                    }
                    z = Some(v);
                }
                *o = z.as_ref().map_or(f64::NAN, |z| z[k]);
            } else {
                *o = self
                    .model
                    .get_real(r)
                    .map_err(|e| self.access_error(f, i, r, VarType::Real, e))?;
            }
        }
        Ok(())
    }

    pub fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Outcome {
        let (f, ty) = (Function::GetInteger, VarType::Integer);
        self.get_values(f, ty, vr, out, |m, r| m.get_integer(r), |v| v)
    }

    /// Booleans as `fmi2Boolean` (C int: 1 / 0).
    /// (`B`: FMI 2.0's `fmi2Boolean`, a C int, or FMI 3.0's `fmi3Boolean`, a C bool: true
    /// is written as 1, false as 0.)
    pub fn get_boolean<B: FmiBoolean>(&mut self, vr: &[u32], out: &mut [B]) -> Outcome {
        let (f, ty) = (Function::GetBoolean, VarType::Boolean);
        self.get_values(f, ty, vr, out, |m, r| m.get_boolean(r), B::from)
    }

    /// The Get of Integers and Booleans: the lengths, the refreshed outputs, then each
    /// value by `get`, written as the face's C value by `to_c`; the first refused value
    /// reference is the error.
    fn get_values<T, C>(
        &mut self,
        f: Function,
        ty: VarType,
        vr: &[u32],
        out: &mut [C],
        get: impl Fn(&dyn DynModel, u32) -> Result<T, AccessError>,
        to_c: impl Fn(T) -> C,
    ) -> Outcome {
        self.call(f, |this| {
            this.lengths(f, vr.len(), out.len())?;
            let status = this.refresh(f)?;
            for (i, (&r, o)) in vr.iter().zip(out.iter_mut()).enumerate() {
                match get(&*this.model, r) {
                    Ok(v) => *o = to_c(v),
                    Err(e) => return Err(this.access_error(f, i, r, ty, e)),
                }
            }
            Ok(status)
        })
    }

    /// The models have no String variables: any value reference is unknown.
    pub fn get_string(&mut self, vr: &[u32]) -> Outcome {
        self.absent_type(Function::GetString, "String", vr)
    }

    pub fn set_string(&mut self, vr: &[u32]) -> Outcome {
        self.absent_type(Function::SetString, "String", vr)
    }

    /// Get or Set `f` of a type no variable of this model has (String; FMI 3.0 also
    /// Float32, the other integer types, Binary, Clock): `nvr = 0` is OK, any value
    /// reference is an error naming it and what it really is.
    pub fn absent_type(&mut self, f: Function, type_label: &str, vr: &[u32]) -> Outcome {
        self.call(f, |this| {
            if let Some(&r) = vr.first() {
                let what = match (this.model.variable(r), this.trailing_name(r)) {
                    (Some((m, t)), _) => {
                        format!(" ({} is a {} variable)", m.name, this.type_name_of(r, t))
                    }
                    (None, Some(name)) => format!(" ({name} is a Float64 variable)"),
                    (None, None) => String::new(),
                };
                return Err(this.error(
                    f,
                    format_args!(
                        "unknown value reference {}[0] = {r}: this model has no {type_label} variables{what}",
                        this.face.arg("vr")
                    ),
                ));
            }
            Ok(Done::Ok)
        })
    }

    // ----- Set ---------------------------------------------------------------------------

    /// Checks one element of a Set array: the variable exists, has the right type, may be
    /// set in the current state, and (for parameters) respects min/max.
    pub(super) fn check_settable(
        &self,
        f: Function,
        i: usize,
        vr: u32,
        wanted: VarType,
        value: Option<f64>,
        shown: &dyn fmt::Display,
    ) -> Outcome<&'static VarMeta> {
        let state = self.layer.machine;
        let Some((meta, ty)) = self.model.variable(vr) else {
            if let Some(name) = self.trailing_name(vr) {
                return Err(self.error(
                    f,
                    format_args!(
                        "valueReferences[{i}] = {vr} is {name}, which cannot be set (time is the independent variable, event indicators are computed); nothing was set"
                    ),
                ));
            }
            return Err(self.access_error(f, i, vr, wanted, AccessError::UnknownReference));
        };
        if ty != wanted {
            return Err(self.access_error(f, i, vr, wanted, AccessError::WrongType { actual: ty }));
        }
        let face_rule = self.face_settable(vr);
        if let Some(Err(why)) = &face_rule {
            return Err(self.error(
                f,
                format_args!("{} (vr {vr}) {why}; nothing was set", meta.name),
            ));
        }
        let may = face_rule.is_some() || self.phase().is_some_and(|p| settable(meta, p));
        if !may {
            return Err(self.error(
                f,
                format_args!(
                    "variable {} (vr {vr}, causality {:?}, variability {:?}) cannot be set in state {}; nothing was set",
                    meta.name, meta.causality, meta.variability, self.face.state_name(state)
                ),
            ));
        }
        if !self.model.has_setter(vr) {
            return Err(self.access_error(f, i, vr, wanted, AccessError::ReadOnly));
        }
        if let Some(v) = value {
            if v.is_nan() || v.is_infinite() {
                return Err(self.error(
                    f,
                    format_args!(
                        "{} (vr {vr}) = {shown}: not a finite number; nothing was set",
                        meta.name
                    ),
                ));
            }
            if meta.causality == Causality::Parameter {
                if let Err(e) = check_range(meta, v) {
                    return Err(self.error(
                        f,
                        format_args!("{} (vr {vr}) = {shown} {e}; nothing was set", meta.name),
                    ));
                }
            }
        }
        Ok(meta)
    }

    /// After tunable parameters changed in StepComplete: the model must still validate,
    /// else the old values come back.
    fn revalidate(&mut self, f: Function, undo: Vec<(u32, OldValue)>) -> Outcome {
        if undo.is_empty() {
            return Ok(Done::Ok);
        }
        if let Err(e) = self.model.validate() {
            for (vr, old) in undo.into_iter().rev() {
                let _ = match old {
                    OldValue::Real(v) => self.model.set_real(vr, v),
                    OldValue::Integer(v) => self.model.set_integer(vr, v),
                    OldValue::Boolean(v) => self.model.set_boolean(vr, v),
                };
            }
            return Err(self.error(f, format_args!("{e}; the previous values were kept")));
        }
        Ok(Done::Ok)
    }

    fn record_old(&self, meta: &VarMeta, vr: u32, undo: &mut Vec<(u32, OldValue)>) {
        if matches!(
            self.layer.machine,
            MachineState::StepComplete | MachineState::EventMode
        ) && meta.causality == Causality::Parameter
        {
            let old = match self.model.variable(vr).map(|(_, t)| t) {
                Some(VarType::Real) => self.model.get_real(vr).map(OldValue::Real),
                Some(VarType::Integer) => self.model.get_integer(vr).map(OldValue::Integer),
                _ => self.model.get_boolean(vr).map(OldValue::Boolean),
            };
            if let Ok(old) = old {
                undo.push((vr, old));
            }
        }
    }

    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Outcome {
        self.set_values(
            Function::SetReal,
            VarType::Real,
            vr,
            values,
            Some,
            |m, r, v| {
                m.set_real(r, v)?;
                // a new value of an input ends its derivatives (FMI 2.0 CS 4.2.1: they
                // apply until the next fmi2SetReal of that input)
                let (order, _) = m.derivative_orders();
                if order > 0
                    && m.variable(r)
                        .is_some_and(|(v, _)| v.causality == Causality::Input)
                {
                    for k in 1..=order {
                        let _ = m.set_input_derivative(r, k, 0.0);
                    }
                }
                Ok(())
            },
        )
    }

    pub fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Outcome {
        let real = |v: i32| Some(f64::from(v));
        self.set_values(
            Function::SetInteger,
            VarType::Integer,
            vr,
            values,
            real,
            |m, r, v| m.set_integer(r, v),
        )
    }

    /// Booleans as `fmi2Boolean`: any nonzero value is true.
    pub fn set_boolean<B: FmiBoolean>(&mut self, vr: &[u32], values: &[B]) -> Outcome {
        self.set_values(
            Function::SetBoolean,
            VarType::Boolean,
            vr,
            values,
            |_| None,
            |m, r, v: B| m.set_boolean(r, v != B::default()),
        )
    }

    /// The one Set: checks the whole array (lengths, then every element: type,
    /// settability, finite, range), then applies it, then revalidates tunable changes.
    /// `real`: the value as a number for the checks (None: Booleans).
    pub(super) fn set_values<T: Copy + fmt::Display>(
        &mut self,
        f: Function,
        ty: VarType,
        vr: &[u32],
        values: &[T],
        real: fn(T) -> Option<f64>,
        set: fn(&mut dyn DynModel, u32, T) -> Result<(), AccessError>,
    ) -> Outcome {
        self.call(f, |this| {
            this.lengths(f, vr.len(), values.len())?;
            for (i, (&r, &v)) in vr.iter().zip(values).enumerate() {
                this.check_settable(f, i, r, ty, real(v), &v)?;
            }
            let mut undo = Vec::new();
            for (i, (&r, &v)) in vr.iter().zip(values).enumerate() {
                if let Some((meta, _)) = this.model.variable(r) {
                    this.record_old(meta, r, &mut undo);
                }
                if let Err(e) = set(&mut *this.model, r, v) {
                    return Err(this.access_error(f, i, r, ty, e));
                }
            }
            this.layer.dirty |= !vr.is_empty();
            this.revalidate(f, undo)
        })
    }
}

enum OldValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}
