//! The panels: scene and presets (top), time (bottom), parameters, orientation,
//! demonstrations and settings (left), and the labels drawn over the picture.

use super::orientation::{self, AXIS_ORDERS, Readouts, Typed};
use super::{Overlaid, VersorApp};
use crate::math::euler::{self, EulerSequence, Frame};
use crate::render::Layout;
use crate::scene::params::{GimbalDemo, HopfPattern, bounds};
use crate::scene::{self, SceneDoc, SceneName};
use egui::{Color32, RichText};

const WARNING: Color32 = Color32::from_rgb(240, 90, 40);

pub(super) fn top_bar(app: &mut VersorApp, ui: &mut egui::Ui) {
    egui::Panel::top("top").show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            ui.strong("versor");
            ui.separator();
            let current = app.doc.scene;
            egui::ComboBox::from_label("Scene").selected_text(current.as_str()).show_ui(ui, |ui| {
                for name in SceneName::ALL {
                    if ui.selectable_label(current == name, name.as_str()).on_hover_text(name.description()).clicked()
                        && name != current
                    {
                        app.set_doc(SceneDoc::new(name), name.as_str());
                    }
                }
            });
            // (the slide's number too, where a presenter is in the lecture)
            let shown = match app.lecture().iter().position(|s| *s == app.source) {
                Some(k) if app.lecture_is_slides() => format!("{}  {}", k + 1, super::slide_name(&app.source)),
                Some(_) => super::slide_name(&app.source).to_owned(),
                None => "—".to_owned(),
            };
            let label = if app.lecture_is_slides() { "Slide" } else { "Preset" };
            egui::ComboBox::from_label(label).selected_text(shown).show_ui(ui, |ui| {
                let mut chosen = None;
                for (k, s) in app.lecture().iter().enumerate() {
                    if ui.selectable_label(app.source == *s, format!("{}  {}", k + 1, super::slide_name(s))).clicked() {
                        chosen = Some(s.clone());
                    }
                }
                if let Some(s) = chosen {
                    super::keys::load_slide(app, &s);
                }
            });
            // with slides on the keys, the presets still a click away: what a new slide
            // is often made from
            if app.lecture_is_slides() {
                let presets = scene::params::PRESETS.iter().map(|p| p.name);
                let shown = presets.clone().find(|p| *p == app.source).unwrap_or("—");
                egui::ComboBox::from_label("Preset").selected_text(shown).show_ui(ui, |ui| {
                    let mut chosen = None;
                    for p in presets {
                        if ui.selectable_label(app.source == p, p).clicked() {
                            chosen = Some(p);
                        }
                    }
                    if let Some(p) = chosen {
                        super::keys::load_slide(app, p);
                    }
                });
            }
            ui.separator();
            if ui.button("Reset camera").on_hover_text("R, or double-click the picture").clicked() {
                app.reset_camera();
            }
            if ui.button("Keys").on_hover_text("?").clicked() {
                app.help = !app.help;
            }
            if ui.button("Hide panels").on_hover_text("H brings them back").clicked() {
                app.panels = false;
            }
            if let Some(s) = &app.status {
                ui.separator();
                ui.label(RichText::new(s).weak());
            }
        });
    });
}

pub(super) fn time_bar(app: &mut VersorApp, ui: &mut egui::Ui) {
    egui::Panel::bottom("time").show(ui, |ui| {
        // (wrapped, as the top bar is: at a large UI scale its end was cut off)
        ui.horizontal_wrapped(|ui| {
            // (greyed on a still scene: nothing to play, and what it says is kept for
            // when the scene moves, as spin S³ makes the fibration do)
            let animated = app.scene().animated;
            let label = if app.playing { "Pause" } else { "Play" };
            if ui.add_enabled(animated, egui::Button::new(label)).on_hover_text("Space").clicked() {
                app.playing = !app.playing;
            }
            let period = app.scene().period_secs;
            if app.scene().animated && period > 0.0 {
                fitted_in_bar(ui, true, slider(&mut app.time, 0.0..=period).suffix(" s").fixed_decimals(2), "time");
            } else if app.scene().animated {
                ui.add(egui::DragValue::new(&mut app.time).speed(0.05).range(0.0..=1e6).suffix(" s"))
                    .accessible_name("time");
                ui.label("time");
            } else {
                ui.label(RichText::new("a still scene").weak());
            }
            fitted_in_bar(ui, animated, slider(&mut app.speed, 0.1..=4.0).logarithmic(true).suffix("×"), "speed");
            ui.add_enabled(animated, egui::Checkbox::new(&mut app.looping, "loop"));
        });
    });
}

/// The most of the window's width the side panel takes (see [`side_panel`]).
const PANEL_SHARE: f32 = 0.6;

/// A row of the side panel that wraps only where the panel at its widest cannot hold
/// it: within that, like `ui.horizontal`, it widens the panel (so at UI scale 1 the
/// panel is as before); beyond it, what does not fit starts a new row (at a large UI
/// scale a row of number boxes or buttons had run past the panel's edge).
fn panel_row<R>(ui: &mut egui::Ui, add: impl FnOnce(&mut egui::Ui) -> R) -> egui::InnerResponse<R> {
    let size = egui::vec2(panel_room(ui).max(0.0), ui.spacing().interact_size.y);
    ui.allocate_ui_with_layout(size, egui::Layout::left_to_right(egui::Align::Center).with_main_wrap(true), add)
}

/// The width from `ui`'s cursor to the furthest the side panel's content can reach
/// (the panel is as wide as its rows, up to [`PANEL_SHARE`] of the window): less
/// its margin and a scroll bar.
fn panel_room(ui: &egui::Ui) -> f32 {
    panel_widest(ui.ctx()) - 8.0 - ui.spacing().scroll.bar_width - ui.cursor().min.x
}

/// The widest the side panel may be: [`PANEL_SHARE`] of the window.
fn panel_widest(ctx: &egui::Context) -> f32 {
    PANEL_SHARE * ctx.content_rect().width()
}

