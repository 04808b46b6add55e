//! Where the seed is wrong, or easy to misread: each disagreement as data, with evidence that
//! the core computes (nothing here is a typed-in result).

use glam::{DMat3, DVec3};
use serde::Serialize;

use crate::euler::{EulerAngles, extract_course_order, extract_slide_zyx};
use crate::format::FORMULA;
use crate::glm;
use crate::pipeline;
use crate::quaternion::Quaternion;
use crate::scene::{PixelY, Scene};

/// How much a note matters.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Severity {
    /// Following the slide as printed gives different numbers.
    ChangesNumbers,
    /// The slide is right but easy to misread, or silent about a convention that matters.
    Clarification,
    /// A typo in notation that changes no number.
    Notation,
}

impl Severity {
    /// A short label.
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::ChangesNumbers => "changes numbers",
            Self::Clarification => "clarification",
            Self::Notation => "notation",
        }
    }
}

/// Which part of the explorer a note belongs next to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Topic {
    /// Quaternion algebra.
    Algebra,
    /// Quaternion ↔ matrix.
    QuaternionMatrix,
    /// Euler angles ↔ quaternion or matrix.
    Euler,
    /// GLM's API.
    Glm,
    /// The world matrix.
    WorldMatrix,
    /// The projection matrix.
    Projection,
    /// The WVP product.
    Wvp,
    /// Step V, pixels.
    Pixels,
    /// The screen.
    Screen,
}

/// A value the slide's reading gives next to the correct one.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Evidence {
    /// What is computed.
    pub label: String,
    /// Following the slide as printed.
    pub slide: String,
    /// Correct.
    pub correct: String,
}

/// One disagreement of the seed with itself, with GLM, or with the mathematics.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct SeedNote {
    /// Stable identifier.
    pub id: &'static str,
    /// Slide title or place in the seed.
    pub location: &'static str,
    /// How much it matters.
    pub severity: Severity,
    /// Where it belongs in the explorer.
    pub topic: Topic,
    /// One line.
    pub title: &'static str,
    /// What the slide says.
    pub slide_says: String,
    /// What is correct.
    pub correct: String,
    /// Why they differ.
    pub explanation: String,
    /// Computed values that show it.
    pub evidence: Vec<Evidence>,
}

fn v3(v: DVec3) -> String {
    format!(
        "({}, {}, {})",
        FORMULA.format(v.x),
        FORMULA.format(v.y),
        FORMULA.format(v.z)
    )
}

fn q4(q: Quaternion) -> String {
    format!("{q:.4}").replace('-', "−")
}

fn deg3(a: [f64; 3]) -> String {
    format!(
        "({}°, {}°, {}°)",
        FORMULA.format(a[0]),
        FORMULA.format(a[1]),
        FORMULA.format(a[2])
    )
}

fn rq_note() -> SeedNote {
    let q =
        Quaternion::from_axis_angle(DVec3::Z, 90f64.to_radians()).unwrap_or(Quaternion::IDENTITY);
    let printed = q.to_mat3_as_printed() * DVec3::X;
    let correct = q.to_mat3() * DVec3::X;
    let q1 =
        Quaternion::from_axis_angle(DVec3::X, 90f64.to_radians()).unwrap_or(Quaternion::IDENTITY);
    let q2 = q;
    let printed_lhs = (q1 * q2).to_mat3_as_printed() * DVec3::Y;
    let printed_rhs = (q1.to_mat3_as_printed() * q2.to_mat3_as_printed()) * DVec3::Y;
    let lhs = (q1 * q2).to_mat3() * DVec3::Y;
    let rhs = (q1.to_mat3() * q2.to_mat3()) * DVec3::Y;
    SeedNote {
        id: "rq-transposed",
        location: "Quaternion rotation: R(q) matrix",
        severity: Severity::ChangesNumbers,
        topic: Topic::QuaternionMatrix,
        title: "The printed R(q) is the transpose of the rotation for column vectors",
        slide_says: "R(q) = | 1−2c²−2d²  2bc+2ad  2bd−2ac | 2bc−2ad  1−2b²−2d²  2cd+2ab | 2bd+2ac  2cd−2ab  1−2b²−2c² | (rows), with the remark that the matrix-on-the-right notation would transpose it".into(),
        correct: "For the course's column vectors (p' = M·p): rows | 1−2c²−2d²  2bc−2ad  2bd+2ac | 2bc+2ad  1−2b²−2d²  2cd−2ab | 2bd−2ac  2cd+2ab  1−2b²−2c² |, GLM's mat3_cast. The printed one is right only for row vectors (p' = p·M).".into(),
        explanation: "The transpose of a rotation is its inverse, so the printed matrix turns by −θ. It also breaks M1·M2 ⇔ q1·q2: with the printed matrix, R(q1·q2) = R(q2)·R(q1).".into(),
        evidence: vec![
            Evidence {
                label: "q = 90° about z applied to x = (1, 0, 0)".into(),
                slide: v3(printed),
                correct: v3(correct),
            },
            Evidence {
                label: "R(q1·q2)·y and R(q1)·R(q2)·y, q1 = 90° about x, q2 = 90° about z".into(),
                slide: format!("{} ≠ {}", v3(printed_lhs), v3(printed_rhs)),
                correct: format!("{} = {}", v3(lhs), v3(rhs)),
            },
        ],
    }
}

