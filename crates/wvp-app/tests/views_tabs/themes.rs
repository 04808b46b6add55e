//! Both tabs in both themes, at a laptop's size and a phone's: each view paints its picture
//! on a background of its own.

use super::*;

/// The page's picture: the luminance (0–255) of its most common painted colour, the background,
/// and for each of `views` its rect, how many colours it shows and its own background's luminance.
struct Picture {
    page: f32,
    views: Vec<(&'static str, egui::Rect, usize, f32)>,
}

fn luminance([r, g, b, _]: [u8; 4]) -> f32 {
    0.2126 * f32::from(r) + 0.7152 * f32::from(g) + 0.0722 * f32::from(b)
}

/// Renders the page (saving it as `name` to look at) and reads `views` in the picture.
fn picture(h: &mut Harness<'_, ExplorerApp>, views: &[&'static str], name: &str) -> Picture {
    let img = h.render().unwrap();
    // Kept for looking at, not compared: a snapshot of a whole page breaks on any edit.
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    img.save(dir.join(name)).unwrap();
    let counts = |x0: f32, y0: f32, x1: f32, y1: f32| {
        let mut n = std::collections::HashMap::<[u8; 4], usize>::new();
        let (x1, y1) = (x1.min(img.width() as f32), y1.min(img.height() as f32));
        for y in (y0.max(0.0) as u32..y1 as u32).step_by(2) {
            for x in (x0.max(0.0) as u32..x1 as u32).step_by(2) {
                // Below the last panel the picture is left transparent: not the page's colour.
                let c = img.get_pixel(x, y).0;
                if c[3] > 0 {
                    *n.entry(c).or_default() += 1;
                }
            }
        }
        n
    };
    let commonest = |n: &std::collections::HashMap<[u8; 4], usize>| {
        n.iter()
            .max_by_key(|(_, k)| **k)
            .map_or(f32::NAN, |(c, _)| luminance(*c))
    };
    let page = commonest(&counts(0.0, 0.0, img.width() as f32, img.height() as f32));
    let views = views
        .iter()
        .map(|v| {
            let r = h.get_by_label(v).rect();
            let n = counts(r.left(), r.top(), r.right(), r.bottom());
            (*v, r, n.len(), commonest(&n))
        })
        .collect();
    Picture { page, views }
}

#[test]
fn both_tabs_in_both_themes_at_a_laptop_and_a_phone() {
    let euler_views = [
        gimbal::view_name(EulerOrder::Course),
        gimbal::view_name(EulerOrder::GlmVec3),
        motion::VIEW_NAME,
    ];
    let quaternion_views = [
        wvp_app::panels::quaternions::axis_angle::VIEW_NAME,
        slerp::VIEW_NAMES[0],
        slerp::VIEW_NAMES[1],
    ];
    for (tab, key, views) in [
        ("euler", "Euler-angles", euler_views),
        ("quaternions", "Quaternions", quaternion_views),
    ] {
        for theme in ["light", "dark"] {
            for (w, hgt, tall) in [(1280.0, 800.0, 2000.0), (390.0, 844.0, 4200.0)] {
                let fragment = format!("tab={tab}&theme={theme}");
                for (height, suffix) in [(hgt, ""), (tall, "-tall")] {
                    let at = format!("{tab} {theme} {w}×{height}");
                    let mut h = open(egui::vec2(w, height), &fragment);
                    assert_eq!(repaint_delay(&h), Duration::MAX, "{at}");
                    let name = format!("views-{key}-{theme}-{w}x{hgt}{suffix}.png");
                    let p = picture(&mut h, &views, &name);
                    // The theme is the one asked for, on the page and inside every view.
                    let light = theme == "light";
                    assert_eq!(p.page > 128.0, light, "{at}: page background {}", p.page);
                    let window = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(w, height));
                    for (i, &(v, r, colours, background)) in p.views.iter().enumerate() {
                        // Each view within the window's width and apart from the others; the
                        // tall page holds them all, each drawn on the theme's background.
                        assert!(
                            r.left() >= 0.0 && r.right() <= w && r.width() > 100.0,
                            "{at}: {v} at {r:?}"
                        );
                        for &(o, ro, ..) in &p.views[i + 1..] {
                            let both = r.intersect(ro);
                            assert!(
                                both.width() <= 0.0 || both.height() <= 0.0,
                                "{at}: {v} at {r:?} overlaps {o} at {ro:?}"
                            );
                        }
                        if suffix == "-tall" {
                            assert!(window.contains_rect(r), "{at}: {v} at {r:?} is cut off");
                            assert!(colours >= 3, "{at}: {v} shows {colours} colours");
                            assert_eq!(
                                background > 128.0,
                                light,
                                "{at}: {v}'s background {background}"
                            );
                        }
                    }
                }
            }
        }
    }
    // The lock, and the two copies after ten steps.
    for theme in ["light", "dark"] {
        let fragment = format!("tab=euler&theme={theme}&euler.angles_deg=120,90,30");
        let mut h = open(egui::vec2(1280.0, 800.0), &fragment);
        let name = format!("views-Euler-locked-{theme}-1280x800.png");
        let p = picture(&mut h, &euler_views[..2], &name);
        assert!(
            shows(
                &h,
                "Gimbal lock: at pitch = 90° the yaw and roll rings are coplanar"
            ),
            "{theme}: {:?}",
            found(&h, "lock")
        );
        assert!(shows(&h, "Only yaw − roll = 90.00° is determined"));
        for (v, r, colours, _) in p.views {
            assert!(
                colours >= 3,
                "locked, {theme}: {v} at {r:?} shows {colours} colours"
            );
        }
        let mut h = open(
            egui::vec2(1280.0, 1800.0),
            &format!("tab=euler&theme={theme}"),
        );
        for _ in 0..10 {
            h.get_by_label("Step").click_accesskit();
            h.run();
        }
        assert_eq!(h.state().state.euler.steps, 10);
        assert!(shows(&h, "10 steps of Δq"), "{:?}", found(&h, "steps"));
        let name = format!("views-Euler-10-steps-{theme}-1280x1800.png");
        let p = picture(&mut h, &[motion::VIEW_NAME], &name);
        let (v, r, colours, _) = p.views[0];
        assert!(
            colours >= 3,
            "10 steps, {theme}: {v} at {r:?} shows {colours} colours"
        );
    }
}