/// How wide `text` is laid out on one line in `style` (or its own font, if it sets
/// one), in points.
fn text_width(ui: &egui::Ui, text: impl Into<egui::WidgetText>, style: egui::TextStyle) -> f32 {
    text.into().into_galley(ui, Some(egui::TextWrapMode::Extend), f32::INFINITY, style).size().x
}

pub(super) fn side_panel(app: &mut VersorApp, ui: &mut egui::Ui) {
    // as wide as its rows, but at most 60 % of the window, so that the picture keeps
    // the rest at any UI scale (at 3 in a 1280×800 window the panel had taken all of
    // it); there what does not fit across is cut off (a sideways scroll would no
    // longer let the rows widen the panel at all). 60, not less: at UI scale 1 an
    // 800-pixel window still shows the rig's readouts whole, as it did
    let most = panel_widest(ui.ctx());
    egui::Panel::left("controls").default_size(340.0_f32.min(most)).max_size(most).show(ui, |ui| {
        // the colour under the panel (painted once under everything: the panel itself
        // is not filled), named for the scroll area, which fades its ends into it
        let under = egui::Frame::NONE.fill(super::panel_fill(app.theme));
        let stack = egui::UiStackInfo::default().with_frame(under);
        ui.scope_builder(egui::UiBuilder::new().ui_stack_info(stack), |ui| side_panel_rows(app, ui));
    });
}

/// The side panel's rows, in a scroll area.
fn side_panel_rows(app: &mut VersorApp, ui: &mut egui::Ui) {
    egui::ScrollArea::vertical().show(ui, |ui| {
        ui.heading(app.scene().title.clone());
        egui::CollapsingHeader::new("About this scene").default_open(false).show(ui, |ui| {
            ui.label(app.scene().description.clone());
        });
        egui::CollapsingHeader::new("Parameters").default_open(true).show(ui, |ui| parameters(app, ui));
        if let Some(e) = &app.param_error {
            ui.colored_label(WARNING, format!("not shown: {e}"));
        }
        // (the rig's angles, its distance from lock and the condition number are in
        // Orientation, with more digits; what Euler vs slerp measures is not)
        let in_orientation = |name: &str| {
            app.doc.scene == SceneName::Gimbal && ["euler/", "lock/", "condition/"].iter().any(|p| name.starts_with(p))
        };
        // in the order the scene states them (a value before the bound it is held to)
        let values: Vec<_> = app.scene().stated_scalars().into_iter().filter(|v| !in_orientation(&v.name)).collect();
        if !values.is_empty() {
            egui::CollapsingHeader::new("Values").default_open(true).show(ui, |ui| {
                let rows: Vec<_> = values.into_iter().map(|v| (v.label.clone(), v.shown())).collect();
                name_value_rows(ui, "values", rows);
            });
        }
        // open by default on the rig, closed elsewhere (each remembers its own state)
        let rig = app.doc.scene == SceneName::Gimbal;
        egui::CollapsingHeader::new("Orientation")
            .id_salt(("orientation", rig))
            .default_open(rig)
            .show(ui, |ui| orientation_panel(app, ui));
        egui::CollapsingHeader::new("Demonstrations").default_open(true).show(ui, |ui| demonstrations(app, ui));
        egui::CollapsingHeader::new("Settings").default_open(false).show(ui, |ui| {
            let mut scale = app.ui_scale;
            if fitted(ui, slider(&mut scale, super::UI_SCALES), "UI scale").changed() {
                app.ui_scale = scale;
                ui.ctx().set_zoom_factor(scale);
            }
            if let Some(vp) = &mut app.viewport {
                ui.checkbox(&mut vp.rough_while_moving, "rough picture while it moves").on_hover_text(
                    "half the pixels each way while the picture keeps changing (down to a third for a big \
                     scene whose frames run slower than 30 a second), the full picture once it holds still; on \
                     by default on a software renderer",
                );
            }
            let mut light = app.theme == crate::render::Theme::Light;
            if ui
                .checkbox(&mut light, "light background")
                .on_hover_text("dark text on pale grey, for a bright room (as `versor render --theme light`)")
                .changed()
            {
                let theme = if light { crate::render::Theme::Light } else { crate::render::Theme::Dark };
                app.set_theme(ui.ctx(), theme);
            }
            if ui.button("Reset settings").on_hover_text("default scene, UI scale and theme").clicked() {
                let ctx = ui.ctx().clone();
                app.reset_settings(&ctx);
            }
        });
    });
}

/// How far an axis's typed coordinates reach: any length is one direction, so only
/// infinity (and the NaN it would normalize to) is kept out.
const AXIS_REACH: f64 = 1e6;

/// Three number boxes for a vector parameter. A typed number is held within ±`reach`
/// (the parameter's bound, or for an axis, which is normalized, the same): unbounded,
/// `9` typed after `1e308` was infinity, and the rig's angles from it NaN.
fn vec3(ui: &mut egui::Ui, label: &str, v: &mut [f64; 3], speed: f64, reach: f64) {
    panel_row(ui, |ui| {
        for (x, c) in v.iter_mut().zip(["x", "y", "z"]) {
            let value = egui::DragValue::new(x).speed(speed).max_decimals(3).range(-reach..=reach);
            // (a value beyond it, from a scene file, is left for the scene's check to name)
            ui.add(value.clamp_existing_to_range(false)).accessible_name(format!("{label} {c}"));
        }
        ui.label(label);
    });
}

fn pole(ui: &mut egui::Ui, pole: &mut [f64; 4]) {
    panel_row(ui, |ui| {
        for (x, c) in pole.iter_mut().zip(["w", "x", "y", "z"]) {
            // (a pole is normalized where it is used: one typed as [2, 3, 0, 0] keeps
            // its direction until it is dragged)
            ui.add(
                egui::DragValue::new(x).speed(0.01).range(-1.0..=1.0).clamp_existing_to_range(false).max_decimals(3),
            )
            .accessible_name(format!("pole {c}"));
        }
        ui.label("pole (w x y z)");
    })
    .response
    .on_hover_text("The point of S³ the projection is taken from (normalized)");
}

