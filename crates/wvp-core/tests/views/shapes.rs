//! Shapes several views draw: grid steps, world axes, arrows and loops, bounds.

use glam::DVec3;
use wvp_core::views::{Axis, Bounds, Kind, Primitive, Role, arrow, nice_step, world_axes};

use super::near;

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
