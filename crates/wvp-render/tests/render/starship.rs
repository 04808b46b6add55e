//! The seed's starship, computed by the core and drawn by the GPU where Step V puts it.
//!
//! The rasterized lines must pass where the core's Step V puts the vertices, and nowhere else.
//!
//! The core's pixel coordinates follow the slides' Step V, x_s = (S_w − 1)/2 · (1 + x_n): pixel
//! centres at the integers 0..S_w − 1, x_n = ±1 on the centres of the outermost pixels. The GPU
//! viewport maps x_n = ±1 to the outer *edges* of the image instead, 0 and S_w, with pixel centres
//! at +0.5, so in the core's units the GPU's point sits at x_s + x_n/2 (and y_s − y_n/2). That is
//! under half a pixel anywhere on screen, which the 1-pixel tolerance below absorbs; the background
//! check keeps 2 pixels of room for it plus the rasterizer's own half pixel.

use wvp_core::glam::DVec2;
use wvp_core::{Scene, Trace, trace};
use wvp_render::WireframeFrame;

use crate::support::{
    CLEAR, LINE, VERTEX, color_within_1px, continuous, count_color, distance_to_segment,
    pixels_not_clear_where, render_wireframe, rgba8, save_png,
};

/// Computed independently of the core (y down, the slides' Step V).
const EXPECTED_PX: [(&str, DVec2); 4] = [
    ("A", DVec2::new(343.16, 274.55)),
    ("B", DVec2::new(375.04, 295.46)),
    ("C", DVec2::new(429.75, 267.92)),
    ("D", DVec2::new(466.15, 306.14)),
];

/// Samples per edge, strictly between its vertices.
const SAMPLES_PER_EDGE: u32 = 16;

fn starship() -> Trace {
    trace(&Scene::starship()).unwrap_or_else(|e| panic!("tracing the starship: {e}"))
}

/// The frame the app builds: the GPU gets the trace's own matrix and object-space vertices.
fn frame(trace: &Trace, marker_px: f32) -> WireframeFrame {
    WireframeFrame {
        clip_from_object: trace.gpu.clip_from_object.as_mat4().to_cols_array_2d(),
        vertices: trace
            .vertices()
            .iter()
            .map(|v| v.object.as_vec3().to_array())
            .collect(),
        edges: trace
            .edges
            .iter()
            .map(|edge| edge.map(|i| u32::try_from(i).unwrap_or_else(|_| panic!("index {i}"))))
            .collect(),
        line_color: LINE,
        vertex_color: VERTEX,
        marker_px,
    }
}

fn vertex_px(trace: &Trace) -> Vec<DVec2> {
    trace
        .vertices()
        .iter()
        .map(|v| v.pixel.unwrap_or_else(|| panic!("{} has no pixel", v.name)))
        .collect()
}

fn edge_segments(trace: &Trace) -> Vec<[DVec2; 2]> {
    let px = vertex_px(trace);
    trace.edges.iter().map(|&[a, b]| [px[a], px[b]]).collect()
}

#[test]
fn core_pixels_match_the_independent_values() {
    let trace = starship();
    assert_eq!((trace.screen.width, trace.screen.height), (960, 540));
    for (name, expected) in EXPECTED_PX {
        let v = trace
            .vertex(name)
            .unwrap_or_else(|| panic!("no vertex {name}"));
        let p = v.pixel.unwrap_or_else(|| panic!("{name} has no pixel"));
        assert!(
            (p.x - expected.x).abs() < 0.01 && (p.y - expected.y).abs() < 0.01,
            "{name}: core says ({}, {}), expected {expected:?}",
            p.x,
            p.y
        );
    }
}

#[test]
fn starship_lines_pass_through_the_computed_pixels() {
    let trace = starship();
    let (width, height) = (trace.screen.width, trace.screen.height);
    // Markers off: they would light the vertices' neighbourhoods by themselves.
    let image = render_wireframe(width, height, &frame(&trace, 0.0));
    save_png(&image, "starship_lines.png");
    let line = rgba8(LINE);
    let px = vertex_px(&trace);

    for (v, &p) in trace.vertices().iter().zip(&px) {
        assert!(
            color_within_1px(&image, continuous(p), line),
            "no line pixel within 1 px of {} at {p:?}",
            v.name
        );
    }
    for &[a, b] in &trace.edges {
        for i in 1..SAMPLES_PER_EDGE {
            let t = f64::from(i) / f64::from(SAMPLES_PER_EDGE);
            let p = px[a].lerp(px[b], t);
            assert!(
                color_within_1px(&image, continuous(p), line),
                "no line pixel within 1 px of {p:?}, t = {t} along edge {}{}",
                trace.vertices()[a].name,
                trace.vertices()[b].name
            );
        }
    }

    let segments = edge_segments(&trace);
    let near_an_edge = |p: DVec2| {
        segments
            .iter()
            .any(|&s| distance_to_segment(p, s[0], s[1]) <= 2.0)
    };
    let wrong = pixels_not_clear_where(&image, near_an_edge);
    assert!(
        wrong.is_empty(),
        "{} pixels farther than 2 px from every edge are not the clear colour, e.g. {:?}",
        wrong.len(),
        &wrong[..wrong.len().min(10)]
    );
    // Everything that is drawn is drawn in the line colour (no stray shades, no markers).
    let clear_count = count_color(&image, rgba8(CLEAR));
    let line_count = count_color(&image, line);
    assert_eq!(clear_count + line_count, (width * height) as usize);
    assert!(line_count > 200, "only {line_count} line pixels");
}

#[test]
fn starship_vertex_markers_cover_the_computed_pixels() {
    let trace = starship();
    let (width, height) = (trace.screen.width, trace.screen.height);
    let marker_px = 7.0;
    let image = render_wireframe(width, height, &frame(&trace, marker_px));
    save_png(&image, "starship_render.png");
    let vertex = rgba8(VERTEX);
    let px = vertex_px(&trace);

    for (v, &p) in trace.vertices().iter().zip(&px) {
        let at = [p.x.round() as u32, p.y.round() as u32];
        assert_eq!(
            image.pixel(at[0], at[1]),
            vertex,
            "{} at {p:?} is not covered by its marker",
            v.name
        );
        // A 7-px square covers 7 x 7 pixel centres; allow a column or row either way for the
        // half-pixel shift between the slides' and the GPU's pixel centres.
        let r = 8;
        let covered = (at[1] - r..=at[1] + r)
            .flat_map(|y| (at[0] - r..=at[0] + r).map(move |x| (x, y)))
            .filter(|&(x, y)| image.pixel(x, y) == vertex)
            .count();
        assert!(
            (36..=64).contains(&covered),
            "{}'s marker covers {covered} pixels, expected about 49",
            v.name
        );
    }

    let segments = edge_segments(&trace);
    let half = f64::from(marker_px) / 2.0 + 1.5;
    let drawn_here = |p: DVec2| {
        segments
            .iter()
            .any(|&s| distance_to_segment(p, s[0], s[1]) <= 2.0)
            || px
                .iter()
                .any(|v| (p.x - v.x).abs() <= half && (p.y - v.y).abs() <= half)
    };
    let wrong = pixels_not_clear_where(&image, drawn_here);
    assert!(
        wrong.is_empty(),
        "{} pixels away from every edge and marker are not the clear colour, e.g. {:?}",
        wrong.len(),
        &wrong[..wrong.len().min(10)]
    );
}
