//! The 3D views of the Euler angles and Quaternions tabs through egui_kittest, rendered with
//! wgpu (software adapter): gimbal lock, ring drags, world and local steps, slerp against matrix
//! lerp, orbiting, and no repaint while nothing moves. Expected values come from glam (its own
//! quaternions and matrices) or from the slides, never from the functions under test.

#![allow(clippy::unwrap_used, clippy::expect_used)] // a panic in a test is a failed assertion

use std::time::Duration;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use wvp_app::panels::euler::{gimbal, motion};
use wvp_app::panels::quaternions::slerp;
use wvp_app::{ExplorerApp, Hooks, StartOptions};
use wvp_core::glam::{DMat3, DQuat, DVec2};
use wvp_core::views::screen::project_to_pixels;
use wvp_core::views::{EulerOrder, RingLevel};
use wvp_core::{EulerAngles, Quaternion};

fn open(size: egui::Vec2, fragment: &str) -> Harness<'static, ExplorerApp> {
    let start = StartOptions {
        query: String::new(),
        fragment: fragment.into(),
        languages: Vec::new(),
    };
    let mut h = Harness::builder()
        .with_size(size)
        .wgpu()
        .build_eframe(move |cc| ExplorerApp::new(cc, Hooks::default(), &start));
    h.run();
    h
}

fn deg(d: f64) -> f64 {
    d.to_radians()
}

fn shows(h: &Harness<'_, ExplorerApp>, text: &str) -> bool {
    h.query_all_by_label_contains(text).next().is_some()
}

/// Every label that contains `part`, for a failure message.
fn found(h: &Harness<'_, ExplorerApp>, part: &str) -> Vec<String> {
    h.query_all_by_label_contains(part)
        .map(|n| format!("{n:?}"))
        .collect()
}

/// "a + bi + cj + dk" with 4 decimals and real minus signs, written here from glam's
/// components so the expected text does not come from the app's formatter.
fn q4(q: DQuat) -> String {
    let term = |v: f64, unit: &str| {
        let sign = if v < 0.0 { "−" } else { "+" };
        format!(" {sign} {:.4}{unit}", v.abs())
    };
    format!(
        "{:.4}{}{}{}",
        q.w,
        term(q.x, "i"),
        term(q.y, "j"),
        term(q.z, "k")
    )
}

fn course_q(yaw: f64, pitch: f64, roll: f64) -> DQuat {
    DQuat::from_rotation_y(deg(yaw))
        * DQuat::from_rotation_x(deg(pitch))
        * DQuat::from_rotation_z(deg(roll))
}

fn repaint_delay(h: &Harness<'_, ExplorerApp>) -> Duration {
    h.output()
        .viewport_output
        .get(&egui::ViewportId::ROOT)
        .map_or(Duration::MAX, |v| v.repaint_delay)
}

/// Pixels of the page's picture inside `rect` within a small distance of `colour`.
fn count_colour(
    h: &mut Harness<'_, ExplorerApp>,
    rect: egui::Rect,
    colour: egui::Color32,
) -> usize {
    let img = h.render().unwrap();
    let want = colour.to_array();
    let mut n = 0;
    let (x0, y0) = (rect.left().max(0.0) as u32, rect.top().max(0.0) as u32);
    let (x1, y1) = (
        (rect.right() as u32).min(img.width()),
        (rect.bottom() as u32).min(img.height()),
    );
    for y in y0..y1 {
        for x in x0..x1 {
            let p = img.get_pixel(x, y).0;
            let d = (0..3)
                .map(|i| (i32::from(p[i]) - i32::from(want[i])).abs())
                .max()
                .unwrap_or(255);
            if d <= 24 {
                n += 1;
            }
        }
    }
    n
}

