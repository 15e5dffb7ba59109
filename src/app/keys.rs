//! Lecture mode: the keys, and the `?` overlay that lists them.

use super::VersorApp;

/// The keys and what they do, as the overlay and README list them.
pub const KEYS: [(&str, &str); 19] = [
    ("1 – 9", "load the presets (or slides) in order"),
    ("Page Down / Up", "the next / previous preset or slide (a presenter's clicker sends these)"),
    ("B or .", "blank the screen to black; any key or a click brings it back"),
    ("F5", "fullscreen (a clicker's start button); Esc leaves it"),
    ("Space", "play / pause"),
    ("← / →", "pause and step a frame (1/30 s) back / on; with Shift, a second"),
    ("Home / End", "the start / the end of the scene's time"),
    ("R", "reset the camera"),
    ("H", "hide / show every panel"),
    ("+ / −", "scale the UI up / down (for a projector); Ctrl+0: back to 1"),
    ("F11", "fullscreen on / off"),
    ("F12", "save the picture as versor-SCENE-N.png (as `versor render` draws it)"),
    ("Ctrl+S", "save the view as a scene file, versor-SCENE-N.toml (a slide to open again)"),
    ("?", "show / hide this list"),
    ("Esc", "close this list, else leave fullscreen"),
    ("drag", "orbit; scroll or pinch: zoom; right- or shift-drag: pan"),
    ("double-click", "reset the camera"),
    ("click on S²", "(hopf) add a fiber there; drag a base point to move it"),
    ("click a fiber", "(hopf) keep it lit; click it again to let it go"),
];

/// Handles the lecture keys (not while a text field has the keyboard). Returns
/// whether a picture should be saved this frame.
pub(super) fn handle(app: &mut VersorApp, ctx: &egui::Context) -> bool {
    if ctx.egui_wants_keyboard_input() {
        return false;
    }
    use egui::Key;
    let digits = [Key::Num1, Key::Num2, Key::Num3, Key::Num4, Key::Num5, Key::Num6, Key::Num7, Key::Num8, Key::Num9];
    let (pressed, text): (Vec<(Key, egui::Modifiers)>, String) = ctx.input(|i| {
        let keys = i
            .events
            .iter()
            .filter_map(|e| match e {
                egui::Event::Key { key, pressed: true, repeat: false, modifiers, .. } => Some((*key, *modifiers)),
                _ => None,
            })
            .collect();
        let text = i
            .events
            .iter()
            .filter_map(|e| match e {
                egui::Event::Text(t) => Some(t.as_str()),
                _ => None,
            })
            .collect();
        (keys, text)
    });
    // ← and → step while held (their repeats count), unless a widget has the
    // keyboard focus (Tab), which egui then moves with them
    let steps: Vec<(i32, bool)> = if ctx.memory(|m| m.focused().is_some()) {
        Vec::new()
    } else {
        ctx.input(|i| {
            i.events
                .iter()
                .filter_map(|e| match e {
                    egui::Event::Key { key: Key::ArrowRight, pressed: true, modifiers, .. } => {
                        Some((1, modifiers.shift))
                    }
                    egui::Event::Key { key: Key::ArrowLeft, pressed: true, modifiers, .. } => {
                        Some((-1, modifiers.shift))
                    }
                    _ => None,
                })
                .collect()
        })
    };
    let mut save = false;
    // (a blanked screen comes back at the first key, which does nothing more, as a
    // presenter's slides do)
    if app.blank && !(pressed.is_empty() && steps.is_empty()) {
        app.blank = false;
        return false;
    }
    let animated = app.scene().animated;
    let period = app.scene().period_secs;
    for (step, shift) in steps.into_iter().filter(|_| animated) {
        let fps = if shift { 1.0 } else { STEP_FPS };
        app.time = stepped_time(app.time, step, fps, period, app.looping);
        app.playing = false;
    }
    for (key, modifiers) in pressed {
        if key == Key::S && modifiers.command {
            app.save_scene_file();
            continue;
        }
        if let Some(k) = digits.iter().position(|d| *d == key) {
            if let Some(s) = app.lecture.get(k).cloned() {
                load_slide(app, &s);
            }
            continue;
        }
        match key {
            Key::PageDown | Key::PageUp => {
                // from the preset shown; from anything else, the first (or the last)
                let at = app.lecture.iter().position(|s| *s == app.source);
                let last = app.lecture.len().saturating_sub(1);
                let next = match (key, at) {
                    (Key::PageDown, Some(k)) => (k + 1).min(last),
                    (Key::PageDown, None) => 0,
                    (_, Some(k)) => k.saturating_sub(1),
                    (_, None) => last,
                };
                if let Some(s) = app.lecture.get(next).filter(|_| at != Some(next)).cloned() {
                    load_slide(app, &s);
                }
            }
            Key::Space => app.playing = !app.playing,
            Key::Home if animated => app.time = 0.0,
            Key::End if animated && period > 0.0 => {
                app.time = period;
                app.playing = false;
            }
            Key::R => app.reset_camera(),
            Key::H => app.panels = !app.panels,
            Key::F11 => {
                let full = ctx.input(|i| i.viewport().fullscreen.unwrap_or(false));
                ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(!full));
            }
            // (a clicker's start button sends F5, and Esc to stop, as for slides)
            Key::F5 => ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(true)),
            Key::F12 => save = true,
            Key::B | Key::Period => app.blank = true,
            Key::Escape if app.help => app.help = false,
            Key::Escape if ctx.input(|i| i.viewport().fullscreen.unwrap_or(false)) => {
                ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(false));
            }
            _ => {}
        }
    }
    // +, − and ? arrive as text on every layout (shifted or not), so read the text
    for c in text.chars() {
        let step = match c {
            '+' | '=' => 1.1,
            '-' | '−' => 1.0 / 1.1,
            '?' => {
                app.help = !app.help;
                continue;
            }
            _ => continue,
        };
        app.ui_scale = super::sane_ui_scale(app.ui_scale * step);
        ctx.set_zoom_factor(app.ui_scale);
    }
    save
}

