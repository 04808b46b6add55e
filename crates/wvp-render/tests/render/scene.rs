//! The scene renderer draws what the core computed, where the core projects it.
//!
//! For each view (observer, NDC cube at the last stop of the journey, gimbal rings, quaternion
//! arc), points the core computed land within 1 px of the core's own projection, and nothing is
//! drawn away from the geometry, with and without multisampling; the core's figures become draw
//! lists with their styles. The renderer's own guarantees, independent of the core, are in
//! `guarantees`.

use wvp_core::glam::{DMat4, DQuat, DVec2, DVec3};
use wvp_core::projection::DepthRange;
use wvp_core::views::arcs::axis_angle;
use wvp_core::views::camera_image::{camera_image, image_from_step_v};
use wvp_core::views::gimbal::gimbal;
use wvp_core::views::morph::Journey;
use wvp_core::views::observer::{ndc_cube, observer};
use wvp_core::views::orbit::OrbitCamera;
use wvp_core::views::screen::project_to_pixels;
use wvp_core::views::{Axis, EulerOrder, Kind, Primitive, Role, VertexFlag};
use wvp_core::{EulerAngles, Quaternion, Scene, trace};
use wvp_render::Style;

use crate::support::{
    CLEAR_RGBA, assert_clear_elsewhere, centroid, color_near, color_within_1px,
    distance_to_segment, list_of, pixel_at, render, same,
};

const SIZE: [u32; 2] = [640, 480];

const FRUSTUM: [u8; 4] = [255, 170, 0, 255];
const AXES: [[u8; 4]; 3] = [[230, 40, 40, 255], [40, 200, 40, 255], [60, 90, 255, 255]];
const SHIP: [u8; 4] = [255, 255, 255, 255];
const VERTEX: [u8; 4] = [0, 220, 220, 255];
const MUTED: [u8; 4] = [100, 100, 110, 255];
const FACE: [u8; 4] = [0, 40, 80, 80];

fn style(color: [u8; 4], size_px: f32) -> Option<Style> {
    Some(Style { color, size_px })
}

/// The app's theme in miniature: each role its colour and width.
fn observer_style(p: &Primitive) -> Option<Style> {
    match p.role {
        Role::FrustumEdges(_) => style(FRUSTUM, 3.0),
        Role::WorldAxis(a) => style(AXES[a.index()], 3.0),
        Role::ShipEdge => style(SHIP, 2.0),
        Role::Vertex { .. } => style(VERTEX, 7.0),
        Role::FrustumFace(_) => None,
        _ => style(MUTED, 1.0),
    }
}

fn project(m: DMat4, p: DVec3) -> DVec2 {
    project_to_pixels(m, p, SIZE)
        .unwrap_or_else(|e| panic!("{p}: {e}"))
        .px
}

fn observer_setup() -> (
    wvp_core::Trace,
    wvp_core::views::observer::ObserverScene,
    DMat4,
) {
    let t = trace(&Scene::starship()).unwrap_or_else(|e| panic!("{e}"));
    let obs = observer(&t).unwrap_or_else(|e| panic!("{e}"));
    let aspect = f64::from(SIZE[0]) / f64::from(SIZE[1]);
    let cam = OrbitCamera::default().fitted(obs.extent, aspect);
    let m = cam
        .clip_from_world_for(SIZE)
        .unwrap_or_else(|e| panic!("{e}"));
    (t, obs, m)
}