fn euler_quat_note() -> SeedNote {
    let e = EulerAngles::from_degrees(120.0, 45.0, 30.0);
    let printed = e.to_quaternion_as_printed();
    let correct = e.to_quaternion();
    let starship = EulerAngles::from_degrees(120.0, 45.0, 0.0);
    SeedNote {
        id: "euler-quaternion-signs",
        location: "Quaternion rotation: Euler angles to quaternion (expanded formula)",
        severity: Severity::ChangesNumbers,
        topic: Topic::Euler,
        title: "Two signs are wrong in the expanded Euler-to-quaternion formula",
        slide_says: "a = cy·cp·cr − sy·sp·sr,  b = cy·sp·cr − sy·cp·sr,  c = sy·cp·cr − cy·sp·sr,  d = cy·cp·sr − sy·sp·cr (c, s of half angles)".into(),
        correct: "Expanding qy·qx·qz: a = cy·cp·cr + sy·sp·sr and b = cy·sp·cr + sy·cp·sr; c and d are as printed.".into(),
        explanation: "The printed a and b come from no ordering of the three factors and are not even a unit quaternion. The factored form (cos + j sin)(cos + i sin)(cos + k sin) printed next to it is right; the errors vanish when roll = 0, as in the starship.".into(),
        evidence: vec![
            Evidence {
                label: "yaw 120°, pitch 45°, roll 30°".into(),
                slide: q4(printed),
                correct: q4(correct),
            },
            Evidence {
                label: "its norm".into(),
                slide: FORMULA.format(printed.norm()),
                correct: FORMULA.format(correct.norm()),
            },
            Evidence {
                label: "starship, yaw 120°, pitch 45°, roll 0° (no difference)".into(),
                slide: q4(starship.to_quaternion_as_printed()),
                correct: q4(starship.to_quaternion()),
            },
        ],
    }
}