fn spin(ui: &mut egui::Ui, deg_per_s: &mut f64) {
    panel_row(ui, |ui| {
        let mut on = *deg_per_s != 0.0;
        if ui.checkbox(&mut on, "spin S³").changed() {
            *deg_per_s = if on { 20.0 } else { 0.0 };
        }
        if on {
            fitted(ui, slider(deg_per_s, -90.0..=90.0), "°/s");
        }
    });
}

fn parameters(app: &mut VersorApp, ui: &mut egui::Ui) {
    let doc = &mut app.doc;
    // the same line `versor scenes` prints, on hover
    let scene_name = doc.scene;
    let help = move |key: &str| scene::params::parameter_help(scene_name, key).unwrap_or_default();
    match doc.scene {
        SceneName::Hopf => {
            let h = &mut doc.hopf;
            egui::ComboBox::from_label("pattern").selected_text(format!("{:?}", h.pattern)).show_ui(ui, |ui| {
                for (p, name) in [
                    (HopfPattern::Latitudes, "latitudes (nested tori)"),
                    (HopfPattern::GreatCircle, "great circle (a Clifford torus)"),
                    (HopfPattern::Random, "random"),
                    (HopfPattern::Points, "points (click on S²)"),
                ] {
                    ui.selectable_value(&mut h.pattern, p, name);
                }
            });
            match h.pattern {
                HopfPattern::Latitudes => {
                    ui.label("latitudes (°)");
                    ui.horizontal_wrapped(|ui| {
                        for (k, lat) in h.latitudes_deg.iter_mut().enumerate() {
                            ui.add(egui::DragValue::new(lat).speed(0.5).range(-90.0..=90.0).suffix("°"))
                                .accessible_name(format!("latitude {}", k + 1));
                        }
                        if h.latitudes_deg.len() < bounds::MAX_LATITUDES
                            && ui.small_button("+").on_hover_text("add a latitude").clicked()
                        {
                            h.latitudes_deg.push(h.latitudes_deg.last().map_or(0.0, |l| (l + 20.0).min(85.0)));
                        }
                        if h.latitudes_deg.len() > 1 && ui.small_button("−").on_hover_text("remove the last").clicked()
                        {
                            h.latitudes_deg.pop();
                        }
                    });
                    fitted(ui, slider(&mut h.per_ring, 1..=360), "fibers per ring").on_hover_text(help("per_ring"));
                }
                HopfPattern::GreatCircle | HopfPattern::Random => {
                    fitted(ui, slider(&mut h.count, 1..=bounds::MAX_FIBERS as u32).logarithmic(true), "fibers")
                        .on_hover_text(help("count"));
                    if h.pattern == HopfPattern::Random {
                        ui.add(egui::DragValue::new(&mut h.seed).prefix("seed "))
                            .accessible_name("seed")
                            .on_hover_text(help("seed"));
                    }
                    // (a full 960×720 picture of 16,000 random fibers takes 0.84 s on lavapipe
                    // with 2 cores, of 20,000 1.0 s, from the camera that stands back)
                    if app.software_adapter && h.count > 20_000 {
                        ui.colored_label(
                            Color32::from_rgb(230, 180, 60),
                            "software renderer: above ~20,000 fibers the full picture takes a second or more",
                        );
                    }
                }
                HopfPattern::Points => {
                    panel_row(ui, |ui| {
                        ui.label(format!("{} points", h.points.len()));
                        if ui.button("Clear points").clicked() {
                            h.points.truncate(1);
                        }
                    });
                }
            }
            if !h.highlight.is_empty() {
                panel_row(ui, |ui| {
                    ui.label(format!("{} highlighted", crate::text::count(h.highlight.len() as u64, "fiber")))
                        .on_hover_text(help("highlight"));
                    if ui.button("Clear highlight").clicked() {
                        h.highlight.clear();
                    }
                });
            }
            ui.label(RichText::new("Click on the S² view to add a fiber; drag a base point to move it.").weak());
            spin(ui, &mut h.spin_deg_per_s);
            pole(ui, &mut h.pole);
            fitted(ui, slider(&mut h.tube_radius, 0.003..=0.2).logarithmic(true), "tube radius")
                .on_hover_text(help("tube_radius"));
        }
        SceneName::S3Grid => {
            let g = &mut doc.s3_grid;
            fitted(ui, slider(&mut g.density, 1..=bounds::MAX_DENSITY), "density").on_hover_text(help("density"));
            ui.horizontal_wrapped(|ui| {
                ui.checkbox(&mut g.parallels, "parallels");
                ui.checkbox(&mut g.meridians, "meridians");
                ui.checkbox(&mut g.hypermeridians, "hypermeridians");
                ui.checkbox(&mut g.crossings, "crossings");
            });
            vec3(ui, "left axis", &mut g.left_axis, 0.01, AXIS_REACH);
            fitted(ui, slider(&mut g.left_deg, -180.0..=180.0).suffix("°"), "left turn")
                .on_hover_text(help("left_deg"));
            vec3(ui, "right axis", &mut g.right_axis, 0.01, AXIS_REACH);
            fitted(ui, slider(&mut g.right_deg, -180.0..=180.0).suffix("°"), "right turn")
                .on_hover_text(help("right_deg"));
            spin(ui, &mut g.spin_deg_per_s);
            pole(ui, &mut g.pole);
            fitted(ui, slider(&mut g.tube_radius, 0.003..=0.2).logarithmic(true), "tube radius")
                .on_hover_text(help("tube_radius"));
        }
        SceneName::Gimbal => {
            let g = &mut doc.gimbal;
            // (wrapped: at a large UI scale the row ran past the panel's edge)
            panel_row(ui, |ui| {
                ui.label("plays");
                ui.selectable_value(&mut g.demo, GimbalDemo::None, "nothing");
                ui.selectable_value(&mut g.demo, GimbalDemo::IntoLock, "into lock");
                ui.selectable_value(&mut g.demo, GimbalDemo::OutOfLock, "out of lock");
                ui.selectable_value(&mut g.demo, GimbalDemo::Interpolate, "Euler vs slerp");
            });
            if g.demo == GimbalDemo::Interpolate {
                vec3(ui, "from (°)", &mut g.from_deg, 0.5, bounds::MAX_ANGLE_DEG);
                vec3(ui, "to (°)", &mut g.to_deg, 0.5, bounds::MAX_ANGLE_DEG);
            }
            fitted(ui, slider(&mut g.period_s, 1.0..=60.0).suffix(" s"), "period").on_hover_text(help("period_s"));
            ui.checkbox(&mut g.linked_views, "linked views (±q on S³, its fiber, S²)")
                .on_hover_text(help("linked_views"));
            ui.label(RichText::new("Angles and sequence: see Orientation.").weak());
        }
        SceneName::DoubleCover => {
            let d = &mut doc.double_cover;
            vec3(ui, "axis", &mut d.axis, 0.01, AXIS_REACH);
            fitted(ui, slider(&mut d.period_s, 1.0..=60.0).suffix(" s"), "period (720°)")
                .on_hover_text(help("period_s"));
            ui.checkbox(&mut d.belt, "belt").on_hover_text(help("belt"));
        }
        SceneName::ExpMap => {
            let e = &mut doc.exp_map;
            vec3(ui, "axis n", &mut e.axis, 0.01, AXIS_REACH);
            vec3(ui, "start R₀ (rotation vector, °)", &mut e.start_deg, 0.5, bounds::MAX_ANGLE_DEG);
            fitted(ui, slider(&mut e.period_s, 1.0..=60.0).suffix(" s"), "period (360°)")
                .on_hover_text(help("period_s"));
        }
        SceneName::Subgroups => {
            let s = &mut doc.subgroups;
            fitted(ui, slider(&mut s.pitch, -1.0..=1.0), "helical pitch (units/rad)").on_hover_text(help("pitch"));
            fitted(ui, slider(&mut s.period_s, 1.0..=60.0).suffix(" s"), "period").on_hover_text(help("period_s"));
        }
        SceneName::Gyro => {
            let g = &mut doc.gyro;
            vec3(ui, "bias (°/s)", &mut g.bias_deg_per_s, 0.05, bounds::MAX_RATE_DEG_PER_S);
            fitted(ui, slider(&mut g.noise_deg_per_s, 0.0..=20.0), "noise (°/s)")
                .on_hover_text(help("noise_deg_per_s"));
            fitted(ui, slider(&mut g.rate_hz, 1.0..=1000.0).logarithmic(true), "rate (Hz)")
                .on_hover_text(help("rate_hz"));
            ui.add(egui::DragValue::new(&mut g.seed).prefix("seed "))
                .accessible_name("seed")
                .on_hover_text(help("seed"));
            fitted(ui, slider(&mut g.duration_s, 1.0..=300.0).suffix(" s"), "duration")
                .on_hover_text(help("duration_s"));
        }
    }
}

