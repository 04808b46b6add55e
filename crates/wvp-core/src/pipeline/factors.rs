//! The elementary matrices of Steps I, II and III, built from the scene's inputs and labelled.

use super::failure::{Failure, Step};
use super::keys::MatrixKey;
use super::matrices::{MatrixInfo, text};
use super::validate::{check_num, check_vec};
use crate::camera::{look_at, look_in_direction};
use crate::error::{MathError, SceneError};
use crate::euler::EulerAngles;
use crate::format::FORMULA;
use crate::projection::{DepthRange, parallel, perspective_deg};
use crate::quaternion::Quaternion;
use crate::scene::{Projection, Rotation, Scene, View};
use crate::transform::{rotation_x, rotation_y, rotation_z, scaling, translation};

fn deg(v: f64) -> String {
    format!("{}°", FORMULA.format(v))
}

fn vec_text(v: [f64; 3]) -> String {
    format!(
        "{}, {}, {}",
        FORMULA.format(v[0]),
        FORMULA.format(v[1]),
        FORMULA.format(v[2])
    )
}

/// Step I's factors, T, R and S, and the ship's orientation.
pub(super) fn world_matrices(
    scene: &Scene,
    labels: bool,
) -> Result<(Quaternion, Vec<MatrixInfo>), SceneError> {
    let pose = &scene.ship;
    let position_world = check_vec("ship.position", pose.position)?;
    let scale = check_vec("ship.scale", pose.scale)?;
    let t = MatrixInfo::new(
        MatrixKey::WorldTranslation,
        text(labels, || format!("T({})", vec_text(pose.position))),
        translation(position_world),
    );
    let sc = MatrixInfo::new(
        MatrixKey::WorldScale,
        text(labels, || format!("S({})", vec_text(pose.scale))),
        scaling(scale),
    );
    match pose.rotation {
        Rotation::Euler {
            yaw_deg,
            pitch_deg,
            roll_deg,
        } => {
            let y = check_num("ship.rotation.euler.yaw_deg", yaw_deg)?;
            let x = check_num("ship.rotation.euler.pitch_deg", pitch_deg)?;
            let z = check_num("ship.rotation.euler.roll_deg", roll_deg)?;
            let angles = EulerAngles::from_degrees(y, x, z);
            let ry = MatrixInfo::new(
                MatrixKey::WorldYaw,
                text(labels, || format!("Ry({})", deg(y))),
                rotation_y(angles.yaw),
            );
            let rx = MatrixInfo::new(
                MatrixKey::WorldPitch,
                text(labels, || format!("Rx({})", deg(x))),
                rotation_x(angles.pitch),
            );
            let rz = MatrixInfo::new(
                MatrixKey::WorldRoll,
                text(labels, || format!("Rz({})", deg(z))),
                rotation_z(angles.roll),
            );
            Ok((angles.to_quaternion(), vec![t, ry, rx, rz, sc]))
        }
        Rotation::Quaternion(q) => {
            let q = q
                .check_finite()
                .and_then(Quaternion::try_normalize)
                .map_err(|e| SceneError::invalid("ship.rotation.quaternion", e))?;
            let r = MatrixInfo::new(
                MatrixKey::WorldRotation,
                text(labels, || format!("R({q:.4})")),
                q.to_mat4(),
            );
            Ok((q, vec![t, r, sc]))
        }
    }
}

