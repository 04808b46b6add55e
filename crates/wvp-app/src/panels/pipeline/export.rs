//! Files out of the page: the trace as CSV, the camera image as PNG.

use wvp_core::Trace;
use wvp_core::export::{HEADER, records};
use wvp_core::format::Separator;

use crate::format::csv_separator;

/// The trace as CSV text: the table `wvp trace --format csv` writes.
#[must_use]
pub fn trace_csv(trace: &Trace) -> String {
    trace_csv_in(trace, Separator::Point)
}

/// The trace as CSV text with `decimal` as the decimal separator: with the point, the table
/// `wvp trace --format csv` writes (`,` between cells); with the comma, the numbers have a
/// decimal comma and `;` separates the cells, as spreadsheets in decimal-comma languages read
/// CSV.
#[must_use]
pub fn trace_csv_in(trace: &Trace, decimal: Separator) -> String {
    let delimiter = char::from(csv_separator(decimal));
    let mut out = String::new();
    csv_record(&mut out, HEADER.iter().copied(), delimiter);
    for mut r in records(trace) {
        if decimal == Separator::Comma {
            // The cells after kind, name and stage are numbers ("-0.5", "1e-7") or empty.
            for cell in &mut r[3..] {
                *cell = cell.replace('.', ",");
            }
        }
        csv_record(&mut out, r.iter().map(String::as_str), delimiter);
    }
    out
}

/// One CSV record and its line break, as the `csv` crate writes it (which `wvp trace --format
/// csv` uses; a test compares the two): a field holding the delimiter, a quote or a line break
/// is quoted, its quotes doubled. Written here because the crate is 5 kB of the page's
/// WebAssembly for these few lines.
fn csv_record<'a>(out: &mut String, fields: impl Iterator<Item = &'a str>, delimiter: char) {
    for (i, field) in fields.enumerate() {
        if i > 0 {
            out.push(delimiter);
        }
        if field.contains([delimiter, '"', '\r', '\n']) {
            out.push('"');
            out.push_str(&field.replace('"', "\"\""));
            out.push('"');
        } else {
            out.push_str(field);
        }
    }
    out.push('\n');
}

/// A screenshot on its way from the painter.
pub type PendingShot = std::sync::Arc<std::sync::Mutex<Option<std::sync::Arc<egui::ColorImage>>>>;

/// "Save camera image" between the click and the image.
#[derive(Debug, Clone, Default)]
pub struct Screenshot {
    /// "Save camera image" was chosen.
    pub requested: bool,
    /// The screenshot asked for, once the painter delivers it.
    pub pending: Option<PendingShot>,
}

/// The camera image cut from the page: RGBA8, rows top to bottom.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Image {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Tightly packed RGBA8.
    pub rgba: Vec<u8>,
}

/// What to tell the user when the camera image cannot be saved: it is cut from the page as
/// painted, so it must be on screen, whole.
pub const NOT_IN_VIEW: &str = "Save camera image: the image is saved as the page shows it. Open the \
     Starship pipeline tab and scroll until the whole camera image is in view, then save again";

