//! The semantics egui does not emit by itself, in one place for the panels: headings with
//! levels, tables with rows, cells and headers, the tab list, images with a description, live
//! regions and the announcer of what an edit changed.
//!
//! Everything here writes AccessKit nodes through [`egui::Context::accesskit_node_builder`],
//! which does nothing (and calls no closure) when AccessKit is off: the page then pays one
//! lookup per call and formats no text. A caller that would build a string first asks [`on`],
//! or passes a closure.
//!
//! Nodes that egui has no widget for (a table's row, a cell, the announcer) are given one with
//! [`Ui::interact`] and [`egui::Sense::hover`], only when AccessKit is on: that places them in
//! the tree under the `Ui` they belong to, and changes nothing of the layout.

use egui::accesskit::{Live, Node, Role};
use egui::{Id, Rect, Response, Sense, Ui};

/// Whether this frame builds an AccessKit tree (and `ui` is visible in it).
#[must_use]
pub fn on(ui: &Ui) -> bool {
    ui.ctx()
        .accesskit_node_builder(ui.unique_id(), |_| ())
        .is_some()
}

/// Writes the node of `id`, creating it if egui made none; nothing when AccessKit is off.
pub fn set(ui: &Ui, id: Id, fill: impl FnOnce(&mut Node)) {
    ui.ctx().accesskit_node_builder(id, fill);
}

fn bounds(rect: Rect) -> egui::accesskit::Rect {
    egui::accesskit::Rect {
        x0: rect.min.x.into(),
        y0: rect.min.y.into(),
        x1: rect.max.x.into(),
        y1: rect.max.y.into(),
    }
}

/// A node of its own at `rect`, a child of `ui`'s node: for what egui draws without a widget.
pub fn node_at(ui: &Ui, id: Id, rect: Rect, fill: impl FnOnce(&mut Node)) {
    if !on(ui) {
        return;
    }
    ui.interact(rect, id, Sense::hover());
    set(ui, id, |n| {
        n.set_bounds(bounds(rect));
        fill(n);
    });
}

/// Makes a label's node a heading of `level` (1 for a tab's title, 2 for a section, 3 within
/// one), named by its text.
pub fn heading(ui: &Ui, label: &Response, level: usize) {
    set(ui, label.id, |n| {
        n.set_role(Role::Heading);
        n.set_level(level);
        // A label keeps its text as its value; a heading is named by it.
        if let Some(text) = n.value().map(str::to_owned) {
            n.set_label(text);
            n.clear_value();
        }
    });
}

/// A heading that the page does not print (the tab bar shows it already): a level-1 heading
/// node at the top of `ui`, named `text`.
pub fn title(ui: &Ui, text: &str) {
    let at = ui.max_rect().left_top();
    node_at(
        ui,
        ui.unique_id().with("a11y title"),
        Rect::from_min_size(at, egui::Vec2::ZERO),
        |n| {
            n.set_role(Role::Heading);
            n.set_level(1);
            n.set_label(text);
        },
    );
}

/// The tab's content: `ui` becomes the tab panel that the selected tab controls
/// ([`tab_list`]); with `title`, a level-1 heading the page does not print starts it (for a
/// tab whose first printed heading is a section's).
///
/// The panel is not named: its tab names it, and a second node named as the tab would make
/// "the node named Starship pipeline" ambiguous.
pub fn tab_panel(ui: &Ui, title: Option<&str>) {
    if !on(ui) {
        return;
    }
    set(ui, ui.unique_id(), |n| n.set_role(Role::TabPanel));
    if let Some(t) = title {
        self::title(ui, t);
    }
    let panel = ui.unique_id();
    ui.ctx()
        .data_mut(|d| d.insert_temp(Id::unique(TAB_PANEL), panel));
}

const TAB_PANEL: &str = "a11y tab panel";

/// The tabs of the tab bar, each a [`Role::Tab`] with its selected state, gathered under one
/// [`Role::TabList`] node in `ui` (the row they were added to), in their place among its
/// children; the selected one controls the tab panel ([`tab_panel`], last frame's).
pub fn tab_list(ui: &Ui, name: &str, tabs: &[(&Response, bool)]) {
    if !on(ui) || tabs.is_empty() {
        return;
    }
    let ids: Vec<egui::accesskit::NodeId> = tabs.iter().map(|(r, _)| r.id.accesskit_id()).collect();
    let panel = ui.ctx().data(|d| d.get_temp::<Id>(Id::unique(TAB_PANEL)));
    for (i, (r, selected)) in tabs.iter().enumerate() {
        set(ui, r.id, |n| {
            n.set_role(Role::Tab);
            n.clear_toggled();
            n.set_selected(*selected);
            n.set_position_in_set(i + 1);
            n.set_size_of_set(tabs.len());
            if *selected && let Some(p) = panel {
                n.set_controls(vec![p.accesskit_id()]);
            }
        });
    }
    let rect = tabs
        .iter()
        .map(|(r, _)| r.rect)
        .fold(Rect::NOTHING, |a, b| a.union(b));
    let list = ui.unique_id().with("a11y tab list");
    node_at(ui, list, rect, |n| {
        n.set_role(Role::TabList);
        n.set_label(name);
        n.set_children(ids.clone());
    });
    // `node_at` appended the list to the row's children: it takes the place of the first tab,
    // and the tabs leave the row for it.
    let list = list.accesskit_id();
    set(ui, ui.unique_id(), |n| {
        let mut children = n.children().to_vec();
        let first = children.iter().position(|c| ids.contains(c));
        children.retain(|c| !ids.contains(c) && *c != list);
        children.insert(first.unwrap_or(children.len()).min(children.len()), list);
        n.set_children(children);
    });
}

