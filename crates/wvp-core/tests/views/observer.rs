//! The observer's scene: the view volume in both depth conventions, ship, camera and grid.

use glam::{DMat3, DMat4, DVec3};
use wvp_core::pipeline::Plane;
use wvp_core::projection::DepthRange;
use wvp_core::views::observer::{ViewVolume, ndc_cube, observer};
use wvp_core::views::{Axis, FrustumEdges, Kind, Role, VertexFlag, ViewError};
use wvp_core::{Scene, trace};

use super::{close3, deg, near, parallel_scene, starship, view_space_corners};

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