#[test]
fn pitch_90_locks_the_gimbal_and_names_the_angle_that_survives() {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 900.0))
        .with_max_steps(40)
        .wgpu()
        .build_eframe(|cc| {
            let start = StartOptions {
                query: String::new(),
                fragment: "tab=euler&theme=dark".into(),
                languages: Vec::new(),
            };
            ExplorerApp::new(cc, Hooks::default(), &start)
        });
    h.run();
    assert!(!shows(&h, "Gimbal lock: at pitch"), "45°: no lock yet");
    assert!(shows(&h, "The yaw and roll axes are 45.00° from parallel"));
    let course = h.get_by_label(gimbal::view_name(EulerOrder::Course)).rect();
    let warn = wvp_app::theme::DARK.warn;
    let before = count_colour(&mut h, course, warn);

    h.get_by_label("Animate pitch to 90°").click();
    // The pitch moves smoothly: a few frames in it is on its way, not there.
    h.run_steps(3);
    let on_the_way = h.state().state.euler.angles_deg[1];
    assert!(on_the_way > 45.0 && on_the_way < 90.0, "pitch {on_the_way}");
    // Then it arrives and the animation stops asking for frames.
    h.run();
    let angles = h.state().state.euler.angles_deg;
    assert!((angles[1] - 90.0).abs() < 1e-12, "{angles:?}");
    assert_eq!(repaint_delay(&h), Duration::MAX, "still repainting");

    // Ry(yaw)·Rx(90°)·Rz(roll) = Ry(yaw − roll)·Rx(90°): only yaw − roll = 120° − 30° survives.
    let locked = course_q(120.0, 90.0, 30.0);
    let folded = course_q(90.0, 90.0, 0.0);
    assert!(locked.dot(folded).abs() > 1.0 - 1e-12);
    assert!(
        shows(
            &h,
            "Gimbal lock: at pitch = 90° the yaw and roll rings are coplanar, so one degree of \
             freedom is lost"
        ),
        "{:?}",
        found(&h, "lock")
    );
    assert!(
        shows(&h, "Only yaw − roll = 90.00° is determined"),
        "{:?}",
        found(&h, "determined")
    );
    // GLM's rings do not lock there: they lock at yaw = ±90°.
    assert!(shows(&h, "The roll and pitch axes are"));
    // Both coplanar rings are highlighted: the warning colour fills them in the course's view.
    let after = count_colour(&mut h, course, warn);
    assert!(
        before < 20 && after > 1000,
        "warning-coloured pixels in the course's view: {before} at 45°, {after} at 90°"
    );
    // A little off the lock: highlighted as near, but no degree of freedom lost.
    h.get_by_label("Pitch").set_value_accesskit(85.0);
    h.run();
    assert!(shows(
        &h,
        "Nearly locked: the yaw and roll axes are 5.00° from parallel"
    ));
    assert!(!shows(&h, "Gimbal lock: at pitch"));
    // GLM's order Rz(roll)·Ry(yaw)·Rx(pitch) locks at yaw = 90°, where roll − pitch survives:
    // Rz(30°)·Ry(90°)·Rx(85°) = Rz(−55°)·Ry(90°).
    h.get_by_label("Animate yaw to 90° (GLM's lock)").click();
    h.run();
    let glm = |roll: f64, yaw: f64, pitch: f64| {
        DQuat::from_rotation_z(deg(roll))
            * DQuat::from_rotation_y(deg(yaw))
            * DQuat::from_rotation_x(deg(pitch))
    };
    assert!(glm(30.0, 90.0, 85.0).dot(glm(-55.0, 90.0, 0.0)).abs() > 1.0 - 1e-12);
    assert!(
        shows(
            &h,
            "Gimbal lock: at yaw = 90° the roll and pitch rings are coplanar"
        ),
        "{:?}",
        found(&h, "lock")
    );
    assert!(shows(&h, "Only roll − pitch = −55.00° is determined"));
}

