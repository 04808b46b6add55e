//! One vertex through the pipeline (world, view, clip, NDC, pixel), and the clipping planes.

use glam::{DMat4, DVec3, DVec4};

use super::cells::{mat4_cells, round_to, vec2_cells, vec3, vec3_cells, vec4, vec4_cells};
use super::mistake::Mistake;
use super::question::Shape;
use super::rng::Rng;
use super::scenes;
use super::spec::{Chain, Expect, Expected, PartSpec, Variant, given, numbers, part, step};
use super::text::{fixed, matrix, num, tuple, tuple_fixed};
use super::tolerance::{Approx, FLOOR, half_unit, quotient_bound};
use super::topic::Topic;
use crate::pipeline::{Plane, Planes, outside_planes, perspective_divide, pixel_from_ndc};
use crate::projection::{DepthRange, zero_to_one_from};
use crate::scene::{PixelY, Projection, Scene};

/// Decimals of p_W, p_V and p_C (the slides' two).
const DV: usize = 2;
/// Decimals of NDC: four, so that the pixel is not lost in their rounding.
const DN: usize = 4;
/// Decimals of the pixel: one, so that pixel centres (S_w − 1 against S_w) show.
const DP: usize = 1;

fn other(depth: DepthRange) -> DepthRange {
    match depth {
        DepthRange::NegativeOneToOne => DepthRange::ZeroToOne,
        DepthRange::ZeroToOne => DepthRange::NegativeOneToOne,
    }
}

/// The conversion of clip coordinates to the other depth range (z' = (z + w)/2 one way,
/// 2z − w the other).
fn to_other(depth: DepthRange) -> DMat4 {
    let to01 = zero_to_one_from(DepthRange::NegativeOneToOne);
    match depth {
        DepthRange::NegativeOneToOne => to01,
        DepthRange::ZeroToOne => to01.inverse(),
    }
}

fn other_clip(p: DVec4, depth: DepthRange) -> DVec4 {
    to_other(depth) * p
}

fn rounded(m: DMat4) -> DMat4 {
    DMat4::from_cols_array(&m.to_cols_array().map(|v| round_to(v, DV)))
}

/// The bounds of M · p for an exact M and p off by `e`.
fn carried(m: DMat4, p: DVec4, e: [f64; 4]) -> Approx {
    let a = Approx::exact(4, 4, mat4_cells(m));
    let b = Approx {
        rows: 4,
        cols: 1,
        v: vec4_cells(p),
        e: e.to_vec(),
    };
    a.mul(&b)
        .unwrap_or_else(|| Approx::exact(4, 1, vec![0.0; 4]))
}

fn written_bound(p: DVec4, decimals: usize) -> [f64; 4] {
    p.to_array().map(|v| {
        if super::cells::is_integer(v) {
            0.0
        } else {
            half_unit(decimals)
        }
    })
}

fn add(a: [f64; 4], b: &[f64]) -> [f64; 4] {
    let mut out = a;
    for (o, x) in out.iter_mut().zip(b) {
        *o += x;
    }
    out
}

fn tol_of(e: &[f64], decimals: usize) -> Vec<f64> {
    e.iter().map(|e| e + half_unit(decimals) + FLOOR).collect()
}

/// NDC of p with bounds e, and their bounds; `None` behind the camera.
fn ndc_bound(p: DVec4, e: [f64; 4]) -> Option<(DVec3, Vec<f64>)> {
    let n = perspective_divide(p).ok()?;
    let b = [p.x, p.y, p.z]
        .iter()
        .zip(e)
        .map(|(x, ex)| quotient_bound(*x, ex, p.w, e[3]))
        .collect();
    Some((n, b))
}

/// The bounds of the pixel for NDC off by `e`.
fn pixel_tol(e: &[f64], width: u32, height: u32) -> Vec<f64> {
    let hw = (f64::from(width) - 1.0) / 2.0;
    let hh = (f64::from(height) - 1.0) / 2.0;
    let ex = e.first().copied().unwrap_or(0.0);
    let ey = e.get(1).copied().unwrap_or(0.0);
    tol_of(&[hw * ex, hh * ey], DP)
}

