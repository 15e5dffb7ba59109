//! Rerun output: what the sink logs, checked through the SDK's memory sink, and
//! `.rrd` files written by `versor record` read back.

mod common;
use common::versor;

use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;
use versor::rerun_sink::{self, Timing};
use versor::scene::SceneDoc;

/// Entity path → (archetypes seen, static?, timelines seen).
type Summary = BTreeMap<String, (BTreeSet<String>, bool, BTreeSet<String>)>;

fn summarize(msgs: &[rerun::log::LogMsg]) -> (Summary, bool) {
    let mut out = Summary::new();
    let mut blueprint = false;
    for msg in msgs {
        match msg {
            rerun::log::LogMsg::ArrowMsg(store, arrow) => {
                if store.kind() == rerun::StoreKind::Blueprint {
                    blueprint = true;
                    continue;
                }
                let chunk = rerun::log::Chunk::from_arrow_msg(arrow).expect("chunk");
                let e = out.entry(chunk.entity_path().to_string()).or_default();
                for d in chunk.component_descriptors() {
                    if let Some(a) = d.archetype {
                        e.0.insert(a.short_name().to_owned());
                    }
                }
                e.1 |= chunk.is_static();
                for t in chunk.timelines().keys() {
                    e.2.insert(t.to_string());
                }
            }
            rerun::log::LogMsg::BlueprintActivationCommand(_) => blueprint = true,
            _ => {}
        }
    }
    (out, blueprint)
}

fn record_memory(doc: &SceneDoc, timing: Timing) -> (Summary, bool, rerun_sink::RecordStats) {
    let (rec, storage) = rerun::RecordingStreamBuilder::new("versor-test").memory().unwrap();
    let stats = rerun_sink::record(&rec, doc, timing).unwrap();
    rec.flush_blocking().unwrap();
    let (s, bp) = summarize(&storage.take());
    (s, bp, stats)
}

fn has(s: &Summary, path: &str, archetype: &str) -> bool {
    s.get(path).is_some_and(|e| e.0.contains(archetype))
}

#[test]
fn still_hopf_scene_is_static_with_fibers_as_line_strips() {
    let mut doc = SceneDoc::load("hopf").unwrap();
    doc.set("hopf.pattern=random").unwrap();
    doc.set("hopf.count=50").unwrap();
    let (s, blueprint, stats) = record_memory(&doc, Timing { duration_secs: 4.0, fps: 30.0 });
    assert!(blueprint, "a blueprint is sent");
    assert_eq!(stats.frames, 1, "a still scene is one frame");
    assert_eq!(stats.strips, 50 + 11, "one strip per fiber, and the 11 circles of the S² wire frame");
    assert!(has(&s, "/world/fibers/circles", "LineStrips3D"), "{s:#?}");
    assert!(s["/world/fibers/circles"].1, "static");
    assert!(has(&s, "/s2/base_points", "Points3D"));
    assert!(has(&s, "/description", "TextDocument"));
    assert!(has(&s, "/world", "ViewCoordinates"));
    assert!(has(&s, "/s2", "ViewCoordinates"));
}

#[test]
fn a_translucent_sphere_is_a_see_through_ellipsoid_not_an_opaque_point() {
    // Rerun draws points opaque: the exponential map's ball would hide its path
    let doc = SceneDoc::load("exp-map").unwrap();
    let (s, _, _) = record_memory(&doc, Timing { duration_secs: 0.2, fps: 10.0 });
    assert!(has(&s, "/world/ball/shell", "Ellipsoids3D"), "{:?}", s.get("/world/ball/shell"));
    assert!(!has(&s, "/world/ball/shell", "Points3D"));
    assert!(has(&s, "/world/now/point", "Points3D") && has(&s, "/world/path", "LineStrips3D"));
}