/// Names `ui`'s node as a table of `rows` × `columns` with its caption (`name`) and its formula
/// or convention (`description`).
pub fn table(ui: &Ui, name: &str, description: Option<&str>, rows: usize, columns: usize) {
    set(ui, ui.unique_id(), |n| {
        n.set_role(Role::Table);
        n.set_label(name);
        if let Some(d) = description {
            n.set_description(d);
        }
        n.set_row_count(rows);
        n.set_column_count(columns);
    });
}

/// Makes `ui`'s node row `index` of its table.
pub fn row(ui: &Ui, index: usize) {
    set(ui, ui.unique_id(), |n| {
        n.set_role(Role::Row);
        n.set_row_index(index);
    });
}

/// A cell of `role` ([`Role::Cell`], [`Role::RowHeader`], [`Role::ColumnHeader`]) at `rect`,
/// holding `text` as the page shows it, with its row and column.
pub fn cell(ui: &Ui, id: Id, rect: Rect, role: Role, (row, column): (usize, usize), text: &str) {
    node_at(ui, id, rect, |n| fill_cell(n, role, (row, column), text));
}

fn fill_cell(n: &mut Node, role: Role, (row, column): (usize, usize), text: &str) {
    n.set_role(role);
    n.set_row_index(row);
    n.set_column_index(column);
    n.set_label(text);
    n.clear_value();
}

/// A recorded cell: its widget's id and rect, its role and its name (if not its own text).
type Cell = (Id, Rect, Role, Option<String>);

/// A table whose cells egui already made (an `egui::Grid`'s): the cells, row by row, are
/// gathered under row nodes of the grid's `Ui` when [`TableRows::finish`] is called in it.
#[derive(Default)]
pub struct TableRows {
    on: bool,
    rows: Vec<Vec<Cell>>,
}

impl TableRows {
    /// Rows for the grid in `ui`; records nothing when AccessKit is off.
    #[must_use]
    pub fn new(ui: &Ui) -> Self {
        Self {
            on: on(ui),
            rows: vec![Vec::new()],
        }
    }

    /// Whether it records (AccessKit is on).
    #[must_use]
    pub const fn on(&self) -> bool {
        self.on
    }

    /// The next cell of the current row: the widget or `Ui` of `response`, as `role`, named
    /// `text` if given (else by what it holds).
    pub fn push(&mut self, response: &Response, role: Role, text: impl FnOnce() -> Option<String>) {
        if !self.on {
            return;
        }
        if let Some(row) = self.rows.last_mut() {
            row.push((response.id, response.rect, role, text()));
        }
    }

    /// Ends the current row.
    pub fn end_row(&mut self) {
        if self.on {
            self.rows.push(Vec::new());
        }
    }

    /// Makes `ui` (the grid's) the table `name`, its recorded cells its rows' children.
    pub fn finish(mut self, ui: &Ui, name: &str, description: Option<&str>) {
        if !self.on {
            return;
        }
        self.rows.retain(|r| !r.is_empty());
        let columns = self.rows.iter().map(Vec::len).max().unwrap_or(0);
        let cells: Vec<egui::accesskit::NodeId> = self
            .rows
            .iter()
            .flatten()
            .map(|(id, ..)| id.accesskit_id())
            .collect();
        // Cells that had no node (painted numbers) get one under the grid's node here, so
        // they leave it after this.
        for (r, row) in self.rows.iter().enumerate() {
            for (c, (id, rect, role, text)) in row.iter().enumerate() {
                set(ui, *id, |n| {
                    n.set_bounds(bounds(*rect));
                    n.set_role(*role);
                    n.set_row_index(r);
                    n.set_column_index(c);
                    // Named by the text given, else by a label's own text.
                    if let Some(t) = text.clone().or_else(|| n.value().map(str::to_owned)) {
                        n.set_label(t);
                        n.clear_value();
                    }
                });
            }
        }
        // The cells leave the grid's node; the rows take them.
        set(ui, ui.unique_id(), |n| {
            let mut children = n.children().to_vec();
            children.retain(|c| !cells.contains(c));
            n.set_children(children);
        });
        for (r, row) in self.rows.iter().enumerate() {
            let rect = row
                .iter()
                .map(|(_, rect, ..)| *rect)
                .fold(Rect::NOTHING, |a, b| a.union(b));
            let kids: Vec<egui::accesskit::NodeId> =
                row.iter().map(|(id, ..)| id.accesskit_id()).collect();
            node_at(ui, ui.unique_id().with(("a11y row", r)), rect, |n| {
                n.set_role(Role::Row);
                n.set_row_index(r);
                n.set_children(kids);
            });
        }
        table(ui, name, description, self.rows.len(), columns);
    }
}