fn pixel_mistakes(n: DVec3, width: u32, height: u32) -> Vec<(Mistake, Vec<f64>)> {
    vec![
        (
            Mistake::PixelY,
            vec2_cells(pixel_from_ndc(n, width, height, PixelY::Up)),
        ),
        // (S_w + 1 − 1)/2 = S_w/2: the formula with the screen one pixel larger.
        (
            Mistake::PixelCentres,
            vec2_cells(pixel_from_ndc(n, width + 1, height + 1, PixelY::Down)),
        ),
    ]
}

fn ndc_mistakes(p: DVec4, depth: DepthRange) -> Vec<(Mistake, Vec<f64>)> {
    let mut out = vec![(Mistake::NoDivide, vec3_cells(p.truncate()))];
    if let Ok(n) = perspective_divide(other_clip(p, depth)) {
        out.push((Mistake::DepthRange, vec3_cells(n)));
    }
    out
}

struct Chosen {
    scene: Scene,
    index: usize,
    m_w: DMat4,
    m_v: DMat4,
    m_p: DMat4,
}

/// A scene and a vertex well inside its view volume, with the matrices shown rounded.
fn choose(rng: &mut Rng) -> Option<Chosen> {
    (0..200).find_map(|_| {
        let scene = scenes::draw(rng);
        let index = rng.below(scene.model.vertices.len());
        let trace = crate::pipeline::trace(&scene).ok()?;
        let v = trace.vertex_at(index)?;
        let n = v.ndc.as_ref().ok()?;
        let good = v.inside && n.x > -0.75 && n.y < 0.75 && n.x < 0.95 && n.y > -0.95;
        let m = &trace.matrices;
        good.then(|| Chosen {
            index,
            m_w: rounded(m.world_from_object.matrix),
            m_v: rounded(m.view_from_world.matrix),
            m_p: rounded(m.clip_from_view.matrix),
            scene,
        })
    })
}

fn vec_chain(
    previous: &'static str,
    m: DMat4,
    decimals: usize,
    depth: Option<DepthRange>,
    m_other: DMat4,
) -> Chain {
    Chain {
        previous: vec![previous],
        derive: Box::new(move |c: &[&[f64]]| {
            let p = vec4(c.first()?)?;
            let a = carried(m, p, written_bound(p, decimals));
            let mut mistakes = vec![(Mistake::Transposed, vec4_cells(m.transpose() * p))];
            if depth.is_some() {
                mistakes.push((Mistake::DepthRange, vec4_cells(m_other * p)));
            }
            Some(Expected {
                values: vec4_cells(m * p),
                tol: tol_of(&a.e, DV),
                mistakes,
            })
        }),
    }
}

