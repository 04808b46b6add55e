//! The 3D views' geometry: observer scene, journey through the spaces, orbit camera and screen
//! projection, gimbal rings, world/local motion, axis-angle arc and slerp vs matrix lerp.
//! Expected values come from independent formulas (view-space frustum corners from n, f, fov;
//! glam's own quaternions and rotations; closed forms), not from the functions under test.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use glam::{DMat3, DMat4, DQuat, DVec2, DVec3, DVec4};
use wvp_core::pipeline::Plane;
use wvp_core::projection::DepthRange;
use wvp_core::scene::{Projection, Rotation, View};
use wvp_core::views::arcs::{Interpolation, axis_angle, matrix_lerp, slerp, spanned_box};
use wvp_core::views::camera_image::{camera_image, image_from_step_v};
use wvp_core::views::gimbal::{RING_RADII, gimbal};
use wvp_core::views::morph::{Journey, PipelineSpace, clip_polygon, clip_segment};
use wvp_core::views::motion::MotionPair;
use wvp_core::views::observer::{ViewVolume, ndc_cube, observer};
use wvp_core::views::orbit::{OrbitCamera, PITCH_LIMIT};
use wvp_core::views::screen::{pick, pixel_ray, project_to_pixels, segment_to_pixels};
use wvp_core::views::{
    Axis, Body, Bounds, EulerOrder, Figure, FrustumEdges, Kind, Primitive, RingLevel, Role,
    VertexFlag, ViewError, arrow, nice_step, world_axes,
};
use wvp_core::{EulerAngles, Quaternion, Scene, Trace, glm, trace};

fn starship() -> Trace {
    trace(&Scene::starship()).unwrap()
}

fn close3(a: DVec3, b: DVec3, tol: f64) -> bool {
    (a - b).abs().max_element() <= tol
}

fn mat3_close(a: DMat3, b: DMat3, tol: f64) -> bool {
    (0..3).all(|c| close3(a.col(c), b.col(c), tol))
}

fn near(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-15 * b.abs().max(1.0)
}

fn deg(d: f64) -> f64 {
    d.to_radians()
}

fn parallel_scene(depth: DepthRange) -> Scene {
    let mut s = Scene::starship();
    s.camera.projection = s.camera.projection.as_parallel();
    s.camera.depth = depth;
    s
}

/// The corners of the view volume in view space, from n, f, the field of view and the aspect
/// (not from any matrix), in the corner order of `observer::CORNER_NDC_XY`.
fn view_space_corners(p: Projection) -> [DVec3; 8] {
    let xy = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
    std::array::from_fn(|i| {
        let [x, y] = xy[i % 4];
        match p {
            Projection::Perspective {
                fov_y_deg,
                aspect,
                near,
                far,
            } => {
                let d = if i < 4 { near } else { far };
                let h = d * (fov_y_deg.to_radians() / 2.0).tan();
                DVec3::new(x * h * aspect, y * h, -d)
            }
            Projection::Parallel {
                half_height,
                aspect,
                near,
                far,
            } => {
                let d = if i < 4 { near } else { far };
                DVec3::new(x * half_height * aspect, y * half_height, -d)
            }
        }
    })
}

// ---------------------------------------------------------------------------------------------
// Observer scene

#[test]
fn view_volume_corners_match_the_projection_parameters_in_both_depth_conventions() {
    for depth in [DepthRange::NegativeOneToOne, DepthRange::ZeroToOne] {
        for parallel in [false, true] {
            let mut scene = if parallel {
                parallel_scene(depth)
            } else {
                Scene::starship()
            };
            scene.camera.depth = depth;
            let t = trace(&scene).unwrap();
            let vol = ViewVolume::new(t.matrices.clip_from_world.matrix, depth).unwrap();
            let expected = view_space_corners(scene.camera.projection);
            let view = t.matrices.view_from_world.matrix;
            for (i, (c, e)) in vol.corners.iter().zip(expected).enumerate() {
                assert!(
                    close3(view.transform_point3(*c), e, 1e-12),
                    "{depth:?} parallel={parallel} corner {i}: {c} → {}, expected {e}",
                    view.transform_point3(*c)
                );
            }
            assert_eq!(vol.ndc, ndc_cube(depth));
        }
    }
}

#[test]
fn ndc_cube_follows_the_depth_convention() {
    let gl = ndc_cube(DepthRange::NegativeOneToOne);
    let vk = ndc_cube(DepthRange::ZeroToOne);
    assert!(gl[..4].iter().all(|c| near(c.z, -1.0)) && gl[4..].iter().all(|c| near(c.z, 1.0)));
    assert!(vk[..4].iter().all(|c| near(c.z, 0.0)) && vk[4..].iter().all(|c| near(c.z, 1.0)));
    assert!(
        gl.iter()
            .all(|c| near(c.x.abs(), 1.0) && near(c.y.abs(), 1.0))
    );
}

#[test]
fn a_singular_or_nan_clip_matrix_gives_an_error_not_a_panic() {
    let singular = DMat4::from_scale(DVec3::new(1.0, 0.0, 1.0));
    assert!(matches!(
        ViewVolume::new(singular, DepthRange::ZeroToOne),
        Err(ViewError::Singular { .. })
    ));
    let nan = DMat4::from_cols_array(&[f64::NAN; 16]);
    assert!(matches!(
        ViewVolume::new(nan, DepthRange::ZeroToOne),
        Err(ViewError::Singular { .. })
    ));
    let inf = DMat4::from_scale(DVec3::splat(f64::INFINITY));
    assert!(ViewVolume::new(inf, DepthRange::NegativeOneToOne).is_err());
}

#[test]
fn observer_scene_holds_the_traced_ship_camera_and_volume() {
    let t = starship();
    let obs = observer(&t).unwrap();
    let f = &obs.figure;

    // The ship's edges are the trace's world coordinates, edge by edge.
    let edges = f.find(Role::ShipEdge, Kind::Lines).unwrap();
    assert_eq!(edges.points.len(), 2 * t.edges.len());
    for (k, &[a, b]) in t.edges.iter().enumerate() {
        assert_eq!(edges.points[2 * k], t.vertices()[a].world.truncate());
        assert_eq!(edges.points[2 * k + 1], t.vertices()[b].world.truncate());
    }

    // The eye is the scene's camera position; the camera looks along Ry(α)·Rx(β)·(0, 0, −1).
    assert!(close3(obs.eye, DVec3::new(0.0, 3.0, 0.0), 1e-12));
    let look = DMat3::from_rotation_y(deg(-45.0)) * DMat3::from_rotation_x(deg(-30.0)) * -DVec3::Z;
    let z_axis = f.find(Role::CameraAxis(Axis::Z), Kind::Lines).unwrap();
    let back = (z_axis.points[1] - z_axis.points[0]).normalize();
    assert!(
        close3(back, -look, 1e-12),
        "camera z {back}, expected {}",
        -look
    );

    // The ship's axes start at its position and follow M_W's columns: x' = R·x for yaw 120°,
    // pitch 45°.
    let r = DMat3::from_rotation_y(deg(120.0)) * DMat3::from_rotation_x(deg(45.0));
    for axis in Axis::ALL {
        let p = f.find(Role::ShipAxis(axis), Kind::Lines).unwrap();
        assert!(close3(p.points[0], DVec3::new(3.0, -1.0, -5.0), 1e-12));
        let dir = (p.points[1] - p.points[0]) / obs.sizes.ship_axis;
        assert!(close3(dir, r * axis.unit(), 1e-12), "{axis:?}");
    }

    // The frustum's edges join its corners; the faces are the six planes.
    let near = f
        .find(Role::FrustumEdges(FrustumEdges::Near), Kind::Lines)
        .unwrap();
    assert_eq!(near.points.len(), 8);
    assert!(
        near.points
            .iter()
            .all(|p| obs.volume.corners[..4].contains(p))
    );
    for plane in [
        Plane::Near,
        Plane::Far,
        Plane::Left,
        Plane::Right,
        Plane::Top,
        Plane::Bottom,
    ] {
        let face = f.find(Role::FrustumFace(plane), Kind::Triangles).unwrap();
        assert_eq!(face.points.len(), 6, "{plane:?}");
    }
    // The left face lies in the plane x_C = −w_C.
    let m = t.matrices.clip_from_world.matrix;
    for p in &f
        .find(Role::FrustumFace(Plane::Left), Kind::Triangles)
        .unwrap()
        .points
    {
        let h = m * p.extend(1.0);
        assert!((h.x + h.w).abs() < 1e-9 * h.w.abs().max(1.0), "{h}");
    }

    // A ray and a flagged marker per vertex, from the eye.
    for (i, v) in t.vertices().iter().enumerate() {
        let ray = f.find(Role::Ray { vertex: i }, Kind::Lines).unwrap();
        assert_eq!(ray.points, vec![obs.eye, v.world.truncate()]);
        let flag = if v.behind_camera {
            VertexFlag::BehindCamera
        } else if v.inside {
            VertexFlag::Inside
        } else {
            VertexFlag::Outside
        };
        let marker = f
            .find(Role::Vertex { vertex: i, flag }, Kind::Points)
            .unwrap();
        assert_eq!(marker.points, vec![v.world.truncate()]);
        assert!(
            f.labels
                .iter()
                .any(|l| l.text == v.name && l.at == v.world.truncate())
        );
    }
    // The axis labels sit at the world axes' tips.
    for axis in Axis::ALL {
        let tip = axis.unit() * obs.sizes.world_axis;
        assert!(
            f.labels
                .iter()
                .any(|l| l.role == Role::WorldAxis(axis) && l.at == tip)
        );
    }
}

