//! The valve physics of `docs/model.md`, sections 2 to 8: pure functions of
//! (state, inputs, parameters). Knows nothing of FMI or of the integrator.
//!
//! Where to find an equation: flow laws and flows [`flow`] (docs/model.md 3, paper
//! (2)-(5), (16), (18)); areas [`geometry`] (docs/model.md 4, (22), (23)); forces
//! [`forces`] (docs/model.md 6-7, (7)-(9), (14), (19)-(21)); the derivatives of the
//! eight states [`equations`] (continuity (1), (15), (17), motion (7), (19)).

pub mod equations;
pub mod events;
mod first_set;
pub mod flow;
pub mod forces;
pub mod geometry;
pub mod params;
pub mod state;
pub mod steady;
mod variables;

pub use equations::{
    derivatives, derivatives_generic, jacobian, jacobian_along, output_jacobian, outputs,
    outputs_generic, JacobianAlong, Jacobians, N_OUTPUTS,
};
pub use events::{event_indicators, N_EVENT_INDICATORS};
pub use first_set::FIRST_SET;
pub use params::{ParamError, ParamSpec, ParamValues, Params, PARAM_SPECS};
pub use state::{
    idx, rest_state, InputError, Inputs, Outputs, State, FLOW_NAMES, INPUT_SPECS, N_INPUTS,
    N_OUTPUT_STATES, N_STATES, STATE_NAMES,
};
pub use steady::{steady_init, SteadyError};
pub use variables::{
    EVENT_INDICATOR_NAMES, FLAGS, P_SET_MAX, Q_SET_DEFAULT, Q_SET_MAX, RATED_PRESSURE, YO_DEFAULT,
    YO_MAX,
};
