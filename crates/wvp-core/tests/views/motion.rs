//! World- versus local-space motion: one step of each, the axes they turn about, the figure.

use glam::{DQuat, DVec3};
use wvp_core::views::motion::MotionPair;
use wvp_core::views::{Axis, Body, Kind, Role, ViewError};
use wvp_core::{EulerAngles, Quaternion, Scene};

use super::{close3, deg, mat3_close};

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