/// One vertex through world, view, clip, NDC and pixel, each step also checked against the
/// student's previous one.
pub(super) fn vertex_pipeline(seed: u64) -> Variant {
    let topic = Topic::VertexPipeline;
    let mut rng = Rng::new(seed, topic.salt());
    let Some(c) = choose(&mut rng) else {
        return Variant::unavailable(topic, seed);
    };
    let Some(vertex) = c.scene.model.vertices.get(c.index) else {
        return Variant::unavailable(topic, seed);
    };
    let (name, p_m) = (vertex.name.clone(), vertex.position);
    let depth = c.scene.camera.depth;
    let (width, height) = (c.scene.screen.width, c.scene.screen.height);
    // M_P of the other depth range, rounded as shown, for the depth-range mistake.
    let m_p_other = to_other(depth) * c.m_p;
    // The key, from the matrices as shown.
    let p_l = DVec3::from_array(p_m).extend(1.0);
    let p_w = c.m_w * p_l;
    let p_v = c.m_v * p_w;
    let p_c = c.m_p * p_v;
    let Ok(ndc) = perspective_divide(p_c) else {
        return Variant::unavailable(topic, seed);
    };
    let pixel = pixel_from_ndc(ndc, width, height, PixelY::Down);
    // What the student's rounding of each step carries into the next.
    let e_w = written_bound(p_w, DV);
    let a_v = carried(c.m_v, p_w, e_w);
    let e_v = add(written_bound(p_v, DV), &a_v.e);
    let a_c = carried(c.m_p, p_v, e_v);
    let e_c = add(written_bound(p_c, DV), &a_c.e);
    let ndc_e = ndc_bound(p_c, e_c).map_or_else(|| vec![0.0; 3], |(_, b)| b);
    let ndc_written: Vec<f64> = ndc_e.iter().map(|e| e + half_unit(DN)).collect();
    let mut specs = vec![
        numbers(
            part(
                "p_world",
                "World coordinates p_W = M_W · p_L",
                Shape::Vector(4),
                DV,
                "p_L is the vertex with a fourth component 1",
            ),
            Expected {
                values: vec4_cells(p_w),
                tol: tol_of(&[0.0; 4], DV),
                mistakes: vec![(Mistake::Transposed, vec4_cells(c.m_w.transpose() * p_l))],
            },
            false,
        ),
        numbers(
            part(
                "p_view",
                "View coordinates p_V = M_V · p_W",
                Shape::Vector(4),
                DV,
                "Multiply your p_W by M_V",
            ),
            Expected {
                values: vec4_cells(p_v),
                tol: tol_of(&a_v.e, DV),
                mistakes: vec![(Mistake::Transposed, vec4_cells(c.m_v.transpose() * p_w))],
            },
            false,
        ),
        numbers(
            part(
                "p_clip",
                "Clip coordinates p_C = M_P · p_V",
                Shape::Vector(4),
                DV,
                "Multiply your p_V by M_P; w_C is −z_V for a perspective",
            ),
            Expected {
                values: vec4_cells(p_c),
                tol: tol_of(&a_c.e, DV),
                mistakes: vec![
                    (Mistake::Transposed, vec4_cells(c.m_p.transpose() * p_v)),
                    (Mistake::DepthRange, vec4_cells(m_p_other * p_v)),
                ],
            },
            false,
        ),
        numbers(
            part(
                "p_ndc",
                "Normalized coordinates (x_n, y_n, z_n)",
                Shape::Vector(3),
                DN,
                "Divide x_C, y_C and z_C by w_C",
            ),
            Expected {
                values: vec3_cells(ndc),
                tol: tol_of(&ndc_e, DN),
                mistakes: ndc_mistakes(p_c, depth),
            },
            false,
        ),
        numbers(
            part(
                "pixel",
                "Pixel (x_s, y_s)",
                Shape::Vector(2),
                DP,
                "x_s = (S_w − 1)/2 · (1 + x_n), y_s = (S_h − 1)/2 · (1 − y_n)",
            ),
            Expected {
                values: vec2_cells(pixel),
                tol: pixel_tol(&ndc_written, width, height),
                mistakes: pixel_mistakes(ndc, width, height),
            },
            false,
        ),
    ];
    let chains = [
        ("p_view", vec_chain("p_world", c.m_v, DV, None, c.m_v)),
        (
            "p_clip",
            vec_chain("p_view", c.m_p, DV, Some(depth), m_p_other),
        ),
        (
            "p_ndc",
            Chain {
                previous: vec!["p_clip"],
                derive: Box::new(move |cells: &[&[f64]]| {
                    let p = vec4(cells.first()?)?;
                    let (n, b) = ndc_bound(p, written_bound(p, DV))?;
                    Some(Expected {
                        values: vec3_cells(n),
                        tol: tol_of(&b, DN),
                        mistakes: ndc_mistakes(p, depth),
                    })
                }),
            },
        ),
        (
            "pixel",
            Chain {
                previous: vec!["p_ndc"],
                derive: Box::new(move |cells: &[&[f64]]| {
                    let n = vec3(cells.first()?)?;
                    let e: Vec<f64> = n
                        .to_array()
                        .iter()
                        .map(|v| {
                            if super::cells::is_integer(*v) {
                                0.0
                            } else {
                                half_unit(DN)
                            }
                        })
                        .collect();
                    Some(Expected {
                        values: vec2_cells(pixel_from_ndc(n, width, height, PixelY::Down)),
                        tol: pixel_tol(&e, width, height),
                        mistakes: pixel_mistakes(n, width, height),
                    })
                }),
            },
        ),
    ];
    for (id, chain) in chains {
        if let Some(s) = specs.iter_mut().find(|s| s.part.id == id) {
            s.chain = Some(chain);
        }
    }
    let kind = match c.scene.camera.projection {
        Projection::Perspective { .. } => "perspective",
        Projection::Parallel { .. } => "parallel",
    };
    let statement = format!(
        "Take vertex {name} = {} of the ship through the pipeline with the matrices below ({kind} projection, NDC depth {}, a {width} × {height} screen with row 0 at the top): p_W, p_V and p_C to {DV} decimals, the normalized coordinates to {DN}, the pixel to {DP}.",
        tuple(&p_m),
        depth.label()
    );
    let mg = |id: &'static str, label: &str, m: DMat4| {
        let cells = mat4_cells(m);
        given(id, label, matrix(&cells, 4, DV), cells)
    };
    let givens = vec![
        given(
            "vertex",
            &format!("Vertex {name}"),
            tuple(&p_m),
            p_m.to_vec(),
        ),
        mg("M_W", "World matrix M_W", c.m_w),
        mg("M_V", "View matrix M_V", c.m_v),
        mg("M_P", "Projection matrix M_P", c.m_p),
        given(
            "screen",
            "Screen S_w × S_h",
            format!("{width} × {height}"),
            vec![f64::from(width), f64::from(height)],
        ),
        given(
            "depth",
            "Depth range",
            depth.label().to_string(),
            Vec::new(),
        ),
    ];
    let solution = vec![
        step(
            "Step I: p_W = M_W · p_L",
            format!(
                "p_L = {}\np_W = {}",
                tuple(&p_l.to_array()),
                tuple_fixed(&p_w.to_array(), DV)
            ),
        ),
        step("Step II: p_V = M_V · p_W", tuple_fixed(&p_v.to_array(), DV)),
        step(
            "Step III: p_C = M_P · p_V",
            tuple_fixed(&p_c.to_array(), DV),
        ),
        step(
            "Step IV: (x_C, y_C, z_C) / w_C",
            format!(
                "{} / {} = {}",
                tuple_fixed(&p_c.truncate().to_array(), DV),
                fixed(p_c.w, DV),
                tuple_fixed(&ndc.to_array(), DN)
            ),
        ),
        step(
            "Step V: the pixel",
            format!(
                "x_s = {} · (1 {}) = {}\ny_s = {} · (1 {}) = {}",
                num((f64::from(width) - 1.0) / 2.0),
                signed(ndc.x),
                fixed(pixel.x, DP),
                num((f64::from(height) - 1.0) / 2.0),
                signed(-ndc.y),
                fixed(pixel.y, DP)
            ),
        ),
    ];
    Variant {
        topic,
        seed,
        statement,
        givens,
        specs,
        solution,
        scene: Some(c.scene),
    }
}

