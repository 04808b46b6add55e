//! wvp-core's integration tests, one module per file, in one binary.

mod errors;
mod finiteness;
mod glm_reference;
mod identities;
mod near_lock;
mod overflow;
mod rng;
mod seed_example;
mod views;
