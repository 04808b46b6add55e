//! The Euler angles tab: gimbal lock at pitch 90°, a world step against a local step, playing
//! the steps, and dragging a ring.

use super::*;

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
pub(crate) fn ring_on_screen(
    h: &Harness<'_, ExplorerApp>,
    level: RingLevel,
) -> (Vec<egui::Pos2>, usize) {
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
