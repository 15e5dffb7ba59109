//! The window driven headlessly with egui_kittest: widgets found by their labels,
//! clicked, dragged and typed into, and the state and readouts checked. The
//! snapshot test draws the whole window (panels and the 3D picture) on the
//! software adapter and compares it with a stored image.

mod common;

use egui_kittest::kittest::Queryable;
use egui_kittest::{Harness, SnapshotOptions};
use versor::app::{VersorApp, ViewOptions};
use versor::scene::{SceneDoc, SceneName, params::HopfPattern};

const SIZE: egui::Vec2 = egui::vec2(1280.0, 800.0);

fn options(scene: &str) -> ViewOptions {
    ViewOptions {
        doc: Some(SceneDoc::load(scene).unwrap()),
        source: scene.to_owned(),
        reset_settings: true,
        // F12 in a test saves there, never in the working folder
        pictures_dir: Some(common::scratch_dir("app-pictures")),
        ..Default::default()
    }
}

/// A harness with no GPU renderer: the panels work, the picture says there is none.
fn harness(scene: &str) -> Harness<'static, VersorApp> {
    let opts = options(scene);
    let mut h = Harness::builder().with_size(SIZE).build_eframe(move |cc| VersorApp::new(cc, opts));
    h.run_steps(2);
    h
}

/// A harness of `size` points drawing the picture on the software adapter (the
/// caller has checked there is one, with [`adapter_or_skip`]).
fn gpu_harness(opts: ViewOptions, size: egui::Vec2) -> Harness<'static, VersorApp> {
    Harness::builder().with_size(size).wgpu().build_eframe(move |cc| VersorApp::new(cc, opts))
}

#[test]
fn choosing_a_scene_in_the_picker_shows_it() {
    let mut h = harness("hopf");
    h.get_by_label("Scene").click();
    h.run_steps(2);
    h.get_by_label("gimbal").click();
    h.run_steps(2);
    assert_eq!(h.state().doc.scene, SceneName::Gimbal);
    assert_eq!(h.state().scene().name, SceneName::Gimbal);
    // the gimbal parameters are now the ones on show
    assert!(h.query_by_label("linked views (±q on S³, its fiber, S²)").is_some());
}

#[test]
fn the_window_is_named_after_the_scene_it_shows() {
    let mut h = harness("gimbal-lock-ypr");
    h.run_steps(2);
    assert_eq!(h.state().window_title(), "Gimbal lock in yaw, pitch, roll - versor");
    // a preset loaded by its key names the window again
    h.key_press(egui::Key::Num8);
    h.run_steps(2);
    let title = h.state().scene().title.clone();
    assert!(title.to_lowercase().contains("belt"), "{title}");
    assert_eq!(h.state().window_title(), format!("{title} - versor"));
}

#[test]
fn the_values_panel_names_each_number_as_a_reader_would() {
    let h = harness("belt-trick");
    assert!(h.query_by_label("q from its start, on S³").is_some());
    assert!(h.query_by_label("the rotation from its start").is_some());
    assert!(h.query_by_label_contains("turn/").is_none(), "no plot paths");
    // on the rig the angles and the lock are in Orientation, not again in Values;
    // what Euler vs slerp measures is in Values
    let h = harness("gimbal-lock-ypr");
    assert!(h.query_by_label("Values").is_none());
    assert!(h.query_by_label("from gimbal lock").is_none());
    let h = harness("euler-vs-slerp");
    assert!(h.query_by_label("Euler-angle path from slerp").is_some());
    // in the order the scene states them, not by plot name: the gyro's error before
    // the bound the bias alone sets it, the exponential map's turn before |φ|
    let row = |h: &Harness<'_, VersorApp>, label: &str| h.get_by_label(label).rect().min.y;
    let h = harness("gyro-drift");
    assert!(row(&h, "estimate off by") < row(&h, "bias alone would give at most"));
    let h = harness("exp-map");
    assert!(row(&h, "turned") < row(&h, "|φ|"));
    assert!(row(&h, "|φ|") < row(&h, "exp(φ₀ + t n) off by"));
}

fn q_readout(h: &Harness<'_, VersorApp>) -> String {
    // the first readout is q, the second −q
    h.query_all_by_label_contains("q = (").next().and_then(|n| n.value()).unwrap_or_default()
}

/// The pitch slider (its number field carries the same label).
fn pitch<'a>(h: &'a Harness<'_, VersorApp>) -> egui_kittest::Node<'a> {
    h.get(egui_kittest::kittest::by().label("pitch (about Y)").role(egui::accesskit::Role::Slider))
}

#[test]
fn pitch_ninety_in_zyx_shows_the_lock_warning_and_it_goes_away_again() {
    let mut h = harness("gimbal");
    assert_eq!(h.state().doc.gimbal.sequence, "ZYX");
    let before = q_readout(&h);
    assert!(h.query_by_label_contains("GIMBAL LOCK").is_none());
    pitch(&h).set_value_accesskit(90.0);
    h.run_steps(3);
    assert_eq!(h.state().doc.gimbal.angles_deg[1], 90.0);
    let locked = q_readout(&h);
    assert_ne!(before, locked, "the quaternion readout follows the slider");
    assert!(h.query_by_label_contains("GIMBAL LOCK").is_some(), "warning at pitch 90°");
    assert!(h.query_by_label_contains("0.0° from gimbal lock").is_some());
    pitch(&h).set_value_accesskit(45.0);
    h.run_steps(3);
    assert!(h.query_by_label_contains("GIMBAL LOCK").is_none(), "warning gone at 45°");
    assert!(h.query_by_label_contains("45.0° from gimbal lock").is_some());
}

#[test]
fn a_new_sequence_keeps_the_rotation_or_the_angles_as_asked() {
    use versor::math::{euler, quat};
    let mut h = harness("gimbal");
    let rotation = |h: &Harness<'_, VersorApp>| {
        let g = &h.state().doc.gimbal;
        euler::from_euler(g.sequence.parse().unwrap(), g.angles_deg.map(f64::to_radians))
    };
    let (q, angles) = (rotation(&h), h.state().doc.gimbal.angles_deg);
    // intrinsic ZYX to extrinsic zyx: the same rotation, other angles (scipy's
    // from_euler('zyx', [15, 25, 30], degrees=True) is ZYX [30, 25, 15]'s rotation
    // reversed in order, so the angles do change)
    h.get_by_label("extrinsic").click();
    h.run_steps(3);
    assert_eq!(h.state().doc.gimbal.sequence, "zyx");
    assert!(quat::angle_between(rotation(&h), q) < 1e-9, "the body stays where it is");
    assert_ne!(h.state().doc.gimbal.angles_deg, angles);
    // as do the two orientations Euler vs slerp runs between
    let g = &h.state().doc.gimbal;
    let to = euler::from_euler("zyx".parse().unwrap(), g.to_deg.map(f64::to_radians));
    let was = euler::from_euler(
        "ZYX".parse().unwrap(),
        versor::scene::params::GimbalParams::default().to_deg.map(f64::to_radians),
    );
    assert!(quat::angle_between(to, was) < 1e-9);
    // a demonstration playing plays on, between the same orientations
    h.get_by_label("Euler vs slerp").click();
    h.run_steps(2);
    let ends = |h: &Harness<'_, VersorApp>| {
        let g = &h.state().doc.gimbal;
        let seq = g.sequence.parse().unwrap();
        [g.from_deg, g.to_deg].map(|d| euler::from_euler(seq, d.map(f64::to_radians)))
    };
    let before = ends(&h);
    h.get_by_label("intrinsic").click();
    h.run_steps(3);
    assert_eq!(h.state().doc.gimbal.sequence, "ZYX");
    assert_eq!(h.state().doc.gimbal.demo, versor::scene::params::GimbalDemo::Interpolate);
    for (a, b) in before.iter().zip(ends(&h)) {
        assert!(quat::angle_between(*a, b) < 1e-9);
    }
    h.get_by_label("extrinsic").click();
    h.run_steps(3);
    assert_eq!(h.state().doc.gimbal.sequence, "zyx");
    // and without: the angle values stay, the body turns
    h.get_by_label("same rotation").click();
    h.run_steps(2);
    assert!(!h.state().keep_rotation);
    let (q, angles) = (rotation(&h), h.state().doc.gimbal.angles_deg);
    h.get_by_label("intrinsic").click();
    h.run_steps(3);
    assert_eq!(h.state().doc.gimbal.sequence, "ZYX");
    assert_eq!(h.state().doc.gimbal.angles_deg, angles);
    assert!(quat::angle_between(rotation(&h), q) > 1e-3, "the same angles in another sequence");
}

#[test]
fn the_panels_leave_a_value_beyond_their_sliders_as_it_is() {
    // a scene's values may lie beyond a slider's travel, or between its steps; showing
    // them must not change them (a slider that clamped and rounded what it showed
    // turned a typed quaternion by 0.05° and cut a 120 s period to 60 s)
    for (scene, sets) in [
        ("gimbal", &["gimbal.period_s=120", "gimbal.angles_deg=[200.123456, 17.654321, -190.5]"][..]),
        // (and a pole written unnormalized, which a field of -1 to 1 once cut to [1, 1, 0, 0])
        ("hopf", &["hopf.tube_radius=0.5", "hopf.pole=[2, 3, 0, 0]"]),
    ] {
        let mut doc = SceneDoc::load(scene).unwrap();
        for set in sets {
            doc.set(set).unwrap();
        }
        let opts = ViewOptions { doc: Some(doc.clone()), ..options(scene) };
        let mut h = Harness::builder().with_size(SIZE).build_eframe(move |cc| VersorApp::new(cc, opts));
        h.run_steps(4);
        assert_eq!(h.state().doc, doc, "{scene}");
    }
    // and a typed quaternion is the rotation shown, not the nearest tenth of a degree
    let mut h = harness("gimbal");
    type_and_set(&mut h, "quaternion (w x y z)", "0.9 0.1 0.2 0.3", "Set quaternion");
    h.run_steps(3);
    let g = &h.state().doc.gimbal;
    let q = versor::math::euler::from_euler(g.sequence.parse().unwrap(), g.angles_deg.map(f64::to_radians));
    let typed = glam::DQuat::from_xyzw(0.1, 0.2, 0.3, 0.9).normalize();
    assert!(versor::math::quat::angle_between(q, typed) < 1e-9, "{:?}", g.angles_deg);
    // and the readouts are of it (they were of the angles the sliders showed)
    assert!(q_readout(&h).contains("+0.9234, +0.1026, +0.2052, +0.3078"), "{}", q_readout(&h));
}

#[test]
fn an_animation_plays_at_a_high_frame_rate_too() {
    // frames of 1/240 s: the time slider once rounded the time to its 0.01 s shown
    // every frame, so that at this rate an animation never moved
    let opts = options("belt-trick");
    let mut h =
        Harness::builder().with_size(SIZE).with_step_dt(1.0 / 240.0).build_eframe(move |cc| VersorApp::new(cc, opts));
    h.run_steps(2);
    let start = h.state().time;
    h.run_steps(48);
    let played = h.state().time - start;
    assert!((played - 0.2).abs() < 0.02, "{played} s played in 48 frames of 1/240 s");
}

/// Types `text` into the field labelled `field` over what it held and presses the
/// button labelled `set`.
fn type_and_set(h: &mut Harness<'_, VersorApp>, field: &str, text: &str, set: &str) {
    h.get_by_label(field).click();
    h.run_steps(1);
    // (the field keeps what was typed before: select it all and clear it)
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.run_steps(1);
    h.key_press(egui::Key::Delete);
    h.run_steps(1);
    h.get_by_label(field).type_text(text);
    h.run_steps(1);
    h.get_by_label(set).click();
    h.run_steps(3);
}

#[test]
fn a_typed_quaternion_sets_the_angles() {
    let mut h = harness("gimbal");
    // 30° about z, 0.2588 = sin 15°, 0.9659 = cos 15°: yaw 30°, pitch 0, roll 0
    type_and_set(&mut h, "quaternion (w x y z)", "0.9659258 0 0 0.2588190", "Set quaternion");
    let a = h.state().doc.gimbal.angles_deg;
    assert!((a[0] - 30.0).abs() < 1e-4 && a[1].abs() < 1e-4 && a[2].abs() < 1e-4, "{a:?}");
    assert!(h.state().typed_message.as_deref().unwrap_or("").contains("30.00°"));
}

