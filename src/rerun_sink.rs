//! Scene → Rerun: turns [`Scene`] frames into Rerun archetypes on a recording
//! stream, with a blueprint that lays out the views.
//!
//! Entity paths are `{view}/{layer path}` (`world/fibers/circles`, `s2/base_points`),
//! plots are under `plots/…`, the description is `description`. Static layers are
//! logged once as static; animated ones on the `time` timeline (seconds) and the
//! `frame` sequence.

use crate::scene::{self, Color, Content, Layer, Point, Scene, SceneDoc};
use rerun::RecordingStream;
use rerun::blueprint::components::{BackgroundKind, Eye3DKind, LoopMode, PanelState, PlayState};
use rerun::blueprint::{
    Blueprint, BlueprintActivation, BlueprintPanel, ContainerLike, Horizontal, SelectionPanel, Spatial3DView,
    TextDocumentView, TimePanel, TimeSeriesView, Vertical,
};
use rerun::external::re_sdk_types::blueprint::archetypes::{Background, EyeControls3D, LineGrid3D};

/// The background of every 3D view: the mean of versor's dark main-view gradient (sRGB).
const SLATE: [u8; 3] = [52, 55, 63];

/// Rerun's eye stands this much nearer than versor's camera: Rerun sees 55° from top
/// to bottom where versor sees 35°, so at tan(17.5°) / tan(27.5°) of the distance a
/// view shows what versor's picture does.
const EYE_DISTANCE_SCALE: f64 = 0.606;

/// How many frames a recording takes and how fast.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Timing {
    /// Length in seconds (0 = the single frame at t = 0).
    pub duration_secs: f64,
    /// Frames per second (> 0).
    pub fps: f64,
}

impl Timing {
    /// Number of frames: `floor(duration · fps) + 1` (both ends included).
    #[must_use]
    pub fn frames(&self) -> u64 {
        (self.duration_secs * self.fps + 1e-9).floor() as u64 + 1
    }
}

/// What a recording wrote.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RecordStats {
    /// Frames logged on the timeline (1 for a still scene).
    pub frames: u64,
    /// Line strips logged in the first frame (one per fiber or circle).
    pub strips: usize,
    /// Whether [`record_until`] was asked to stop before the last frame.
    pub stopped: bool,
}

fn color(c: Color) -> rerun::Color {
    rerun::Color::from_unmultiplied_rgba(c.0[0], c.0[1], c.0[2], c.0[3])
}

fn v3(v: glam::DVec3) -> [f32; 3] {
    v.as_vec3().to_array()
}

/// Points per circle for the line strip of `c` in `scene`.
fn samples_for(scene: &Scene, c: &scene::Circle) -> usize {
    scene.samples.unwrap_or_else(|| c.adaptive_samples())
}

/// The points (line-strip vertices and point positions) one frame of `scene` logs:
/// the size of a recording before it is made.
///
/// ```
/// # use versor::{rerun_sink::points_per_frame, scene::{self, SceneDoc}};
/// let mut doc = SceneDoc::load("hopf").unwrap();
/// doc.set("hopf.samples=100").unwrap();
/// let s = scene::build(&doc, 0.0);
/// assert!(points_per_frame(&s) >= 100 * s.circle_count() as u64);
/// ```
#[must_use]
pub fn points_per_frame(scene: &Scene) -> u64 {
    let mut n = 0u64;
    for layer in &scene.layers {
        n += match &layer.content {
            Content::Circles(cs) => cs.iter().map(|c| samples_for(scene, c) as u64).sum(),
            Content::Polylines(ls) => ls.iter().map(|l| l.points.len() as u64).sum(),
            Content::Points(ps) => ps.len() as u64,
            _ => 0,
        };
    }
    n
}