#[test]
fn the_grid_covers_the_scene_on_round_steps() {
    let obs = observer(&starship()).unwrap();
    let s = obs.sizes;
    // A step of 1, 2 or 5 times a power of ten, and the half size a multiple of it.
    let mantissa = s.grid_step / 10f64.powf(s.grid_step.log10().floor());
    assert!(
        [1.0, 2.0, 5.0].iter().any(|m| (m - mantissa).abs() < 1e-9),
        "{}",
        s.grid_step
    );
    assert!(((s.grid_half / s.grid_step).round() * s.grid_step - s.grid_half).abs() < 1e-9);
    let grid = obs.figure.find(Role::Grid, Kind::Lines).unwrap();
    assert!(grid.points.iter().all(|p| p.y == 0.0));
    for p in [obs.extent.min, obs.extent.max] {
        assert!(
            p.x.abs() <= s.grid_half && p.z.abs() <= s.grid_half,
            "{p} vs {}",
            s.grid_half
        );
    }
    assert!(grid.points.iter().all(|p| p.x.abs() <= s.grid_half + 1e-9));
    // No grid segment runs along the positive x or z axis where the world axes are drawn.
    for [a, b] in grid.segments() {
        let on_x = a.z == 0.0 && b.z == 0.0;
        let on_z = a.x == 0.0 && b.x == 0.0;
        let (lo, hi) = if on_x {
            (a.x.min(b.x), a.x.max(b.x))
        } else {
            (a.z.min(b.z), a.z.max(b.z))
        };
        if on_x || on_z {
            assert!(
                hi <= 0.0 || lo >= s.world_axis - 1e-12,
                "grid segment {a}–{b} on an axis"
            );
        }
    }
}

#[test]
fn nice_steps() {
    for (x, step) in [
        (0.3, 0.5),
        (1.0, 1.0),
        (1.01, 2.0),
        (3.0, 5.0),
        (7.0, 10.0),
        (42.0, 50.0),
    ] {
        assert!(
            (nice_step(x) - step).abs() < 1e-12,
            "{x} → {}",
            nice_step(x)
        );
    }
    assert!(near(nice_step(f64::NAN), 1.0));
    assert!(near(nice_step(-3.0), 1.0));
    assert!(near(nice_step(0.0), 1.0));
}

// ---------------------------------------------------------------------------------------------
// The journey through the spaces

fn vertex_positions(f: &Figure, n: usize) -> Vec<DVec3> {
    (0..n)
        .map(|i| {
            f.primitives
                .iter()
                .find(|p| matches!(p.role, Role::Vertex { vertex, .. } if vertex == i))
                .unwrap()
                .points[0]
        })
        .collect()
}

#[test]
fn the_journey_stops_at_the_traced_stages() {
    for depth in [DepthRange::NegativeOneToOne, DepthRange::ZeroToOne] {
        let mut scene = Scene::starship();
        scene.camera.depth = depth;
        let t = trace(&scene).unwrap();
        let obs = observer(&t).unwrap();
        let journey = Journey::new(&t);
        let n = t.vertices().len();
        let at = |s| vertex_positions(&journey.figure(&obs.figure, s).unwrap(), n);
        for (i, v) in t.vertices().iter().enumerate() {
            assert!(close3(at(0.0)[i], v.object, 1e-12), "object {}", v.name);
            assert_eq!(at(1.0)[i], v.world.truncate(), "world {}", v.name);
            assert!(
                close3(at(2.0)[i], v.view.truncate(), 1e-12),
                "view {}",
                v.name
            );
            assert!(
                close3(at(3.0)[i], v.clip.truncate(), 1e-12),
                "clip {}",
                v.name
            );
            let ndc = v.ndc.clone().unwrap();
            assert!(close3(at(4.0)[i], ndc, 1e-12), "ndc {}", v.name);
        }
        // The ship's edges follow too.
        let world_edges = obs.figure.find(Role::ShipEdge, Kind::Lines).unwrap();
        let at_one = journey.figure(&obs.figure, 1.0).unwrap();
        assert_eq!(
            at_one.find(Role::ShipEdge, Kind::Lines).unwrap(),
            world_edges
        );
    }
}

#[test]
fn at_the_ndc_stop_the_view_volume_is_the_ndc_cube() {
    for depth in [DepthRange::NegativeOneToOne, DepthRange::ZeroToOne] {
        for scene in [
            {
                let mut s = Scene::starship();
                s.camera.depth = depth;
                s
            },
            parallel_scene(depth),
        ] {
            let t = trace(&scene).unwrap();
            let obs = observer(&t).unwrap();
            let f = Journey::new(&t).figure(&obs.figure, 4.0).unwrap();
            let cube = ndc_cube(depth);
            for which in [FrustumEdges::Near, FrustumEdges::Far, FrustumEdges::Side] {
                let edges = f.find(Role::FrustumEdges(which), Kind::Lines).unwrap();
                assert_eq!(edges.points.len(), 8);
                for p in &edges.points {
                    assert!(
                        cube.iter().any(|c| close3(*p, *c, 1e-12)),
                        "{depth:?} {which:?}: {p} is no corner of the NDC cube"
                    );
                }
            }
            // Each corner of the cube is reached.
            let near = f
                .find(Role::FrustumEdges(FrustumEdges::Near), Kind::Lines)
                .unwrap();
            let far = f
                .find(Role::FrustumEdges(FrustumEdges::Far), Kind::Lines)
                .unwrap();
            for c in cube {
                assert!(
                    near.points
                        .iter()
                        .chain(&far.points)
                        .any(|p| close3(*p, c, 1e-12)),
                    "{c} missing"
                );
            }
        }
    }
}

#[test]
fn in_view_space_the_camera_sits_at_the_origin_looking_down_minus_z() {
    let t = starship();
    let obs = observer(&t).unwrap();
    let f = Journey::new(&t).figure(&obs.figure, 2.0).unwrap();
    let len = 2.0 * obs.sizes.camera;
    for axis in Axis::ALL {
        let p = f.find(Role::CameraAxis(axis), Kind::Lines).unwrap();
        assert!(
            close3(p.points[0], DVec3::ZERO, 1e-12),
            "{axis:?} from {}",
            p.points[0]
        );
        assert!(
            close3(p.points[1], axis.unit() * len, 1e-12),
            "{axis:?} to {}",
            p.points[1]
        );
    }
    // The view volume lies along −z, from −n to −f.
    let near = f
        .find(Role::FrustumEdges(FrustumEdges::Near), Kind::Lines)
        .unwrap();
    assert!(near.points.iter().all(|p| (p.z + 0.5).abs() < 1e-12));
    let far = f
        .find(Role::FrustumEdges(FrustumEdges::Far), Kind::Lines)
        .unwrap();
    assert!(far.points.iter().all(|p| (p.z + 9.5).abs() < 1e-12));
}

#[test]
fn between_stops_points_interpolate_and_the_divide_is_interpolated_too() {
    let t = starship();
    let journey = Journey::new(&t);
    for v in &t.vertices() {
        let p = v.world.truncate();
        let at = |s| journey.point(p, s).unwrap().position;
        let mid_wv = (v.world.truncate() + v.view.truncate()) / 2.0;
        assert!(close3(at(1.5), mid_wv, 1e-12));
        let quarter_vc = v.view.truncate() * 0.75 + v.clip.truncate() * 0.25;
        assert!(close3(at(2.25), quarter_vc, 1e-12));
        let c = v.clip;
        assert!(close3(at(3.5), c.truncate() / (0.5 + 0.5 * c.w), 1e-12));
        // Continuous across the whole journey: steps of 10⁻⁴ in s move a point by less than
        // 0.01 (the fastest part, clip to NDC, moves these vertices about 70 units per unit s).
        let mut prev = at(0.0);
        for k in 1..=40_000 {
            let s = f64::from(k) / 10_000.0;
            let here = at(s);
            assert!((here - prev).length() < 0.01, "{} jumps at s = {s}", v.name);
            prev = here;
        }
    }
}

/// The starship with the camera pulled in next to the ship, so that the nose A is in front of
/// the camera and the tail vertices B, C, D behind it.
fn straddling_scene() -> Trace {
    let mut scene = Scene::starship();
    scene.camera.view = View::LookAt {
        eye: [3.0, -1.0, -5.0],
        target: [3.0, -1.0, -10.0],
        up: [0.0, 1.0, 0.0],
    };
    scene.ship.rotation = Rotation::Euler {
        yaw_deg: 0.0,
        pitch_deg: 0.0,
        roll_deg: 0.0,
    };
    let t = trace(&scene).unwrap();
    assert!(!t.vertex("A").unwrap().behind_camera);
    for name in ["B", "C", "D"] {
        assert!(t.vertex(name).unwrap().behind_camera, "{name}");
    }
    t
}