#[test]
fn axis_angle_a_rotation_vector_mrp_and_a_gibbs_vector_typed_set_the_angles() {
    let mut h = harness("gimbal");
    let angles = |h: &Harness<'_, VersorApp>| h.state().doc.gimbal.angles_deg;
    let near = |a: [f64; 3], b: [f64; 3]| a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-5);
    // 90° about z, as the axis-angle readout prints it (the angle in degrees)
    type_and_set(&mut h, "axis, angle (x y z, °)", "(+0.0000, +0.0000, +1.0000), 90.00°", "Set");
    assert!(near(angles(&h), [90.0, 0.0, 0.0]), "{:?}", angles(&h));
    // each other kind, picked from the list: 120° about (1, 1, 1)/√3, the rotation that
    // takes x to y, y to z and z to x, whose ZYX angles are (90°, 0°, 90°)
    let third = 1.0 / 3f64.sqrt();
    let rotvec = format!("({0}, {0}, {0}) rad", 120f64.to_radians() * third);
    let mrp = format!("{0} {0} {0}", 30f64.to_radians().tan() * third);
    for (kind, text) in
        [("rotation vector (rad)", rotvec.as_str()), ("MRP (n tan θ/4)", &mrp), ("Gibbs vector (n tan θ/2)", "1 1 1")]
    {
        h.get_by_label("typed as").click();
        h.run_steps(2);
        h.get_by_label(kind).click();
        h.run_steps(2);
        assert_eq!(h.state().typed_other_kind.label(), kind);
        type_and_set(&mut h, kind, text, "Set");
        assert!(near(angles(&h), [90.0, 0.0, 90.0]), "{kind}: {:?}", angles(&h));
        assert!(h.state().typed_message.as_deref().unwrap_or("").contains("angles (90.00°, 0.00°, 90.00°)"));
        // and the readouts give it every way, the Gibbs vector n tan 60° = (1, 1, 1)
        assert!(h.query_by_label("(+1.0000, +1.0000, +1.0000)").is_some(), "{kind}: no Gibbs readout of (1, 1, 1)");
    }
    // a zero axis is refused, the angles kept
    h.get_by_label("typed as").click();
    h.run_steps(2);
    h.get_by_label("axis, angle (x y z, °)").click();
    h.run_steps(2);
    type_and_set(&mut h, "axis, angle (x y z, °)", "0 0 0 30", "Set");
    assert!(near(angles(&h), [90.0, 0.0, 90.0]), "{:?}", angles(&h));
    assert_eq!(
        h.state().typed_message.as_deref(),
        Some("not a rotation: the rotation axis is zero (only a zero angle may go with it)")
    );
    // a half-turn has no Gibbs vector, and its readout says so
    type_and_set(&mut h, "axis, angle (x y z, °)", "0 0 1 180", "Set");
    assert!(near(angles(&h), [180.0, 0.0, 0.0]), "{:?}", angles(&h));
    h.get_by_label("none at a half-turn");
    assert!(h.state().typed_message.as_deref().is_some_and(|m| m.starts_with("angles (")));
    // an angle too large for its float to hold to a billionth of a radian is taken and
    // said to be a slip: 1e17° is a multiple of 16° (2⁵⁶ ≤ 1e17 < 2⁵⁷), and 280° past a
    // whole number of turns (1e17 ≡ 0 mod 40, ≡ 1 mod 9)
    type_and_set(&mut h, "axis, angle (x y z, °)", "0 0 1 1e17", "Set");
    assert!(near(angles(&h), [-80.0, 0.0, 0.0]), "{:?}", angles(&h));
    let message = h.state().typed_message.clone().unwrap_or_default();
    assert!(message.starts_with("an angle of 1e17° is held by its float only to steps of 16°"), "{message}");
}

#[test]
fn the_orientation_panel_starts_the_exponential_maps_turn() {
    let mut h = harness("exp-map");
    if h.query_by_label("Start the turn here (R₀)").is_none() {
        h.get_by_label("Orientation").click();
        h.run_steps(2);
    }
    // 30° about z
    type_and_set(&mut h, "quaternion (w x y z)", "0.9659258 0 0 0.2588190", "Set quaternion");
    h.get_by_label("Start the turn here (R₀)").click();
    h.run_steps(2);
    let s = h.state().doc.exp_map.start_deg;
    assert!(s[0].abs() < 1e-4 && s[1].abs() < 1e-4 && (s[2] - 30.0).abs() < 1e-4, "{s:?}");
    assert_eq!(h.state().doc.scene, SceneName::ExpMap);
}

#[test]
fn a_typed_matrix_at_lock_says_which_solution_was_picked() {
    let mut h = harness("gimbal");
    // R_y(90°): pitch 90° in ZYX, a lock
    type_and_set(&mut h, "matrix (9 numbers, row-major)", "0 0 1  0 1 0  -1 0 0", "Set matrix");
    let a = h.state().doc.gimbal.angles_deg;
    assert!((a[1] - 90.0).abs() < 1e-6 && a[2] == 0.0, "{a:?}");
    assert!(h.state().typed_message.as_deref().unwrap_or("").contains("at gimbal lock"));
    assert!(h.query_by_label_contains("GIMBAL LOCK").is_some());
    // its readouts exact where they are 0: no −0.0000 from a product of sines
    assert!(h.query_by_label_contains("-0.0000").is_none());
    assert!(h.query_by_label_contains("+0.0000 +0.0000 +1.0000").is_some());
}

#[test]
fn a_parameter_says_what_it_does_on_hover() {
    let mut h = harness("hopf");
    h.get_all_by_label("tube radius").next().unwrap().hover();
    h.run_steps(40); // tooltips wait for the pointer to rest
    assert!(h.query_by_label_contains("tube radius of the fibers, scene units").is_some());
}

#[test]
fn a_vector_s_number_typed_past_its_bound_is_held_there_not_infinite() {
    // Euler vs slerp's start: "9" typed after "1e308" (a fat finger, a paste) was
    // infinity, and the rig's angles from it NaN (a panic in a debug build)
    let mut h = harness("euler-vs-slerp");
    h.get_by_label("from (°) x").click();
    h.run_steps(1);
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.run_steps(1);
    h.get_by_label("from (°) x").type_text("1e3089");
    h.key_press(egui::Key::Enter);
    h.run_steps(3);
    let from = h.state().doc.gimbal.from_deg;
    assert_eq!(from[0], versor::scene::params::bounds::MAX_ANGLE_DEG, "{from:?}");
    assert!(h.state().scene().scalars.iter().all(|s| s.value.is_finite()));
}

#[test]
fn a_bad_typed_rotation_is_refused_with_a_reason() {
    let mut h = harness("gimbal");
    let before = h.state().doc.gimbal.angles_deg;
    type_and_set(&mut h, "matrix (9 numbers, row-major)", "1 0 0 0 1 0 0 0 2", "Set matrix");
    assert_eq!(h.state().doc.gimbal.angles_deg, before);
    assert!(h.state().typed_message.as_deref().unwrap_or("").starts_with("not a rotation"));
}

#[test]
fn the_lecture_keys_load_presets_toggle_play_and_hide_the_panels() {
    use versor::scene::params::PRESETS;
    let mut h = harness("hopf");
    h.key_press(egui::Key::Num5);
    h.run_steps(2);
    assert_eq!(h.state().source, PRESETS[4].name);
    // a presenter's clicker: Page Down and Up step through the presets, and stop at the ends
    let page = |h: &mut Harness<'_, VersorApp>, key: egui::Key, times: usize| {
        for _ in 0..times {
            h.key_press(key);
            h.run_steps(1);
        }
        h.state().source.clone()
    };
    assert_eq!(page(&mut h, egui::Key::PageDown, 1), PRESETS[5].name);
    assert_eq!(page(&mut h, egui::Key::PageUp, 2), PRESETS[3].name);
    assert_eq!(page(&mut h, egui::Key::PageDown, 20), PRESETS[PRESETS.len() - 1].name);
    assert_eq!(page(&mut h, egui::Key::PageUp, 20), PRESETS[0].name);
    // from a scene that is no preset, Page Down starts at the first
    let mut other = harness("exp-map");
    assert_eq!(page(&mut other, egui::Key::PageDown, 1), PRESETS[0].name);
    h.key_press(egui::Key::Num5);
    h.run_steps(2);
    let playing = h.state().playing;
    h.key_press(egui::Key::Space);
    h.run_steps(1);
    assert_ne!(h.state().playing, playing);
    h.key_press(egui::Key::H);
    h.run_steps(2);
    assert!(!h.state().panels);
    assert!(h.query_by_label("Scene").is_none(), "no panels once hidden");
    h.event(egui::Event::Text("+".into()));
    h.run_steps(1);
    assert!(h.state().ui_scale > 1.05, "+ scales the UI up");
    h.event(egui::Event::Text("?".into()));
    h.run_steps(2);
    assert!(h.state().help);
    assert!(h.query_by_label_contains("load the presets (or slides)").is_some());
    assert!(h.query_by_label(PRESETS[8].name).is_some(), "the ninth preset, listed beside the keys");
}

#[test]
fn a_clicker_s_blank_key_blacks_the_screen_until_the_next_key_or_click() {
    let mut h = harness("hopf-link");
    h.run_steps(2);
    for (blank_with, back_with) in [(egui::Key::B, Some(egui::Key::PageDown)), (egui::Key::Period, None)] {
        h.key_press(blank_with);
        h.run_steps(2);
        assert!(h.state().blank, "{blank_with:?} blanks");
        assert!(h.query_by_label("Scene").is_none() && h.query_by_label("Reset camera").is_none(), "nothing shown");
        match back_with {
            // the key that brings it back does nothing more: the same slide
            Some(key) => {
                h.key_press(key);
                h.run_steps(2);
                assert_eq!(h.state().source, "hopf-link", "{key:?} only brought the picture back");
            }
            None => {
                click_at(&mut h, egui::pos2(SIZE.x * 0.75, SIZE.y * 0.5));
                h.run_steps(1);
            }
        }
        assert!(!h.state().blank && h.query_by_label("Scene").is_some(), "back after {back_with:?}");
    }
    // F5 (a clicker's start button: fullscreen, as F11, which egui_kittest does not
    // carry out) and Esc change nothing else
    for key in [egui::Key::F5, egui::Key::Escape] {
        h.key_press(key);
        h.run_steps(1);
        assert_eq!((h.state().source.as_str(), h.state().blank, h.state().panels), ("hopf-link", false, true));
    }
}

#[test]
fn the_demonstration_buttons_play_the_classics() {
    let mut h = harness("hopf");
    h.get_by_label("Drive into gimbal lock").click();
    h.run_steps(2);
    assert_eq!(h.state().source, "gimbal-lock-ypr");
    assert!(h.state().playing);
    assert_eq!(h.state().doc.gimbal.demo, versor::scene::params::GimbalDemo::IntoLock);
    assert!(h.state().scene().animated);
    // and out of it: the same rig, the demonstration that turns out of lock
    h.get_by_label("… and out of it").click();
    h.run_steps(2);
    assert_eq!(h.state().doc.gimbal.demo, versor::scene::params::GimbalDemo::OutOfLock);
    assert!(h.state().playing && h.state().scene().animated);
    // half way through: the quarter turn that moves the rings and not the body
    let period = h.state().doc.gimbal.period_s;
    h.state_mut().time = 0.5 * period;
    h.run_steps(2);
    let notes = h.state().scene().notes.join(" ");
    assert!(notes.contains("the rings move, the body does not"), "{notes}");
    assert!(h.state().scene().layer("world", "rig/lost_axis").is_some());
    // F12's flags say what the button changed in the preset: read back, they make
    // the scene shown
    let flags = h.state().render_flags();
    let mut again = versor::scene::SceneDoc::load(&h.state().source).unwrap();
    for set in flags.split(" --set ").skip(1) {
        again.set(set.trim_matches('\'')).unwrap();
    }
    assert_eq!(again, h.state().doc, "{flags}");
    assert!(flags.contains("gimbal.demo=\"out-of-lock\"") && flags.contains("gimbal.period_s=16"), "{flags}");
    h.get_by_label("Belt trick: 720°").click();
    h.run_steps(2);
    assert_eq!(h.state().doc.scene, SceneName::DoubleCover);
    h.get_by_label("Exponential map").click();
    h.run_steps(2);
    assert_eq!(h.state().doc.scene, SceneName::ExpMap);
    assert!(h.state().playing && h.state().scene().animated);
}

/// Drags the pointer from `from` by `by`, a frame at each end (the picture moves a
/// frame after the pointer), and lets go.
fn drag(h: &mut Harness<'_, VersorApp>, from: egui::Pos2, by: egui::Vec2) {
    h.drag_at(from);
    h.run_steps(1);
    h.hover_at(from + by);
    h.run_steps(1);
    h.drop_at(from + by);
}

/// Clicks the middle of the S² inset (the picture filling the window).
fn click_s2(h: &mut Harness<'_, VersorApp>) {
    let layout = versor::render::Layout::new(&h.state().scene().views, SIZE.x as u32, SIZE.y as u32);
    let r = layout.rects[1];
    click_at(h, egui::pos2(r.x + r.w / 2.0, r.y + r.h / 2.0));
}

/// Moves the pointer to `at` and clicks there.
fn click_at(h: &mut Harness<'_, VersorApp>, at: egui::Pos2) {
    h.hover_at(at);
    h.run_steps(1);
    for pressed in [true, false] {
        let button = egui::PointerButton::Primary;
        h.event(egui::Event::PointerButton { pos: at, button, pressed, modifiers: Default::default() });
        h.run_steps(1);
    }
    h.run_steps(1);
}

#[test]
fn clicking_on_the_s2_view_adds_a_fiber_there() {
    let mut h = harness("hopf-link");
    h.key_press(egui::Key::H); // the picture fills the window
    h.run_steps(2);
    let n = h.state().doc.hopf.points.len();
    click_s2(&mut h);
    let p = &h.state().doc.hopf;
    assert_eq!(p.pattern, HopfPattern::Points);
    assert_eq!(p.points.len(), n + 1, "one fiber added");
    // the new base point is on the side of S² facing the inset's camera
    let added = glam::DVec3::from_array(*p.points.last().unwrap());
    let eye = versor::render::Camera::for_view(&h.state().scene().views[1]).eye.normalize();
    assert!((added.length() - 1.0).abs() < 1e-9 && added.dot(eye) > 0.95, "{added}");
    // F12's command names it to a millionth (clicked, it came to 16 digits), and
    // the points it names are the fibers shown
    let flags = h.state().render_flags();
    let set = flags.split(' ').find_map(|w| w.strip_prefix("'hopf.points=")).expect(&flags);
    let set = set.trim_end_matches('\'');
    let digits = set.split([',', '[', ']']).filter(|x| !x.is_empty()).map(|x| x.split('.').nth(1).map_or(0, str::len));
    assert!(digits.clone().all(|d| d <= 6) && digits.count() == 3 * (n + 1), "{set}");
    let mut d = h.state().doc.clone();
    d.set(&format!("hopf.points={set}")).unwrap();
    let named = glam::DVec3::from_array(*d.hopf.points.last().unwrap());
    assert!(named.distance(added) < 1e-6 && d.hopf.points.len() == n + 1, "{named} against {added}");
}

