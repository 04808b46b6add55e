//! The World-View-Projection pipeline as data: every matrix and every stage of every vertex.
//!
//! [`trace()`] returns every matrix with its factors and every stage of every vertex, each with
//! its name, formula and convention; [`trace_partial`] goes as far as the inputs allow.
//!
//! | stage | step | formula |
//! |---|---|---|
//! | object | model | p_M = (x, y, z) |
//! | local | Step I.a | p_L = (x, y, z, 1) |
//! | world | Step I.b | p_W = M_W × p_L |
//! | view | Step II | p_V = M_V × p_W |
//! | clip | Step III | p_C = M_P × p_V = M_WVP × p_L |
//! | ndc | Step IV | (x_n, y_n, z_n) = (x_C, y_C, z_C) / w_C |
//! | pixel | Step V | (x_s, y_s) = ((S_w − 1)/2 · (1 + x_n), (S_h − 1)/2 · (1 − y_n)) |
//! | pixel_y_up | Step V, as the slide's table | y_s = (S_h − 1)/2 · (1 + y_n) |

mod build;
mod factors;
mod failure;
mod json;
mod keys;
mod matrices;
mod overflow;
mod partial;
mod planes;
mod projector;
mod screen;
mod stages;
mod trace;
mod validate;

pub use keys::{MatrixKey, StageKey};
pub use matrices::{GpuStep, Matrices, MatrixInfo, ViewStep, WorldStep, rows};
pub use partial::{MatrixSteps, PartialTrace, StepError, trace_partial};
pub use planes::{Plane, Planes, outside_planes};
pub use projector::ProjectedVertex;
pub use screen::{perspective_divide, pixel_from_ndc};
pub use stages::Stage;
pub use trace::{Trace, VertexTrace, trace, trace_owned};
