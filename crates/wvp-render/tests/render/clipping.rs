//! Vertices behind the camera and degenerate frames: the hardware clipper decides, no panic.
//!
//! The hardware clipper, not the shader, decides what is drawn, and nothing panics.
//!
//! These use a hand-written perspective (independent of the core): right-handed, looking down
//! −z, 90° field of view, square, n = 0.1, f = 100, wgpu depth: x_c = x, y_c = y,
//! z_c = f/(n − f) · z + n·f/(n − f), w_c = −z.

use wvp_core::glam::DVec2;
use wvp_render::WireframeFrame;

use crate::support::{
    CLEAR, LINE, VERTEX, color_within_1px, continuous, count_color, distance_to_segment,
    pixels_not_clear_where, render_wireframe, rgba8, save_png,
};

const SIZE: u32 = 200;
const NEAR: f32 = 0.1;
const FAR: f32 = 100.0;

/// Column-major, as the renderer takes it.
fn clip_from_view() -> [[f32; 4]; 4] {
    let a = FAR / (NEAR - FAR);
    let b = NEAR * FAR / (NEAR - FAR);
    [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, a, -1.0],
        [0.0, 0.0, b, 0.0],
    ]
}

fn frame(vertices: Vec<[f32; 3]>, edges: Vec<[u32; 2]>, marker_px: f32) -> WireframeFrame {
    WireframeFrame {
        clip_from_object: clip_from_view(),
        vertices,
        edges,
        line_color: LINE,
        vertex_color: VERTEX,
        marker_px,
    }
}

/// Where a view-space point in front of the camera lands, in pixels with centres at integers
/// (the GPU's viewport transform, minus its half-pixel offset).
fn project(p: [f64; 3]) -> DVec2 {
    let w = -p[2];
    let (x_n, y_n) = (p[0] / w, p[1] / w);
    let size = f64::from(SIZE);
    DVec2::new(
        (x_n + 1.0) / 2.0 * size - 0.5,
        (1.0 - y_n) / 2.0 * size - 0.5,
    )
}

fn assert_all_clear(image: &wvp_render::RgbaImage, what: &str) {
    let wrong = pixels_not_clear_where(image, |_| false);
    assert!(
        wrong.is_empty(),
        "{what}: {} pixels drawn, e.g. {:?}",
        wrong.len(),
        &wrong[..wrong.len().min(10)]
    );
}

#[test]
fn a_frame_entirely_behind_the_camera_draws_nothing() {
    let vertices = vec![[-1.0, -1.0, 2.0], [1.0, -1.0, 2.0], [0.0, 1.0, 5.0]];
    let edges = vec![[0, 1], [1, 2], [2, 0]];
    let image = render_wireframe(SIZE, SIZE, &frame(vertices, edges, 9.0));
    assert_all_clear(&image, "triangle behind the camera");
}

#[test]
fn an_edge_crossing_the_camera_plane_is_clipped_at_the_near_plane() {
    // F in front of the camera, B behind it. The segment leaves the frustum through the near
    // plane at N; dividing by w in the shader would instead draw F towards B's mirror image,
    // B_ndc = (0.6, −0.3) / −2 = (−0.3, 0.15), on the other side of F.
    let f = [-0.4, 0.2, -2.0];
    let b = [0.6, -0.3, 2.0];
    let t_near = (-f64::from(NEAR) - f[2]) / (b[2] - f[2]);
    let n = [0, 1, 2].map(|i| f[i] + (b[i] - f[i]) * t_near);
    let visible = [project(f), project(n)];

    let marker_px = 5.0;
    let vertices = vec![f.map(|c| c as f32), b.map(|c| c as f32)];
    let image = render_wireframe(SIZE, SIZE, &frame(vertices, vec![[0, 1]], marker_px));
    save_png(&image, "clipped_edge.png");

    let line = rgba8(LINE);
    for i in 1..=9 {
        let p = visible[0].lerp(visible[1], f64::from(i) / 10.0);
        assert!(
            color_within_1px(&image, continuous(p), line),
            "no line pixel within 1 px of {p:?} on the visible part"
        );
    }
    // F's marker is drawn, B's (behind the camera) is not.
    assert!(color_within_1px(
        &image,
        continuous(visible[0]),
        rgba8(VERTEX)
    ));
    let half = f64::from(marker_px) / 2.0 + 1.5;
    let allowed = |p: DVec2| {
        distance_to_segment(p, visible[0], visible[1]) <= 2.0
            || ((p.x - visible[0].x).abs() <= half && (p.y - visible[0].y).abs() <= half)
    };
    let wrong = pixels_not_clear_where(&image, allowed);
    assert!(
        wrong.is_empty(),
        "{} pixels drawn off the visible part of the edge, e.g. {:?}",
        wrong.len(),
        &wrong[..wrong.len().min(10)]
    );
    assert!(count_color(&image, line) > 50);
}

#[test]
fn degenerate_frames_draw_nothing_and_do_not_panic() {
    let empty = frame(Vec::new(), vec![[0, 1]], 9.0);
    assert_all_clear(&render_wireframe(SIZE, SIZE, &empty), "no vertices");

    // Edges naming missing vertices are skipped; the vertex behind the camera shows no marker.
    let dangling = frame(vec![[0.0, 0.0, 1.0]], vec![[0, 7], [7, 0]], 9.0);
    assert_all_clear(&render_wireframe(SIZE, SIZE, &dangling), "dangling edges");

    // A vertex on the camera's plane (w = 0) and a NaN matrix reach the GPU unchecked.
    let on_eye_plane = frame(vec![[0.0, 0.0, 0.0], [0.5, 0.5, 0.0]], vec![[0, 1]], 9.0);
    assert_all_clear(&render_wireframe(SIZE, SIZE, &on_eye_plane), "w = 0");
    let mut nan = frame(vec![[0.0, 0.0, -1.0], [0.5, 0.5, -1.0]], vec![[0, 1]], 9.0);
    nan.clip_from_object = [[f32::NAN; 4]; 4];
    let image = render_wireframe(SIZE, SIZE, &nan);
    assert_eq!(count_color(&image, rgba8(CLEAR)), (SIZE * SIZE) as usize);
}
