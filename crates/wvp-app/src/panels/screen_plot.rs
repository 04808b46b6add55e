//! The slides' scatter-plot chart: the edges on the S_w × S_h frame, each vertex labelled with
//! its pixel coordinates.

use egui::{Align2, FontId, Pos2, Sense, Stroke, Ui, Vec2};
use wvp_core::pipeline::Trace;
use wvp_core::scene::PixelY;

use crate::theme;

/// Draws the plot, filling the available width at the screen's aspect ratio.
pub fn ui(ui: &mut Ui, t: &Trace) {
    let (w, h) = (f64::from(t.screen.width), f64::from(t.screen.height));
    let width = ui.available_width().max(100.0);
    let height = (width * (h / w) as f32).clamp(40.0, 2000.0);
    let (rect, _) = ui.allocate_exact_size(Vec2::new(width, height), Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, theme::BACKGROUND);
    let y_up = t.screen.pixel_y == PixelY::Up;
    // Pixel coordinates to points on the widget: a linear map for drawing only. With y up the
    // chart's origin is at the bottom-left, as on the slide's spreadsheet chart.
    let to_screen = |x: f64, y: f64| {
        let sx = rect.left() + (x / (w - 1.0).max(1.0)) as f32 * rect.width();
        let fy = (y / (h - 1.0).max(1.0)) as f32;
        let sy = if y_up {
            rect.bottom() - fy * rect.height()
        } else {
            rect.top() + fy * rect.height()
        };
        Pos2::new(sx, sy)
    };
    let step = 100.0;
    let mut gx = 0.0;
    while gx <= w {
        painter.line_segment(
            [to_screen(gx, 0.0), to_screen(gx, h - 1.0)],
            Stroke::new(1.0, theme::GRID),
        );
        gx += step;
    }
    let mut gy = 0.0;
    while gy <= h {
        painter.line_segment(
            [to_screen(0.0, gy), to_screen(w - 1.0, gy)],
            Stroke::new(1.0, theme::GRID),
        );
        gy += step;
    }
    painter.rect_stroke(
        rect,
        0.0,
        Stroke::new(1.0, theme::FRAME),
        egui::StrokeKind::Inside,
    );
    let pts: Vec<Option<Pos2>> = t
        .vertices()
        .iter()
        .map(|v| v.pixel_in(t.screen.pixel_y).map(|p| to_screen(p.x, p.y)))
        .collect();
    for [a, b] in &t.edges {
        if let (Some(Some(pa)), Some(Some(pb))) = (pts.get(*a), pts.get(*b)) {
            painter.line_segment([*pa, *pb], Stroke::new(1.5, theme::EDGE));
        }
    }
    let font = FontId::monospace(11.0);
    let mut legend = Vec::new();
    for (v, p) in t.vertices().iter().zip(&pts) {
        match (p, v.pixel_rounded(t.screen.pixel_y)) {
            (Some(p), Some([x, y])) => {
                if rect.expand(1.0).contains(*p) {
                    painter.circle_filled(*p, 3.5, theme::VERTEX);
                    painter.text(
                        *p + Vec2::new(5.0, -3.0),
                        Align2::LEFT_BOTTOM,
                        &v.name,
                        font.clone(),
                        theme::VERTEX,
                    );
                    legend.push((format!("{} ({x}, {y})", v.name), theme::VERTEX));
                } else {
                    legend.push((format!("{} ({x}, {y}) off screen", v.name), theme::WARN));
                }
            }
            _ => legend.push((
                format!("{} behind the camera: no pixel", v.name),
                theme::WARN,
            )),
        }
    }
    let corner = |x: f64, y: f64, align| {
        painter.text(
            to_screen(x, y),
            align,
            format!("({}, {})", x as i64, y as i64),
            FontId::monospace(9.0),
            theme::FRAME,
        );
    };
    let (top, bottom) = if y_up { (h - 1.0, 0.0) } else { (0.0, h - 1.0) };
    corner(0.0, top, Align2::LEFT_TOP);
    corner(w - 1.0, bottom, Align2::RIGHT_BOTTOM);
    ui.horizontal_wrapped(|ui| {
        for (item, colour) in legend {
            ui.label(egui::RichText::new(item).monospace().color(colour));
        }
    });
}
