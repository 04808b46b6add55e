//! The WGSL shaders, checked by naga without a GPU.
//!
//! They parse, validate, translate to WebGL2's GLSL ES 3.00, and their uniform blocks have the
//! Rust structs' layouts.

use std::mem::{offset_of, size_of};

use naga::back::glsl;
use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};
use wvp_render::{FrameUniforms, SCENE_WGSL, SceneUniforms, WIREFRAME_WGSL};

type EntryPoints = &'static [(naga::ShaderStage, &'static str)];

const WIREFRAME_ENTRY_POINTS: EntryPoints = &[
    (naga::ShaderStage::Vertex, "vs_line"),
    (naga::ShaderStage::Fragment, "fs_line"),
    (naga::ShaderStage::Vertex, "vs_marker"),
    (naga::ShaderStage::Fragment, "fs_marker"),
];

const SCENE_ENTRY_POINTS: EntryPoints = &[
    (naga::ShaderStage::Vertex, "vs_line"),
    (naga::ShaderStage::Fragment, "fs_line_core"),
    (naga::ShaderStage::Fragment, "fs_line_fringe"),
    (naga::ShaderStage::Vertex, "vs_point"),
    (naga::ShaderStage::Fragment, "fs_point_core"),
    (naga::ShaderStage::Fragment, "fs_point_fringe"),
    (naga::ShaderStage::Vertex, "vs_triangle"),
    (naga::ShaderStage::Fragment, "fs_triangle"),
];

const SHADERS: [(&str, &str, EntryPoints); 2] = [
    ("wireframe.wgsl", WIREFRAME_WGSL, WIREFRAME_ENTRY_POINTS),
    ("scene.wgsl", SCENE_WGSL, SCENE_ENTRY_POINTS),
];

fn parse_and_validate(source: &str) -> (naga::Module, ModuleInfo) {
    let module = naga::front::wgsl::parse_str(source)
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(source)));
    // No capabilities: the shader must not need anything beyond baseline WGSL.
    let info = Validator::new(ValidationFlags::all(), Capabilities::empty())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(source)));
    (module, info)
}

#[test]
fn wgsl_parses_and_validates_with_every_entry_point() {
    for (file, source, entry_points) in SHADERS {
        let (module, _) = parse_and_validate(source);
        for &(stage, name) in entry_points {
            assert!(
                module
                    .entry_points
                    .iter()
                    .any(|ep| ep.name == name && ep.stage == stage),
                "{file}: missing {stage:?} entry point {name}"
            );
        }
    }
}

#[test]
fn wgsl_translates_to_webgl2_glsl() {
    for (file, source, entry_points) in SHADERS {
        translates_to_webgl2_glsl(file, source, entry_points);
    }
}

fn translates_to_webgl2_glsl(file: &str, source: &str, entry_points: EntryPoints) {
    let (module, info) = parse_and_validate(source);
    let options = glsl::Options {
        version: glsl::Version::Embedded {
            version: 300,
            is_webgl: true,
        },
        ..glsl::Options::default()
    };
    for &(shader_stage, entry_point) in entry_points {
        let pipeline_options = glsl::PipelineOptions {
            shader_stage,
            entry_point: entry_point.to_owned(),
            multiview: None,
        };
        let mut out = String::new();
        glsl::Writer::new(
            &mut out,
            &module,
            &info,
            &options,
            &pipeline_options,
            naga::proc::BoundsCheckPolicies::default(),
        )
        .and_then(|mut writer| writer.write())
        .unwrap_or_else(|e| panic!("{file} {entry_point} to GLSL ES 3.00: {e}"));
        assert!(out.starts_with("#version 300 es"), "{out}");
    }
}

/// Checks the WGSL struct `name` against the Rust struct's field offsets and size.
fn check_uniform_layout(
    source: &str,
    name: &str,
    rust_offsets: &[(&str, usize)],
    rust_size: usize,
) {
    let (module, _) = parse_and_validate(source);
    let (handle, ty) = module
        .types
        .iter()
        .find(|(_, ty)| ty.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("struct {name} in the WGSL"));
    let naga::TypeInner::Struct { members, span } = &ty.inner else {
        panic!("{name} is not a struct: {:?}", ty.inner);
    };
    let wgsl_offsets: Vec<(&str, usize)> = members
        .iter()
        .map(|m| (m.name.as_deref().unwrap_or("?"), m.offset as usize))
        .collect();
    assert_eq!(wgsl_offsets, rust_offsets, "{name}");
    assert_eq!(*span as usize, rust_size, "{name}");

    let mut layouter = naga::proc::Layouter::default();
    layouter
        .update(module.to_ctx())
        .unwrap_or_else(|e| panic!("layout of {name}: {e}"));
    let layout = layouter[handle];
    assert_eq!(layout.size as usize, rust_size);
    // WGSL's uniform address space wants 16-byte struct alignment; bytes_of uploads the Rust
    // struct as is, so its size must already be a multiple of it.
    assert_eq!(layout.alignment, naga::proc::Alignment::MIN_UNIFORM);
    assert!(naga::proc::Alignment::MIN_UNIFORM.is_aligned(rust_size as u32));
}

#[test]
fn scene_uniform_struct_matches_the_wgsl_layout() {
    check_uniform_layout(
        SCENE_WGSL,
        "SceneUniforms",
        &[
            (
                "clip_from_world",
                offset_of!(SceneUniforms, clip_from_world),
            ),
            ("eye", offset_of!(SceneUniforms, eye)),
            ("viewport_px", offset_of!(SceneUniforms, viewport_px)),
            ("_padding", offset_of!(SceneUniforms, _padding)),
        ],
        size_of::<SceneUniforms>(),
    );
}

#[test]
fn uniform_struct_matches_the_wgsl_layout() {
    let rust_offsets = [
        (
            "clip_from_object",
            offset_of!(FrameUniforms, clip_from_object),
        ),
        ("line_color", offset_of!(FrameUniforms, line_color)),
        ("vertex_color", offset_of!(FrameUniforms, vertex_color)),
        ("viewport_px", offset_of!(FrameUniforms, viewport_px)),
        ("marker_px", offset_of!(FrameUniforms, marker_px)),
        ("_padding", offset_of!(FrameUniforms, _padding)),
    ];
    check_uniform_layout(
        WIREFRAME_WGSL,
        "FrameUniforms",
        &rust_offsets,
        size_of::<FrameUniforms>(),
    );
}
