//! Being a good guest on a course page: what the embedding page needs to know about the last
//! frame to route its keyboard and wheel events (the web entry reads [`PageInput`]).
//!
//! - The mouse wheel scrolls the host page unless the pointer is over an area of the explorer
//!   that can itself scroll further that way (a scroll area), or over a 3D view that zooms with
//!   it (a focused view, or any view with Ctrl).
//! - Tab past the last control, or Shift+Tab past the first, leaves the explorer instead of
//!   wrapping around inside it.
//! - One finger scrolls the page rather than dragging what it starts on ([`TouchGate`]).
//! - The panels' splitters move with the keyboard too ([`splitter`]).

use egui::{Id, Pos2, Rect, Ui, Vec2};

pub mod splitter;
mod touch;

pub use touch::{TOUCH_SLOP, TouchGate, set_touch_pointer};

/// An area that consumes the wheel: where it is and how far it can still scroll.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelZone {
    /// Its rect, in points.
    pub rect: Rect,
    /// How far it can scroll towards the top/left (positive) and the bottom/right (positive).
    /// A zoomable view can always "scroll": infinite both ways.
    pub room_before: Vec2,
    /// See [`Self::room_before`].
    pub room_after: Vec2,
    /// What the area does with the wheel.
    pub kind: ZoneKind,
}

/// What an area that takes the wheel does with it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ZoneKind {
    /// It scrolls (while it has room that way); Ctrl + wheel is left to the browser's zoom.
    #[default]
    Scroll,
    /// A 3D view: Ctrl + wheel zooms it, and a plain wheel too once it has the keyboard focus
    /// (otherwise the page around it scrolls).
    Zoom {
        /// The view has the keyboard focus.
        focused: bool,
    },
}

/// Where the keyboard focus is among the explorer's controls.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FocusPlace {
    /// No control has the focus.
    #[default]
    None,
    /// The first control in Tab order.
    First,
    /// The last control in Tab order.
    Last,
    /// The only control.
    Only,
    /// Any other control.
    Between,
}

/// What the page's event handlers need to know, updated after each frame.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PageInput {
    /// Areas that consume the wheel, innermost last.
    pub zones: Vec<WheelZone>,
    /// The pointer, in points, if it is over the explorer.
    pub pointer: Option<Pos2>,
    /// Where the keyboard focus is.
    pub focus: FocusPlace,
}

impl PageInput {
    /// Whether a wheel event of `delta` (egui's sign: positive scrolls towards the top/left),
    /// with Ctrl (or Cmd) held when `zoom`, belongs to the explorer; otherwise the host page
    /// should scroll (or the browser zoom).
    #[must_use]
    pub fn wants_wheel(&self, delta: Vec2, zoom: bool) -> bool {
        let Some(p) = self.pointer else {
            return false;
        };
        self.zones.iter().any(|z| {
            z.rect.contains(p)
                && match z.kind {
                    ZoneKind::Zoom { focused } => zoom || focused,
                    ZoneKind::Scroll => {
                        let can = |d: f32, before: f32, after: f32| {
                            (d > 0.0 && before > 0.5) || (d < 0.0 && after > 0.5)
                        };
                        !zoom
                            && (can(delta.y, z.room_before.y, z.room_after.y)
                                || can(delta.x, z.room_before.x, z.room_after.x))
                    }
                }
        })
    }

    /// Whether Tab (or Shift+Tab with `backwards`) should move the focus out of the explorer.
    #[must_use]
    pub fn tab_leaves(&self, backwards: bool) -> bool {
        match self.focus {
            FocusPlace::Only => true,
            FocusPlace::Last => !backwards,
            FocusPlace::First => backwards,
            FocusPlace::None | FocusPlace::Between => false,
        }
    }
}

fn zones_id() -> Id {
    Id::unique("wvp-wheel-zones")
}

/// Forgets last frame's zones; call at the start of a frame.
pub fn begin_frame(ctx: &egui::Context) {
    ctx.data_mut(|d| d.remove_temp::<Vec<WheelZone>>(zones_id()));
}