/// Logs one layer at `{view}/{path}`, static or at the current time.
fn log_layer(
    rec: &RecordingStream,
    scene: &Scene,
    layer: &Layer,
    as_static: bool,
) -> rerun::RecordingStreamResult<usize> {
    let path = format!("{}/{}", layer.view, layer.path);
    let log = |archetype: &dyn rerun::AsComponents| {
        if as_static { rec.log_static(path.as_str(), archetype) } else { rec.log(path.as_str(), archetype) }
    };
    let mut strips = 0;
    match &layer.content {
        Content::Circles(circles) => {
            let pts: Vec<Vec<[f32; 3]>> =
                circles.iter().map(|c| c.sample(samples_for(scene, c)).into_iter().map(v3).collect()).collect();
            strips = pts.len();
            log(&rerun::LineStrips3D::new(pts)
                .with_radii(circles.iter().map(|c| c.tube_radius as f32))
                .with_colors(circles.iter().map(|c| color(c.color))))?;
        }
        Content::Polylines(lines) => {
            strips = lines.len();
            log(&rerun::LineStrips3D::new(lines.iter().map(|l| l.points.iter().map(|p| v3(*p)).collect::<Vec<_>>()))
                .with_radii(lines.iter().map(|l| l.tube_radius as f32))
                .with_colors(lines.iter().map(|l| color(l.color))))?;
        }
        Content::Points(points) => {
            // Rerun draws points opaque (rerun#1611): a translucent one, a surface to
            // see into (the exponential map's ball), would hide what is inside it; it
            // is an ellipsoid there, a see-through fill with its three great circles
            let (see_through, solid): (Vec<&Point>, Vec<&Point>) = points.iter().partition(|p| p.color.0[3] < 255);
            if !solid.is_empty() {
                log(&rerun::Points3D::new(solid.iter().map(|p| v3(p.position)))
                    .with_radii(solid.iter().map(|p| p.radius as f32))
                    .with_colors(solid.iter().map(|p| color(p.color))))?;
            }
            if !see_through.is_empty() {
                log(&rerun::Ellipsoids3D::from_centers_and_radii(
                    see_through.iter().map(|p| v3(p.position)),
                    see_through.iter().map(|p| p.radius as f32),
                )
                .with_colors(see_through.iter().map(|p| color(p.color)))
                .with_fill_mode(rerun::FillMode::TransparentFillMajorWireframe))?;
            }
        }
        Content::Arrows(arrows) => {
            log(&rerun::Arrows3D::from_vectors(arrows.iter().map(|a| v3(a.vector)))
                .with_origins(arrows.iter().map(|a| v3(a.origin)))
                .with_radii(arrows.iter().map(|a| a.tube_radius as f32))
                .with_colors(arrows.iter().map(|a| color(a.color))))?;
        }
        Content::Mesh(mesh) => {
            log(&rerun::Mesh3D::new(mesh.world_positions().into_iter().map(v3))
                .with_vertex_normals(mesh.world_normals().into_iter().map(v3))
                .with_triangle_indices(mesh.triangles.iter().map(|t| rerun::TriangleIndices::from(*t)))
                .with_albedo_factor(color(mesh.color).0))?;
        }
        Content::Labels(labels) => {
            log(&rerun::Points3D::new(labels.iter().map(|l| v3(l.position)))
                .with_radii([0.01f32])
                .with_colors(labels.iter().map(|l| color(l.color)))
                .with_labels(labels.iter().map(|l| l.text.clone()))
                .with_show_labels(true))?;
        }
    }
    Ok(strips)
}

/// The description document: title, text, a still scene's values, and the scene's parameters.
fn description(doc: &SceneDoc, scene: &Scene) -> String {
    let mut s = format!("# {}\n\n{}\n\n", scene.title, scene.description);
    // (an animated scene plots them instead)
    if !scene.animated && !scene.scalars.is_empty() {
        s.push_str("## Values\n\n");
        for v in scene.stated_scalars() {
            s.push_str(&format!("- {}: {}\n", v.label, v.shown()));
        }
        s.push('\n');
    }
    s.push_str(&format!("## Parameters (`{}`)\n\n", scene.name));
    for (k, v) in doc.parameters() {
        s.push_str(&format!("- `{k}` = `{v}`\n"));
    }
    s.push_str("\nConventions: Hamilton quaternions written w, x, y, z; active rotations; ");
    s.push_str("stereographic projection from −1, P(q) = (x, y, z)/(1 + w); Hopf map h(q) = q k q*.\n");
    s
}

/// The layout, for a lecture on one screen: the main 3D view large at the top left,
/// the other 3D views (the insets) stacked beside it, and along the bottom the plots
/// side by side with the notes above the description. The blueprint and
/// selection panels start collapsed, so the views have the screen; the time panel
/// shows the `time` timeline, and an animated scene plays and loops from the start.
/// ([`record`] sends it with each 3D view's eye where the scene's camera stands, on
/// versor's slate, with no ground grid.)
#[must_use]
pub fn blueprint(scene: &Scene) -> Blueprint {
    layout(scene).0
}

/// Whether the layout has a Notes view: a moving scene of a kind that writes notes
/// at some time, a still one where it has some (a still rig away from lock has none).
fn has_notes_view(scene: &Scene) -> bool {
    if scene.animated { scene.name.has_notes() } else { !scene.notes.is_empty() }
}