fn extraction_note() -> SeedNote {
    let e = EulerAngles::from_degrees(120.0, 45.0, 30.0);
    let m: DMat3 = e.to_mat3();
    let slide = extract_slide_zyx(m).map(|x| x.primary());
    let course = extract_course_order(m).map(|x| x.primary().to_degrees());
    let slide_text = slide.map_or_else(
        |err| err.to_string(),
        |z| {
            format!(
                "ψ, θ, φ = {} read as (pitch, yaw, roll)",
                deg3([z.psi.to_degrees(), z.theta.to_degrees(), z.phi.to_degrees()])
            )
        },
    );
    let course_text = course.map_or_else(
        |err| err.to_string(),
        |a| format!("yaw, pitch, roll = {}", deg3(a)),
    );
    SeedNote {
        id: "euler-extraction-convention",
        location: "Quaternion rotation: extracting Euler angles from a matrix",
        severity: Severity::ChangesNumbers,
        topic: Topic::Euler,
        title: "The extraction algorithm is for Rz·Ry·Rx, not the course's Ry·Rx·Rz",
        slide_says: "R = Rz(φ)·Ry(θ)·Rx(ψ); θ1 = −asin(R31), ψ = atan2(R32/cos θ, R33/cos θ), φ = atan2(R21/cos θ, R11/cos θ); lock when R31 = ±1".into(),
        correct: "The algorithm is right for Rz·Ry·Rx, but the course's Euler angles compose R = Ry(yaw)·Rx(pitch)·Rz(roll), for which pitch = −asin(R23), yaw = atan2(R13, R33), roll = atan2(R21, R22), with the lock at R23 = ∓1.".into(),
        explanation: "Applied to a course matrix, the printed algorithm returns the angles of another convention: they rebuild the same matrix only through Rz·Ry·Rx, and they are not the yaw, pitch and roll the student entered. The explorer offers both.".into(),
        evidence: vec![Evidence {
            label: "matrix of yaw 120°, pitch 45°, roll 30° (course order)".into(),
            slide: slide_text,
            correct: course_text,
        }],
    }
}

fn world_typo_note() -> SeedNote {
    let scene = Scene::starship();
    let mut typo = scene.clone();
    let [px, _, _] = scene.ship.position;
    let [sx, _, _] = scene.ship.scale;
    typo.ship.position = [px, px, px];
    typo.ship.scale = [sx, sx, sx];
    let a = |s: &Scene| {
        pipeline::trace(s)
            .ok()
            .and_then(|t| t.vertex("A").map(|v| v3(v.world.truncate())))
            .unwrap_or_default()
    };
    SeedNote {
        id: "world-matrix-subscripts",
        location: "Quaternion usage: the world matrix",
        severity: Severity::ChangesNumbers,
        topic: Topic::WorldMatrix,
        title: "T(px, px, px) and S(sx, sx, sx) should be T(px, py, pz) and S(sx, sy, sz)",
        slide_says: "M_W = T(p_x, p_x, p_x) · R(q) · S(s_x, s_x, s_x)".into(),
        correct: "M_W = T(p_x, p_y, p_z) · R(q) · S(s_x, s_y, s_z); the labels under the formula already read p_x, p_y, p_z and s_x, s_y, s_z".into(),
        explanation: "Read literally, every axis would get the x translation and the x scale.".into(),
        evidence: vec![Evidence {
            label: "starship vertex A in world space".into(),
            slide: a(&typo),
            correct: a(&scene),
        }],
    }
}

fn pixel_note() -> SeedNote {
    let scene = Scene::starship();
    let trace = pipeline::trace(&scene).ok();
    let row = |y: PixelY| {
        trace.as_ref().map_or_else(String::new, |t| {
            t.vertices()
                .iter()
                .map(|v| {
                    v.pixel_rounded(y).map_or("—".to_string(), |p| {
                        format!("{} ({}, {})", v.name, p[0], p[1])
                    })
                })
                .collect::<Vec<_>>()
                .join(", ")
        })
    };
    SeedNote {
        id: "pixel-y-direction",
        location: "World-View-Projection: Step V, and the complete example's pixel table",
        severity: Severity::ChangesNumbers,
        topic: Topic::Pixels,
        title: "The pixel table uses y up, the Step V formula y down",
        slide_says: "Step V: y_s = (S_h − 1)/2 · (1 − y_n); the table prints y = 264, 244, 271, 233 for A, B, C, D".into(),
        correct: "Both are consistent conventions but not the same one: the formula puts row 0 at the top (as screens and wgpu do), the table at the bottom (as a spreadsheet chart does). The explorer follows the formula by default; the slide's table is one click away.".into(),
        explanation: "The table was computed with (1 + y_n), so it is mirrored top to bottom; x agrees in both.".into(),
        evidence: vec![Evidence {
            label: "starship pixels (closest integers)".into(),
            slide: row(PixelY::Up),
            correct: row(PixelY::Down),
        }],
    }
}

