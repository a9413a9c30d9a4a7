//! The variable table: one row per FMI variable, the single source of truth for
//! Get/Set dispatch, the generated `modelDescription.xml` and the tests.
//!
//! A row is a [`VarMeta`] (everything descriptive, independent of the model type) plus an
//! [`Access`] (plain `fn` pointers into the model struct). Start values are not written
//! here: they are read from `M::default()` through the getters, so each literal exists once.

use crate::model::error::ModelError;
use std::fmt;

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

/// Direct dependencies of an output on the model's inputs (ModelStructure/Outputs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dependencies {
    /// Not an output: no entry in ModelStructure/Outputs.
    NotApplicable,
    /// `dependencies=""`: no direct feedthrough from any input.
    None,
    /// Depends directly on these inputs (by variable name).
    On(&'static [&'static str]),
}

/// Everything about a variable that does not depend on the model type.
#[derive(Debug, Clone, Copy)]
pub struct VarMeta {
    /// FMI name (structured names such as `cylinder.A` are allowed).
    pub name: &'static str,
    /// What the symbol is, and which equation of model.md defines it.
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    /// `None`: no `initial` attribute (the FMI default for the causality/variability).
    pub initial: Option<Initial>,
    /// Unit name as defined in the exporter's unit table (`None` for dimensionless counts).
    pub unit: Option<&'static str>,
    /// Preferred display unit (must be a display unit of `unit`).
    pub display_unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For outputs: the inputs they depend on directly.
    pub dependencies: Dependencies,
}

impl VarMeta {
    /// A row with only a name and a description; fill in the rest with struct update syntax.
    pub const fn new(name: &'static str, description: &'static str) -> Self {
        VarMeta {
            name,
            description,
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: None,
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            dependencies: Dependencies::NotApplicable,
        }
    }
}

/// A value outside the range a variable declares (its `min` / `max`, which the XML
/// declares too); it carries the whole range so that the message can name it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum OutOfRange {
    BelowMin { min: f64, max: Option<f64> },
    AboveMax { min: Option<f64>, max: f64 },
}

/// `[min, max]` with a missing bound shown as -inf / inf.
fn show_range(min: Option<f64>, max: Option<f64>) -> String {
    let b = |v: Option<f64>, inf: &str| v.map_or(inf.to_owned(), |v| v.to_string());
    format!("[{}, {}]", b(min, "-inf"), b(max, "inf"))
}

impl fmt::Display for OutOfRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            OutOfRange::BelowMin { min, max } => {
                write!(
                    f,
                    "is below its min = {min} (range {})",
                    show_range(Some(min), max)
                )
            }
            OutOfRange::AboveMax { min, max } => {
                write!(
                    f,
                    "is above its max = {max} (range {})",
                    show_range(min, Some(max))
                )
            }
        }
    }
}

/// THE range check of a variable's value: every place that checks a value against the
/// declared range (`fmi2Set*`, initialization, loading a state) calls this, so a range
/// added to a table row is enforced everywhere. (NaN is not refused here: finiteness is
/// checked by `fmi2Set*` and by the models' validation.)
pub fn check_range(meta: &VarMeta, value: f64) -> Result<(), OutOfRange> {
    let (lo, hi) = (meta.min, meta.max);
    if let Some(min) = lo.filter(|m| value < *m) {
        return Err(OutOfRange::BelowMin { min, max: hi });
    }
    if let Some(max) = hi.filter(|m| value > *m) {
        return Err(OutOfRange::AboveMax { min: lo, max });
    }
    Ok(())
}

/// Checks the current value of every Real and Integer parameter of a table against its
/// declared range; the error names the FMI variable, its value and the range.
pub fn check_parameter_ranges<M>(table: &[Variable<M>], model: &M) -> Result<(), ModelError> {
    for v in table
        .iter()
        .filter(|v| v.meta.causality == Causality::Parameter)
    {
        let value = match v.access {
            Access::Real { get, .. } => get(model),
            Access::Integer { get, .. } => f64::from(get(model)),
            Access::Boolean { .. } => continue,
        };
        check_range(&v.meta, value).map_err(|_| ModelError::OutOfRange {
            name: v.meta.name,
            value,
            min: v.meta.min,
            max: v.meta.max,
        })?;
    }
    Ok(())
}

/// Typed access to the model field behind a variable.
pub enum Access<M> {
    Real {
        get: fn(&M) -> f64,
        set: Option<fn(&mut M, f64)>,
    },
    Integer {
        get: fn(&M) -> i32,
        set: Option<fn(&mut M, i32)>,
    },
    Boolean {
        get: fn(&M) -> bool,
        set: Option<fn(&mut M, bool)>,
    },
}

impl<M> Access<M> {
    pub const fn var_type(&self) -> VarType {
        match self {
            Access::Real { .. } => VarType::Real,
            Access::Integer { .. } => VarType::Integer,
            Access::Boolean { .. } => VarType::Boolean,
        }
    }
}

