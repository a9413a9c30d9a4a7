//! The array view of the core (for the faces that serve it, [`Face::array_view`]: FMI
//! 3.0): array variables, structural parameters
//! and Configuration Mode over the one scalar core ([`servo_model::arrays`] is the model
//! layer's description of it).
//!
//! - A Get or Set names array variables by their value reference; `Instance::expand`
//!   turns the list into the element rows (the scalar core then checks and moves the
//!   values exactly as for scalars: types, settability, ranges, all-or-nothing Set) after
//!   checking that `nValues` is the total size, and refuses the rows of inner elements,
//!   which are not variables of the array view.
//! - The structural parameters (the network grid) are `UInt64` in FMI 3.0 and can be set in
//!   Configuration Mode only, where nothing else can be set; leaving it checks that every
//!   array fits its capacity.
//! - Model Exchange lists the states of [`servo_model::arrays::ArrayLayout::state_segments`]: the
//!   plant's, then the active elements of the weight arrays, so that the state vector has
//!   exactly 3 x (net.grid1 net.grid2 net.grid3) weights.

#![forbid(unsafe_code)]

#[allow(unused_imports)] // the doc links
use super::face::Face;
use super::instance::Instance;
use super::outcome::{Done, Outcome};
use super::state::MachineState;
use crate::operations::Function;
use servo_model::arrays::{ArrayLayout, Extent, StateSegments};
use servo_model::variables::VarType;

/// Element rows of an expanded value-reference list: on the stack up to its capacity.
pub struct Expanded {
    stack: [u32; Expanded::STACK],
    len: usize,
    heap: Vec<u32>,
}

impl Default for Expanded {
    fn default() -> Self {
        Expanded {
            stack: [0; Expanded::STACK],
            len: 0,
            heap: Vec::new(),
        }
    }
}

impl Expanded {
    const STACK: usize = 1024;

    /// Room for `n` rows in all (fallible: an importer's count must not abort the host).
    fn reserve(&mut self, n: usize) -> Result<(), std::collections::TryReserveError> {
        if n <= Self::STACK {
            return Ok(());
        }
        self.heap
            .try_reserve_exact(n.saturating_sub(self.heap.len()))
    }

    fn push(&mut self, vr: u32) {
        if self.len < Self::STACK {
            self.stack[self.len] = vr;
        } else {
            if self.heap.is_empty() {
                self.heap.extend_from_slice(&self.stack);
            }
            self.heap.push(vr);
        }
        self.len += 1;
    }

    pub fn as_slice(&self) -> &[u32] {
        if self.len <= Self::STACK {
            &self.stack[..self.len]
        } else {
            &self.heap
        }
    }
}