#[test]
fn a_world_step_and_a_local_step_give_the_documented_quaternions() {
    let mut h = open(egui::vec2(1280.0, 1000.0), "tab=euler");
    // The slides' start: the starship's yaw 120°, pitch 45°, roll 0°.
    h.get_by_label("Roll").set_value_accesskit(0.0);
    h.run();
    h.get_by_label("Step").click_accesskit();
    h.run();
    // Slide: world 0.4194 + 0.1737i + 0.8232j − 0.3410k, local 0.4194 + 0.2084i + 0.8232j −
    // 0.3209k, for one step of 6° about y. glam agrees: qy(6°)·q and q·qy(6°).
    let start = course_q(120.0, 45.0, 0.0);
    let dq = DQuat::from_rotation_y(deg(6.0));
    let (world, local) = (dq * start, start * dq);
    assert_eq!(q4(world), "0.4194 + 0.1737i + 0.8232j − 0.3410k");
    assert_eq!(q4(local), "0.4194 + 0.2084i + 0.8232j − 0.3209k");
    for q in [world, local] {
        let text = format!("q = {}", q4(q));
        assert!(shows(&h, &text), "{text}: {:?}", found(&h, "q = "));
    }
    // The world step adds to the yaw: yaw 126°, pitch 45°, roll 0°.
    assert!(shows(&h, "yaw 126.00°, pitch 45.00°, roll 0.00°"));
    assert!(shows(&h, "1 step of Δq"));

    // From the panel's own start (roll 30°), three steps, then start again.
    h.get_by_label("Roll").set_value_accesskit(30.0);
    h.run();
    assert!(shows(&h, "0 steps of Δq"), "a new start resets both copies");
    for _ in 0..3 {
        h.get_by_label("Step").click_accesskit();
        h.run();
    }
    let start = course_q(120.0, 45.0, 30.0);
    let dq3 = DQuat::from_rotation_y(deg(18.0));
    for q in [dq3 * start, start * dq3] {
        let text = format!("q = {}", q4(q));
        assert!(shows(&h, &text), "{text}: {:?}", found(&h, "q = "));
    }
    h.get_by_label("Start again from the angles above")
        .click_accesskit();
    h.run();
    let s = &h.state().state.euler;
    assert_eq!(s.steps, 0);
    let q0 = Quaternion::from_dquat(start);
    assert!(s.world.rotation_distance(q0) < 1e-12 && s.local.rotation_distance(q0) < 1e-12);
}

#[test]
fn play_steps_until_paused_and_only_repaints_for_the_next_step() {
    let mut h = open(egui::vec2(1280.0, 1000.0), "tab=euler");
    assert_eq!(
        repaint_delay(&h),
        Duration::MAX,
        "idle: no repaint scheduled"
    );
    h.get_by_label("Play").click_accesskit();
    // Each frame of the harness is 1/4 s: 2 or 3 steps of 1/10 s each. Between steps nothing
    // asks for an immediate frame (`run` would exceed its steps), only for the next step.
    for _ in 0..3 {
        h.step();
        h.run();
        let delay = repaint_delay(&h);
        assert!(
            delay > Duration::ZERO && delay <= Duration::from_millis(100),
            "playing: the next frame is the next step, {delay:?} {:?}",
            h.ctx.repaint_causes()
        );
    }
    h.get_by_label("Pause").click_accesskit();
    h.run();
    let s = h.state().state.euler.clone();
    assert!(s.steps >= 5, "{} steps", s.steps);
    assert_eq!(
        repaint_delay(&h),
        Duration::MAX,
        "paused: no repaint scheduled"
    );
    // n steps of 6° about y: Δq^n = qy(6n°), in front of the start and behind it.
    let start = course_q(120.0, 45.0, 30.0);
    let dqn = DQuat::from_rotation_y(deg(6.0 * f64::from(s.steps)));
    assert!(
        s.world
            .rotation_distance(Quaternion::from_dquat(dqn * start))
            < 1e-12
    );
    assert!(
        s.local
            .rotation_distance(Quaternion::from_dquat(start * dqn))
            < 1e-12
    );
    h.run_steps(3);
    assert_eq!(h.state().state.euler.steps, s.steps, "paused means still");
}