fn product_order_note() -> SeedNote {
    let trace = pipeline::trace(&Scene::starship()).ok();
    let (literal, correct) = trace
        .as_ref()
        .and_then(|t| {
            let a = t.vertex("A")?;
            let clip_from_object = t.matrices.clip_from_object.matrix;
            // Row vector times M equals Mᵀ times the column vector.
            Some((clip_from_object.transpose() * a.local, a.clip))
        })
        .map_or((String::new(), String::new()), |(l, c)| {
            (
                format!(
                    "({}, {}, {}, {})",
                    FORMULA.format(l.x),
                    FORMULA.format(l.y),
                    FORMULA.format(l.z),
                    FORMULA.format(l.w)
                ),
                format!(
                    "({}, {}, {}, {})",
                    FORMULA.format(c.x),
                    FORMULA.format(c.y),
                    FORMULA.format(c.z),
                    FORMULA.format(c.w)
                ),
            )
        });
    SeedNote {
        id: "points-times-wvp-order",
        location: "Complete example: multiplying the vertices",
        severity: Severity::ChangesNumbers,
        topic: Topic::Wvp,
        title: "“Points × WVP” is written in the wrong order",
        slide_says: "Points (one column per vertex) × World-View-Projection = Clipping Coordinates".into(),
        correct: "With column vectors the matrix comes first: Clipping = M_WVP × Points (p_C = M_WVP × p_L, as Step I-II-III says). The printed result is that product.".into(),
        explanation: "Matrix products do not commute; taken literally (each point as a row vector times M_WVP) the result is different.".into(),
        evidence: vec![Evidence {
            label: "vertex A".into(),
            slide: literal,
            correct,
        }],
    }
}

fn glm_euler_note() -> SeedNote {
    let e = EulerAngles::from_degrees(120.0, 45.0, 30.0);
    let glm_q = glm::quat_from_euler_vec3(e.pitch, e.yaw, e.roll);
    let course = e.to_quaternion();
    SeedNote {
        id: "glm-euler-constructor-order",
        location: "Quaternions in GLM: glm::quat(glm::vec3(pitch, yaw, roll))",
        severity: Severity::Clarification,
        topic: Topic::Glm,
        title: "GLM's Euler constructor composes Rz(roll)·Ry(yaw)·Rx(pitch)",
        slide_says: "Quaternions can be created from the Euler angles, specified in the pitch, yaw, roll order; the order is rarely used, so build the course's rotation by multiplying the three base quaternions".into(),
        correct: "“pitch, yaw, roll” is the order of the arguments (x, y, z). GLM multiplies qz·qy·qx, i.e. R = Rz(roll)·Ry(yaw)·Rx(pitch): pitch acts first. The course needs qy·qx·qz, exactly the product the slide writes by hand.".into(),
        explanation: "The two agree only when at most one angle is non-zero, which is why the slide's advice works.".into(),
        evidence: vec![Evidence {
            label: "yaw 120°, pitch 45°, roll 30°".into(),
            slide: format!("glm::quat(vec3) = {}", q4(glm_q)),
            correct: format!("qy·qx·qz = {}", q4(course)),
        }],
    }
}

fn depth_note() -> SeedNote {
    let mut zo = Scene::starship();
    zo.camera.depth = crate::projection::DepthRange::ZeroToOne;
    let z = |s: &Scene| {
        pipeline::trace(s)
            .ok()
            .and_then(|t| {
                let p = t.matrices.clip_from_view.rows();
                let a = t.vertex("A")?.ndc.clone().ok()?;
                Some(format!(
                    "P row 3 = ({}, {}), z_n(A) = {}",
                    FORMULA.format(p[2][2]),
                    FORMULA.format(p[2][3]),
                    FORMULA.format(a.z)
                ))
            })
            .unwrap_or_default()
    };
    SeedNote {
        id: "depth-zero-to-one-define",
        location: "Quaternions in GLM (#define GLM_FORCE_DEPTH_ZERO_TO_ONE) and the complete example's Step III",
        severity: Severity::Clarification,
        topic: Topic::Projection,
        title: "The code defines GLM_FORCE_DEPTH_ZERO_TO_ONE, the example uses OpenGL's [−1, 1]",
        slide_says: "#define GLM_FORCE_DEPTH_ZERO_TO_ONE; later: this projection matrix follows the conventions required by OpenGL instead of Vulkan".into(),
        correct: "With the define, glm::perspective gives z ∈ [0, 1]: row 3 becomes (f/(n−f), fn/(n−f)) and every z_n changes; x, y and the pixels do not. The explorer offers both (depth convention).".into(),
        explanation: "The slide says so itself; the difference matters to anyone who copies the code and compares z with the table.".into(),
        evidence: vec![Evidence {
            label: "starship".into(),
            slide: z(&zo),
            correct: z(&Scene::starship()),
        }],
    }
}

