//! The observer's orbit camera: angles, pitch and zoom limits, fitting boxes, spheres and points,
//! zoom towards the pointer.

use glam::{DVec2, DVec3};
use wvp_core::views::observer::observer;
use wvp_core::views::orbit::{MAX_ZOOM_IN, MAX_ZOOM_OUT, OrbitCamera, PITCH_LIMIT};
use wvp_core::views::{Bounds, ViewError};

use super::{close3, deg, near, starship};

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

/// The point under pixel `px` on the plane through the look point facing the eye.
fn under(cam: &OrbitCamera, px: DVec2, size: [u32; 2]) -> DVec3 {
    let normal = cam.eye() - cam.look();
    cam.ray(px, size)
        .unwrap()
        .hit_plane(cam.look(), normal)
        .unwrap()
}

fn cameras() -> Vec<OrbitCamera> {
    let mut out = Vec::new();
    for (yaw, pitch) in [(35.0, 25.0), (0.0, 0.0), (-120.0, -60.0), (200.0, 89.0)] {
        for pan in [DVec2::ZERO, DVec2::new(0.7, -1.3)] {
            out.push(OrbitCamera {
                target: DVec3::new(1.0, -2.0, 0.5),
                yaw: deg(yaw),
                pitch: deg(pitch),
                distance: 6.0,
                pan,
                ..OrbitCamera::default()
            });
        }
    }
    out
}

#[test]
fn zoom_towards_the_pointer_keeps_the_point_under_it() {
    for size in [[800u32, 600u32], [300, 900], [1600, 400]] {
        let (w, h) = (f64::from(size[0]), f64::from(size[1]));
        for cam in cameras() {
            // A corner, an edge, a point off-centre both ways.
            for px in [
                DVec2::new(0.05 * w, 0.1 * h),
                DVec2::new(w, 0.5 * h),
                DVec2::new(0.8 * w, 0.7 * h),
            ] {
                for factor in [0.5, 0.8, 1.25, 3.0] {
                    let p = under(&cam, px, size);
                    let before = cam.project(p, size).unwrap().px;
                    assert!((before - px).length() < 1e-6, "{before} {px}");
                    let mut towards = cam;
                    towards.zoom_at(factor, px, DVec2::new(w, h));
                    assert!(near(towards.distance, cam.distance * factor));
                    let after = towards.project(p, size).unwrap().px;
                    assert!(
                        (after - px).length() < 1e-6,
                        "{size:?} {px} ×{factor}: the point moved to {after}"
                    );
                    // The plain zoom, towards the centre, moves it along the ray from the centre.
                    let mut plain = cam;
                    plain.zoom(factor);
                    let centre = DVec2::new(w, h) / 2.0;
                    let moved = plain.project(p, size).unwrap().px;
                    let expected = centre + (px - centre) / factor;
                    assert!(
                        (moved - expected).length() < 1e-6,
                        "{moved} against {expected}"
                    );
                }
            }
        }
    }
}

#[test]
fn zoom_towards_the_centre_is_the_plain_zoom() {
    for cam in cameras() {
        for factor in [0.3, 1.7] {
            let mut plain = cam;
            plain.zoom(factor);
            let mut towards = cam;
            towards.zoom_towards(factor, DVec2::ZERO, 1.5);
            assert_eq!(towards, plain);
            let mut at = cam;
            at.zoom_at(factor, DVec2::new(400.0, 300.0), DVec2::new(800.0, 600.0));
            assert_eq!(at, plain);
        }
    }
}

#[test]
fn zoom_towards_keeps_the_limits_and_ignores_what_is_not_finite() {
    let size = [800u32, 600u32];
    let px = DVec2::new(20.0, 30.0);
    let wh = DVec2::new(800.0, 600.0);
    let cam = OrbitCamera::default().framing(DVec3::ONE, 10.0);
    let mut cam_in = cam;
    let p = under(&cam, px, size);
    cam_in.zoom_at(1e-9, px, wh);
    assert!(near(cam_in.distance, 10.0 / MAX_ZOOM_IN));
    // Only as far as the limit went: the point is still under the pointer.
    assert!((cam_in.project(p, size).unwrap().px - px).length() < 1e-6);
    // At the limit, a further step changes nothing: no pan without a zoom.
    let mut again = cam_in;
    again.zoom_at(0.5, px, wh);
    assert_eq!(again, cam_in);
    let mut out = cam;
    out.zoom_at(1e9, px, wh);
    assert!(near(out.distance, 10.0 * MAX_ZOOM_OUT));
    assert!((out.project(p, size).unwrap().px - px).length() < 1e-6);
    // A bad factor does nothing at all.
    for bad in [0.0, -2.0, f64::NAN, f64::INFINITY] {
        let mut c = cam;
        c.zoom_towards(bad, DVec2::new(0.5, 0.5), 1.5);
        assert_eq!(c, cam, "factor {bad}");
    }
    // A bad point or aspect zooms towards the centre.
    let mut plain = cam;
    plain.zoom(0.5);
    for (ndc, aspect) in [
        (DVec2::new(f64::NAN, 0.5), 1.5),
        (DVec2::new(0.5, f64::INFINITY), 1.5),
        (DVec2::new(0.5, 0.5), 0.0),
        (DVec2::new(0.5, 0.5), f64::NAN),
    ] {
        let mut c = cam;
        c.zoom_towards(0.5, ndc, aspect);
        assert_eq!(c, plain, "{ndc} {aspect}");
    }
    let mut c = cam;
    c.zoom_at(0.5, px, DVec2::ZERO);
    assert_eq!(c, plain, "an empty viewport");
}