#[test]
fn vertices_behind_the_camera_stay_undivided_and_segments_are_clipped_before_the_divide() {
    let t = straddling_scene();
    let obs = observer(&t).unwrap();
    let journey = Journey::new(&t);
    assert!((journey.min_w - 0.125).abs() < 1e-15);
    for s in [3.25, 3.5, 4.0] {
        let f = journey.figure(&obs.figure, s).unwrap();
        for (i, v) in t.vertices().iter().enumerate() {
            let marker = f
                .primitives
                .iter()
                .find(|p| matches!(p.role, Role::Vertex { vertex, .. } if vertex == i))
                .unwrap();
            if v.behind_camera {
                // Where it is (its clip coordinates), flagged, not mirrored.
                assert_eq!(marker.undivided, vec![0], "{} at s = {s}", v.name);
                assert!(close3(marker.points[0], v.clip.truncate(), 1e-12));
                let label = f.labels.iter().find(|l| l.text == v.name).unwrap();
                assert!(label.undivided);
            } else {
                assert!(marker.undivided.is_empty());
            }
        }
        // Every segment end lies where w ≥ min_w, so nothing was divided by a tiny or
        // negative w: in NDC (s = 4) the points stay within |xyz| / min_w of the clip values.
        let m = t.matrices.clip_from_world.matrix;
        let bound = obs
            .figure
            .primitives
            .iter()
            .flat_map(|p| p.points.iter())
            .map(|p| (m * p.extend(1.0)).truncate().abs().max_element())
            .fold(0.0_f64, f64::max)
            / journey.min_w;
        for p in f.primitives.iter().filter(|p| p.kind != Kind::Points) {
            assert!(
                p.points
                    .iter()
                    .all(|q| q.is_finite() && q.abs().max_element() <= bound * (1.0 + 1e-9)),
                "{:?} at s = {s}",
                p.role
            );
        }
        // The ship's edges from the nose A to the tail are cut at w = min_w: at s = 4 their
        // cut end has NDC z of the plane w = min_w, not the mirrored tail.
        let edges = f.find(Role::ShipEdge, Kind::Lines).unwrap();
        assert_eq!(edges.points.len(), 6, "only AB, AC, AD survive, clipped");
    }
    // Up to the clip stop nothing is clipped.
    let at3 = journey.figure(&obs.figure, 3.0).unwrap();
    assert_eq!(
        at3.find(Role::ShipEdge, Kind::Lines).unwrap().points.len(),
        12
    );
}

#[test]
fn clipping_in_homogeneous_space() {
    let a = DVec4::new(1.0, 2.0, 3.0, 2.0);
    let b = DVec4::new(-1.0, 0.0, 1.0, -2.0);
    let [p, q] = clip_segment(a, b, 0.5).unwrap();
    assert_eq!(p, a);
    assert!((q.w - 0.5).abs() < 1e-15);
    // q lies on a–b: a + 3/8 (b − a).
    assert!((q - (a + (b - a) * 0.375)).length() < 1e-15);
    assert!(clip_segment(b, b, 0.5).is_none());
    let [p, q] = clip_segment(b, a, 0.5).unwrap();
    assert!((p.w - 0.5).abs() < 1e-15 && q == a);
    // A triangle with one vertex behind becomes a quadrilateral with w ≥ min_w.
    let tri = [a, b, DVec4::new(0.0, 1.0, 0.0, 3.0)];
    let poly = clip_polygon(&tri, 0.5);
    assert_eq!(poly.len(), 4);
    assert!(poly.iter().all(|p| p.w >= 0.5 - 1e-15));
    assert!(clip_polygon(&[b, b, b], 0.5).is_empty());
}

#[test]
fn triangles_crossing_the_camera_plane_are_clipped_in_ndc() {
    let t = straddling_scene();
    let journey = Journey::new(&t);
    let mut fig = Figure::default();
    // One triangle from the nose A (in front) to B and C (behind).
    let [a, b, c] = ["A", "B", "C"].map(|n| t.vertex(n).unwrap().world.truncate());
    fig.push(Primitive::triangles(
        Role::FrustumFace(Plane::Near),
        vec![a, b, c],
    ));
    let out = journey.figure(&fig, 4.0).unwrap();
    let tri = &out.primitives[0];
    assert_eq!(
        tri.points.len(),
        3,
        "a triangle remains: A and the two cuts"
    );
    let ndc_a = t.vertex("A").unwrap().ndc.clone().unwrap();
    assert!(tri.points.iter().any(|p| close3(*p, ndc_a, 1e-12)));
    assert!(tri.points.iter().all(|p| p.is_finite()));
    // At the clip stop the triangle is whole.
    let whole = journey.figure(&fig, 3.0).unwrap();
    assert_eq!(whole.primitives[0].points.len(), 3);
    let clip_b = t.vertex("B").unwrap().clip.truncate();
    assert!(
        whole.primitives[0]
            .points
            .iter()
            .any(|p| close3(*p, clip_b, 1e-12))
    );
}

#[test]
fn journey_inputs_that_make_no_sense_give_errors() {
    let t = starship();
    let journey = Journey::new(&t);
    let obs = observer(&t).unwrap();
    assert!(matches!(
        journey.figure(&obs.figure, f64::NAN),
        Err(ViewError::NonFinite { .. })
    ));
    // Out of range clamps.
    assert_eq!(
        journey.figure(&obs.figure, 9.0).unwrap(),
        journey.figure(&obs.figure, 4.0).unwrap()
    );
    assert_eq!(
        journey.figure(&obs.figure, f64::NEG_INFINITY).unwrap(),
        journey.figure(&obs.figure, 0.0).unwrap()
    );
    assert!(matches!(
        journey.point(DVec3::new(f64::NAN, 0.0, 0.0), 1.0),
        Err(ViewError::NonFinite { .. })
    ));
    let mut bad = journey.clone();
    bad.min_w = 0.0;
    assert!(matches!(
        bad.point(DVec3::ZERO, 3.5),
        Err(ViewError::NotPositive { .. })
    ));
    assert!(
        bad.point(DVec3::ZERO, 3.0).is_ok(),
        "min_w matters past the clip stop only"
    );

    // A ship scaled to zero has no object space, but world and the rest still work.
    let mut scene = Scene::starship();
    scene.ship.scale = [1.0, 0.0, 1.0];
    let t = trace(&scene).unwrap();
    let journey = Journey::new(&t);
    assert!(matches!(
        journey.point(DVec3::ZERO, 0.5),
        Err(ViewError::Singular { .. })
    ));
    assert!(journey.point(DVec3::ZERO, 1.0).is_ok());
    assert!(journey.point(DVec3::ZERO, 4.0).is_ok());

    // A figure with NaN points drops them instead of passing them on.
    let mut fig = Figure::default();
    fig.push(Primitive::lines(
        Role::Grid,
        vec![DVec3::ZERO, DVec3::NAN, DVec3::X, DVec3::Y],
    ));
    fig.push(Primitive::points(Role::Grid, vec![DVec3::NAN, DVec3::X]));
    let out = Journey::new(&starship()).figure(&fig, 3.5).unwrap();
    assert!(
        out.primitives
            .iter()
            .all(|p| p.points.iter().all(|q| q.is_finite()))
    );
    assert_eq!(out.primitives[1].points.len(), 1);
}

#[test]
fn pipeline_spaces_name_the_trace_stages() {
    let t = starship();
    let keys: Vec<_> = t.stages.iter().map(|s| s.key).collect();
    for space in PipelineSpace::ALL {
        assert!(keys.contains(&space.stage_key()), "{space:?}");
        assert_eq!(PipelineSpace::nearest(space.stop()), space);
    }
    assert_eq!(
        PipelineSpace::segment(2.5).unwrap(),
        (PipelineSpace::View, PipelineSpace::Clip, 0.5)
    );
    assert_eq!(
        PipelineSpace::segment(4.0).unwrap(),
        (PipelineSpace::Clip, PipelineSpace::Ndc, 1.0)
    );
    assert_eq!(PipelineSpace::nearest(3.6), PipelineSpace::Ndc);
    assert_eq!(PipelineSpace::nearest(-2.0), PipelineSpace::Object);
    assert!(PipelineSpace::segment(f64::NAN).is_err());
}

// ---------------------------------------------------------------------------------------------
// Orbit camera and the screen