/// [`blueprint`], and the blueprint path of each 3D view with the view it shows.
fn layout<'a>(scene: &'a Scene) -> (Blueprint, Vec<(String, &'a scene::View)>) {
    let mut views = Vec::new();
    let mut view = |v: &'a scene::View| -> ContainerLike {
        let c: ContainerLike = Spatial3DView::new(v.title.clone()).with_origin(v.name).into();
        if let ContainerLike::View(inner) = &c {
            views.push((inner.blueprint_path().to_string(), v));
        }
        c
    };
    let main = scene
        .views
        .iter()
        .find(|v| v.main)
        .map_or_else(|| Spatial3DView::new("World").with_origin("world").into(), &mut view);
    let insets: Vec<ContainerLike> = scene.views.iter().filter(|v| !v.main).map(&mut view).collect();
    let top: ContainerLike = if insets.is_empty() {
        main
    } else {
        Horizontal::new([main, Vertical::new(insets).into()]).with_column_shares([2.2, 1.0]).into()
    };
    // one plot per group (`euler/…`, `lock/…`) so that quantities of different
    // scales do not share an axis; a still scene's values, one point each, are
    // written in the description instead
    let mut groups: Vec<&str> = Vec::new();
    // (in the order the scene states them, as the window's Values panel)
    let plotted = if scene.animated { scene.stated_scalars() } else { Vec::new() };
    for g in plotted.iter().map(|s| s.name.split('/').next().unwrap_or("plots")) {
        if !groups.contains(&g) {
            groups.push(g);
        }
    }
    let mut bottom: Vec<ContainerLike> =
        groups.iter().map(|g| TimeSeriesView::new(*g).with_origin(format!("plots/{g}")).into()).collect();
    // the notes of the moment (a line or two) above the description, both in sight
    let about: ContainerLike = TextDocumentView::new("About").with_origin("description").into();
    bottom.push(if has_notes_view(scene) {
        let notes: ContainerLike = TextDocumentView::new("Notes").with_origin("notes").into();
        Vertical::new([notes, about]).with_row_shares([0.4, 1.0]).into()
    } else {
        about
    });
    // (the bottom row is for reading values off: a quarter of the height, a third
    // where there are plots to read)
    let bottom_share = if groups.is_empty() { 0.34 } else { 0.5 };
    let time = TimePanel::new().with_timeline("time").with_state(PanelState::Collapsed);
    let time = if scene.animated {
        time.with_play_state(PlayState::Playing).with_loop_mode(LoopMode::All)
    } else {
        time.with_play_state(PlayState::Paused)
    };
    let bp = Blueprint::new(Vertical::new([top, Horizontal::new(bottom).into()]).with_row_shares([1.0, bottom_share]))
        .with_auto_views(false)
        .with_auto_layout(false)
        .with_blueprint_panel(BlueprintPanel::from_state(PanelState::Collapsed))
        .with_selection_panel(SelectionPanel::from_state(PanelState::Collapsed))
        .with_time_panel(time);
    (bp, views)
}

/// Where Rerun's eye stands for `view`: the scene's camera, its distance scaled for
/// Rerun's wider field of view so that the view shows what versor's picture shows.
fn eye(view: &scene::View) -> EyeControls3D {
    let position =
        view.target + view.eye_direction.normalize_or(glam::DVec3::X) * view.eye_distance * EYE_DISTANCE_SCALE;
    EyeControls3D::new()
        .with_kind(Eye3DKind::Orbital)
        .with_position(v3(position))
        .with_look_target(v3(view.target))
        .with_eye_up([0.0f32, 0.0, 1.0])
}

