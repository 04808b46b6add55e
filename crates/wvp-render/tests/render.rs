//! The renderer's tests, in one binary to keep link time down.
//!
//! `shader` needs no GPU. The others render offscreen on whatever adapter the environment offers
//! (`WGPU_BACKEND=vulkan` for lavapipe, `WGPU_BACKEND=gl` for llvmpipe through EGL); without one
//! they fail with what to install, never skip. The offscreen path is native only, and so are they.

#[cfg(not(target_arch = "wasm32"))]
#[path = "render/clipping.rs"]
mod clipping;
#[cfg(not(target_arch = "wasm32"))]
#[path = "render/guarantees.rs"]
mod guarantees;
#[cfg(not(target_arch = "wasm32"))]
#[path = "render/scene.rs"]
mod scene;
#[path = "render/shader.rs"]
mod shader;
#[cfg(not(target_arch = "wasm32"))]
#[path = "render/starship.rs"]
mod starship;
#[cfg(not(target_arch = "wasm32"))]
#[path = "render/support.rs"]
mod support;
