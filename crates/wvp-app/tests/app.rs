//! wvp-app's integration tests, one module per file, in one binary.

mod a11y;
mod decimal_comma;
mod errors;
mod exercises;
mod glm_copy;
mod keyboard;
mod layout;
mod painted;
mod ui;
mod views_tabs;
mod zoom;