/// Where the points of `level`'s ring of the course's gimbal appear, in points, and the index
/// of the one farthest from the other rings (a place where a press grabs only this ring).
fn ring_on_screen(h: &Harness<'_, ExplorerApp>, level: RingLevel) -> (Vec<egui::Pos2>, usize) {
    let app = h.state();
    let rect = h.get_by_label(gimbal::view_name(EulerOrder::Course)).rect();
    let [y, x, z] = app.state.euler.angles_deg;
    let g = gimbal::rings(EulerOrder::Course, EulerAngles::from_degrees(y, x, z)).unwrap();
    let cam = gimbal::camera(&app.state.views.gimbal, rect.size());
    let clip = cam
        .clip_from_world(f64::from(rect.width() / rect.height()))
        .unwrap();
    let size_px = [rect.width().round() as u32, rect.height().round() as u32];
    let screen = |p| {
        let s = project_to_pixels(clip, p, size_px).unwrap().px;
        rect.min + egui::vec2(s.x as f32, s.y as f32)
    };
    let mine: Vec<egui::Pos2> = g.ring(level).points.iter().map(|&p| screen(p)).collect();
    let others: Vec<egui::Pos2> = g
        .rings
        .iter()
        .filter(|r| r.level != level)
        .flat_map(|r| r.points.iter().map(|&p| screen(p)))
        .collect();
    let clearance = |p: egui::Pos2| {
        others
            .iter()
            .map(|o| o.distance(p))
            .fold(f32::MAX, f32::min)
    };
    // Away from the mark at index 0 too, which a press would also grab.
    let best = (4..mine.len() - 12)
        .max_by(|&a, &b| clearance(mine[a]).total_cmp(&clearance(mine[b])))
        .unwrap();
    assert!(clearance(mine[best]) > 25.0, "no clear spot on the ring");
    (mine, best)
}

fn drag(h: &mut Harness<'_, ExplorerApp>, path: &[egui::Pos2]) {
    h.hover_at(path[0]);
    h.step();
    h.drag_at(path[0]);
    h.step();
    for &p in &path[1..] {
        h.hover_at(p);
        h.step();
    }
    h.drop_at(*path.last().unwrap());
    h.step();
    h.run();
}

#[test]
fn dragging_a_ring_turns_its_angle_and_nothing_else() {
    let mut h = open(egui::vec2(1280.0, 900.0), "tab=euler");
    let orbit = h.state().state.views.gimbal;
    let (ring, k) = ring_on_screen(&h, RingLevel::Middle);
    // Along the pitch ring by 8 of its 96 points: 30° about the ring's axis.
    let path: Vec<egui::Pos2> = (0..=8).map(|i| ring[k + i]).collect();
    drag(&mut h, &path);
    let app = h.state();
    let [yaw, pitch, roll] = app.state.euler.angles_deg;
    assert!((pitch - 75.0).abs() < 0.5, "pitch {pitch}");
    // Bit for bit: the other inputs are not touched.
    assert_eq!(
        [yaw, roll].map(f64::to_bits),
        [120.0_f64, 30.0].map(f64::to_bits),
        "only the dragged ring's angle moves"
    );
    assert_eq!(
        app.state.views.gimbal, orbit,
        "the drag turned the ring, not the view"
    );
    let shown: f64 = h
        .get_by_label("Pitch")
        .value()
        .unwrap()
        .trim_end_matches('°')
        .parse()
        .unwrap();
    assert!(
        (shown - pitch).abs() < 1e-5,
        "the input shows {shown}, pitch {pitch}"
    );

    // The outer ring is yaw's: a drag along it backwards turns yaw down.
    let (ring, k) = ring_on_screen(&h, RingLevel::Outer);
    let path: Vec<egui::Pos2> = (0..=6).rev().map(|i| ring[k + i]).collect();
    drag(&mut h, &path);
    let [yaw, pitch2, roll] = h.state().state.euler.angles_deg;
    assert!((yaw - (120.0 - 22.5)).abs() < 0.5, "yaw {yaw}");
    assert_eq!(
        [pitch2, roll].map(f64::to_bits),
        [pitch, 30.0].map(f64::to_bits)
    );
}