impl Instance {
    /// The array view of this instance's model (empty under a face without one: FMI 2.0).
    pub(crate) fn layout(&self) -> &'static ArrayLayout {
        if self.face.array_view() {
            self.model.arrays()
        } else {
            &servo_model::model::NO_ARRAYS
        }
    }

    /// The face's type name of variable `vr` of core type `t` (a structural parameter is a
    /// `UInt64` in FMI 3.0).
    pub(crate) fn type_name_of(&self, vr: u32, t: VarType) -> &'static str {
        if self.layout().is_structural(vr) {
            "UInt64"
        } else {
            self.face.type_name(t)
        }
    }

    /// Whether a value-reference list needs [`Instance::expand`] (it names an array or an
    /// inner element); false for the scalars-only lists of the step's hot path.
    pub(crate) fn needs_expansion(&self, vr: &[u32]) -> bool {
        let l = self.layout();
        !l.arrays.is_empty()
            && vr
                .iter()
                .any(|&r| l.covers(r) && (l.array(r).is_some() || l.inner_element(r).is_some()))
    }

    /// The element rows of `vr` (arrays replaced by their current elements) into `out`,
    /// after checking that they hold `n_values` values (else an error naming the sizes).
    ///
    /// Bounded: the sizes are added up first (no element is pushed while counting), and a
    /// list whose total differs from `n_values` is refused before anything is pushed; so
    /// `out` never holds more than `n_values` rows, the count of the importer's own value
    /// array, however often the list repeats an array's value reference. The room is
    /// reserved fallibly: out of memory is a logged Error, not an abort.
    pub(crate) fn expand(
        &self,
        f: Function,
        vr: &[u32],
        n_values: usize,
        label: &str,
        out: &mut Expanded,
    ) -> Outcome<()> {
        let l = self.layout();
        let mut first_array = None;
        let mut total: usize = 0;
        for (i, &r) in vr.iter().enumerate() {
            if let Some((a, k)) = l.inner_element(r) {
                return Err(self.error(
                    f,
                    format_args!(
                        "valueReferences[{i}] = {r} is the row of element {} of the array {} (vr {}), not a variable of FMI 3.0: address the array by its value reference {}",
                        k + 1,
                        a.name,
                        a.vr,
                        a.vr
                    ),
                ));
            }
            let n = match l.array(r) {
                Some(a) => {
                    let n = l.len(a, &*self.model);
                    first_array.get_or_insert((a, n));
                    n as usize
                }
                None => 1,
            };
            total = total.saturating_add(n);
        }
        if total != n_values {
            let example = first_array.map_or(String::new(), |(a, n)| {
                let how = match a.extent {
                    Extent::Fixed(_) => "fixed".to_owned(),
                    Extent::Structural(d) => self.dims_text(&d),
                };
                format!(" ({} has {n} elements: {how})", a.name)
            });
            return Err(self.error(
                f,
                format_args!(
                    "{label} = {n_values}, but these {} variables hold {total} values{example}; nothing was transferred",
                    vr.len(),
                ),
            ));
        }
        if out.reserve(total).is_err() {
            return Err(self.error(
                f,
                format_args!(
                    "{label} = {n_values}: no memory for the element rows of these {} variables; nothing was transferred",
                    vr.len()
                ),
            ));
        }
        for &r in vr {
            match l.array(r) {
                Some(a) => {
                    for k in 0..l.len(a, &*self.model) {
                        out.push(r + k);
                    }
                }
                None => out.push(r),
            }
        }
        debug_assert_eq!(out.len, n_values);
        Ok(())
    }

    /// `net.grid1*net.grid2*net.grid3 = 3*3*1`: a structural size for messages.
    fn dims_text(&self, dims: &[u32]) -> String {
        let names: Vec<&str> = dims
            .iter()
            .map(|&d| self.model.variable(d).map_or("?", |(m, _)| m.name))
            .collect();
        let values: Vec<String> = dims
            .iter()
            .map(|&d| {
                self.model
                    .get_integer(d)
                    .map_or("?".into(), |v| v.to_string())
            })
            .collect();
        format!("{} = {}", names.join("*"), values.join("*"))
    }

    /// FMI 3.0 Int32/Float64/Boolean access of a structural parameter (a `UInt64`): the
    /// error naming it.
    pub(crate) fn refuse_structural(&self, f: Function, vr: &[u32], ty: &str) -> Outcome<()> {
        let l = self.layout();
        match vr.iter().position(|&r| l.is_structural(r)) {
            None => Ok(()),
            Some(i) => {
                let r = vr[i];
                let name = self.model.variable(r).map_or("?", |(m, _)| m.name);
                Err(self.error(
                    f,
                    format_args!(
                        "valueReferences[{i}] = {r} ({name}) is a UInt64 variable (a structural parameter), not {ty}: use {}/{}",
                        self.fname(Function::GetUInt64),
                        self.fname(Function::SetUInt64)
                    ),
                ))
            }
        }
    }

    /// The error for a `UInt64` access of a value reference that is not a structural
    /// parameter (the only UInt64 variables).
    fn not_uint64(&self, f: Function, i: usize, r: u32) -> super::outcome::Failure {
        let l = self.layout();
        let what = if let Some(a) = l.array(r) {
            format!("{} is a Float64 array", a.name)
        } else if let Some((a, k)) = l.inner_element(r) {
            format!(
                "it is the row of element {} of the array {}, not a variable",
                k + 1,
                a.name
            )
        } else {
            match (self.model.variable(r), self.trailing_name(r)) {
                (Some((m, t)), _) => {
                    format!("{} is a {} variable", m.name, self.type_name_of(r, t))
                }
                (None, Some(name)) => format!("{name} is a Float64 variable"),
                (None, None) => String::new(),
            }
        };
        let names: Vec<&str> = l
            .structural
            .iter()
            .map(|&d| self.model.variable(d).map_or("?", |(m, _)| m.name))
            .collect();
        let have = if names.is_empty() {
            "this model has no UInt64 variables".to_owned()
        } else {
            format!(
                "the UInt64 variables are the structural parameters {}",
                names.join(", ")
            )
        };
        if what.is_empty() {
            // no variable has it (as every typed Get and Set says of such a reference)
            return self.error(
                f,
                format_args!("unknown value reference valueReferences[{i}] = {r}; {have}"),
            );
        }
        self.error(
            f,
            format_args!("valueReferences[{i}] = {r}: {what}; {have}"),
        )
    }

    /// `fmi3GetUInt64`: the structural parameters.
    pub fn get_uint64(&mut self, vr: &[u32], out: &mut [u64]) -> Outcome {
        let f = Function::GetUInt64;
        self.call(f, |this| {
            if let Some(i) = vr.iter().position(|&r| !this.layout().is_structural(r)) {
                return Err(this.not_uint64(f, i, vr[i]));
            }
            this.lengths(f, vr.len(), out.len())?;
            for (i, (&r, o)) in vr.iter().zip(out.iter_mut()).enumerate() {
                match this.model.get_integer(r) {
                    Ok(v) => *o = v.max(0) as u64,
                    Err(e) => return Err(this.access_error(f, i, r, VarType::Integer, e)),
                }
            }
            Ok(Done::Ok)
        })
    }

    /// `fmi3SetUInt64`: the structural parameters, in Configuration Mode (the core's Set:
    /// the whole array checked against the declared ranges first).
    pub fn set_uint64(&mut self, vr: &[u32], values: &[u64]) -> Outcome {
        let f = Function::SetUInt64;
        self.call(f, |this| {
            if let Some(i) = vr.iter().position(|&r| !this.layout().is_structural(r)) {
                return Err(this.not_uint64(f, i, vr[i]));
            }
            this.lengths(f, vr.len(), values.len())?;
            this.set_values(
                f,
                VarType::Integer,
                vr,
                values,
                |v| Some(v as f64),
                |m, r, v| m.set_integer(r, v.min(i32::MAX as u64) as i32),
            )
        })
    }

    /// The rules of a Set beyond the settability phases ([`super::state::settable`]): a
    /// structural parameter only in Configuration Mode, and nothing else there (faces
    /// with the array view; FMI 3.0.2 section 2.3.6); continuous-time states by value
    /// reference where the face allows them ([`Face::states_settable`]: FMI 3.0.2
    /// sections 3.2.1 and 2.3.5; FMI 2.0 in Continuous-Time Mode, an interoperability
    /// choice). `None`: the ordinary rules apply.
    pub(crate) fn face_settable(&self, vr: u32) -> Option<Result<(), String>> {
        let state_by_vr = self
            .face
            .states_settable(self.layer.interface, self.layer.machine)
            && self.is_state_row(vr);
        if state_by_vr {
            return Some(Ok(()));
        }
        if !self.face.array_view() {
            return None;
        }
        let structural = self.layout().is_structural(vr);
        let cfg = self.layer.machine == MachineState::ConfigurationMode;
        match (structural, cfg) {
            (false, false) => None,
            (true, true) => Some(Ok(())),
            (true, false) => Some(Err(format!(
                "is a structural parameter: it can be set in Configuration Mode only ({} from Instantiated), not in state {}",
                self.fname(Function::EnterConfigurationMode),
                self.machine_name()
            ))),
            (false, true) => Some(Err(format!(
                "cannot be set in Configuration Mode, where only the structural parameters can be set ({} first)",
                self.fname(Function::ExitConfigurationMode)
            ))),
        }
    }

    /// Whether `vr` is the row of a continuous state (a Model Exchange row).
    fn is_state_row(&self, vr: u32) -> bool {
        let rows = self.model.me_variables();
        let table = self.model.variable_count() - rows.len();
        (vr as usize)
            .checked_sub(table)
            .and_then(|k| rows.get(k))
            .is_some_and(|r| matches!(r.kind, servo_model::model::MeKind::State { .. }))
    }

    /// `fmi3EnterConfigurationMode`: from Instantiated into Configuration Mode for a model
    /// with structural parameters; Reconfiguration Mode (from Event or Step Mode) and a
    /// model without them are refused with the reason.
    pub fn enter_configuration_mode(&mut self) -> Outcome {
        let f = Function::EnterConfigurationMode;
        self.call(f, |this| {
            if this.layout().structural.is_empty() {
                return Err(this.error(
                    f,
                    format_args!("this FMU has no structural parameters, so there is no Configuration Mode"),
                ));
            }
            if this.layer.machine != MachineState::Instantiated {
                return Err(this.error(
                    f,
                    format_args!(
                        "Reconfiguration Mode (from state {}) is not offered: the structural parameters are fixed (variability fixed), they can be changed in Configuration Mode before initialization",
                        this.machine_name()
                    ),
                ));
            }
            this.layer.machine = MachineState::ConfigurationMode;
            Ok(Done::Ok)
        })
    }

    /// `fmi3ExitConfigurationMode`: back to Instantiated once every array fits its
    /// capacity (else an error naming the sizes; the instance is then in state Error).
    pub fn exit_configuration_mode(&mut self) -> Outcome {
        let f = Function::ExitConfigurationMode;
        self.call(f, |this| {
            let l = this.layout();
            for a in &l.arrays {
                let n = l.requested_len(a, &*this.model);
                if let Extent::Structural(d) = a.extent {
                    if n == 0 || n > u64::from(a.capacity) {
                        return Err(this.error(
                            f,
                            format_args!(
                                "{} = {n}: the array {} needs 1 to {} elements (nodes per network)",
                                this.dims_text(&d),
                                a.name,
                                a.capacity
                            ),
                        ));
                    }
                }
            }
            this.layer.machine = MachineState::Instantiated;
            Ok(Done::Ok)
        })
    }

    /// The continuous states the face lists: without the array view (FMI 2.0) those of
    /// the archive's grid (see [`servo_model::fmus::ModelEntry::sized`]; all of them for
    /// the full interface); with it, those of the structural grid.
    pub(crate) fn state_segments(&self) -> StateSegments {
        let n = self.model.me_sizes().0;
        let l = self.layout();
        if !self.face.array_view() {
            self.model.sized_state_segments()
        } else if l.arrays.is_empty() {
            StateSegments::all(n)
        } else {
            let table = self.model.variable_count() - self.model.me_variables().len();
            l.state_segments(&*self.model, table)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Expanded;

    /// The element list spills from the stack to the heap past its capacity, in order.
    #[test]
    fn expanded_keeps_order_across_the_spill() {
        for n in [
            0,
            1,
            Expanded::STACK - 1,
            Expanded::STACK,
            Expanded::STACK + 1,
            3000,
        ] {
            let mut e = Expanded::default();
            for k in 0..n as u32 {
                e.push(k * 3);
            }
            let want: Vec<u32> = (0..n as u32).map(|k| k * 3).collect();
            assert_eq!(e.as_slice(), &want[..], "{n}");
        }
    }
}