#[test]
fn the_orbit_camera_looks_at_its_target_from_its_angles() {
    let cam = OrbitCamera {
        target: DVec3::new(1.0, 2.0, 3.0),
        yaw: deg(30.0),
        pitch: deg(20.0),
        distance: 5.0,
        ..OrbitCamera::default()
    };
    let expected_eye = DVec3::new(1.0, 2.0, 3.0)
        + 5.0
            * DVec3::new(
                deg(20.0).cos() * deg(30.0).sin(),
                deg(20.0).sin(),
                deg(20.0).cos() * deg(30.0).cos(),
            );
    assert!(close3(cam.eye(), expected_eye, 1e-12));
    let view = cam.view_from_world().unwrap();
    assert!(close3(
        view.transform_point3(cam.target),
        DVec3::new(0.0, 0.0, -5.0),
        1e-12
    ));
    // wgpu clip space: the target at the centre, depth within (0, 1).
    let m = cam.clip_from_world(1.5).unwrap();
    let h = m * cam.target.extend(1.0);
    let n = h.truncate() / h.w;
    assert!(
        n.x.abs() < 1e-12 && n.y.abs() < 1e-12 && n.z > 0.0 && n.z < 1.0,
        "{n}"
    );
    // The near and far planes map to 0 and 1 (wgpu).
    let (near, far) = cam.near_far();
    let dir = (cam.target - cam.eye()).normalize();
    for (d, z) in [(near, 0.0), (far, 1.0)] {
        let h = m * (cam.eye() + dir * d).extend(1.0);
        assert!((h.z / h.w - z).abs() < 1e-9, "{d}: {}", h.z / h.w);
    }
}

#[test]
fn pitch_is_clamped_so_the_camera_never_flips() {
    let mut cam = OrbitCamera::default();
    cam.orbit(0.0, 10.0);
    assert!(near(cam.pitch, PITCH_LIMIT));
    let up = cam.view_from_world().unwrap().transpose().col(1).truncate();
    assert!(up.y > 0.0, "the camera's up {up} still points up");
    cam.orbit(0.0, -20.0);
    assert!(near(cam.pitch, -PITCH_LIMIT));
    assert!(cam.view_from_world().is_ok());
    // Yaw wraps; NaN is ignored.
    cam.orbit(7.0, f64::NAN);
    assert!(cam.yaw.abs() <= std::f64::consts::PI && near(cam.pitch, -PITCH_LIMIT));
    // Even a pitch set out of range by hand gives a valid matrix.
    let wild = OrbitCamera {
        pitch: deg(90.0),
        ..OrbitCamera::default()
    };
    assert!(wild.view_from_world().is_ok());
    // Dragging right turns the scene right: the camera moves to the left (yaw decreases).
    let mut cam = OrbitCamera::default();
    let yaw = cam.yaw;
    cam.drag(10.0, 0.0);
    assert!(cam.yaw < yaw);
}

#[test]
fn zoom_stays_within_its_limits() {
    let mut cam = OrbitCamera::default();
    cam.zoom(1e-9);
    assert!(near(cam.distance, cam.min_distance));
    cam.zoom(1e12);
    assert!(near(cam.distance, cam.max_distance));
    let d = cam.distance;
    for bad in [0.0, -2.0, f64::NAN, f64::INFINITY] {
        cam.zoom(bad);
        assert!(near(cam.distance, d));
    }
    let nan = OrbitCamera {
        distance: f64::NAN,
        ..OrbitCamera::default()
    };
    assert!(matches!(
        nan.view_from_world(),
        Err(ViewError::NonFinite { .. })
    ));
}

#[test]
fn fit_frames_the_whole_box_in_any_aspect() {
    let obs = observer(&starship()).unwrap();
    for size in [[800, 600], [300, 900], [1600, 400]] {
        let cam =
            OrbitCamera::default().fitted(obs.extent, f64::from(size[0]) / f64::from(size[1]));
        let b = obs.extent;
        for i in 0..8 {
            let corner = DVec3::new(
                if i & 1 == 0 { b.min.x } else { b.max.x },
                if i & 2 == 0 { b.min.y } else { b.max.y },
                if i & 4 == 0 { b.min.z } else { b.max.z },
            );
            let s = cam.project(corner, size).unwrap();
            assert!(
                s.px.x >= 0.0
                    && s.px.x <= f64::from(size[0])
                    && s.px.y >= 0.0
                    && s.px.y <= f64::from(size[1]),
                "{size:?}: corner {corner} at {}",
                s.px
            );
            assert!(s.depth > 0.0 && s.depth < 1.0);
        }
        assert!(cam.min_distance < cam.distance && cam.distance < cam.max_distance);
    }
    // A degenerate box or aspect leaves the camera alone.
    let cam = OrbitCamera::default();
    let nan = Bounds {
        min: DVec3::NAN,
        max: DVec3::ONE,
    };
    assert_eq!(cam.fitted(nan, 1.0), cam);
    assert_eq!(cam.fitted(obs.extent, 0.0), cam);
    // A single point still gets a usable distance.
    let point = Bounds {
        min: DVec3::ONE,
        max: DVec3::ONE,
    };
    assert!(cam.fitted(point, 1.0).view_from_world().is_ok());
}

#[test]
fn a_fit_to_spheres_keeps_each_in_view_and_touches_an_edge() {
    // Two bodies side by side, as the stepped copies, and a small one between them.
    let spheres = [
        (DVec3::new(-1.6, 0.0, 0.0), 1.6),
        (DVec3::new(1.6, 0.0, 0.0), 1.6),
        (DVec3::ZERO, 0.8),
    ];
    // Points on each sphere: the poles of the three axes and the diagonals between them.
    let mut on_spheres = Vec::new();
    for &(c, r) in &spheres {
        for i in -1..=1 {
            for j in -1..=1 {
                for k in -1..=1 {
                    let d = DVec3::new(f64::from(i), f64::from(j), f64::from(k));
                    if d != DVec3::ZERO {
                        on_spheres.push(c + d.normalize() * r);
                    }
                }
            }
        }
    }
    for (yaw, pitch) in [(0.0, 0.0), (10.0, 20.0), (75.0, -40.0), (180.0, 89.5)] {
        for size in [[800u32, 400u32], [364, 220], [300, 900]] {
            let base = OrbitCamera {
                yaw: deg(yaw),
                pitch: deg(pitch),
                ..OrbitCamera::default()
            };
            let aspect = f64::from(size[0]) / f64::from(size[1]);
            let cam = base.fitted_spheres(&spheres, aspect);
            assert!(close3(cam.target, DVec3::ZERO, 1e-12));
            let (w, h) = (f64::from(size[0]), f64::from(size[1]));
            let mut closest_edge = f64::INFINITY;
            for &p in &on_spheres {
                let s = cam.project(p, size).unwrap();
                assert!(
                    s.px.x >= 0.0 && s.px.x <= w && s.px.y >= 0.0 && s.px.y <= h,
                    "yaw {yaw} pitch {pitch} {size:?}: {p} at {}",
                    s.px
                );
                assert!(s.depth > 0.0 && s.depth < 1.0);
                let margin = (s.px.x / w)
                    .min(1.0 - s.px.x / w)
                    .min(s.px.y / h)
                    .min(1.0 - s.px.y / h);
                closest_edge = closest_edge.min(margin);
            }
            // Tight: the 5 % to spare in distance, and the samples are not the silhouette.
            assert!(
                closest_edge < 0.08,
                "yaw {yaw} pitch {pitch} {size:?}: {closest_edge} from the edge at best"
            );
            // A wide view of the pair from the front is closer than one sphere around both.
            if aspect > 1.5 && pitch.abs() < 30.0 && yaw.abs() < 20.0 {
                let around = base.fitted_sphere(DVec3::ZERO, 3.2, aspect);
                assert!(cam.distance < around.distance * 0.8, "{size:?}");
            }
        }
    }
    // One sphere, square view: the same distance as the sphere fit.
    let one = OrbitCamera::default().fitted_spheres(&[(DVec3::ONE, 2.0)], 1.0);
    let sphere = OrbitCamera::default().fitted_sphere(DVec3::ONE, 2.0, 1.0);
    assert!((one.distance - sphere.distance).abs() < 1e-12);
    let cam = OrbitCamera::default();
    assert_eq!(cam.fitted_spheres(&[], 1.0), cam);
    assert_eq!(cam.fitted_spheres(&[(DVec3::NAN, 1.0)], 1.0), cam);
    assert_eq!(cam.fitted_spheres(&spheres, f64::NAN), cam);
}

#[test]
fn pixels_follow_wgpu_rasterization() {
    // Identity clip matrix: NDC = world xy.
    let m = DMat4::IDENTITY;
    let size = [200, 100];
    let p = |x, y| {
        project_to_pixels(m, DVec3::new(x, y, 0.5), size)
            .unwrap()
            .px
    };
    assert_eq!(
        p(-1.0, 1.0),
        DVec2::new(0.0, 0.0),
        "top-left corner of the viewport"
    );
    assert_eq!(p(1.0, -1.0), DVec2::new(200.0, 100.0));
    assert_eq!(p(0.0, 0.0), DVec2::new(100.0, 50.0));
    // The centre of pixel (0, 0) is at (0.5, 0.5).
    let centre = p(-1.0 + 1.0 / 200.0, 1.0 - 1.0 / 100.0);
    assert!((centre - DVec2::new(0.5, 0.5)).length() < 1e-12, "{centre}");

    let behind = DMat4::from_cols(
        DVec4::X,
        DVec4::Y,
        DVec4::Z,
        DVec4::new(0.0, 0.0, 0.0, -1.0),
    );
    assert!(matches!(
        project_to_pixels(behind, DVec3::ZERO, size),
        Err(ViewError::BehindCamera { .. })
    ));
    assert!(matches!(
        project_to_pixels(m, DVec3::ZERO, [0, 10]),
        Err(ViewError::EmptyViewport { .. })
    ));
    assert!(project_to_pixels(m, DVec3::INFINITY, size).is_err());
    let nan = DMat4::from_cols_array(&[f64::NAN; 16]);
    assert!(project_to_pixels(nan, DVec3::ZERO, size).is_err());
}

