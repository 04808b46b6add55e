//! The offscreen tests' one helper module: rendering, colour checks, masks, saving a PNG.
//!
//! One headless device for the scene tests, the wireframe path for the others, masks of where
//! geometry may have drawn (computed with the core's projection, not the GPU's), and colour
//! checks in the framebuffer's continuous pixel coordinates (pixel (i, j) covers
//! [i, i + 1) × [j, j + 1), its centre at (i + 0.5, j + 0.5)); [`continuous`] converts from the
//! slides' pixel units, whose centres are the integers.

use std::path::PathBuf;
use std::sync::OnceLock;

use wvp_core::glam::{DMat4, DVec2, DVec3};
use wvp_core::views::Figure;
use wvp_core::views::screen::{project_to_pixels, segment_to_pixels};
use wvp_render::{
    DrawList, Headless, RgbaImage, SceneRenderer, Style, TargetFormat, WireframeFrame,
    render_offscreen,
};

// Multiples of 1/255, so that each channel lands on an exact byte.
/// The clear colour of every test.
pub const CLEAR: [f32; 4] = [0.2, 0.2, 0.2, 1.0];
pub const CLEAR_RGBA: [u8; 4] = [51, 51, 51, 255];
/// The wireframe tests' line colour.
pub const LINE: [f32; 4] = [1.0, 0.8, 0.0, 1.0];
/// The wireframe tests' vertex marker colour.
pub const VERTEX: [f32; 4] = [0.0, 0.6, 1.0, 1.0];