/// The hopf scene with the fibers over `points` (`hopf.points`), the picture filling
/// the window.
fn fibers_over(points: &str) -> Harness<'static, VersorApp> {
    let mut h = harness("hopf");
    for s in ["hopf.pattern=\"points\"".to_owned(), format!("hopf.points={points}")] {
        h.state_mut().doc.set(&s).unwrap();
    }
    h.key_press(egui::Key::H);
    h.run_steps(3);
    h
}

/// The hopf scene with `count` random fibers, the picture filling the window.
fn random_fibers(count: u32) -> Harness<'static, VersorApp> {
    let mut h = harness("hopf");
    for s in ["hopf.pattern=random".to_owned(), format!("hopf.count={count}")] {
        h.state_mut().doc.set(&s).unwrap();
    }
    h.key_press(egui::Key::H);
    h.run_steps(3);
    h
}

#[test]
fn a_click_on_s2_keeps_a_pattern_too_big_for_the_points_list() {
    // 20,000 random fibers: turned into explicit points, half would be dropped
    let mut h = random_fibers(20000);
    click_s2(&mut h);
    let p = &h.state().doc.hopf;
    assert_eq!((p.pattern, p.count), (HopfPattern::Random, 20000), "the pattern is kept whole");
    let status = h.state().status.clone().unwrap_or_default();
    assert!(status.contains("fewer than 10000") && status.contains("20000"), "{status}");
}

/// Fiber `base`'s points on the main view, close together (under a pixel apart on
/// the screen for the scenes here), each with its distance from the eye.
fn fiber_on_screen(h: &Harness<'_, VersorApp>, base: glam::DVec3) -> Vec<([f32; 2], f64)> {
    let app = h.state();
    let p = &app.doc.hopf;
    let cam = app.orbit.to_camera();
    let layout = versor::render::Layout::new(&app.scene().views, SIZE.x as u32, SIZE.y as u32);
    let (r, vp) = (layout.rects[0], layout.rects[0].view_proj(&cam));
    let pc = versor::math::hopf::projected_fiber(base, versor::scene::params::unit_quat(p.pole));
    let black = versor::scene::Color::rgb(0, 0, 0);
    let reach = versor::scene::hopf_fiber_reach(p);
    let points = match versor::scene::clip_projected(&pc, black, p.tube_radius, reach) {
        Some(Ok(c)) => c.sample(8192),
        Some(Err(l)) => {
            l.points.windows(2).flat_map(|w| (0..256).map(move |k| w[0].lerp(w[1], k as f64 / 256.0))).collect()
        }
        None => Vec::new(),
    };
    points.into_iter().filter_map(|x| Some((r.project(&vp, x)?, cam.eye.distance(x)))).collect()
}

#[test]
fn hovering_where_two_fibers_cross_lights_the_one_in_front() {
    let mut h = harness("hopf-link");
    h.key_press(egui::Key::H); // the picture fills the window
    h.run_steps(2);
    let bases = versor::scene::hopf_base_points(&h.state().doc.hopf);
    let (a, b) = (fiber_on_screen(&h, bases[0]), fiber_on_screen(&h, bases[1]));
    // where the two cross on the screen, and which is nearer the eye there
    let mut crossings: Vec<([f32; 2], usize)> = Vec::new();
    for (pa, da) in &a {
        for (pb, db) in &b {
            let d2 = (pa[0] - pb[0]).powi(2) + (pa[1] - pb[1]).powi(2);
            let mid = [(pa[0] + pb[0]) / 2.0, (pa[1] + pb[1]) / 2.0];
            let seen = crossings.iter().any(|(c, _)| (c[0] - mid[0]).powi(2) + (c[1] - mid[1]).powi(2) < 400.0);
            if d2 < 0.25 && !seen {
                crossings.push((mid, if da < db { 0 } else { 1 }));
            }
        }
    }
    let fronts: Vec<usize> = crossings.iter().map(|c| c.1).collect();
    assert!(fronts.contains(&0) && fronts.contains(&1), "linked: each is in front at a crossing ({crossings:?})");
    for (at, front) in crossings {
        h.hover_at(egui::pos2(at[0], at[1]));
        h.run_steps(2);
        assert_eq!(h.state().hover, Some(front), "the fiber seen at {at:?}");
    }
}

#[test]
fn clicking_a_fiber_keeps_it_lit_and_clicking_again_lets_it_go() {
    let mut h = harness("hopf-link");
    h.key_press(egui::Key::H);
    h.run_steps(2);
    let bases = versor::scene::hopf_base_points(&h.state().doc.hopf);
    let (a, b) = (fiber_on_screen(&h, bases[0]), fiber_on_screen(&h, bases[1]));
    // a point of the first fiber well away from the second
    let (at, _) = a
        .iter()
        .copied()
        .find(|(p, _)| b.iter().all(|(q, _)| (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) > 900.0))
        .expect("apart somewhere");
    let at = egui::pos2(at[0], at[1]);
    click_at(&mut h, at);
    let lit = h.state().doc.hopf.highlight.clone();
    assert_eq!(lit.len(), 1, "{:?}", h.state().status);
    assert!((glam::DVec3::from_array(lit[0]).normalize() - bases[0]).length() < 1e-9, "the fiber clicked");
    // kept when the pointer leaves it, and drawn once, not again as the pointer's
    h.hover_at(egui::pos2(5.0, 5.0));
    h.run_steps(2);
    assert!(h.state().scene().layer("world", "fibers/highlighted").is_some());
    h.hover_at(at);
    h.run_steps(2);
    assert_eq!(h.state().hover, Some(0));
    assert!(h.state().scene().layer("world", "fibers/highlight").is_none(), "lit once");
    click_at(&mut h, at);
    assert!(h.state().doc.hopf.highlight.is_empty(), "let go: {:?}", h.state().status);
    h.run_steps(2);
    assert!(h.state().scene().layer("world", "fibers/highlighted").is_none());
}

#[test]
fn hovering_one_of_thirty_thousand_fibers_lights_one_under_the_pointer() {
    // (more than the 20,000 the pointer once searched at most)
    let mut h = random_fibers(30000);
    let at = [500.0f32, 420.0];
    h.hover_at(egui::pos2(at[0], at[1]));
    h.run_steps(2);
    let k = h.state().hover.expect("a fiber under the pointer among 30,000");
    let base = versor::scene::hopf_base_points(&h.state().doc.hopf)[k];
    let near = fiber_on_screen(&h, base)
        .iter()
        .map(|(p, _)| ((p[0] - at[0]).powi(2) + (p[1] - at[1]).powi(2)).sqrt())
        .fold(f32::INFINITY, f32::min);
    assert!(near < 6.0, "fiber {k} passes {near} px from the pointer");
}

#[test]
fn hovering_the_faint_end_of_a_fading_line_lights_nothing() {
    // the fiber over the north pole, a line through the projection's pole, fades out
    // towards its reach: where it is faint the pointer is on the background
    let mut h = fibers_over("[[0, 0, 1]]");
    // from far enough out to see the line's ends
    h.state_mut().orbit.zoom(1.0 / 6.0);
    h.run_steps(3);
    let app = h.state();
    let p = &app.doc.hopf;
    let pc = versor::math::hopf::projected_fiber(glam::DVec3::Z, versor::scene::params::unit_quat(p.pole));
    let black = versor::scene::Color::rgb(0, 0, 0);
    let Some(Err(line)) = versor::scene::clip_projected(&pc, black, p.tube_radius, versor::scene::hopf_fiber_reach(p))
    else {
        panic!("a line through the pole")
    };
    let fade = line.fade.expect("it fades");
    let cam = app.orbit.to_camera();
    let layout = versor::render::Layout::new(&app.scene().views, SIZE.x as u32, SIZE.y as u32);
    let (r, vp) = (layout.rects[0], layout.rects[0].view_proj(&cam));
    // points along it on the picture, well inside it, with their coverage
    let along: Vec<([f32; 2], f64)> = (0..=2000)
        .map(|k| line.points[0].lerp(line.points[1], f64::from(k) / 2000.0))
        .filter_map(|x| Some((r.project(&vp, x)?, fade.coverage_at(x.length()))))
        .filter(|(px, _)| px[0] > 20.0 && px[1] > 20.0 && px[0] < SIZE.x - 20.0 && px[1] < SIZE.y - 20.0)
        .collect();
    let faint = along.iter().filter(|(_, c)| *c < 0.15).min_by(|a, b| a.1.total_cmp(&b.1));
    let bright = along.iter().find(|(_, c)| *c == 1.0);
    let (Some(&(faint, cf)), Some(&(bright, _))) = (faint, bright) else {
        panic!(
            "the line's faint end and its bright middle on the picture: {} points, coverage {:?} to {:?}",
            along.len(),
            along.iter().map(|a| a.1).reduce(f64::min),
            along.iter().map(|a| a.1).reduce(f64::max)
        )
    };
    for (at, want) in [(bright, Some(0)), (faint, None), (bright, Some(0))] {
        h.hover_at(egui::pos2(at[0], at[1]));
        h.run_steps(2);
        assert_eq!(h.state().hover, want, "the pointer at {at:?} (the line covers {cf:.2} of the faint end)");
    }
}

#[test]
fn hovering_the_fiber_through_the_pole_lights_it() {
    // the fiber over the north pole runs through the projection's pole: a line,
    // searched as its clipped polyline, beside a circle searched as a circle
    let mut h = fibers_over("[[0, 0, 1], [1, 0, 0]]");
    let bases = versor::scene::hopf_base_points(&h.state().doc.hopf);
    let (line, circle) = (fiber_on_screen(&h, bases[0]), fiber_on_screen(&h, bases[1]));
    // a point of each well away from the other on the screen
    let apart = |of: &[([f32; 2], f64)], from: &[([f32; 2], f64)]| {
        of.iter()
            .map(|(p, _)| *p)
            .filter(|p| p[0] > 20.0 && p[1] > 20.0 && p[0] < SIZE.x - 20.0 && p[1] < SIZE.y - 20.0)
            .find(|p| from.iter().all(|(q, _)| (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) > 900.0))
            .expect("a point of the fiber 30 px from the other")
    };
    for (k, at) in [(0, apart(&line, &circle)), (1, apart(&circle, &line))] {
        h.hover_at(egui::pos2(at[0], at[1]));
        h.run_steps(2);
        assert_eq!(h.state().hover, Some(k), "the fiber at {at:?}");
    }
}

#[test]
fn hovering_a_fiber_swaps_only_the_highlight() {
    let mut h = harness("hopf-link");
    h.key_press(egui::Key::H); // the picture fills the window
    h.run_steps(2);
    let generation = h.state().content_generation;
    let circles = |h: &Harness<'_, VersorApp>| h.state().scene().layer("world", "fibers/circles").cloned();
    let before = circles(&h);
    // the pointer over the base point nearest the S² inset's camera
    let cam = versor::render::Camera::for_view(&h.state().scene().views[1]);
    let bases = versor::scene::hopf_base_points(&h.state().doc.hopf);
    let k = (0..bases.len()).max_by(|&a, &b| bases[a].dot(cam.eye).total_cmp(&bases[b].dot(cam.eye))).unwrap();
    let base = bases[k];
    let layout = versor::render::Layout::new(&h.state().scene().views, SIZE.x as u32, SIZE.y as u32);
    let r = layout.rects[1];
    let [x, y] = r.project(&r.view_proj(&cam), base).unwrap();
    h.hover_at(egui::pos2(x, y));
    h.run_steps(2);
    assert_eq!(h.state().hover, Some(k));
    let lit = h.state().scene().layer("world", "fibers/highlight").expect("the hovered fiber is highlighted");
    let versor::scene::Content::Circles(c) = &lit.content else { panic!("a circle") };
    // the highlight is the fiber over that base point
    let want = versor::math::hopf::projected_fiber(base, versor::math::s3::DEFAULT_POLE);
    let versor::math::s3::ProjectedCircle::Circle(want) = want else { panic!("not through the pole") };
    assert!((c[0].center - want.center).length() < 1e-9 && (c[0].radius - want.radius).abs() < 1e-9);
    assert!(h.state().scene().layer("s2", "base_points/highlight").is_some());
    // F12's flags name it, and `versor render` given them lights the same fiber
    let flags = h.state().render_flags();
    let set = flags.split(' ').find_map(|w| w.strip_prefix("'hopf.highlight=")).expect(&flags);
    let mut d = h.state().doc.clone();
    d.set(&format!("hopf.highlight={}", set.trim_end_matches('\''))).unwrap();
    let named = versor::scene::build(&d, h.state().time);
    let Some(versor::scene::Content::Circles(n)) = named.layer("world", "fibers/highlighted").map(|l| &l.content)
    else {
        panic!("{flags}: no fiber lit")
    };
    assert!((n[0].center - c[0].center).length() < 1e-5 && (n[0].tube_radius - c[0].tube_radius).abs() < 1e-12);
    // nothing else was rebuilt
    assert_eq!(h.state().content_generation, generation);
    assert_eq!(circles(&h), before);
    h.hover_at(egui::pos2(r.x + 2.0, r.y + 2.0)); // a corner of the inset, away from S²
    h.run_steps(2);
    assert_eq!(h.state().hover, None);
    assert!(h.state().scene().layer("world", "fibers/highlight").is_none());
    assert!(h.state().scene().layer("s2", "base_points/highlight").is_none());
    assert_eq!(h.state().content_generation, generation);
    // a tube radius edit is set on the scene as built: the same scene a fresh build
    // gives, without projecting a fiber again
    h.state_mut().doc.hopf.tube_radius *= 1.5;
    h.run_steps(2);
    assert_eq!(h.state().content_generation, generation);
    assert_eq!(h.state().scene(), &versor::scene::build(&h.state().doc, h.state().time));
    // a pole edit moves every fiber: built afresh, from the same base points
    let base_builds = h.state().base_point_builds;
    h.state_mut().doc.hopf.pole = [-0.9, 0.3, 0.0, 0.1];
    h.run_steps(2);
    assert_eq!(h.state().content_generation, generation + 1);
    assert_eq!(h.state().base_point_builds, base_builds);
    assert_eq!(h.state().scene(), &versor::scene::build(&h.state().doc, h.state().time));
    // and a new pattern draws new base points
    h.state_mut().doc.hopf.pattern = HopfPattern::Random;
    h.run_steps(2);
    assert_eq!(h.state().base_point_builds, base_builds + 1);
    assert_eq!(h.state().scene(), &versor::scene::build(&h.state().doc, h.state().time));
}

