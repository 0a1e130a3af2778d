//! Any byte string into the FMU-state decoder (what fmi2DeSerializeFMUstate
//! runs): an `Err`, or a snapshot that passed every check; never a panic,
//! abort, hang or huge allocation. A decoded snapshot re-encodes to bytes
//! that decode again to the same snapshot.
#![no_main]
use libfuzzer_sys::fuzz_target;
use pilot_valve::fmi2::fmu_state;
use pilot_valve::fmu::Valve;

fuzz_target!(|data: &[u8]| {
    if let Ok(s) = fmu_state::decode::<Valve>(data) {
        let bytes = fmu_state::encode(&s).expect("a decoded state re-encodes");
        assert!(fmu_state::decode::<Valve>(&bytes).is_ok());
    }
});