/// The whole scene, then the ship close up (the view volume then reaches past the observer's
/// near plane and its edges are clipped there). `tolerance` per channel: with multisampling an
/// edge pixel blends the samples of two lines.
fn check_observer(sample_count: u32, tolerance: u8, name: &str) {
    let (t, obs, m) = observer_setup();
    let list = list_of(&obs.figure, m, observer_style);
    let image = render(&list, SIZE, sample_count, &format!("{name}.png"));
    for (i, c) in obs.volume.corners.iter().enumerate() {
        let p = project(m, *c);
        assert!(
            color_near(&image, p, FRUSTUM, tolerance),
            "frustum corner {i} at {p}"
        );
    }
    for axis in Axis::ALL {
        let tip = axis.unit() * obs.sizes.world_axis;
        let p = project(m, tip);
        assert!(
            color_near(&image, p, AXES[axis.index()], tolerance),
            "{axis:?} tip at {p}"
        );
    }
    assert_clear_elsewhere(&image, &list, m, 1.5, name);

    let ship = obs
        .figure
        .bounds_where(|r| r == Role::ShipEdge)
        .unwrap_or_else(|| panic!("no ship"));
    let m = OrbitCamera::default()
        .fitted(ship, 640.0 / 480.0)
        .clip_from_world_for(SIZE)
        .unwrap_or_else(|e| panic!("{e}"));
    let list = list_of(&obs.figure, m, observer_style);
    let image = render(&list, SIZE, sample_count, &format!("{name}_ship.png"));
    for v in &t.vertices() {
        let p = project(m, v.world.truncate());
        let (c, n) = centroid(&image, p, 6, VERTEX);
        assert!(n >= 20, "{}'s marker has {n} pixels", v.name);
        assert!(
            (c - p).length() <= 1.0,
            "{}'s marker centred at {c}, core says {p}",
            v.name
        );
    }
    for &[a, b] in &t.edges {
        let (pa, pb) = (
            project(m, t.vertices()[a].world.truncate()),
            project(m, t.vertices()[b].world.truncate()),
        );
        for k in 1..8 {
            let p = pa + (pb - pa) * (f64::from(k) / 8.0);
            assert!(color_near(&image, p, SHIP, tolerance), "edge {a}{b} at {p}");
        }
    }
    assert_clear_elsewhere(&image, &list, m, 1.5, &format!("{name} (ship)"));
}

#[test]
fn observer_view_lands_where_the_core_projects_it() {
    check_observer(1, 1, "scene_observer");
}

#[test]
fn observer_view_with_multisampling_lands_there_too() {
    check_observer(4, 24, "scene_observer_msaa");
}

#[test]
fn observer_view_faces_fill_the_projected_view_volume() {
    let (_, obs, m) = observer_setup();
    let list = list_of(&obs.figure, m, |p| match p.role {
        Role::FrustumFace(_) => style(FACE, 0.0),
        _ => None,
    });
    assert_eq!(list.triangles.len(), 36);
    let image = render(&list, SIZE, 1, "scene_faces.png");
    // Inside the silhouette of a convex volume seen from outside, two faces (front and back)
    // cover each pixel; neither writes depth, so both blend over the clear colour.
    let over = |dst: [u8; 4]| {
        std::array::from_fn(|i| {
            let a = f64::from(FACE[3]) / 255.0;
            (f64::from(FACE[i]) + f64::from(dst[i]) * (1.0 - a)).round() as u8
        })
    };
    let twice: [u8; 4] = over(over(CLEAR_RGBA));
    let centre: DVec3 = obs.volume.corners.iter().copied().sum::<DVec3>() / 8.0;
    let p = project(m, centre);
    let got = pixel_at(&image, p).unwrap_or_else(|| panic!("{p} off the image"));
    assert!(
        same(got, twice, 2),
        "inside the volume: {got:?}, expected {twice:?}"
    );
    assert_clear_elsewhere(&image, &list, m, 1.5, "faces");
}

#[test]
fn the_ndc_cube_at_the_last_stop_lands_where_the_core_projects_it() {
    for depth in [DepthRange::NegativeOneToOne, DepthRange::ZeroToOne] {
        let mut scene = Scene::starship();
        scene.camera.depth = depth;
        let t = trace(&scene).unwrap_or_else(|e| panic!("{e}"));
        let obs = observer(&t).unwrap_or_else(|e| panic!("{e}"));
        let ndc = Journey::new(&t)
            .figure(&obs.figure, 4.0)
            .unwrap_or_else(|e| panic!("{e}"));
        let cube = ndc
            .bounds_where(|r| matches!(r, Role::FrustumEdges(_)))
            .unwrap_or_else(|| panic!("no cube"));
        let cam = OrbitCamera::default().fitted(cube, 640.0 / 480.0);
        let m = cam
            .clip_from_world_for(SIZE)
            .unwrap_or_else(|e| panic!("{e}"));
        let list = list_of(&ndc, m, |p| match p.role {
            Role::FrustumEdges(_) => style(FRUSTUM, 3.0),
            Role::ShipEdge => style(SHIP, 2.0),
            Role::Vertex { .. } => style(VERTEX, 7.0),
            _ => None,
        });
        let name = format!("scene_ndc_cube_{depth:?}.png");
        let image = render(&list, SIZE, 1, &name);
        for c in ndc_cube(depth) {
            let p = project(m, c);
            assert!(
                color_within_1px(&image, p, FRUSTUM),
                "{depth:?}: cube corner {c} at {p}"
            );
        }
        // The vertices sit at the trace's NDC coordinates.
        for v in &t.vertices() {
            let n = v.ndc.clone().unwrap_or_else(|e| panic!("{e}"));
            let p = project(m, n);
            let (c, count) = centroid(&image, p, 6, VERTEX);
            assert!(
                count >= 20 && (c - p).length() <= 1.0,
                "{}: {c} vs {p}",
                v.name
            );
        }
        assert_clear_elsewhere(&image, &list, m, 1.5, &name);
    }
}