#[test]
fn a_spinning_hopf_scene_keeps_its_base_points_from_frame_to_frame() {
    let mut h = harness("hopf");
    h.state_mut().doc.hopf.spin_deg_per_s = 40.0;
    h.state_mut().playing = true;
    h.run_steps(2);
    let (builds, frames) = (h.state().base_point_builds, h.state().content_generation);
    for _ in 0..5 {
        h.state_mut().time += 0.1;
        h.run_steps(1);
    }
    assert!(h.state().content_generation >= frames + 5, "every frame is a new picture");
    assert_eq!(h.state().base_point_builds, builds, "from the same base points");
    assert_eq!(h.state().scene(), &versor::scene::build(&h.state().doc, h.state().time));
}

#[test]
fn the_labels_over_the_picture_keep_off_the_views_titles_the_notes_and_other_views() {
    use versor::app::Overlaid;
    // the belt trick's "q at |x| = 4.5" mark, at its inset's top edge, lay over the
    // inset's title in the window at 5.69 s; the rig's roll label could stand on the
    // notes in a small window
    let mut checked = 0;
    let presets = [
        ("belt-trick", None, 10.0),
        ("gimbal-lock-ypr", None, 10.0),
        ("gimbal-lock-ypr", Some("gimbal.demo=out-of-lock"), 10.0),
        ("euler-vs-slerp", None, 8.0),
        ("exp-map", None, 12.0),
    ];
    for (scene, set, period) in presets {
        for size in [SIZE, egui::vec2(900.0, 500.0), egui::vec2(640.0, 360.0)] {
            let mut opts = options(scene);
            if let (Some(doc), Some(set)) = (opts.doc.as_mut(), set) {
                doc.set(set).unwrap();
            }
            let mut h = Harness::builder().with_size(size).build_eframe(move |cc| VersorApp::new(cc, opts));
            h.state_mut().playing = true;
            h.run_steps(2);
            // playing from moments across the cycle, a label's glide to a new place
            // checked at every frame too
            for frame in 0..12 * 8 {
                if frame % 8 == 0 {
                    h.state_mut().time = period * f64::from(frame / 8) / 12.0 + 0.09;
                }
                h.run_steps(1);
                let text = h.state().overlay_text();
                let titles = text.iter().filter(|t| t.0 == Overlaid::Title).count();
                assert_eq!(titles, h.state().scene().views.len(), "{scene}: a title a view");
                let written: Vec<_> = text.iter().filter(|t| t.0 == Overlaid::Title || t.0 == Overlaid::Note).collect();
                let insets: Vec<_> = text.iter().filter(|t| t.0 == Overlaid::Inset).collect();
                for (_, label, at) in text.iter().filter(|t| t.0 == Overlaid::Label) {
                    let when = format!("{scene} at {:.2} s in {size:?}: {label:?} at {at:?}", h.state().time);
                    for (_, title, t) in &written {
                        // (rectangles that only touch are apart)
                        assert!(!at.shrink(0.5).intersects(*t), "{when} over {title:?} at {t:?}");
                    }
                    // inside an inset (one of its own) or clear of it (one of the main view)
                    for (_, inset, r) in &insets {
                        let apart = !at.shrink(0.5).intersects(*r);
                        assert!(apart || r.contains_rect(at.shrink(0.5)), "{when} across the inset {inset:?} at {r:?}");
                    }
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 500, "{checked} labels");
}

#[test]
fn a_still_scene_greys_its_play_controls_until_it_moves() {
    use egui_kittest::kittest::NodeT;
    let mut h = harness("nested-tori");
    let greyed = |h: &Harness<'_, VersorApp>, label: &str| h.get_by_label(label).accesskit_node().is_disabled();
    assert!(greyed(&h, "Pause") && greyed(&h, "loop"), "nothing plays in a still scene");
    h.get_by_label("spin S³").click();
    h.run_steps(2);
    assert!(h.state().scene().animated);
    assert!(!greyed(&h, "Pause") && !greyed(&h, "loop"), "S³ turning plays");
}

#[test]
fn the_camera_follows_the_scenes_own_until_it_is_moved() {
    let mut h = harness("hopf");
    assert_eq!(h.state().orbit.distance, 8.0, "the nested tori's");
    // many random fibers stand the scene's camera back, and the window's with it
    h.state_mut().doc.hopf.pattern = HopfPattern::Random;
    h.state_mut().doc.hopf.count = 10_000;
    h.run_steps(2);
    let far = versor::scene::hopf_random_view_distance(10_000);
    assert!((h.state().orbit.distance - far).abs() < 1e-9, "{:?}", h.state().orbit);
    // a camera the user moved stays where it was put
    drag(&mut h, egui::pos2(700.0, 400.0), egui::vec2(120.0, 40.0));
    h.run_steps(1);
    let moved = h.state().orbit;
    h.state_mut().doc.hopf.count = 1000;
    h.run_steps(2);
    assert_eq!(h.state().orbit, moved);
    // and R puts it back where the scene looks from
    h.key_press(egui::Key::R);
    h.run_steps(1);
    assert_eq!(h.state().orbit.distance, 16.0);
}

#[test]
fn dragging_the_picture_orbits_and_double_click_resets() {
    let mut h = harness("gimbal");
    let start = h.state().orbit;
    drag(&mut h, egui::pos2(700.0, 400.0), egui::vec2(120.0, 40.0));
    h.run_steps(1);
    let moved = h.state().orbit;
    assert!((moved.azimuth_rad - start.azimuth_rad).abs() > 0.1, "{moved:?}");
    assert!((moved.elevation_rad - start.elevation_rad).abs() > 0.05);
    h.key_press(egui::Key::R);
    h.run_steps(1);
    assert_eq!(h.state().orbit, start);
}

#[test]
fn a_time_given_on_the_command_line_opens_the_window_there_paused() {
    // the into-lock demonstration at 3.38 s: pitch at 90°
    let opts = ViewOptions { time: Some(3.38), ..options("gimbal-lock-ypr") };
    let mut h = Harness::builder().with_size(SIZE).build_eframe(move |cc| VersorApp::new(cc, opts));
    h.run_steps(3);
    assert_eq!(h.state().time, 3.38);
    assert!(!h.state().playing, "paused");
    assert!(h.query_by_label_contains("GIMBAL LOCK").is_some(), "the picture of that moment");
    assert!(h.state().render_flags().ends_with("--time 3.38"), "{}", h.state().render_flags());
    h.key_press(egui::Key::Space);
    h.run_steps(2);
    assert!(h.state().playing);
}

#[test]
fn the_arrow_keys_step_the_time_a_frame_at_a_time_and_home_and_end_go_to_its_ends() {
    use egui::{Key, Modifiers};
    let mut h = harness("belt-trick");
    let period = h.state().scene().period_secs;
    assert!(period > 2.0 && h.state().looping, "the belt trick loops over {period} s");
    let press = |h: &mut Harness<'_, VersorApp>, modifiers: Modifiers, key: Key| {
        h.key_press_modifiers(modifiers, key);
        h.run_steps(1);
        h.state().time
    };
    let near = |a: f64, b: f64| (a - b).abs() < 1e-9;
    let on_grid = |t: f64| near(t * 30.0, (t * 30.0).round());
    // playing: a step pauses there, on the grid of thirtieths of a second
    assert!(h.state().playing);
    let t = press(&mut h, Modifiers::NONE, Key::ArrowRight);
    assert!(on_grid(t) && t > 0.0 && !h.state().playing, "{t}");
    // from between two frames, to the next one (15.3 frames in: the 16th)
    h.state_mut().time = 0.51;
    let t = press(&mut h, Modifiers::NONE, Key::ArrowRight);
    assert!(near(t, 16.0 / 30.0), "{t}");
    let t = press(&mut h, Modifiers::NONE, Key::ArrowLeft);
    let t2 = press(&mut h, Modifiers::NONE, Key::ArrowLeft);
    assert!(near(t, 15.0 / 30.0) && near(t2, 14.0 / 30.0), "{t} {t2}");
    // Shift: a second, to the next whole one
    assert!(near(press(&mut h, Modifiers::SHIFT, Key::ArrowRight), 1.0));
    assert!(near(press(&mut h, Modifiers::SHIFT, Key::ArrowRight), 2.0));
    assert_eq!(press(&mut h, Modifiers::NONE, Key::Home), 0.0);
    // looping: back from the start goes round to the end, on from the end to the start
    let t = press(&mut h, Modifiers::NONE, Key::ArrowLeft);
    assert!(near(t, period - 1.0 / 30.0), "{t} of {period}");
    assert_eq!(press(&mut h, Modifiers::NONE, Key::End), period);
    assert!(!h.state().playing);
    let t = press(&mut h, Modifiers::NONE, Key::ArrowRight);
    assert!(t < 0.1, "{t}: round to the start");
    // not looping: held at the ends
    h.state_mut().looping = false;
    assert_eq!(press(&mut h, Modifiers::NONE, Key::End), period);
    assert_eq!(press(&mut h, Modifiers::NONE, Key::ArrowRight), period);
    assert_eq!(press(&mut h, Modifiers::NONE, Key::Home), 0.0);
    assert_eq!(press(&mut h, Modifiers::NONE, Key::ArrowLeft), 0.0);
    // the picture follows: a frame on, the body has turned (the turn angle's value)
    let angle = |h: &Harness<'_, VersorApp>| h.state().scene().notes.clone();
    let before = angle(&h);
    press(&mut h, Modifiers::SHIFT, Key::ArrowRight);
    h.run_steps(1);
    assert_ne!(angle(&h), before, "the scene is built at the moment stepped to");
    // with a widget given the keyboard (Tab), the arrows are egui's, moving it on
    let t = h.state().time;
    h.key_press(Key::Tab);
    h.run_steps(1);
    assert!(h.ctx.memory(|m| m.focused().is_some()), "Tab gives a widget the keyboard");
    assert_eq!(press(&mut h, Modifiers::NONE, Key::ArrowRight), t);
    // a still scene has no time to step
    let mut still = harness("nested-tori");
    assert_eq!(press(&mut still, Modifiers::NONE, Key::ArrowRight), 0.0);
    assert_eq!(press(&mut still, Modifiers::NONE, Key::End), 0.0);
}

#[test]
fn a_still_window_draws_on_until_its_labels_come_to_rest() {
    // paused at the lock, then put at another moment: the rig's labels move to new
    // places, gliding there over some frames, and the window asks for each of them
    // (a window that draws only on change would leave a label halfway)
    let opts = ViewOptions { time: Some(3.38), ..options("gimbal-lock-ypr") };
    let mut h = Harness::builder().with_size(SIZE).with_max_steps(60).build_eframe(move |cc| VersorApp::new(cc, opts));
    h.run_steps(3);
    let at_rest = h.try_run().expect("a paused window comes to rest");
    h.state_mut().time = 1.0;
    // (11 frames; 3 when the window did not ask)
    let steps = h.try_run().expect("the labels come to rest");
    assert!(steps >= 6 && steps > at_rest + 4, "{steps} frames after the move, {at_rest} before it");
    assert!(!h.state().playing);
}

#[test]
fn a_camera_given_on_the_command_line_opens_the_window_and_r_returns_to_the_scenes() {
    let opts = ViewOptions { camera: Some((20.0, 35.0, Some(7.5))), ..options("hopf-link") };
    let mut h = Harness::builder().with_size(SIZE).build_eframe(move |cc| VersorApp::new(cc, opts));
    h.run_steps(2);
    assert!(h.state().render_flags().starts_with("--camera 20.0,35.0,7.50 "), "{}", h.state().render_flags());
    // a window of another shape does not fit it again: it was asked for
    h.set_size(egui::vec2(700.0, 800.0));
    h.run_steps(2);
    assert!(h.state().render_flags().starts_with("--camera 20.0,35.0,7.50 "), "{}", h.state().render_flags());
    // R: the preset's own side (its [camera] azimuth 120°, elevation 30°)
    h.key_press(egui::Key::R);
    h.run_steps(1);
    assert!(h.state().render_flags().starts_with("--camera 120.0,30.0,"), "{}", h.state().render_flags());
    // and without one, the preset's side from the start
    let mut h = harness("hopf-link");
    h.run_steps(1);
    assert!(h.state().render_flags().starts_with("--camera 120.0,30.0,"), "{}", h.state().render_flags());
}

#[test]
fn a_narrow_window_draws_the_scene_smaller_and_a_moved_camera_stays() {
    let mut h = harness("hopf");
    let wide = h.state().orbit;
    // narrower than 16:9: the camera stays where the scene asks, the picture is
    // drawn smaller so that the scene still fits across the room the inset leaves
    h.set_size(egui::vec2(700.0, 800.0));
    h.run_steps(2);
    assert_eq!(h.state().orbit, wide);
    let (w, ht) = h.state().picture_px;
    let layout = versor::render::Layout::new(&h.state().scene().views, w, ht);
    let main = layout.rects[0];
    assert!(
        main.zoom < 0.9 && main.room().0 >= main.zoom * h.state().scene().views[0].across as f32 * main.h - 0.5,
        "{main:?}"
    );
    // once the user has moved the camera, a new shape leaves it where it is
    drag(&mut h, egui::pos2(500.0, 400.0), egui::vec2(60.0, 20.0));
    h.run_steps(1);
    let moved = h.state().orbit;
    assert_ne!(moved, wide);
    h.set_size(SIZE);
    h.run_steps(2);
    assert_eq!(h.state().orbit, moved);
}

#[test]
fn an_invalid_edit_keeps_the_last_picture_and_says_why() {
    let mut h = harness("double-cover");
    h.state_mut().doc.double_cover.axis = [0.0, 0.0, 0.0];
    h.run_steps(2);
    assert!(h.state().param_error.as_deref().unwrap_or("").contains("axis"));
    assert!(h.query_by_label_contains("not shown:").is_some());
    assert_eq!(h.state().scene().name, SceneName::DoubleCover);
}

/// The adapter for the tests that draw, or `None` with a one-line reason; in CI
/// (`VERSOR_REQUIRE_ADAPTER`) no adapter is a failure.
fn adapter_or_skip(what: &str) -> bool {
    match versor::render::Gpu::new(false) {
        Ok(_) => true,
        Err(e) if std::env::var_os("VERSOR_REQUIRE_ADAPTER").is_some() => panic!("no adapter in CI: {e}"),
        Err(e) => {
            eprintln!("skipping {what}: {e}");
            false
        }
    }
}

#[test]
fn a_moving_picture_is_drawn_rough_and_in_full_once_it_holds_still() {
    if !adapter_or_skip("the rough picture while moving") {
        return;
    }
    let opts = options("gimbal");
    let mut h = gpu_harness(opts, egui::vec2(640.0, 360.0));
    h.state_mut().set_rough_while_moving(true);
    h.key_press(egui::Key::H); // the picture fills the window
    h.run_steps(3);
    let (full, rough, showing) = h.state().picture_draws();
    assert!(!showing && full >= 1, "a still picture is drawn in full");
    // orbit: the picture changes every frame of the drag (the camera a frame after the
    // pointer, which is handled after the picture is drawn)
    let c = egui::pos2(320.0, 200.0);
    h.drag_at(c);
    h.run_steps(1);
    for k in 1..=5 {
        h.hover_at(c + egui::vec2(20.0 * k as f32, 4.0 * k as f32));
        h.run_steps(1);
        if k == 1 {
            continue;
        }
        let (f, r, showing) = h.state().picture_draws();
        assert!(showing, "rough while it moves (step {k})");
        assert_eq!(f, full, "no full picture while it moves");
        assert!(r > rough);
    }
    // a small scene's rough picture keeps its 4× MSAA, and the full picture's polygons
    assert_eq!(h.state().rough_samples(), Some(4));
    assert_eq!(h.state().rough_detail(), Some(versor::app::SMOOTH_ROUGH_DETAIL));
    h.drop_at(c + egui::vec2(100.0, 20.0));
    h.run_steps(3);
    let (f, _, showing) = h.state().picture_draws();
    assert!(!showing && f == full + 1, "the full picture once it holds still ({f} vs {full})");
    // switched off, a moving picture is drawn in full every time
    h.state_mut().set_rough_while_moving(false);
    h.drag_at(c);
    h.run_steps(1);
    h.hover_at(c + egui::vec2(40.0, 0.0));
    h.run_steps(2);
    let (f2, _, showing) = h.state().picture_draws();
    assert!(!showing && f2 > f);
    h.drop_at(c + egui::vec2(40.0, 0.0));
    h.run_steps(1);
}

#[test]
fn f12_saves_the_picture_the_way_render_draws_it() {
    if !adapter_or_skip("the F12 picture") {
        return;
    }
    let dir = common::scratch_dir("f12");
    let opts = ViewOptions { pictures_dir: Some(dir.clone()), hide_panels: true, ..options("hopf-link") };
    let mut h = gpu_harness(opts, egui::vec2(640.0, 360.0));
    h.run_steps(2);
    h.key_press(egui::Key::F12);
    h.run_steps(2);
    let saved = dir.join("versor-hopf-001.png");
    assert!(h.state().status.as_deref().unwrap_or("").contains("versor-hopf-001.png"), "{:?}", h.state().status);
    let img = image::open(&saved).unwrap().to_rgba8();
    assert_eq!(img.dimensions(), (640, 360), "the picture's own size (panels hidden)");
    // not blank: the two fibers and the S² inset give many colours
    let mut colours: Vec<[u8; 4]> = img.pixels().step_by(7).map(|p| p.0).collect();
    colours.sort_unstable();
    colours.dedup();
    assert!(colours.len() > 100, "{} colours", colours.len());
    // and the window shows that same picture (once it was decoded from sRGB on the
    // way to egui, and shown far darker than this)
    let shown = h.render().unwrap();
    assert_eq!(shown.dimensions(), img.dimensions());
    let (mut total, mut off) = (0u64, 0usize);
    for (a, b) in shown.pixels().zip(img.pixels()) {
        let d = (0..3).map(|k| u32::from(a.0[k].abs_diff(b.0[k]))).max().unwrap_or(0);
        total += u64::from(d);
        off += usize::from(d > 40);
    }
    let n = (img.width() * img.height()) as f64;
    // labels and the status line are egui's text in the window, drawn on the image
    let (mean, frac) = (total as f64 / n, off as f64 / n);
    assert!(mean < 3.0 && frac < 0.03, "window vs picture: mean diff {mean:.2}, {:.2}% off", frac * 100.0);
    // turned by a drag, the flags it prints make `versor render` draw that picture again
    drag(&mut h, egui::pos2(300.0, 180.0), egui::vec2(90.0, 40.0));
    let flags = h.state().render_flags();
    assert!(flags.starts_with("--camera ") && !flags.contains("target"), "not panned: {flags}");
    // and panned (shift-drag), which the flags say as the camera's target
    h.state_mut().orbit.pan(-60.0, 25.0, 360.0);
    h.key_press(egui::Key::F12);
    h.run_steps(2);
    let flags = h.state().render_flags();
    assert!(flags.contains(" --set 'camera.target=["), "{flags}");
    let again = dir.join("again.png");
    let mut args = vec!["render", "--scene", "hopf-link", "--width", "640", "--height", "360", "-o"];
    args.push(again.to_str().unwrap());
    // (a word quoted for the shell, a highlighted fiber's list, taken unquoted)
    args.extend(flags.split(' ').map(|w| w.trim_matches('\'')));
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_versor")).args(&args).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (a, b) =
        (image::open(&again).unwrap().to_rgba8(), image::open(dir.join("versor-hopf-002.png")).unwrap().to_rgba8());
    // the mean difference of two pictures of the same size, per colour channel
    let differ = |x: &image::RgbaImage, y: &image::RgbaImage| {
        let sum: f64 = x
            .pixels()
            .zip(y.pixels())
            .map(|(p, q)| (0..3).map(|k| f64::from(p.0[k].abs_diff(q.0[k]))).sum::<f64>())
            .sum();
        sum / (3.0 * n)
    };
    let mean = differ(&a, &b);
    // (the printed angles are rounded to a tenth of a degree)
    assert!(mean < 1.5, "versor render {flags}: differs from the window's picture by {mean:.2} a channel");
    // where the preset's own camera, before the drag, draws another picture
    let first = image::open(&saved).unwrap().to_rgba8();
    let moved = differ(&a, &first);
    assert!(moved > 4.0 * mean.max(0.5), "the drag moved the picture by only {moved:.2} ({mean:.2} against render)");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_light_background_setting_turns_the_window_light_and_f12_says_so() {
    if !adapter_or_skip("the light theme") {
        return;
    }
    let mut h = gpu_harness(options("gimbal-lock-ypr"), SIZE);
    h.run_steps(2);
    // the share of the window's pixels that are pale
    let pale = |h: &mut Harness<'_, VersorApp>| {
        let img = h.render().unwrap();
        let n = img.pixels().filter(|p| p.0[..3].iter().all(|&c| c > 170)).count();
        n as f64 / f64::from(img.width() * img.height())
    };
    let dark = pale(&mut h);
    assert!(dark < 0.25, "dark theme: {:.0}% pale", dark * 100.0);
    // (Settings is the last header, below the open Orientation panel's readouts:
    // the demonstrations folded away bring it into view)
    h.get_by_label("Demonstrations").click();
    h.run_steps(2);
    h.get_by_label("Settings").click();
    h.run_steps(2);
    // (under the open Orientation panel, out of view: clicked as a screen reader does)
    h.get_by_label("light background").click_accesskit();
    h.run_steps(3);
    assert_eq!(h.state().theme, versor::render::Theme::Light);
    let light = pale(&mut h);
    assert!(light > 0.6, "light theme: {:.0}% pale", light * 100.0);
    // the flags F12 prints draw it so again
    assert!(h.state().render_flags().contains("--theme light"), "{}", h.state().render_flags());
    // and Reset settings goes back to dark
    h.get_by_label("Reset settings").click_accesskit();
    h.run_steps(3);
    assert_eq!(h.state().theme, versor::render::Theme::Dark);
    assert!(!h.state().render_flags().contains("--theme"));
    assert!(pale(&mut h) < 0.25);
}

/// The whole window on the software adapter against tests/data/snapshots/*.png.
/// Tolerance: a pixel fails above dify's threshold 2.0 (of its colour distance), and
/// up to 0.5 % of the pixels may fail (edges move by a pixel between rasterizers).
#[test]
fn the_window_matches_its_snapshot() {
    if !adapter_or_skip("the window snapshot") {
        return;
    }
    let opts = ViewOptions { ..options("gimbal-lock-ypr") };
    let mut h = gpu_harness(opts, SIZE);
    // stopped where the pitch passes 90°: the rig, the readouts and the warning at lock
    h.state_mut().playing = false;
    h.state_mut().time = 3.377;
    h.run_steps(3);
    assert!(h.query_by_label_contains("GIMBAL LOCK").is_some());
    let pixels = (SIZE.x * SIZE.y) as usize;
    let options =
        SnapshotOptions::new().threshold(2.0).output_path("tests/data/snapshots").max_failed_pixels(pixels / 200);
    h.snapshot_options("window-gimbal", &options);
}

/// A harness of `size` points drawing the picture on the software adapter, into a
/// surface of egui's usual plain format or, with `srgb`, an sRGB one (the caller has
/// checked there is an adapter, with [`adapter_or_skip`]).
fn surface_harness(opts: ViewOptions, size: egui::Vec2, srgb: bool) -> Harness<'static, VersorApp> {
    let builder = Harness::builder().with_size(size);
    let builder = if srgb {
        let format = wgpu::TextureFormat::Rgba8UnormSrgb;
        let predictable = eframe::egui_wgpu::RendererOptions::PREDICTABLE;
        let mut rs = egui_kittest::wgpu::create_render_state(egui_kittest::wgpu::default_wgpu_setup(), predictable);
        rs.target_format = format;
        rs.renderer = std::sync::Arc::new(egui::mutex::RwLock::new(eframe::egui_wgpu::Renderer::new(
            &rs.device,
            format,
            predictable,
        )));
        builder.renderer(egui_kittest::wgpu::WgpuTestRenderer::from_render_state(rs))
    } else {
        builder.wgpu()
    };
    builder.build_eframe(move |cc| VersorApp::new(cc, opts))
}

#[test]
fn the_panels_background_is_egui_s_panel_colour_in_either_theme_on_either_surface() {
    if !adapter_or_skip("the panels' background") {
        return;
    }
    // the panels are not filled by egui but by a pass of versor's own, around the
    // picture, which writes the colour encoded for a plain surface and linear for an
    // sRGB one: the same 27 (dark) or 248 (light) that egui's own fill gives. Down the
    // side panel's left margin, where no widget is drawn, under the scene's rows.
    for theme in [versor::render::Theme::Dark, versor::render::Theme::Light] {
        let want = match theme {
            versor::render::Theme::Dark => egui::Visuals::dark().panel_fill,
            versor::render::Theme::Light => egui::Visuals::light().panel_fill,
        };
        for srgb in [false, true] {
            let opts = ViewOptions { theme: Some(theme), ..options("hopf") };
            let mut h = surface_harness(opts, egui::vec2(800.0, 900.0), srgb);
            h.run_steps(3);
            let img = h.render().unwrap();
            // (from under the top bar to over the time bar)
            let off: Vec<(u32, [u8; 4])> = (60..img.height() - 60)
                .map(|y| (y, img.get_pixel(3, y).0))
                .filter(|(_, p)| (0..3).any(|c| p[c].abs_diff(want[c]) > 1))
                .collect();
            assert!(
                off.is_empty(),
                "{theme:?}, sRGB surface {srgb}: want {want:?}, rows {:?}",
                &off[..off.len().min(5)]
            );
            // and the picture is beside it, not the panels' colour
            let picture = img.get_pixel(img.width() - 20, img.height() / 2).0;
            assert!((0..3).any(|c| picture[c].abs_diff(want[c]) > 4), "{theme:?}, sRGB {srgb}: {picture:?}");
        }
    }
}

#[test]
fn the_window_on_an_srgb_surface_shows_the_same_picture() {
    if !adapter_or_skip("the window on an sRGB surface") {
        return;
    }
    // where the window's format is sRGB the picture is read from the target itself
    // (decoded, and encoded again on writing), not from its plain copy: the same
    // pixels either way, save where egui blends its text (in linear light on an
    // sRGB surface); a picture decoded twice would be darker all over
    let window = |srgb: bool| {
        let opts = ViewOptions { hide_panels: true, ..options("nested-tori") };
        let mut h = surface_harness(opts, egui::vec2(480.0, 270.0), srgb);
        h.run_steps(3);
        h.render().unwrap()
    };
    let (plain, srgb) = (window(false), window(true));
    assert_eq!(plain.dimensions(), srgb.dimensions());
    let differ = plain.pixels().zip(srgb.pixels()).filter(|(a, b)| (0..3).any(|c| a[c].abs_diff(b[c]) > 2)).count();
    let total = plain.pixels().len();
    // (the two titles' glyph edges are 2.3 % of this window; a picture decoded
    // twice or not drawn differs almost everywhere)
    assert!(differ * 20 < total, "{differ} of {total} pixels differ");
    // and it is the picture, not an empty window: the tori's colours are there
    let colourful = plain.pixels().filter(|p| p[0].abs_diff(p[1]) > 60 || p[1].abs_diff(p[2]) > 60).count();
    assert!(colourful * 10 > total, "only {colourful} of {total} pixels are coloured");
}

#[test]
fn a_big_picture_is_drawn_in_full_a_pass_per_frame_once_it_holds_still() {
    if !adapter_or_skip("the full picture a pass per frame") {
        return;
    }
    // about a million triangles: several passes of the full picture
    let mut doc = SceneDoc::load("hopf").unwrap();
    for s in ["hopf.pattern=random", "hopf.count=3000"] {
        doc.set(s).unwrap();
    }
    let opts = ViewOptions { doc: Some(doc), source: "hopf".into(), reset_settings: true, ..Default::default() };
    let mut h = gpu_harness(opts, egui::vec2(640.0, 360.0));
    h.state_mut().set_rough_while_moving(true);
    h.key_press(egui::Key::H);
    let settle = |h: &mut Harness<'_, VersorApp>| {
        // frames until the full picture is shown; how many it took
        (1..=100).find(|_| {
            h.step();
            !h.state().picture_draws().2
        })
    };
    settle(&mut h).expect("the first full picture");
    let (full, rough, _) = h.state().picture_draws();
    // a drag moves the picture: drawn rough; then held still, the full one is
    // drawn over several frames with the rough one shown meanwhile
    drag(&mut h, egui::pos2(320.0, 200.0), egui::vec2(30.0, 5.0));
    let (f, r, showing) = h.state().picture_draws();
    assert!(showing && r > rough && f == full, "rough while it moved");
    // a big scene's rough picture takes one sample a pixel, its thin fibers splatted
    assert_eq!(h.state().rough_samples(), Some(1));
    assert_eq!(h.state().rough_detail(), Some(versor::app::ROUGH_DETAIL));
    assert!(h.state().rough_splats(), "the rough picture splats");
    let frames = settle(&mut h).expect("the full picture once it holds still");
    let (f, _, _) = h.state().picture_draws();
    assert_eq!(f, full + 1, "one full picture");
    assert!(frames > 2, "drawn over several frames, not at once ({frames})");
}

