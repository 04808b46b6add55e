//! The Quaternions tab: slerp against the matrix lerp (the determinant), playing t, and the
//! axis-angle picture.

use super::*;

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