/// "+ 0.1234" or "− 0.1234", a term after a sign.
fn signed(v: f64) -> String {
    if v < 0.0 {
        format!("− {}", fixed(-v, DN))
    } else {
        format!("+ {}", fixed(v, DN))
    }
}

/// The plane names, in [`Plane::ALL`] order: the options of the set.
fn plane_names() -> Vec<String> {
    Plane::ALL.iter().map(|p| p.name().to_string()).collect()
}

fn names(planes: Planes) -> Vec<String> {
    planes.iter().map(|p| p.name().to_string()).collect()
}

/// The smallest distance of p from deciding any plane test the other way.
fn margin(p: DVec4, depth: DepthRange) -> f64 {
    let near = match depth {
        DepthRange::NegativeOneToOne => p.z + p.w,
        DepthRange::ZeroToOne => p.z,
    };
    [p.x + p.w, p.w - p.x, p.y + p.w, p.w - p.y, near, p.w - p.z]
        .iter()
        .fold(f64::INFINITY, |m, v| m.min(v.abs()))
}

/// Which planes a vertex is outside of, from its clip coordinates.
pub(super) fn clip_planes(seed: u64) -> Variant {
    let topic = Topic::ClipPlanes;
    let mut rng = Rng::new(seed, topic.salt());
    let want_outside = !rng.one_in(3);
    let chosen = (0..400).find_map(|_| {
        let mut scene = scenes::draw(&mut rng);
        let [x, y, z] = scene.ship.position;
        scene.ship.position = [x + rng.int(-6, 6), y + rng.int(-4, 4), z + rng.int(-6, 6)];
        let index = rng.below(scene.model.vertices.len());
        let trace = crate::pipeline::trace(&scene).ok()?;
        let v = trace.vertex_at(index)?;
        let p = DVec4::from_array(v.clip.to_array().map(|c| round_to(c, DV)));
        let depth = scene.camera.depth;
        let outside = outside_planes(p, depth);
        let stable = outside == outside_planes(v.clip, depth) && margin(p, depth) > 0.02;
        (stable && outside.is_empty() != want_outside).then_some((scene, index, p, outside))
    });
    let Some((scene, index, p, outside)) = chosen else {
        return Variant::unavailable(topic, seed);
    };
    let depth = scene.camera.depth;
    let name = scene
        .model
        .vertices
        .get(index)
        .map_or_else(String::new, |v| v.name.clone());
    let right = names(outside);
    let wrong_depth = names(outside_planes(p, other(depth)));
    let specs = vec![PartSpec {
        part: part(
            "outside",
            "Planes the vertex is outside of (none if it is inside)",
            Shape::Set(plane_names()),
            0,
            "Inside means −w ≤ x ≤ w, −w ≤ y ≤ w, and −w ≤ z ≤ w for [−1, 1] or 0 ≤ z ≤ w for [0, 1]",
        ),
        expect: Expect::Set {
            right: right.clone(),
            mistakes: vec![(Mistake::DepthRange, wrong_depth)],
        },
        chain: None,
    }];
    let near_test = match depth {
        DepthRange::NegativeOneToOne => "−w ≤ z",
        DepthRange::ZeroToOne => "0 ≤ z",
    };
    let statement = format!(
        "Vertex {name} of this scene has the clip coordinates p_C = {} (NDC depth {}). Which planes of the view volume is it outside of?",
        tuple_fixed(&p.to_array(), DV),
        depth.label()
    );
    let tests = format!(
        "left: −w ≤ x, right: x ≤ w, bottom: −w ≤ y, top: y ≤ w, near: {near_test}, far: z ≤ w, with x = {}, y = {}, z = {}, w = {}",
        fixed(p.x, DV),
        fixed(p.y, DV),
        fixed(p.z, DV),
        fixed(p.w, DV)
    );
    let solution = vec![
        step("The six tests", tests),
        step(
            "Outside of",
            if right.is_empty() {
                "none: the vertex is inside".to_string()
            } else {
                right.join(", ")
            },
        ),
    ];
    Variant {
        topic,
        seed,
        statement,
        givens: vec![
            given(
                "p_clip",
                "Clip coordinates p_C",
                tuple_fixed(&p.to_array(), DV),
                p.to_array().to_vec(),
            ),
            given(
                "depth",
                "Depth range",
                depth.label().to_string(),
                Vec::new(),
            ),
        ],
        specs,
        solution,
        scene: Some(scene),
    }
}