#[test]
fn rays_through_pixels_pass_through_the_projected_points() {
    let obs = observer(&starship()).unwrap();
    let size = [640, 480];
    let cam = OrbitCamera::default().fitted(obs.extent, 640.0 / 480.0);
    let m = cam.clip_from_world_for(size).unwrap();
    for p in obs.volume.corners {
        let s = project_to_pixels(m, p, size).unwrap();
        let ray = pixel_ray(m, s.px, size).unwrap();
        let t = (p - ray.origin).dot(ray.direction);
        let closest = ray.origin + ray.direction * t;
        assert!(
            (closest - p).length() < 1e-9 * (1.0 + p.length()),
            "{p}: {closest}"
        );
        // And the plane through p facing the camera is hit at p.
        let hit = ray.hit_plane(p, -ray.direction).unwrap();
        assert!((hit - p).length() < 1e-9 * (1.0 + p.length()));
    }
    assert!(pixel_ray(DMat4::ZERO, DVec2::ZERO, size).is_err());
}

#[test]
fn segments_are_clipped_at_the_near_plane_like_the_renderer() {
    let cam = OrbitCamera::default();
    let size = [100, 100];
    let m = cam.clip_from_world_for(size).unwrap();
    let eye = cam.eye();
    let dir = (cam.target - eye).normalize();
    // From the target to a point behind the eye: the visible part ends on the near plane.
    let behind = eye - dir * 3.0;
    let [a, b] = segment_to_pixels(m, cam.target, behind, size).unwrap();
    assert!((a.depth - project_to_pixels(m, cam.target, size).unwrap().depth).abs() < 1e-12);
    assert!(b.depth.abs() < 1e-9, "cut at z = 0, got {}", b.depth);
    assert!(segment_to_pixels(m, behind, behind + DVec3::X, size).is_none());
}

#[test]
fn pick_finds_the_vertex_under_the_cursor() {
    let t = starship();
    let obs = observer(&t).unwrap();
    let size = [800, 600];
    let cam = OrbitCamera::default().fitted(obs.extent, 800.0 / 600.0);
    let m = cam.clip_from_world_for(size).unwrap();
    let b = t.vertex("B").unwrap().world.truncate();
    let at = project_to_pixels(m, b, size).unwrap().px + DVec2::new(2.0, -1.0);
    let only_vertices = |p: &Primitive| matches!(p.role, Role::Vertex { .. });
    let hit = pick(&obs.figure, m, size, at, 6.0, only_vertices).unwrap();
    assert!(matches!(
        obs.figure.primitives[hit.primitive].role,
        Role::Vertex { vertex: 1, .. }
    ));
    assert!((hit.distance_px - 5f64.sqrt()).abs() < 1e-9);
    assert!(
        pick(
            &obs.figure,
            m,
            size,
            DVec2::new(-50.0, -50.0),
            6.0,
            only_vertices
        )
        .is_none()
    );
    // Triangles count when the cursor is inside: the far face's centre.
    let far: DVec3 = obs.volume.corners[4..].iter().copied().sum::<DVec3>() / 4.0;
    let at = project_to_pixels(m, far, size).unwrap().px;
    let hit = pick(&obs.figure, m, size, at, 1.0, |p| p.kind == Kind::Triangles).unwrap();
    assert!(near(hit.distance_px, 0.0));
}

// ---------------------------------------------------------------------------------------------
// Gimbal rings

#[test]
fn gimbal_orders_build_the_course_and_glm_matrices() {
    let e = EulerAngles::from_degrees(120.0, 45.0, 30.0);
    assert!(mat3_close(EulerOrder::Course.matrix(e), e.to_mat3(), 1e-12));
    let glm_q = glm::quat_from_euler_vec3(e.pitch, e.yaw, e.roll);
    assert!(mat3_close(
        EulerOrder::GlmVec3.matrix(e),
        glm_q.to_mat3(),
        1e-12
    ));
    for order in EulerOrder::ALL {
        let g = gimbal(order, e, DVec3::ZERO, 2.0, 64, 1e-6).unwrap();
        assert!(mat3_close(g.rotation, order.matrix(e), 1e-12));
        assert_eq!(order.from_ring_angles(order.ring_angles(e)), e);
    }
}

#[test]
fn rings_turn_about_their_axes_and_lie_perpendicular_to_them() {
    let e = EulerAngles::from_degrees(120.0, 45.0, 30.0);
    let centre = DVec3::new(1.0, -2.0, 0.5);
    let g = gimbal(EulerOrder::Course, e, centre, 2.0, 48, 1e-6).unwrap();
    // Outer about world y, middle about Ry(yaw)·x, inner about Ry(yaw)·Rx(pitch)·z.
    let ry = DMat3::from_rotation_y(e.yaw);
    let rx = DMat3::from_rotation_x(e.pitch);
    let axes = [DVec3::Y, ry * DVec3::X, ry * rx * DVec3::Z];
    for (k, ring) in g.rings.iter().enumerate() {
        assert!(close3(ring.axis, axes[k], 1e-12), "ring {k}: {}", ring.axis);
        assert!((ring.radius - 2.0 * RING_RADII[k]).abs() < 1e-15);
        assert_eq!(ring.points.len(), 48);
        for p in &ring.points {
            assert!(((*p - centre).dot(ring.axis)).abs() < 1e-12);
            assert!(((*p - centre).length() - ring.radius).abs() < 1e-12);
        }
        // The mark sits at the ring's angle from its rest direction.
        assert!((ring.angle_of(centre, ring.points[0]).unwrap() - ring.angle).abs() < 1e-12);
    }
    assert!(RING_RADII.windows(2).all(|w| w[0] > w[1]));
    // The outer ring's mark turns with yaw: Ry(yaw)·z · r.
    let mark = g.rings[0].points[0];
    assert!(close3(mark - centre, ry * DVec3::Z * 2.0, 1e-12));
    // GLM's order: outer about z, middle about Rz(roll)·y, inner about Rz·Ry·x.
    let g = gimbal(EulerOrder::GlmVec3, e, DVec3::ZERO, 1.0, 16, 1e-6).unwrap();
    let rz = DMat3::from_rotation_z(e.roll);
    let ry = DMat3::from_rotation_y(e.yaw);
    let axes = [DVec3::Z, rz * DVec3::Y, rz * ry * DVec3::X];
    for (ring, a) in g.rings.iter().zip(axes) {
        assert!(close3(ring.axis, a, 1e-12));
    }
}

#[test]
fn gimbal_lock_at_pitch_90_makes_the_yaw_and_roll_rings_coplanar() {
    let lock = |pitch: f64| {
        gimbal(
            EulerOrder::Course,
            EulerAngles::from_degrees(30.0, pitch, 20.0),
            DVec3::ZERO,
            1.0,
            32,
            1e-6,
        )
        .unwrap()
    };
    assert!((lock(45.0).lock.axis_angle - deg(45.0)).abs() < 1e-12);
    assert!((lock(-60.0).lock.axis_angle - deg(30.0)).abs() < 1e-12);
    assert!(!lock(89.0).lock.locked);
    for pitch in [90.0, -90.0] {
        let g = lock(pitch);
        assert!(g.lock.axis_angle < 1e-12 && g.lock.locked, "{pitch}");
        // The inner ring's points lie in the outer ring's plane.
        for p in &g.rings[2].points {
            assert!(p.dot(g.rings[0].axis).abs() < 1e-12);
        }
        let fig = g.figure();
        let flagged = |level| {
            fig.primitives.iter().any(|p| {
                p.role
                    == Role::Ring {
                        order: EulerOrder::Course,
                        level,
                        locked: true,
                    }
            })
        };
        assert!(
            flagged(RingLevel::Outer) && flagged(RingLevel::Inner) && !flagged(RingLevel::Middle)
        );
    }
    // yaw − roll at +90°, yaw + roll at −90°.
    assert!((lock(90.0).lock.combined - deg(10.0)).abs() < 1e-12);
    assert!((lock(-90.0).lock.combined - deg(50.0)).abs() < 1e-12);
}

