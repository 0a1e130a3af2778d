//! The valve FMU through its C functions: the exported symbol table of the
//! cdylib, Model Exchange as an importer drives it, multi-value sets, and the exact directional
//! derivatives against finite differences (`cargo test --test c_api`).

mod deserialize;
mod directional;
mod exports;
mod global_state;
mod limits;
mod model_exchange;
mod multi_set;
mod rejected_set;
mod support;