/// Records an area that consumes the wheel this frame.
pub fn add_zone(ctx: &egui::Context, zone: WheelZone) {
    ctx.data_mut(|d| {
        d.get_temp_mut_or_default::<Vec<WheelZone>>(zones_id())
            .push(zone);
    });
}

/// Records a view that zooms with Ctrl + wheel, and with the plain wheel while `focused`.
pub fn add_zoom_zone(ctx: &egui::Context, rect: Rect, focused: bool) {
    add_zone(
        ctx,
        WheelZone {
            rect,
            room_before: Vec2::splat(f32::INFINITY),
            room_after: Vec2::splat(f32::INFINITY),
            kind: ZoneKind::Zoom { focused },
        },
    );
}

/// A scroll area that scrolls vertically, recorded as a wheel zone.
pub fn scroll_vertical<R>(
    ui: &mut Ui,
    id: impl egui::AsIdSalt,
    add: impl FnOnce(&mut Ui) -> R,
) -> R {
    scroll(ui, egui::Vec2b::new(false, true), id, add)
}

/// A scroll area that scrolls sideways (a wide table), recorded as a wheel zone; the first of a
/// frame is where "Skip to the tables" goes unless a table section came before.
pub fn scroll_horizontal<R>(
    ui: &mut Ui,
    id: impl egui::AsIdSalt,
    add: impl FnOnce(&mut Ui) -> R,
) -> R {
    crate::skip::mark_next(ui, crate::skip::Target::Tables);
    scroll(ui, egui::Vec2b::new(true, false), id, add)
}

/// Shows a scroll area in the `directions` and records it as a wheel zone with the room it
/// has left in those directions.
pub fn scroll<R>(
    ui: &mut Ui,
    directions: egui::Vec2b,
    id: impl egui::AsIdSalt,
    add: impl FnOnce(&mut Ui) -> R,
) -> R {
    // A vertical bar that came and went would change the width, and so the height of content
    // that wraps or keeps an aspect ratio: it would flicker from frame to frame. Vertical bars
    // are always shown (a student also sees at once that the page goes on).
    let visibility = if directions.y {
        egui::scroll_area::ScrollBarVisibility::AlwaysVisible
    } else {
        egui::scroll_area::ScrollBarVisibility::VisibleWhenNeeded
    };
    let out = egui::ScrollArea::new(directions)
        .id_salt(id)
        .scroll_bar_visibility(visibility)
        .show(ui, |ui| {
            let before = widgets_so_far(ui);
            let r = add(ui);
            bring_focus_into_view(ui, before);
            r
        });
    let offset = out.state.clamped_offset();
    let viewport = out.inner_rect.size();
    let max = (out.content_size - viewport).max(Vec2::ZERO);
    let pick = |v: Vec2| {
        Vec2::new(
            if directions.x { v.x } else { 0.0 },
            if directions.y { v.y } else { 0.0 },
        )
    };
    // In a direction it does not scroll, the area is as large as its content.
    let size = Vec2::new(
        if directions.x {
            viewport.x
        } else {
            viewport.x.max(out.content_size.x)
        },
        if directions.y {
            viewport.y
        } else {
            viewport.y.max(out.content_size.y)
        },
    );
    add_zone(
        ui.ctx(),
        WheelZone {
            rect: Rect::from_min_size(out.inner_rect.min, size),
            room_before: pick(offset),
            room_after: pick(max - offset),
            kind: ZoneKind::Scroll,
        },
    );
    out.inner
}

/// How many widgets of `ui`'s layer were made so far this pass, when a control may gain the
/// focus in this pass (one has it or a key was pressed); otherwise `None`, at no cost.
fn widgets_so_far(ui: &Ui) -> Option<usize> {
    let ctx = ui.ctx();
    let may_gain = ctx.memory(|m| m.focused().is_some())
        || ctx.input(|i| {
            i.events
                .iter()
                .any(|e| matches!(e, egui::Event::Key { .. }))
        });
    may_gain.then(|| {
        let layer = ui.layer_id();
        ctx.viewport(|vp| vp.this_pass.widgets.get_layer(layer).count())
    })
}

