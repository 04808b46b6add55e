//! The camera image: the model through the GPU matrix, and Step V's pixels on it.

use glam::DVec2;
use wvp_core::views::camera_image::{camera_image, image_from_step_v};
use wvp_core::views::screen::project_to_pixels;
use wvp_core::views::{Kind, Role};

use super::starship;

#[test]
fn the_camera_image_is_the_model_through_the_gpu_matrix() {
    let t = starship();
    let img = camera_image(&t);
    assert_eq!(img.clip_from_object, t.gpu.clip_from_object);
    let edges = img.figure.find(Role::ShipEdge, Kind::Lines).unwrap();
    assert_eq!(edges.points.len(), 12);
    assert_eq!(edges.points[0], t.vertices()[t.edges[0][0]].object);
    // Through the matrix, every vertex reaches the pixel the table prints, mapped onto an image
    // of any size: Step V's centres on integers 0 … S − 1, the rasterizer's on [0, W].
    for size in [[960u32, 540u32], [480, 270], [1920, 1080]] {
        for v in &t.vertices() {
            let gpu = project_to_pixels(img.clip_from_object, v.object, size)
                .unwrap()
                .px;
            let table = image_from_step_v(
                v.pixel.unwrap(),
                t.screen,
                [f64::from(size[0]), f64::from(size[1])],
            );
            assert!(
                (gpu - table).length() < 1e-9,
                "{} {size:?}: {gpu} vs {table}",
                v.name
            );
        }
    }
    // The ends of Step V's range map onto the image's edges.
    let s = t.screen;
    let corner = DVec2::new(f64::from(s.width - 1), f64::from(s.height - 1));
    assert_eq!(
        image_from_step_v(corner, s, [960.0, 540.0]),
        DVec2::new(960.0, 540.0)
    );
}
