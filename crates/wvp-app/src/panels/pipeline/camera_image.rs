//! The camera image, checked against the tables: the GPU draws the ship through the trace's
//! `gpu.clip_from_object`, and over that picture go the Step V pixel grid, the pixels the
//! tables computed and their coordinates, so the agreement of GPU and tables shows.

use egui::{FontId, Pos2, RichText, Stroke, Ui};
use wvp_core::format::Separator;
use wvp_core::glam::DVec2;
use wvp_core::pipeline::{Trace, VertexTrace};
use wvp_core::scene::PixelY;
use wvp_core::views::camera_image::{Region, camera_image, image_from_step_v_in, zoom};

use crate::theme;
use crate::views3d::{self, Gpu, Scene3d};
use crate::widgets;

/// The view's accessible name (its description follows the trace).
pub const VIEW_NAME: &str = "Camera image";

/// Grid steps in screen pixels, the first that leaves enough room between lines is used.
const STEPS: [f64; 8] = [1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0];

/// Shows the image; returns its rect (for "Save camera image").
pub fn ui(
    ui: &mut Ui,
    t: &Trace,
    vertices: &[VertexTrace],
    zoom_to_ship: &mut bool,
    gpu: Option<&mut Gpu>,
) -> Option<egui::Rect> {
    let p = theme::of(ui);
    ui.horizontal_wrapped(|ui| {
        ui.checkbox(zoom_to_ship, "Zoom to the ship");
        widgets::caption(
            ui,
            &format!(
                "{} × {} screen, its aspect kept",
                t.screen.width, t.screen.height
            ),
        );
    });
    let pixels: Vec<DVec2> = vertices.iter().filter_map(|v| v.pixel).collect();
    let region = if *zoom_to_ship {
        Region::around(&pixels, t.screen, 0.35, 24.0)
    } else {
        Region::whole(t.screen)
    };
    let mut image = camera_image(t);
    // The overlay names the vertices with their coordinates; the figure's own labels would
    // say it twice.
    image.figure.labels.clear();
    let z = match zoom(region, t.screen) {
        Ok(z) => z,
        Err(e) => {
            widgets::error(ui, &format!("The camera image cannot be drawn: {e}"));
            return None;
        }
    };
    let size = region.size();
    let width = ui.available_width().max(160.0);
    let height = (width * (size.y / size.x) as f32).clamp(60.0, 1600.0);
    let shown = views3d::show(
        ui,
        gpu,
        ui.scope_id().with("camera_image"),
        egui::vec2(width, height),
        &Scene3d {
            figure: &image.figure,
            clip_from_world: z * image.clip_from_object,
        },
        None,
    );
    crate::a11y::image(ui, &shown.response, VIEW_NAME, || {
        wvp_core::views::describe::camera_image(t, vertices)
    });
    let rect = shown.rect;
    // The grid and the rings come with the picture (in the next frame when it is pending).
    if !shown.pending {
        overlay(ui, p, t, vertices, region, rect);
    }
    let y_up = t.screen.pixel_y == PixelY::Up;
    let off: Vec<String> = vertices
        .iter()
        .filter(|v| v.pixel.is_none())
        .map(|v| v.name.clone())
        .collect();
    let legend = if off.is_empty() {
        "Rings: the tables' Step V pixels; inside them, the vertices as the GPU drew them"
            .to_string()
    } else {
        format!(
            "Rings: the tables' Step V pixels. No pixel for {} (behind the camera)",
            off.join(", ")
        )
    };
    widgets::caption(ui, &legend);
    ui.label(
        RichText::new(format!(
            "Grid: Step V pixels ({}), pixel centres on the integers",
            if y_up {
                "y up, as the slide's table"
            } else {
                "y down, as the formula"
            }
        ))
        .small()
        .color(p.weak),
    );
    Some(rect)
}

