//! `versor scenes`: the scenes, their parameters and the presets, or what one scene,
//! preset, file or folder starts from.

use super::*;

/// `versor scenes NAME|FILE`: what the scene, preset or file `doc` was loaded from
/// (`source`) starts from: its scene, title and every parameter's value, with the
/// parameters' help, and the `[camera]` keys it gives.
#[must_use]
pub fn scene_listing(doc: &crate::scene::SceneDoc, source: &str) -> String {
    let name = doc.scene;
    let source = read_from(source);
    let mut s = if source == name.as_str() {
        format!("{name}\n  {}\n", name.description())
    } else {
        let title = doc.title.as_deref().map(|t| format!(": {t}")).unwrap_or_default();
        format!("{source} (scene {name}{title})\n  {}\n", name.description())
    };
    let mut rows = parameter_rows(doc);
    if let Some(t) = doc.time_s {
        rows.push((format!("time_s = {}", short(t)), "the moment shown: the window opens on it paused".to_owned()));
    }
    // (only the keys the [camera] gives: the rest are the scene's own)
    let camera = doc.camera.as_ref().and_then(|c| toml::Table::try_from(c).ok()).unwrap_or_default();
    for (k, v) in &camera {
        let help = crate::scene::params::CameraSpec::help(k).unwrap_or_default();
        rows.push((format!("camera.{k} = {v}"), help));
    }
    push_aligned(&mut s, &rows);
    s
}

/// `versor scenes SCENE --toml [--set ...]`: a scene file to start from. A preset's
/// is its own file, comments and all (unless `sets` change it); a scene's or a file's
/// names every parameter (a scene's at its default, but those `sets` set) under a
/// comment of what it does, so that each can be edited where it stands, and where it
/// gives no `[camera]`, the scene's own, commented out.
pub(super) fn scene_file(scene: &str, sets: &[String]) -> anyhow::Result<String> {
    use crate::scene::params::{CameraSpec, parameter_help};
    if let Some(p) = crate::scene::params::PRESETS.iter().find(|p| p.name == scene && sets.is_empty()) {
        return Ok(p.text.to_owned());
    }
    let doc = crate::scene::SceneDoc::load_with(scene, sets).map_err(|e| user_error(e.0))?;
    let name = doc.scene;
    // the sets as typed, so that the file says what made it
    let with = sets.iter().map(|s| format!(" --set {}", crate::text::shell_word(s))).collect::<String>();
    let header = match (scene == name.as_str(), sets.is_empty()) {
        (true, true) => format!("{}\n\nEvery parameter at its default; a key left out keeps it.", name.description()),
        (true, false) => format!(
            "{}\n\nEvery parameter at its default but those set by\n  {}\n(a key left out keeps its default).",
            name.description(),
            with.trim_start()
        ),
        (false, _) => format!("from {}{with}", read_from(scene)),
    };
    let file = doc.to_scene_file(&header);
    // (the tables come after the top level's keys, whose strings may hold lines that
    // read as a table or a key: only what follows the first table's header is read
    // for keys; the tables' values are numbers, lists and names, one a line)
    let header_at = |table: &str| file.rfind(&format!("\n[{table}]\n")).map(|i| i + 1);
    let at = [header_at(name.as_str()), header_at("camera")].into_iter().flatten().min().unwrap_or(file.len());
    let mut text = file[..at].to_owned();
    let mut table = String::new();
    for line in file[at..].lines() {
        if let Some(t) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            table = t.to_owned();
        }
        let key = line.split_once(" = ").map(|(k, _)| k);
        match key.and_then(|k| if table == name.as_str() { parameter_help(name, k) } else { None }) {
            Some(help) => text.push_str(&format!("# {help}\n")),
            None if table == "camera" => {
                if let Some(help) = key.and_then(CameraSpec::help) {
                    text.push_str(&format!("# {help}\n"));
                }
            }
            None => {}
        }
        text.push_str(line.trim_end());
        text.push('\n');
    }
    if doc.camera.is_none() {
        let view = &crate::scene::build(&doc, doc.time_s.unwrap_or(0.0)).views[0];
        let d = view.eye_direction.normalize_or_zero();
        // (to a tenth of a degree and a hundredth of a unit, as F12's command says it)
        let rounded = |x: f64, steps_a_unit: f64| short((x * steps_a_unit).round() / steps_a_unit);
        let rows = [
            ("azimuth_deg", rounded(d.y.atan2(d.x).to_degrees(), 10.0)),
            ("elevation_deg", rounded(d.z.clamp(-1.0, 1.0).asin().to_degrees(), 10.0)),
            ("distance", rounded(view.eye_distance, 100.0)),
        ];
        text.push_str(
            "\n# where the main view is seen from: the scene's own, which a key left out keeps\n# [camera]\n",
        );
        let width = rows.iter().map(|(k, v)| k.len() + v.len()).max().unwrap_or(0) + 3;
        for (k, v) in rows {
            let help = CameraSpec::help(k).unwrap_or_default();
            let help = help.trim_start_matches("where the main view is seen from: ");
            text.push_str(&format!("# {:<width$}  # {help}\n", format!("{k} = {v}")));
        }
    }
    Ok(text)
}

