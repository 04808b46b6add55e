//! The renderer's own guarantees, with hand-written matrices (independent of the core): widths
//! in pixels, near-plane clipping of thick lines, the depth test, translucency, degenerate
//! input, and view targets that resize only when their size changes.

use wvp_core::glam::{DMat4, DVec2};
use wvp_render::{DrawList, Headless, TargetFormat, ViewTarget};

use crate::support::{CLEAR_RGBA, Mask, color_within_1px, distance_to_segment, render, same};

const LINE: [u8; 4] = [255, 204, 0, 255];
const DOT: [u8; 4] = [0, 153, 255, 255];

/// Right-handed, looking down −z, 90° field of view, square, n = 0.1, f = 100, wgpu depth:
/// x_c = x, y_c = y, z_c = f/(n − f) · z + n·f/(n − f), w_c = −z. Column-major.
fn perspective() -> [[f32; 4]; 4] {
    let (n, f) = (0.1f32, 100.0f32);
    [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, f / (n - f), -1.0],
        [0.0, 0.0, n * f / (n - f), 0.0],
    ]
}

/// Continuous pixel coordinates of a view-space point in front of that camera on a square
/// viewport of `size`.
fn project_by_hand(p: [f64; 3], size: f64) -> DVec2 {
    let w = -p[2];
    DVec2::new((p[0] / w + 1.0) / 2.0 * size, (1.0 - p[1] / w) / 2.0 * size)
}

#[test]
fn a_thick_line_crossing_the_camera_plane_is_clipped_at_the_near_plane() {
    let size = 200u32;
    // F in front of the camera, B behind it: the segment leaves through the near plane at N.
    // Dividing by w before clipping would draw F towards B's mirror image instead.
    let f = [-0.4, 0.2, -2.0];
    let b = [0.6, -0.3, 2.0];
    let t = (-0.1 - f[2]) / (b[2] - f[2]);
    let n = [0, 1, 2].map(|i| f[i] + (b[i] - f[i]) * t);
    let (pf, pn) = (project_by_hand(f, 200.0), project_by_hand(n, 200.0));

    let mut list = DrawList::new(perspective());
    let width = 4.0;
    list.line(f.map(|c| c as f32), b.map(|c| c as f32), LINE, width);
    list.point(b.map(|c| c as f32), DOT, 9.0);
    let image = render(&list, [size, size], 1, "scene_clipped_line.png");

    for i in 0..=10 {
        let p = pf + (pn - pf) * (f64::from(i) / 10.0);
        if p.x < 0.0 || p.y < 0.0 || p.x >= 200.0 || p.y >= 200.0 {
            continue;
        }
        assert!(
            color_within_1px(&image, p, LINE),
            "no line within 1 px of {p}"
        );
    }
    // Nothing beyond N, and B's marker (behind the camera) is not drawn.
    let reach = f64::from(width) / 2.0 + 1.5;
    let mask = Mask::from_fn([size, size], |c| distance_to_segment(c, pf, pn) <= reach);
    let wrong = mask.stray_pixels(&image);
    assert!(
        wrong.is_empty(),
        "{} pixels off the visible part, e.g. {:?}",
        wrong.len(),
        &wrong[..wrong.len().min(8)]
    );
}

