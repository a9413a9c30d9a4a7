//! FMU states: snapshots of an instance (taken, restored, freed) and their byte images.
#![forbid(unsafe_code)]

use super::instance::Instance;
use super::outcome::{Done, Outcome};
use super::snapshot::{self, Snapshot};
use crate::operations::Function;

impl Instance {
    // ----- FMU states --------------------------------------------------------------------

    pub(super) fn check_snapshot(&self, f: Function, s: &Snapshot) -> Outcome<()> {
        if !s.cookie_ok() {
            return Err(self.error(f, format_args!("the FMU state is not a state of this FMU")));
        }
        if s.layer.interface != self.layer.interface {
            return Err(self.error(
                f,
                format_args!(
                    "the FMU state was taken from an instance of {}, this instance serves {}",
                    self.face.interface_name(s.layer.interface),
                    self.interface_name()
                ),
            ));
        }
        if s.guid() != self.guid {
            let own = format!("{} with GUID {}", self.model_identifier(), self.guid);
            return Err(self.error(
                f,
                format_args!(
                    "the FMU state belongs to another model (GUID {}, this instance is {own})",
                    s.guid()
                ),
            ));
        }
        Ok(())
    }

    pub(super) fn take_snapshot(&self) -> Snapshot {
        Snapshot::new(
            self.guid.clone(),
            self.layer.clone(),
            self.model.clone_box(),
        )
    }

    /// `fmi2GetFMUstate` with `*state == NULL`: a new snapshot.
    pub fn get_fmu_state(&mut self) -> Outcome<Snapshot> {
        self.call(Function::GetFMUstate, |this| Ok(this.take_snapshot()))
    }

    /// `fmi2GetFMUstate` with an existing snapshot: overwrite it.
    pub fn get_fmu_state_into(&mut self, s: &mut Snapshot) -> Outcome {
        let f = Function::GetFMUstate;
        self.call(f, |this| {
            this.check_snapshot(f, s)?;
            *s = this.take_snapshot();
            Ok(Done::Ok)
        })
    }

    /// `fmi2SetFMUstate`: restores model and layer state (also from StepFailed / Error).
    pub fn set_fmu_state(&mut self, s: &Snapshot) -> Outcome {
        let f = Function::SetFMUstate;
        self.call(f, |this| {
            this.check_snapshot(f, s)?;
            if !this
                .face
                .states(s.layer.interface)
                .contains(&s.layer.machine)
            {
                return Err(this.error(
                    f,
                    format_args!(
                        "the FMU state is in state {}, which is not a state of {}",
                        this.face.state_name(s.layer.machine),
                        this.interface_name()
                    ),
                ));
            }
            this.model = s.model.clone_box();
            this.layer = s.layer.clone();
            this.pending_stop = None;
            Ok(Done::Ok)
        })
    }

    /// The state check of `fmi2FreeFMUstate` (the export layer frees the memory).
    pub fn free_fmu_state(&mut self, s: &Snapshot) -> Outcome {
        let f = Function::FreeFMUstate;
        self.call(f, |this| {
            this.check_snapshot(f, s)?;
            Ok(Done::Ok)
        })
    }

    /// The byte image of a snapshot (for `fmi2SerializedFMUstateSize` and
    /// `fmi2SerializeFMUstate`).
    pub fn serialize_fmu_state(&mut self, f: Function, s: &Snapshot) -> Outcome<Vec<u8>> {
        self.call(f, |this| {
            this.check_snapshot(f, s)?;
            match snapshot::encode_payload(&s.layer, &*s.model) {
                Ok(payload) => Ok(snapshot::encode_image(&this.guid, &payload)),
                Err(e) => Err(this.error(f, format_args!("cannot serialize the state: {e}"))),
            }
        })
    }

    /// `fmi2DeSerializeFMUstate` into a new snapshot.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Outcome<Snapshot> {
        let f = Function::DeSerializeFMUstate;
        self.call(f, |this| this.decode_state(f, bytes))
    }

    pub(super) fn decode_state(&self, f: Function, bytes: &[u8]) -> Outcome<Snapshot> {
        let decoded = snapshot::decode_image(bytes, &self.guid).and_then(snapshot::decode_payload);
        let (layer, model_bytes) = match decoded {
            Ok(x) => x,
            Err(e) => {
                return Err(self.error(
                    f,
                    format_args!("refused a serialized state of {} bytes: {e}", bytes.len()),
                ))
            }
        };
        // the interface check of every other state function, here already: a state that
        // could not be serialized, set or freed again must not be handed out
        if layer.interface != self.layer.interface {
            return Err(self.error(
                f,
                format_args!(
                    "refused a serialized state of {} bytes: it was taken from an instance of {}, \
                     this instance serves {}",
                    bytes.len(),
                    self.face.interface_name(layer.interface),
                    self.interface_name()
                ),
            ));
        }
        if !self.face.states(layer.interface).contains(&layer.machine) {
            return Err(self.error(
                f,
                format_args!(
                    "refused a serialized state of {} bytes: state {} is not a state of {}",
                    bytes.len(),
                    self.face.state_name(layer.machine),
                    self.interface_name()
                ),
            ));
        }
        let mut model = self.model.clone_box();
        if let Err(e) = model.deserialize_from(model_bytes) {
            return Err(self.error(
                f,
                format_args!(
                    "refused a serialized state of {} bytes: cannot decode the model: {e}",
                    bytes.len()
                ),
            ));
        }
        Ok(Snapshot::new(self.guid.clone(), layer, model))
    }

    /// `fmi2DeSerializeFMUstate` into an existing snapshot.
    pub fn deserialize_fmu_state_into(&mut self, bytes: &[u8], s: &mut Snapshot) -> Outcome {
        let f = Function::DeSerializeFMUstate;
        self.call(f, |this| {
            this.check_snapshot(f, s)?;
            *s = this.decode_state(f, bytes)?;
            Ok(Done::Ok)
        })
    }
}
