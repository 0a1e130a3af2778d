//! The Rodas4 integrator on problems with known answers (`cargo test -p rodas --test solver`).
//! One file per area; the test problems are in [`problems`].

mod accuracy;
mod alloc;
mod api;
mod past;
mod perf;
mod problems;
mod rodas5p;
mod tanh_ulp;
