// Lines, point markers and triangles in world space, for the explorer's 3D views.
//
// Conventions (as in the crate docs): column vectors, p_clip = clip_from_world * p_world; wgpu
// clip space, so after the divide by w: x, y in [-1, 1] with y up, z in [0, 1].
//
// WebGL2 rasterizes lines 1 pixel wide, so a line is an instanced quad, expanded on screen in
// the vertex shader and faded at its edges in the fragment shader (anti-aliasing without
// multisampling). The segment is first clipped against the near plane (z >= 0) in homogeneous
// space, so that an end behind the camera never reaches the divide by w. Only WebGL2-safe
// features: one uniform buffer, vertex and instance attributes, no storage buffers.
//
// Lines and markers are drawn twice: the `_core` fragment shaders keep the fully covered
// pixels and write depth, the `_fringe` ones blend the partly covered edge pixels without
// writing depth. A fringe that wrote depth would punch holes into the next segment of a
// polyline at the same depth.

// Mirrors `SceneUniforms` in uniforms.rs; a test checks the two layouts field by field.
struct SceneUniforms {
    clip_from_world: mat4x4<f32>,
    // The camera in world space, homogeneous: (eye, 1) for a perspective, (direction towards
    // the viewer, 0) for a parallel projection. Markers take their depth from the front of a
    // sphere of their own radius, so the lines that end at them do not cut into them.
    eye: vec4<f32>,
    // Size of the viewport in physical pixels: turns widths in pixels into NDC.
    viewport_px: vec2<f32>,
    _padding: vec2<f32>,
};

@group(0) @binding(0) var<uniform> scene: SceneUniforms;

// Where an instance that draws nothing puts all its corners: outside the clip volume, and all
// at one point, so its triangles have no area either way.
const NOWHERE: vec4<f32> = vec4<f32>(2.0, 2.0, 2.0, 1.0);

// NDC x, y to pixels from the bottom-left corner (y up, like NDC).
fn to_px(ndc: vec2<f32>) -> vec2<f32> {
    return (ndc * 0.5 + 0.5) * scene.viewport_px;
}

fn to_ndc(px: vec2<f32>) -> vec2<f32> {
    return px / scene.viewport_px * 2.0 - 1.0;
}

// How much of a pixel at distance d from the centre line a stroke of half width h covers:
// the overlap of [d - 1/2, d + 1/2] with [-h, h], so that a 1-pixel box filter smooths the
// edge and strokes thinner than a pixel fade instead of vanishing.
fn coverage(d: f32, h: f32) -> f32 {
    return clamp(min(d + 0.5, h) - max(d - 0.5, -h), 0.0, 1.0);
}

struct LineOut {
    @builtin(position) position: vec4<f32>,
    // Pixels along the segment from its (clipped) first end, and across it from its centre line.
    @location(0) local_px: vec2<f32>,
    // Length of the segment on screen and half its width, in pixels.
    @location(1) @interpolate(flat) length_half_width: vec2<f32>,
    @location(2) @interpolate(flat) color_a: vec4<f32>,
    @location(3) @interpolate(flat) color_b: vec4<f32>,
};

// One instance per segment; a 4-vertex triangle strip makes its quad.
@vertex
fn vs_line(
    @builtin(vertex_index) corner: u32,
    @location(0) a: vec3<f32>,
    @location(1) b: vec3<f32>,
    @location(2) color_a: vec4<f32>,
    @location(3) color_b: vec4<f32>,
    @location(4) width_px: f32,
) -> LineOut {
    var out: LineOut;
    out.position = NOWHERE;
    out.local_px = vec2<f32>(0.0);
    out.length_half_width = vec2<f32>(0.0);
    out.color_a = color_a;
    out.color_b = color_b;

    var ca = scene.clip_from_world * vec4<f32>(a, 1.0);
    var cb = scene.clip_from_world * vec4<f32>(b, 1.0);
    // Keep the part in front of the near plane, z >= 0; the colours follow the cut.
    if (ca.z < 0.0 && cb.z < 0.0) {
        return out;
    }
    if (ca.z < 0.0) {
        let t = ca.z / (ca.z - cb.z);
        ca = mix(ca, cb, t);
        out.color_a = mix(color_a, color_b, t);
    } else if (cb.z < 0.0) {
        let t = cb.z / (cb.z - ca.z);
        cb = mix(cb, ca, t);
        out.color_b = mix(color_b, color_a, t);
    }
    // For a projection w > 0 wherever z >= 0; anything else (a degenerate or NaN matrix) draws
    // nothing rather than dividing by it.
    if (!(ca.w > 0.0) || !(cb.w > 0.0)) {
        return out;
    }
    let na = ca.xyz / ca.w;
    let nb = cb.xyz / cb.w;
    let pa = to_px(na.xy);
    let pb = to_px(nb.xy);
    let len = distance(pa, pb);
    var dir = vec2<f32>(1.0, 0.0);
    if (len > 1e-4) {
        dir = (pb - pa) / len;
    }
    let normal = vec2<f32>(-dir.y, dir.x);
    let half_width = max(width_px, 0.0) * 0.5;
    // One pixel of room on every side, where the edge fades out; the ends get round caps.
    let reach = half_width + 1.0;
    let along = select(-reach, len + reach, (corner & 1u) == 1u);
    let across = select(-reach, reach, (corner & 2u) == 2u);
    // Depth is linear in screen space along the projected segment; the caps extend it.
    var z = na.z;
    if (len > 1e-4) {
        z = mix(na.z, nb.z, along / len);
    }
    // w = 1: the divide is done, and every output interpolates linearly on screen.
    out.position = vec4<f32>(to_ndc(pa + dir * along + normal * across), z, 1.0);
    out.local_px = vec2<f32>(along, across);
    out.length_half_width = vec2<f32>(len, half_width);
    return out;
}