/// Step II's factors, from the camera's view alone.
pub(super) fn view_matrices(view: &View, labels: bool) -> Result<Vec<MatrixInfo>, Failure> {
    match *view {
        View::LookInDirection {
            position,
            yaw_deg,
            pitch_deg,
            roll_deg,
        } => {
            let c = check_vec("camera.view.look_in_direction.position", position)?;
            let a = check_num("camera.view.look_in_direction.yaw_deg", yaw_deg)?;
            let b = check_num("camera.view.look_in_direction.pitch_deg", pitch_deg)?;
            let r = check_num("camera.view.look_in_direction.roll_deg", roll_deg)?;
            let f = look_in_direction(c, a.to_radians(), b.to_radians(), r.to_radians()).map_err(
                |e| match e {
                    MathError::Overflow { .. } => Failure::Overflow(Step::ViewMatrix),
                    e => SceneError::invalid("camera.view.look_in_direction", e).into(),
                },
            )?;
            Ok(vec![
                MatrixInfo::new(
                    MatrixKey::ViewRoll,
                    text(labels, || format!("Rz(−ρ) = Rz({})", deg(-r))),
                    f.roll,
                ),
                MatrixInfo::new(
                    MatrixKey::ViewPitch,
                    text(labels, || format!("Rx(−β) = Rx({})", deg(-b))),
                    f.pitch,
                ),
                MatrixInfo::new(
                    MatrixKey::ViewYaw,
                    text(labels, || format!("Ry(−α) = Ry({})", deg(-a))),
                    f.yaw,
                ),
                MatrixInfo::new(
                    MatrixKey::ViewTranslation,
                    text(labels, || {
                        format!("T(−c) = T({})", vec_text((-c).to_array()))
                    }),
                    f.translation,
                ),
            ])
        }
        View::LookAt { eye, target, up } => {
            let e = check_vec("camera.view.look_at.eye", eye)?;
            let t = check_vec("camera.view.look_at.target", target)?;
            let u = check_vec("camera.view.look_at.up", up)?;
            let f = look_at(e, t, u).map_err(|err| {
                let field = match err {
                    MathError::Overflow { .. } => return Failure::Overflow(Step::ViewMatrix),
                    MathError::EyeEqualsTarget => "camera.view.look_at.target",
                    _ => "camera.view.look_at.up",
                };
                SceneError::invalid(field, err).into()
            })?;
            Ok(vec![
                MatrixInfo::new(
                    MatrixKey::ViewRotation,
                    text(labels, || {
                        format!(
                            "rows u = ({}), v = ({}), w = ({})",
                            vec_text(f.u.to_array()),
                            vec_text(f.v.to_array()),
                            vec_text(f.w.to_array())
                        )
                    }),
                    f.rotation,
                ),
                MatrixInfo::new(
                    MatrixKey::ViewTranslation,
                    text(labels, || {
                        format!("T(−c) = T({})", vec_text((-e).to_array()))
                    }),
                    f.translation,
                ),
            ])
        }
    }
}

/// Step III's M_P, labelled with the projection's kind and parameters.
pub(super) fn projection_matrix(
    p: &Projection,
    depth: DepthRange,
    labels: bool,
) -> Result<MatrixInfo, Failure> {
    // One match gives each variant's matrix, labels and leading formula term.
    let (kind, symbol, name, result, lead, aspect, near, far) = match *p {
        Projection::Perspective {
            fov_y_deg,
            aspect,
            near,
            far,
        } => (
            "perspective",
            "M_P-Persp",
            "Perspective projection",
            perspective_deg(fov_y_deg, aspect, near, far, depth),
            text(labels, || format!("fovy = {}", deg(fov_y_deg))),
            aspect,
            near,
            far,
        ),
        Projection::Parallel {
            half_height,
            aspect,
            near,
            far,
        } => (
            "parallel",
            "M_P-Ort",
            "Parallel projection",
            parallel(half_height, aspect, near, far, depth),
            text(labels, || format!("h = {}", FORMULA.format(half_height))),
            aspect,
            near,
            far,
        ),
    };
    let m = result.map_err(|e| {
        if let MathError::Overflow { .. } = e {
            return Failure::Overflow(Step::Projection);
        }
        let param = match &e {
            MathError::FovOutOfRange { .. } => Some("fov_y_deg"),
            MathError::HalfHeightNotPositive { .. } => Some("half_height"),
            MathError::AspectNotPositive { .. } => Some("aspect"),
            MathError::NearNotPositive { .. } | MathError::NearNotLessThanFar { .. } => {
                Some("near")
            }
            MathError::NonFinite { what, .. } => Some(match *what {
                "fov" => "fov_y_deg",
                "half height" => "half_height",
                "aspect" => "aspect",
                "near" => "near",
                _ => "far",
            }),
            _ => None,
        };
        let field = match param {
            Some(param) => format!("camera.projection.{kind}.{param}"),
            None => format!("camera.projection.{kind}"),
        };
        SceneError::invalid(field, e).into()
    })?;
    let formula = text(labels, || {
        format!(
            "{kind}({lead}, a = {}, n = {}, f = {}), {}",
            FORMULA.format(aspect),
            FORMULA.format(near),
            FORMULA.format(far),
            depth.label()
        )
    });
    Ok(MatrixInfo {
        symbol,
        name,
        ..MatrixInfo::new(MatrixKey::ClipFromView, formula, m)
    })
}