#[test]
fn widths_are_physical_pixels_and_edges_fade() {
    // The identity: clip = world, NDC y = 0 is the boundary between rows 49 and 50.
    let identity = DMat4::IDENTITY.as_mat4().to_cols_array_2d();
    let mut list = DrawList::new(identity);
    list.line([-0.5, 0.0, 0.5], [0.5, 0.0, 0.5], LINE, 6.0);
    let image = render(&list, [200, 100], 1, "scene_width.png");
    // Pixel centres 0.5, 1.5, 2.5 px from the centre line are covered fully; 3.5 px not at all.
    for x in 60..140 {
        for y in 47..53 {
            assert_eq!(image.pixel(x, y), LINE, "({x}, {y})");
        }
        assert_eq!(image.pixel(x, 46), CLEAR_RGBA, "({x}, 46)");
        assert_eq!(image.pixel(x, 53), CLEAR_RGBA, "({x}, 53)");
    }
    // A 3-pixel line centred on a row of pixel centres: the middle row full, the rows either
    // side half covered (coverage of [d − ½, d + ½] by [−1.5, 1.5] at d = 1 is 1, at d = 2 is 0).
    let mut list = DrawList::new(identity);
    // y_n = −0.01 is the centre of row 50: (1 + 0.01)/2 · 100 = 50.5.
    list.line([-0.5, -0.01, 0.5], [0.5, -0.01, 0.5], LINE, 2.0);
    let image = render(&list, [200, 100], 1, "scene_width_aa.png");
    let half: [u8; 4] = std::array::from_fn(|i| {
        ((f64::from(LINE[i]) + f64::from(CLEAR_RGBA[i])) / 2.0).round() as u8
    });
    assert_eq!(image.pixel(100, 50), LINE);
    assert!(
        same(image.pixel(100, 49), half, 2),
        "{:?} vs {half:?}",
        image.pixel(100, 49)
    );
    assert!(
        same(image.pixel(100, 51), half, 2),
        "{:?} vs {half:?}",
        image.pixel(100, 51)
    );
    assert_eq!(image.pixel(100, 48), CLEAR_RGBA);
    // A round marker of 8 px centred on a pixel corner.
    let mut list = DrawList::new(identity);
    list.point([0.0, 0.0, 0.5], DOT, 8.0);
    let image = render(&list, [200, 100], 1, "scene_marker.png");
    let full = (0..100)
        .flat_map(|y| (0..200).map(move |x| (x, y)))
        .filter(|&(x, y)| image.pixel(x, y) == DOT)
        .count();
    // Fully covered: pixel centres within 4 − ½ px of the centre (a pixel corner), 8 per
    // quadrant ((½, ½) … (2½, 1½): those with x² + y² ≤ 3.5²).
    assert_eq!(full, 32, "fully covered pixels");
    assert_eq!(image.pixel(100, 50), DOT);
    // Round, not square: the corner pixel of its bounding square is clear.
    assert_eq!(image.pixel(96, 46), CLEAR_RGBA);
    assert_eq!(image.pixel(106, 50), CLEAR_RGBA);
}

#[test]
fn the_depth_test_hides_what_is_behind_and_translucency_shows_through() {
    let identity = DMat4::IDENTITY.as_mat4().to_cols_array_2d();
    let near = [255, 0, 0, 255];
    let far = [0, 0, 255, 255];
    let tint = [0, 60, 0, 60];
    let mut list = DrawList::new(identity);
    // The near square on the left half, then the far one across the middle, drawn after it.
    let square = |x0: f32, x1: f32, z: f32| {
        [
            [[x0, -0.5, z], [x1, -0.5, z], [x1, 0.5, z]],
            [[x0, -0.5, z], [x1, 0.5, z], [x0, 0.5, z]],
        ]
    };
    for t in square(-0.8, 0.1, 0.2) {
        list.triangle(t, near);
    }
    for t in square(-0.3, 0.8, 0.6) {
        list.triangle(t, far);
    }
    // A line between them in depth, across both.
    list.line([-0.9, 0.0, 0.4], [0.9, 0.0, 0.4], LINE, 3.0);
    // A translucent square in front of everything on the right, and one behind everything on
    // the left.
    for t in square(0.3, 0.9, 0.1) {
        list.triangle(t, tint);
    }
    for t in square(-0.9, -0.5, 0.9) {
        list.triangle(t, tint);
    }
    let image = render(&list, [200, 100], 1, "scene_depth.png");
    // Columns at x_n = −0.6 (near only), −0.1 (near over far), 0.2 (far only); row at y_n = 0.3.
    let px = |x: f64, y: f64| image.pixel(((x + 1.0) * 100.0) as u32, ((1.0 - y) * 50.0) as u32);
    assert_eq!(px(-0.6, 0.3), near, "the near square, behind-tint hidden");
    assert_eq!(px(-0.1, 0.3), near, "near hides far though drawn first");
    assert_eq!(px(0.2, 0.3), far);
    assert_eq!(px(0.2, 0.0), LINE, "the line is in front of the far square");
    assert_eq!(px(-0.1, 0.0), near, "and behind the near one");
    // Tinted in front: far (0, 0, 255) under (0, 60, 0, 60): (0, 60, 255 · 195/255).
    assert!(
        same(px(0.5, 0.3), [0, 60, 195, 255], 2),
        "{:?}",
        px(0.5, 0.3)
    );
    // Over the clear colour (51, 51, 51): 51 · 195/255 = 39 under the tint.
    assert!(
        same(px(0.85, -0.45), [39, 99, 39, 255], 2),
        "{:?}",
        px(0.85, -0.45)
    );
}