#[test]
fn the_pan_shifts_the_look_point_in_the_plane_facing_the_eye() {
    let cam = OrbitCamera {
        pan: DVec2::new(2.0, -1.0),
        ..OrbitCamera::default()
    };
    let (right, up) = cam.right_up();
    assert!(close3(cam.look(), 2.0 * right - up, 1e-12));
    assert!(right.dot(up).abs() < 1e-12 && near(right.length(), 1.0) && near(up.length(), 1.0));
    assert!((cam.eye() - cam.look()).dot(right).abs() < 1e-12);
    assert!(((cam.eye() - cam.look()).length() - cam.distance).abs() < 1e-12);
    // The look point at the centre of the picture, the target off it: left of and above it.
    let size = [800u32, 600u32];
    let look = cam.project(cam.look(), size).unwrap().px;
    assert!((look - DVec2::new(400.0, 300.0)).length() < 1e-9, "{look}");
    let target = cam.project(cam.target, size).unwrap().px;
    assert!(target.x < 390.0 && target.y < 290.0, "{target}");
    // Orbiting keeps the target where it is on screen.
    let mut turned = cam;
    turned.orbit(0.4, -0.2);
    let again = turned.project(turned.target, size).unwrap().px;
    assert!((again - target).length() < 1e-9, "{target} → {again}");
    // A non-finite pan gives no matrix.
    let nan = OrbitCamera {
        pan: DVec2::new(f64::NAN, 0.0),
        ..OrbitCamera::default()
    };
    assert!(matches!(
        nan.view_from_world(),
        Err(ViewError::NonFinite { .. })
    ));
    // Fitting clears the pan.
    assert_eq!(cam.fitted_sphere(DVec3::ZERO, 1.0, 1.0).pan, DVec2::ZERO);
}

#[test]
fn a_zoom_relative_to_a_framing_is_the_same_at_any_scale() {
    // What a view stores (zoom and pan relative to its framing) comes out the same whether it
    // is computed on the real framing or on one of distance 1, as the app does.
    let px = DVec2::new(100.0, 450.0);
    let wh = DVec2::new(640.0, 480.0);
    let real = OrbitCamera::default().fitted_sphere(DVec3::new(3.0, 1.0, -2.0), 2.5, 640.0 / 480.0);
    let unit = OrbitCamera::default().framing(DVec3::ZERO, 1.0);
    let (zoom, pan) = (2.0, DVec2::new(0.1, -0.05));
    let mut a = real.framed(zoom, pan);
    let mut b = unit.framed(zoom, pan);
    let (za, pa) = a.relative_to(&real);
    assert!((za - zoom).abs() < 1e-12 && (pa - pan).length() < 1e-12);
    a.zoom_at(0.6, px, wh);
    b.zoom_at(0.6, px, wh);
    let (za, pa) = a.relative_to(&real);
    let (zb, pb) = b.relative_to(&unit);
    assert!(
        (za - zb).abs() < 1e-9 && (za - zoom / 0.6).abs() < 1e-9,
        "{za} {zb}"
    );
    assert!((pa - pb).length() < 1e-12, "{pa} {pb}");
    // The zoom limits of a framing: fifty times closer, twenty times farther.
    assert!(near(
        real.framed(1e6, DVec2::ZERO).distance,
        real.distance / MAX_ZOOM_IN
    ));
    assert!(near(
        real.framed(1e-6, DVec2::ZERO).distance,
        real.distance * MAX_ZOOM_OUT
    ));
    // A bad zoom or pan is left out.
    assert_eq!(real.framed(f64::NAN, DVec2::NAN), real);
}