/// The Step V grid, the tables' pixels as rings and their coordinates, over the picture of
/// `region` shown in `rect`.
fn overlay(
    ui: &Ui,
    p: &theme::Palette,
    t: &Trace,
    vertices: &[VertexTrace],
    region: Region,
    rect: egui::Rect,
) {
    let size = region.size();
    let (y_up, h) = (
        t.screen.pixel_y == PixelY::Up,
        f64::from(t.screen.height) - 1.0,
    );
    let painter = ui.painter_at(rect);
    let decimal = crate::number_input::decimal(ui.ctx());
    let to_screen = |px: DVec2| {
        let q = image_from_step_v_in(
            px,
            region,
            [f64::from(rect.width()), f64::from(rect.height())],
        );
        Pos2::new(rect.left() + q.x as f32, rect.top() + q.y as f32)
    };
    // The Step V grid: pixel boundaries (centres are on integers) when a pixel is large enough
    // to see, else every few pixels, with the pixel numbers on the edges.
    let per_px = f64::from(rect.width()) / size.x;
    let step = STEPS
        .iter()
        .copied()
        .find(|s| s * per_px >= 48.0)
        .unwrap_or(500.0);
    let boundaries = per_px >= 10.0;
    let font = FontId::monospace(theme::MIN_TEXT_SIZE);
    let grid = Stroke::new(1.0, p.plot_grid);
    // What the vertices' labels must not cover: the grid's numbers, then the labels placed.
    let mut placed: Vec<egui::Rect> = Vec::new();
    // One family of lines per axis: lines of constant x run down the picture, of constant y
    // across it.
    for axis in [0, 1] {
        let mut v = (region.min[axis] / step).floor() * step;
        while v <= region.max[axis] {
            let at = if boundaries { v + 0.5 } else { v };
            let (mut from, mut to) = (region.min, region.max);
            from[axis] = at;
            to[axis] = at;
            let a = to_screen(from);
            painter.line_segment([a, to_screen(to)], grid);
            if !boundaries || (v / step).round() as i64 % 5 == 0 {
                // y numbered as the chosen convention counts it.
                let shown = if axis == 1 && y_up { h - v } else { v };
                // Zoomed in, the step can be a fraction of a pixel (`12.5`).
                let text = match decimal {
                    Separator::Point => format!("{shown}"),
                    Separator::Comma => format!("{shown}").replace('.', ","),
                };
                let galley = painter.layout_no_wrap(text, font.clone(), p.plot_text);
                let at = a + egui::vec2(2.0, 2.0);
                // Only whole numbers: one cut at the picture's edge would read as another
                // (500 as 50).
                let number = egui::Rect::from_min_size(at, galley.size());
                if rect.contains_rect(number) {
                    placed.push(number);
                    painter.galley(at, galley, p.plot_text);
                }
            }
            v += if boundaries { 1.0 } else { step };
        }
    }
    // The tables' pixels: a ring around where the GPU drew each vertex, the closest pixel's
    // cell when pixels are large, and the coordinates in the chosen convention.
    let shown: Vec<(Pos2, String, [i64; 2])> = vertices
        .iter()
        .filter_map(|v| {
            let (Some(px), Some(shown_px), Some(rounded)) = (
                v.pixel,
                v.pixel_in(t.screen.pixel_y),
                v.pixel_rounded(PixelY::Down),
            ) else {
                return None;
            };
            let text = match decimal {
                Separator::Point => format!("{} ({:.2}, {:.2})", v.name, shown_px.x, shown_px.y),
                Separator::Comma => {
                    let [x, y] =
                        [shown_px.x, shown_px.y].map(|c| format!("{c:.2}").replace('.', ","));
                    format!("{} ({x}; {y})", v.name)
                }
            };
            Some((to_screen(px), text, rounded))
        })
        .collect();
    let rings: Vec<egui::Rect> = shown.iter().map(|(at, ..)| ring_around(*at)).collect();
    for (at, text, rounded) in shown {
        if boundaries {
            let cell = egui::Rect::from_min_max(
                to_screen(DVec2::new(rounded[0] as f64 - 0.5, rounded[1] as f64 - 0.5)),
                to_screen(DVec2::new(rounded[0] as f64 + 0.5, rounded[1] as f64 + 0.5)),
            );
            painter.rect_stroke(
                cell,
                0.0,
                Stroke::new(1.5, p.vertex),
                egui::StrokeKind::Inside,
            );
        }
        painter.circle_stroke(at, RING, Stroke::new(1.5, p.vertex));
        let galley = painter.layout_no_wrap(text, font.clone(), p.vertex);
        let label = label_place(at, galley.size(), rect, &rings, &placed);
        placed.push(label);
        painter.galley(label.min, galley, p.vertex);
    }
}