#[test]
fn degenerate_lists_draw_nothing_and_do_not_panic() {
    let size = [64, 64];
    let all_clear = |list: &DrawList, what: &str| {
        let image = render(list, size, 1, "scene_degenerate.png");
        let wrong = Mask::new(size).stray_pixels(&image);
        assert!(wrong.is_empty(), "{what}: {} pixels drawn", wrong.len());
    };
    all_clear(&DrawList::new(perspective()), "empty");
    // Entirely behind the camera: a line, a marker and a triangle.
    let mut behind = DrawList::new(perspective());
    behind.line([-1.0, -1.0, 2.0], [1.0, 1.0, 5.0], LINE, 5.0);
    behind.point([0.0, 0.0, 1.0], DOT, 9.0);
    behind.triangle([[-1.0, -1.0, 1.0], [1.0, -1.0, 1.0], [0.0, 1.0, 1.0]], DOT);
    all_clear(&behind, "behind the camera");
    // On the camera's plane (w = 0).
    let mut eye_plane = DrawList::new(perspective());
    eye_plane.line([0.0, 0.0, 0.0], [0.5, 0.5, 0.0], LINE, 5.0);
    eye_plane.point([0.2, 0.0, 0.0], DOT, 9.0);
    all_clear(&eye_plane, "w = 0");
    // A NaN matrix draws nothing; NaN points never enter the list.
    let mut nan = DrawList::new([[f32::NAN; 4]; 4]);
    nan.line([0.0, 0.0, -1.0], [0.5, 0.5, -1.0], LINE, 5.0);
    all_clear(&nan, "NaN matrix");
    let mut list = DrawList::new(perspective());
    list.line([f32::NAN, 0.0, -1.0], [0.5, 0.5, -1.0], LINE, 5.0);
    list.point([0.0, f32::INFINITY, -1.0], DOT, 5.0);
    list.triangle(
        [[0.0, 0.0, f32::NAN], [1.0, 0.0, -1.0], [0.0, 1.0, -1.0]],
        DOT,
    );
    list.line([0.0, 0.0, -1.0], [0.5, 0.5, -1.0], LINE, f32::NAN);
    assert!(list.is_empty());
    // Zero and negative widths and sizes draw nothing.
    let mut thin = DrawList::new(perspective());
    thin.line([0.0, 0.0, -1.0], [0.5, 0.5, -1.0], LINE, 0.0);
    thin.line([0.0, 0.0, -1.0], [0.5, 0.5, -1.0], LINE, -3.0);
    thin.point([0.0, 0.0, -1.0], DOT, -2.0);
    all_clear(&thin, "zero widths");
}

#[test]
fn view_targets_resize_only_when_the_size_changes() {
    let gpu = Headless::new().unwrap_or_else(|e| panic!("{e}"));
    let format = TargetFormat::texture(4).supported(&gpu.adapter);
    let mut target = ViewTarget::new(&gpu.device, format, [0, 7]);
    assert_eq!(target.size(), [1, 7], "a zero side becomes 1");
    assert_eq!(target.generation(), 0);
    assert!(!target.resize(&gpu.device, [1, 7]));
    assert!(target.resize(&gpu.device, [300, 200]));
    assert_eq!((target.size(), target.generation()), ([300, 200], 1));
    assert_eq!(target.color_texture().size().width, 300);
    assert_eq!(target.format(), format);
    let huge = gpu.device.limits().max_texture_dimension_2d;
    assert!(target.resize(&gpu.device, [u32::MAX, 5]));
    assert_eq!(target.size(), [huge, 5]);
}
