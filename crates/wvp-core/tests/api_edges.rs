//! Edges of the core's API found by randomized inputs (issue 18): each conversion returns what
//! the other constructor accepts, and each error says what is really wrong.

use glam::DVec3;
use wvp_core::MathError;
use wvp_core::camera::look_at;
use wvp_core::projection::{DepthRange, parallel, perspective, perspective_deg};
use wvp_core::scene::{Projection, View};
use wvp_core::{Quaternion, glm};

use crate::rng::Rng;

/// Magnitudes spread log-uniformly over f64's range, from the tests' one seeded generator.
struct Walk(Rng);

impl Walk {
    fn next(&mut self) -> u64 {
        self.0.next_u64()
    }

    fn new(seed: u64) -> Self {
        Self(Rng::new(seed))
    }

    /// 10^e for e uniform in [lo, hi], times a mantissa in [1, 10).
    fn magnitude(&mut self, lo: i32, hi: i32) -> f64 {
        let span = usize::try_from(hi - lo + 1).unwrap_or(1);
        let e = lo + i32::try_from(self.0.below(span)).unwrap_or(0);
        self.0.range(1.0, 10.0) * 10f64.powi(e)
    }
}

#[test]
fn look_at_of_a_look_in_direction_is_accepted_by_look_at() {
    let mut w = Walk::new(0x1234_5678_9abc_def1);
    for _ in 0..2000 {
        let mut p = || {
            let v = w.magnitude(-300, 300);
            if w.next().is_multiple_of(2) { v } else { -v }
        };
        let position = [p(), p(), p()];
        let view = View::LookInDirection {
            position,
            yaw_deg: (w.next() % 360) as f64,
            pitch_deg: (w.next() % 180) as f64 - 90.0,
            roll_deg: (w.next() % 360) as f64,
        };
        let Ok(View::LookAt { eye, target, up }) = view.as_look_at() else {
            continue;
        };
        let r = look_at(
            DVec3::from_array(eye),
            DVec3::from_array(target),
            DVec3::from_array(up),
        );
        assert!(
            !matches!(
                r,
                Err(MathError::EyeEqualsTarget | MathError::UpParallelToView)
            ),
            "{view:?}: {r:?}"
        );
    }
    // Before: 1e300 + 1 = 1e300, so the target was the eye.
    let far = View::LookInDirection {
        position: [1e300, 0.0, 0.0],
        yaw_deg: 0.0,
        pitch_deg: 0.0,
        roll_deg: 0.0,
    };
    let Ok(View::LookAt { eye, target, up }) = far.as_look_at() else {
        panic!("{far:?}");
    };
    assert!((DVec3::from(eye) - DVec3::from(target)).length() > 1e280);
    assert!(look_at(eye.into(), target.into(), up.into()).is_ok());
    // Before: NaN and ∞ came back as a look-at.
    for bad in [f64::NAN, f64::INFINITY] {
        let v = View::LookInDirection {
            position: [0.0, bad, 0.0],
            yaw_deg: 0.0,
            pitch_deg: 0.0,
            roll_deg: 0.0,
        };
        assert!(
            matches!(v.as_look_at(), Err(MathError::NonFinite { .. })),
            "{:?}",
            v.as_look_at()
        );
    }
}

#[test]
fn projections_convert_into_what_the_other_constructor_accepts() {
    let mut w = Walk::new(0x0dd_ba11_cafe_f00d);
    let depth = DepthRange::NegativeOneToOne;
    let mut checked = 0;
    for _ in 0..4000 {
        let aspect = w.magnitude(-300, 300);
        let near = w.magnitude(-300, 300);
        let far = near + w.magnitude(-300, 300);
        let h = w.magnitude(-300, 300);
        let fov = (w.next() % 1000) as f64 * 0.18 + w.magnitude(-320, -1).min(0.17);
        // The depth row depends on near and far only, and overflows for a perspective where it
        // does not for a parallel projection (near ≈ far ≈ 1e296): no conversion can help that.
        let perspective_depth = perspective_deg(90.0, 1.0, near, far, depth).is_ok();
        let parallel_depth = parallel(1.0, 1.0, near, far, depth).is_ok();
        if perspective_depth && parallel(h, aspect, near, far, depth).is_ok() {
            checked += 1;
            let p = Projection::Parallel {
                half_height: h,
                aspect,
                near,
                far,
            }
            .as_perspective();
            let Projection::Perspective { fov_y_deg, .. } = p else {
                panic!()
            };
            assert!(
                perspective(fov_y_deg.to_radians(), aspect, near, far, depth).is_ok(),
                "{h:e} {aspect:e} {near:e} {far:e} → {fov_y_deg:e}"
            );
            assert!(perspective_deg(fov_y_deg, aspect, near, far, depth).is_ok());
        }
        if parallel_depth && perspective_deg(fov, aspect, near, far, depth).is_ok() {
            checked += 1;
            let p = Projection::Perspective {
                fov_y_deg: fov,
                aspect,
                near,
                far,
            }
            .as_parallel();
            let Projection::Parallel { half_height, .. } = p else {
                panic!()
            };
            assert!(
                parallel(half_height, aspect, near, far, depth).is_ok(),
                "{fov:e} {aspect:e} {near:e} {far:e} → {half_height:e}"
            );
        }
    }
    assert!(checked > 2000, "{checked}");
    // Before: 180°, which the perspective rejects.
    let p = Projection::Parallel {
        half_height: 1e200,
        aspect: 1.0,
        near: 1e-200,
        far: 1.0,
    }
    .as_perspective();
    let Projection::Perspective { fov_y_deg, .. } = p else {
        panic!()
    };
    assert!(fov_y_deg < 180.0);
    assert!(perspective(fov_y_deg.to_radians(), 1.0, 1e-200, 1.0, depth).is_ok());
}