#[test]
fn the_combined_angle_rebuilds_the_locked_matrix() {
    // Deterministic pseudo-random angles.
    let mut seed = 7u64;
    let mut next = || {
        seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
        ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 2.0 * std::f64::consts::PI
    };
    for order in EulerOrder::ALL {
        for _ in 0..50 {
            let (outer, inner) = (next(), next());
            for lock_at in [deg(90.0), deg(-90.0)] {
                let e = order.from_ring_angles([outer, lock_at, inner]);
                let g = gimbal(order, e, DVec3::ZERO, 1.0, 8, 1e-6).unwrap();
                assert!(g.lock.locked);
                assert!(near(g.lock.lock_at, lock_at));
                // The same rotation with the inner angle folded into the outer one.
                let folded = order.from_ring_angles([g.lock.combined, lock_at, 0.0]);
                assert!(
                    mat3_close(order.matrix(e), order.matrix(folded), 1e-12),
                    "{order:?} outer {outer} inner {inner} lock {lock_at}"
                );
            }
        }
    }
    // GLM's lock: roll − pitch at yaw = +90°.
    let e = EulerAngles::from_degrees(90.0, 25.0, 70.0);
    let g = gimbal(EulerOrder::GlmVec3, e, DVec3::ZERO, 1.0, 8, 1e-6).unwrap();
    assert!(g.lock.locked && (g.lock.combined - deg(45.0)).abs() < 1e-12);
}

#[test]
fn dragging_a_ring_turns_only_its_angle() {
    let e = EulerAngles::from_degrees(120.0, 45.0, 30.0);
    let centre = DVec3::new(0.0, 1.0, 0.0);
    for order in EulerOrder::ALL {
        let g = gimbal(order, e, centre, 2.0, 64, 1e-6).unwrap();
        for level in RingLevel::ALL {
            let ring = g.ring(level);
            let from = ring.points[0];
            // Turn the mark 25° about the ring's axis, then lift it off the plane a little: the
            // drag only counts the angle around the axis.
            let q = DQuat::from_axis_angle(ring.axis, deg(25.0));
            let to = centre + q * (from - centre) + ring.axis * 0.3;
            let delta = g.drag_angle(level, from, to).unwrap();
            assert!(
                (delta - deg(25.0)).abs() < 1e-12,
                "{order:?} {level:?}: {delta}"
            );
            let after = g.dragged(level, from, to).unwrap();
            let mut expected = order.ring_angles(e);
            expected[level.index()] += deg(25.0);
            let got = order.ring_angles(after);
            assert!(
                got.iter().zip(expected).all(|(g, e)| near(*g, e)),
                "{got:?}"
            );
            // The turned gimbal's mark is where the drag ended (in the ring's plane).
            let g2 = gimbal(order, after, centre, 2.0, 64, 1e-6).unwrap();
            let target = centre + q * (from - centre);
            assert!(close3(g2.ring(level).points[0], target, 1e-12));
        }
        // A point on the axis has no angle.
        let axis_point = centre + g.rings[0].axis;
        assert!(
            g.drag_angle(RingLevel::Outer, axis_point, g.rings[0].points[3])
                .is_err()
        );
        assert!(
            g.drag_angle(RingLevel::Outer, DVec3::NAN, g.rings[0].points[3])
                .is_err()
        );
    }
}

#[test]
fn gimbal_rejects_bad_input() {
    let e = EulerAngles::from_degrees(10.0, 20.0, 30.0);
    assert!(
        gimbal(
            EulerOrder::Course,
            EulerAngles::new(f64::NAN, 0.0, 0.0),
            DVec3::ZERO,
            1.0,
            8,
            0.0
        )
        .is_err()
    );
    assert!(matches!(
        gimbal(EulerOrder::Course, e, DVec3::ZERO, 0.0, 8, 0.0),
        Err(ViewError::NotPositive { .. })
    ));
    assert!(gimbal(EulerOrder::Course, e, DVec3::INFINITY, 1.0, 8, 0.0).is_err());
    assert!(gimbal(EulerOrder::Course, e, DVec3::ZERO, 1.0, 8, -1.0).is_err());
    // Too few segments become a triangle, not a panic.
    let g = gimbal(EulerOrder::Course, e, DVec3::ZERO, 1.0, 0, 0.0).unwrap();
    assert_eq!(g.rings[0].points.len(), 3);
    // A drag step that is not finite changes nothing.
    assert_eq!(g.turned(RingLevel::Inner, f64::NAN), e);
}

