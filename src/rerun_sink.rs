//! Scene → Rerun: turns [`Scene`] frames into Rerun archetypes on a recording
//! stream, with a blueprint that lays out the views.
//!
//! Entity paths are `{view}/{layer path}` (`world/fibers/circles`, `s2/base_points`),
//! plots are under `plots/…`, the description is `description`. Static layers are
//! logged once as static; animated ones on the `time` timeline (seconds) and the
//! `frame` sequence.

use crate::scene::{self, Color, Content, Layer, Point, Scene, SceneDoc};
use rerun::RecordingStream;
use rerun::blueprint::{
    Blueprint, BlueprintActivation, ContainerLike, Horizontal, Spatial3DView, TextDocumentView, TextLogView,
    TimeSeriesView, Vertical,
};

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

/// The description document: title, text, and the scene's parameters.
fn description(doc: &SceneDoc, scene: &Scene) -> String {
    let mut s = format!("# {}\n\n{}\n\n## Parameters (`{}`)\n\n", scene.title, scene.description, scene.name);
    for (k, v) in doc.parameters() {
        s.push_str(&format!("- `{k}` = `{v}`\n"));
    }
    s.push_str("\nConventions: Hamilton quaternions written w, x, y, z; active rotations; ");
    s.push_str("stereographic projection from −1, P(q) = (x, y, z)/(1 + w); Hopf map h(q) = q k q*.\n");
    s
}

/// The layout: the main 3D view large on the left; the other 3D views, the plots and
/// the description stacked on the right.
#[must_use]
pub fn blueprint(scene: &Scene) -> Blueprint {
    let mut side: Vec<ContainerLike> = Vec::new();
    let mut main: Option<ContainerLike> = None;
    for v in &scene.views {
        let view = Spatial3DView::new(v.title.clone()).with_origin(v.name);
        if v.main {
            main = Some(view.into());
        } else {
            side.push(view.into());
        }
    }
    // one plot per group (`euler/…`, `lock/…`) so that quantities of different
    // scales do not share an axis
    let mut groups: Vec<&str> = scene.scalars.iter().map(|s| s.name.split('/').next().unwrap_or("plots")).collect();
    groups.dedup();
    for g in groups {
        side.push(TimeSeriesView::new(g.to_owned()).with_origin(format!("plots/{g}")).into());
    }
    if scene.name.has_notes() {
        side.push(TextLogView::new("Notes").with_origin("notes").into());
    }
    side.push(TextDocumentView::new("About").with_origin("description").into());
    let main = main.unwrap_or_else(|| Spatial3DView::new("World").with_origin("world").into());
    Blueprint::new(Horizontal::new([main, Vertical::new(side).into()]).with_column_shares([2.2, 1.0]))
        .with_auto_views(false)
        .with_auto_layout(false)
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
    blueprint(&first).send(rec, BlueprintActivation { make_active: true, make_default: true })?;
    rec.log_static("description", &rerun::TextDocument::from_markdown(description(doc, &first)))?;
    for v in &first.views {
        rec.log_static(v.name, &rerun::ViewCoordinates::RIGHT_HAND_Z_UP())?;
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
        // the notes as a log, a line when they change (the window and `render` draw
        // them along the bottom of the picture)
        if !scene.notes.is_empty() && scene.notes != last_notes {
            rec.log("notes", &rerun::TextLog::new(scene.notes.join("\n")))?;
        }
        last_notes.clone_from(&scene.notes);
    }
    stats.frames = frames;
    Ok(stats)
}