#[test]
fn every_text_a_scene_shows_has_glyphs_in_the_window_fonts() {
    use versor::scene::{Content, params};
    let ctx = egui::Context::default();
    ctx.set_fonts(versor::app::fonts());
    ctx.run_ui(Default::default(), |_| {}).textures_delta.clear();
    let mut texts: Vec<String> = Vec::new();
    let names = SceneName::ALL.iter().map(|n| n.as_str()).chain(params::PRESETS.iter().map(|p| p.name));
    for name in names {
        let s = versor::scene::build(&SceneDoc::load(name).unwrap(), 1.0);
        texts.extend([s.title.clone(), s.description.clone()]);
        texts.extend(s.views.iter().map(|v| v.title.clone()));
        texts.extend(s.scalars.iter().flat_map(|v| [v.name.clone(), format!("{} {}", v.label, v.unit())]));
        texts.extend(s.notes.iter().cloned());
        for layer in &s.layers {
            if let Content::Labels(ls) = &layer.content {
                texts.extend(ls.iter().map(|l| l.text.clone()));
            }
        }
    }
    texts.extend(params::PARAMETER_HELP.iter().flat_map(|(k, h)| [k.to_string(), h.to_string()]));
    // the status line's message for a typed matrix that is not a rotation
    let squashed = glam::DMat3::from_diagonal(glam::dvec3(1.0, 2.0, 1.0));
    texts.push(versor::math::so3::nearest_rotation(squashed, 1e-6).unwrap_err().to_string());
    for family in [egui::FontFamily::Proportional, egui::FontFamily::Monospace] {
        let font = egui::FontId::new(14.0, family);
        let mut missing: Vec<(char, String)> = ctx.fonts_mut(|f| {
            texts
                .iter()
                .flat_map(|t| t.chars().filter(|c| !c.is_control()).map(move |c| (c, t)))
                .filter(|(c, _)| !f.has_glyph(&font, *c))
                .map(|(c, t)| (c, t.chars().take(40).collect()))
                .collect()
        });
        missing.sort();
        missing.dedup();
        assert!(missing.is_empty(), "{font:?} cannot draw {:?}", &missing[..missing.len().min(5)]);
    }
}

