//! The 3D views: each is drawn by wvp-render into a texture of its own (its own depth buffer and
//! multisampling, whatever eframe's pass has) and shown as an egui image, redrawn only when what
//! it shows or its size changes.
//!
//! The core computes every point ([`wvp_core::views`]); here the app only chooses colours
//! ([`style`]) and keeps the orbit of each view ([`OrbitView`]). Text labels (axis names, vertex
//! names) are drawn by egui at the pixels the core projects them to.

use std::collections::HashMap;

use egui::{Color32, Id, Rect, Response, Sense, Ui, Vec2};
use egui_wgpu::wgpu;
use wvp_core::glam::{DMat4, DVec2, DVec3};
use wvp_core::views::{
    Axis, Body, EulerOrder, Figure, FrustumEdges, Kind, Primitive, RingLevel, Role, VertexFlag,
    screen,
};
use wvp_render::{DrawList, ScenePipelines, SceneRenderer, Style, TargetFormat, ViewTarget};

use crate::page;
use crate::theme::{self, Palette};

mod orbit;

pub use orbit::{KEY_STEP_DEG, KEY_ZOOM, OrbitView, ZOOM_RANGE};

/// The hint shown on an unfocused view while the wheel passes over it.
pub const ZOOM_HINT: &str = "Ctrl + wheel to zoom";

/// How long [`ZOOM_HINT`] stays after the last wheel step, seconds.
const HINT_SECONDS: f64 = 1.5;

/// One view's GPU side.
struct Slot {
    renderer: SceneRenderer,
    target: ViewTarget,
    texture: egui::TextureId,
    drawn: Option<(DrawList, [f32; 4])>,
}

/// Every 3D view's GPU resources, keyed by the view's id; built when eframe runs on wgpu.
///
/// The pipelines (shaders compiled by the driver: about a tenth of a second on a software
/// renderer) are built after the first frame, so that the page's first frame is not kept
/// waiting for them; in that frame the views show their background and ask for the next one.
/// Nothing is drawn in a pass that egui will discard (its sizing pass for new grids).
pub struct Gpu {
    state: egui_wgpu::RenderState,
    format: TargetFormat,
    pipelines: Option<ScenePipelines>,
    slots: HashMap<Id, Slot>,
}

impl Gpu {
    /// The views' resources on eframe's device.
    #[must_use]
    pub fn new(state: &egui_wgpu::RenderState) -> Self {
        let format = TargetFormat::texture(4).supported(&state.adapter);
        Self {
            pipelines: None,
            state: state.clone(),
            format,
            slots: HashMap::new(),
        }
    }

    /// Whether a view has been drawn.
    #[must_use]
    pub fn has_drawn(&self) -> bool {
        self.slots.values().any(|s| s.drawn.is_some())
    }

    /// Whether views can be drawn in this pass: not in the first frame (the page shows before
    /// the shaders are built) and not in a pass that egui will discard.
    fn can_draw(ctx: &egui::Context) -> bool {
        ctx.cumulative_frame_nr() > 0 && !ctx.will_discard()
    }

    /// The texture showing `list` at `size_px`, drawn again only if the list, the clear colour
    /// or the size changed since the last frame; `None` before the first frame is painted and
    /// in a pass that will be discarded.
    fn texture(
        &mut self,
        ctx: &egui::Context,
        id: Id,
        size_px: [u32; 2],
        list: &DrawList,
        clear: [f32; 4],
    ) -> Option<egui::TextureId> {
        if !Self::can_draw(ctx) {
            return None;
        }
        if self.pipelines.is_none() {
            self.pipelines = Some(ScenePipelines::new(&self.state.device, self.format));
        }
        let Self {
            state,
            format,
            pipelines: Some(pipelines),
            slots,
            ..
        } = self
        else {
            return None;
        };
        let device = &state.device;
        let slot = slots.entry(id).or_insert_with(|| {
            let target = ViewTarget::new(device, *format, size_px);
            let texture = state.renderer.write().register_native_texture(
                device,
                target.color_view(),
                wgpu::FilterMode::Linear,
            );
            Slot {
                renderer: SceneRenderer::with_pipelines(device, pipelines),
                target,
                texture,
                drawn: None,
            }
        });
        if slot.target.resize(device, size_px) {
            state
                .renderer
                .write()
                .update_egui_texture_from_wgpu_texture(
                    device,
                    slot.target.color_view(),
                    wgpu::FilterMode::Linear,
                    slot.texture,
                );
            slot.drawn = None;
        }
        let current = slot
            .drawn
            .as_ref()
            // The same colour bit for bit: a change of theme, not a numerical comparison.
            .is_some_and(|(l, c)| l == list && c.map(f32::to_bits) == clear.map(f32::to_bits));
        if !current {
            slot.renderer
                .render(device, &state.queue, list, &slot.target, clear);
            slot.drawn = Some((list.clone(), clear));
        }
        Some(slot.texture)
    }
}