#[test]
fn orbiting_a_view_changes_its_camera_and_not_the_scene() {
    let mut h = open(egui::vec2(1280.0, 1800.0), "tab=euler");
    let before = h.state().state.clone();
    let rect = h.get_by_label(gimbal::view_name(EulerOrder::Course)).rect();
    // A corner of the view, far from every ring.
    let from = rect.min + egui::vec2(15.0, 15.0);
    drag(
        &mut h,
        &[
            from,
            from + egui::vec2(30.0, 10.0),
            from + egui::vec2(60.0, 20.0),
        ],
    );
    let after = h.state().state.clone();
    assert!(
        (after.views.gimbal.yaw_deg - before.views.gimbal.yaw_deg).abs() > 10.0,
        "{:?} → {:?}",
        before.views.gimbal,
        after.views.gimbal
    );
    assert!(after.views.gimbal.pitch_deg > before.views.gimbal.pitch_deg);
    assert_eq!(
        after.euler, before.euler,
        "the angles and the stepped copies stay"
    );
    // The camera follows the orbit: the same ring point lands elsewhere on screen.
    let e = EulerAngles::from_degrees(120.0, 45.0, 30.0);
    let g = gimbal::rings(EulerOrder::Course, e).unwrap();
    let aspect = f64::from(rect.width() / rect.height());
    let size_px = [rect.width() as u32, rect.height() as u32];
    let mark = g.rings[0].points[0];
    let at = |o: &wvp_app::views3d::OrbitView| -> DVec2 {
        let clip = gimbal::camera(o, rect.size())
            .clip_from_world(aspect)
            .unwrap();
        project_to_pixels(clip, mark, size_px).unwrap().px
    };
    assert!((at(&after.views.gimbal) - at(&before.views.gimbal)).length() > 20.0);
    // The motion view orbits on its own.
    let rect = h.get_by_label(motion::VIEW_NAME).rect();
    let motion_before = h.state().state.views.motion;
    let from = rect.min + egui::vec2(12.0, 12.0);
    assert!(
        rect.bottom() < 1800.0,
        "the motion view is on screen: {rect:?}"
    );
    drag(&mut h, &[from, from + egui::vec2(40.0, 0.0)]);
    assert_ne!(h.state().state.views.motion, motion_before);
    assert_eq!(h.state().state.euler, before.euler);
    // "Reset view" brings the rings' view back.
    h.query_all_by_label("Reset view")
        .next()
        .unwrap()
        .click_accesskit();
    h.run();
    assert_eq!(h.state().state.views.gimbal, gimbal::DEFAULT_VIEW);
}