/// Drives "Save camera image": asks eframe for a screenshot when one was requested, and when it
/// arrives returns the camera image's part of it (at `plot_rect`, in points), or [`NOT_IN_VIEW`]
/// when the image is no longer wholly on screen by then.
pub fn take_screenshot(
    ctx: &egui::Context,
    s: &mut Screenshot,
    plot_rect: Option<egui::Rect>,
) -> Option<Result<Image, &'static str>> {
    if s.requested && s.pending.is_none() {
        s.requested = false;
        let slot = PendingShot::default();
        let (into, repaint) = (slot.clone(), ctx.clone());
        ctx.request_screenshot(move |image| {
            if let Ok(mut into) = into.lock() {
                *into = Some(image);
            }
            repaint.request_repaint();
        });
        s.pending = Some(slot);
        return None;
    }
    let slot = s.pending.as_ref()?;
    let Some(image) = slot.lock().ok()?.take() else {
        // The painter reads the image back when a later frame is submitted (WebGL maps the
        // buffer then): keep frames coming until it arrives, or nothing may come at all.
        ctx.request_repaint();
        return None;
    };
    s.pending = None;
    let Some(rect) = plot_rect else {
        return Some(Err(NOT_IN_VIEW));
    };
    let ppp = ctx.pixels_per_point();
    let [w, h] = image.size;
    let clamp = |v: f32, max: usize| (v * ppp).round().clamp(0.0, max as f32) as usize;
    let (x0, y0) = (clamp(rect.min.x, w), clamp(rect.min.y, h));
    let (x1, y1) = (clamp(rect.max.x, w), clamp(rect.max.y, h));
    if x1 <= x0 || y1 <= y0 {
        return Some(Err(NOT_IN_VIEW));
    }
    let mut rgba = Vec::with_capacity((x1 - x0) * (y1 - y0) * 4);
    for y in y0..y1 {
        for px in &image.pixels[y * w + x0..y * w + x1] {
            rgba.extend_from_slice(&px.to_srgba_unmultiplied());
        }
    }
    Some(Ok(Image {
        width: x1 - x0,
        height: y1 - y0,
        rgba,
    }))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

    /// One pass of `ctx` running `f` (its font texture is not painted anywhere).
    fn run(ctx: &egui::Context, mut f: impl FnMut(&egui::Context)) {
        let mut out = ctx.run_ui(egui::RawInput::default(), |ui| f(ui.ctx()));
        out.textures_delta.clear();
    }

    /// Runs one pass in which the app drives the screenshot; whether a frame was asked for.
    fn pass_asks_for_a_frame(
        ctx: &egui::Context,
        s: &mut Screenshot,
        plot_rect: Option<egui::Rect>,
    ) -> bool {
        run(ctx, |c| {
            assert!(
                take_screenshot(c, s, plot_rect).is_none(),
                "nothing to save yet"
            )
        });
        ctx.has_requested_repaint()
    }

    #[test]
    fn a_screenshot_on_its_way_keeps_frames_coming_until_it_arrives() {
        let ctx = egui::Context::default();
        // Settle the context's own first frames.
        for _ in 0..3 {
            run(&ctx, |_| {});
        }
        assert!(
            !ctx.has_requested_repaint(),
            "an idle context asks for frames"
        );
        let mut s = Screenshot {
            requested: true,
            ..Screenshot::default()
        };
        let rect = Some(egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(4.0, 4.0),
        ));
        assert!(
            pass_asks_for_a_frame(&ctx, &mut s, rect),
            "the request's frame"
        );
        assert!(s.pending.is_some());
        // The painter has not delivered: every pass asks for the next one.
        for _ in 0..3 {
            assert!(
                pass_asks_for_a_frame(&ctx, &mut s, rect),
                "a frame while waiting"
            );
        }
        // Delivered: the next pass cuts the image and asks for nothing more.
        let image = egui::ColorImage::new([8, 8], vec![egui::Color32::RED; 64]);
        *s.pending.as_ref().unwrap().lock().unwrap() = Some(std::sync::Arc::new(image));
        let mut saved = None;
        run(&ctx, |c| saved = take_screenshot(c, &mut s, rect));
        match saved {
            Some(Ok(Image { width, height, .. })) => {
                assert_eq!((width, height), (4, 4));
            }
            _ => panic!("no image to save"),
        }
        assert!(s.pending.is_none());
        run(&ctx, |c| {
            assert!(take_screenshot(c, &mut s, rect).is_none())
        });
        assert!(
            !ctx.has_requested_repaint(),
            "frames asked for after the save"
        );
    }

    /// The page's CSV is the one the `csv` crate writes (the CLI's), also where vertex names
    /// need quoting, under both separators.
    #[test]
    fn the_csv_is_what_the_csv_crate_writes() {
        let mut scene = wvp_core::Scene::starship();
        let names = ["A,1", "B\"q\"", "C;D", "E\nF"];
        for (v, name) in scene.model.vertices.iter_mut().zip(names) {
            for end in scene.model.edges.iter_mut().flatten() {
                if *end == v.name {
                    *end = name.into();
                }
            }
            v.name = name.into();
        }
        let t = wvp_core::trace(&scene).unwrap();
        for decimal in [Separator::Point, Separator::Comma] {
            let mut w = csv::WriterBuilder::new()
                .delimiter(csv_separator(decimal))
                .from_writer(Vec::new());
            w.write_record(HEADER).unwrap();
            for mut r in records(&t) {
                if decimal == Separator::Comma {
                    for cell in &mut r[3..] {
                        *cell = cell.replace('.', ",");
                    }
                }
                w.write_record(&r).unwrap();
            }
            let expected = String::from_utf8(w.into_inner().unwrap()).unwrap();
            assert_eq!(trace_csv_in(&t, decimal), expected);
            let quoted = match decimal {
                Separator::Point => "\"A,1\"",
                Separator::Comma => "\"C;D\"",
            };
            assert!(expected.contains(quoted) && expected.contains("\"B\"\"q\"\"\""));
        }
    }

    #[test]
    fn the_csv_reads_back_as_the_trace() {
        let t = wvp_core::trace(&wvp_core::Scene::starship()).unwrap();
        let text = trace_csv(&t);
        let mut r = csv::Reader::from_reader(text.as_bytes());
        assert_eq!(r.headers().unwrap(), HEADER.as_slice());
        let rows: Vec<csv::StringRecord> = r.records().map(Result::unwrap).collect();
        let a_clip = rows
            .iter()
            .find(|x| &x[1] == "A" && &x[2] == "clip")
            .unwrap();
        let w: f64 = a_clip[6].parse().unwrap();
        assert!((w - t.vertex("A").unwrap().clip.w).abs() < 1e-15);
        assert_eq!(trace_csv_in(&t, Separator::Point), text);
    }

    #[test]
    fn under_the_decimal_comma_the_csv_has_semicolons_and_commas() {
        let t = wvp_core::trace(&wvp_core::Scene::starship()).unwrap();
        let text = trace_csv_in(&t, Separator::Comma);
        assert_eq!(text.lines().next(), Some("kind;name;stage_or_row;x;y;z;w"));
        assert!(
            text.contains("\nvertex;A;local;0,0;0,0;-2,0;1,0\n"),
            "{text}"
        );
        let mut r = csv::ReaderBuilder::new()
            .delimiter(b';')
            .from_reader(text.as_bytes());
        let rows: Vec<csv::StringRecord> = r.records().map(Result::unwrap).collect();
        let a_pixel = rows
            .iter()
            .find(|x| &x[1] == "A" && &x[2] == "pixel")
            .unwrap();
        let x = wvp_core::format::parse_number(&a_pixel[3], Separator::Comma).unwrap();
        assert!((x - t.vertex("A").unwrap().pixel.unwrap().x).abs() < 1e-12);
        assert!(a_pixel[3].contains(','), "{}", &a_pixel[3]);
        // Every number cell reads back under the comma, and none holds a point.
        for row in &rows {
            for cell in row.iter().skip(3).filter(|c| !c.is_empty()) {
                assert!(!cell.contains('.'), "{cell}");
                assert!(
                    wvp_core::format::parse_number(cell, Separator::Comma).is_ok(),
                    "{cell}"
                );
            }
        }
    }
}