/// Scrolls the area `ui` is the content of so that the control that gained the keyboard focus
/// in this pass is in sight, when it is one of the widgets made after the first `before`
/// (inside this area). The innermost area scrolls first: a table's sideways area, then the page.
fn bring_focus_into_view(ui: &Ui, before: Option<usize>) {
    let Some(before) = before else {
        return;
    };
    let ctx = ui.ctx();
    let Some(id) = ctx.memory(|m| m.focused()) else {
        return;
    };
    if ctx.memory(|m| m.had_focus_last_frame(id)) {
        return;
    }
    let layer = ui.layer_id();
    let rect = ctx.viewport(|vp| {
        vp.this_pass
            .widgets
            .get_layer(layer)
            .skip(before)
            .find(|w| w.id == id)
            .map(|w| w.rect)
    });
    if let Some(rect) = rect {
        // A margin, so the focus ring shows whole.
        ui.scroll_to_rect(rect.expand(FOCUS_MARGIN), None);
    }
}

/// The room kept around a control scrolled into sight, points.
const FOCUS_MARGIN: f32 = 8.0;

/// Draws the keyboard focus indicator around the focused control, over everything in its layer:
/// a ring of the accent colour with a gap of the page's background between it and the control,
/// so that it has the contrast of the accent on the page (at least 3:1, see the theme's tests)
/// whatever the control's own fill, and a selected tab with the focus looks unlike one without.
pub fn paint_focus_ring(ctx: &egui::Context) {
    let Some(id) = ctx.memory(|m| m.focused()) else {
        return;
    };
    let Some(w) = ctx.viewport(|vp| vp.this_pass.widgets.get(id).copied()) else {
        return;
    };
    if !w.interact_rect.is_positive() {
        return;
    }
    let dark = ctx.global_style().visuals.dark_mode;
    let p = crate::theme::palette(dark);
    let rect = w.rect;
    // Clipped where the control is (a scroll area's edge), plus the ring's own width.
    let clip = w.interact_rect.expand(RING_GAP + RING_WIDTH + 1.0);
    let painter = ctx.layer_painter(w.layer_id).with_clip_rect(clip);
    let radius = 4.0;
    painter.rect_stroke(
        rect,
        radius,
        egui::Stroke::new(RING_GAP, p.panel),
        egui::StrokeKind::Outside,
    );
    painter.rect_stroke(
        rect.expand(RING_GAP),
        radius + RING_GAP,
        egui::Stroke::new(RING_WIDTH, p.accent),
        egui::StrokeKind::Outside,
    );
}

/// The width of the focus ring, points.
pub const RING_WIDTH: f32 = 2.0;

/// The gap between a control and its focus ring, points.
pub const RING_GAP: f32 = 1.5;

/// The state after a frame: the zones recorded, the pointer and the focus.
#[must_use]
pub fn end_frame(ctx: &egui::Context) -> PageInput {
    let zones = ctx.data(|d| d.get_temp::<Vec<WheelZone>>(zones_id()).unwrap_or_default());
    let pointer = ctx.input(|i| i.pointer.latest_pos());
    let focused = ctx.memory(|m| m.focused());
    let focus = focused.map_or(FocusPlace::None, |id| {
        let order = tab_order(ctx);
        match (order.first(), order.last()) {
            (Some(first), Some(last)) if *first == id && *last == id => FocusPlace::Only,
            (Some(first), _) if *first == id => FocusPlace::First,
            (_, Some(last)) if *last == id => FocusPlace::Last,
            _ => FocusPlace::Between,
        }
    });
    PageInput {
        zones,
        pointer,
        focus,
    }
}

