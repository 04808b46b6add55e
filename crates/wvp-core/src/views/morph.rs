//! The pipeline as a journey: a figure carried continuously through the spaces to NDC.
//!
//! Any world-space figure is carried through the spaces object → world → view → clip → NDC by
//! one continuous parameter, the stop s ∈ [0, 4].
//!
//! | s | space | a world point p is shown at |
//! |---|---|---|
//! | 0 | [`PipelineSpace::Object`] | M_W⁻¹ · p (the ship at the origin, as modelled) |
//! | 1 | [`PipelineSpace::World`] | p |
//! | 2 | [`PipelineSpace::View`] | M_V · p (the camera at the origin looking down −z) |
//! | 3 | [`PipelineSpace::Clip`] | (x_C, y_C, z_C) of p_C = M_P · M_V · p, w_C dropped |
//! | 4 | [`PipelineSpace::Ndc`] | (x_C, y_C, z_C) / w_C: the view volume becomes the cube [−1, 1]² × [−1, 1], or × [0, 1] for z ∈ [0, 1] |
//!
//! Between two stops the point moves on the straight line between its two stage positions
//! (the maps up to clip space are affine, so a segment stays a segment). Between clip and NDC the
//! divide itself is interpolated: p_C.xyz / d with d = (1 − t) + t · w_C, which is 1 at the clip
//! stop and w_C at the NDC stop, and is a projective map, so segments stay segments there too.
//!
//! The divide needs w_C > 0. Past the clip stop (s > 3), and only there:
//! - segments and triangles are clipped in homogeneous clip space at w_C = [`Journey::min_w`]
//!   before anything is divided, so no part behind the camera wraps through infinity;
//! - markers and labels with w_C < `min_w` stay at their clip coordinates, undivided, and are
//!   listed in [`Primitive::undivided`] (or [`Label::undivided`]): a vertex behind the camera is
//!   shown where it is, never where a divide by a negative w would mirror it.

use glam::{DMat4, DVec3, DVec4};

use super::error::{ViewError, finite, inverse};
use super::figure::{Figure, Kind, Label, Primitive};
use crate::pipeline::{StageKey, Trace};
use crate::projection::DepthRange;
use crate::scene::Projection;

/// The spaces of the journey, in pipeline order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PipelineSpace {
    /// Object (model) space, s = 0.
    Object,
    /// World space, s = 1.
    World,
    /// View (camera) space, s = 2.
    View,
    /// Clip space's x, y, z, s = 3.
    Clip,
    /// Normalized device coordinates, s = 4.
    Ndc,
}

impl PipelineSpace {
    /// All five, in order.
    pub const ALL: [Self; 5] = [Self::Object, Self::World, Self::View, Self::Clip, Self::Ndc];

    /// The stop s of this space: 0, 1, 2, 3 or 4.
    #[must_use]
    pub fn stop(self) -> f64 {
        match self {
            Self::Object => 0.0,
            Self::World => 1.0,
            Self::View => 2.0,
            Self::Clip => 3.0,
            Self::Ndc => 4.0,
        }
    }

    /// The key of this space's stage in the trace (`Stage::key`), so the stage table can
    /// highlight its row.
    #[must_use]
    pub fn stage_key(self) -> StageKey {
        match self {
            Self::Object => StageKey::Object,
            Self::World => StageKey::World,
            Self::View => StageKey::View,
            Self::Clip => StageKey::Clip,
            Self::Ndc => StageKey::Ndc,
        }
    }

    /// A short label: "Object", "World", "View", "Clip", "NDC".
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::Object => "Object",
            Self::World => "World",
            Self::View => "View",
            Self::Clip => "Clip",
            Self::Ndc => "NDC",
        }
    }

    /// The space whose stop is nearest to `s` (clamped to [0, 4]; NaN gives world).
    #[must_use]
    pub fn nearest(s: f64) -> Self {
        if s.is_nan() {
            return Self::World;
        }
        Self::ALL[s.clamp(0.0, 4.0).round() as usize]
    }

    /// The two spaces that `s` lies between and how far along, t ∈ [0, 1]: (from, to, t). At a
    /// stop, `from` is that space with t = 0 (t = 1 towards NDC at s = 4).
    ///
    /// # Errors
    /// [`ViewError::NonFinite`] for a NaN `s` (infinities clamp).
    pub fn segment(s: f64) -> Result<(Self, Self, f64), ViewError> {
        if s.is_nan() {
            return Err(ViewError::NonFinite {
                what: "the space stop",
                value: s,
            });
        }
        let s = s.clamp(0.0, 4.0);
        let k = (s.floor() as usize).min(3);
        Ok((Self::ALL[k], Self::ALL[k + 1], s - k as f64))
    }
}

/// Where one point is shown at a stop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placed {
    /// The position, in the interpolated space.
    pub position: DVec3,
    /// True past the clip stop when w_C < [`Journey::min_w`]: the point was left at its clip
    /// coordinates instead of being divided.
    pub undivided: bool,
    /// Its clip-space w, w_C = (M_P · M_V · p).w (w ≤ 0: behind the camera).
    pub w: f64,
}