#[test]
fn the_gimbal_holds_the_model_turned_by_its_rotation() {
    let model = Scene::starship().model;
    let vertices: Vec<DVec3> = model
        .vertices
        .iter()
        .map(|v| DVec3::from_array(v.position))
        .collect();
    let edges = [[0, 1], [0, 2], [0, 3], [1, 2], [2, 3], [3, 1], [0, 9]];
    let e = EulerAngles::from_degrees(120.0, 45.0, 30.0);
    let centre = DVec3::new(0.5, 0.0, -1.0);
    for order in EulerOrder::ALL {
        let g = gimbal(order, e, centre, 2.0, 16, 1e-6).unwrap();
        let body = g.body(&vertices, &edges, 0.8);
        assert_eq!(body.role, Role::BodyEdge(Body::Gimbal(order)));
        // Six edges; the one naming a missing vertex is skipped.
        assert_eq!(body.points.len(), 12);
        // The nose A = (0, 0, −2) is the farthest vertex (2): scaled to 0.8 and turned by the
        // order's matrix, which glam builds independently from its factors.
        let r = match order {
            EulerOrder::Course => {
                DMat3::from_rotation_y(e.yaw)
                    * DMat3::from_rotation_x(e.pitch)
                    * DMat3::from_rotation_z(e.roll)
            }
            EulerOrder::GlmVec3 => {
                DMat3::from_rotation_z(e.roll)
                    * DMat3::from_rotation_y(e.yaw)
                    * DMat3::from_rotation_x(e.pitch)
            }
        };
        assert!(close3(
            body.points[0],
            centre + r * DVec3::new(0.0, 0.0, -0.8),
            1e-12
        ));
        for p in &body.points {
            assert!((*p - centre).length() <= 0.8 + 1e-12);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// World versus local motion

#[test]
fn one_world_step_and_one_local_step_from_the_slides_start() {
    let mut pair = MotionPair::slides();
    // Δq = cos 3° + sin 3° j = 0.9986 + 0.0523j, as the slide prints it.
    assert!((pair.delta.a - 0.9986).abs() < 5e-5 && (pair.delta.c - 0.0523).abs() < 5e-5);
    pair.step().unwrap();
    // World: Δq about y in front of qy(120°)·qx(45°) adds to the yaw: qy(126°)·qx(45°)
    // = 0.4194 + 0.1737i + 0.8232j − 0.3410k.
    let world = DQuat::from_rotation_y(deg(126.0)) * DQuat::from_rotation_x(deg(45.0));
    assert!(pair.world.rotation_distance(Quaternion::from_dquat(world)) < 1e-12);
    let printed = [0.4194, 0.1737, 0.8232, -0.3410];
    for (got, want) in pair.world.to_array().iter().zip(printed) {
        assert!((got - want).abs() < 5e-5, "{got} vs {want}");
    }
    // Local: qy(120°)·qx(45°)·qy(6°) = 0.4194 + 0.2084i + 0.8232j − 0.3209k.
    let local = DQuat::from_rotation_y(deg(120.0))
        * DQuat::from_rotation_x(deg(45.0))
        * DQuat::from_rotation_y(deg(6.0));
    assert!(pair.local.rotation_distance(Quaternion::from_dquat(local)) < 1e-12);
    let printed = [0.4194, 0.2084, 0.8232, -0.3209];
    for (got, want) in pair.local.to_array().iter().zip(printed) {
        assert!((got - want).abs() < 5e-5, "{got} vs {want}");
    }
    // The world copy's Euler angles: yaw 126°, pitch 45°, roll 0°.
    let [world_state, local_state] = pair.states();
    let e = world_state.euler.unwrap().primary();
    assert!(
        (e.yaw - deg(126.0)).abs() < 1e-9
            && (e.pitch - deg(45.0)).abs() < 1e-9
            && e.roll.abs() < 1e-9
    );
    // The local copy's angles rebuild its matrix.
    let e = local_state.euler.unwrap().primary();
    assert!(mat3_close(e.to_mat3(), pair.local.to_mat3(), 1e-9));
}

#[test]
fn rotation_axes_world_fixed_local_carried() {
    let mut pair = MotionPair::slides();
    let local_axis = pair.local_axis();
    assert!(close3(local_axis, pair.start.rotate(DVec3::Y), 1e-15));
    for _ in 0..5 {
        pair.step().unwrap();
        assert_eq!(pair.world_axis(), DVec3::Y);
        // A local step about the body's own y does not move that axis.
        assert!(close3(pair.local_axis(), local_axis, 1e-12));
    }
    assert_eq!(pair.steps, 5);
    // 60 steps of 6° are a full turn: both copies are back (as q or −q).
    let mut pair = MotionPair::slides();
    for _ in 0..60 {
        pair.step().unwrap();
    }
    assert!(pair.world.rotation_distance(pair.start) < 1e-12);
    assert!(pair.local.rotation_distance(pair.start) < 1e-12);
    pair.reset();
    assert_eq!(
        (pair.world, pair.local, pair.steps),
        (pair.start, pair.start, 0)
    );
}

#[test]
fn the_motion_figure_shows_both_copies_with_their_axis_arrows() {
    let mut pair = MotionPair::new(
        EulerAngles::from_degrees(120.0, 45.0, 0.0).to_quaternion(),
        DVec3::new(0.0, 2.0, 0.0),
        deg(6.0),
    )
    .unwrap();
    pair.step().unwrap();
    let model = Scene::starship().model;
    let vertices: Vec<DVec3> = model
        .vertices
        .iter()
        .map(|v| DVec3::from_array(v.position))
        .collect();
    let edges = [[0, 1], [0, 2], [0, 3], [1, 2], [2, 3], [3, 1]];
    let f = pair.figure(&vertices, &edges, 6.0, 1.0);
    for (body, centre, axis) in [
        (
            Body::WorldStepped,
            DVec3::new(-3.0, 0.0, 0.0),
            pair.world_axis(),
        ),
        (
            Body::LocalStepped,
            DVec3::new(3.0, 0.0, 0.0),
            pair.local_axis(),
        ),
    ] {
        let shaft = f.find(Role::RotationAxis(body), Kind::Lines).unwrap();
        let dir = (shaft.points[1] - shaft.points[0]).normalize();
        assert!(close3(dir, axis, 1e-12), "{body:?}");
        assert!(close3(
            (shaft.points[0] + shaft.points[1]) / 2.0 - centre,
            DVec3::ZERO,
            0.3
        ));
        assert!(
            f.find(Role::RotationAxis(body), Kind::Triangles).is_some(),
            "arrow head"
        );
        let x = f.find(Role::BodyAxis(body, Axis::X), Kind::Lines).unwrap();
        let q = if body == Body::WorldStepped {
            pair.world
        } else {
            pair.local
        };
        assert!(close3(x.points[1] - x.points[0], q.rotate(DVec3::X), 1e-12));
        let model = f.find(Role::BodyEdge(body), Kind::Lines).unwrap();
        assert_eq!(model.points.len(), 12);
        // The nose A (0, 0, −2), scaled to size 1, turned by q, around the centre.
        assert!(close3(
            model.points[0],
            centre + q.rotate(DVec3::new(0.0, 0.0, -1.0)),
            1e-12
        ));
    }
    assert!(matches!(
        MotionPair::new(Quaternion::IDENTITY, DVec3::ZERO, 1.0),
        Err(ViewError::Math(_))
    ));
    assert!(MotionPair::new(Quaternion::ZERO, DVec3::Y, 1.0).is_err());
    assert!(MotionPair::new(Quaternion::IDENTITY, DVec3::Y, f64::NAN).is_err());
}

// ---------------------------------------------------------------------------------------------
// Quaternions in 3D

#[test]
fn the_arc_runs_from_v_to_its_image() {
    let q = Quaternion::from_axis_angle(DVec3::new(1.0, 2.0, 2.0), deg(100.0)).unwrap();
    let v = DVec3::new(0.5, -1.0, 2.0);
    let pic = axis_angle(q, v, 32).unwrap();
    assert!((pic.angle - deg(100.0)).abs() < 1e-12);
    let n = DVec3::new(1.0, 2.0, 2.0) / 3.0;
    assert!(close3(pic.axis.unwrap(), n, 1e-15));
    assert_eq!(pic.arc.len(), 33);
    assert!(close3(pic.arc[0], v, 1e-12));
    let image = q.to_mat3() * v;
    assert!(close3(*pic.arc.last().unwrap(), image, 1e-12));
    assert!(close3(pic.image, image, 1e-12));
    // Every arc point is as far from the centre as v, in the plane through the centre ⊥ n.
    let r = (v - pic.centre).length();
    for p in &pic.arc {
        assert!(((*p - pic.centre).length() - r).abs() < 1e-12);
        assert!((*p - pic.centre).dot(n).abs() < 1e-12);
    }
    // −q: the same image, the other way round (angle 2π − θ about −n).
    let neg = axis_angle(-q, v, 32).unwrap();
    assert!((neg.angle - deg(260.0)).abs() < 1e-12);
    assert!(close3(*neg.arc.last().unwrap(), image, 1e-12));
    // The figure has the axis arrow, both vectors, the arc and its spokes.
    let f = pic.figure(2.0);
    for role in [Role::QuaternionAxis, Role::Vector, Role::RotatedVector] {
        assert!(f.find(role, Kind::Lines).is_some() && f.find(role, Kind::Triangles).is_some());
    }
    let arc = f.find(Role::RotationArc, Kind::Lines).unwrap();
    assert_eq!(arc.points.len(), 64);
}

#[test]
fn the_identity_has_no_axis_and_zero_has_no_picture() {
    let pic = axis_angle(Quaternion::IDENTITY, DVec3::X, 8).unwrap();
    assert!(pic.axis.is_none() && pic.angle == 0.0);
    assert!(pic.arc.iter().all(|p| *p == DVec3::X));
    assert!(
        pic.figure(1.0)
            .find(Role::QuaternionAxis, Kind::Lines)
            .is_none()
    );
    assert!(matches!(
        axis_angle(Quaternion::ZERO, DVec3::X, 8),
        Err(ViewError::Math(_))
    ));
    assert!(axis_angle(Quaternion::IDENTITY, DVec3::NAN, 8).is_err());
    // A non-unit q is normalized first.
    let q = Quaternion::new(2.0, 0.0, 0.0, 2.0);
    let pic = axis_angle(q, DVec3::X, 4).unwrap();
    assert!(close3(pic.image, DVec3::Y, 1e-12));
}

#[test]
fn slerp_stays_a_rotation_and_the_matrix_lerp_does_not() {
    let from = Quaternion::from_axis_angle(DVec3::new(1.0, 0.3, -0.2), deg(20.0)).unwrap();
    let to = Quaternion::from_axis_angle(DVec3::new(-0.4, 1.0, 0.5), deg(150.0)).unwrap();
    let interp = Interpolation::new(from, to).unwrap();
    for k in 0..=20 {
        let t = f64::from(k) / 20.0;
        let b = interp.at(t).unwrap();
        assert!((b.slerp.norm() - 1.0).abs() < 1e-12);
        assert!((b.slerp_matrix.determinant() - 1.0).abs() < 1e-12);
        // glam's slerp as the reference.
        let reference = from.to_dquat().slerp(to.to_dquat(), t);
        assert!(
            b.slerp.rotation_distance(Quaternion::from_dquat(reference)) < 1e-9,
            "t = {t}"
        );
        assert!(b.lerp_determinant <= 1.0 + 1e-12);
    }
    assert!(interp.at(0.0).unwrap().slerp.rotation_distance(from) < 1e-15);
    assert!(interp.at(1.0).unwrap().slerp.rotation_distance(to) < 1e-12);
    let mid = interp.at(0.5).unwrap();
    // 130° apart: halfway, the lerped frame has shrunk.
    assert!(mid.lerp_determinant < 0.5, "{}", mid.lerp_determinant);
    assert!(mid.lerp_axis_lengths.iter().all(|l| *l < 1.0 - 1e-3));
}

#[test]
fn halfway_between_frames_180_degrees_apart_the_lerp_collapses() {
    let half_turn = Quaternion::from_axis_angle(DVec3::Z, deg(180.0)).unwrap();
    let interp = Interpolation::new(Quaternion::IDENTITY, half_turn).unwrap();
    let b = interp.at(0.5).unwrap();
    // (I + diag(−1, −1, 1)) / 2 = diag(0, 0, 1).
    assert!(b.lerp_determinant.abs() < 1e-15);
    assert!(b.lerp_axis_lengths[0] < 1e-15 && b.lerp_axis_lengths[1] < 1e-15);
    assert!((b.lerp_axis_lengths[2] - 1.0).abs() < 1e-15);
    // Slerp is 90° about z there.
    let quarter = Quaternion::from_axis_angle(DVec3::Z, deg(90.0)).unwrap();
    assert!(b.slerp.rotation_distance(quarter) < 1e-12);
    // A quarter turn: (I + Rz(90°)) / 2 has det 1/2 and columns of length √½ at 45°.
    let interp = Interpolation::new(Quaternion::IDENTITY, quarter).unwrap();
    let b = interp.at(0.5).unwrap();
    assert!((b.lerp_determinant - 0.5).abs() < 1e-15);
    assert!((b.lerp_axis_lengths[0] - 0.5f64.sqrt()).abs() < 1e-15);
    assert!(
        b.lerp_skew.abs() < 1e-15,
        "still perpendicular, only shorter"
    );
    assert!(mat3_close(
        matrix_lerp(DMat3::IDENTITY, DMat3::from_rotation_z(deg(90.0)), 0.5),
        b.lerp_matrix,
        1e-15
    ));
}

#[test]
fn slerp_takes_the_short_way_and_rejects_bad_input() {
    let a = Quaternion::from_axis_angle(DVec3::Y, deg(10.0)).unwrap();
    let b = Quaternion::from_axis_angle(DVec3::Y, deg(50.0)).unwrap();
    let mid = slerp(a, -b, 0.5).unwrap();
    let expected = Quaternion::from_axis_angle(DVec3::Y, deg(30.0)).unwrap();
    assert!(mid.rotation_distance(expected) < 1e-12);
    assert!(slerp(a, a, 0.3).unwrap().rotation_distance(a) < 1e-15);
    assert!(slerp(a, b, f64::NAN).is_err());
    assert!(slerp(Quaternion::ZERO, b, 0.5).is_err());
    assert!(Interpolation::new(a, Quaternion::new(f64::NAN, 0.0, 0.0, 0.0)).is_err());
}

#[test]
fn the_interpolation_figure_draws_frames_and_paths() {
    let quarter = Quaternion::from_axis_angle(DVec3::Z, deg(90.0)).unwrap();
    let interp = Interpolation::new(Quaternion::IDENTITY, quarter).unwrap();
    let f = interp.figure(0.5, 2.0, 10).unwrap();
    // The lerp path of the x axis tip is the straight chord from (2, 0, 0) to (0, 2, 0).
    let path = f
        .find(Role::AxisPath(Body::MatrixLerp, Axis::X), Kind::Lines)
        .unwrap();
    assert_eq!(path.points.len(), 20);
    for p in &path.points {
        assert!((p.x + p.y - 2.0).abs() < 1e-12 && p.z == 0.0);
    }
    // The slerp path stays on the sphere of radius 2.
    let path = f
        .find(Role::AxisPath(Body::Slerp, Axis::X), Kind::Lines)
        .unwrap();
    assert!(path.points.iter().all(|p| (p.length() - 2.0).abs() < 1e-12));
    let lerp_x = f
        .find(Role::BodyAxis(Body::MatrixLerp, Axis::X), Kind::Lines)
        .unwrap();
    assert!(close3(lerp_x.points[1], DVec3::new(1.0, 1.0, 0.0), 1e-12));
    // The ends are named at the tips of their x axes: (2, 0, 0) and Rz(90°)·(2, 0, 0).
    let label = |text: &str| f.labels.iter().find(|l| l.text == text).unwrap().at;
    assert!(close3(label("t = 0"), DVec3::new(2.0, 0.0, 0.0), 1e-12));
    assert!(close3(label("t = 1"), DVec3::new(0.0, 2.0, 0.0), 1e-12));
    assert!(interp.figure(f64::INFINITY, 1.0, 4).is_err());
}

#[test]
fn the_box_a_frame_spans_has_the_determinant_as_its_volume() {
    // A cube for a rotation: every corner at ±half along each column.
    let r = DMat3::from_rotation_z(deg(30.0));
    let cols = [r.x_axis, r.y_axis, r.z_axis];
    let centre = DVec3::new(1.0, 2.0, 3.0);
    let b = spanned_box(Role::Grid, centre, cols, 0.5);
    assert_eq!(b.points.len(), 24);
    for p in &b.points {
        let local = r.transpose() * (*p - centre);
        assert!(local.abs().abs_diff_eq(DVec3::splat(0.5), 1e-12), "{local}");
    }
    // Every edge is parallel to one column and 2·half long.
    for [a, c] in b.segments() {
        let d = c - a;
        assert!((d.length() - 1.0).abs() < 1e-12);
        assert!(cols.iter().any(|col| d.cross(*col).length() < 1e-12));
    }
    // Halfway between the identity and a quarter turn about z: det 1/2, so the box from corner
    // (−,−,−) spans edges 2·half·cᵢ whose triple product is (2·half)³ · 1/2.
    let quarter = Quaternion::from_axis_angle(DVec3::Z, deg(90.0)).unwrap();
    let blend = Interpolation::new(Quaternion::IDENTITY, quarter)
        .unwrap()
        .at(0.5)
        .unwrap();
    let [slerp_box, lerp_box] = blend.boxes(0.75);
    assert_eq!(slerp_box.role, Role::BodyEdge(Body::Slerp));
    assert_eq!(lerp_box.role, Role::BodyEdge(Body::MatrixLerp));
    let edges_from_first = |p: &Primitive| -> [DVec3; 3] {
        // The first corner's three edges come first.
        [
            p.points[1] - p.points[0],
            p.points[3] - p.points[2],
            p.points[5] - p.points[4],
        ]
    };
    for (prim, det) in [(&lerp_box, 0.5), (&slerp_box, 1.0)] {
        let [a, b, c] = edges_from_first(prim);
        assert!(close3(prim.points[0], prim.points[2], 0.0));
        let volume = a.dot(b.cross(c));
        assert!((volume - 1.5f64.powi(3) * det).abs() < 1e-12, "{volume}");
    }
    // The lerped x column is (1/2, 1/2, 0): the box's first edge is 1.5 times it.
    assert!(close3(
        lerp_box.points[1] - lerp_box.points[0],
        DVec3::new(0.75, 0.75, 0.0),
        1e-12
    ));
}

#[test]
fn world_axes_run_from_the_origin_given_and_are_named() {
    let origin = DVec3::new(-1.0, 0.5, 2.0);
    let f = world_axes(origin, 1.5);
    for axis in Axis::ALL {
        let line = f.find(Role::WorldAxis(axis), Kind::Lines).unwrap();
        assert_eq!(line.points, vec![origin, origin + axis.unit() * 1.5]);
        let label = f
            .labels
            .iter()
            .find(|l| l.role == Role::WorldAxis(axis))
            .unwrap();
        assert_eq!(label.text, axis.name());
        assert_eq!(label.at, origin + axis.unit() * 1.5);
    }
}

#[test]
fn arrows_and_loops() {
    let a = arrow(Role::Vector, DVec3::ZERO, DVec3::new(0.0, 0.0, 2.0), 0.5);
    assert_eq!(a.len(), 2);
    assert_eq!(a[0].points, vec![DVec3::ZERO, DVec3::new(0.0, 0.0, 1.5)]);
    assert!(
        a[1].points
            .iter()
            .all(|p| p.z >= 1.5 - 1e-12 && p.z <= 2.0 + 1e-12)
    );
    assert!(a[1].points.len().is_multiple_of(3));
    assert!(arrow(Role::Vector, DVec3::ONE, DVec3::ONE, 0.5).is_empty());
    assert!(arrow(Role::Vector, DVec3::ZERO, DVec3::NAN, 0.5).is_empty());
    let l = Primitive::closed_loop(Role::Grid, &[DVec3::X, DVec3::Y, DVec3::Z]);
    assert_eq!(
        l.points,
        vec![DVec3::X, DVec3::Y, DVec3::Y, DVec3::Z, DVec3::Z, DVec3::X]
    );
    assert_eq!(Bounds::of([DVec3::NAN]), None);
}

// ---------------------------------------------------------------------------------------------
// The camera image

#[test]
fn the_camera_image_is_the_model_through_the_gpu_matrix() {
    let t = starship();
    let img = camera_image(&t);
    assert_eq!(img.clip_from_object, t.gpu.clip_from_object);
    let edges = img.figure.find(Role::ShipEdge, Kind::Lines).unwrap();
    assert_eq!(edges.points.len(), 12);
    assert_eq!(edges.points[0], t.vertices()[t.edges[0][0]].object);
    // Through the matrix, every vertex reaches the pixel the table prints, mapped onto an image
    // of any size: Step V's centres on integers 0 … S − 1, the rasterizer's on [0, W].
    for size in [[960u32, 540u32], [480, 270], [1920, 1080]] {
        for v in &t.vertices() {
            let gpu = project_to_pixels(img.clip_from_object, v.object, size)
                .unwrap()
                .px;
            let table = image_from_step_v(
                v.pixel.unwrap(),
                t.screen,
                [f64::from(size[0]), f64::from(size[1])],
            );
            assert!(
                (gpu - table).length() < 1e-9,
                "{} {size:?}: {gpu} vs {table}",
                v.name
            );
        }
    }
    // The ends of Step V's range map onto the image's edges.
    let s = t.screen;
    let corner = DVec2::new(f64::from(s.width - 1), f64::from(s.height - 1));
    assert_eq!(
        image_from_step_v(corner, s, [960.0, 540.0]),
        DVec2::new(960.0, 540.0)
    );
}

#[test]
fn fit_to_points_is_tighter_than_fit_to_their_box() {
    // The octahedron's six corners: a sphere of radius 1 holds them, the box's corners lie √3 out.
    let points = [
        DVec3::X,
        -DVec3::X,
        DVec3::Y,
        -DVec3::Y,
        DVec3::Z,
        -DVec3::Z,
    ];
    let cam = OrbitCamera::default();
    let loose = cam.fitted(Bounds::of(points).unwrap(), 1.0);
    let tight = cam.fitted_to(points, 1.0);
    assert!((loose.distance / tight.distance - 3f64.sqrt()).abs() < 1e-12);
    for p in points {
        let s = tight.project(p, [100, 100]).unwrap();
        assert!(s.px.x >= 0.0 && s.px.x <= 100.0 && s.px.y >= 0.0 && s.px.y <= 100.0);
    }
    assert_eq!(cam.fitted_to([DVec3::NAN], 1.0), cam);
}
