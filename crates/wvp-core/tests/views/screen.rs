//! Projection to pixels as wgpu rasterizes, rays through pixels, near-plane clipping, picking.

use glam::{DMat4, DVec2, DVec3, DVec4};
use wvp_core::views::observer::observer;
use wvp_core::views::orbit::OrbitCamera;
use wvp_core::views::screen::{pick, pixel_ray, project_to_pixels, segment_to_pixels};
use wvp_core::views::{Kind, Primitive, Role, ViewError};

use super::{near, starship};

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
