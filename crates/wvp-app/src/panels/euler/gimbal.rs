//! Gimbal lock you can see: three nested rings in the course's order Ry(yaw)·Rx(pitch)·Rz(roll)
//! around the ship, and beside them GLM's `quat(vec3(pitch, yaw, roll))` = Rz·Ry·Rx, both driven
//! by the yaw, pitch and roll inputs. A drag on a ring turns it (and changes its input); as the
//! middle angle nears ±90° the outer and inner rings become coplanar and are highlighted, with
//! the angle that is still determined.

use egui::{Id, Pos2, RichText, Ui, Vec2};
use wvp_core::EulerAngles;
use wvp_core::glam::{DVec2, DVec3};
use wvp_core::views::gimbal::{Gimbal, gimbal};
use wvp_core::views::orbit::OrbitCamera;
use wvp_core::views::{EulerOrder, Figure, RingLevel, Role, describe, screen};

use crate::format::{Digits, num};
use crate::theme;
use crate::views3d::{self, Gpu, OrbitView, Scene3d, Ship};
use crate::widgets;

/// Where the ring views look from at first (and after "Reset view").
pub const DEFAULT_VIEW: OrbitView = OrbitView::from(35.0, 25.0);
/// The outer ring's radius, world units.
pub const RADIUS: f64 = 1.0;
/// The sphere the views frame: the outer ring's axle reaches 1.15 radii from the centre.
const FRAMED: f64 = 1.15 * RADIUS;
/// Points per ring.
const SEGMENTS: usize = 96;
/// The held ship's size: inside the inner ring (0.6 radii).
const SHIP_SIZE: f64 = 0.42 * RADIUS;
/// Rings this close to coplanar are highlighted: the lock is near.
pub const NEAR_LOCK_DEG: f64 = 10.0;
/// Closer than this (radians) the rings are coplanar: a degree of freedom is lost. Far below
/// what a displayed angle can show, so that 89.99° is "nearly" and 90° is "locked".
const LOCKED: f64 = 1e-9;
/// How fast "Animate … to 90°" turns the angle.
const SPEED_DEG_PER_S: f64 = 60.0;
/// How far from a ring, in points, a press still grabs it.
const GRAB_POINTS: f64 = 12.0;

/// What the ring views remember between frames (not part of the link).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Transient {
    /// An angle on its way to a lock: which input (0 yaw, 1 pitch, 2 roll) and where to, degrees.
    pub target: Option<(usize, f64)>,
    /// The ring being dragged.
    pub drag: Option<RingDrag>,
}

/// A ring held by the pointer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RingDrag {
    /// Which ring set.
    pub order: EulerOrder,
    /// Which ring.
    pub level: RingLevel,
    /// Where the pointer was last frame, in the view's texture pixels.
    pub last_px: DVec2,
}

/// The accessible name of a ring view (tests find the view by it).
#[must_use]
pub fn view_name(order: EulerOrder) -> &'static str {
    match order {
        EulerOrder::Course => "Gimbal rings in the course's order",
        EulerOrder::GlmVec3 => "Gimbal rings in GLM's order",
    }
}

/// The camera of a ring view of `size` points.
#[must_use]
pub fn camera(orbit: &OrbitView, size: Vec2) -> OrbitCamera {
    orbit.camera_around(DVec3::ZERO, FRAMED, f64::from(size.x / size.y))
}

/// The rings of `order` for `e`, as the views draw them.
///
/// # Errors
/// The core's error for non-finite angles.
pub fn rings(order: EulerOrder, e: EulerAngles) -> Result<Gimbal, wvp_core::views::ViewError> {
    gimbal(
        order,
        e,
        DVec3::ZERO,
        RADIUS,
        SEGMENTS,
        NEAR_LOCK_DEG.to_radians(),
    )
}

/// Which of yaw (0), pitch (1), roll (2) the ring at `level` of `order` turns.
#[must_use]
pub fn input_index(order: EulerOrder, level: RingLevel) -> usize {
    let mut one = [0.0; 3];
    one[level.index()] = 1.0;
    let e = order.from_ring_angles(one);
    [e.yaw, e.pitch, e.roll]
        .iter()
        .position(|v| *v > 0.5)
        .unwrap_or(0)
}

