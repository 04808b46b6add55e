//! The journey through the spaces: stops at the traced stages, the divide, clipping before it.

use glam::{DVec3, DVec4};
use wvp_core::pipeline::Plane;
use wvp_core::projection::DepthRange;
use wvp_core::scene::{Rotation, View};
use wvp_core::views::morph::{Journey, PipelineSpace, clip_polygon, clip_segment};
use wvp_core::views::observer::{ndc_cube, observer};
use wvp_core::views::{Axis, Figure, FrustumEdges, Kind, Primitive, Role, ViewError};
use wvp_core::{Scene, Trace, trace};

use super::{close3, parallel_scene, starship};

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