/// The matrices of one trace, ready to carry any world-space point or figure to a stop.
#[derive(Debug, Clone, PartialEq)]
pub struct Journey {
    /// M_W⁻¹; an error when M_W is singular (a zero scale), which only the object stop needs.
    object_from_world: Result<DMat4, ViewError>,
    view_from_world: DMat4,
    clip_from_world: DMat4,
    /// The depth convention of M_P, so that NDC z ends in [−1, 1] or [0, 1].
    pub depth: DepthRange,
    /// Past the clip stop, segments are clipped at w_C = `min_w` and points with a smaller w_C
    /// are not divided. Default: a quarter of the near distance for a perspective (the clipped
    /// parts then end at most a few cube sizes in front of the NDC cube), ½ for a parallel
    /// projection, whose w_C is 1 everywhere.
    pub min_w: f64,
}

impl Journey {
    /// The journey of a trace's matrices.
    #[must_use]
    pub fn new(trace: &Trace) -> Self {
        let min_w = match trace.scene.camera.projection {
            Projection::Perspective { near, .. } => near / 4.0,
            Projection::Parallel { .. } => 0.5,
        };
        let m = &trace.matrices;
        Self::from_matrices(
            m.world_from_object.matrix,
            m.view_from_world.matrix,
            m.clip_from_world.matrix,
            trace.depth,
            min_w,
        )
    }

    /// A journey from explicit matrices: M_W, M_V and M_P · M_V, with the projection's depth
    /// convention and the w at which the divide stops (see [`Self::min_w`]).
    #[must_use]
    pub fn from_matrices(
        world_from_object: DMat4,
        view_from_world: DMat4,
        clip_from_world: DMat4,
        depth: DepthRange,
        min_w: f64,
    ) -> Self {
        Self {
            object_from_world: inverse(
                world_from_object,
                "M_W",
                "nothing can be shown in object space",
            ),
            view_from_world,
            clip_from_world,
            depth,
            min_w,
        }
    }

    /// M_P · M_V.
    #[must_use]
    pub fn clip_from_world(&self) -> DMat4 {
        self.clip_from_world
    }

    /// The affine map of stop k (0: object, 1: world, 2: view, 3: clip xyz with w dropped).
    fn stage_matrix(&self, k: usize) -> Result<DMat4, ViewError> {
        Ok(match k {
            0 => self.object_from_world.clone()?,
            1 => DMat4::IDENTITY,
            2 => self.view_from_world,
            _ => {
                // The x, y, z rows of M_P · M_V, and (0, 0, 0, 1) as the last row.
                let mut m = self.clip_from_world;
                m.x_axis.w = 0.0;
                m.y_axis.w = 0.0;
                m.z_axis.w = 0.0;
                m.w_axis.w = 1.0;
                m
            }
        })
    }

    fn check_min_w(&self) -> Result<f64, ViewError> {
        let w = finite("min_w", self.min_w)?;
        if w > 0.0 {
            Ok(w)
        } else {
            Err(ViewError::NotPositive {
                what: "min_w",
                value: w,
            })
        }
    }

    /// The map used at stop `s`.
    fn map_at(&self, s: f64) -> Result<Map, ViewError> {
        let (from, _, t) = PipelineSpace::segment(s)?;
        if from == PipelineSpace::Clip && t > 0.0 {
            return Ok(Map::Divide {
                clip_from_world: self.clip_from_world,
                t,
                min_w: self.check_min_w()?,
            });
        }
        let k = from as usize;
        // At a stop (t = 0) only that stop's matrix is needed: world and view work even when
        // M_W is singular.
        let m = if t == 0.0 {
            self.stage_matrix(k)?
        } else {
            self.stage_matrix(k)? * (1.0 - t) + self.stage_matrix(k + 1)? * t
        };
        Ok(Map::Affine(m))
    }

    /// Where the world-space point `p` is shown at stop `s`.
    ///
    /// # Errors
    /// [`ViewError::NonFinite`] for a NaN `s` or a non-finite point, [`ViewError::Singular`] for
    /// s < 1 when M_W is singular, [`ViewError::NotPositive`] for a bad [`Self::min_w`].
    pub fn point(&self, p: DVec3, s: f64) -> Result<Placed, ViewError> {
        super::error::finite_vec("the point", p)?;
        let map = self.map_at(s)?;
        let w = (self.clip_from_world * p.extend(1.0)).w;
        let (position, undivided) = map.point(p);
        Ok(Placed {
            position,
            undivided,
            w,
        })
    }

    /// The position of `p` in one space (an integer stop).
    ///
    /// # Errors
    /// As [`Self::point`].
    pub fn stage(&self, p: DVec3, space: PipelineSpace) -> Result<Placed, ViewError> {
        self.point(p, space.stop())
    }