/// Tab order: the order in which widgets interested in focus were added this pass, the
/// focusable widgets of the page's layer.
fn tab_order(ctx: &egui::Context) -> Vec<Id> {
    ctx.viewport(|vp| {
        vp.this_pass
            .widgets
            .get_layer(egui::LayerId::background())
            .filter(|w| w.enabled && w.sense.is_focusable())
            .map(|w| w.id)
            .collect()
    })
}

/// Whether this frame's input has Shift+Tab while no control has the focus (coming in
/// backwards). egui then focuses the last control of the previous pass, which is not the last
/// one if parts of the page were skipped in it (see [`section`]): call [`focus_last`] at the end
/// of the frame.
#[must_use]
pub fn shift_tab_from_nothing(ctx: &egui::Context) -> bool {
    ctx.memory(|m| m.focused().is_none())
        && ctx.input(|i| {
            i.events.iter().any(|e| {
                matches!(e, egui::Event::Key { key: egui::Key::Tab, pressed: true, modifiers, .. }
                    if modifiers.shift_only())
            })
        })
}

/// Gives the focus to the last control of this pass (see [`shift_tab_from_nothing`]).
pub fn focus_last(ctx: &egui::Context) {
    if let Some(last) = tab_order(ctx).last().copied() {
        ctx.memory_mut(|m| m.request_focus(last));
    }
}

/// A part of a scrolling page that is laid out only where it can be seen: when it lies well
/// outside the visible area, the space it took when last laid out (at the same width) is kept
/// for it and nothing in it is laid out, painted or rendered. Text layout and the 3D views of
/// parts of the page no one sees would otherwise cost most of each frame.
///
/// A part that has never been laid out is skipped only when it starts below the visible area
/// (so the first frame lays out what can be seen, and no more); its space is a guess until it
/// comes into sight. Every part is laid out when something has the keyboard focus or a key was
/// pressed (Tab order and focus need every control) and when a screen reader listens
/// (AccessKit on); a part out of sight is then laid out without being painted (its `Ui` at
/// opacity 0, [`crate::widgets::unseen`]), so that the widgets that only paint text skip laying
/// it out. Returns what `add` returned, or `None` when the part was skipped.
pub fn section<R>(ui: &mut Ui, id_salt: &str, add: impl FnOnce(&mut Ui) -> R) -> Option<R> {
    // The generic part is only the call of `add`: one copy of the rest for every section.
    let plan = section_plan(ui, id_salt)?;
    // Its own id, so that the ids inside do not depend on which parts before it were skipped.
    let out = ui.scope_builder(egui::UiBuilder::new().id_salt(plan.id), add);
    section_done(ui, &plan, out.response.rect);
    Some(out.inner)
}

/// How [`section`] lays a part out.
struct SectionPlan {
    id: Id,
    width: f32,
    /// Out of sight but laid out: the opacity of the enclosing `Ui`, set to 0 meanwhile so that
    /// the part's `Ui` inherits it.
    unseen: Option<f32>,
}

/// Whether a section is laid out (see [`section`]), and how; `None` when it is skipped (its
/// space kept).
fn section_plan(ui: &mut Ui, id_salt: &str) -> Option<SectionPlan> {
    if TABLE_SECTIONS.contains(&id_salt) {
        crate::skip::mark_next(ui, crate::skip::Target::Tables);
    }
    let id = ui.scope_id().with(("wvp-section", id_salt));
    let width = ui.available_width();
    let known: Option<Vec2> = ui.data(|d| d.get_temp(id));
    // A little overscan: what a wheel step brings in is ready.
    let clip = ui.clip_rect();
    let seen = clip.expand2(Vec2::new(0.0, OVERSCAN));
    let top = ui.cursor().min.y;
    let out_of_sight = match known {
        Some(size) if (size.x - width).abs() < 0.5 => {
            let rect = Rect::from_min_size(ui.cursor().min, Vec2::new(width, size.y));
            (!seen.intersects(rect)).then_some(size.y)
        }
        // Never laid out at this width: certainly out of sight when it starts below what is
        // seen; its space is a guess until it is laid out.
        other => (top > seen.bottom()).then(|| other.map_or(GUESSED_HEIGHT, |s| s.y)),
    };
    let unseen = match out_of_sight {
        Some(height) if may_skip(ui, id) => {
            ui.allocate_space(Vec2::new(width, height));
            return None;
        }
        Some(_) => {
            let opacity = ui.opacity();
            ui.set_opacity(0.0);
            Some(opacity)
        }
        None => None,
    };
    Some(SectionPlan { id, width, unseen })
}