/// The angles (degrees) the rig shows now: its own, or the demonstration's at this time.
fn current_angles(app: &VersorApp, seq: EulerSequence) -> [f64; 3] {
    let g = &app.doc.gimbal;
    if app.doc.scene == SceneName::Gimbal {
        scene::gimbal_angles_at(g, seq, app.time).map(f64::to_degrees)
    } else {
        g.angles_deg
    }
}

fn orientation_panel(app: &mut VersorApp, ui: &mut egui::Ui) {
    let Ok(seq) = app.doc.gimbal.sequence.parse::<EulerSequence>() else {
        ui.colored_label(WARNING, format!("invalid sequence {:?}", app.doc.gimbal.sequence));
        return;
    };
    let mut order = seq.to_string().to_ascii_uppercase();
    let mut frame = seq.frame;
    panel_row(ui, |ui| {
        egui::ComboBox::from_label("sequence").selected_text(order.clone()).show_ui(ui, |ui| {
            for o in AXIS_ORDERS {
                ui.selectable_value(&mut order, o.to_owned(), o);
            }
        });
        ui.radio_value(&mut frame, Frame::Intrinsic, "intrinsic");
        ui.radio_value(&mut frame, Frame::Extrinsic, "extrinsic");
        ui.checkbox(&mut app.keep_rotation, "same rotation").on_hover_text(
            "on: a new sequence keeps the body where it is, its angles converted to the new sequence; \
             off: the three angle values stay and the body turns",
        );
    });
    let new_seq = orientation::sequence(&order, frame).unwrap_or(seq);
    if new_seq != seq {
        if app.keep_rotation {
            // the scene's orientations in the new sequence's angles: the body's (where
            // a demonstration starts from) and the two Euler vs slerp runs between, so
            // that a still body stays where it is and a demonstration plays on from
            // the same orientations
            let convert = |deg: [f64; 3]| {
                let q = euler::from_euler(seq, deg.map(f64::to_radians));
                euler::to_euler(new_seq, q).angles.map(f64::to_degrees)
            };
            let g = &mut app.doc.gimbal;
            (g.angles_deg, g.from_deg, g.to_deg) = (convert(g.angles_deg), convert(g.from_deg), convert(g.to_deg));
        }
        app.doc.gimbal.sequence = new_seq.to_string();
    }
    let seq = new_seq;
    let mut angles = current_angles(app, seq);
    let names = scene::gimbal_angle_names(seq);
    let mut moved = false;
    let texts: Vec<String> =
        (0..3).map(|k| format!("{} (about {})", names[k], seq.to_string().chars().nth(k).unwrap_or('?'))).collect();
    // (the three rails end together: each as long as the widest label leaves)
    let width = |t: &String| text_width(ui, t.as_str(), egui::TextStyle::Button);
    let widest = texts.iter().max_by(|a, b| width(a).total_cmp(&width(b))).cloned().unwrap_or_default();
    for (k, text) in texts.iter().enumerate() {
        let s = slider(&mut angles[k], -180.0..=180.0).suffix("°").fixed_decimals(1);
        moved |= fitted_like(ui, s, text, &widest).changed();
    }
    if moved {
        app.doc.gimbal.angles_deg = angles;
        app.doc.gimbal.demo = GimbalDemo::None;
    }
    if !angles.iter().all(|a| a.is_finite()) {
        // (no way in is known; should one be found, a line instead of readouts of NaN)
        ui.colored_label(WARNING, "the rig's angles are not finite numbers");
        return;
    }
    let r = Readouts::new(seq, angles);
    lock_meter(ui, &r, seq);
    readouts(ui, &r);
    typed_rotation(app, ui, seq);
    if app.doc.scene == SceneName::ExpMap
        && ui
            .button("Start the turn here (R₀)")
            .on_hover_text("the exponential map's turn R(t) = exp(t n) R₀ starts at this orientation")
            .clicked()
    {
        app.doc.exp_map.start_deg = (r.rotvec * 1f64.to_degrees()).to_array();
    }
    if app.doc.scene != SceneName::Gimbal && ui.button("Show on the gimbal rig").clicked() {
        let mut doc = SceneDoc::new(SceneName::Gimbal);
        doc.gimbal = app.doc.gimbal.clone();
        app.set_doc(doc, "gimbal");
    }
}