fn aspect_note() -> SeedNote {
    let scene = Scene::starship();
    let screen = f64::from(scene.screen.width) / f64::from(scene.screen.height);
    let aspect = match scene.camera.projection {
        crate::scene::Projection::Perspective { aspect, .. }
        | crate::scene::Projection::Parallel { aspect, .. } => aspect,
    };
    SeedNote {
        id: "non-square-pixels",
        location: "Complete example: a 960×540 screen with 5:4 aspect ratio",
        severity: Severity::Clarification,
        topic: Topic::Screen,
        title: "960×540 is 16:9, the projection uses a = 5:4",
        slide_says: "a 960x540 screen, with 5:4 aspect ratio and non-square pixels".into(),
        correct: "Consistent as stated: the display is 5:4, so each pixel is (5/4)/(16/9) = 0.70 as wide as it is tall. Drawn on square pixels (as the explorer's plot and a browser do) the ship looks stretched sideways by 16:9 / 5:4 = 1.42.".into(),
        explanation: "Set the aspect to 960/540 = 1.78 for square pixels.".into(),
        evidence: vec![Evidence {
            label: "aspect used vs screen's pixel ratio".into(),
            slide: FORMULA.format(aspect),
            correct: FORMULA.format(screen),
        }],
    }
}

fn viewport_note() -> SeedNote {
    SeedNote {
        id: "step-v-pixel-centres",
        location: "World-View-Projection: Step V",
        severity: Severity::Clarification,
        topic: Topic::Pixels,
        title: "Step V puts pixel centres on integers; GPUs put them at +0.5",
        slide_says: "x_s = (S_w − 1)/2 · (1 + x_n)".into(),
        correct: "A GPU viewport (OpenGL, Vulkan, wgpu) maps x_n to S_w/2 · (1 + x_n), with pixel i covering [i, i + 1] and its centre at i + 0.5. The two differ by (1 + x_n)/2 − 1/2 = x_n/2 pixel, at most half a pixel.".into(),
        explanation: "Both are right for what they describe; the headless GPU test accepts 1 px for this reason.".into(),
        evidence: vec![Evidence {
            label: "x_n = 1 on a 960-pixel screen".into(),
            slide: FORMULA.format(pipeline::pixel_from_ndc(DVec3::ONE, 960, 540, PixelY::Down).x),
            correct: "959.5 (centre of the last pixel, 960/2 · 2 − 0.5)".into(),
        }],
    }
}

