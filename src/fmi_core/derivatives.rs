//! Derivatives: input derivatives (set), output derivatives, and the directional and
//! adjoint derivatives from the model's exact Jacobian columns.
#![forbid(unsafe_code)]

use super::instance::Instance;
use super::layer::Interface;
use super::outcome::{Done, Outcome};
use super::state::MachineState;
use crate::operations::Function;
use servo_model::dyn_model::AccessError;
use servo_model::model::MeKind;
use servo_model::variables::{Causality, VarMeta, VarType};

/// What a value reference of fmi2GetDirectionalDerivative designates.
#[derive(Debug, Clone, Copy)]
enum Operand {
    /// A variable-table row (input or output).
    Row(usize),
    /// Continuous state number k (a known), or its derivative (an unknown).
    State(usize),
}

impl Instance {
    // ----- input and output derivatives --------------------------------------------------

    /// Checks element `i` of a derivative call: `vr[i]` is a Real variable of causality
    /// `causality`, and `order[i]` lies in 1..=`max`.
    pub(super) fn check_derivative(
        &self,
        f: Function,
        i: usize,
        vr: u32,
        order: i32,
        causality: Causality,
        max: u32,
    ) -> Outcome<&'static VarMeta> {
        let Some((meta, ty)) = self.model.variable(vr) else {
            return Err(self.access_error(f, i, vr, VarType::Real, AccessError::UnknownReference));
        };
        if ty != VarType::Real {
            return Err(self.access_error(
                f,
                i,
                vr,
                VarType::Real,
                AccessError::WrongType { actual: ty },
            ));
        }
        if meta.causality != causality {
            let what = if causality == Causality::Input {
                "input"
            } else {
                "output"
            };
            return Err(self.error(
                f,
                format_args!(
                    "{}[{i}] = {vr} ({}) has causality {:?}, not {what}: only {what}s have {what} derivatives",
                    self.face.arg("vr"),
                    meta.name,
                    meta.causality
                ),
            ));
        }
        if order < 1 || order as u32 > max {
            return Err(self.error(
                f,
                format_args!(
                    "{}[{i}] = {order} for {}[{i}] = {vr} ({}) is not available: this FMU supports orders 1..{max}",
                    self.face.arg("order"),
                    self.face.arg("vr"),
                    meta.name
                ),
            ));
        }
        Ok(meta)
    }

    /// `fmi2SetRealInputDerivatives`: checks the whole array (lengths, every element:
    /// input, order, finite value), then hands the derivatives to the model; they apply
    /// from the current time over the next `fmi2DoStep` ([`servo_model::model::Model::set_input_derivative`]).
    pub fn set_real_input_derivatives(
        &mut self,
        vr: &[u32],
        order: &[i32],
        values: &[f64],
    ) -> Outcome {
        let f = Function::SetRealInputDerivatives;
        let (max, _) = self.model.derivative_orders();
        if max == 0 {
            // a capability not offered: fmi2Error in every state, as `unsupported`
            return self.unsupported(f, "canInterpolateInputs");
        }
        self.call(f, |this| {
            this.lengths(f, vr.len(), values.len())?;
            this.lengths(f, vr.len(), order.len())?;
            for (i, ((&r, &k), &v)) in vr.iter().zip(order).zip(values).enumerate() {
                let meta = this.check_derivative(f, i, r, k, Causality::Input, max)?;
                if !v.is_finite() {
                    return Err(this.error(
                        f,
                        format_args!(
                            "value[{i}] = {v} (order {k} derivative of {}, vr {r}) is not a finite number; nothing was set",
                            meta.name
                        ),
                    ));
                }
            }
            for (i, ((&r, &k), &v)) in vr.iter().zip(order).zip(values).enumerate() {
                if let Err(e) = this.model.set_input_derivative(r, k as u32, v) {
                    let name = this.model.variable(r).map_or("?", |(m, _)| m.name);
                    return Err(this.error(
                        f,
                        format_args!("vr[{i}] = {r} ({name}), order {k}: {e}"),
                    ));
                }
            }
            Ok(Done::Ok)
        })
    }

    /// `fmi2GetDirectionalDerivative`: `dv_unknown = J dv_known` at the current point, J the
    /// exact Jacobian of the unknowns (Real outputs; in Model Exchange also state
    /// derivatives) with respect to the knowns (Real inputs; in Model Exchange also
    /// continuous states), from the model's own equations by dual numbers
    /// ([`servo_model::model::ModelExchange::directional`]). Co-Simulation: the Jacobian of the
    /// outputs with respect to the inputs at the current communication point (0 where an
    /// output has no direct feedthrough). Not in Initialization Mode (the Jacobian of the
    /// initial unknowns is not provided). Allocates its scratch (not a step's hot path).
    pub fn get_directional_derivative(
        &mut self,
        unknown: &[u32],
        known: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Outcome {
        let f = Function::GetDirectionalDerivative;
        self.exact_jacobian(f, "providesDirectionalDerivative", |this| {
            this.directional_product(f, unknown, known, dv_known, dv_unknown)
        })
    }

    /// What both Jacobian products check first: the capability (else refused naming
    /// `capability`), the state table and the state a Jacobian may be taken in; then `body`.
    fn exact_jacobian(
        &mut self,
        f: Function,
        capability: &str,
        body: impl FnOnce(&mut Self) -> Outcome,
    ) -> Outcome {
        if !self.model.provides_directional_derivative() {
            return self.unsupported(f, capability);
        }
        self.call(f, |this| {
            this.directional_state(f)?;
            body(this)
        })
    }

    /// `fmi3GetAdjointDerivative`: `sensitivity = seed^T J`, J as for
    /// [`Self::get_directional_derivative`] (rows: the unknowns, columns: the knowns), one
    /// column per known from the same dual-number pass.
    pub fn get_adjoint_derivative(
        &mut self,
        unknown: &[u32],
        known: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Outcome {
        let f = Function::GetAdjointDerivative;
        self.exact_jacobian(f, "providesAdjointDerivatives", |this| {
            this.lengths(f, unknown.len(), seed.len())?;
            this.lengths(f, known.len(), sensitivity.len())?;
            if let Some((i, v)) = seed.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(this.error(
                    f,
                    format_args!(
                        "seed[{i}] = {v} (seed of unknowns[{i}] = {}) is not a finite number",
                        unknown[i]
                    ),
                ));
            }
            let mut column = vec![0.0; unknown.len()];
            let mut status = Done::Ok;
            for (&k, out) in known.iter().zip(sensitivity.iter_mut()) {
                status = status.worst(this.directional_product(
                    f,
                    unknown,
                    std::slice::from_ref(&k),
                    &[1.0],
                    &mut column,
                )?);
                *out = column.iter().zip(seed).map(|(c, s)| c * s).sum();
            }
            Ok(status)
        })
    }

    /// Directional and adjoint derivatives in every state the table allows. In
    /// Initialization Mode (FMI 2.0 section 2.1.9, FMI 3.0.2 section 3.2.3: the Jacobian of
    /// the initial unknowns with respect to the knowns of `InitialUnknowns`) the point is
    /// the one the start values and inputs give (the outputs are recomputed first).
    pub(super) fn directional_state(&mut self, f: Function) -> Outcome<()> {
        if self.layer.machine == MachineState::InitializationMode {
            self.refresh(f)?;
        }
        Ok(())
    }

    /// Initialization Mode: a known that the Jacobian of the initial unknowns does not
    /// provide (a state, an initial unknown itself; a parameter, whose partial derivatives
    /// the model does not compute), or a state as unknown (its start value does not follow
    /// the inputs: 0). A refusal is a Discard: the instance stays usable.
    fn init_operand(&self, f: Function, known: bool, i: usize, vr: u32) -> Outcome<bool> {
        let me_rows = self.model.me_variables();
        let n_table = self.model.variable_count() - me_rows.len();
        let me_kind = (vr as usize)
            .checked_sub(n_table)
            .and_then(|k| me_rows.get(k))
            .map(|v| v.kind);
        let arg = self
            .face
            .arg(if known { "vKnown_ref" } else { "vUnknown_ref" });
        match (known, me_kind) {
            (true, Some(_)) => Err(self.discard(
                f,
                format_args!(
                    "{arg}[{i}] = {vr}: in Initialization Mode the continuous states and their derivatives are initial unknowns (initial = calculated), not knowns; the knowns there are the Real inputs"
                ),
            )),
            (true, None) => match self.model.variable(vr) {
                Some((meta, _)) if meta.causality == Causality::Parameter => Err(self.discard(
                    f,
                    format_args!(
                        "{arg}[{i}] = {vr} ({}): the Jacobian of the initial unknowns is provided with respect to the Real inputs, not to parameters (differentiate by finite differences of {})",
                        meta.name,
                        self.fname(Function::SetReal)
                    ),
                )),
                _ => Ok(false),
            },
            (false, Some(MeKind::State { .. })) => Ok(true),
            _ => Ok(false),
        }
    }

    /// `dv_unknown = J dv_known` (the body of the directional derivative; the state check
    /// is the caller's).
    pub(super) fn directional_product(
        &self,
        f: Function,
        unknown: &[u32],
        known: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Outcome {
        let arg = |a| self.face.arg(a);
        self.lengths(f, known.len(), dv_known.len())?;
        self.lengths(f, unknown.len(), dv_unknown.len())?;
        let me = self.layer.interface == Interface::ModelExchange;
        let (n_states, _) = self.model.me_sizes();
        let n_table = self.model.variable_count();
        let mut ds = vec![0.0; n_states];
        let mut du = vec![0.0; n_table];
        let (known_arg, unknown_arg) = (arg("vKnown_ref"), arg("vUnknown_ref"));
        let init = self.layer.machine == MachineState::InitializationMode;
        for (i, (&vr, &dv)) in known.iter().zip(dv_known).enumerate() {
            if init {
                self.init_operand(f, true, i, vr)?;
            }
            let slot = self.directional_operand(f, known_arg, i, vr, me, true)?;
            if !dv.is_finite() {
                return Err(self.error(
                    f,
                    format_args!(
                        "{}[{i}] = {dv} (seed of {}[{i}] = {vr}) is not a finite number",
                        arg("dvKnown"),
                        arg("vKnown_ref")
                    ),
                ));
            }
            match slot {
                Operand::Row(r) => du[r] += dv,
                Operand::State(k) => ds[k] += dv,
            }
        }
        for (i, &vr) in unknown.iter().enumerate() {
            // Initialization Mode: a state (ME) is an initial unknown, tangent 0
            if !(init && me && self.init_operand(f, false, i, vr)?) {
                self.directional_operand(f, unknown_arg, i, vr, me, false)?;
            }
        }
        let mut d_der = vec![0.0; n_states];
        // Initialization Mode: the outputs follow the inputs at the start point in both
        // interfaces (the Model Exchange view; the states do not follow the inputs)
        if let Err(e) =
            self.model
                .directional(!me && !init, &ds, &du, &mut d_der, unknown, dv_unknown)
        {
            // the point is outside the model's domain (e.g. beyond a barrier): Discard,
            // the instance stays usable
            return Err(self.discard(f, format_args!("at t = {} s: {e}", self.time())));
        }
        // as fmi2GetReal: a non-finite value (extreme seeds or states) comes with a Warning
        if let Some((i, v)) = dv_unknown.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Ok(self.warning(
                f,
                format_args!(
                    "{}[{i}] = {v} ({}[{i}] = {}) is not a finite number (t = {} s)",
                    arg("dvUnknown"),
                    arg("vUnknown_ref"),
                    unknown[i],
                    self.time()
                ),
            ));
        }
        Ok(Done::Ok)
    }

    /// Classifies operand `i` of fmi2GetDirectionalDerivative: a known (`known`) must be a
    /// Real input or, in Model Exchange, a continuous state; an unknown a Real output or,
    /// in Model Exchange, a state derivative. `Err` (logged) names the argument, the value
    /// reference, the variable and what it is.
    fn directional_operand(
        &self,
        f: Function,
        arg: &str,
        i: usize,
        vr: u32,
        me: bool,
        known: bool,
    ) -> Outcome<Operand> {
        let Some((meta, ty)) = self.model.variable(vr) else {
            return Err(self.error(
                f,
                format_args!("{arg}[{i}] = {vr} is not a value reference of this FMU"),
            ));
        };
        let row = vr as usize;
        // the ME rows follow the variable table (value reference = table length + k)
        let me_rows = self.model.me_variables();
        let n_table = self.model.variable_count() - me_rows.len();
        let me_kind = row
            .checked_sub(n_table)
            .and_then(|k| me_rows.get(k))
            .map(|v| v.kind);
        let ok = match (known, me_kind) {
            (true, None) => (ty == VarType::Real && meta.causality == Causality::Input)
                .then_some(Operand::Row(row)),
            (true, Some(MeKind::State { index, .. })) => me.then_some(Operand::State(index)),
            (false, None) => (ty == VarType::Real && meta.causality == Causality::Output)
                .then_some(Operand::Row(row)),
            (false, Some(MeKind::Derivative { index })) => me.then_some(Operand::State(index)),
            _ => None,
        };
        ok.ok_or_else(|| {
            let allowed = match (known, me) {
                (true, true) => "a Real input or a continuous state",
                (true, false) => "a Real input (Co-Simulation: the states are not knowns)",
                (false, true) => "a Real output or a state derivative",
                (false, false) => "a Real output (Co-Simulation)",
            };
            self.error(
                f,
                format_args!(
                    "{arg}[{i}] = {vr} ({}, causality {:?}) is not {allowed}",
                    meta.name, meta.causality
                ),
            )
        })
    }

    /// `fmi2GetRealOutputDerivatives`: the exact derivatives from the model's equations at
    /// the current time ([`servo_model::model::Model::output_derivative`]).
    pub fn get_real_output_derivatives(
        &mut self,
        vr: &[u32],
        order: &[i32],
        out: &mut [f64],
    ) -> Outcome {
        let f = Function::GetRealOutputDerivatives;
        let (_, max) = self.model.derivative_orders();
        if max == 0 && self.face.capability_before_state() {
            // a capability not offered, refused in every state (FMI 2.0)
            return self.unsupported_order(f);
        }
        self.call(f, |this| {
            // else the state table first (FMI 3.0: fmi3GetOutputDerivatives is a
            // Co-Simulation function of Step Mode), then the capability
            if max == 0 {
                return Err(this.error(
                    f,
                    format_args!("not supported by this FMU (maxOutputDerivativeOrder is 0 in modelDescription.xml)"),
                ));
            }
            this.lengths(f, vr.len(), out.len())?;
            this.lengths(f, vr.len(), order.len())?;
            for (i, (&r, &k)) in vr.iter().zip(order).enumerate() {
                this.check_derivative(f, i, r, k, Causality::Output, max)?;
            }
            let mut status = Done::Ok;
            for (i, ((&r, &k), o)) in vr.iter().zip(order).zip(out.iter_mut()).enumerate() {
                let name = this.model.variable(r).map_or("?", |(m, _)| m.name);
                match this.model.output_derivative(r, k as u32) {
                    // as fmi2GetReal: a non-finite value (extreme inputs) comes with a Warning
                    Ok(v) if !v.is_finite() && status == Done::Ok => {
                        *o = v;
                        status = this.warning(
                            f,
                            format_args!(
                                "{}[{i}] = {r} ({name}), order {k} = {v} is not a finite number (t = {} s)",
                                this.face.arg("vr"),
                                this.time()
                            ),
                        );
                    }
                    Ok(v) => *o = v,
                    Err(e) => {
                        return Err(this.error(
                            f,
                            format_args!(
                                "{}[{i}] = {r} ({name}), order {k}, at t = {} s: {e}",
                                this.face.arg("vr"),
                                this.time()
                            ),
                        ));
                    }
                }
            }
            Ok(status)
        })
    }
}
