//! Skip links: the first stops of the Tab order, "Skip to the inputs", "Skip to the tables" and
//! "Skip to the views", shown only while one has the keyboard focus (as a web page's skip links
//! are). Enter or Space moves the focus to the first input, the first table's first control or
//! the first 3D view of the tab, and the page scrolls it into sight (see [`crate::page`]).
//!
//! The panels say where each target starts with [`mark_id`] or [`mark_next`] (the number inputs,
//! the tables' sections and the views do it); on a tab without such a target the link does
//! nothing. The marks are recorded only while a skip link has the focus, so they cost nothing
//! otherwise.

use egui::{Id, LayerId, Ui};

/// Where a skip link goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// The tab's first input.
    Inputs,
    /// The tab's first table (its first control: a Copy menu, a row).
    Tables,
    /// The tab's first 3D view.
    Views,
}

impl Target {
    /// Every target, in the order of the links.
    pub const ALL: [Self; 3] = [Self::Inputs, Self::Tables, Self::Views];

    /// The link's text.
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::Inputs => "Skip to the inputs",
            Self::Tables => "Skip to the tables",
            Self::Views => "Skip to the views",
        }
    }

    const fn index(self) -> usize {
        match self {
            Self::Inputs => 0,
            Self::Tables => 1,
            Self::Views => 2,
        }
    }
}

/// Where a target starts in a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mark {
    /// This control.
    At(Id),
    /// The first focusable control made after the first `n` widgets of `layer`.
    After { layer: LayerId, n: usize },
}

/// The marks of this frame and of the last one, and the links' ids.
#[derive(Debug, Clone, Default)]
struct Marks {
    this: [Option<Mark>; 3],
    last: [Option<Mark>; 3],
    /// Whether a skip link had the focus as this frame began: only then are marks recorded.
    listening: bool,
}

fn marks_id() -> Id {
    Id::unique("wvp-skip-marks")
}

fn link_id(t: Target) -> Id {
    Id::unique("wvp-skip-link").with(t.index())
}

fn record(ctx: &egui::Context, target: Target, mark: impl FnOnce() -> Mark) {
    let wanted = ctx.data(|d| {
        d.get_temp::<Marks>(marks_id())
            .is_some_and(|m| m.listening && m.this[target.index()].is_none())
    });
    if !wanted {
        return;
    }
    // Made outside `data_mut`: a mark may read the context itself.
    let mark = mark();
    ctx.data_mut(|d| {
        let slot = &mut d.get_temp_mut_or_default::<Marks>(marks_id()).this[target.index()];
        if slot.is_none() {
            *slot = Some(mark);
        }
    });
}

/// Marks `id` (a control) as where `target` starts, unless it has started earlier this frame.
pub fn mark_id(ctx: &egui::Context, target: Target, id: Id) {
    record(ctx, target, || Mark::At(id));
}

/// Marks the next focusable control added to `ui` as where `target` starts, unless it has
/// started earlier this frame.
pub fn mark_next(ui: &Ui, target: Target) {
    let layer = ui.layer_id();
    let ctx = ui.ctx();
    record(ctx, target, || Mark::After {
        layer,
        n: ctx.viewport(|vp| vp.this_pass.widgets.get_layer(layer).count()),
    });
}

/// The control a mark of the last frame points to.
fn resolve(ctx: &egui::Context, mark: Mark) -> Option<Id> {
    match mark {
        Mark::At(id) => Some(id),
        Mark::After { layer, n } => ctx.viewport(|vp| {
            vp.prev_pass
                .widgets
                .get_layer(layer)
                .skip(n)
                .find(|w| w.enabled && w.sense.is_focusable())
                .map(|w| w.id)
        }),
    }
}

/// Shows the skip links: call first in the frame, before any other control, so that they are
/// the first stops of the Tab order. Each is drawn only while it has the focus.
pub fn links(ui: &mut Ui) {
    let ctx = ui.ctx().clone();
    let focused = ctx.memory(egui::Memory::focused);
    let on_link = focused.is_some_and(|f| Target::ALL.iter().any(|&t| link_id(t) == f));
    let (last, was_listening) = ctx.data_mut(|d| {
        let m = d.get_temp_mut_or_default::<Marks>(marks_id());
        m.last = std::mem::take(&mut m.this);
        let was = std::mem::replace(&mut m.listening, on_link);
        (m.last, was)
    });
    let font = egui::TextStyle::Button.resolve(ui.style());
    let p = crate::theme::of(ui);
    let at = ui.max_rect().min + egui::vec2(8.0, 8.0);
    for target in Target::ALL {
        let id = link_id(target);
        let has_focus = focused == Some(id);
        // Laid out only while shown: otherwise a link costs an empty widget a frame.
        let galley = has_focus.then(|| {
            ctx.fonts_mut(|f| f.layout_no_wrap(target.label().to_owned(), font.clone(), p.strong))
        });
        let padding = egui::vec2(10.0, 6.0);
        // Out of sight (and out of the pointer's way) until focused: a point at the corner.
        let rect = match &galley {
            Some(g) => egui::Rect::from_min_size(at, g.size() + 2.0 * padding),
            None => egui::Rect::from_min_size(at, egui::Vec2::ZERO),
        };
        let response = ui.interact(rect, id, egui::Sense::click());
        response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Link, true, target.label()));
        if let Some(galley) = galley {
            let painter = ctx.layer_painter(LayerId::new(egui::Order::Foreground, id));
            painter.rect_filled(rect, 4.0, p.panel);
            painter.rect_stroke(
                rect,
                4.0,
                egui::Stroke::new(1.0, p.line),
                egui::StrokeKind::Inside,
            );
            painter.galley(rect.min + padding, galley, p.strong);
        }
        if response.clicked()
            && let Some(to) = last[target.index()].and_then(|m| resolve(&ctx, m))
        {
            ctx.memory_mut(|m| m.request_focus(to));
            // The key that followed the link is spent: an input that takes the focus in this
            // frame must not read it as its own Enter (which would close it again).
            ctx.input_mut(|i| {
                i.consume_key(egui::Modifiers::NONE, egui::Key::Enter);
                i.consume_key(egui::Modifiers::NONE, egui::Key::Space);
            });
            ctx.request_repaint();
        }
    }
    if on_link && !was_listening {
        // The marks of this frame are read in the next one: have it.
        ctx.request_repaint();
    }
}