/// A random stream of what a student's hands can do to the window: clicks, double
/// clicks, drags with either button, scrolls, pinches, keys and typed text, on
/// every scene in turn. Nothing may panic, and the camera and the picture stay
/// finite.
fn monkey(h: &mut Harness<'_, VersorApp>, size: egui::Vec2, seed: u64, events: usize) {
    use egui::{Event, Key, Modifiers, PointerButton, pos2, vec2};
    // xorshift64*: a fixed seed gives the same stream on every run
    let mut state = seed.max(1);
    let mut next = move || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        state.wrapping_mul(0x2545_f491_4f6c_dd1d)
    };
    let keys = [
        Key::Num1,
        Key::Num2,
        Key::Num3,
        Key::Num5,
        Key::Num9,
        Key::Space,
        Key::H,
        Key::R,
        Key::Plus,
        Key::Minus,
        Key::Questionmark,
        Key::Escape,
        Key::Enter,
        Key::Tab,
        Key::ArrowUp,
        Key::ArrowDown,
        Key::Backspace,
        Key::F12,
        Key::PageDown,
        Key::PageUp,
        Key::B,
        Key::Period,
        Key::F5,
        Key::ArrowLeft,
        Key::ArrowRight,
        Key::Home,
        Key::End,
    ];
    let texts = ["1e308", "-0", "nan", "inf", "0 0 0 0", "1 2", "9".repeat(400).leak(), "½", "-", ".", "1e-320", "π"];
    for _ in 0..events {
        let r = next();
        let at = pos2((next() % size.x as u64) as f32, (next() % size.y as u64) as f32);
        let to = at + vec2((next() % 400) as f32 - 200.0, (next() % 400) as f32 - 200.0);
        let button = if next() % 4 == 0 { PointerButton::Secondary } else { PointerButton::Primary };
        let press = |pos, pressed| Event::PointerButton { pos, button, pressed, modifiers: Modifiers::NONE };
        match r % 10 {
            0 | 1 => {
                h.hover_at(at);
                h.event(press(at, true));
                h.event(press(at, false));
            }
            2 => {
                for _ in 0..2 {
                    h.event(press(at, true));
                    h.event(press(at, false));
                }
            }
            3 | 4 => {
                h.hover_at(at);
                h.event(press(at, true));
                h.run_steps(1);
                h.hover_at(to);
                h.run_steps(1);
                h.event(press(to, false));
            }
            5 => h.event(Event::MouseWheel {
                unit: egui::MouseWheelUnit::Line,
                delta: vec2(0.0, (next() % 41) as f32 - 20.0),
                phase: egui::TouchPhase::Move,
                source: egui::MouseWheelSource::Unknown,
                modifiers: Modifiers::NONE,
            }),
            6 => h.event(Event::Zoom([0.01, 0.5, 2.0, 100.0][(next() % 4) as usize])),
            7 | 8 => h.key_press(keys[(next() % keys.len() as u64) as usize]),
            _ => h.event(Event::Text(texts[(next() % texts.len() as u64) as usize].to_owned())),
        }
        h.run_steps(1);
        let o = h.state().orbit;
        assert!(o.distance.is_finite() && o.distance > 0.0, "{o:?}");
        assert!(o.azimuth_rad.is_finite() && o.elevation_rad.is_finite(), "{o:?}");
    }
}

/// Which rounds of random events each monkey test plays: round 0 alone, or
/// `VERSOR_MONKEY_ROUNDS` of them for a longer hunt than CI's, from round
/// `VERSOR_MONKEY_FIRST` (0 unless set), so that a later hunt plays events an earlier
/// one did not (a failure's captured output names the scene and the round, whose seed
/// follows from them).
fn monkey_rounds() -> std::ops::Range<u64> {
    let var = |name: &str, default| std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default);
    let first = var("VERSOR_MONKEY_FIRST", 0);
    first..first.saturating_add(var("VERSOR_MONKEY_ROUNDS", 1))
}

#[test]
fn random_clicks_drags_keys_and_text_never_panic() {
    for (k, scene) in ["hopf", "gimbal", "double-cover", "exp-map", "s3-grid", "subgroups", "gyro", "euler-vs-slerp"]
        .iter()
        .enumerate()
    {
        let opts = options(scene);
        let mut h = Harness::builder().with_size(SIZE).build_eframe(move |cc| VersorApp::new(cc, opts));
        h.run_steps(2);
        for round in monkey_rounds() {
            eprintln!("{scene}, round {round}");
            monkey(&mut h, SIZE, 0x5eed + k as u64 + 1000 * round, 300);
        }
    }
}

#[test]
fn random_input_on_the_drawn_window_never_panics() {
    if !adapter_or_skip("random input on the drawn window") {
        return;
    }
    let opts = options("nested-tori");
    let mut h = gpu_harness(opts, SIZE);
    h.state_mut().set_rough_while_moving(true);
    h.run_steps(2);
    for round in monkey_rounds() {
        eprintln!("nested-tori, round {round}");
        monkey(&mut h, SIZE, 0xd1ce + 1000 * round, 150);
    }
    // a big scene, whose rough picture takes one sample a pixel
    let mut doc = SceneDoc::load("hopf").unwrap();
    for s in ["hopf.pattern=random", "hopf.count=600", "hopf.spin_deg_per_s=30"] {
        doc.set(s).unwrap();
    }
    let opts = ViewOptions { doc: Some(doc), ..options("hopf") };
    let small = egui::vec2(640.0, 400.0);
    let mut h = gpu_harness(opts, small);
    h.state_mut().set_rough_while_moving(true);
    h.run_steps(2);
    // (spinning, it is drawn rough from the start)
    assert_eq!(h.state().rough_samples(), Some(1));
    for round in monkey_rounds() {
        eprintln!("600 spinning fibers, round {round}");
        monkey(&mut h, small, 0xbead + 1000 * round, 60);
    }
}

#[test]
fn reset_settings_removes_the_stored_window_state_and_says_why_it_cannot() {
    let dir = common::scratch_dir("settings");
    let file = dir.join("app.ron");
    std::fs::write(&file, "{\"window\": \"(fullscreen:true)\"}").unwrap();
    versor::app::forget_stored_state(&file).unwrap();
    assert!(!file.exists());
    // nothing there: already forgotten
    versor::app::forget_stored_state(&file).unwrap();
    // a folder in its place cannot be removed as a file: one line naming it
    std::fs::create_dir_all(file.join("inside")).unwrap();
    let err = versor::app::forget_stored_state(&file).unwrap_err();
    assert!(err.starts_with("--reset-settings: cannot remove ") && err.contains("app.ron"), "{err}");
    assert!(!err.contains('\n'));
}

#[test]
fn any_typed_rotation_is_set_or_refused_and_the_angles_stay_finite() {
    let mut h = harness("gimbal");
    let quats = [
        "nan 0 0 0",
        "inf 0 0 0",
        "0 0 0 0",
        "1e-320 0 0 0",
        "1e-45 1e-45 1e-45 1e-45",
        "1e308 1e308 1e308 1e308",
        "3.4e38 3.4e38 -3.4e38 3.4e38",
        "1 0 0",
        "1 0 0 0 0",
        "",
        "1,2,3,4",
        "-0 -0 -0 -1",
        "0.7071068 0 0.7071068 0",
        "x y z w",
        "−0.5 0.5 0.5 0.5",
        "0.5; 0.5; 0.5; 0.5",
        "(0.5, 0.5, 0.5, 0.5)",
        "[0.5 0.5 0.5 0.5]",
    ];
    let matrices = [
        "nan 0 0 0 1 0 0 0 1",
        "0 0 0 0 0 0 0 0 0",
        "1e308 0 0 0 1e308 0 0 0 1e308",
        "1 1e-7 0 -1e-7 1 0 0 0 1",
        "-1 0 0 0 -1 0 0 0 1",
        "1 0 0 0 1 0 0 0 -1",
        "1 0 0 0 1 0",
        "1 0 0 0 1 0 0 0 1 0",
        "0 0 1 0 1 0 -1 0 0.9999999",
    ];
    let long = "1".repeat(5000);
    let cases = quats
        .iter()
        .map(|q| ("quaternion (w x y z)", *q, "Set quaternion"))
        .chain(matrices.iter().map(|m| ("matrix (9 numbers, row-major)", *m, "Set matrix")))
        .chain([("quaternion (w x y z)", long.as_str(), "Set quaternion")]);
    for (field, text, set) in cases {
        let before = h.state().doc.gimbal.angles_deg;
        type_and_set(&mut h, field, text, set);
        let after = h.state().doc.gimbal.angles_deg;
        let message = h.state().typed_message.clone().unwrap_or_default();
        assert!(after.iter().all(|a| a.is_finite()), "{text:?}: {after:?}");
        assert!(!message.is_empty(), "{text:?}: no word");
        if message.starts_with("not ") {
            assert_eq!(after, before, "{text:?} refused ({message}) but the angles moved");
        }
    }
}