/// After a section was laid out at `rect`: its size kept, the opacity given back.
fn section_done(ui: &mut Ui, plan: &SectionPlan, rect: Rect) {
    if let Some(opacity) = plan.unseen {
        ui.set_opacity(opacity);
    }
    ui.data_mut(|d| d.insert_temp(plan.id, Vec2::new(plan.width, rect.height())));
}

/// The sections that open a tab's tables (the pipeline's Step I, the Euler tab's numbers), for
/// "Skip to the tables".
const TABLE_SECTIONS: [&str; 2] = ["step 1", "numbers"];

/// How far beyond the visible area, in points, [`section`] still lays parts out.
const OVERSCAN: f32 = 64.0;

/// The space [`section`] keeps for a part below the visible area that has not been laid out.
const GUESSED_HEIGHT: f32 = 400.0;

/// Whether parts of the page may be skipped this frame (see [`section`]).
fn may_skip(ui: &Ui, id: Id) -> bool {
    let ctx = ui.ctx();
    ctx.memory(|m| m.focused().is_none())
        && !ctx.input(|i| {
            i.events
                .iter()
                .any(|e| matches!(e, egui::Event::Key { .. } | egui::Event::Text(_)))
        })
        // Only a context that builds the accessibility tree gives a node builder.
        && ctx.accesskit_node_builder(id, |_| ()).is_none()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn zone(before: f32, after: f32) -> WheelZone {
        WheelZone {
            rect: Rect::from_min_size(Pos2::ZERO, Vec2::splat(100.0)),
            room_before: Vec2::new(0.0, before),
            room_after: Vec2::new(0.0, after),
            kind: ZoneKind::Scroll,
        }
    }

    #[test]
    fn the_wheel_goes_to_the_explorer_only_where_it_can_scroll_that_way() {
        let mut p = PageInput {
            zones: vec![zone(0.0, 300.0)],
            pointer: Some(Pos2::new(50.0, 50.0)),
            focus: FocusPlace::None,
        };
        let down = Vec2::new(0.0, -40.0);
        let up = Vec2::new(0.0, 40.0);
        assert!(p.wants_wheel(down, false), "room below: the area scrolls");
        assert!(
            !p.wants_wheel(up, false),
            "at the top: the host page scrolls"
        );
        assert!(
            !p.wants_wheel(down, true),
            "Ctrl + wheel over a scroll area: the browser zooms"
        );
        p.zones = vec![zone(300.0, 0.0)];
        assert!(
            !p.wants_wheel(down, false),
            "at the bottom: the host page scrolls"
        );
        p.pointer = Some(Pos2::new(150.0, 50.0));
        p.zones = vec![zone(300.0, 300.0)];
        assert!(
            !p.wants_wheel(up, false),
            "outside every area: the host page scrolls"
        );
        p.pointer = None;
        assert!(!p.wants_wheel(up, false));
    }

    #[test]
    fn a_view_takes_the_wheel_only_when_focused_or_with_ctrl() {
        let view = |focused| WheelZone {
            rect: Rect::from_min_size(Pos2::ZERO, Vec2::splat(100.0)),
            room_before: Vec2::splat(f32::INFINITY),
            room_after: Vec2::splat(f32::INFINITY),
            kind: ZoneKind::Zoom { focused },
        };
        let mut p = PageInput {
            zones: vec![view(false)],
            pointer: Some(Pos2::new(50.0, 50.0)),
            focus: FocusPlace::None,
        };
        let down = Vec2::new(0.0, -40.0);
        assert!(!p.wants_wheel(down, false), "unfocused: the page scrolls");
        assert!(p.wants_wheel(down, true), "Ctrl + wheel zooms the view");
        p.zones = vec![view(true)];
        assert!(p.wants_wheel(down, false), "focused: the wheel zooms it");
        // An unfocused view at the bottom of a scrolled area: the host page scrolls.
        p.zones = vec![zone(300.0, 0.0), view(false)];
        assert!(!p.wants_wheel(down, false));
        assert!(
            p.wants_wheel(Vec2::new(0.0, 40.0), false),
            "the area scrolls back up"
        );
    }

    #[test]
    fn tab_leaves_from_the_ends_only() {
        let at = |focus| PageInput {
            focus,
            ..PageInput::default()
        };
        assert!(at(FocusPlace::Last).tab_leaves(false));
        assert!(!at(FocusPlace::Last).tab_leaves(true));
        assert!(at(FocusPlace::First).tab_leaves(true));
        assert!(!at(FocusPlace::First).tab_leaves(false));
        assert!(at(FocusPlace::Only).tab_leaves(false));
        assert!(!at(FocusPlace::Between).tab_leaves(false));
        assert!(!at(FocusPlace::None).tab_leaves(false));
    }

    /// Ten parts of 100 points in a 200-point scroll area, each counting its layouts.
    fn page_of_parts(ctx: &egui::Context, laid_out: &mut [u32; 10], focus: bool) -> f32 {
        let mut content = 0.0;
        let input = egui::RawInput {
            screen_rect: Some(Rect::from_min_size(Pos2::ZERO, Vec2::new(300.0, 200.0))),
            ..Default::default()
        };
        let mut out = ctx.run_ui(input, |ui| {
            let out = egui::ScrollArea::vertical().show(ui, |ui| {
                for (i, n) in laid_out.iter_mut().enumerate() {
                    section(ui, &format!("part {i}"), |ui| {
                        *n += 1;
                        let (_, r) =
                            ui.allocate_exact_size(Vec2::new(100.0, 100.0), egui::Sense::click());
                        if focus && i == 0 {
                            r.request_focus();
                        }
                    });
                }
            });
            content = out.content_size.y;
        });
        out.textures_delta.clear();
        content
    }

    #[test]
    fn parts_out_of_sight_are_not_laid_out_but_keep_their_space() {
        let ctx = egui::Context::default();
        let mut laid_out = [0; 10];
        let first = page_of_parts(&ctx, &mut laid_out, false);
        // The 200-point viewport and the overscan below it: parts 0, 1 and 2; the others
        // get a guessed height.
        assert_eq!(laid_out, [1, 1, 1, 0, 0, 0, 0, 0, 0, 0]);
        let guessed = 3.0 * 100.0 + 7.0 * GUESSED_HEIGHT;
        assert!(first >= guessed, "{first}");
        page_of_parts(&ctx, &mut laid_out, false);
        assert_eq!(
            laid_out,
            [2, 2, 2, 0, 0, 0, 0, 0, 0, 0],
            "the same parts next frame"
        );
        // With a control focused, everything is laid out (Tab order needs it), and then the
        // space kept for each part is its own.
        let mut again = [0; 10];
        page_of_parts(&ctx, &mut again, true);
        page_of_parts(&ctx, &mut again, true);
        assert_eq!(again, [2; 10]);
        ctx.memory_mut(|m| {
            if let Some(id) = m.focused() {
                m.surrender_focus(id);
            }
        });
        let mut after = [0; 10];
        let known = page_of_parts(&ctx, &mut after, false);
        assert_eq!(after, [1, 1, 1, 0, 0, 0, 0, 0, 0, 0]);
        assert!((known - 10.0 * 100.0).abs() < 10.0 * 10.0, "{known}");
    }
}