fn notation_notes() -> Vec<SeedNote> {
    vec![
        SeedNote {
            id: "jk-derivation-typo",
            location: "Quaternions: the derivation of j·k",
            severity: Severity::Notation,
            topic: Topic::Algebra,
            title: "“−i²·j·l” should read “−i²·j·k”",
            slide_says: "j·k = −(−1)·j·k = −i²·j·l = −i·(i·j·k) = −i·(−1) = i".into(),
            correct: "j·k = −(−1)·j·k = −i²·j·k = −i·(i·j·k) = −i·(−1) = i".into(),
            explanation: "A typo; the result j·k = i is right (the explorer derives the whole table from i² = j² = k² = ijk = −1).".into(),
            evidence: vec![Evidence {
                label: "j·k".into(),
                slide: "i".into(),
                correct: {
                    let (s, b) = crate::quaternion::Basis::J.product(crate::quaternion::Basis::K);
                    format!("{}{}", if s < 0 { "−" } else { "" }, b.symbol())
                },
            }],
        },
        SeedNote {
            id: "symbol-reuse",
            location: "Quaternions: phase and power; Euler angles to quaternion",
            severity: Severity::Notation,
            topic: Topic::Algebra,
            title: "Symbols are reused: q for the phase, a for the exponent, j for roll",
            slide_says: "q = arccos(a/‖q‖) (phase); (a + ib + jc + kd)^a = ‖…‖^a (cos(aq) + …); R = Ry(γ)·Rx(q)·Rz(j)".into(),
            correct: "θ = arccos(a/‖q‖); q^α = ‖q‖^α (cos(αθ) + (ib + jc + kd)/√(b² + c² + d²) · sin(αθ)); R = Ry(yaw)·Rx(pitch)·Rz(roll)".into(),
            explanation: "The formulas are right once the phase, the exponent and the three angles get names of their own.".into(),
            evidence: vec![Evidence {
                label: "q = 0.707 + 0.707i: θ and q^0.5".into(),
                slide: "—".into(),
                correct: {
                    let q = Quaternion::new(std::f64::consts::FRAC_1_SQRT_2, std::f64::consts::FRAC_1_SQRT_2, 0.0, 0.0);
                    let th = q.phase().map(|t| FORMULA.format(t.to_degrees())).unwrap_or_default();
                    let half = q.powf(0.5).map(q4).unwrap_or_default();
                    format!("θ = {th}°, q^0.5 = {half}")
                },
            }],
        },
    ]
}

/// Makes notes, computing their evidence.
type Maker = fn() -> Vec<SeedNote>;

/// Every note's maker with the topic of the notes it makes, in the order of the slides: the
/// notes of one topic can be made without computing the others' evidence.
const MAKERS: [(Topic, Maker); 11] = [
    (Topic::Algebra, notation_notes),
    (Topic::QuaternionMatrix, || vec![rq_note()]),
    (Topic::Euler, || vec![euler_quat_note()]),
    (Topic::Euler, || vec![extraction_note()]),
    (Topic::Glm, || vec![glm_euler_note()]),
    (Topic::Projection, || vec![depth_note()]),
    (Topic::WorldMatrix, || vec![world_typo_note()]),
    (Topic::Pixels, || vec![viewport_note()]),
    (Topic::Screen, || vec![aspect_note()]),
    (Topic::Wvp, || vec![product_order_note()]),
    (Topic::Pixels, || vec![pixel_note()]),
];

/// Every note, in the order of the slides.
#[must_use]
pub fn all() -> Vec<SeedNote> {
    MAKERS.iter().flat_map(|(_, make)| make()).collect()
}

/// The notes about one topic, in the order of [`all`]; only their evidence is computed.
#[must_use]
pub fn about(topic: Topic) -> Vec<SeedNote> {
    MAKERS
        .iter()
        .filter(|(t, _)| *t == topic)
        .flat_map(|(_, make)| make())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_maker_makes_notes_of_its_topic() {
        for (topic, make) in MAKERS {
            let notes = make();
            assert!(!notes.is_empty());
            for n in notes {
                assert_eq!(n.topic, topic, "{}", n.id);
            }
        }
    }

    #[test]
    fn the_notes_of_every_topic_are_all_the_notes_in_their_order() {
        let all_ids: Vec<&str> = all().iter().map(|n| n.id).collect();
        let mut seen = 0;
        for topic in [
            Topic::Algebra,
            Topic::QuaternionMatrix,
            Topic::Euler,
            Topic::Glm,
            Topic::WorldMatrix,
            Topic::Projection,
            Topic::Wvp,
            Topic::Pixels,
            Topic::Screen,
        ] {
            let ids: Vec<&str> = about(topic).iter().map(|n| n.id).collect();
            let in_all: Vec<&str> = all()
                .iter()
                .filter(|n| n.topic == topic)
                .map(|n| n.id)
                .collect();
            assert_eq!(ids, in_all, "{topic:?}");
            seen += ids.len();
        }
        assert_eq!(seen, all_ids.len());
        assert!(about(Topic::Pixels).len() >= 2);
    }
}