const RINGS: [[u8; 4]; 3] = [[230, 60, 60, 255], [60, 200, 90, 255], [80, 120, 255, 255]];
const MARK: [u8; 4] = [255, 255, 255, 255];

#[test]
fn gimbal_rings_land_on_the_core_ring_points() {
    let angles = EulerAngles::from_degrees(30.0, 60.0, 20.0);
    let g = gimbal(
        EulerOrder::Course,
        angles,
        DVec3::new(0.5, 0.0, -0.5),
        2.0,
        96,
        1e-6,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let figure = g.figure();
    let bounds = figure.bounds().unwrap_or_else(|| panic!("empty"));
    let m = OrbitCamera::default()
        .fitted(bounds, 640.0 / 480.0)
        .clip_from_world_for(SIZE)
        .unwrap_or_else(|e| panic!("{e}"));
    let list = list_of(&figure, m, |p| match p.role {
        Role::Ring { level, .. } => style(RINGS[level.index()], 3.0),
        Role::RingMark { .. } => style(MARK, 9.0),
        _ => style(MUTED, 2.0),
    });
    let image = render(&list, SIZE, 1, "scene_gimbal.png");

    for ring in &g.rings {
        let color = RINGS[ring.level.index()];
        // Segments of the other rings and the axles, to tell an occluded point from a misplaced
        // one: a ring point may be hidden only where something else crosses in front of it.
        let others: Vec<[DVec2; 2]> = figure
            .primitives
            .iter()
            .filter(|p| p.kind == Kind::Lines)
            .filter(|p| !matches!(p.role, Role::Ring { level, .. } if level == ring.level))
            .flat_map(|p| p.segments().collect::<Vec<_>>())
            .map(|[a, b]| [project(m, a), project(m, b)])
            .collect();
        let mut hidden = 0;
        // Point 0 lies under the ring's mark, checked below.
        for (i, q) in ring.points.iter().enumerate().skip(1) {
            let p = project(m, *q);
            if color_within_1px(&image, p, color) {
                continue;
            }
            let crossed = others
                .iter()
                .any(|&[a, b]| distance_to_segment(p, a, b) <= 3.0);
            assert!(
                crossed,
                "{:?} ring point {i} at {p}: not drawn, and nothing in front",
                ring.level
            );
            hidden += 1;
        }
        assert!(
            hidden <= ring.points.len() / 10,
            "{:?}: {hidden} points hidden",
            ring.level
        );
        // The mark is centred on the ring's first point.
        let p = project(m, ring.points[0]);
        let (c, n) = centroid(&image, p, 8, MARK);
        assert!(
            n >= 30 && (c - p).length() <= 1.0,
            "{:?} mark at {c}, core {p}",
            ring.level
        );
    }
    assert_clear_elsewhere(&image, &list, m, 1.5, "gimbal");
}

const ARC: [u8; 4] = [255, 200, 0, 255];
const AXIS_ARROW: [u8; 4] = [200, 80, 255, 255];

#[test]
fn the_quaternion_arc_ends_at_the_rotated_vector() {
    let axis = DVec3::new(1.0, 1.0, 0.0);
    let q =
        Quaternion::from_axis_angle(axis, 120f64.to_radians()).unwrap_or_else(|e| panic!("{e}"));
    let v = DVec3::new(0.0, 0.4, 1.5);
    let pic = axis_angle(q, v, 32).unwrap_or_else(|e| panic!("{e}"));
    let figure = pic.figure(2.0);
    let bounds = figure.bounds().unwrap_or_else(|| panic!("empty"));
    let m = OrbitCamera::default()
        .fitted(bounds, 640.0 / 480.0)
        .clip_from_world_for(SIZE)
        .unwrap_or_else(|e| panic!("{e}"));
    let list = list_of(&figure, m, |p| match (p.role, p.kind) {
        (Role::RotationArc, _) => style(ARC, 3.0),
        (Role::QuaternionAxis, _) => style(AXIS_ARROW, 2.0),
        // The vectors' heads would cover the arc's ends; their shafts stop short of them.
        (Role::Vector | Role::RotatedVector, Kind::Triangles) => None,
        _ => style(MUTED, 1.0),
    });
    let image = render(&list, SIZE, 1, "scene_quaternion_arc.png");

    for (i, p) in pic.arc.iter().enumerate() {
        let px = project(m, *p);
        assert!(color_within_1px(&image, px, ARC), "arc point {i} at {px}");
    }
    // The end is R(q)·v, computed by glam here.
    let image_of_v = DQuat::from_axis_angle(axis.normalize(), 120f64.to_radians()) * v;
    let end = project(m, image_of_v);
    assert!(color_within_1px(&image, end, ARC), "the arc's end {end}");
    // The axis arrow's cone reaches the axis tip n · 2.
    let tip = project(m, axis.normalize() * 2.0);
    assert!(color_within_1px(&image, tip, AXIS_ARROW), "axis tip {tip}");
    assert_clear_elsewhere(&image, &list, m, 1.5, "quaternion arc");
}

#[test]
fn the_camera_image_puts_the_vertices_on_the_tables_pixels() {
    let t = trace(&Scene::starship()).unwrap_or_else(|e| panic!("{e}"));
    let img = camera_image(&t);
    let size = [t.screen.width, t.screen.height];
    let list = list_of(&img.figure, img.clip_from_object, |p| match p.role {
        Role::ShipEdge => style(SHIP, 2.0),
        Role::Vertex { .. } => style(VERTEX, 7.0),
        _ => None,
    });
    let image = render(&list, size, 1, "scene_camera_image.png");
    let extent = [f64::from(size[0]), f64::from(size[1])];
    let at = |i: usize| {
        let p = t.vertices()[i].pixel.unwrap_or_else(|| panic!("no pixel"));
        image_from_step_v(p, t.screen, extent)
    };
    for (i, v) in t.vertices().iter().enumerate() {
        let (c, n) = centroid(&image, at(i), 6, VERTEX);
        assert!(
            n >= 20 && (c - at(i)).length() <= 1.0,
            "{}: drawn at {c}, table {}",
            v.name,
            at(i)
        );
    }
    for &[a, b] in &t.edges {
        for k in 2..7 {
            let p = at(a) + (at(b) - at(a)) * (f64::from(k) / 8.0);
            assert!(color_within_1px(&image, p, SHIP), "edge {a}{b} at {p}");
        }
    }
    assert_clear_elsewhere(&image, &list, img.clip_from_object, 1.5, "camera image");
}

#[test]
fn figures_become_lists_with_their_styles() {
    let t = trace(&Scene::starship()).unwrap_or_else(|e| panic!("{e}"));
    let obs = observer(&t).unwrap_or_else(|e| panic!("{e}"));
    let list = list_of(&obs.figure, DMat4::IDENTITY, observer_style);
    let segments = |f: fn(&Role) -> bool| {
        obs.figure
            .primitives
            .iter()
            .filter(|p| p.kind == Kind::Lines && f(&p.role))
            .map(|p| p.points.len() / 2)
            .sum::<usize>()
    };
    assert_eq!(list.lines.len(), segments(|_| true));
    assert_eq!(list.points.len(), t.vertices().len());
    assert!(list.triangles.is_empty(), "faces hidden by the style");
    let frustum = list.lines.iter().filter(|l| l.color_a == FRUSTUM).count();
    assert_eq!(frustum, segments(|r| matches!(r, Role::FrustumEdges(_))));
    assert!(
        list.lines
            .iter()
            .filter(|l| l.color_a == FRUSTUM)
            .all(|l| (l.width_px - 3.0).abs() < f32::EPSILON)
    );
    assert!(matches!(
        obs.figure
            .primitives
            .iter()
            .find(|p| matches!(p.role, Role::Vertex { .. }))
            .map(|p| p.role),
        Some(Role::Vertex {
            flag: VertexFlag::Inside,
            ..
        })
    ));
}