fn lock_meter(ui: &mut egui::Ui, r: &Readouts, seq: EulerSequence) {
    let closeness = (1.0 - r.lock_distance_deg / 90.0).clamp(0.0, 1.0) as f32;
    let fill = if r.is_locked() {
        WARNING
    } else if r.lock_distance_deg < 20.0 {
        Color32::from_rgb(230, 180, 60)
    } else {
        Color32::from_rgb(80, 160, 110)
    };
    ui.add(egui::ProgressBar::new(closeness).fill(fill).text(format!("{:.1}° from gimbal lock", r.lock_distance_deg)));
    let cond =
        if r.condition.is_finite() && r.condition < 1e12 { format!("{:.2}", r.condition) } else { "∞".to_owned() };
    ui.label(format!("condition number of the Euler-rate matrix: {cond}"));
    if r.is_locked() {
        let s = seq.to_string();
        let (outer, inner) = match seq.frame {
            Frame::Intrinsic => (&s[0..1], &s[2..3]),
            Frame::Extrinsic => (&s[2..3], &s[0..1]),
        };
        // (a proper sequence, ZXZ and the like, has one letter for both)
        let which = if outer == inner {
            format!("outer and inner gimbal axes (both {outer})")
        } else {
            format!("outer ({outer}) and inner ({inner}) gimbal axes")
        };
        ui.colored_label(
            WARNING,
            RichText::new(format!(
                "GIMBAL LOCK: the {which} are aligned. Turning either does the same thing, and no angle rate \
                 turns the body about the lost axis."
            ))
            .strong(),
        );
    }
}

fn readouts(ui: &mut egui::Ui, r: &Readouts) {
    let q = crate::math::quat::to_wxyz(r.q);
    let m = r.matrix;
    // (the matrix at lock had −0.0000 where a product of sines came out at −1e-17)
    let list = |xs: &[f64], sep: &str| xs.iter().map(|x| crate::text::fixed(*x, 4, true)).collect::<Vec<_>>().join(sep);
    let rows = [
        ("quaternion", format!("q = ({})", list(&q, ", "))),
        ("antipode", format!("−q = ({})", list(&q.map(|x| -x), ", "))),
        ("matrix", (0..3).map(|i| list(&m.row(i).to_array(), " ")).collect::<Vec<_>>().join("\n")),
        ("axis, angle", format!("({}), {:.2}°", list(&r.axis.to_array(), ", "), r.angle_deg)),
        ("rotation vector", format!("({}) rad", list(&r.rotvec.to_array(), ", "))),
        ("MRP", format!("({})", list(&r.mrp.to_array(), ", "))),
        // (infinite at a half-turn, and there the one readout that has no value)
        (
            "Gibbs vector",
            r.gibbs.map_or("none at a half-turn".to_owned(), |g| format!("({})", list(&g.to_array(), ", "))),
        ),
    ];
    name_value_rows(ui, "readouts", rows.map(|(name, value)| (name.to_owned(), value)));
}

/// Rows of a name and its value (in monospace): two columns where the panel at its
/// widest holds them, else each name above its value, which wraps where it must (at
/// a large UI scale the columns ran past the side panel's edge, the values cut off).
fn name_value_rows(ui: &mut egui::Ui, id: &str, rows: impl IntoIterator<Item = (String, String)>) {
    let rows: Vec<(String, String)> = rows.into_iter().collect();
    let mono = |s: &str| RichText::new(s).monospace();
    let body = egui::TextStyle::Body;
    let names = rows.iter().map(|(name, _)| text_width(ui, name.as_str(), body.clone())).fold(0.0, f32::max);
    let values = rows.iter().map(|(_, value)| text_width(ui, mono(value), body.clone())).fold(0.0, f32::max);
    // (against the panel's widest, not its width now: the panel is as wide as its
    // rows, so the columns, once stacked, would keep it narrow)
    if names + values + 2.0 * ui.spacing().item_spacing.x <= panel_room(ui) {
        egui::Grid::new(id).num_columns(2).show(ui, |ui| {
            for (name, value) in &rows {
                ui.label(name);
                ui.label(mono(value));
                ui.end_row();
            }
        });
    } else {
        for (name, value) in &rows {
            ui.label(name);
            ui.indent((id, name), |ui| ui.add(egui::Label::new(mono(value)).wrap()));
        }
    }
}