/// A base type of the variable table (`f64`, `i32`, `bool`): how its getter and setter sit
/// in an [`Access`] row, so that one generic body builds or reads the rows of every type.
pub trait BaseType: Copy + Sized + 'static {
    /// The row of a variable of this type.
    fn access<M>(get: fn(&M) -> Self, set: Option<fn(&mut M, Self)>) -> Access<M>;
    /// The getter and the setter of `a`, if it is a row of this type.
    #[allow(clippy::type_complexity)]
    fn accessors<M>(a: &Access<M>) -> Option<(fn(&M) -> Self, Option<fn(&mut M, Self)>)>;
}

macro_rules! base_types {
    ($($t:ty => $variant:ident),*) => {$(
        impl BaseType for $t {
            fn access<M>(get: fn(&M) -> Self, set: Option<fn(&mut M, Self)>) -> Access<M> {
                Access::$variant { get, set }
            }
            fn accessors<M>(a: &Access<M>) -> Option<(fn(&M) -> Self, Option<fn(&mut M, Self)>)> {
                match *a {
                    Access::$variant { get, set } => Some((get, set)),
                    _ => None,
                }
            }
        }
    )*};
}

base_types!(f64 => Real, i32 => Integer, bool => Boolean);

/// One row of a model's variable table. The value reference is the row index.
pub struct Variable<M> {
    pub meta: VarMeta,
    pub access: Access<M>,
}

/// A start (or current) value, type-erased.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl<M> Variable<M> {
    /// Reads the current value of this variable from `model`.
    pub fn value(&self, model: &M) -> Value {
        match self.access {
            Access::Real { get, .. } => Value::Real(get(model)),
            Access::Integer { get, .. } => Value::Integer(get(model)),
            Access::Boolean { get, .. } => Value::Boolean(get(model)),
        }
    }

    /// Whether the XML must carry a `start` attribute for this variable (FMI 2.0: initial
    /// exact or approx, or causality input).
    pub fn has_start(&self) -> bool {
        self.meta.causality == Causality::Input
            || matches!(
                effective_initial(&self.meta),
                Some(Initial::Exact) | Some(Initial::Approx)
            )
    }
}

/// The `initial` that applies to a variable: its own, else the FMI 2.0 default for its
/// causality and variability (`None` for inputs and the independent variable, which have
/// no `initial`).
pub fn effective_initial(meta: &VarMeta) -> Option<Initial> {
    if let Some(i) = meta.initial {
        return Some(i);
    }
    use Causality as C;
    use Variability as V;
    match (meta.causality, meta.variability) {
        (C::Input, _) | (C::Independent, _) => None,
        (_, V::Constant) => Some(Initial::Exact),
        (C::Parameter, _) => Some(Initial::Exact),
        (C::CalculatedParameter, _) => Some(Initial::Calculated),
        (C::Output, _) | (C::Local, _) => Some(Initial::Calculated),
    }
}

/// A compact, deterministic 128-bit FNV-1a hash, used for GUIDs derived from a model's
/// interface and for snapshot checksums.
pub fn fnv1a128(chunks: &[&[u8]]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    let mut h = OFFSET;
    for c in chunks {
        for &b in *c {
            h ^= b as u128;
            h = h.wrapping_mul(PRIME);
        }
        // separate chunks so that ("ab","c") != ("a","bc")
        h ^= 0xff;
        h = h.wrapping_mul(PRIME);
    }
    h
}

/// The GUID of a model, derived from its interface: model identifier plus, for every
/// variable in table order, its name, value reference, type, causality, variability,
/// initial and unit. It changes exactly when the interface does. Format: `{8-4-4-4-12}`.
pub fn interface_guid<M>(model_identifier: &str, vars: &[Variable<M>]) -> String {
    let mut text = String::from(model_identifier);
    for (vr, v) in vars.iter().enumerate() {
        use std::fmt::Write;
        let _ = write!(
            text,
            "|{}:{}:{:?}:{:?}:{:?}:{:?}:{}",
            v.meta.name,
            vr,
            v.access.var_type(),
            v.meta.causality,
            v.meta.variability,
            effective_initial(&v.meta),
            v.meta.unit.unwrap_or("")
        );
    }
    let h = fnv1a128(&[text.as_bytes()]);
    let hex = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Toy {
        a: f64,
    }

    fn table(unit: &'static str, name: &'static str) -> Vec<Variable<Toy>> {
        vec![Variable {
            meta: VarMeta {
                causality: Causality::Output,
                unit: Some(unit),
                ..VarMeta::new(name, "toy")
            },
            access: Access::Real {
                get: |s: &Toy| s.a,
                set: None,
            },
        }]
    }

    #[test]
    fn guid_follows_the_interface_exactly() {
        let g = interface_guid("Toy", &table("m", "y"));
        assert_eq!(g, interface_guid("Toy", &table("m", "y")), "deterministic");
        assert_ne!(g, interface_guid("Toy", &table("s", "y")), "unit change");
        assert_ne!(g, interface_guid("Toy", &table("m", "z")), "name change");
        assert_ne!(
            g,
            interface_guid("Toy2", &table("m", "y")),
            "identifier change"
        );
        assert_eq!(g.len(), 38);
        assert!(g.starts_with('{') && g.ends_with('}'));
        let _ = Toy { a: 0.0 }.a;
    }

    #[test]
    fn fnv_separates_chunks() {
        assert_ne!(fnv1a128(&[b"ab", b"c"]), fnv1a128(&[b"a", b"bc"]));
    }
}