fn line_coverage(in: LineOut) -> f32 {
    let len = in.length_half_width.x;
    // Distance to the segment: a capsule, so the ends are round and joints close.
    let beyond = max(max(-in.local_px.x, in.local_px.x - len), 0.0);
    let d = length(vec2<f32>(beyond, in.local_px.y));
    return coverage(d, in.length_half_width.y);
}

fn line_color(in: LineOut) -> vec4<f32> {
    let t = clamp(in.local_px.x / max(in.length_half_width.x, 1e-4), 0.0, 1.0);
    return mix(in.color_a, in.color_b, t);
}

@fragment
fn fs_line_core(in: LineOut) -> @location(0) vec4<f32> {
    if (line_coverage(in) < 1.0) {
        discard;
    }
    return line_color(in);
}

@fragment
fn fs_line_fringe(in: LineOut) -> @location(0) vec4<f32> {
    let c = line_coverage(in);
    if (c <= 0.0 || c >= 1.0) {
        discard;
    }
    // Premultiplied alpha: coverage scales all four channels.
    return line_color(in) * c;
}

struct PointOut {
    @builtin(position) position: vec4<f32>,
    // Pixels from the marker's centre.
    @location(0) local_px: vec2<f32>,
    @location(1) @interpolate(flat) radius_px: f32,
    @location(2) @interpolate(flat) color: vec4<f32>,
};

// One instance per marker: a round disc of `size_px` diameter, a 4-vertex strip.
@vertex
fn vs_point(
    @builtin(vertex_index) corner: u32,
    @location(0) p: vec3<f32>,
    @location(1) color: vec4<f32>,
    @location(2) size_px: f32,
) -> PointOut {
    var out: PointOut;
    out.position = NOWHERE;
    out.local_px = vec2<f32>(0.0);
    out.radius_px = 0.0;
    out.color = color;
    let m = scene.clip_from_world;
    let c = m * vec4<f32>(p, 1.0);
    // In front of the near plane only: a marker behind the camera is not drawn (mirrored).
    if (!(c.w > 0.0) || c.z < 0.0) {
        return out;
    }
    let n = c.xyz / c.w;
    let radius = max(size_px, 0.0) * 0.5;
    // The world length that spans `radius` pixels at this depth (exact along the camera's y):
    // clip y grows by |row y| per unit, NDC spans 2 over the viewport's height.
    let row_y = vec3<f32>(m[0].y, m[1].y, m[2].y);
    let radius_world = radius * 2.0 / scene.viewport_px.y * c.w / max(length(row_y), 1e-30);
    var towards_eye = scene.eye.xyz;
    if (scene.eye.w != 0.0) {
        towards_eye = scene.eye.xyz / scene.eye.w - p;
    }
    let front = m * vec4<f32>(p + normalize(towards_eye) * radius_world, 1.0);
    var z = n.z;
    // Near the eye the front may fall behind the near plane: then the depth of the near plane.
    if (front.w > 0.0 && radius_world > 0.0) {
        z = clamp(front.z / front.w, 0.0, n.z);
    }
    let reach = radius + 1.0;
    let offset = vec2<f32>(
        select(-reach, reach, (corner & 1u) == 1u),
        select(-reach, reach, (corner & 2u) == 2u),
    );
    out.position = vec4<f32>(n.xy + offset * 2.0 / scene.viewport_px, z, 1.0);
    out.local_px = offset;
    out.radius_px = radius;
    return out;
}

@fragment
fn fs_point_core(in: PointOut) -> @location(0) vec4<f32> {
    if (coverage(length(in.local_px), in.radius_px) < 1.0) {
        discard;
    }
    return in.color;
}

@fragment
fn fs_point_fringe(in: PointOut) -> @location(0) vec4<f32> {
    let c = coverage(length(in.local_px), in.radius_px);
    if (c <= 0.0 || c >= 1.0) {
        discard;
    }
    return in.color * c;
}

struct TriangleOut {
    @builtin(position) position: vec4<f32>,
    @location(0) color: vec4<f32>,
};

// A plain triangle list; the hardware clips it against the view volume.
@vertex
fn vs_triangle(@location(0) p: vec3<f32>, @location(1) color: vec4<f32>) -> TriangleOut {
    var out: TriangleOut;
    out.position = scene.clip_from_world * vec4<f32>(p, 1.0);
    out.color = color;
    return out;
}

@fragment
fn fs_triangle(in: TriangleOut) -> @location(0) vec4<f32> {
    return in.color;
}