#[test]
fn animated_scenes_use_the_time_and_frame_timelines() {
    let mut doc = SceneDoc::load("hopf").unwrap();
    doc.set("hopf.spin_deg_per_s=30").unwrap();
    let (s, _, stats) = record_memory(&doc, Timing { duration_secs: 1.0, fps: 10.0 });
    assert_eq!(stats.frames, 11);
    let fibers = &s["/world/fibers/circles"];
    assert!(!fibers.1 && fibers.2.contains("time") && fibers.2.contains("frame"), "{fibers:?}");
    // the S² wire frame does not move: static
    assert!(s["/s2/sphere"].1);

    let doc = SceneDoc::load("gimbal-lock-ypr").unwrap();
    let (s, _, _) = record_memory(&doc, Timing { duration_secs: 0.5, fps: 10.0 });
    for plot in ["/plots/euler/yaw_deg", "/plots/euler/pitch_deg", "/plots/lock/distance_deg"] {
        assert!(has(&s, plot, "Scalars"), "{plot}: {:?}", s.keys().collect::<Vec<_>>());
    }
    assert!(has(&s, "/world/body/mesh", "Mesh3D"));
    assert!(has(&s, "/world/body/axes", "Arrows3D"));
    assert!(has(&s, "/s3/fiber", "LineStrips3D"));
    assert!(has(&s, "/s2/pointing", "Points3D"));
}

#[test]
fn notes_are_logged_where_the_scene_writes_them() {
    let (s, _, _) = record_memory(&SceneDoc::load("belt-trick").unwrap(), Timing { duration_secs: 0.5, fps: 10.0 });
    assert!(has(&s, "/notes", "TextDocument"), "{:?}", s.keys().collect::<Vec<_>>());
    let (s, _, _) = record_memory(&SceneDoc::load("nested-tori").unwrap(), Timing { duration_secs: 0.5, fps: 10.0 });
    assert!(!s.contains_key("/notes"));
    // the lock preset's note comes at the lock and goes after it, as in the window
    let doc = SceneDoc::load("gimbal-lock-ypr").unwrap();
    let recorded = chunks(&doc, Timing { duration_secs: 8.0, fps: 10.0 }, rerun::StoreKind::Recording);
    let mut texts: Vec<(i64, String)> = Vec::new();
    for chunk in &recorded["/notes"] {
        let frames = chunk.timelines()[&rerun::TimelineName::from("frame")].times_raw().to_vec();
        let field = rerun::TextDocument::descriptor_text().component;
        for (f, t) in frames.into_iter().zip(chunk.iter_component::<rerun::components::Text>(field)) {
            texts.push((f, t.iter().map(|t| t.as_str().to_owned()).collect()));
        }
    }
    texts.sort();
    // empty from the first frame (a view with nothing logged yet says "(empty)")
    assert_eq!(texts.first(), Some(&(0, String::new())));
    let at_lock = texts.iter().position(|(_, t)| t.contains("gimbal lock")).expect("a note at the lock");
    let scene_at = |f: i64| versor::scene::build(&doc, f as f64 / 10.0).notes.join("\n");
    assert_eq!(texts[at_lock].1, scene_at(texts[at_lock].0));
    let after = texts[at_lock..].iter().find(|(_, t)| t.is_empty()).expect("the note ends");
    assert!(scene_at(after.0).is_empty() && !scene_at(after.0 - 1).is_empty(), "{after:?}");
    // the scenes that keep a place for notes are those that write some, at some time of
    // a preset or of their defaults
    for name in versor::scene::SceneName::ALL {
        let docs = std::iter::once(SceneDoc::new(name))
            .chain(versor::scene::params::PRESETS.iter().map(|p| SceneDoc::load(p.name).unwrap()))
            .filter(|d| d.scene == name);
        let writes = docs
            .into_iter()
            .any(|d| (0..400).any(|k| !versor::scene::build(&d, f64::from(k) * 0.025).notes.is_empty()));
        assert_eq!(name.has_notes(), writes, "{name}");
    }
    // a still rig has a place for notes only where it has some: at lock
    use rerun::external::re_sdk_types::blueprint::archetypes::ViewBlueprint;
    for (angles, notes) in [("[30, 25, 15]", false), ("[10, 90, 0]", true)] {
        let mut doc = SceneDoc::new(versor::scene::SceneName::Gimbal);
        doc.set(&format!("gimbal.angles_deg={angles}")).unwrap();
        let timing = Timing { duration_secs: 1.0, fps: 10.0 };
        let bp = chunks(&doc, timing, rerun::StoreKind::Blueprint);
        let names: Vec<String> = bp
            .keys()
            .filter_map(|p| one::<rerun::components::Name>(&bp, p, ViewBlueprint::descriptor_display_name()))
            .map(|n| n.to_string())
            .collect();
        assert_eq!(names.iter().any(|n| n == "Notes"), notes, "{angles}: {names:?}");
        assert_eq!(chunks(&doc, timing, rerun::StoreKind::Recording).contains_key("/notes"), notes, "{angles}");
    }
}