fn rgba8(c: Color32) -> [u8; 4] {
    c.to_array()
}

fn with_alpha(c: Color32, alpha: f32) -> Color32 {
    c.gamma_multiply(alpha)
}

fn axis_colour(p: &Palette, a: Axis) -> Color32 {
    p.axes[a.index()]
}

/// The ring turning about `axis` has that axis's colour, so a student sees which angle it is.
fn ring_axis(order: EulerOrder, level: RingLevel) -> Axis {
    match (order, level) {
        (EulerOrder::Course, RingLevel::Outer) | (EulerOrder::GlmVec3, RingLevel::Middle) => {
            Axis::Y
        }
        (EulerOrder::Course, RingLevel::Middle) | (EulerOrder::GlmVec3, RingLevel::Inner) => {
            Axis::X
        }
        (EulerOrder::Course, RingLevel::Inner) | (EulerOrder::GlmVec3, RingLevel::Outer) => Axis::Z,
    }
}

fn body_colour(p: &Palette, body: Body) -> Color32 {
    match body {
        // The ship in the rings: neutral, apart from the axis colours of the rings around it.
        Body::Gimbal(_) => p.text,
        Body::From => p.edge,
        Body::WorldStepped | Body::Slerp => p.ok,
        Body::LocalStepped | Body::MatrixLerp => p.warn,
        Body::To => p.note,
    }
}

/// The colour and width of a primitive in the palette; `None` hides it. `ppp` turns the widths,
/// given in points, into physical pixels.
#[must_use]
pub fn style(p: &Palette, prim: &Primitive, ppp: f32) -> Option<Style> {
    let (colour, width) = match prim.role {
        Role::WorldAxis(a) => (axis_colour(p, a), 3.0),
        Role::Grid => (p.plot_grid, 1.0),
        Role::ShipEdge => (p.edge, 2.5),
        Role::ShipAxis(a) | Role::CameraAxis(a) => (axis_colour(p, a), 2.0),
        Role::CameraBody => (p.text, 1.5),
        Role::FrustumEdges(FrustumEdges::Side) => (p.accent, 1.2),
        Role::FrustumEdges(_) => (p.accent, 2.0),
        Role::FrustumFace(_) => (with_alpha(p.accent, 0.07), 0.0),
        Role::Ray { .. } => (with_alpha(p.plot_frame, 0.7), 1.0),
        Role::Vertex { flag, .. } => (
            match flag {
                VertexFlag::Inside => p.ok,
                VertexFlag::Outside => p.warn,
                VertexFlag::BehindCamera => p.error,
            },
            11.0,
        ),
        Role::Ring {
            order,
            level,
            locked,
        } => {
            let c = axis_colour(p, ring_axis(order, level));
            if locked { (p.warn, 5.0) } else { (c, 3.5) }
        }
        Role::RingAxle { order, level } => (
            with_alpha(axis_colour(p, ring_axis(order, level)), 0.6),
            1.5,
        ),
        Role::RingMark { order, level } => (axis_colour(p, ring_axis(order, level)), 10.0),
        // The box an interpolated frame spans: thinner than its axes, which stand out of it.
        Role::BodyEdge(b @ (Body::Slerp | Body::MatrixLerp)) => (body_colour(p, b), 1.5),
        Role::BodyEdge(b) => (body_colour(p, b), 2.5),
        // The ends of an interpolation: the frame at t stands out against them.
        Role::BodyAxis(Body::From | Body::To, a) => (with_alpha(axis_colour(p, a), 0.45), 1.5),
        Role::BodyAxis(_, a) => (axis_colour(p, a), 2.5),
        Role::AxisPath(_, a) => (with_alpha(axis_colour(p, a), 0.6), 1.5),
        Role::RotationAxis(b) => (body_colour(p, b), 3.0),
        // Not the accent: it is the blue of the z axis in both themes, and the picture shows
        // the world's axes too. The arc is the path of v's tip, in the colour of its image.
        Role::QuaternionAxis => (p.note, 3.0),
        Role::RotationArc => (p.vertex, 2.5),
        Role::Vector => (p.text, 3.0),
        Role::RotatedVector => (p.vertex, 3.0),
        Role::ArcSpoke => (with_alpha(p.plot_frame, 0.7), 1.0),
    };
    let size_px = match prim.kind {
        Kind::Triangles => 0.0,
        _ => width * ppp,
    };
    Some(Style {
        color: rgba8(colour),
        size_px,
    })
}

