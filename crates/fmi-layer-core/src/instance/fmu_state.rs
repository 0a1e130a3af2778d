//! fmiXGetFMUstate & co.: snapshots of the model and the calling-sequence
//! state, their registry and their serialized form (`fmi_core::snapshot`
//! behind the standard's magic bytes).

use super::Core;
use crate::failure::{CallResult, Failure};
use crate::standard::{FmuKind, Standard, Status};
use fmi_core::snapshot::{self, Handle, Snapshot};
use fmi_core::FmiModel;

impl<S: Standard, M: FmiModel> Core<S, M> {
    fn snapshot(&self) -> Snapshot<S::State, M> {
        Snapshot {
            state: self.state,
            stop_time: self.stop_time,
            model: self.model.clone(),
        }
    }

    fn store(&mut self, slot: &mut Handle, s: Snapshot<S::State, M>) -> CallResult<S::Status, ()> {
        if slot.is_null() {
            *slot = self.fmu_states.insert(s);
            Ok(())
        } else if self.fmu_states.replace(*slot, s) {
            Ok(())
        } else {
            Err(Failure::error(format!(
                "*{} = {:p} is neither NULL nor a live FMU state of this instance (freed already, \
                 another instance's, or uninitialised)",
                S::FMU_STATE,
                *slot
            )))
        }
    }

    fn unknown_state(p: Handle) -> Failure<S::Status> {
        if p.is_null() {
            Failure::error(format!("{} is NULL", S::FMU_STATE))
        } else {
            Failure::error(format!(
                "{} {p:p} is not a live FMU state of this instance (freed already, or another instance's)",
                S::FMU_STATE
            ))
        }
    }

    /// A new state if `*slot` is NULL, else overwrites the live state `*slot`.
    pub fn get_fmu_state(&mut self, slot: &mut Handle) -> CallResult<S::Status> {
        let s = self.snapshot();
        self.store(slot, s)?;
        Ok(S::Status::OK)
    }

    pub fn set_fmu_state(&mut self, p: Handle) -> CallResult<S::Status> {
        let s = self
            .fmu_states
            .get(p)
            .ok_or_else(|| Self::unknown_state(p))?
            .clone();
        self.model = s.model;
        self.stop_time = s.stop_time;
        self.transition(s.state);
        Ok(S::Status::OK)
    }

    /// `*slot == NULL` is a no-op; on success `*slot` becomes NULL.
    pub fn free_fmu_state(&mut self, slot: &mut Handle) -> CallResult<S::Status> {
        if slot.is_null() {
            return Ok(S::Status::OK);
        }
        if !self.fmu_states.remove(*slot) {
            return Err(Self::unknown_state(*slot));
        }
        *slot = std::ptr::null_mut();
        Ok(S::Status::OK)
    }

    fn encoded(&self, p: Handle) -> CallResult<S::Status, Vec<u8>> {
        let s = self
            .fmu_states
            .get(p)
            .ok_or_else(|| Self::unknown_state(p))?;
        snapshot::encode(&S::STATE_MAGIC, s).map_err(Failure::error)
    }

    pub fn serialized_fmu_state_size(&self, p: Handle, size: &mut usize) -> CallResult<S::Status> {
        *size = self.encoded(p)?.len();
        Ok(S::Status::OK)
    }

    /// `out` must have exactly the size fmiXSerializedFMUstateSize returned.
    pub fn serialize_fmu_state(&self, p: Handle, out: &mut [u8]) -> CallResult<S::Status> {
        let bytes = self.encoded(p)?;
        if out.len() != bytes.len() {
            return Err(Failure::error(format!(
                "size = {} differs from {}Serialized{}Size = {}",
                out.len(),
                S::PREFIX,
                S::FMU_STATE,
                bytes.len()
            )));
        }
        out.copy_from_slice(&bytes);
        Ok(S::Status::OK)
    }

    /// Validates everything (`fmi_core::snapshot::decode`, the saved state,
    /// the interface); stores like fmiXGetFMUstate.
    pub fn deserialize_fmu_state(
        &mut self,
        bytes: &[u8],
        slot: &mut Handle,
    ) -> CallResult<S::Status> {
        let s = snapshot::decode::<S::State, M>(&S::STATE_MAGIC, bytes, S::check_saved_state)
            .map_err(Failure::error)?;
        let me = self.kind == FmuKind::ModelExchange;
        if s.model.is_model_exchange().is_some_and(|m| m != me) {
            let (theirs, ours) = if me {
                ("Co-Simulation", "Model Exchange")
            } else {
                ("Model Exchange", "Co-Simulation")
            };
            return Err(Failure::error(format!(
                "serialized state is of a {theirs} instance, this instance is {ours}"
            )));
        }
        if S::foreign_state(self.kind, s.state) {
            return Err(Failure::error(format!(
                "serialized state is in state {}, impossible for this instance's {}",
                s.state,
                S::KIND_WORD
            )));
        }
        self.store(slot, s)?;
        Ok(S::Status::OK)
    }
}