#[test]
fn every_scene_records() {
    for name in versor::scene::SceneName::ALL.map(versor::scene::SceneName::as_str) {
        let doc = SceneDoc::load(name).unwrap();
        let (s, bp, stats) = record_memory(&doc, Timing { duration_secs: 0.2, fps: 10.0 });
        assert!(bp && stats.frames >= 1 && s.len() > 3, "{name}");
    }
}

#[test]
fn values_that_share_a_plot_share_a_scale() {
    // a recording plots `group/name` values one plot a group: a value a hundred times
    // smaller than the others there would be a flat line along its axis
    let docs = versor::scene::SceneName::ALL
        .into_iter()
        .map(SceneDoc::new)
        .chain(versor::scene::params::PRESETS.iter().map(|p| SceneDoc::load(p.name).unwrap()));
    for doc in docs {
        let mut largest: BTreeMap<String, f64> = BTreeMap::new();
        for k in 0..200 {
            for s in versor::scene::build(&doc, f64::from(k) * 0.1).scalars {
                let m = largest.entry(s.name).or_default();
                *m = m.max(s.value.abs());
            }
        }
        let group = |name: &str| name.split('/').next().unwrap_or_default().to_owned();
        for (name, m) in &largest {
            let most = largest.iter().filter(|(n, _)| group(n) == group(name)).map(|(_, v)| *v).fold(0.0, f64::max);
            assert!(*m >= most / 50.0, "{}: {name} reaches {m}, its plot {most}", doc.scene);
        }
    }
}

#[test]
fn a_rig_angles_plot_line_takes_its_rings_colour_and_its_name() {
    // (Tait–Bryan sequences, whose rings at t = 0 are far from lock and not yet warmed
    // towards its orange; a plot line keeps the ring's own colour)
    for sequence in ["ZYX", "zyx", "XZY"] {
        let mut doc = SceneDoc::load("gimbal-lock-ypr").unwrap();
        doc.set(&format!("gimbal.sequence=\"{sequence}\"")).unwrap();
        let recorded = chunks(&doc, Timing { duration_secs: 0.1, fps: 10.0 }, rerun::StoreKind::Recording);
        // name → colour of each plotted line
        let mut lines: BTreeMap<String, [u8; 4]> = BTreeMap::new();
        for chunk in recorded.iter().filter(|(p, _)| p.starts_with("/plots/euler/")).flat_map(|(_, c)| c) {
            let names = rerun::SeriesLines::descriptor_names().component;
            let colors = rerun::SeriesLines::descriptor_colors().component;
            for (n, c) in chunk
                .iter_component::<rerun::components::Name>(names)
                .zip(chunk.iter_component::<rerun::components::Color>(colors))
            {
                lines.insert(n[0].as_str().to_owned(), c[0].0.to_array());
            }
        }
        // the rig labels each ring with its angle's name, in the ring's colour
        let scene = versor::scene::build(&doc, 0.0);
        let Some(versor::scene::Content::Labels(labels)) = scene.layer("world", "labels").map(|l| &l.content) else {
            panic!("the rig's labels")
        };
        assert_eq!(lines.len(), 3, "{sequence}: {lines:?}");
        for (name, rgba) in &lines {
            let angle = name.trim_end_matches(" (°)");
            let label = labels.iter().find(|l| l.text.starts_with(&format!("{angle} "))).unwrap();
            assert_eq!(*rgba, label.color.0, "{sequence}: {name} against its ring's label {:?}", label.text);
        }
    }
}

/// The chunks of a recording of `doc` over `timing`, in the `kind` store (the recording
/// or its blueprint), by entity path.
fn chunks(doc: &SceneDoc, timing: Timing, kind: rerun::StoreKind) -> BTreeMap<String, Vec<rerun::log::Chunk>> {
    let (rec, storage) = rerun::RecordingStreamBuilder::new("versor-test").memory().unwrap();
    rerun_sink::record(&rec, doc, timing).unwrap();
    let mut out: BTreeMap<String, Vec<rerun::log::Chunk>> = BTreeMap::new();
    for msg in storage.take() {
        if let rerun::log::LogMsg::ArrowMsg(store, arrow) = msg
            && store.kind() == kind
        {
            let chunk = rerun::log::Chunk::from_arrow_msg(&arrow).expect("chunk");
            out.entry(chunk.entity_path().to_string()).or_default().push(chunk);
        }
    }
    out
}