/// Renders the wireframe `frame` through `render_offscreen`, failing the test with the
/// renderer's own message (for a missing adapter: what to install) rather than skipping.
pub fn render_wireframe(width: u32, height: u32, frame: &WireframeFrame) -> RgbaImage {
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

/// A point in the slides' pixel units (centres at the integers: the core's Step V) in the
/// framebuffer's continuous coordinates (centres at + 0.5), which the colour checks take.
pub fn continuous(p: DVec2) -> DVec2 {
    p + 0.5
}

/// Every pixel for which `allowed` is false, `allowed` taking the pixel's centre in the slides'
/// units (the integers); the caller asserts the list is empty (±1 per channel of the clear
/// colour counts as clear).
pub fn pixels_not_clear_where(
    image: &RgbaImage,
    allowed: impl Fn(DVec2) -> bool,
) -> Vec<([u32; 2], [u8; 4])> {
    let clear = rgba8(CLEAR);
    let mut wrong = Vec::new();
    for y in 0..image.height {
        for x in 0..image.width {
            let rgba = image.pixel(x, y);
            if !allowed(DVec2::new(f64::from(x), f64::from(y))) && !same(rgba, clear, 1) {
                wrong.push(([x, y], rgba));
            }
        }
    }
    wrong
}

/// How many pixels have `color` (±1 per channel).
pub fn count_color(image: &RgbaImage, color: [u8; 4]) -> usize {
    image
        .pixels
        .chunks_exact(4)
        .filter(|rgba| same([rgba[0], rgba[1], rgba[2], rgba[3]], color, 1))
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

fn gpu() -> &'static Headless {
    static GPU: OnceLock<Result<Headless, String>> = OnceLock::new();
    match GPU.get_or_init(|| Headless::new().map_err(|e| e.to_string())) {
        Ok(gpu) => gpu,
        // The renderer's own message: for a missing adapter, what to install.
        Err(e) => panic!("{e}"),
    }
}

/// Renders the scene `list` at `size` with `sample_count` samples (lowered to what the adapter
/// offers), through a `ViewTarget` and `SceneRenderer::render`, as the app would; saves it as
/// `name`.
pub fn render(list: &DrawList, size: [u32; 2], sample_count: u32, name: &str) -> RgbaImage {
    let gpu = gpu();
    let format = TargetFormat::texture(sample_count).supported(&gpu.adapter);
    let mut renderer = SceneRenderer::new(&gpu.device, format);
    let image = gpu
        .render_scene(&mut renderer, size, list, CLEAR)
        .unwrap_or_else(|e| panic!("{e}"));
    save_png(&image, name);
    image
}

pub fn same(a: [u8; 4], b: [u8; 4], tolerance: u8) -> bool {
    a.iter().zip(b).all(|(&x, y)| x.abs_diff(y) <= tolerance)
}

/// The pixel containing the continuous point `p`, if it is in the image.
pub fn pixel_at(image: &RgbaImage, p: DVec2) -> Option<[u8; 4]> {
    if !(p.x >= 0.0 && p.y >= 0.0) {
        return None;
    }
    image.get_pixel(p.x.floor() as u32, p.y.floor() as u32)
}

/// Whether a pixel within 1 px of `p` (the 3 × 3 pixels around the one containing it) has
/// `color` (±1 per channel).
pub fn color_within_1px(image: &RgbaImage, p: DVec2, color: [u8; 4]) -> bool {
    color_near(image, p, color, 1)
}

/// [`color_within_1px`] with `tolerance` per channel.
pub fn color_near(image: &RgbaImage, p: DVec2, color: [u8; 4], tolerance: u8) -> bool {
    (-1..=1).any(|dy| {
        (-1..=1).any(|dx| {
            pixel_at(image, p + DVec2::new(f64::from(dx), f64::from(dy)))
                .is_some_and(|c| same(c, color, tolerance))
        })
    })
}

/// The centre of mass of the pixels of `color` within `radius` pixels of `p`, in continuous
/// coordinates (pixel centres at + 0.5), and how many there were.
pub fn centroid(image: &RgbaImage, p: DVec2, radius: i64, color: [u8; 4]) -> (DVec2, usize) {
    let (cx, cy) = (p.x.floor() as i64, p.y.floor() as i64);
    let mut sum = DVec2::ZERO;
    let mut n = 0;
    for y in cy - radius..=cy + radius {
        for x in cx - radius..=cx + radius {
            let hit = u32::try_from(x)
                .ok()
                .zip(u32::try_from(y).ok())
                .and_then(|(x, y)| image.get_pixel(x, y))
                .is_some_and(|c| same(c, color, 1));
            if hit {
                sum += DVec2::new(x as f64 + 0.5, y as f64 + 0.5);
                n += 1;
            }
        }
    }
    (if n > 0 { sum / n as f64 } else { DVec2::NAN }, n)
}

/// Where drawing is allowed: within reach of what the list holds, projected by the core.
pub struct Mask {
    width: u32,
    height: u32,
    allowed: Vec<bool>,
}

impl Mask {
    pub fn new(size: [u32; 2]) -> Self {
        Self {
            width: size[0],
            height: size[1],
            allowed: vec![false; (size[0] * size[1]) as usize],
        }
    }

    /// The pixels whose centres pass `allowed`.
    pub fn from_fn(size: [u32; 2], allowed: impl Fn(DVec2) -> bool) -> Self {
        let mut mask = Self::new(size);
        let whole = DVec2::new(f64::from(size[0]), f64::from(size[1]));
        mask.mark(DVec2::ZERO, whole, allowed);
        mask
    }

    /// Marks every pixel whose centre passes `inside`, within the box `lo`..`hi`.
    fn mark(&mut self, lo: DVec2, hi: DVec2, inside: impl Fn(DVec2) -> bool) {
        let clamp_x = |v: f64| v.clamp(0.0, f64::from(self.width)) as u32;
        let clamp_y = |v: f64| v.clamp(0.0, f64::from(self.height)) as u32;
        for y in clamp_y(lo.y.floor())..clamp_y(hi.y.ceil() + 1.0) {
            for x in clamp_x(lo.x.floor())..clamp_x(hi.x.ceil() + 1.0) {
                let centre = DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
                if inside(centre) {
                    self.allowed[(y * self.width + x) as usize] = true;
                }
            }
        }
    }

    /// Pixels within `reach` of the projected, near-clipped segment a–b.
    pub fn segment(&mut self, m: DMat4, a: DVec3, b: DVec3, reach: f64) {
        let Some([sa, sb]) = segment_to_pixels(m, a, b, [self.width, self.height]) else {
            return;
        };
        let (pa, pb) = (sa.px, sb.px);
        self.mark(pa.min(pb) - reach, pa.max(pb) + reach, |c| {
            distance_to_segment(c, pa, pb) <= reach
        });
    }

    /// Pixels within `reach` of the projected point.
    pub fn point(&mut self, m: DMat4, p: DVec3, reach: f64) {
        if let Ok(s) = project_to_pixels(m, p, [self.width, self.height]) {
            self.mark(s.px - reach, s.px + reach, |c| (c - s.px).length() <= reach);
        }
    }

    /// Pixels inside the projected triangle or within `reach` of its edges; every corner must
    /// be in front of the camera (the tests arrange that).
    pub fn triangle(&mut self, m: DMat4, t: [DVec3; 3], reach: f64) {
        let size = [self.width, self.height];
        let p = t.map(|c| {
            project_to_pixels(m, c, size)
                .unwrap_or_else(|e| panic!("triangle corner {c}: {e}"))
                .px
        });
        let lo = p[0].min(p[1]).min(p[2]) - reach;
        let hi = p[0].max(p[1]).max(p[2]) + reach;
        self.mark(lo, hi, |c| {
            inside_triangle(c, p)
                || (0..3).any(|i| distance_to_segment(c, p[i], p[(i + 1) % 3]) <= reach)
        });
    }

    /// Everything `list` holds, with `margin` pixels beyond each line's half width, each marker's
    /// radius and each triangle's edges.
    pub fn of_list(list: &DrawList, m: DMat4, size: [u32; 2], margin: f64) -> Self {
        let mut mask = Self::new(size);
        let d = |p: [f32; 3]| DVec3::from_array(p.map(f64::from));
        for l in &list.lines {
            mask.segment(m, d(l.a), d(l.b), f64::from(l.width_px) / 2.0 + margin);
        }
        for p in &list.points {
            mask.point(m, d(p.position), f64::from(p.size_px) / 2.0 + margin);
        }
        for t in list.triangles.chunks_exact(3) {
            mask.triangle(
                m,
                [d(t[0].position), d(t[1].position), d(t[2].position)],
                margin,
            );
        }
        mask
    }

    /// The pixels outside the mask that are not the clear colour.
    pub fn stray_pixels(&self, image: &RgbaImage) -> Vec<([u32; 2], [u8; 4])> {
        let mut wrong = Vec::new();
        for y in 0..image.height {
            for x in 0..image.width {
                let c = image.pixel(x, y);
                if !self.allowed[(y * self.width + x) as usize] && !same(c, CLEAR_RGBA, 0) {
                    wrong.push(([x, y], c));
                }
            }
        }
        wrong
    }
}

/// Asserts that nothing was drawn farther than `margin` pixels from the list's geometry.
pub fn assert_clear_elsewhere(
    image: &RgbaImage,
    list: &DrawList,
    m: DMat4,
    margin: f64,
    what: &str,
) {
    let mask = Mask::of_list(list, m, [image.width, image.height], margin);
    let wrong = mask.stray_pixels(image);
    assert!(
        wrong.is_empty(),
        "{what}: {} pixels away from every primitive are not the clear colour, e.g. {:?}",
        wrong.len(),
        &wrong[..wrong.len().min(10)]
    );
}

pub fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let len2 = ab.length_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * t)).length()
}

fn inside_triangle(p: DVec2, [a, b, c]: [DVec2; 3]) -> bool {
    let (d1, d2, d3) = (
        (b - a).perp_dot(p - a),
        (c - b).perp_dot(p - b),
        (a - c).perp_dot(p - c),
    );
    !((d1 < 0.0 || d2 < 0.0 || d3 < 0.0) && (d1 > 0.0 || d2 > 0.0 || d3 > 0.0))
}

/// A list of `figure` with `style` for each role.
pub fn list_of(
    figure: &Figure,
    m: DMat4,
    style: impl Fn(&wvp_core::views::Primitive) -> Option<Style>,
) -> DrawList {
    let mut list = DrawList::from_matrix(m);
    list.add_figure(figure, style);
    list
}