/// A typed rotation's field (showing `kind`'s example while empty, `hover` over it,
/// named by `name`) and its `button`: whether what it holds is to be read (the button
/// clicked, or Enter pressed in the field).
fn typed_field(
    ui: &mut egui::Ui,
    text: &mut String,
    kind: Typed,
    hover: &str,
    button: &str,
    name: impl FnOnce(egui::Response) -> egui::Response,
) -> bool {
    let edit =
        name(ui.add(egui::TextEdit::singleline(text).hint_text(kind.hint()).desired_width(150.0))).on_hover_text(hover);
    let enter = edit.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
    ui.button(button).clicked() || enter
}

fn typed_rotation(app: &mut VersorApp, ui: &mut egui::Ui, seq: EulerSequence) {
    let mut apply: Option<(Typed, String)> = None;
    let quat = if app.typed_quat_scalar_last { Typed::QuatXyzw } else { Typed::Quat };
    for kind in [quat, Typed::Matrix] {
        panel_row(ui, |ui| {
            let text = match kind {
                Typed::Matrix => &mut app.typed_matrix,
                _ => &mut app.typed_quat,
            };
            let l = ui.label(kind.label());
            let hover = "numbers separated by spaces or commas; pasted from Python, numpy or MATLAB as they print \
                         them (brackets, ; between rows, the − sign) is fine too";
            let button = if kind == Typed::Matrix { "Set matrix" } else { "Set quaternion" };
            if typed_field(ui, text, kind, hover, button, |edit| edit.labelled_by(l.id)) {
                apply = Some((kind, text.clone()));
            }
        });
        if kind != Typed::Matrix {
            // (pasted from scipy, x y z w read as w x y z is another rotation, with no
            // word of it; a row of its own under the quaternion's, so that the panel is
            // no wider for it)
            panel_row(ui, |ui| {
                ui.checkbox(&mut app.typed_quat_scalar_last, "scalar last").on_hover_text(
                    "read the quaternion as x y z w, the order of scipy's as_quat(), ROS and Eigen's coeffs()",
                );
                ui.label(RichText::new("(x y z w, as scipy and ROS write it)").weak());
            });
        }
    }
    // the other readouts' forms, one field and a list of which
    panel_row(ui, |ui| {
        let kind = &mut app.typed_other_kind;
        egui::ComboBox::from_id_salt("typed kind")
            .selected_text(kind.label())
            .show_ui(ui, |ui| {
                for k in Typed::OTHERS {
                    ui.selectable_value(kind, k, k.label());
                }
            })
            .response
            .accessible_name("typed as");
        let hover = "numbers separated by spaces or commas; a readout above pasted back, its ° or rad with it, is fine";
        let name = kind.label();
        if typed_field(ui, &mut app.typed_other, *kind, hover, "Set", |edit| edit.accessible_name(name)) {
            apply = Some((*kind, app.typed_other.clone()));
        }
    });
    if let Some((kind, text)) = apply {
        app.typed_message = Some(match orientation::parse_rotation(kind, &text) {
            Ok(typed) => {
                let (angles, lock) = orientation::angles_of(seq, typed.q);
                app.doc.gimbal.angles_deg = angles;
                app.doc.gimbal.demo = GimbalDemo::None;
                let range = if seq.is_proper() { "[0°, 180°]" } else { "[−90°, 90°]" };
                let deg = angles.map(|a| crate::text::fixed(a, 2, false));
                let said = if lock {
                    format!(
                        "at gimbal lock: only the sum (or difference) of the outer and inner angles is defined; \
                         picked the inner angle 0 and put the whole turn in the first: ({}°, {}°, {}°)",
                        deg[0], deg[1], deg[2]
                    )
                } else {
                    format!(
                        "angles ({}°, {}°, {}°): the solution with the middle angle in {range}",
                        deg[0], deg[1], deg[2]
                    )
                };
                // (a matrix to four decimals, as a readout or a paper prints one)
                let said = match typed.matrix_off {
                    Some(off) => format!(
                        "the matrix is {off:.1e} off orthogonal (max |M^T M − I|): read as the nearest rotation; {said}"
                    ),
                    None => said,
                };
                // (an angle typed a slip too large, as convert warns of it)
                match typed.coarse_angle {
                    Some((angle, step)) => {
                        let note = crate::convert::coarse_angle_note(angle, step, kind != Typed::Rotvec);
                        format!("{note}; {said}")
                    }
                    None => said,
                }
            }
            // the default fonts have no superscript T
            Err(e) => format!("not a rotation: {e}").replace('ᵀ', "^T"),
        });
    }
    if let Some(m) = &app.typed_message {
        ui.label(RichText::new(m).italics());
    }
}

/// The period of the out-of-lock demonstration its button plays (seconds): five
/// steps, each slow enough to follow.
pub const OUT_OF_LOCK_PERIOD_S: f64 = 16.0;

/// A slider over `range` that changes `value` only when it is moved: a value
/// beyond its travel (a 120 s period, a yaw of 200°) or between its steps (a typed
/// quaternion's angles) is shown at the end or the nearest step and left as it is
/// (egui's default clamps and rounds the value itself every frame).
fn slider<N: egui::emath::Numeric>(value: &mut N, range: std::ops::RangeInclusive<N>) -> egui::Slider<'_> {
    egui::Slider::new(value, range).clamping(egui::SliderClamping::Edits)
}

/// Adds slider `s` labelled `text` to the side panel, its rail narrowed (to a third
/// at the least) where the row would not fit the panel at its widest: a slider's
/// number and label run on past the edge rather than wrap, and at a large UI scale
/// they were cut off at the side panel's edge. In a wrapping row, a slider that does
/// not fit even so starts a row of its own.
fn fitted(ui: &mut egui::Ui, s: egui::Slider<'_>, text: &str) -> egui::Response {
    add_fitted(ui, true, s, text, text, panel_room)
}

/// [`fitted`] with the rail of a slider labelled `like` (the widest of a set, so that
/// their rails end together).
fn fitted_like(ui: &mut egui::Ui, s: egui::Slider<'_>, text: &str, like: &str) -> egui::Response {
    add_fitted(ui, true, s, text, like, panel_room)
}