/// The one value of component `C` (at `field`) logged at `path`.
fn one<C: rerun::Component + Clone>(
    chunks: &BTreeMap<String, Vec<rerun::log::Chunk>>,
    path: &str,
    field: rerun::ComponentDescriptor,
) -> Option<C> {
    chunks.get(path)?.iter().flat_map(|c| c.iter_component::<C>(field.component).flat_map(|v| v.to_vec())).next()
}

#[test]
fn the_recording_opens_on_versors_views_playing() {
    use rerun::blueprint::components::{BackgroundKind, ContainerKind, LoopMode, PanelState, PlayState, ViewClass};
    use rerun::components::Visible;
    use rerun::external::re_sdk_types::blueprint::archetypes::{
        Background, ContainerBlueprint, EyeControls3D, LineGrid3D, PanelBlueprint, TimePanelBlueprint, ViewBlueprint,
    };
    for (name, animated) in [("gimbal-lock-ypr", true), ("nested-tori", false)] {
        let doc = SceneDoc::load(name).unwrap();
        let scene = versor::scene::build(&doc, 0.0);
        assert_eq!(scene.animated, animated, "{name}");
        let bp = chunks(&doc, Timing { duration_secs: 0.2, fps: 10.0 }, rerun::StoreKind::Blueprint);
        let views: Vec<&String> =
            bp.keys().filter(|p| p.starts_with("/view/") && p.matches('/').count() == 2).collect();
        let class =
            |p: &str| one::<ViewClass>(&bp, p, ViewBlueprint::descriptor_class_identifier()).unwrap().to_string();
        // every 3D view of the scene, each with an eye where versor's camera looks from
        let spatial: Vec<&&String> = views.iter().filter(|p| class(p) == "3D").collect();
        assert_eq!(spatial.len(), scene.views.len(), "{name}: {views:?}");
        let mut seen = Vec::new();
        for p in spatial {
            // versor's plain background and no ground grid of Rerun's own
            let grid = one::<Visible>(&bp, &format!("{p}/LineGrid3D"), LineGrid3D::descriptor_visible());
            let sky = one::<BackgroundKind>(&bp, &format!("{p}/Background"), Background::descriptor_kind());
            assert_eq!((grid, sky), (Some(Visible::from(false)), Some(BackgroundKind::SolidColor)), "{name}: {p}");
            let eye = format!("{p}/EyeControls3D");
            let at = one::<rerun::components::Position3D>(&bp, &eye, EyeControls3D::descriptor_position())
                .unwrap_or_else(|| panic!("{name}: {eye} has no eye"));
            let target =
                one::<rerun::components::Position3D>(&bp, &eye, EyeControls3D::descriptor_look_target()).unwrap();
            let (at, target) = (glam::Vec3::from(at.0).as_dvec3(), glam::Vec3::from(target.0).as_dvec3());
            let v = scene
                .views
                .iter()
                .find(|v| {
                    (v.target - target).length() < 1e-5
                        && (at - target).normalize().dot(v.eye_direction.normalize()) > 1.0 - 1e-6
                })
                .unwrap_or_else(|| panic!("{name}: {p} looks from {at} at {target}, from no view's side"));
            // nearer than versor's camera: Rerun's field of view is the wider
            let d = (at - target).length();
            assert!(
                d < v.eye_distance && d > 0.4 * v.eye_distance,
                "{name} {}: {d} against {}",
                v.name,
                v.eye_distance
            );
            seen.push(v.name);
        }
        seen.sort_unstable();
        seen.dedup();
        assert_eq!(seen.len(), scene.views.len(), "{name}: one eye a view");
        // a plot a group of values while the scene moves; a still one writes its values out
        let plots = views.iter().filter(|p| class(p) == "TimeSeries").count();
        assert_eq!(plots > 0, animated, "{name}: {plots} plots");
        // the description, and the notes where the scene writes some, side by side in sight
        let texts = views.iter().filter(|p| class(p) == "TextDocument").count();
        assert_eq!(texts, 1 + usize::from(scene.name.has_notes()), "{name}");
        let kind = |p: &str| one::<ContainerKind>(&bp, p, ContainerBlueprint::descriptor_container_kind());
        let tabs = bp.keys().filter(|p| p.starts_with("/container/") && kind(p) == Some(ContainerKind::Tabs)).count();
        assert_eq!(tabs, 0, "{name}: no tabs to hide a view behind");
        // the views have the screen, and an animation plays on and on
        for panel in ["/blueprint_panel", "/selection_panel"] {
            let state = one::<PanelState>(&bp, panel, PanelBlueprint::descriptor_state());
            assert_eq!(state, Some(PanelState::Collapsed), "{name}: {panel}");
        }
        let play = one::<PlayState>(&bp, "/time_panel", TimePanelBlueprint::descriptor_play_state());
        let looping = one::<LoopMode>(&bp, "/time_panel", TimePanelBlueprint::descriptor_loop_mode());
        if animated {
            assert_eq!((play, looping), (Some(PlayState::Playing), Some(LoopMode::All)), "{name}");
        } else {
            assert_eq!(play, Some(PlayState::Paused), "{name}");
        }
    }
}

