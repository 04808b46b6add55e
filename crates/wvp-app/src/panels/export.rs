//! Files out of the page: the trace as CSV, the camera image as PNG.

use wvp_core::Trace;
use wvp_core::export::{HEADER, records};

use super::UiState;
use crate::PageRequest;

/// The trace as CSV text: the table `wvp trace --format csv` writes.
#[must_use]
pub fn trace_csv(trace: &Trace) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    // Writing to memory cannot fail on I/O; a failed record is left out rather than panic.
    let _ = w.write_record(HEADER);
    for r in records(trace) {
        let _ = w.write_record(&r);
    }
    w.into_inner()
        .map(|bytes| String::from_utf8_lossy(&bytes).into_owned())
        .unwrap_or_default()
}

/// A screenshot on its way from the painter.
pub type PendingShot = std::sync::Arc<std::sync::Mutex<Option<std::sync::Arc<egui::ColorImage>>>>;

/// What to tell the user when the camera image cannot be saved: it is cut from the page as
/// painted, so it must be on screen, whole.
pub const NOT_IN_VIEW: &str = "Save camera image: the image is saved as the page shows it. Open the \
     Starship pipeline tab and scroll until the whole camera image is in view, then save again";

/// Drives "Save camera image": asks eframe for a screenshot when one was requested, and when it
/// arrives returns the camera image's part of it as a download, or [`NOT_IN_VIEW`] when the
/// image is no longer wholly on screen by then.
pub fn take_screenshot(
    ctx: &egui::Context,
    s: &mut UiState,
) -> Option<Result<PageRequest, &'static str>> {
    if s.screenshot_requested && s.screenshot.is_none() {
        s.screenshot_requested = false;
        let slot = PendingShot::default();
        let (into, repaint) = (slot.clone(), ctx.clone());
        ctx.request_screenshot(move |image| {
            if let Ok(mut into) = into.lock() {
                *into = Some(image);
            }
            repaint.request_repaint();
        });
        s.screenshot = Some(slot);
        return None;
    }
    let image = s.screenshot.as_ref()?.lock().ok()?.take()?;
    s.screenshot = None;
    let Some(rect) = s.plot_rect else {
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
    Some(Ok(PageRequest::DownloadImage {
        file_name: "camera-image.png".into(),
        width: x1 - x0,
        height: y1 - y0,
        rgba,
    }))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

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
    }
}
