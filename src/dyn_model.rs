//! Type erasure of [`Model`]: an object-safe trait so that one FMI layer can host any of
//! the FMU models behind a `Box<dyn DynModel>`. Safe code; no FMI types.

use crate::model::{Model, ModelError, ModelInfo, StepResult};
use crate::variables::{check_parameter_ranges, Access, VarMeta, VarType};

/// Why a Get or Set by value reference was refused.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AccessError {
    /// No variable has this value reference.
    UnknownReference,
    /// The variable exists but has another base type.
    WrongType { actual: VarType },
    /// The variable has no setter (outputs, calculated values).
    ReadOnly,
}

/// Object-safe view of a [`Model`]. Implemented for every `M: Model`.
pub trait DynModel: Send {
    fn info(&self) -> &'static ModelInfo;
    /// Number of variables (value references are 0..n).
    fn variable_count(&self) -> usize;
    /// Metadata and base type of a variable.
    fn variable(&self, vr: u32) -> Option<(&'static VarMeta, VarType)>;
    /// Whether the variable has a setter (the FMI layer checks a whole Set array before
    /// applying any of it).
    fn has_setter(&self, vr: u32) -> bool;

    fn get_real(&self, vr: u32) -> Result<f64, AccessError>;
    /// Reads several Reals at once (one table lookup for the whole array): on failure the
    /// index into `vr` and the reason.
    fn get_reals(&self, vr: &[u32], out: &mut [f64]) -> Result<(), (usize, AccessError)>;
    /// The first of these Real variables whose value is NaN or infinite (one table pass;
    /// value references that are not Reals are skipped).
    fn first_non_finite(&self, vr: &[u32]) -> Option<u32>;
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), AccessError>;
    fn get_integer(&self, vr: u32) -> Result<i32, AccessError>;
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), AccessError>;
    fn get_boolean(&self, vr: u32) -> Result<bool, AccessError>;
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), AccessError>;

    /// The declared ranges of the parameters ([`check_parameter_ranges`]), then
    /// [`Model::validate`].
    fn validate(&self) -> Result<(), ModelError>;
    /// The declared ranges, then [`Model::exit_initialization`].
    fn exit_initialization(&mut self, t0: f64) -> StepResult;
    fn do_step(&mut self, t: f64, h: f64) -> StepResult;
    fn calculate_values(&mut self) -> StepResult;
    fn last_consistent_time(&self) -> f64;
    /// See [`Model::solver_step`].
    fn solver_step(&self) -> Option<f64>;

    /// Back to the state right after instantiation (all start values).
    fn reset(&mut self);
    fn clone_box(&self) -> Box<dyn DynModel>;
    /// Appends a pointer-free image of the complete model state (postcard encoding).
    fn serialize_into(&self, out: &mut Vec<u8>) -> Result<(), String>;
    /// Replaces the model state by a decoded image; on error the model is unchanged.
    fn deserialize_from(&mut self, bytes: &[u8]) -> Result<(), String>;
}

fn row<M: Model>(vr: u32) -> Result<&'static crate::variables::Variable<M>, AccessError> {
    M::variables()
        .get(vr as usize)
        .ok_or(AccessError::UnknownReference)
}