/// The colour of a label, by its role.
fn label_colour(p: &Palette, role: Role) -> Color32 {
    match role {
        Role::WorldAxis(a) | Role::ShipAxis(a) | Role::CameraAxis(a) | Role::BodyAxis(_, a) => {
            axis_colour(p, a)
        }
        Role::Vertex { flag, .. } => match flag {
            VertexFlag::Inside => p.ok,
            VertexFlag::Outside => p.warn,
            VertexFlag::BehindCamera => p.error,
        },
        Role::RingMark { order, level } => axis_colour(p, ring_axis(order, level)),
        Role::RotationAxis(b) => body_colour(p, b),
        Role::QuaternionAxis => p.note,
        Role::RotatedVector => p.vertex,
        _ => p.plot_text,
    }
}

/// What a 3D view shows this frame.
pub struct Scene3d<'a> {
    /// The figure, in the space `clip_from_world` starts from.
    pub figure: &'a Figure,
    /// wgpu clip space from the figure's space.
    pub clip_from_world: DMat4,
}

/// The response of a view and how it maps to its texture.
pub struct Shown {
    /// The image's response (drag, hover, click, focus).
    pub response: Response,
    /// Its rect on the page.
    pub rect: Rect,
    /// The texture's size in physical pixels.
    pub size_px: [u32; 2],
    /// The picture follows in the next frame (the first frame, or a pass egui discards): the
    /// rect shows only its background, and the caller's overlays can wait too.
    pub pending: bool,
}

/// Size in physical pixels of a rect of `size` points.
fn pixels(ui: &Ui, size: Vec2) -> [u32; 2] {
    let ppp = ui.ctx().pixels_per_point();
    [
        (size.x * ppp).round().max(1.0) as u32,
        (size.y * ppp).round().max(1.0) as u32,
    ]
}

/// The "Reset view" button of a 3D view (or of several that share `view`): puts `view` back to
/// `default`; `hint` names the keyboard and pointer alternatives, shown on hover.
pub fn reset_button(
    ui: &mut Ui,
    enabled: bool,
    view: &mut OrbitView,
    default: OrbitView,
    hint: &str,
) {
    if ui
        .add_enabled(enabled, egui::Button::new("Reset view"))
        .on_hover_text(hint)
        .clicked()
    {
        *view = default;
    }
}

/// The usual [`reset_button`] hint: one view, turned by drag or arrow keys.
pub const RESET_HINT: &str = "Or press 0 with the view focused; drag, two fingers or arrow keys turn it; Ctrl + wheel, \
     pinch or +/− zoom (the wheel alone once it is focused)";