/// The frames a second that ← and → step by: `versor record`'s and `render --frames`'
/// default rate, so that a moment stepped to is one of their frames.
pub(super) const STEP_FPS: f64 = 30.0;

/// The moment `steps` steps of `1/fps` s from `time_s`, on the grid of those steps
/// (from between two of them, the first step goes to the next one that way), within
/// a scene time of `period_s` (0: no end): wrapped round it when `looping`, else
/// held at its ends; never before 0 or past 1e6 s, the time bar's reach.
pub(super) fn stepped_time(time_s: f64, steps: i32, fps: f64, period_s: f64, looping: bool) -> f64 {
    // (a hair of slack, so that a moment on the grid counts as on it despite rounding)
    let at = time_s * fps;
    let slot = if steps > 0 { (at + 1e-6).floor() } else { (at - 1e-6).ceil() } + f64::from(steps);
    let t = slot / fps;
    match (period_s > 0.0, looping) {
        (true, true) => t.rem_euclid(period_s),
        (true, false) => t.clamp(0.0, period_s),
        (false, _) => t.clamp(0.0, 1e6),
    }
}

/// Loads one of the lecture's scenes; a slide's file that no longer loads (edited
/// since the window opened) keeps the picture shown and says why.
pub(super) fn load_slide(app: &mut VersorApp, source: &str) {
    if let Err(e) = app.load(source) {
        crate::say!("{e}");
        app.status = Some(e);
    }
}

/// The room (points) in which the `?` overlay sets the lecture's scenes beside the
/// keys rather than below them: the keys' grid is about 520 wide, a scene's name 200.
const SIDE_BY_SIDE_WIDTH: f32 = 900.0;

/// The `?` overlay.
pub(super) fn overlay(app: &mut VersorApp, ctx: &egui::Context) {
    let mut open = app.help;
    // as large as the list, but within the window, scrolling what does not fit (at
    // UI scale 3 the list was twice the window's height, its title bar and first
    // keys off the top); the room left for the title bar and the frame
    let room = (ctx.content_rect().size() * 0.9 - egui::vec2(16.0, 48.0)).max(egui::vec2(64.0, 64.0));
    egui::Window::new("Keys")
        .open(&mut open)
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::vec2(0.0, 0.0))
        .show(ctx, |ui| {
            // (a window starts small and grows to what its content asks: a scroll
            // area asks for all of the room when its content is larger)
            egui::ScrollArea::both()
                .max_width(room.x)
                .max_height(room.y)
                .min_scrolled_width(room.x)
                .min_scrolled_height(room.y)
                .show(ui, |ui| keys_grid(ui, &app.lecture, room.x >= SIDE_BY_SIDE_WIDTH));
        });
    app.help = open && app.help;
}

/// The keys, a row each, and beside them (below, in a narrow window) the lecture's
/// scenes that 1–9 and Page Down/Up step through, numbered.
fn keys_grid(ui: &mut egui::Ui, lecture: &[String], side_by_side: bool) {
    let keys = |ui: &mut egui::Ui| {
        egui::Grid::new("keys").num_columns(2).striped(true).show(ui, |ui| {
            for (k, what) in KEYS {
                ui.strong(k);
                ui.label(what);
                ui.end_row();
            }
        });
    };
    let scenes = |ui: &mut egui::Ui| {
        egui::Grid::new("lecture").num_columns(2).striped(true).show(ui, |ui| {
            for (n, s) in lecture.iter().enumerate() {
                ui.label(if n < 9 { format!("{}", n + 1) } else { String::new() });
                ui.label(super::slide_name(s));
                ui.end_row();
            }
        });
    };
    if side_by_side {
        ui.horizontal_top(|ui| {
            keys(ui);
            ui.separator();
            ui.vertical(scenes);
        });
    } else {
        keys(ui);
        ui.separator();
        scenes(ui);
    }
}