impl<M: Model> DynModel for M {
    fn info(&self) -> &'static ModelInfo {
        &M::INFO
    }
    fn variable_count(&self) -> usize {
        M::variables().len()
    }
    fn variable(&self, vr: u32) -> Option<(&'static VarMeta, VarType)> {
        M::variables()
            .get(vr as usize)
            .map(|v| (&v.meta, v.access.var_type()))
    }
    fn has_setter(&self, vr: u32) -> bool {
        matches!(
            M::variables().get(vr as usize).map(|v| &v.access),
            Some(Access::Real { set: Some(_), .. })
                | Some(Access::Integer { set: Some(_), .. })
                | Some(Access::Boolean { set: Some(_), .. })
        )
    }

    fn get_real(&self, vr: u32) -> Result<f64, AccessError> {
        match row::<M>(vr)?.access {
            Access::Real { get, .. } => Ok(get(self)),
            ref a => Err(AccessError::WrongType {
                actual: a.var_type(),
            }),
        }
    }
    fn get_reals(&self, vr: &[u32], out: &mut [f64]) -> Result<(), (usize, AccessError)> {
        let table = M::variables();
        for (i, (&r, o)) in vr.iter().zip(out.iter_mut()).enumerate() {
            match table.get(r as usize).map(|v| &v.access) {
                Some(Access::Real { get, .. }) => *o = get(self),
                Some(a) => {
                    return Err((
                        i,
                        AccessError::WrongType {
                            actual: a.var_type(),
                        },
                    ))
                }
                None => return Err((i, AccessError::UnknownReference)),
            }
        }
        Ok(())
    }
    fn first_non_finite(&self, vr: &[u32]) -> Option<u32> {
        let table = M::variables();
        vr.iter()
            .copied()
            .find(|&r| match table.get(r as usize).map(|v| &v.access) {
                Some(Access::Real { get, .. }) => !get(self).is_finite(),
                _ => false,
            })
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), AccessError> {
        match row::<M>(vr)?.access {
            Access::Real { set: Some(set), .. } => {
                set(self, value);
                Ok(())
            }
            Access::Real { set: None, .. } => Err(AccessError::ReadOnly),
            ref a => Err(AccessError::WrongType {
                actual: a.var_type(),
            }),
        }
    }
    fn get_integer(&self, vr: u32) -> Result<i32, AccessError> {
        match row::<M>(vr)?.access {
            Access::Integer { get, .. } => Ok(get(self)),
            ref a => Err(AccessError::WrongType {
                actual: a.var_type(),
            }),
        }
    }
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), AccessError> {
        match row::<M>(vr)?.access {
            Access::Integer { set: Some(set), .. } => {
                set(self, value);
                Ok(())
            }
            Access::Integer { set: None, .. } => Err(AccessError::ReadOnly),
            ref a => Err(AccessError::WrongType {
                actual: a.var_type(),
            }),
        }
    }
    fn get_boolean(&self, vr: u32) -> Result<bool, AccessError> {
        match row::<M>(vr)?.access {
            Access::Boolean { get, .. } => Ok(get(self)),
            ref a => Err(AccessError::WrongType {
                actual: a.var_type(),
            }),
        }
    }
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), AccessError> {
        match row::<M>(vr)?.access {
            Access::Boolean { set: Some(set), .. } => {
                set(self, value);
                Ok(())
            }
            Access::Boolean { set: None, .. } => Err(AccessError::ReadOnly),
            ref a => Err(AccessError::WrongType {
                actual: a.var_type(),
            }),
        }
    }

    fn validate(&self) -> Result<(), ModelError> {
        check_parameter_ranges(M::variables(), self)?;
        Model::validate(self)
    }
    fn exit_initialization(&mut self, t0: f64) -> StepResult {
        check_parameter_ranges(M::variables(), self)?;
        Model::exit_initialization(self, t0)
    }
    fn do_step(&mut self, t: f64, h: f64) -> StepResult {
        Model::do_step(self, t, h)
    }
    fn calculate_values(&mut self) -> StepResult {
        Model::calculate_values(self)
    }
    fn last_consistent_time(&self) -> f64 {
        Model::last_consistent_time(self)
    }
    fn solver_step(&self) -> Option<f64> {
        Model::solver_step(self)
    }

    fn reset(&mut self) {
        *self = M::default();
    }
    fn clone_box(&self) -> Box<dyn DynModel> {
        Box::new(self.clone())
    }
    fn serialize_into(&self, out: &mut Vec<u8>) -> Result<(), String> {
        let bytes = postcard::to_stdvec(self).map_err(|e| e.to_string())?;
        out.extend_from_slice(&bytes);
        Ok(())
    }
    fn deserialize_from(&mut self, bytes: &[u8]) -> Result<(), String> {
        let m: M = postcard::from_bytes(bytes).map_err(|e| e.to_string())?;
        DynModel::validate(&m).map_err(|e| e.to_string())?;
        *self = m;
        Ok(())
    }
}