/// Moves an angle towards its lock, if one is on its way; asks for the next frame until there.
pub fn animate(ui: &Ui, angles_deg: &mut [f64; 3], t: &mut Transient) {
    let Some((index, to)) = t.target else { return };
    let Some(angle) = angles_deg.get_mut(index) else {
        t.target = None;
        return;
    };
    let dt = f64::from(ui.input(|i| i.stable_dt)).clamp(0.0, 0.1);
    let step = SPEED_DEG_PER_S * dt;
    if !angle.is_finite() || (to - *angle).abs() <= step {
        *angle = to;
        t.target = None;
    } else {
        *angle += step.copysign(to - *angle);
        ui.ctx().request_repaint();
    }
}

/// The button that animates input `index` to 90°.
pub fn lock_button(ui: &mut Ui, label: &str, index: usize, t: &mut Transient) {
    let moving = t.target.is_some_and(|(i, _)| i == index);
    if ui
        .add_enabled(!moving, egui::Button::new(label))
        .on_hover_text("Turns the angle smoothly to 90°, where two rings become coplanar")
        .clicked()
    {
        t.target = Some((index, 90.0));
    }
}

/// The ring sets: the course's and, when chosen, GLM's beside it (or under it when narrow).
#[allow(clippy::too_many_arguments)] // one section of the panel; the Cx of the tab holds them
pub fn ui(
    ui: &mut Ui,
    angles_deg: &mut [f64; 3],
    orbit: &mut OrbitView,
    glm_rings: &mut bool,
    t: &mut Transient,
    mut gpu: Option<&mut Gpu>,
    ship: Option<Ship<'_>>,
    precision: Digits,
    editable: bool,
) {
    let e = EulerAngles::from_degrees(angles_deg[0], angles_deg[1], angles_deg[2]);
    let avail = ui.available_width();
    let gap = ui.spacing().item_spacing.x * 2.0;
    let orders: &[EulerOrder] = if *glm_rings {
        &EulerOrder::ALL
    } else {
        &EulerOrder::ALL[..1]
    };
    let beside = orders.len() == 2 && avail >= 2.0 * 300.0 + gap;
    let width = if beside { (avail - gap) / 2.0 } else { avail }.clamp(160.0, 620.0);
    let size = egui::vec2(width, (width * 0.75).clamp(200.0, 460.0));
    let mut one = |ui: &mut Ui, order: EulerOrder| {
        ui.vertical(|ui| {
            ui.set_width(width);
            ring_view(
                ui,
                order,
                e,
                angles_deg,
                &mut *orbit,
                t,
                gpu.as_deref_mut(),
                ship,
                size,
                precision,
                editable,
            );
        });
    };
    if beside {
        ui.horizontal_top(|ui| {
            for &order in orders {
                one(ui, order);
            }
        });
    } else {
        for &order in orders {
            one(ui, order);
        }
    }
    let p = theme::of(ui);
    ui.add_enabled_ui(editable, |ui| {
        ui.horizontal_wrapped(|ui| {
            views3d::reset_button(
                ui,
                true,
                orbit,
                DEFAULT_VIEW,
                "Or press 0 with a view focused; drag beside the rings or use the arrow keys to \
                 turn it, the wheel, a pinch or +/− to zoom",
            );
            ui.checkbox(glm_rings, "GLM's order beside");
        });
    });
    ui.horizontal_wrapped(|ui| {
        widgets::tag(ui, "ring about y: yaw", p.axes[1]);
        widgets::tag(ui, "about x: pitch", p.axes[0]);
        widgets::tag(ui, "about z: roll", p.axes[2]);
        widgets::tag(ui, "near the lock", p.warn);
        widgets::tag(ui, "the ship and its own axes", p.text);
    });
}

fn title(order: EulerOrder) -> String {
    match order {
        EulerOrder::Course => format!("Course: R = {}", order.formula()),
        EulerOrder::GlmVec3 => format!("GLM's quat(vec3(pitch, yaw, roll)) = {}", order.formula()),
    }
}

/// The ring (by its level) whose line or mark is within reach of `px`.
fn grab(
    figure: &Figure,
    clip: wvp_core::glam::DMat4,
    size_px: [u32; 2],
    px: DVec2,
    reach: f64,
) -> Option<RingLevel> {
    let pick = screen::pick(figure, clip, size_px, px, reach, |p| {
        matches!(p.role, Role::Ring { .. } | Role::RingMark { .. })
    })?;
    match figure.primitives.get(pick.primitive)?.role {
        Role::Ring { level, .. } | Role::RingMark { level, .. } => Some(level),
        _ => None,
    }
}