/// Sends [`blueprint`] to `rec`, with each 3D view's [`eye`], background and (no)
/// ground grid. The Rust SDK's builder sets no 3D view property, so its messages are
/// taken from a scratch stream and the properties, logged to the same blueprint store,
/// go with them.
fn send_blueprint(rec: &RecordingStream, scene: &Scene) -> rerun::RecordingStreamResult<()> {
    use rerun::external::re_log_types::LogMsg;
    let (bp, views) = layout(scene);
    let app = rec.store_info().map_or_else(|| "versor".into(), |i| i.application_id().clone());
    let wanted = BlueprintActivation { make_active: true, make_default: true };
    let (scratch, taken) = rerun::RecordingStreamBuilder::new(app.clone()).memory()?;
    bp.send(&scratch, wanted)?;
    let (mut msgs, mut activation) = (Vec::new(), None);
    for m in taken.take() {
        match m {
            LogMsg::BlueprintActivationCommand(c) => activation = Some(c),
            m if m.store_id().is_blueprint() => msgs.push(m),
            _ => {}
        }
    }
    let Some(activation) = activation else {
        // (what the builder always sends; without it, the plain blueprint)
        return bp.send(rec, wanted);
    };
    let (eyes, eyes_taken) = rerun::RecordingStreamBuilder::new(app)
        .recording_id(activation.blueprint_id.recording_id().clone())
        .blueprint()
        .memory()?;
    // (the timeline blueprint data is logged on, as the builder's)
    eyes.set_time_sequence("blueprint", 0);
    for (path, view) in views {
        eyes.log(format!("{path}/EyeControls3D"), &eye(view))?;
        // versor's slate behind the scene and no ground grid (a scene that wants a
        // floor draws its own), as in versor's pictures: Rerun's own sky is tinted by
        // the direction of view, and its grid is a floor in stereographic space too
        eyes.log(format!("{path}/Background"), &Background::new(BackgroundKind::SolidColor).with_color(SLATE))?;
        eyes.log(format!("{path}/LineGrid3D"), &LineGrid3D::new().with_visible(false))?;
    }
    msgs.extend(eyes_taken.take().into_iter().filter(|m| matches!(m, LogMsg::ArrowMsg(..))));
    rec.send_blueprint(msgs, activation);
    Ok(())
}

/// Records `doc` to `rec`: description, view coordinates, static layers once, then
/// every frame of `timing` (a still scene is logged once, all static). Sends the
/// blueprint first.
pub fn record(rec: &RecordingStream, doc: &SceneDoc, timing: Timing) -> rerun::RecordingStreamResult<RecordStats> {
    record_until(rec, doc, timing, || false)
}

/// [`record`], asking `stop` before each frame; when it says yes, returns what was
/// recorded so far with [`RecordStats::stopped`] set.
pub fn record_until(
    rec: &RecordingStream,
    doc: &SceneDoc,
    timing: Timing,
    stop: impl Fn() -> bool,
) -> rerun::RecordingStreamResult<RecordStats> {
    let frames_of = scene::Frames::new(doc);
    let first = frames_of.at(0.0);
    send_blueprint(rec, &first)?;
    rec.log_static("description", &rerun::TextDocument::from_markdown(description(doc, &first)))?;
    for v in &first.views {
        rec.log_static(v.name, &rerun::ViewCoordinates::RIGHT_HAND_Z_UP())?;
    }
    // each plotted value's line named as a reader names it (the window's Values panel),
    // in the colour of what it measures where it has one (a rig angle, its ring's)
    if first.animated {
        for s in &first.scalars {
            let name = if s.unit().is_empty() { s.label.clone() } else { format!("{} ({})", s.label, s.unit()) };
            let lines = rerun::SeriesLines::new().with_names([name]);
            let lines = match s.color {
                Some(c) => lines.with_colors([color(c)]),
                None => lines,
            };
            rec.log_static(format!("plots/{}", s.name), &lines)?;
        }
    }
    let mut stats = RecordStats::default();
    let animated = first.animated;
    for layer in first.layers.iter().filter(|l| !l.animated || !animated) {
        stats.strips += log_layer(rec, &first, layer, true)?;
    }
    let frames = if animated { timing.frames() } else { 1 };
    let mut last_notes: Vec<String> = Vec::new();
    for i in 0..frames {
        if stop() {
            stats.frames = i;
            stats.stopped = true;
            return Ok(stats);
        }
        let t = i as f64 / timing.fps;
        let scene = if i == 0 { first.clone() } else { frames_of.at(t) };
        rec.set_time_sequence("frame", i as i64);
        rec.set_duration_secs("time", t);
        if animated {
            for layer in scene.layers.iter().filter(|l| l.animated) {
                let n = log_layer(rec, &scene, layer, false)?;
                if i == 0 {
                    stats.strips += n;
                }
            }
        }
        for s in &scene.scalars {
            rec.log(format!("plots/{}", s.name), &rerun::Scalars::new([s.value]))?;
        }
        // the notes of the moment, as the window and `render` write them along the
        // bottom of the picture: a document the time cursor shows (a log of them was
        // a line a frame where they name the angle turned), logged when they change,
        // emptied when they end (and empty from the start, which Rerun shows blank
        // where it would write "(empty)" over a view with nothing logged yet)
        if scene.notes != last_notes || (i == 0 && has_notes_view(&scene)) {
            rec.log("notes", &rerun::TextDocument::new(scene.notes.join("\n")))?;
        }
        last_notes.clone_from(&scene.notes);
    }
    stats.frames = frames;
    Ok(stats)
}