#[test]
fn the_slerp_and_lerp_views_show_the_determinant_changing_with_t() {
    let mut h = open(egui::vec2(1280.0, 1800.0), "tab=quaternions");
    // The defaults: from the identity to yaw 150°, pitch 30°.
    let r0 = DMat3::IDENTITY;
    let r1 = DMat3::from_rotation_y(deg(150.0)) * DMat3::from_rotation_x(deg(30.0));
    let det = |t: f64| (r0 * (1.0 - t) + r1 * t).determinant();
    for t in [0.0, 0.25, 0.5, 0.8, 1.0] {
        h.get_by_label("t").set_value_accesskit(t);
        h.run();
        assert!((h.state().state.views.slerp_t - t).abs() < 1e-12);
        let text = format!("det = {:.3}", det(t));
        assert!(
            shows(&h, &text),
            "t = {t}: {text}, found {:?}",
            found(&h, "det")
        );
        // Slerp's frame stays a rotation.
        assert!(shows(&h, "|q(t)| = 1.000, det R = 1.000"));
    }
    // Halfway the lerp keeps only cos²(θ/2) of the volume, θ the angle between the ends.
    let theta = DQuat::from_mat3(&r1).angle_between(DQuat::IDENTITY);
    assert!((det(0.5) - (theta / 2.0).cos().powi(2)).abs() < 1e-12);
    assert!(
        det(0.5) < 0.1,
        "the defaults show the shrinking: {}",
        det(0.5)
    );
    // The lerped axes are shorter than 1 halfway.
    h.get_by_label("t").set_value_accesskit(0.5);
    h.run();
    let m = (r0 + r1) * 0.5;
    let lengths = format!(
        "axis lengths {:.3}, {:.3}, {:.3}",
        m.x_axis.length(),
        m.y_axis.length(),
        m.z_axis.length()
    );
    assert!(
        shows(&h, &lengths),
        "{lengths}: {:?}",
        found(&h, "axis lengths")
    );
    // Orbiting the views changes neither t nor the numbers.
    let rect = h.get_by_label(slerp::VIEW_NAMES[1]).rect();
    let orbit = h.state().state.views.slerp;
    let from = rect.min + egui::vec2(12.0, 12.0);
    drag(&mut h, &[from, from + egui::vec2(50.0, 0.0)]);
    assert_ne!(h.state().state.views.slerp, orbit);
    assert!((h.state().state.views.slerp_t - 0.5).abs() < 1e-12);
    assert!(shows(&h, &format!("det = {:.3}", det(0.5))));
}

#[test]
fn playing_slerp_moves_t_and_pausing_stops_it() {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 1000.0))
        .with_max_steps(40)
        .wgpu()
        .build_eframe(|cc| {
            let start = StartOptions {
                query: String::new(),
                fragment: "tab=quaternions".into(),
                languages: Vec::new(),
            };
            ExplorerApp::new(cc, Hooks::default(), &start)
        });
    h.run();
    assert_eq!(
        repaint_delay(&h),
        Duration::MAX,
        "idle: no repaint scheduled"
    );
    h.get_by_label("Play").click_accesskit();
    h.run_steps(5);
    let t = h.state().state.views.slerp_t;
    assert!(t > 0.5, "t moved: {t}");
    assert_eq!(
        repaint_delay(&h),
        Duration::ZERO,
        "playing: every frame moves"
    );
    h.get_by_label("Pause").click_accesskit();
    h.run();
    let t = h.state().state.views.slerp_t;
    h.run_steps(3);
    assert!((h.state().state.views.slerp_t - t).abs() < 1e-15);
    assert_eq!(repaint_delay(&h), Duration::MAX);
}

#[test]
fn the_axis_angle_picture_follows_the_inputs() {
    let mut h = open(egui::vec2(1280.0, 1000.0), "tab=quaternions");
    assert!(
        h.query_by_label("Axis-angle picture of q · v · q*")
            .is_some()
    );
    assert!(shows(&h, "v turns by θ = 90.0° about n"));
    h.get_by_label("Angle").set_value_accesskit(200.0);
    h.run();
    assert!(shows(&h, "v turns by θ = 200.0° about n"));
}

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

#[test]
fn a_link_keeps_the_views_a_teacher_set_up() {
    let mut state = wvp_app::AppState {
        tab: wvp_app::Tab::Quaternions,
        ..wvp_app::AppState::default()
    };
    state.views.slerp_t = 0.25;
    state.views.glm_rings = false;
    state.views.gimbal.yaw_deg = 80.0;
    state.views.motion.zoom = 2.0;
    state.euler.angles_deg = [120.0, 90.0, 30.0];
    let fragment = wvp_app::link::encode(&state);
    for key in [
        "views.slerp_t=0.25",
        "views.glm_rings=false",
        "views.gimbal.yaw_deg=80",
        "views.motion.zoom=2",
    ] {
        assert!(fragment.contains(key), "{key} in {fragment}");
    }
    let decoded = wvp_app::link::decode("", &fragment);
    assert!(decoded.ignored.is_empty(), "{:?}", decoded.ignored);
    assert_eq!(decoded.state, state);
}