#[test]
fn a_rotation_pasted_from_a_slide_python_or_matlab_is_taken() {
    let mut h = harness("gimbal");
    // each R_z(30°) (yaw 30° in ZYX), as a slide, numpy, a tuple and MATLAB write it
    let (c, s) = (0.8660254037844387, 0.5);
    let cases = [
        ("quaternion (w x y z)", "(0.9659258, 0, 0, 0.2588190)".to_owned(), "Set quaternion"),
        ("quaternion (w x y z)", "[0.9659258 0. 0. 0.258819]".to_owned(), "Set quaternion"),
        ("quaternion (w x y z)", "[−0.9659258, 0, 0, −0.2588190]".to_owned(), "Set quaternion"),
        ("matrix (9 numbers, row-major)", format!("[[{c}, -{s}, 0.], [{s}, {c}, 0.], [0., 0., 1.]]"), "Set matrix"),
        ("matrix (9 numbers, row-major)", format!("[{c} −{s} 0; {s} {c} 0; 0 0 1]"), "Set matrix"),
    ];
    for (field, text, set) in cases {
        h.state_mut().doc.gimbal.angles_deg = [0.0; 3];
        type_and_set(&mut h, field, &text, set);
        let a = h.state().doc.gimbal.angles_deg;
        let message = h.state().typed_message.clone().unwrap_or_default();
        assert!((a[0] - 30.0).abs() < 1e-4 && a[1].abs() < 1e-4 && a[2].abs() < 1e-4, "{text}: {a:?} ({message})");
    }
}

#[test]
fn a_quaternion_scalar_last_as_scipy_prints_it_is_read_so_with_scalar_last_on() {
    let mut h = harness("gimbal");
    // R_z(30°) as scipy's `Rotation.from_euler("z", 30, degrees=True).as_quat()` prints it
    let scipy = "array([0.        , 0.        , 0.25881905, 0.96592583])";
    let yaw = |h: &Harness<'_, VersorApp>| h.state().doc.gimbal.angles_deg;
    // read w x y z, it is another rotation (w = 0: a half-turn)
    type_and_set(&mut h, "quaternion (w x y z)", scipy, "Set quaternion");
    assert!((yaw(&h)[0] - 30.0).abs() > 1.0, "{:?}", yaw(&h));
    h.get_by_label("scalar last").click();
    h.run_steps(2);
    assert!(h.state().typed_quat_scalar_last);
    type_and_set(&mut h, "quaternion (x y z w)", scipy, "Set quaternion");
    let a = yaw(&h);
    assert!((a[0] - 30.0).abs() < 1e-6 && a[1].abs() < 1e-6 && a[2].abs() < 1e-6, "{a:?}");
}

#[test]
fn a_matrix_to_four_decimals_as_the_readout_prints_it_is_read_as_the_nearest_rotation() {
    let mut h = harness("gimbal");
    // ZYX (30°, 25°, 15°) as the matrix readout (and MATLAB's `format short`) prints
    // it: four decimals, signed, with the minus sign U+2212; off orthogonal by ~1e-4
    let r = glam::DMat3::from_rotation_z(30f64.to_radians())
        * glam::DMat3::from_rotation_y(25f64.to_radians())
        * glam::DMat3::from_rotation_x(15f64.to_radians());
    let rows: Vec<String> = (0..3)
        .map(|i| (0..3).map(|j| format!("{:+.4}", r.col(j)[i]).replace('-', "−")).collect::<Vec<_>>().join(" "))
        .collect();
    type_and_set(&mut h, "matrix (9 numbers, row-major)", &rows.join("  "), "Set matrix");
    let a = h.state().doc.gimbal.angles_deg;
    let message = h.state().typed_message.clone().unwrap_or_default();
    assert!(
        (a[0] - 30.0).abs() < 0.02 && (a[1] - 25.0).abs() < 0.02 && (a[2] - 15.0).abs() < 0.02,
        "{rows:?}: {a:?} ({message})"
    );
    assert!(message.contains("read as the nearest rotation"), "{message}");
    // one exact to its digits says nothing of it
    type_and_set(&mut h, "matrix (9 numbers, row-major)", "0 -1 0  1 0 0  0 0 1", "Set matrix");
    let message = h.state().typed_message.clone().unwrap_or_default();
    assert!(message.starts_with("angles (90.00°, 0.00°, 0.00°)"), "{message}");
}

#[test]
fn egui_s_own_zoom_keys_move_the_ui_scale_the_slider_shows_and_keeps() {
    let mut h = harness("hopf");
    let zoom = |h: &Harness<'_, VersorApp>| (h.ctx.zoom_factor(), h.state().ui_scale);
    for _ in 0..12 {
        h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Plus);
        h.run_steps(2);
    }
    let (z, s) = zoom(&h);
    assert!(z > 1.5 && (z - s).abs() < 1e-6, "Ctrl + zoomed to {z}, the UI scale says {s}");
    // and + goes on from there, not from where it was before
    h.event(egui::Event::Text("+".into()));
    h.run_steps(2);
    assert!((h.state().ui_scale - s * 1.1).abs() < 1e-3, "{} after {s}", h.state().ui_scale);
    // no further down than the UI scales offered (egui's own goes to 0.2)
    for _ in 0..30 {
        h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Minus);
        h.run_steps(2);
    }
    let (z, s) = zoom(&h);
    assert!(z == 0.5 && s == 0.5, "zoom {z}, UI scale {s}");
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Num0);
    h.run_steps(2);
    assert_eq!(zoom(&h), (1.0, 1.0));
}

/// Presses `+` until the UI scale is at its largest (3: twelve steps of 1.1 from 1).
fn ui_scale_to_the_largest(h: &mut Harness<'_, VersorApp>) {
    for _ in 0..12 {
        h.event(egui::Event::Text("+".into()));
        h.run_steps(1);
    }
}

#[test]
fn at_the_largest_ui_scale_the_picture_keeps_its_share_of_the_window() {
    let mut h = harness("gimbal-lock-ypr");
    let (w1, _) = h.state().picture_px;
    ui_scale_to_the_largest(&mut h);
    h.run_steps(3);
    assert_eq!(h.state().ui_scale, 3.0);
    // the side panel at most 60 % of the window (it had taken all of a 1280×800 one)
    let (w3, h3) = h.state().picture_px;
    assert!(w3 as f32 >= 0.39 * SIZE.x && h3 > 0, "the picture {w3}×{h3} px at UI scale 3 ({w1} px wide at 1)");
    // and in the smallest window the picture is still drawn, with its labels
    h.set_size(egui::vec2(320.0, 240.0));
    h.run_steps(3);
    let (w, ht) = h.state().picture_px;
    assert!(w > 0 && ht > 0, "{w}×{ht}");
}

#[test]
fn at_the_largest_ui_scale_the_sliders_and_readouts_stay_on_the_screen() {
    // a slider's number and label run on past the edge rather than wrap: at 3 the
    // time bar's "speed" ran off the window (and in a real 1280×800 window the belt
    // trick's "period (720°)" past the side panel's edge), until the rails narrowed
    let mut h = harness("belt-trick");
    ui_scale_to_the_largest(&mut h);
    h.run_steps(3);
    assert_eq!(h.state().ui_scale, 3.0);
    let screen = h.ctx.content_rect();
    for (label, right) in [("period (720°)", 0.6 * screen.width() + 1.0), ("speed", screen.max.x)] {
        // (the label itself, which kittest leaves out of a search by label where it
        // names another widget, as it names the slider and its number)
        let by = egui_kittest::kittest::By::new().label(label).include_labels().role(egui::accesskit::Role::Label);
        let rects: Vec<egui::Rect> = h.get_all(by).map(|n| n.rect()).collect();
        assert!(!rects.is_empty(), "no {label:?}");
        for r in rects {
            assert!(r.max.x <= right, "{label:?} reaches {} past {right}", r.max.x);
        }
    }
    // the rig's readouts, names and values in two columns at UI scale 1, each name
    // above its value at 3 (the values had run past the side panel's edge)
    let mut h = harness("gimbal");
    ui_scale_to_the_largest(&mut h);
    h.run_steps(3);
    let screen = h.ctx.content_rect();
    for start in ["q = (", "−q = (", "+0.", "("] {
        let by = egui_kittest::kittest::By::new()
            .role(egui::accesskit::Role::Label)
            .predicate(move |n| n.value().is_some_and(|v| v.starts_with(start)));
        for n in h.get_all(by) {
            let r = n.rect();
            assert!(r.max.x <= 0.6 * screen.width() + 1.0, "{:?} reaches {}", n.value(), r.max.x);
        }
    }
}

#[test]
fn the_key_list_fits_the_window_at_any_ui_scale() {
    let mut h = harness("hopf");
    ui_scale_to_the_largest(&mut h);
    h.event(egui::Event::Text("?".into()));
    h.run_steps(4);
    assert!(h.state().help && h.state().ui_scale == 3.0);
    // its first key and its title bar on the screen (at 3 the list had been twice the
    // window's height, centred, its top off the screen), the rest a scroll away
    let screen = h.ctx.content_rect();
    let first = h.get_by_label("load the presets (or slides) in order").rect();
    assert!(screen.contains_rect(first), "{first:?} off {screen:?}");
    let close = h.get_by_label("Close window").rect();
    assert!(screen.contains_rect(close), "the close button {close:?} off {screen:?}");
}

#[test]
fn a_scene_file_shown_is_read_again_when_it_changes() {
    let dir = common::scratch_dir("app-watch");
    let file = dir.join("slide.toml");
    let path = file.to_str().unwrap().to_owned();
    let write = |text: &str| std::fs::write(&file, text).unwrap();
    write("scene = \"hopf\"\ntitle = \"One\"\n[hopf]\npattern = \"random\"\ncount = 5\n");
    let opts = ViewOptions { sets: vec!["hopf.tube_radius=0.05".into()], ..options(&path) };
    let mut h = Harness::builder().with_size(SIZE).build_eframe(move |cc| VersorApp::new(cc, opts));
    h.run_steps(2);
    assert!(!h.state_mut().check_scene_file(), "unchanged: not read again");
    // an edit made in the window, then the file saved: the file's values, and the --set
    h.state_mut().doc.hopf.count = 9;
    h.state_mut().time = 1.5;
    write("scene = \"hopf\"\ntitle = \"Two\"\n[hopf]\npattern = \"random\"\ncount = 120\n");
    assert!(h.state_mut().check_scene_file());
    h.run_steps(2);
    let s = h.state();
    assert_eq!((s.doc.hopf.count, s.doc.hopf.tube_radius, s.time), (120, 0.05, 1.5), "the time kept");
    assert_eq!(s.scene().title, "Two");
    assert!(s.reload_error.is_none());
    // a camera not moved follows the file's [camera]; one moved stays where it was put
    write("scene = \"hopf\"\ntitle = \"Two\"\n[hopf]\npattern = \"random\"\ncount = 120\n[camera]\nazimuth_deg = 40\n");
    assert!(h.state_mut().check_scene_file());
    h.run_steps(2);
    assert!((h.state().orbit.azimuth_rad - 40f64.to_radians()).abs() < 1e-9, "{:?}", h.state().orbit);
    h.state_mut().orbit.azimuth_rad = 1.0;
    write("scene = \"hopf\"\ntitle = \"Two\"\n[hopf]\npattern = \"random\"\ncount = 120\n[camera]\nazimuth_deg = 80\n");
    assert!(h.state_mut().check_scene_file());
    h.run_steps(2);
    assert_eq!(h.state().orbit.azimuth_rad, 1.0, "the camera moved is kept");
    // a file half written or mistyped keeps the picture and says where, on the picture
    write("scene = \"hopf\"\n[hopf]\ncount = [\n");
    assert!(h.state_mut().check_scene_file());
    h.run_steps(2);
    let e = h.state().reload_error.clone().expect("the error kept");
    assert!(e.starts_with(&format!("{path}:3:")), "{e}");
    assert_eq!(h.state().doc.hopf.count, 120, "the last good scene kept");
    assert!(h.query_by_label_contains("the last picture is kept").is_some(), "said on the picture");
    // a file become a pipe is not read (it would hold the window until written to)
    std::fs::remove_file(&file).unwrap();
    if std::process::Command::new("mkfifo").arg(&file).status().is_ok_and(|s| s.success()) {
        assert!(h.state_mut().check_scene_file());
        let e = h.state().reload_error.clone().unwrap_or_default();
        assert!(e.ends_with("no longer a regular file"), "{e}");
        std::fs::remove_file(&file).unwrap();
    }
    // another scene, which the --set given with the file is not of: as on the command line
    write("scene = \"gimbal\"\n[gimbal]\nangles_deg = [10.0, 20.0, 30.0]\n");
    assert!(h.state_mut().check_scene_file());
    let e = h.state().reload_error.clone().expect("refused");
    assert!(e.contains("a parameter of the hopf scene, but the scene is gimbal"), "{e}");
    assert_eq!(h.state().doc.scene, SceneName::Hopf);
    // with no --set it is loaded afresh
    write("scene = \"hopf\"\n");
    let opts = options(&path);
    let mut h = Harness::builder().with_size(SIZE).build_eframe(move |cc| VersorApp::new(cc, opts));
    h.run_steps(2);
    write("scene = \"gimbal\"\n[gimbal]\nangles_deg = [10.0, 20.0, 30.0]\n# mended\n");
    assert!(h.state_mut().check_scene_file());
    h.run_steps(2);
    let s = h.state();
    assert_eq!(s.doc.scene, SceneName::Gimbal);
    assert_eq!(s.doc.gimbal.angles_deg, [10.0, 20.0, 30.0]);
    assert!(s.reload_error.is_none() && h.query_by_label_contains("the last picture is kept").is_none());
    // a preset loaded instead is not a file: the file is no longer followed
    h.state_mut().load("hopf-link").unwrap();
    write("scene = \"hopf\"\n");
    assert!(!h.state_mut().check_scene_file());
    assert_eq!(h.state().source, "hopf-link");
}

/// What eframe would write to disk.
#[derive(Default)]
struct Kept(std::collections::HashMap<String, String>);

impl eframe::Storage for Kept {
    fn get_string(&self, key: &str) -> Option<String> {
        self.0.get(key).cloned()
    }
    fn set_string(&mut self, key: &str, value: String) {
        self.0.insert(key.to_owned(), value);
    }
    fn remove_string(&mut self, key: &str) {
        self.0.remove(key);
    }
    fn flush(&mut self) {}
}