/// The node of `response` as a 3D view: an image named `name`, described by `describe` (run
/// only when AccessKit is on), e.g. the core's [`wvp_core::views::describe::observer`].
pub fn image(ui: &Ui, response: &Response, name: &str, describe: impl FnOnce() -> String) {
    if !on(ui) {
        return;
    }
    // A view that did not say what it is gets egui's node of a widget (bounds, focus and
    // click actions) first.
    if !ui.ctx().has_accesskit_node(response.id) {
        response.widget_info(|| egui::WidgetInfo::labeled(Role::Image, true, name));
    }
    let text = describe();
    set(ui, response.id, |n| {
        n.set_role(Role::Image);
        n.set_label(name);
        n.set_description(text);
    });
}

/// Makes the node of `response` (a message) a live region: a screen reader says it when it
/// appears or changes, [`Live::Polite`] after what it is saying, [`Live::Assertive`] at once.
pub fn live(ui: &Ui, response: &Response, live: Live) {
    set(ui, response.id, |n| n.set_live(live));
}

/// The shortest time between two announcements while an input is dragged, in seconds.
pub const ANNOUNCE_EVERY: f64 = 1.0;

/// What the announcer says, and what waits to be said.
#[derive(Debug, Clone, Default)]
struct Announcer {
    /// The input edited since the last announcement, in words ("Yaw 30°").
    edited: Option<String>,
    /// The announcement.
    text: String,
    /// When it was made (egui's input time).
    at: Option<f64>,
}

fn announcer_id() -> Id {
    Id::unique("a11y announcer")
}

/// Tells the announcer that an input was edited: `what` names it and its new value as the page
/// shows them ("Yaw 30°"); run only when AccessKit is on.
pub fn edited(ui: &Ui, what: impl FnOnce() -> String) {
    if !on(ui) {
        return;
    }
    let what = what();
    ui.ctx().data_mut(|d| {
        d.get_temp_mut_or_default::<Announcer>(announcer_id())
            .edited = Some(what);
    });
}

/// After the edits of a frame: announces the edited input with `consequence` (the stage
/// table's new pixels; nothing when empty), at most once per [`ANNOUNCE_EVERY`]; an edit within that time waits and
/// is announced, with the consequence of that moment, when it is up.
pub fn announce_edit(ui: &Ui, consequence: impl FnOnce() -> String) {
    if !on(ui) {
        return;
    }
    let ctx = ui.ctx();
    let now = ui.input(|i| i.time);
    let mut a = ctx.data(|d| d.get_temp::<Announcer>(announcer_id()).unwrap_or_default());
    let Some(edited) = a.edited.take() else {
        return;
    };
    if let Some(at) = a.at
        && now - at < ANNOUNCE_EVERY
    {
        ctx.request_repaint_after(std::time::Duration::from_secs_f64(
            (ANNOUNCE_EVERY - (now - at)).max(0.0),
        ));
        a.edited = Some(edited);
    } else {
        let consequence = consequence();
        a.text = if consequence.is_empty() {
            edited
        } else {
            format!("{edited}: {consequence}")
        };
        a.at = Some(now);
        ctx.request_repaint();
    }
    ctx.data_mut(|d| d.insert_temp(announcer_id(), a));
}

/// The announcer's live region, a polite [`Role::Status`] node in `ui` whose name is the last
/// announcement: draw it once per frame, in a place that is always shown.
pub fn announcer(ui: &Ui) {
    if !on(ui) {
        return;
    }
    let text = ui.ctx().data(|d| {
        d.get_temp::<Announcer>(announcer_id())
            .map(|a| a.text)
            .unwrap_or_default()
    });
    let at = ui.min_rect().left_bottom();
    node_at(
        ui,
        announcer_id(),
        Rect::from_min_size(at, egui::Vec2::ZERO),
        |n| {
            n.set_role(Role::Status);
            n.set_live(Live::Polite);
            n.set_label(text);
        },
    );
}

/// The last announcement (empty before the first): what the announcer's node says.
#[must_use]
pub fn announcement(ctx: &egui::Context) -> String {
    ctx.data(|d| {
        d.get_temp::<Announcer>(announcer_id())
            .map(|a| a.text)
            .unwrap_or_default()
    })
}