/// The radius of the ring around a vertex, in points.
const RING: f32 = 9.0;

/// The square the ring around a vertex at `at` takes.
fn ring_around(at: Pos2) -> egui::Rect {
    egui::Rect::from_center_size(at, egui::Vec2::splat(RING * 2.0))
}

/// Where a label of `size` beside the ring at `at` goes: the first of the places around it
/// (right-above, right-below, left-above, left-below, beside, then further out above and
/// below), each moved inside `image` where it sticks out, that overlaps neither another ring
/// nor a label already placed; if every place overlaps something, the one that overlaps least.
fn label_place(
    at: Pos2,
    size: egui::Vec2,
    image: egui::Rect,
    rings: &[egui::Rect],
    placed: &[egui::Rect],
) -> egui::Rect {
    let gap = RING + 2.0;
    let (w, h) = (size.x, size.y);
    let mut candidates = vec![
        Pos2::new(at.x + gap, at.y - gap - h),
        Pos2::new(at.x + gap, at.y + gap),
        Pos2::new(at.x - gap - w, at.y - gap - h),
        Pos2::new(at.x - gap - w, at.y + gap),
        Pos2::new(at.x + gap, at.y - h / 2.0),
        Pos2::new(at.x - gap - w, at.y - h / 2.0),
    ];
    for out in [h + 2.0, 2.0 * (h + 2.0)] {
        for x in [at.x - w / 2.0, at.x + gap, at.x - gap - w] {
            candidates.extend([
                Pos2::new(x, at.y - gap - h - out),
                Pos2::new(x, at.y + gap + out),
            ]);
        }
    }
    let ring = ring_around(at);
    // How much of a place is covered by what it must not hide; its own ring counts too (a place
    // moved inside the image may come back over it).
    let covered = |r: egui::Rect| -> f32 {
        placed
            .iter()
            .chain(rings.iter().filter(|o| **o != ring))
            .chain(std::iter::once(&ring))
            .map(|o| overlap(*o, r))
            .sum()
    };
    let mut best: Option<(f32, egui::Rect)> = None;
    for min in candidates {
        let r = inside(egui::Rect::from_min_size(min, size), image);
        let c = covered(r);
        if c <= 0.0 {
            return r;
        }
        if best.is_none_or(|(b, _)| c < b) {
            best = Some((c, r));
        }
    }
    best.map_or_else(|| egui::Rect::from_min_size(at, size), |(_, r)| r)
}

/// The area `a` and `b` share (0 when they do not overlap).
fn overlap(a: egui::Rect, b: egui::Rect) -> f32 {
    let i = a.intersect(b);
    if i.is_positive() { i.area() } else { 0.0 }
}

/// `r` moved the least distance that puts it inside `image` (its top left corner inside when
/// it is larger than the image).
fn inside(r: egui::Rect, image: egui::Rect) -> egui::Rect {
    // The shift along one axis that brings lo..hi inside min..max, or min to lo when it is longer.
    let shift = |lo: f32, hi: f32, min: f32, max: f32| {
        if lo < min {
            min - lo
        } else if hi > max {
            (max - hi).max(min - lo)
        } else {
            0.0
        }
    };
    r.translate(egui::vec2(
        shift(r.left(), r.right(), image.left(), image.right()),
        shift(r.top(), r.bottom(), image.top(), image.bottom()),
    ))
}

