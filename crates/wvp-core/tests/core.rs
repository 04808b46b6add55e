//! wvp-core's integration tests, one module per file, in one binary.

mod api_edges;
mod concerns;
mod describe;
mod errors;
mod exercise;
mod finiteness;
mod format;
mod glm_reference;
mod identities;
mod near_lock;
mod overflow;
mod parse_paths;
mod rng;
mod seed_example;
mod trace_json;
mod views;
