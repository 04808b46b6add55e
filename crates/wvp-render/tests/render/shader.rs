//! The WGSL shader, checked by naga without a GPU: it parses, validates, translates to WebGL2's
//! GLSL ES 3.00, and its uniform block has the Rust struct's layout.

use std::mem::{offset_of, size_of};

use naga::back::glsl;
use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};
use wvp_render::{FrameUniforms, WIREFRAME_WGSL};

const ENTRY_POINTS: [(naga::ShaderStage, &str); 4] = [
    (naga::ShaderStage::Vertex, "vs_line"),
    (naga::ShaderStage::Fragment, "fs_line"),
    (naga::ShaderStage::Vertex, "vs_marker"),
    (naga::ShaderStage::Fragment, "fs_marker"),
];

fn parse_and_validate() -> (naga::Module, ModuleInfo) {
    let module = naga::front::wgsl::parse_str(WIREFRAME_WGSL)
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(WIREFRAME_WGSL)));
    // No capabilities: the shader must not need anything beyond baseline WGSL.
    let info = Validator::new(ValidationFlags::all(), Capabilities::empty())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(WIREFRAME_WGSL)));
    (module, info)
}

#[test]
fn wgsl_parses_and_validates_with_every_entry_point() {
    let (module, _) = parse_and_validate();
    for (stage, name) in ENTRY_POINTS {
        assert!(
            module
                .entry_points
                .iter()
                .any(|ep| ep.name == name && ep.stage == stage),
            "missing {stage:?} entry point {name}"
        );
    }
}

#[test]
fn wgsl_translates_to_webgl2_glsl() {
    let (module, info) = parse_and_validate();
    let options = glsl::Options {
        version: glsl::Version::Embedded {
            version: 300,
            is_webgl: true,
        },
        ..glsl::Options::default()
    };
    for (shader_stage, entry_point) in ENTRY_POINTS {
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
        .unwrap_or_else(|e| panic!("{entry_point} to GLSL ES 3.00: {e}"));
        assert!(out.starts_with("#version 300 es"), "{out}");
    }
}

#[test]
fn uniform_struct_matches_the_wgsl_layout() {
    let (module, _) = parse_and_validate();
    let (handle, ty) = module
        .types
        .iter()
        .find(|(_, ty)| ty.name.as_deref() == Some("FrameUniforms"))
        .expect("struct FrameUniforms in the WGSL");
    let naga::TypeInner::Struct { members, span } = &ty.inner else {
        panic!("FrameUniforms is not a struct: {:?}", ty.inner);
    };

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
    let wgsl_offsets: Vec<(&str, usize)> = members
        .iter()
        .map(|m| (m.name.as_deref().unwrap_or("?"), m.offset as usize))
        .collect();
    assert_eq!(wgsl_offsets, rust_offsets);
    assert_eq!(*span as usize, size_of::<FrameUniforms>());

    let mut layouter = naga::proc::Layouter::default();
    layouter.update(module.to_ctx()).expect("layout");
    let layout = layouter[handle];
    assert_eq!(layout.size as usize, size_of::<FrameUniforms>());
    // WGSL's uniform address space wants 16-byte struct alignment; bytes_of uploads the Rust
    // struct as is, so its size must already be a multiple of it.
    assert_eq!(layout.alignment, naga::proc::Alignment::MIN_UNIFORM);
    assert!(naga::proc::Alignment::MIN_UNIFORM.is_aligned(size_of::<FrameUniforms>() as u32));
}