#[cfg(test)]
mod label_tests {
    use super::*;

    #[test]
    fn labels_of_close_vertices_do_not_overlap() {
        let image = egui::Rect::from_min_size(Pos2::ZERO, egui::vec2(400.0, 300.0));
        let size = egui::vec2(150.0, 14.0);
        let at = [
            Pos2::new(100.0, 100.0),
            Pos2::new(130.0, 108.0),
            Pos2::new(110.0, 125.0),
        ];
        let rings: Vec<egui::Rect> = at.iter().map(|p| ring_around(*p)).collect();
        let mut placed = Vec::new();
        for p in at {
            let r = label_place(p, size, image, &rings, &placed);
            assert!(image.contains_rect(r), "{r:?}");
            assert!(
                !placed.iter().any(|q: &egui::Rect| q.intersects(r)),
                "{r:?} {placed:?}"
            );
            placed.push(r);
        }
    }

    /// The slide's four vertices as the camera image shows them by default at 1280 × 800
    /// (zoomed to the ship): before, A's label found no free place inside the image and lay
    /// over C's ring.
    #[test]
    fn the_slides_labels_hide_no_ring_and_no_label() {
        let image = egui::Rect::from_min_max(Pos2::new(927.0, 565.0), Pos2::new(1255.0, 748.0));
        let size = egui::vec2(136.0, 15.0);
        let at = [
            Pos2::new(993.0, 635.0),
            Pos2::new(1044.0, 667.0),
            Pos2::new(1129.0, 625.0),
            Pos2::new(1186.0, 685.0),
        ];
        let rings: Vec<egui::Rect> = at.iter().map(|p| ring_around(*p)).collect();
        let mut placed: Vec<egui::Rect> = Vec::new();
        for p in at {
            let r = label_place(p, size, image, &rings, &placed);
            assert!(image.contains_rect(r), "{r:?}");
            let hides = |o: &egui::Rect| o.intersect(r).is_positive();
            assert!(!placed.iter().any(hides), "{r:?} over a label: {placed:?}");
            assert!(!rings.iter().any(hides), "{r:?} over a ring");
            placed.push(r);
        }
    }

    #[test]
    fn when_nothing_is_free_the_least_covered_place_wins() {
        // A ring in a box just large enough for it and its label: every place overlaps the
        // other ring somewhat; the chosen one is inside and overlaps it less than the first.
        let image = egui::Rect::from_min_size(Pos2::ZERO, egui::vec2(120.0, 60.0));
        let size = egui::vec2(60.0, 14.0);
        let at = Pos2::new(20.0, 30.0);
        let other = egui::Rect::from_center_size(Pos2::new(55.0, 30.0), egui::Vec2::splat(40.0));
        let ring = ring_around(at);
        let r = label_place(at, size, image, &[ring, other], &[]);
        assert!(image.contains_rect(r), "{r:?}");
        let first = inside(
            egui::Rect::from_min_size(Pos2::new(at.x + RING + 2.0, at.y - RING - 2.0 - 14.0), size),
            image,
        );
        // Nothing was free (the least-covered choice is what is tested), and it beats the first.
        assert!(overlap(other, r) > 0.0, "{r:?}");
        assert!(overlap(other, r) < overlap(other, first), "{r:?} {first:?}");
    }

    #[test]
    fn a_label_at_the_right_edge_goes_left() {
        let image = egui::Rect::from_min_size(Pos2::ZERO, egui::vec2(400.0, 300.0));
        let r = label_place(
            Pos2::new(390.0, 150.0),
            egui::vec2(150.0, 14.0),
            image,
            &[],
            &[],
        );
        assert!(r.right() <= 400.0 && r.left() < 390.0, "{r:?}");
    }
}