fn read_rrd(path: &std::path::Path) -> (Summary, bool) {
    let f = std::io::BufReader::new(std::fs::File::open(path).unwrap());
    let msgs: Vec<_> = rerun::external::re_log_encoding::rrd::DecoderApp::decode_eager(f)
        .expect("an rrd file")
        .map(|m| m.expect("a message"))
        .collect();
    summarize(&msgs)
}

/// The application ids of an .rrd file's stores (its recording's and its blueprint's).
fn application_ids(path: &std::path::Path) -> BTreeSet<String> {
    let f = std::io::BufReader::new(std::fs::File::open(path).unwrap());
    rerun::external::re_log_encoding::rrd::DecoderApp::decode_eager(f)
        .unwrap()
        .map(|m| m.unwrap().store_id().application_id().to_string())
        .collect()
}

#[test]
fn record_writes_a_complete_rrd_that_reads_back() {
    let dir = common::scratch_dir("record");
    let out = dir.join("spin.rrd");
    let o = versor(&[
        "record",
        "--scene",
        "hopf",
        "--set",
        "hopf.pattern=random",
        "--set",
        "hopf.count=20",
        "--set",
        "hopf.spin_deg_per_s=30",
        "-o",
        out.to_str().unwrap(),
        "--duration",
        "0.5",
        "--fps",
        "10",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (s, blueprint) = read_rrd(&out);
    assert!(blueprint);
    // of an application of its own, whose layout Rerun keeps apart from other scenes'
    assert_eq!(application_ids(&out), BTreeSet::from(["versor-hopf".to_owned()]));
    assert!(s["/world/fibers/circles"].2.contains("time"));
    assert!(has(&s, "/world/fibers/circles", "LineStrips3D"));
    // nothing but the file is left behind
    let names: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(names.len(), 1, "{names:?}");
    // a still scene is one frame whatever the duration, and says so; and how to open
    // the file, quoted for the shell where its name needs it
    let still = dir.join("a still.rrd");
    let o = versor(&["record", "--scene", "nested-tori", "--duration", "3", "-o", still.to_str().unwrap()]);
    let said = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success() && said.contains(": scene hopf, 1 frame (a still scene),"), "{said}");
    assert!(said.trim_end().ends_with(&format!("open it with `rerun '{}'`", still.display())), "{said}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_recording_streamed_to_standard_output_is_the_file_s() {
    // `versor record ... -o - | rerun -`: the same recording as `-o FILE.rrd` writes
    let dir = common::scratch_dir("record-stdout");
    let (from_file, from_stdout) = (dir.join("file.rrd"), dir.join("stdout.rrd"));
    let args = ["record", "--scene", "gimbal-lock-ypr", "--duration", "0.5", "-o"];
    let file = versor(&[&args[..], &[from_file.to_str().unwrap()]].concat());
    assert!(file.status.success(), "{}", String::from_utf8_lossy(&file.stderr));
    let piped = versor(&[&args[..], &["-"]].concat());
    let said = String::from_utf8_lossy(&piped.stderr);
    assert!(piped.status.success(), "{said}");
    assert_eq!(said.trim(), "wrote 16 frames of gimbal to standard output");
    std::fs::write(&from_stdout, &piped.stdout).unwrap();
    let (streamed, blueprint) = read_rrd(&from_stdout);
    assert!(blueprint && has(&streamed, "/world/rig/rings", "LineStrips3D"));
    assert_eq!((streamed, blueprint), read_rrd(&from_file));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn ctrl_c_stops_a_recording_and_leaves_nothing() {
    let dir = common::scratch_dir("record-int");
    let out = dir.join("long.rrd");
    let child = Command::new(env!("CARGO_BIN_EXE_versor"))
        .args(["record", "--scene", "hopf", "--set", "hopf.pattern=random", "--set", "hopf.count=5000"])
        .args(["--set", "hopf.spin_deg_per_s=30", "--duration", "60", "-o"])
        .arg(&out)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // once the temporary file is being written, Ctrl-C
    let started = std::time::Instant::now();
    while std::fs::read_dir(&dir).unwrap().count() == 0 && started.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    std::thread::sleep(std::time::Duration::from_millis(300));
    let killed = Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(killed.success());
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(130), "{err}");
    assert!(err.contains("interrupted"), "{err}");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0, "the temporary file is removed");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_scene_file_read_from_a_pipe_records_as_the_file_does() {
    // `--scene <(…)` and `--scene /dev/stdin`: a pipe, not a file on disk
    let dir = common::scratch_dir("record-pipe");
    let (from_file, from_pipe) = (dir.join("file.rrd"), dir.join("pipe.rrd"));
    let file = versor(&[
        "record",
        "--scene",
        "assets/belt-trick.toml",
        "--duration",
        "0.5",
        "-o",
        from_file.to_str().unwrap(),
    ]);
    assert!(file.status.success(), "{}", String::from_utf8_lossy(&file.stderr));
    // (`-` is standard input too, as `-o -` is standard output)
    for stdin in ["/dev/stdin", "-"] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_versor"))
            .args(["record", "--scene", stdin, "--duration", "0.5", "-o", from_pipe.to_str().unwrap()])
            .stdin(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        {
            use std::io::Write;
            let text = std::fs::read("assets/belt-trick.toml").unwrap();
            child.stdin.take().unwrap().write_all(&text).unwrap();
        }
        let pipe = child.wait_with_output().unwrap();
        assert!(pipe.status.success(), "{stdin}: {}", String::from_utf8_lossy(&pipe.stderr));
        assert_eq!(read_rrd(&from_pipe), read_rrd(&from_file), "{stdin}");
    }
    // a bad one is named as standard input, at its line and column
    let mut child = Command::new(env!("CARGO_BIN_EXE_versor"))
        .args(["record", "--scene", "-", "-o", from_pipe.to_str().unwrap()])
        .stdin(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    {
        use std::io::Write;
        child.stdin.take().unwrap().write_all(b"scene = \"hopf\"\n[hopf]\ncount = -7\n").unwrap();
    }
    let bad = child.wait_with_output().unwrap();
    let said = String::from_utf8_lossy(&bad.stderr);
    assert!(bad.status.code() == Some(2) && said.starts_with("error: stdin:3:9: "), "{said}");
    // and it is known as what cannot be read again (the window then names its scene)
    assert!(SceneDoc::reads_once("/dev/null") && SceneDoc::reads_once("-"));
    for again in ["hopf", "belt-trick", "assets/belt-trick.toml", "assets", "no/such/file.toml"] {
        assert!(!SceneDoc::reads_once(again), "{again}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn record_refuses_bad_input_without_leaving_a_file() {
    let dir = common::scratch_dir("record-bad");
    let out = dir.join("x.rrd");
    let o = out.to_str().unwrap();
    let txt = dir.join("x.txt");
    // a scene file saved as UTF-16 (Windows PowerShell's `>`)
    let utf16 = dir.join("utf16.toml");
    let bytes = [0xff, 0xfe].into_iter().chain("scene = \"hopf\"\n".encode_utf16().flat_map(u16::to_le_bytes));
    std::fs::write(&utf16, bytes.collect::<Vec<u8>>()).unwrap();
    let utf16 = utf16.to_str().unwrap();
    // a picture, and a JSON file, given as scene files
    let png = dir.join("picture.png");
    std::fs::write(&png, b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR").unwrap();
    let png = png.to_str().unwrap();
    let json = dir.join("scene.json");
    std::fs::write(&json, "{\"scene\": \"hopf\"}\n").unwrap();
    let json = json.to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (&["record", "--scene", "torus", "-o", o], "unknown scene \"torus\""),
        (&["record", "--scene", png, "-o", o], "picture.png: not UTF-8 text, so not a scene file (TOML text)"),
        (
            &["record", "--scene", json, "-o", o],
            "scene.json:1:1: invalid key-value pair, expected key (a scene file is TOML, not JSON)",
        ),
        (
            &["record", "--scene", utf16, "-o", o],
            "utf16.toml: UTF-16 text, not UTF-8 (as Windows PowerShell's `>` writes it)",
        ),
        (&["record", "--scene", "lectures/torus.toml", "-o", o], "lectures/torus.toml: no such scene file"),
        (&["record", "--scene", "Torus.TOML", "-o", o], "Torus.TOML: no such scene file"),
        // what reads as a file but holds no scene: nothing, or a stream without end
        (
            &["record", "--scene", "/dev/null", "-o", o],
            "/dev/null:1:1: missing field `scene` (a scene file names its scene first, as `scene = \"hopf\"`",
        ),
        (&["record", "--scene", "/dev/zero", "-o", o], "/dev/zero: over 64 MiB: not a scene file"),
        (
            &["record", "--scene", "slides/belt-trick.toml", "-o", o],
            "the preset belt-trick is built in: --scene belt-trick",
        ),
        (&["record", "--scene", "hopf", "--set", "hopf.cont=3", "-o", o], "unknown key \"cont\""),
        (&["record", "--scene", "hopf", "--set", "hopf.count=abc", "-o", o], "hopf.count=abc"),
        (
            &["record", "--scene", "hopf", "--set", "hopf.count=999999", "--set", "hopf.pattern=random", "-o", o],
            "200000",
        ),
        (&["record", "--scene", "gimbal", "--fps", "0", "-o", o], "--fps 0"),
        (&["record", "--scene", "gimbal", "--duration", "-1", "-o", o], "--duration -1"),
        (&["record", "--scene", "gimbal", "--duration", "nan", "-o", o], "--duration NaN"),
        (&["record", "--scene", "hopf", "-o", "/no/such/folder/x.rrd"], "does not exist"),
        (&["record", "--scene", "hopf", "-o", txt.to_str().unwrap()], "OUT.rrd"),
        (&["record", "--scene", "hopf", "--serve", "--port", "0"], "--port 0"),
        (
            &[
                "record",
                "--scene",
                "hopf",
                "--set",
                "hopf.pattern=random",
                "--set",
                "hopf.count=200000",
                "--set",
                "hopf.spin_deg_per_s=30",
                "--duration",
                "60",
                "-o",
                o,
            ],
            "above the bound of 1000000000",
        ),
        (&["record", "--scene", "hopf", "--serve", "--bind", "localhost:1"], "not an IP address"),
    ];
    for (args, needle) in cases {
        let r = versor(args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!err.contains("panicked"));
        assert!(!out.exists());
    }
    // a port already taken: said at once, before anything is recorded
    let taken = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let port = taken.local_addr().unwrap().port().to_string();
    let r = versor(&["record", "--scene", "gimbal", "--serve", "--port", &port]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert!(err.contains(&format!("--serve on 127.0.0.1:{port}: cannot listen there")), "{err}");
    drop(taken);
    // a viewer window needs a display: one line, not the viewer's own failure
    let r = Command::new(env!("CARGO_BIN_EXE_versor"))
        .args(["record", "--scene", "gimbal", "--spawn"])
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("WAYLAND_SOCKET")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert!(err.starts_with("error: --spawn: ") && err.lines().count() == 1, "{err}");
    let bad_file = dir.join("bad.toml");
    std::fs::write(&bad_file, "scene = \"hopf\"\n[hopf]\ncount = 5\nwat = 2\n").unwrap();
    let r = versor(&["record", "--scene", bad_file.to_str().unwrap(), "-o", o]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2));
    assert!(err.contains("bad.toml:4:1:"), "{err}");
    // (the four scene files, and nothing written)
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 4);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn scenes_lists_names_parameters_and_presets() {
    let o = versor(&["scenes"]);
    let text = String::from_utf8(o.stdout).unwrap();
    for needle in [
        "hopf",
        "s3-grid",
        "gimbal",
        "double-cover",
        "exp-map",
        "subgroups",
        "gyro",
        "hopf.count = 64",
        "belt-trick",
        "assets/hopf-link.toml",
    ] {
        assert!(text.contains(needle), "{needle} missing from:\n{text}");
    }
}

#[test]
fn a_folder_of_slides_records_to_a_recording_each_as_each_file_records() {
    let dir = common::scratch_dir("record-slides");
    let slides = common::two_slides(&dir);
    let out = dir.join("out");
    let flags = ["--duration", "0.5", "--fps", "10"];
    let record = |scene: &std::path::Path, to: &std::path::Path| {
        versor(&[&["record", "--scene", scene.to_str().unwrap()], &flags[..], &["-o", to.to_str().unwrap()]].concat())
    };
    let o = record(&slides, &out);
    let said = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{said}");
    assert!(said.trim().starts_with(&format!("wrote 2 slides to {}, a recording each", out.display())), "{said}");
    assert_eq!(common::file_names(&out), ["01-link.rrd", "02-lock.rrd"]);
    // each what `record --scene FILE` writes with the same flags (its entities, their
    // archetypes and timelines), and named after its file for the viewer's list
    for name in ["01-link", "02-lock"] {
        let one = dir.join(format!("{name}.rrd"));
        assert!(record(&slides.join(format!("{name}.toml")), &one).status.success());
        let slide = out.join(format!("{name}.rrd"));
        assert_eq!(read_rrd(&slide), read_rrd(&one), "{name}");
        let f = std::io::BufReader::new(std::fs::File::open(&slide).unwrap());
        let named = rerun::external::re_log_encoding::rrd::DecoderApp::decode_eager(f).unwrap().any(|m| match m {
            Ok(rerun::log::LogMsg::ArrowMsg(_, arrow)) => {
                let chunk = rerun::log::Chunk::from_arrow_msg(&arrow).unwrap();
                // (the arrow batch's own Debug writes its strings out)
                chunk.entity_path().to_string().contains("properties")
                    && format!("{:?}", arrow.batch).contains(&format!("\"{name}\""))
            }
            _ => false,
        });
        assert!(named, "{name}: the recording's name");
        // and its application: a layout of its own when the slides are opened together
        assert_eq!(application_ids(&slide), BTreeSet::from([format!("versor-{name}")]));
    }
    // the moving slide records time; the still one a frame
    assert!(read_rrd(&out.join("02-lock.rrd")).0.values().any(|e| e.2.contains("time")));
    // refused, one line each, nothing written: another sink, a --set, a folder in use,
    // a slide that does not load
    let s = slides.to_str().unwrap();
    let fresh = dir.join("fresh");
    let f = fresh.to_str().unwrap();
    let rrd = dir.join("x.rrd");
    let bad = slides.join("03-bad.toml");
    let cases: &[(&[&str], String)] = &[
        (&["record", "--scene", s, "-o", rrd.to_str().unwrap()], format!("-o {}: a folder of slides", rrd.display())),
        (&["record", "--scene", s, "--serve"], "--serve: a folder of slides is recorded to a folder".into()),
        (&["record", "--scene", s, "-o", "-"], "-o -: a folder of slides".into()),
        (&["record", "--scene", s, "--set", "hopf.count=3", "-o", f], "--set hopf.count=3: with a folder".into()),
        (
            &["record", "--scene", s, "-o", out.to_str().unwrap()],
            "the folder exists and is not empty (files are written only into a new or empty folder)".into(),
        ),
        (&["record", "--scene", s, "--fps", "0", "-o", f], "error: --fps 0".into()),
        (&["record", "--scene", s, "-o", f], format!("{}:3:1: unknown field `cont`", bad.display())),
    ];
    for (i, (args, says)) in cases.iter().enumerate() {
        if i == cases.len() - 1 {
            std::fs::write(&bad, "scene = \"hopf\"\n[hopf]\ncont = 3\n").unwrap();
        }
        let o = versor(args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            o.status.code() == Some(2) && err.lines().count() == 1 && err.contains(says.as_str()),
            "{args:?}: {err}"
        );
        assert!(!fresh.exists() && !rrd.exists(), "{args:?}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