/// Shows `scene` in a rect of `size` points: the texture, then its labels. Drag, wheel or
/// pinch and the keys change `orbit` (the caller rebuilds the camera from it next frame);
/// the view takes the wheel from the host page.
pub fn show(
    ui: &mut Ui,
    gpu: Option<&mut Gpu>,
    id: Id,
    size: Vec2,
    scene: &Scene3d<'_>,
    orbit: Option<(&mut OrbitView, OrbitView)>,
) -> Shown {
    let p = theme::of(ui);
    let (rect, response) = ui.allocate_exact_size(size, Sense::click_and_drag());
    crate::skip::mark_id(ui.ctx(), crate::skip::Target::Views, response.id);
    let size_px = pixels(ui, size);
    let ppp = ui.ctx().pixels_per_point();
    let pending = gpu.is_some() && !Gpu::can_draw(ui.ctx());
    match gpu {
        Some(gpu) => {
            // Neither the draw list nor the labels are built for a picture that is not drawn.
            let texture = (!pending)
                .then(|| {
                    let mut list = DrawList::from_matrix(scene.clip_from_world);
                    list.add_figure(scene.figure, |prim| style(p, prim, ppp));
                    gpu.texture(ui.ctx(), id, size_px, &list, theme::rgba(p.plot_bg))
                })
                .flatten();
            if let Some(texture) = texture {
                ui.painter().image(
                    texture,
                    rect,
                    Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0)),
                    Color32::WHITE,
                );
            } else {
                // The first frame: the view follows in the next one.
                ui.painter().rect_filled(rect, 0.0, p.plot_bg);
                ui.ctx().request_repaint();
            }
        }
        None => {
            ui.painter().rect_filled(rect, 0.0, p.plot_bg);
            ui.painter().text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "The 3D view needs eframe's wgpu renderer",
                egui::TextStyle::Body.resolve(ui.style()),
                p.plot_text,
            );
        }
    }
    // Labels at the pixels the core projects their anchors to, in the small text size (one
    // size fewer whose glyphs the first frames rasterize).
    let font = egui::TextStyle::Small.resolve(ui.style());
    let painter = ui.painter_at(rect);
    let labels = if pending {
        &[][..]
    } else {
        &scene.figure.labels[..]
    };
    for label in labels {
        if let Ok(s) = screen::project_to_pixels(scene.clip_from_world, label.at, size_px)
            && (0.0..=1.0).contains(&s.depth)
        {
            let at = rect.min + egui::vec2((s.px.x as f32) / ppp, (s.px.y as f32) / ppp);
            painter.text(
                at + egui::vec2(6.0, -4.0),
                egui::Align2::LEFT_BOTTOM,
                &label.text,
                font.clone(),
                label_colour(p, label.role),
            );
        }
    }
    if response.has_focus() {
        // Two rings: the accent outside a ring of the view's background, so the focus shows
        // against the picture and against the page (3:1 each, see the theme's tests).
        ui.painter().rect_stroke(
            rect,
            2.0,
            egui::Stroke::new(3.0, p.accent),
            egui::StrokeKind::Inside,
        );
    }
    if let Some((orbit, defaults)) = orbit {
        page::add_zoom_zone(ui.ctx(), rect, response.has_focus());
        let done = orbit.interact(ui, &response, defaults);
        if done.changed {
            ui.ctx().request_repaint();
        }
        zoom_hint(ui, &response, rect, done.wheel_left);
    }
    Shown {
        response,
        rect,
        size_px,
        pending,
    }
}

/// Shows [`ZOOM_HINT`] on the view for a moment after a plain wheel passed over it unfocused.
fn zoom_hint(ui: &Ui, response: &Response, rect: Rect, wheel_left: bool) {
    let key = response.id.with("wvp-zoom-hint");
    let now = ui.input(|i| i.time);
    if wheel_left {
        ui.data_mut(|d| d.insert_temp(key, now));
    }
    let Some(since) = ui.data(|d| d.get_temp::<f64>(key)) else {
        return;
    };
    let left = HINT_SECONDS - (now - since);
    if left <= 0.0 || response.has_focus() {
        ui.data_mut(|d| d.remove_temp::<f64>(key));
        return;
    }
    let p = theme::of(ui);
    let painter = ui.painter_at(rect);
    let font = egui::TextStyle::Body.resolve(ui.style());
    let galley = painter.layout_no_wrap(ZOOM_HINT.to_owned(), font, p.text);
    let at = egui::pos2(
        rect.center().x - galley.size().x / 2.0,
        rect.bottom() - galley.size().y - 12.0,
    );
    let back = Rect::from_min_size(at, galley.size()).expand(6.0);
    painter.rect(
        back,
        4.0,
        p.panel,
        egui::Stroke::new(1.0, p.line),
        egui::StrokeKind::Outside,
    );
    painter.galley(at, galley, p.text);
    // f32 is plenty for a delay of a second and a half.
    #[expect(clippy::cast_possible_truncation)]
    ui.ctx()
        .request_repaint_after(std::time::Duration::from_secs_f32(left as f32));
}

/// The pixel of the view's texture under the pointer, if it is over the view.
#[must_use]
pub fn pointer_px(ui: &Ui, shown: &Shown) -> Option<DVec2> {
    let pos = shown.response.hover_pos()?;
    let ppp = f64::from(ui.ctx().pixels_per_point());
    let d = pos - shown.rect.min;
    Some(DVec2::new(f64::from(d.x) * ppp, f64::from(d.y) * ppp))
}

/// The ship's model as the views draw it: object-space vertices and edges between them.
#[derive(Debug, Clone, Copy)]
pub struct Ship<'a> {
    /// p_M of each vertex.
    pub vertices: &'a [DVec3],
    /// Pairs of indices into `vertices`.
    pub edges: &'a [[usize; 2]],
}