/// [`fitted`] for a wrapping bar across the window (the time bar), greyed out unless
/// `enabled`: the room is what is left of the row.
fn fitted_in_bar(ui: &mut egui::Ui, enabled: bool, s: egui::Slider<'_>, text: &str) -> egui::Response {
    // (a wrapping row's `available_width` is all of it, not what is left)
    add_fitted(ui, enabled, s, text, text, |ui| ui.available_size_before_wrap().x)
}

fn add_fitted(
    ui: &mut egui::Ui,
    enabled: bool,
    s: egui::Slider<'_>,
    text: &str,
    like: &str,
    room: impl Fn(&egui::Ui) -> f32,
) -> egui::Response {
    let width = |ui: &egui::Ui, text: &str| text_width(ui, text, egui::TextStyle::Button);
    let spacing = ui.spacing();
    let full = spacing.slider_width;
    // (the number's box: about five digits and a unit, or a button's width)
    let number = (width(ui, "00.00 s") + 2.0 * spacing.button_padding.x).max(spacing.interact_size.x);
    let rest = width(ui, like) + number + 2.0 * spacing.item_spacing.x;
    let row_begun = ui.cursor().min.x > ui.max_rect().min.x + 0.5;
    if ui.layout().main_wrap() && row_begun && room(ui) < full / 3.0 + rest {
        ui.end_row();
    }
    let rail = (room(ui) - rest).clamp(full / 3.0, full);
    ui.scope(|ui| {
        if !enabled {
            ui.disable();
        }
        ui.spacing_mut().slider_width = rail;
        ui.add(s.text(text))
    })
    .inner
}

fn demonstrations(app: &mut VersorApp, ui: &mut egui::Ui) {
    let hover = "at lock no angle turns the body about the lost axis; yaw and roll turn a quarter turn against each \
                 other, the body still, and pitch then turns it about the lost axis";
    panel_row(ui, |ui| {
        if ui
            .button("Drive into gimbal lock")
            .on_hover_text("pitch swings through 90°: yaw and roll turn about the same axis")
            .clicked()
        {
            let _ = app.load("gimbal-lock-ypr");
        }
        if ui.button("… and out of it").on_hover_text(hover).clicked()
            && let Ok(mut doc) = SceneDoc::load("gimbal-lock-ypr")
        {
            doc.gimbal.demo = GimbalDemo::OutOfLock;
            doc.gimbal.period_s = OUT_OF_LOCK_PERIOD_S;
            app.set_doc(doc, "gimbal-lock-ypr");
        }
    });
    for (label, preset, what) in [
        ("Euler angles vs slerp", "euler-vs-slerp", "linear Euler angles wander; slerp takes the great circle"),
        ("Belt trick: 720°", "belt-trick", "after 360° the body is back but q is −q; after 720° q is back"),
        ("Hopf link", "hopf-link", "two fibers link once"),
        ("Clifford torus", "clifford-torus", "the fibers over the equator: Villarceau circles"),
        (
            "Exponential map",
            "exp-map",
            "rotation vectors fill a ball of radius π: a turn leaves it at a half-turn and comes back opposite",
        ),
    ] {
        if ui.button(label).on_hover_text(what).clicked() {
            let _ = app.load(preset);
        }
    }
}

/// Text inside a dark halo, as `versor render` draws it, so that it reads over any
/// part of the picture; returns where the text went.
fn halo_text(
    painter: &egui::Painter,
    at: egui::Pos2,
    align: egui::Align2,
    text: &str,
    font: &egui::FontId,
    (c, halo): (Color32, [u8; 3]),
) -> egui::Rect {
    let shade = Color32::from_rgba_unmultiplied(halo[0], halo[1], halo[2], 150);
    for d in [egui::vec2(-1.0, -1.0), egui::vec2(1.0, -1.0), egui::vec2(-1.0, 1.0), egui::vec2(1.0, 1.0)] {
        painter.text(at + d, align, text, font.clone(), shade);
    }
    painter.text(at, align, text, font.clone(), c)
}