#[allow(clippy::too_many_arguments)]
fn ring_view(
    ui: &mut Ui,
    order: EulerOrder,
    e: EulerAngles,
    angles_deg: &mut [f64; 3],
    orbit: &mut OrbitView,
    t: &mut Transient,
    gpu: Option<&mut Gpu>,
    ship: Option<Ship<'_>>,
    size: Vec2,
    precision: Digits,
    editable: bool,
) {
    widgets::strong_heading(ui, 3, title(order));
    let g = match rings(order, e) {
        Ok(g) => g,
        Err(err) => {
            widgets::error(ui, &format!("The rings cannot be drawn: {err}"));
            return;
        }
    };
    let mut figure = g.figure();
    if let Some(s) = ship {
        figure.push(g.body(s.vertices, s.edges, SHIP_SIZE));
    }
    let cam = camera(orbit, size);
    let clip = match cam.clip_from_world(f64::from(size.x / size.y)) {
        Ok(m) => m,
        Err(err) => {
            widgets::error(ui, &format!("The view's camera is degenerate: {err}"));
            return;
        }
    };
    let before = *orbit;
    let shown = views3d::show(
        ui,
        gpu,
        Id::unique(("gimbal view", order.formula())),
        size,
        &Scene3d {
            figure: &figure,
            clip_from_world: clip,
        },
        editable.then_some((&mut *orbit, DEFAULT_VIEW)),
    );
    shown
        .response
        .widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, view_name(order)));
    crate::a11y::image(ui, &shown.response, view_name(order), || {
        describe::gimbal(&g, &describe::words(precision.decimal))
    });
    if editable {
        let ppp = ui.ctx().pixels_per_point();
        let rect = shown.rect;
        let to_px = |pos: Pos2| {
            let d = (pos - rect.min) * ppp;
            DVec2::new(f64::from(d.x), f64::from(d.y))
        };
        if shown.response.drag_started() {
            let origin = ui.input(|i| i.pointer.press_origin());
            let reach = GRAB_POINTS * f64::from(ppp);
            t.drag = origin.and_then(|o| {
                let px = to_px(o);
                grab(&figure, clip, shown.size_px, px, reach).map(|level| RingDrag {
                    order,
                    level,
                    last_px: px,
                })
            });
        }
        if let Some(drag) = t.drag.as_mut().filter(|d| d.order == order) {
            // The drag turns the ring, not the view.
            *orbit = before;
            if let Some(pos) = shown.response.interact_pointer_pos() {
                let px = to_px(pos);
                let ring = g.ring(drag.level);
                let hit = |px: DVec2| {
                    screen::pixel_ray(clip, px, shown.size_px)
                        .ok()
                        .and_then(|r| r.hit_plane(g.centre, ring.axis))
                };
                if let (Some(from), Some(to)) = (hit(drag.last_px), hit(px))
                    && let Ok(delta) = g.drag_angle(drag.level, from, to)
                {
                    angles_deg[input_index(order, drag.level)] += delta.to_degrees();
                    drag.last_px = px;
                    t.target = None;
                }
            }
            if !shown.response.dragged() {
                t.drag = None;
            }
        }
    }
    lock_status(ui, &g, precision);
}

/// The lock measure in words: how far the outer and inner axes are from parallel, and at the
/// lock the angle that is still determined.
fn lock_status(ui: &mut Ui, g: &Gimbal, p: Digits) {
    let pal = theme::of(ui);
    let [outer, middle, inner] = g.order.angle_names();
    let lock = g.lock;
    let at = num(lock.lock_at.to_degrees(), p.with(0));
    let apart = lock.axis_angle.to_degrees();
    let text = if lock.axis_angle <= LOCKED {
        let sign = if lock.sign > 0.0 { "+" } else { "−" };
        RichText::new(format!(
            "Gimbal lock: at {middle} = {at}° the {outer} and {inner} rings are coplanar, so one \
             degree of freedom is lost: turning either does the same. Only {outer} {sign} \
             {inner} = {}° is determined",
            num(lock.combined.to_degrees(), p)
        ))
        .color(pal.warn)
    } else if lock.locked {
        RichText::new(format!(
            "Nearly locked: the {outer} and {inner} axes are {}° from parallel (coplanar rings \
             at {middle} = {at}°)",
            num(apart, p)
        ))
        .color(pal.warn)
    } else {
        RichText::new(format!(
            "The {outer} and {inner} axes are {}° from parallel; they lock at {middle} = ±90°",
            num(apart, p)
        ))
        .small()
        .weak()
    };
    let r = ui.add(egui::Label::new(text).wrap());
    if lock.locked {
        // Said when the rings lock (or nearly), and when what survives the lock changes.
        crate::a11y::live(ui, &r, egui::accesskit::Live::Polite);
    }
}