    /// The whole figure (in world space) carried to stop `s`: every primitive keeps its role and
    /// kind; past the clip stop segments and triangles are clipped at w_C = `min_w`, and markers
    /// and labels that cannot be divided keep their clip coordinates and are flagged.
    /// Non-finite points are dropped.
    ///
    /// # Errors
    /// As [`Self::point`].
    pub fn figure(&self, figure: &Figure, s: f64) -> Result<Figure, ViewError> {
        let map = self.map_at(s)?;
        let primitives = figure.primitives.iter().map(|p| map.primitive(p)).collect();
        let labels = figure
            .labels
            .iter()
            .filter(|l| l.at.is_finite())
            .filter_map(|l| {
                let (at, undivided) = map.point(l.at);
                at.is_finite().then(|| Label {
                    at,
                    undivided,
                    ..l.clone()
                })
            })
            .collect();
        Ok(Figure { primitives, labels })
    }
}

/// One stop's map from world space.
enum Map {
    /// Up to the clip stop: an affine matrix (last row 0, 0, 0, 1).
    Affine(DMat4),
    /// Between clip and NDC: p_C.xyz / ((1 − t) + t · w_C), clipped at w_C = min_w.
    Divide {
        clip_from_world: DMat4,
        t: f64,
        min_w: f64,
    },
}

impl Map {
    fn divide(h: DVec4, t: f64) -> DVec3 {
        h.truncate() / ((1.0 - t) + t * h.w)
    }

    /// A marker: (position, undivided).
    fn point(&self, p: DVec3) -> (DVec3, bool) {
        match *self {
            Self::Affine(m) => ((m * p.extend(1.0)).truncate(), false),
            Self::Divide {
                clip_from_world,
                t,
                min_w,
            } => {
                let h = clip_from_world * p.extend(1.0);
                if h.w.is_nan() || h.w < min_w {
                    (h.truncate(), true)
                } else {
                    (Self::divide(h, t), false)
                }
            }
        }
    }

    fn primitive(&self, prim: &Primitive) -> Primitive {
        let mut out = Primitive::new(prim.role, prim.kind, Vec::with_capacity(prim.points.len()));
        let finite = |ps: &[DVec3]| ps.iter().all(|p| p.is_finite());
        match (self, prim.kind) {
            (_, Kind::Points) => {
                for &p in prim.points.iter().filter(|p| p.is_finite()) {
                    let (q, undivided) = self.point(p);
                    if q.is_finite() {
                        if undivided {
                            out.undivided.push(out.points.len());
                        }
                        out.points.push(q);
                    }
                }
            }
            (Self::Affine(_), _) => {
                let n = if prim.kind == Kind::Lines { 2 } else { 3 };
                for chunk in prim.points.chunks_exact(n) {
                    let mapped: Vec<DVec3> = chunk.iter().map(|&p| self.point(p).0).collect();
                    if finite(chunk) && finite(&mapped) {
                        out.points.extend(mapped);
                    }
                }
            }
            (
                &Self::Divide {
                    clip_from_world,
                    t,
                    min_w,
                },
                kind,
            ) => {
                let clip = |p: DVec3| clip_from_world * p.extend(1.0);
                if kind == Kind::Lines {
                    for [a, b] in prim.segments().filter(|s| finite(s)) {
                        if let Some([a, b]) = clip_segment(clip(a), clip(b), min_w) {
                            let (a, b) = (Self::divide(a, t), Self::divide(b, t));
                            if a.is_finite() && b.is_finite() {
                                out.points.extend([a, b]);
                            }
                        }
                    }
                } else {
                    for tri in prim.points.chunks_exact(3).filter(|c| finite(c)) {
                        let polygon =
                            clip_polygon(&[clip(tri[0]), clip(tri[1]), clip(tri[2])], min_w);
                        let mapped: Vec<DVec3> =
                            polygon.iter().map(|&h| Self::divide(h, t)).collect();
                        if finite(&mapped) {
                            for i in 1..mapped.len().saturating_sub(1) {
                                out.points.extend([mapped[0], mapped[i], mapped[i + 1]]);
                            }
                        }
                    }
                }
            }
        }
        out
    }
}

/// The part of the homogeneous segment a–b with w ≥ `min_w`, or `None` if there is none.
#[must_use]
pub fn clip_segment(a: DVec4, b: DVec4, min_w: f64) -> Option<[DVec4; 2]> {
    let (da, db) = (a.w - min_w, b.w - min_w);
    match (da >= 0.0, db >= 0.0) {
        (true, true) => Some([a, b]),
        (false, false) => None,
        (true, false) => Some([a, a + (b - a) * (da / (da - db))]),
        (false, true) => Some([b + (a - b) * (db / (db - da)), b]),
    }
}

/// The part of a convex homogeneous polygon with w ≥ `min_w` (Sutherland–Hodgman against one
/// plane); fewer than 3 vertices when nothing is left.
#[must_use]
pub fn clip_polygon(polygon: &[DVec4], min_w: f64) -> Vec<DVec4> {
    let n = polygon.len();
    let mut out = Vec::with_capacity(n + 1);
    for i in 0..n {
        let (p, q) = (polygon[i], polygon[(i + 1) % n]);
        let (dp, dq) = (p.w - min_w, q.w - min_w);
        if dp >= 0.0 {
            out.push(p);
        }
        if (dp >= 0.0) != (dq >= 0.0) {
            out.push(p + (q - p) * (dp / (dp - dq)));
        }
    }
    out
}