#[test]
fn a_tiny_field_of_view_is_in_range() {
    let depth = DepthRange::NegativeOneToOne;
    // Before: "must be strictly between 0° and 180° (got 0°)", as the radians round to 0.
    let e = perspective_deg(5e-324, 1.0, 0.5, 9.5, depth).unwrap_err();
    assert_eq!(e, MathError::Overflow { step: "M_P" });
    assert!(matches!(
        perspective_deg(1e-310, 1.0, 0.5, 9.5, depth),
        Err(MathError::Overflow { .. })
    ));
    // The largest angle below 180° rounds to π in radians; it is taken as the largest below.
    assert!(perspective_deg(180f64.next_down(), 1.0, 0.5, 9.5, depth).is_ok());
    for bad in [0.0, -1.0, 180.0, 200.0] {
        assert_eq!(
            perspective_deg(bad, 1.0, 0.5, 9.5, depth),
            Err(MathError::FovOutOfRange { fov_deg: bad })
        );
    }
    // The same matrix as the radians constructor for ordinary angles.
    assert_eq!(
        perspective_deg(90.0, 1.25, 0.5, 9.5, depth),
        perspective(90f64.to_radians(), 1.25, 0.5, 9.5, depth)
    );
}

#[test]
fn the_trace_takes_a_tiny_and_the_largest_field_of_view() {
    let with_fov = |fov: f64| {
        let mut scene = wvp_core::Scene::starship();
        if let Projection::Perspective { fov_y_deg, .. } = &mut scene.camera.projection {
            *fov_y_deg = fov;
        }
        wvp_core::trace(&scene)
    };
    // Before: rejected as out of range (the radians rounded to 0); now M_P overflows.
    match with_fov(5e-324) {
        Err(wvp_core::SceneError::Overflow { step, .. }) => assert_eq!(step, "M_P"),
        other => panic!("expected M_P to overflow, got {other:?}"),
    }
    assert!(with_fov(180f64.next_down()).is_ok());
}

#[test]
fn glm_rotate_about_an_overflowing_axis_is_an_error() {
    // Before: Ok(q · cos(angle/2)), GLM's result, which is not a unit quaternion.
    for axis in [DVec3::new(1e308, 0.0, 0.0), DVec3::splat(1e200)] {
        assert!(
            matches!(
                glm::rotate(Quaternion::IDENTITY, 1.0, axis),
                Err(MathError::Overflow { .. })
            ),
            "{axis}"
        );
    }
    let mut w = Walk::new(0xfeed_beef_0123_4567);
    for _ in 0..2000 {
        let axis = DVec3::new(
            w.magnitude(-320, 308),
            -w.magnitude(-320, 308),
            w.magnitude(-320, 308),
        );
        if let Ok(q) = glm::rotate(Quaternion::IDENTITY, 1.0, axis) {
            // GLM keeps an axis within 0.001 of unit length as it is.
            assert!((q.norm() - 1.0).abs() < 2e-3, "{axis}: {q:?}");
        }
    }
}

#[test]
fn the_inverse_of_a_quaternion_whose_norm_overflows() {
    // Before: Ok(0), as q* / ∞ / ∞ underflows.
    let q = Quaternion::new(-f64::MAX, f64::MAX, 0.0, 0.0);
    let inv = q.try_inverse().unwrap();
    let one = q * inv;
    assert!(
        (one.a - 1.0).abs() < 1e-12 && one.b.abs() < 1e-12,
        "{one:?}"
    );
    assert!((inv * q).a - 1.0 < 1e-12);
    let q = Quaternion::new(f64::MAX, f64::MAX, f64::MAX, f64::MAX);
    let one = q * q.try_inverse().unwrap();
    assert!((one.a - 1.0).abs() < 1e-12, "{one:?}");
}

#[test]
fn look_at_says_what_overflows() {
    // Before: "up is zero or parallel to the view direction" for an up whose length overflows.
    let up = DVec3::splat(f64::MAX);
    let f = look_at(DVec3::ZERO, DVec3::new(0.0, 0.0, -1.0), up).unwrap();
    assert!((f.u.length() - 1.0).abs() < 1e-12 && (f.v.length() - 1.0).abs() < 1e-12);
    assert!(f.v.dot(up / f64::MAX) > 0.5);
    // |eye − target| beyond f64: the view matrix's translation overflows, which is what it says.
    let eye = DVec3::new(f64::MAX, f64::MAX, 0.0);
    let e = look_at(eye, -eye, DVec3::Z).unwrap_err();
    assert!(matches!(e, MathError::Overflow { .. }), "{e}");
    // Up parallel to the view direction is still that.
    assert_eq!(
        look_at(DVec3::ZERO, DVec3::Y, DVec3::Y).unwrap_err(),
        MathError::UpParallelToView
    );
}
