//! Shared by the offscreen tests: colours, rendering, pixel predicates, saving a PNG to look at.

use std::path::PathBuf;

use wvp_render::{RgbaImage, WireframeFrame, render_offscreen};

// Multiples of 1/255, so that each channel lands on an exact byte.
pub const CLEAR: [f32; 4] = [0.2, 0.2, 0.2, 1.0];
pub const LINE: [f32; 4] = [1.0, 0.8, 0.0, 1.0];
pub const VERTEX: [f32; 4] = [0.0, 0.6, 1.0, 1.0];

/// A 2D point in pixel units, `(0, 0)` the centre of the top-left pixel, y down.
pub type Px = [f64; 2];

/// Renders `frame`, failing the test with the renderer's own message (for a missing adapter:
/// what to install) rather than skipping.
pub fn render(width: u32, height: u32, frame: &WireframeFrame) -> RgbaImage {
    let image = render_offscreen(width, height, frame, CLEAR).unwrap_or_else(|e| panic!("{e}"));
    let info = &image.adapter;
    eprintln!(
        "rendered on {:?} adapter {:?} ({:?}, driver {:?} {:?})",
        info.backend, info.name, info.device_type, info.driver, info.driver_info
    );
    image
}

pub fn rgba8(color: [f32; 4]) -> [u8; 4] {
    color.map(|c| (c * 255.0).round() as u8)
}

/// Equal within one step per channel, for drivers that round a shade differently.
pub fn same_color(a: [u8; 4], b: [u8; 4]) -> bool {
    a.iter().zip(b).all(|(&x, y)| x.abs_diff(y) <= 1)
}

/// Whether some pixel within one pixel (3 x 3 neighbourhood) of `p` has `color`.
pub fn color_within_1px(image: &RgbaImage, p: Px, color: [u8; 4]) -> bool {
    let (cx, cy) = (p[0].round() as i64, p[1].round() as i64);
    (-1..=1).any(|dy| {
        (-1..=1).any(|dx| {
            let (x, y) = (cx + dx, cy + dy);
            u32::try_from(x)
                .ok()
                .zip(u32::try_from(y).ok())
                .and_then(|(x, y)| image.get_pixel(x, y))
                .is_some_and(|rgba| same_color(rgba, color))
        })
    })
}

pub fn lerp(a: Px, b: Px, t: f64) -> Px {
    [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]
}

/// Euclidean distance from `p` to the segment `a`–`b`.
pub fn distance_to_segment(p: Px, [a, b]: [Px; 2]) -> f64 {
    let ab = [b[0] - a[0], b[1] - a[1]];
    let ap = [p[0] - a[0], p[1] - a[1]];
    let len2 = ab[0] * ab[0] + ab[1] * ab[1];
    let t = if len2 > 0.0 {
        ((ap[0] * ab[0] + ap[1] * ab[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let q = lerp(a, b, t);
    (p[0] - q[0]).hypot(p[1] - q[1])
}

/// Every pixel for which `allowed` is false; the caller asserts it is the clear colour.
pub fn pixels_not_clear_where(
    image: &RgbaImage,
    allowed: impl Fn(Px) -> bool,
) -> Vec<([u32; 2], [u8; 4])> {
    let clear = rgba8(CLEAR);
    let mut wrong = Vec::new();
    for y in 0..image.height {
        for x in 0..image.width {
            let rgba = image.pixel(x, y);
            if !allowed([f64::from(x), f64::from(y)]) && !same_color(rgba, clear) {
                wrong.push(([x, y], rgba));
            }
        }
    }
    wrong
}

/// How many pixels have `color`.
pub fn count_color(image: &RgbaImage, color: [u8; 4]) -> usize {
    image
        .pixels
        .chunks_exact(4)
        .filter(|rgba| same_color([rgba[0], rgba[1], rgba[2], rgba[3]], color))
        .count()
}

/// Writes `image` as `name` under `$WVP_RENDER_OUT` (default: cargo's per-target temp dir), to be
/// looked at; returns the path. Not an assertion: a failure to write only warns.
pub fn save_png(image: &RgbaImage, name: &str) -> PathBuf {
    let dir = std::env::var_os("WVP_RENDER_OUT")
        .map_or_else(|| PathBuf::from(env!("CARGO_TARGET_TMPDIR")), PathBuf::from);
    let path = dir.join(name);
    let result = std::fs::File::create(&path)
        .map_err(png::EncodingError::from)
        .and_then(|file| {
            let mut encoder =
                png::Encoder::new(std::io::BufWriter::new(file), image.width, image.height);
            encoder.set_color(png::ColorType::Rgba);
            encoder.set_depth(png::BitDepth::Eight);
            encoder.write_header()?.write_image_data(&image.pixels)
        });
    match result {
        Ok(()) => eprintln!("wrote {}", path.display()),
        Err(e) => eprintln!("could not write {}: {e}", path.display()),
    }
    path
}