/// The scene's labels, the view titles and the frames of the insets, drawn by egui
/// over the picture (the picture itself has no text).
pub(super) fn overlay_labels(app: &VersorApp, ui: &egui::Ui, rect: egui::Rect, layout: &Layout, ppp: f32) {
    let painter = ui.painter_at(rect);
    let scene = app.scene();
    let theme = app.theme;
    let halo = theme.halo_rgb();
    let [r, g, b] = theme.plain_text_rgb();
    let plain = (Color32::from_rgb(r, g, b), halo);
    let coloured = |c: crate::scene::Color| {
        let [r, g, b] = theme.text_rgb(c);
        (Color32::from_rgb(r, g, b), halo)
    };
    // sizes in points, which the UI scale enlarges, but text no taller than a 25th of
    // the picture's smaller side, twice what `versor render` draws (at UI scale 3 in
    // a 1280×800 window the labels were 48 px in a picture 585 px tall, over the rig
    // and one another), and never 0 (egui's text panics at a size of 0)
    let shrink = (rect.width().min(rect.height()) / 25.0 / 16.0).clamp(0.25, 1.0);
    let pt = |points: f32| points * shrink;
    let font = egui::FontId::proportional(pt(16.0));
    let to_points = |px: [f32; 2]| rect.min + egui::vec2(px[0], px[1]) / ppp;
    let view_rect = |r: &crate::render::ViewRect| {
        egui::Rect::from_min_max(to_points([r.x, r.y]), to_points([r.x + r.w, r.y + r.h]))
    };
    let text_width = |text: &str| painter.layout_no_wrap(text.to_owned(), font.clone(), Color32::WHITE).size().x;
    // text a size in points, in room that is a share of the picture's pixels: at a
    // large UI scale (or in a small window) it shrinks to fit
    let fitting = |text: &str, room: f32| {
        let width = text_width(text);
        if width > room { egui::FontId::proportional((font.size * room / width).max(pt(8.0))) } else { font.clone() }
    };
    // what is drawn over the picture, and where (the labels keep off the titles and
    // notes among it)
    let mut drawn: Vec<(Overlaid, String, egui::Rect)> = Vec::new();
    for (k, (view, r)) in scene.views.iter().zip(&layout.rects).enumerate() {
        let vr = view_rect(r);
        if k > 0 {
            painter.rect_stroke(vr, 4.0, egui::Stroke::new(1.0, Color32::from_gray(110)), egui::StrokeKind::Inside);
        }
        let (title_at, margin) = if k == 0 {
            (vr.left_top() + egui::vec2(pt(12.0), pt(10.0)), pt(24.0))
        } else {
            (vr.left_top() + egui::vec2(pt(6.0), pt(4.0)), pt(12.0))
        };
        let title_font = fitting(&view.title, vr.width() - margin);
        let at = halo_text(&painter, title_at, egui::Align2::LEFT_TOP, &view.title, &title_font, plain);
        drawn.push((Overlaid::Title, view.title.clone(), at));
    }
    let insets = scene.views.iter().zip(&layout.rects).skip(1).filter(|(_, r)| !r.is_empty());
    drawn.extend(insets.map(|(v, r)| (Overlaid::Inset, v.title.clone(), view_rect(r))));
    // the legend under the main view's title
    let main = view_rect(&layout.rects[0]);
    let top = main.left_top() + egui::vec2(pt(8.0), pt(32.0));
    // the room across the main view that the insets leave
    let (room_w, room_h) = layout.rects[0].room();
    let across = main.width() * room_w / layout.rects[0].w.max(1.0);
    // (its text smaller where its widest row would reach the insets: the exponential
    // map's card ran over them at UI scale 2 in a 1280×800 window)
    let widest = scene.legend.iter().map(|(t, _)| text_width(t)).fold(0.0, f32::max);
    let legend_scale = ((across - pt(28.0)) / widest.max(1.0)).clamp(0.6, 1.0);
    let legend_font = egui::FontId::proportional(font.size * legend_scale);
    let row_step = pt(20.0) * legend_scale;
    let card = (!scene.legend.is_empty()).then(|| {
        let size = egui::vec2(widest * legend_scale + pt(12.0), row_step * scene.legend.len() as f32 + pt(8.0));
        egui::Rect::from_min_size(top, size)
    });
    if let Some(card) = card {
        // on a card, as `versor render` draws it
        let [r, g, b] = theme.card_rgb();
        painter.rect_filled(card, 4.0, Color32::from_rgba_unmultiplied(r, g, b, 170));
        for (row, (text, color)) in scene.legend.iter().enumerate() {
            let at = top + egui::vec2(pt(6.0), pt(4.0) + row_step * row as f32);
            halo_text(&painter, at, egui::Align2::LEFT_TOP, text, &legend_font, coloured(*color));
        }
    }
    // the hovered fiber's base point, then the scene's notes, up from the bottom left
    let mut lines: Vec<String> = Vec::new();
    if let (Some(k), SceneName::Hopf) = (app.hover, app.doc.scene)
        && let Some(b) = app.bases.points().get(k).copied()
    {
        lines.push(format!("the fiber over p = ({:+.3}, {:+.3}, {:+.3})", b.x, b.y, b.z));
    }
    lines.extend(scene.notes.iter().rev().cloned());
    // (shrunk a little to fit, then wrapped, as `versor render` fits them)
    let room = across - pt(24.0);
    // (above the insets where they run along the bottom)
    let bottom = main.top() + main.height() * room_h / layout.rects[0].h.max(1.0);
    let mut up = pt(10.0);
    for note in &lines {
        let (scale, wrapped) = crate::render::labels::fit_note(note, room, text_width);
        let line_font = egui::FontId::proportional(font.size * scale);
        for line in wrapped.iter().rev() {
            let at = halo_text(
                &painter,
                egui::pos2(rect.left() + pt(12.0), bottom - up),
                egui::Align2::LEFT_BOTTOM,
                line,
                &line_font,
                plain,
            );
            drawn.push((Overlaid::Note, line.clone(), at));
            up += pt(20.0) * scale;
        }
    }
    // (measured in the picture's pixels, as the labels are placed)
    let label_px = |t: &str| text_width(t) * ppp;
    // (the card, the views' titles and the notes in the picture's pixels, which the
    // labels keep off: in a short window the rig's lock warning, kept below the
    // picture's top, lay over the main title, the belt trick's "q at |x| = 4.5", at its
    // inset's top edge, over the inset's, and in a small one the rig's roll label on
    // the notes)
    let to_pixels = |p: egui::Pos2| (p - rect.min) * ppp;
    let written = drawn.iter().filter(|(what, ..)| matches!(what, Overlaid::Title | Overlaid::Note));
    let avoid: Vec<[f32; 4]> = card
        .into_iter()
        .chain(written.map(|&(_, _, at)| at))
        .map(|c| {
            let (a, b) = (to_pixels(c.min), to_pixels(c.max));
            [a.x, a.y, b.x, b.y]
        })
        .collect();
    let camera = app.orbit.to_camera();
    let mut memory = app.labels_memory.borrow_mut();
    let line = font.size * 1.15 * ppp;
    for p in crate::render::labels::placed(scene, &camera, layout, label_px, line, avoid.as_slice(), Some(&mut memory))
    {
        let at = halo_text(
            &painter,
            to_points(p.px),
            egui::Align2::CENTER_CENTER,
            &p.label.text,
            &font,
            coloured(p.label.color),
        );
        drawn.push((Overlaid::Label, p.label.text.clone(), at));
    }
    *app.overlay_text.borrow_mut() = drawn;
    // (a still window draws only on change: a label on its way needs the next frame)
    if memory.is_gliding() {
        ui.ctx().request_repaint();
    }
}
