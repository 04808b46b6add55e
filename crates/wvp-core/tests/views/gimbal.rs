//! Gimbal rings: the orders, the rings' axes, gimbal lock and the angle that survives it, drags.

use glam::{DMat3, DQuat, DVec3};
use wvp_core::views::gimbal::{RING_RADII, gimbal};
use wvp_core::views::{Body, EulerOrder, RingLevel, Role, ViewError};
use wvp_core::{EulerAngles, Scene, glm};

use super::{close3, deg, mat3_close, near};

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
    let mut r = crate::rng::Rng::new(7);
    let mut next = || r.range(-std::f64::consts::PI, std::f64::consts::PI);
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