/// What `--scene` read, in words: `-` is standard input.
fn read_from(scene: &str) -> &str {
    if scene == "-" { "standard input" } else { scene }
}

/// Each of `doc`'s parameters as `SCENE.KEY = VALUE`, with its help.
fn parameter_rows(doc: &crate::scene::SceneDoc) -> Vec<(String, String)> {
    let name = doc.scene;
    doc.parameters()
        .into_iter()
        .map(|(k, v)| {
            let help = crate::scene::params::parameter_help(name, &k).unwrap_or_default();
            (format!("{name}.{k} = {v}"), help.to_string())
        })
        .collect()
}

/// `rows` of an assignment and its help, one a line, the helps aligned.
fn push_aligned(s: &mut String, rows: &[(String, String)]) {
    let width = rows.iter().map(|(a, _)| a.chars().count()).max().unwrap_or(0);
    for (a, help) in rows {
        s.push_str(&format!("    {a:<width$}  {help}\n"));
    }
}

/// `versor scenes FOLDER`: a lecture's slides in the order the window steps through
/// them, each with its key (1–9 for the first nine), file, scene and title.
///
/// # Errors
/// What [`crate::scene::SceneDoc::slides_in`] refuses, as a [`UserError`].
pub fn slides_listing(dir: &str) -> anyhow::Result<String> {
    let slides = lecture_slides(dir)?;
    let mut s = format!(
        "Slides of {dir} ({}, in file-name order, 2 before 10: `versor view --scene {}` steps through them):\n",
        slides.len(),
        crate::text::shell_word(dir)
    );
    let width = slides.iter().map(|(p, _)| p.chars().count()).max().unwrap_or(0);
    for (k, (path, doc)) in slides.iter().enumerate() {
        let key = if k < 9 { format!("{}", k + 1) } else { String::new() };
        let title = doc.title.clone().unwrap_or_default();
        s.push_str(format!("  {key:>2}  {path:<width$}  {:<14} {title}", doc.scene.as_str()).trim_end());
        s.push('\n');
    }
    Ok(s)
}

/// The text of `versor scenes`.
#[must_use]
pub fn scenes_listing() -> String {
    use crate::scene::{SceneDoc, SceneName, params::PRESETS};
    let mut s = String::from("Scenes (--scene NAME; parameters with --set NAME.KEY=VALUE, defaults shown):\n");
    for name in SceneName::ALL {
        s.push_str(&format!("\n{name}\n  {}\n", name.description()));
        push_aligned(&mut s, &parameter_rows(&SceneDoc::new(name)));
    }
    s.push_str("\nPresets (--scene NAME, or the file in assets/):\n");
    for p in PRESETS {
        let doc = SceneDoc::from_toml(p.text, p.name).expect("shipped presets are valid");
        let title = doc.title.clone().unwrap_or_default();
        s.push_str(&format!("  {:<18} {:<14} {title}   (assets/{}.toml)\n", p.name, doc.scene.as_str(), p.name));
    }
    s.push_str(
        "\nA scene file (--scene FILE.toml) holds `scene = \"NAME\"`, optionally `title`, `description` and\n\
         `time_s` (the moment shown: the window opens on it paused, render draws it unless --time),\n\
         a [NAME] table of the parameters above, and optionally where the main view is seen from:\n\
         [camera] azimuth_deg = …, elevation_deg = …, distance = …, target = [x, y, z] (a key left out\n\
         keeps the scene's own). --set camera.distance=20 and the like change it too. The presets\n\
         are examples: `versor scenes hopf-link --toml > mine.toml` writes one to start from,\n\
         `versor scenes hopf --toml` a scene with every parameter, and --set (as render takes it)\n\
         sets some first: `versor scenes hopf --set hopf.count=1000 --toml`.\n",
    );
    s
}