/// The window's settings as eframe would write them to disk (RON).
fn kept_settings(h: &mut Harness<'_, VersorApp>) -> String {
    let mut kept = Kept::default();
    eframe::App::save(h.state_mut(), &mut kept);
    kept.0["versor-settings"].clone()
}

#[test]
fn the_quaternion_order_is_kept_between_runs_and_a_window_opened_on_it_reads_so() {
    let mut h = harness("gimbal");
    assert!(kept_settings(&mut h).contains("quat_scalar_last:false"));
    h.get_by_label("scalar last").click();
    h.run_steps(2);
    let text = kept_settings(&mut h);
    assert!(text.contains("quat_scalar_last:true"), "{text}");
    // the next run, from that storage
    let kept: &'static Kept = Box::leak(Box::new(Kept([("versor-settings".to_owned(), text)].into())));
    let opts = ViewOptions { reset_settings: false, ..options("gimbal") };
    let mut next = Harness::builder().with_size(SIZE).build_eframe(move |cc| {
        cc.storage = Some(kept);
        VersorApp::new(cc, opts)
    });
    next.run_steps(2);
    assert!(next.state().typed_quat_scalar_last);
    assert!(next.query_by_label("quaternion (x y z w)").is_some());
}

#[test]
fn the_settings_keep_a_lecture_s_paths_whole_for_a_run_from_another_folder() {
    // a lecture named by a relative path, as typed in a terminal
    let dir = common::scratch_dir("app-kept-lecture");
    std::fs::copy("assets/hopf-link.toml", dir.join("01-link.toml")).unwrap();
    let cwd = std::env::current_dir().unwrap();
    let up = cwd.components().skip(1).map(|_| "..").collect::<Vec<_>>().join("/");
    let relative = format!("{up}{}", dir.display());
    let slide = format!("{relative}/01-link.toml");
    assert!(std::path::Path::new(&slide).is_file() && std::path::Path::new(&relative).is_relative(), "{slide}");
    let opts = ViewOptions { lecture_folder: Some(relative.clone()), ..options(&slide) };
    let mut h = Harness::builder().with_size(SIZE).build_eframe(move |cc| VersorApp::new(cc, opts));
    h.run_steps(2);
    let text = &kept_settings(&mut h);
    // (the source and the lecture as RON strings: `source:Some("…")`)
    let field = |name: &str| -> String {
        let from = text.find(&format!("{name}:Some(\"")).unwrap_or_else(|| panic!("{name} in {text}")) + name.len() + 7;
        text[from..from + text[from..].find('"').unwrap()].to_owned()
    };
    let (source, lecture) = (field("source"), field("lecture"));
    assert!(std::path::Path::new(&lecture).is_absolute() && std::path::Path::new(&source).is_absolute(), "{text}");
    // which a run from anywhere finds: the lecture lists the slide kept
    let files = SceneDoc::slide_files(&lecture).unwrap();
    assert!(files.contains(&source), "{source} in {files:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_empty_folder_is_a_new_lecture_whose_first_slide_ctrl_s_saves() {
    let dir = common::scratch_dir("app-new-lecture");
    let folder = dir.to_str().unwrap().to_owned();
    let opts = ViewOptions {
        lecture_folder: Some(folder.clone()),
        reset_settings: true,
        pictures_dir: Some(common::scratch_dir("app-pictures")),
        ..Default::default()
    };
    let mut h = Harness::builder().with_size(SIZE).build_eframe(move |cc| VersorApp::new(cc, opts));
    h.run_steps(2);
    // the window opens (on the nested tori here), says the folder has no slides yet,
    // and the keys step through none
    assert!(h.state().lecture_is_slides() && h.state().lecture().is_empty());
    let said = h.state().status.clone().unwrap_or_default();
    assert_eq!(said, format!("{folder}: no slides yet: Ctrl+S saves the view as the first"));
    let shown = h.state().source.clone();
    for key in [egui::Key::Num1, egui::Key::PageDown, egui::Key::PageUp] {
        h.key_press(key);
        h.run_steps(1);
        assert_eq!(h.state().source, shown, "{key:?}: no slide to go to");
    }
    assert_eq!(h.get_by_label("Slide").value().as_deref(), Some("—"));
    // Ctrl+S: the first slide, in the folder, and Page Down goes to it
    press_ctrl_s(&mut h);
    h.run_steps(2);
    h.state_mut().refresh_lecture();
    let first = h.state().lecture().to_vec();
    assert_eq!(first.len(), 1, "{first:?}");
    assert!(std::path::Path::new(&first[0]).starts_with(&dir), "{first:?}");
    h.key_press(egui::Key::PageDown);
    h.run_steps(2);
    assert_eq!(h.state().source, first[0]);
    assert_eq!(
        h.get_by_label("Slide").value().as_deref(),
        Some(format!("1  {}", versor::app::slide_name(&first[0])).as_str())
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_folder_of_scene_files_is_a_lecture_stepped_through_in_file_name_order() {
    let dir = common::scratch_dir("app-slides");
    let files = [
        ("02-lock.toml", "scene = \"gimbal\"\ntitle = \"The lock\"\n"),
        ("01-link.toml", "scene = \"hopf\"\ntitle = \"The link\"\n[hopf]\npattern = \"points\"\n"),
        ("03-belt.toml", "scene = \"double-cover\"\n"),
        ("notes.txt", "not a slide"),
    ];
    for (name, text) in files {
        std::fs::write(dir.join(name), text).unwrap();
    }
    let slides: Vec<String> = SceneDoc::slides_in(dir.to_str().unwrap()).unwrap().into_iter().map(|(p, _)| p).collect();
    let names: Vec<&str> = slides.iter().map(|s| versor::app::slide_name(s)).collect();
    assert_eq!(names, ["01-link", "02-lock", "03-belt"]);
    let folder = Some(dir.to_str().unwrap().to_owned());
    // (F12's pictures elsewhere: Ctrl+S saves into the lecture all the same)
    let pictures = common::scratch_dir("app-slides-pictures");
    let opts = ViewOptions { lecture_folder: folder, pictures_dir: Some(pictures.clone()), ..options(&slides[0]) };
    let mut h = Harness::builder().with_size(SIZE).build_eframe(move |cc| VersorApp::new(cc, opts));
    h.run_steps(2);
    let press = |h: &mut Harness<'_, VersorApp>, key| {
        h.key_press(key);
        h.run_steps(2);
        h.state().source.clone()
    };
    assert_eq!(press(&mut h, egui::Key::PageDown), slides[1]);
    assert_eq!(h.state().scene().title, "The lock");
    assert_eq!(press(&mut h, egui::Key::PageDown), slides[2]);
    assert_eq!(press(&mut h, egui::Key::PageDown), slides[2], "the last stays");
    assert_eq!(press(&mut h, egui::Key::PageUp), slides[1]);
    assert_eq!(press(&mut h, egui::Key::Num1), slides[0]);
    assert_eq!(press(&mut h, egui::Key::Num5), slides[0], "no fifth slide: nothing loaded");
    // the top bar picks slides, by file name, and shows the one shown with its number
    let shown = h.get_by_label("Slide").value();
    assert_eq!(shown.as_deref(), Some("1  01-link"), "the slide shown, numbered");
    h.get_by_label("Slide").click();
    h.run_steps(2);
    h.get_by_label("3  03-belt").click();
    h.run_steps(2);
    assert_eq!(h.state().source, slides[2]);
    // and the presets are still a click away, what a new slide is often made from
    assert_eq!(h.get_by_label("Preset").value().as_deref(), Some("—"));
    h.get_by_label("Preset").click();
    h.run_steps(2);
    h.get_by_label("hopf-band").click();
    h.run_steps(2);
    assert_eq!(h.state().source, "hopf-band");
    assert_eq!(h.get_by_label("Slide").value().as_deref(), Some("—"), "no slide shown");
    assert_eq!(h.get_by_label("Preset").value().as_deref(), Some("hopf-band"));
    assert_eq!(press(&mut h, egui::Key::Num3), slides[2], "the keys still the slides'");
    h.event(egui::Event::Text("?".into()));
    h.run_steps(2);
    assert!(h.query_by_label("02-lock").is_some(), "the slides in the key list");
    assert!(h.query_by_label("nested-tori").is_none(), "not the presets");
    // a view saved as a scene file (Ctrl+S) goes into the lecture's folder, and is
    // the next slide once the folder is listed again
    press_ctrl_s(&mut h);
    h.run_steps(2);
    let saved = dir.join("versor-double-cover-001.toml");
    assert_eq!(h.state().status.as_deref(), Some(format!("saved {}", saved.display()).as_str()));
    assert!(saved.is_file() && std::fs::read_dir(&pictures).unwrap().next().is_none());
    h.state_mut().refresh_lecture();
    let names: Vec<&str> = h.state().lecture().iter().map(|s| versor::app::slide_name(s)).collect();
    assert_eq!(names, ["01-link", "02-lock", "03-belt", "versor-double-cover-001"]);
    assert_eq!(press(&mut h, egui::Key::PageDown), h.state().lecture()[3]);
    assert_eq!(h.state().doc.scene, SceneName::DoubleCover);
    assert_eq!(press(&mut h, egui::Key::PageUp), slides[2]);
    // a slide spoilt since the window opened keeps the picture and says why
    std::fs::write(&slides[1], "scene = \"gimbal\"\n[gimbal]\nsequence = \"QQQ\"\n").unwrap();
    assert_eq!(press(&mut h, egui::Key::PageUp), slides[2]);
    let status = h.state().status.clone().unwrap_or_default();
    assert!(status.starts_with(&format!("{}:3:", slides[1])), "{status}");
    // Reset settings: the nested tori, and the presets on the keys again
    let ctx = h.ctx.clone();
    h.state_mut().reset_settings(&ctx);
    h.run_steps(2);
    assert!(!h.state().lecture_is_slides() && h.state().lecture()[0] == "nested-tori");
    assert!(h.query_by_label("Slide").is_none() && h.query_by_label("Preset").is_some());
    std::fs::remove_dir_all(&dir).unwrap();
    std::fs::remove_dir_all(&pictures).unwrap();
}

#[test]
fn ctrl_s_saves_the_view_as_a_scene_file_that_opens_on_it_again() {
    let dir = common::scratch_dir("app-pictures");
    let before: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    let mut h = harness("hopf-link");
    h.state_mut().doc.hopf.tube_radius = 0.09;
    h.run_steps(2);
    // the camera moved by a drag, as a lecturer sets up a slide
    h.state_mut().orbit.azimuth_rad = 0.7;
    h.state_mut().orbit.elevation_rad = -0.4;
    h.state_mut().orbit.distance = 9.0;
    // and panned off the middle (the file keeps it as [camera] target)
    h.state_mut().orbit.target = glam::DVec3::new(0.4, -0.3, 0.2);
    press_ctrl_s(&mut h);
    h.run_steps(2);
    let saved: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| !before.contains(p) && p.extension().is_some_and(|e| e == "toml"))
        .collect();
    assert_eq!(saved.len(), 1, "{saved:?}");
    let file = saved[0].to_str().unwrap().to_owned();
    assert!(file.contains("versor-hopf-"), "{file}");
    assert_eq!(h.state().status.as_deref(), Some(format!("saved {file}").as_str()));
    let text = std::fs::read_to_string(&file).unwrap();
    assert!(text.starts_with("# The Hopf link, saved from the window (from hopf-link)"), "{text}");
    // opened again: the same scene, seen from the same place
    let shown = h.state().doc.clone();
    let orbit = h.state().orbit;
    let mut again = harness(&file);
    again.run_steps(2);
    let doc = &again.state().doc;
    assert_eq!((doc.scene, &doc.title, &doc.hopf), (shown.scene, &shown.title, &shown.hopf));
    let o = again.state().orbit;
    assert!((o.azimuth_rad - orbit.azimuth_rad).abs() < 1e-3, "{o:?} against {orbit:?}");
    assert!((o.elevation_rad - orbit.elevation_rad).abs() < 1e-3, "{o:?} against {orbit:?}");
    assert!((o.distance - orbit.distance).abs() < 1e-3 && (o.target - orbit.target).length() < 1e-3, "{o:?}");
    // where R goes back to, as the file's own camera
    again.key_press(egui::Key::R);
    again.run_steps(1);
    assert!((again.state().orbit.target - orbit.target).length() < 1e-3, "{:?}", again.state().orbit);
    assert!(again.state().playing, "a still scene saves no moment");
    std::fs::remove_file(&file).unwrap();
    // a scene that moves keeps its moment (time_s), and opens on it again, paused
    let opts = ViewOptions { time: Some(3.38), ..options("gimbal-lock-ypr") };
    let mut h = Harness::builder().with_size(SIZE).build_eframe(move |cc| VersorApp::new(cc, opts));
    h.run_steps(2);
    let doc = h.state().view_as_doc();
    assert_eq!(doc.time_s, Some(3.38));
    let file = dir.join("lock-slide.toml");
    std::fs::write(&file, doc.to_scene_file("the lock")).unwrap();
    let mut again = harness(file.to_str().unwrap());
    again.run_steps(3);
    assert_eq!((again.state().time, again.state().playing), (3.38, false));
    assert!(again.query_by_label_contains("GIMBAL LOCK").is_some(), "the picture of that moment");
    // and a file that comes to name another moment goes there
    std::fs::write(&file, doc.to_scene_file("the lock").replace("time_s = 3.38", "time_s = 1.25")).unwrap();
    assert!(again.state_mut().check_scene_file());
    assert_eq!((again.state().time, again.state().playing), (1.25, false));
    std::fs::remove_file(&file).unwrap();
}

/// Ctrl+S (Cmd+S on a Mac): save the view as a scene file.
fn press_ctrl_s(h: &mut Harness<'_, VersorApp>) {
    h.event(egui::Event::Key {
        key: egui::Key::S,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers: egui::Modifiers::COMMAND,
    });
}
