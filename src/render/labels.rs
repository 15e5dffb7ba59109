//! Text on the pictures `versor render` (and the window's F12) writes: the scene's
//! labels at their projected positions and the titles of the inset views, drawn on
//! the CPU over the read-back image with the Ubuntu Light font (assets/fonts, Ubuntu
//! Font Licence). The window draws the same text with egui instead.

use super::{Camera, Layout, Theme};
use crate::scene::{Content, Label, Scene};
use ab_glyph::{Font, FontRef, PxScale, ScaleFont, point};

const FONT: &[u8] = include_bytes!("../../assets/fonts/Ubuntu-Light.ttf");

/// Text height in pixels for a `width` × `height` image: a 40th of its smaller side
/// (18 px at 1280×720 and at 720×1280), from 10 to 48 px.
///
/// ```
/// # use versor::render::labels::text_px;
/// assert_eq!(text_px(1280, 720), 18.0);
/// assert_eq!(text_px(720, 1280), 18.0);
/// assert_eq!(text_px(160, 90), 10.0);
/// ```
#[must_use]
pub fn text_px(width: u32, height: u32) -> f32 {
    (width.min(height) as f32 / 40.0).clamp(10.0, 48.0)
}

/// The smallest a note is shrunk to fit its line, as a share of the text size: below
/// it the note is wrapped onto more lines instead (a long note shrunk to fit a
/// 1024-pixel-wide window was 8 points tall, too small to read from a seat).
pub const NOTE_MIN_SCALE: f32 = 0.75;

/// `text` as one line at the largest scale of 1 down to [`NOTE_MIN_SCALE`] at which
/// it fits `room` (`width` measures text at scale 1), or else as lines at
/// `NOTE_MIN_SCALE`, broken between words (after a clause's end where one falls in a
/// line's second half), each within `room` where a word allows: (scale, lines).
///
/// ```
/// # use versor::render::labels::fit_note;
/// // one unit a character: 10 fits 10 whole, 12 shrunk, 40 broken into lines
/// let w = |t: &str| t.chars().count() as f32;
/// assert_eq!(fit_note("aaaa bbbbb", 10.0, w), (1.0, vec!["aaaa bbbbb".to_owned()]));
/// assert_eq!(fit_note("aaaaa bbbbbb", 10.0, w), (10.0 / 12.0, vec!["aaaaa bbbbbb".to_owned()]));
/// let (scale, lines) = fit_note("aaaa bbbb cccc dddd eeee ffff gggg hhhh", 10.0, w);
/// assert_eq!(scale, 0.75);
/// assert_eq!(lines, ["aaaa bbbb", "cccc dddd", "eeee ffff", "gggg hhhh"]);
/// // broken after a clause's end where one falls in a line's second half
/// let (_, lines) = fit_note("aaaa bb; cc dd eeee ffff", 10.0, w);
/// assert_eq!(lines, ["aaaa bb;", "cc dd eeee", "ffff"]);
/// ```
#[must_use]
pub fn fit_note(text: &str, room: f32, width: impl Fn(&str) -> f32) -> (f32, Vec<String>) {
    let whole = width(text);
    if whole <= room {
        return (1.0, vec![text.to_owned()]);
    }
    if whole * NOTE_MIN_SCALE <= room {
        return (room / whole, vec![text.to_owned()]);
    }
    let words: Vec<&str> = text.split_whitespace().collect();
    let fits = |ws: &[&str]| width(&ws.join(" ")) * NOTE_MIN_SCALE <= room;
    // a clause ends after a word ending in , ; or :, or after a dash
    let clause_end = |w: &str| w == "—" || w.ends_with([',', ';', ':']);
    let mut lines = Vec::new();
    let mut start = 0;
    while start < words.len() {
        // the most words that fit (one at least), then back to a clause's end if
        // one falls in the line's second half
        let mut end = start + 1;
        while end < words.len() && fits(&words[start..=end]) {
            end += 1;
        }
        if end < words.len() {
            let full = width(&words[start..end].join(" "));
            if let Some(k) = (start + 1..end)
                .rev()
                .find(|&k| clause_end(words[k - 1]) && width(&words[start..k].join(" ")) >= full * 0.5)
            {
                end = k;
            }
        }
        lines.push(words[start..end].join(" "));
        start = end;
    }
    (NOTE_MIN_SCALE, lines)
}

/// How a piece of text is drawn.
#[derive(Clone, Copy)]
struct Style {
    /// Height in pixels.
    px: f32,
    /// Centred on the point, or hanging from it (top-left corner).
    centred: bool,
    /// sRGB colour.
    rgb: [u8; 3],
    /// sRGB colour of the halo round it.
    halo: [u8; 3],
}

/// Draws `text` at `(x, y)` inside a soft halo (dark behind light text, light
/// behind dark) so that it reads on any background.
fn draw_text(img: &mut image::RgbaImage, font: &FontRef<'_>, text: &str, (x, y): (f32, f32), style: Style) {
    let Style { px, centred, rgb, halo } = style;
    let scaled = font.as_scaled(PxScale::from(px));
    let mut glyphs = Vec::new();
    let mut pen = 0.0f32;
    let mut last = None;
    for c in text.chars() {
        let id = scaled.glyph_id(c);
        if let Some(prev) = last {
            pen += scaled.kern(prev, id);
        }
        glyphs.push(id.with_scale_and_position(px, point(pen, scaled.ascent())));
        pen += scaled.h_advance(id);
        last = Some(id);
    }
    let height = scaled.ascent() - scaled.descent();
    let (ox, oy) = if centred { (x - pen / 2.0, y - height / 2.0) } else { (x, y) };
    let (w, h) = (img.width() as i32, img.height() as i32);
    // a halo all round (the text over a tube of its own colour, a yaw label on the
    // blue ring, still reads), then the text
    let r = (px / 18.0).round().max(1.0);
    let around = [(-r, -r), (0.0, -r), (r, -r), (-r, 0.0), (r, 0.0), (-r, r), (0.0, r), (r, r)];
    let passes = around.iter().map(|&d| (d, halo, 0.7f32)).chain([((0.0, 0.0), rgb, 1.0)]);
    // each glyph outlined once, drawn nine times
    let outlines: Vec<_> = glyphs.into_iter().filter_map(|g| font.outline_glyph(g)).collect();
    for ((dx, dy), colour, strength) in passes {
        for outline in &outlines {
            let b = outline.px_bounds();
            outline.draw(|gx, gy, coverage| {
                let px_x = (ox + dx + b.min.x).round() as i32 + gx as i32;
                let px_y = (oy + dy + b.min.y).round() as i32 + gy as i32;
                if px_x < 0 || px_y < 0 || px_x >= w || px_y >= h {
                    return;
                }
                let a = (coverage * strength).clamp(0.0, 1.0);
                let p = img.get_pixel_mut(px_x as u32, px_y as u32);
                for (channel, c) in p.0.iter_mut().zip(colour) {
                    *channel = (f32::from(*channel) * (1.0 - a) + f32::from(c) * a).round() as u8;
                }
            });
        }
    }
}

/// A label of the scene where it lands on the picture.
pub struct Placed<'a> {
    /// The label.
    pub label: &'a Label,
    /// Where its centre lands, in target pixels: its anchor, moved into its view's
    /// rectangle and off the labels placed before it (see [`placed`]).
    pub px: [f32; 2],
    /// The index of its view in the scene's (and the layout's) list.
    pub view: usize,
}

/// The scene's labels at their projected positions, each view through its own camera
/// (`camera` for the main view, the view's default for the insets) and laid out as
/// `layout` lays out the views; labels behind the camera or outside their view are left
/// out. Each is centred on its anchor (or beside its line, see [`beside`] and
/// [`Label::along`], and slid along it, by up to three lines, and away from it, by up to
/// one and a half, to the place clear of the labels before it and off its line with the
/// least length of the view's drawn lines under it, a pixel of slide counted as a quarter
/// pixel of line), `width(text)` pixels wide and `line` high, moved across as far as it
/// takes to stay inside its view (a label near an inset's edge ran out of its frame); one
/// that would cover a label placed before it moves down or up by whole lines (at most
/// three) to the nearest place where it covers none (and is off its own line, where a
/// move allows), so that two labels meeting on the screen both stay legible. The
/// rectangles `avoid` (`[x0, y0, x1, y1]` in pixels: the colour key's card, the views'
/// titles, the notes) count as labels placed first, and the insets' rectangles as such
/// for the main view's labels; a label that no move of whole lines takes off them moves across,
/// just past the one it covers, if that keeps it in its view and clear; one still
/// covering another takes the nearest clear place within six lines and two of its
/// widths (in a small picture with large text, as the window's at a large UI scale,
/// three lines were not always enough). A label that names a point
/// ([`Label::point_radius`]) stands just outside it instead, in the one of eight places
/// round it (above, upper right, right, upper left, left, lower right, below, lower
/// left, a tenth of a line's cost for each step down that order) that is clear of the
/// labels before it, off the point, with the least length of the view's drawn lines
/// under it; where none is clear, it is moved from above the point as other labels
/// are. With the `memory` of the frames before (an animation's, the window's), a label
/// that names a line or a point keeps its place or glides to a new one (see
/// [`Memory`]); without it each picture is placed afresh, as a still is.
#[must_use]
pub fn placed<'a>(
    scene: &'a Scene,
    camera: &Camera,
    layout: &Layout,
    width: impl Fn(&str) -> f32,
    line: f32,
    avoid: &[[f32; 4]],
    mut memory: Option<&mut Memory>,
) -> Vec<Placed<'a>> {
    // each view's camera and view-projection matrix
    let cams: Vec<Camera> =
        scene.views.iter().enumerate().map(|(k, view)| if k == 0 { *camera } else { Camera::for_view(view) }).collect();
    let vps: Vec<glam::Mat4> = cams.iter().zip(&layout.rects).map(|(c, r)| r.view_proj(c)).collect();
    let found = found(scene, layout, &cams, &vps);
    let dots = point_discs(scene, layout, &cams, &vps, &found);
    let inks = line_inks(scene, layout, &cams, &vps, &found);
    // the labels placed so far, the avoided boxes first
    let boxes: Vec<Boxed> = avoid.iter().copied().map(box_of).collect();
    let mut taken = boxes.clone();
    // the insets, which the main view's labels keep off (drawn over the picture, the
    // out-of-lock rig's "lost axis" ran into the S² inset beside it)
    let insets: Vec<Boxed> = layout
        .rects
        .iter()
        .skip(1)
        .filter(|r| !r.is_empty())
        .map(|r| box_of([r.x, r.y, r.x + r.w, r.y + r.h]))
        .collect();
    // each view's labels that name a line, counted (what `memory` keeps their places by)
    let mut naming = vec![0usize; scene.views.len()];
    // the places of the points' labels placed on this frame, which the memory keeps
    // (so that it holds this frame's labels only, however long the window runs)
    let mut point_places = std::collections::HashMap::new();
    if let Some(m) = memory.as_deref_mut() {
        let rects: Vec<[f32; 4]> = layout.rects.iter().map(|r| [r.x, r.y, r.w, r.h]).collect();
        if m.chosen_in.0 != scene.title || m.chosen_in.1 != rects {
            *m = Memory { chosen_in: (scene.title.clone(), rects), ..Memory::default() };
        }
        m.gliding = false;
    }
    let mut out = Vec::with_capacity(found.len());
    for Found { placed: mut p, along, point } in found {
        let half = [width(&p.label.text) * 0.5 + line * 0.2, line * 0.5];
        let room = Room::new(&layout.rects[p.view], p.px, half, p.view == 0, along, (&boxes, &insets, &taken));
        let mut px = p.px;
        if let Some((through, dir)) = along {
            // on the anchor's side, or the other where that has no room across the view
            // (pushed back inside, it would stand on its line: a mark near an inset's edge)
            let [own, other] = sides(px, through, dir, half, line * 0.25);
            let fits = |c: [f32; 2]| (room.left - 1e-3..=room.right + 1e-3).contains(&c[0]);
            px = if fits(own) || !fits(other) { own } else { other };
        }
        px[0] = px[0].clamp(room.left, room.right);
        // one that names a line slides along it (which keeps it beside the line and
        // says the same) to where the fewest of the picture's lines run under it
        if let Some((through, dir)) = along {
            let key = (p.view, naming[p.view]);
            naming[p.view] += 1;
            let kept = memory.as_deref().and_then(|m| m.chosen.get(&key).copied());
            if let Some((so, target)) = room.slid(px, (through, dir), kept.map(|k| k.0), line, &inks[p.view]) {
                let shown = room.via(glide(target, kept.map(|k| k.1), line), target);
                if let Some(m) = memory.as_deref_mut() {
                    m.chosen.insert(key, (so, shown));
                    m.gliding |= shown != target;
                }
                p.px = room.at(shown);
                taken.push((p.px, half));
                out.push(p);
                continue;
            }
        }
        // one that names a point stands just outside it, round it
        if let Some(radius) = point {
            // (kept by its first word, which stays while a number after it changes,
            // "estimate, 12.3° off", and how many before it in its view began so)
            let word = p.label.text.split([' ', ',']).next().unwrap_or_default().to_owned();
            let same = point_places.keys().filter(|(v, w, _): &&(usize, String, usize)| *v == p.view && *w == word);
            let key = (p.view, word.clone(), same.count());
            let kept = memory.as_deref().and_then(|m| m.points.get(&key).copied());
            let round = room.round_point(radius, kept.map(|k| k.0.0), line, &inks[p.view], &dots[p.view]);
            match round {
                Ok((k, target)) => {
                    let shown = room.via(glide(target, kept.map(|k| k.1), line), target);
                    if let Some(m) = memory.as_deref_mut() {
                        m.gliding |= shown != target;
                    }
                    point_places.insert(key, ((k as f32, 0.0), shown));
                    p.px = room.at(shown);
                    taken.push((p.px, half));
                    out.push(p);
                    continue;
                }
                // (none clear: from above it, as a label of no point is moved)
                Err(above) => px = room.at(above),
            }
        }
        p.px = room.moved_clear(px, line);
        taken.push((p.px, half));
        out.push(p);
    }
    if let Some(m) = memory {
        m.points = point_places;
    }
    out
}

/// A box on the screen: its centre and half extents, in pixels.
type Boxed = ([f32; 2], [f32; 2]);

/// The box `[x0, y0, x1, y1]`.
fn box_of([x0, y0, x1, y1]: [f32; 4]) -> Boxed {
    ([(x0 + x1) * 0.5, (y0 + y1) * 0.5], [(x1 - x0) * 0.5, (y1 - y0) * 0.5])
}

/// A label found in its view, before [`placed`] moves it.
struct Found<'a> {
    /// The label at its anchor.
    placed: Placed<'a>,
    /// The line it names (`Label::along`) as it runs on the screen: a point on it and
    /// its unit direction.
    along: Option<([f32; 2], [f32; 2])>,
    /// The radius on the screen, in pixels, of the point it names.
    point: Option<f32>,
}

/// The labels of `scene` whose anchor lands inside its view, each view seen through
/// its camera in `cams` and its matrix in `vps`, in the scene's order.
fn found<'a>(scene: &'a Scene, layout: &Layout, cams: &[Camera], vps: &[glam::Mat4]) -> Vec<Found<'a>> {
    let mut out = Vec::new();
    for (k, (view, (r, vp))) in scene.views.iter().zip(layout.rects.iter().zip(vps)).enumerate() {
        for layer in scene.layers.iter().filter(|l| l.view == view.name) {
            let Content::Labels(labels) = &layer.content else { continue };
            for label in labels {
                let Some(px) = r.project(vp, label.position).filter(|px| r.contains(*px)) else { continue };
                let along = label.along.and_then(|line| {
                    let a = r.project(vp, line.point)?;
                    let b = r.project(vp, line.point + line.direction.normalize_or_zero() * 0.1)?;
                    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                    let len = dx.hypot(dy);
                    (len > 1e-3).then(|| (a, [dx / len, dy / len]))
                });
                let point = label.point_radius.map(|radius| disc(r, vp, &cams[k], label.position, radius).1);
                out.push(Found { placed: Placed { label, px, view: k }, along, point });
            }
        }
    }
    out
}

/// Each view's points as discs on the screen, where it has a label that names one
/// (which keeps off the others where it can).
fn point_discs(
    scene: &Scene,
    layout: &Layout,
    cams: &[Camera],
    vps: &[glam::Mat4],
    found: &[Found<'_>],
) -> Vec<Vec<([f32; 2], f32)>> {
    (0..scene.views.len())
        .map(|k| {
            let wanted = found.iter().any(|f| f.placed.view == k && f.point.is_some());
            match (layout.rects.get(k), vps.get(k), cams.get(k)) {
                (Some(r), Some(vp), Some(cam)) if wanted => scene
                    .layers
                    .iter()
                    .filter(|l| l.view == scene.views[k].name)
                    .filter_map(|l| if let Content::Points(ps) = &l.content { Some(ps) } else { None })
                    .flatten()
                    .map(|o| disc(r, vp, cam, o.position, o.radius))
                    // (not a surface drawn as a point: the exponential map's ball)
                    .filter(|d| d.1 < r.h * 0.25)
                    .collect(),
                _ => Vec::new(),
            }
        })
        .collect()
}

/// The drawn lines of each view that has a label naming a line or a point, as they
/// run on the screen (see [`ink`]).
fn line_inks(
    scene: &Scene,
    layout: &Layout,
    cams: &[Camera],
    vps: &[glam::Mat4],
    found: &[Found<'_>],
) -> Vec<Vec<Ink>> {
    (0..scene.views.len())
        .map(|k| {
            let wanted = found.iter().any(|f| f.placed.view == k && (f.along.is_some() || f.point.is_some()));
            match (layout.rects.get(k), vps.get(k)) {
                (Some(r), Some(vp)) if wanted => ink(scene, k, r, vp, &cams[k]),
                _ => Vec::new(),
            }
        })
        .collect()
}

/// Where one label of half extents `half` may go: inside its view (`left` to `right`
/// and `top` to `bottom`, its centre's range), clear of the boxes taken before it and,
/// in the main view, of the insets.
struct Room<'b> {
    half: [f32; 2],
    left: f32,
    right: f32,
    top: f32,
    bottom: f32,
    /// Where its anchor lands: what a glide is measured from, so that a label whose
    /// side of its line changes glides over rather than jumps.
    anchor: [f32; 2],
    /// Whether it is a label of the main view, which keeps off the insets.
    main: bool,
    /// The line it names, as in [`Found`].
    along: Option<([f32; 2], [f32; 2])>,
    /// The avoided boxes (the key, the titles, the notes).
    boxes: &'b [Boxed],
    insets: &'b [Boxed],
    /// The avoided boxes and the labels placed before it.
    taken: &'b [Boxed],
}

impl<'b> Room<'b> {
    fn new(
        r: &super::ViewRect,
        anchor: [f32; 2],
        half: [f32; 2],
        main: bool,
        along: Option<([f32; 2], [f32; 2])>,
        (boxes, insets, taken): (&'b [Boxed], &'b [Boxed], &'b [Boxed]),
    ) -> Self {
        Room {
            half,
            left: r.x + half[0],
            right: (r.x + r.w - half[0]).max(r.x + half[0]),
            // (and within its height: in a short window the rig's lock warning, above
            // the rig, stood half off the top)
            top: r.y + half[1],
            bottom: (r.y + r.h - half[1]).max(r.y + half[1]),
            anchor,
            main,
            along,
            boxes,
            insets,
            taken,
        }
    }

    /// `c` moved inside the view.
    fn clamp(&self, c: [f32; 2]) -> [f32; 2] {
        [c[0].clamp(self.left, self.right), c[1].clamp(self.top, self.bottom)]
    }

    /// The place at `offset` from the anchor, moved inside the view.
    fn at(&self, offset: [f32; 2]) -> [f32; 2] {
        self.clamp([self.anchor[0] + offset[0], self.anchor[1] + offset[1]])
    }

    /// Whether the label centred at `c` overlaps the box `(o, h)`.
    fn covers(&self, c: [f32; 2], (o, h): &Boxed) -> bool {
        (c[0] - o[0]).abs() < self.half[0] + h[0] && (c[1] - o[1]).abs() < self.half[1] + h[1]
    }

    /// Whether at `c` a label of the main view would cover an inset.
    fn kept_off(&self, c: [f32; 2]) -> bool {
        self.main && self.insets.iter().any(|b| self.covers(c, b))
    }

    /// Whether `c` is clear of the others (and a label of the main view off the insets).
    fn clear(&self, c: [f32; 2]) -> bool {
        !self.taken.iter().any(|t| self.covers(c, t)) && !self.kept_off(c)
    }

    /// Whether at `c` it is off its own line, where it has one.
    fn off_line(&self, c: [f32; 2]) -> bool {
        self.along.is_none_or(|(through, dir)| {
            let n = [-dir[1], dir[0]];
            offset(c, through, n).abs() >= reach(self.half, n)
        })
    }

    /// Where a label on its way to a new place would be shown, `shown` from its anchor:
    /// there, or at the place `target` itself where the glide would pass over a title
    /// or the key (the belt trick's "q at |x|", its anchor racing along the inset's
    /// edge as q nears the pole, ran over its inset's title).
    fn via(&self, shown: [f32; 2], target: [f32; 2]) -> [f32; 2] {
        let at = self.at(shown);
        if self.boxes.iter().any(|b| self.covers(at, b)) || self.kept_off(at) { target } else { shown }
    }

    /// A label beside its line at `px`, slid along the line `(through, dir)` by up to
    /// three lines and away from it by up to one and a half (square to it, on the
    /// side it stands) to the clear place off the line with the fewest of the picture's
    /// `inks` under it, a few lines' height at most (the rig's "pitch" stood on the yaw
    /// ring, Euler vs slerp's "Euler angles" across the pitch axle): its (slide, away)
    /// and its offset from the anchor, or `None` where no such place is clear. `before`
    /// is the (slide, away) it took on the frame before, which it keeps unless another
    /// place is better by [`STAY`] lines.
    fn slid(
        &self,
        px: [f32; 2],
        (through, dir): ([f32; 2], [f32; 2]),
        before: Option<(f32, f32)>,
        line: f32,
        inks: &[Ink],
    ) -> Option<((f32, f32), [f32; 2])> {
        let pad = line * 0.35;
        let n = [-dir[1], dir[0]];
        let away = if offset(px, through, n) < 0.0 { [-n[0], -n[1]] } else { n };
        let candidates: Vec<([f32; 2], (f32, f32))> = [0.0, 0.5, 1.0, 1.5]
            .into_iter()
            .flat_map(|o| SLIDES.iter().map(move |&s| (s, o)))
            .map(|(s, o)| {
                let c = [px[0] + (s * dir[0] + o * away[0]) * line, px[1] + (s * dir[1] + o * away[1]) * line];
                (self.clamp(c), (s, o))
            })
            .filter(|&(c, _)| self.clear(c) && self.off_line(c))
            .collect();
        let padded = [self.half[0] + pad, self.half[1] + pad];
        // (a rig with its ghosts has thousands of pieces of line)
        let near = inks_near(inks, candidates.iter().map(|(c, _)| *c), padded);
        let cost = |(c, (s, o)): ([f32; 2], (f32, f32))| {
            ink_under(&near, c, padded) + SLIDE_COST * s.hypot(o) * line
                - if before == Some((s, o)) { STAY * line } else { 0.0 }
        };
        let ((c, so), _) = candidates.into_iter().map(|c| (c, cost(c))).min_by(|a, b| a.1.total_cmp(&b.1))?;
        Some((so, [c[0] - self.anchor[0], c[1] - self.anchor[1]]))
    }

    /// A label of a point of `radius` pixels at its anchor, just outside it, in the
    /// first of eight places round it (above first) that is clear of the others, off
    /// the view's other points `dots` where one is, with the fewest of the picture's
    /// `inks` under it (lifted above its point, "φ = log R" met the half-turn's label
    /// and was pushed up over the point of the vectors added): the place's rank and its
    /// offset from the point, or, where none is clear, `Err` with the offset of the
    /// place above it. `before` is the rank it took on the frame before, which it keeps
    /// unless another is better by [`POINT_STAY`] lines.
    fn round_point(
        &self,
        radius: f32,
        before: Option<f32>,
        line: f32,
        inks: &[Ink],
        dots: &[([f32; 2], f32)],
    ) -> Result<(usize, [f32; 2]), [f32; 2]> {
        let (half, anchor) = (self.half, self.anchor);
        // (a quarter line: egui centres a row whose descenders reach its foot, and a
        // "q" at less stood on its point in the window)
        let gap = line * 0.25;
        let d = std::f32::consts::FRAC_1_SQRT_2 * (radius + gap);
        let (dx, dy) = (d + half[0], d + half[1]);
        let (rx, ry) = (radius + gap + half[0], radius + gap + half[1]);
        let places = [[0.0, -ry], [dx, -dy], [rx, 0.0], [-dx, -dy], [-rx, 0.0], [dx, dy], [0.0, ry], [-dx, dy]];
        // (how far the box centred at `c` stands off the point `o`)
        let off = |c: [f32; 2], o: [f32; 2]| {
            (((c[0] - o[0]).abs() - half[0]).max(0.0)).hypot(((c[1] - o[1]).abs() - half[1]).max(0.0))
        };
        // (a place pushed back inside the view may stand on the point)
        let on_point = |c: [f32; 2]| off(c, anchor) < radius;
        // (and off the view's other points, where a place is: the gyro's two noses
        // start as one and part slowly)
        let on_another =
            |c: [f32; 2]| dots.iter().any(|&(o, r)| (o[0] - anchor[0]).hypot(o[1] - anchor[1]) > 0.5 && off(c, o) < r);
        let mut candidates: Vec<(usize, [f32; 2])> =
            places.iter().map(|&o| self.at(o)).enumerate().filter(|&(_, c)| self.clear(c) && !on_point(c)).collect();
        if candidates.iter().any(|&(_, c)| !on_another(c)) {
            candidates.retain(|&(_, c)| !on_another(c));
        }
        let near = inks_near(inks, candidates.iter().map(|(_, c)| *c), half);
        let cost = |&(k, c): &(usize, [f32; 2])| {
            ink_under(&near, c, half) + PLACE_COST * k as f32 * line
                - if before == Some(k as f32) { POINT_STAY * line } else { 0.0 }
        };
        let (k, c) = candidates.iter().min_by(|a, b| cost(a).total_cmp(&cost(b))).copied().ok_or(places[0])?;
        Ok((k, [c[0] - anchor[0], c[1] - anchor[1]]))
    }

    /// A label at `px` moved, where it covers another, down or up by whole lines (at
    /// most three) to the nearest place clear of the others and off its line, else
    /// clear of the others; failing that, just past an avoided box it covers, on its
    /// nearer side; failing that, to the nearest clear place within six lines up or
    /// down and two of its widths across (in a small picture with large text, the
    /// exponential map's "φ = log R" found the colour key above it, the half-turn's
    /// label below and the "y" a third of a pixel into the last line down, and lay
    /// over them); and where none is clear, left where it is.
    fn moved_clear(&self, px: [f32; 2], line: f32) -> [f32; 2] {
        let moves =
            [0.0, 1.0, -1.0, 2.0, -2.0, 3.0, -3.0].map(|k| [px[0], (px[1] + k * line).clamp(self.top, self.bottom)]);
        let down_or_up = moves
            .into_iter()
            .find(|&c| self.clear(c) && self.off_line(c))
            .or_else(|| moves.into_iter().find(|&c| self.clear(c)));
        let across = || {
            self.boxes.iter().filter(|b| self.covers(px, b)).find_map(|(o, h)| {
                let mut sides = [o[0] + h[0] + self.half[0], o[0] - h[0] - self.half[0]].map(|x| [x, px[1]]);
                sides.sort_by(|a, b| (a[0] - px[0]).abs().total_cmp(&(b[0] - px[0]).abs()));
                sides.into_iter().find(|&c| (self.left..=self.right).contains(&c[0]) && self.clear(c))
            })
        };
        let farther = || {
            let mut places: Vec<[f32; 2]> = (-6..=6)
                .flat_map(|k| (-4..=4).map(move |j| (j as f32 * self.half[0], k as f32 * line)))
                .map(|(dx, dy)| self.clamp([px[0] + dx, px[1] + dy]))
                .collect();
            let from = |c: &[f32; 2]| (c[0] - px[0]).hypot(c[1] - px[1]);
            places.sort_by(|a, b| from(a).total_cmp(&from(b)));
            places.into_iter().find(|&c| self.clear(c))
        };
        let c = down_or_up.or_else(across).or_else(farther).unwrap_or(px);
        [c[0], c[1].clamp(self.top, self.bottom)]
    }
}

/// Where [`placed`] put each label that names a line or a point on the frame before,
/// for a sequence of frames (an animation, the window): such a label keeps its place
/// along its line unless another is better by [`STAY`] lines' length of drawn line
/// under it (round its point, by three quarters of a line), and glides to a new one,
/// [`GLIDE`] of the way a frame (at most [`GLIDE_MAX`] lines), rather than jumping
/// there. Without it, an animated rig's labels jumped back and forth between places
/// of about the same cost.
#[derive(Debug, Clone, Default)]
pub struct Memory {
    /// (view, the label's count among the view's labels that name a line) → the
    /// place it chose, (slide, away) in lines, and its offset from its anchor as
    /// shown, in pixels
    chosen: std::collections::HashMap<(usize, usize), Kept>,
    /// (view, the first word of a label that names a point, how many of the view's
    /// such labels before it begin with it) → the place round its point it chose (its
    /// rank in the eight, 0) and its offset from the point as shown, in pixels: the
    /// last frame's labels only
    points: std::collections::HashMap<(usize, String, usize), Kept>,
    /// The scene's title and the views' rectangles they were chosen in: in another
    /// scene or preset, or another shape of picture (a window resized), the labels
    /// start afresh rather than glide in from the places of other labels.
    chosen_in: (String, Vec<[f32; 4]>),
    /// Whether a label was shown short of its place on the last frame.
    gliding: bool,
}

impl Memory {
    /// Whether a label is still on its way to its place: a window that draws only on
    /// change has to draw another frame (a label moved by the last edit would stop
    /// halfway).
    #[must_use]
    pub fn is_gliding(&self) -> bool {
        self.gliding
    }
}

/// A label's place in [`Memory`]: (slide, away) in lines, and its offset as shown.
type Kept = ((f32, f32), [f32; 2]);

/// The share of the way from the place a label was shown on the frame before to the
/// place it chose that it is shown at (see [`Memory`]), [`GLIDE_MAX`] lines at most:
/// most of the way in five frames, from a place up to three lines off.
pub const GLIDE: f32 = 0.3;

/// The furthest a label glides in a frame, in line heights (see [`GLIDE`]).
pub const GLIDE_MAX: f32 = 0.75;

/// How much better, in line heights of drawn line under it, another place must be
/// for a label that names a line to leave the place it had on the frame before (see
/// [`Memory`]).
pub const STAY: f32 = 2.0;

/// What each place round a point after the first (above it) costs a label that names
/// the point, in line heights of drawn line under it: ties go above, then to the right.
const PLACE_COST: f32 = 0.1;

/// [`STAY`] for a label that names a point: such a label is short (`q`), and a place
/// round its point is a few lines long at most, so two lines of line under it kept
/// `q` on its fiber, crossed twice, where the place beside it was clear.
const POINT_STAY: f32 = 0.75;

/// The offset to show a label at on this frame, on its way from `was` (the frame
/// before's, if any) to `target`: [`GLIDE`] of the way, at most [`GLIDE_MAX`] lines of
/// `line` pixels, the rest of it once within half a pixel.
fn glide(target: [f32; 2], was: Option<[f32; 2]>, line: f32) -> [f32; 2] {
    was.map_or(target, |was| {
        let d = [target[0] - was[0], target[1] - was[1]];
        let far = d[0].hypot(d[1]);
        let by = (GLIDE * far).min(GLIDE_MAX * line) / far.max(1e-6);
        if far <= 0.5 { target } else { [was[0] + by * d[0], was[1] + by * d[1]] }
    })
}

/// How far, in line heights, a label that names a line may slide along it to keep
/// off the picture's lines (see [`placed`]); the order breaks ties.
const SLIDES: [f32; 13] = [0.0, 0.5, -0.5, 1.0, -1.0, 1.5, -1.5, 2.0, -2.0, 2.5, -2.5, 3.0, -3.0];

/// What a pixel of slide costs, in pixels of another line under the label: a slide
/// of two lines (36 px at 1280×720) is worth taking off a ring that crosses it (about
/// 25 px of ring), not off a corner.
const SLIDE_COST: f32 = 0.25;

/// A sphere of `radius` at `at` as `view_proj` projects it into `r`: its centre and
/// its radius on the screen, in pixels (its outline as wide as its radius square to
/// the eye of `camera`); a centre behind the camera is far off the picture.
fn disc(r: &super::ViewRect, view_proj: &glam::Mat4, camera: &Camera, at: glam::DVec3, radius: f64) -> ([f32; 2], f32) {
    let Some(c) = r.project(view_proj, at) else { return ([f32::INFINITY; 2], 0.0) };
    let side = (at - camera.eye).cross(glam::DVec3::Z).try_normalize().unwrap_or(glam::DVec3::X);
    (c, r.project(view_proj, at + side * radius).map_or(0.0, |e| (e[0] - c[0]).hypot(e[1] - c[1])))
}

/// A piece of a drawn line on the screen: its ends in target pixels and how much it
/// counts (its opacity).
type Ink = ([f32; 2], [f32; 2], f32);

/// The lines drawn in view `k` of `scene` (circles as 64-gons, polylines, arrows,
/// the edges of meshes at a quarter, since text over a filled surface reads and a
/// mesh has edges everywhere, a point as a short stroke across its centre), projected
/// through `view_proj` into the rectangle `r`; pieces with an end behind the camera
/// are left out. A tube wider than 3 px on the screen (seen from `camera`) counts a
/// third more for each pixel more, up to three times.
fn ink(scene: &Scene, k: usize, r: &super::ViewRect, view_proj: &glam::Mat4, camera: &Camera) -> Vec<Ink> {
    use glam::DVec3;
    let mut out = Vec::new();
    let project = |p: DVec3| r.project(view_proj, p);
    // how much a tube of `radius` at `at` counts for its width: as one line up to 3 px
    // across, as up to three where wider (text over a fat arrow hides more of it)
    let wide = |at: DVec3, radius: f64| (2.0 * disc(r, view_proj, camera, at, radius).1 / 3.0).clamp(1.0, 3.0);
    // the pieces between consecutive projected points (each projected once), where
    // both ends are in front of the camera
    fn run(
        out: &mut Vec<Ink>,
        project: impl Fn(DVec3) -> Option<[f32; 2]>,
        points: impl Iterator<Item = DVec3>,
        alpha: u8,
        wide: f32,
    ) {
        let mut last = None;
        for p in points {
            let now = project(p);
            if let (Some(a), Some(b)) = (last, now) {
                out.push((a, b, f32::from(alpha) / 255.0 * wide));
            }
            last = now;
        }
    }
    for layer in scene.layers.iter().filter(|l| l.view == scene.views[k].name) {
        match &layer.content {
            Content::Circles(circles) => {
                for c in circles {
                    run(&mut out, project, c.sample(64).into_iter(), c.color.0[3], wide(c.center, c.tube_radius));
                }
            }
            Content::Polylines(lines) => {
                for l in lines {
                    // (of a fading line, the part that shows)
                    let at = l.points.get(l.points.len() / 2).copied().unwrap_or_default();
                    run(&mut out, project, l.seen().into_iter(), l.color.0[3], wide(at, l.tube_radius));
                }
            }
            Content::Arrows(arrows) => {
                for a in arrows {
                    let wide = wide(a.origin + a.vector * 0.5, a.tube_radius);
                    run(&mut out, project, [a.origin, a.origin + a.vector].into_iter(), a.color.0[3], wide);
                }
            }
            Content::Points(points) => {
                for p in points {
                    let across = DVec3::new(p.radius, 0.0, 0.0);
                    run(&mut out, project, [p.position - across, p.position + across].into_iter(), p.color.0[3], 1.0);
                }
            }
            Content::Mesh(m) => {
                let at: Vec<_> = m.world_positions().into_iter().map(project).collect();
                for t in &m.triangles {
                    for e in 0..3 {
                        let ends = (
                            at.get(t[e] as usize).copied().flatten(),
                            at.get(t[(e + 1) % 3] as usize).copied().flatten(),
                        );
                        if let (Some(a), Some(b)) = ends {
                            out.push((a, b, f32::from(m.color.0[3] / 4) / 255.0));
                        }
                    }
                }
            }
            Content::Labels(_) => {}
        }
    }
    out
}

/// The pieces of `inks` that meet the box of half extents `half` about some of
/// `centres` (the places a label may take), so that each place is measured against
/// those alone.
fn inks_near(inks: &[Ink], centres: impl Iterator<Item = [f32; 2]>, half: [f32; 2]) -> Vec<Ink> {
    let (mut lo, mut hi) = ([f32::INFINITY; 2], [f32::NEG_INFINITY; 2]);
    for c in centres {
        (lo, hi) = (
            [lo[0].min(c[0] - half[0]), lo[1].min(c[1] - half[1])],
            [hi[0].max(c[0] + half[0]), hi[1].max(c[1] + half[1])],
        );
    }
    inks.iter().copied().filter(|&(a, b, _)| clipped_length(a, b, lo, hi) > 0.0).collect()
}

/// The length of `inks` inside the box of half extents `half` about `c`, each piece
/// counted by its weight: how much of the picture's lines a label there would cover.
fn ink_under(inks: &[Ink], c: [f32; 2], half: [f32; 2]) -> f32 {
    let (lo, hi) = ([c[0] - half[0], c[1] - half[1]], [c[0] + half[0], c[1] + half[1]]);
    inks.iter().map(|&(a, b, weight)| weight * clipped_length(a, b, lo, hi)).sum()
}

/// The length of the part of the segment from `a` to `b` inside the box from `lo` to
/// `hi` (Liang–Barsky clipping).
fn clipped_length(a: [f32; 2], b: [f32; 2], lo: [f32; 2], hi: [f32; 2]) -> f32 {
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    for axis in 0..2 {
        let d = b[axis] - a[axis];
        if d.abs() < 1e-9 {
            if a[axis] < lo[axis] || a[axis] > hi[axis] {
                return 0.0;
            }
            continue;
        }
        let (ta, tb) = ((lo[axis] - a[axis]) / d, (hi[axis] - a[axis]) / d);
        t0 = t0.max(ta.min(tb));
        t1 = t1.min(ta.max(tb));
    }
    if t1 <= t0 { 0.0 } else { (t1 - t0) * (b[0] - a[0]).hypot(b[1] - a[1]) }
}

/// Where the centre of a label `half` (half width, half height, pixels) anchored at
/// `anchor` goes to stand at least `gap` pixels clear of the line through `through`
/// that runs along the unit `dir` on the screen (y down): on the side the anchor is
/// on, moved square to the line no further than it takes; from an anchor on the line
/// (within half a pixel), to the right of a line that runs up or down and above one
/// that runs across.
///
/// ```
/// # use versor::render::labels::beside;
/// let (half, gap) = ([30.0, 9.0], 2.0);
/// // on a vertical line: its left edge 2 px right of it
/// assert_eq!(beside([100.0, 50.0], [100.0, 0.0], [0.0, 1.0], half, gap), [132.0, 50.0]);
/// // on a horizontal line: its bottom edge 2 px above it
/// assert_eq!(beside([100.0, 50.0], [0.0, 50.0], [-1.0, 0.0], half, gap), [100.0, 39.0]);
/// // 5 px below one: moved on down, to 2 px below it
/// assert_eq!(beside([100.0, 55.0], [0.0, 50.0], [1.0, 0.0], half, gap), [100.0, 61.0]);
/// // clear of it already: left where it is
/// assert_eq!(beside([100.0, 80.0], [0.0, 50.0], [1.0, 0.0], half, gap), [100.0, 80.0]);
/// ```
#[must_use]
pub fn beside(anchor: [f32; 2], through: [f32; 2], dir: [f32; 2], half: [f32; 2], gap: f32) -> [f32; 2] {
    sides(anchor, through, dir, half, gap)[0]
}

/// [`beside`]'s place, then the place as near on the line's other side (where the
/// anchor's own side has no room).
fn sides(anchor: [f32; 2], through: [f32; 2], dir: [f32; 2], half: [f32; 2], gap: f32) -> [[f32; 2]; 2] {
    let n = [-dir[1], dir[0]];
    let off = offset(anchor, through, n);
    // the anchor's side; from on the line, right before up (a line at 45° goes to
    // the lower right)
    let flip = if off.abs() >= 0.5 { off < 0.0 } else { n[0] - 0.9 * n[1] < 0.0 };
    // (the anchor's offset towards a side, none within half a pixel of the line)
    let off = if off.abs() >= 0.5 { off } else { 0.0 };
    let on = |n: [f32; 2], off: f32| {
        let by = (reach(half, n) + gap - off).max(0.0);
        [anchor[0] + n[0] * by, anchor[1] + n[1] * by]
    };
    let (n, off) = if flip { ([-n[0], -n[1]], -off) } else { (n, off) };
    [on(n, off), on([-n[0], -n[1]], -off)]
}

/// How far `p` is from the line through `through` square to it, along its unit normal
/// `n` (signed: positive on `n`'s side).
fn offset(p: [f32; 2], through: [f32; 2], n: [f32; 2]) -> f32 {
    n[0] * (p[0] - through[0]) + n[1] * (p[1] - through[1])
}

/// How far a label `half` (half width, half height) reaches from its centre along the
/// unit `n`: the least offset from a line square to `n` that keeps it off the line.
fn reach(half: [f32; 2], n: [f32; 2]) -> f32 {
    half[0] * n[0].abs() + half[1] * n[1].abs()
}

/// The card `[x0, y0, x1, y1]` (pixels) that [`draw`] puts the scene's colour key on,
/// in the main view's top-left corner, for text `px` high that `width` measures; `None`
/// when the scene has no key.
fn legend_card(scene: &Scene, layout: &Layout, px: f32, width: impl Fn(&str) -> f32) -> Option<[f32; 4]> {
    let main = layout.rects[0];
    (!scene.legend.is_empty()).then(|| {
        let widest = scene.legend.iter().map(|(t, _)| width(t)).fold(0.0, f32::max);
        let (x0, y0) = (main.x + px * 0.4, main.y + px * 0.3);
        [x0, y0, x0 + widest + px * 0.6, y0 + px * (0.4 + 1.25 * scene.legend.len() as f32)]
    })
}

/// The text [`draw`] writes over the picture besides the labels, laid out once for
/// writing it and for the labels to keep off.
struct Fixed {
    /// The card of the colour key, `[x0, y0, x1, y1]` (see [`legend_card`]).
    card: Option<[f32; 4]>,
    /// The insets' titles.
    titles: Vec<Written>,
    /// The lines of the scene's notes along the bottom.
    notes: Vec<Written>,
}

impl Fixed {
    /// The key, titles and notes of `scene` laid out as `layout` lays out its views,
    /// for text `px` high that `width` measures in lines `height` tall.
    fn new(scene: &Scene, layout: &Layout, px: f32, width: impl Fn(&str) -> f32, height: f32) -> Self {
        Self {
            card: legend_card(scene, layout, px, &width),
            titles: inset_titles(scene, layout, px, &width, height),
            notes: note_lines(scene, layout, px, &width, height),
        }
    }

    /// What the labels keep off, `[x0, y0, x1, y1]` in pixels: the key's card (top
    /// left, so that the circles running through the corner do not cross it), the
    /// insets' titles (the belt trick's "q at |x| = 4.5", at its inset's top edge, lay
    /// over "q(t) and −q(t) on S³" in the window) and the notes (in a small picture the
    /// rig's roll label stood on the two lines of the out-of-lock demonstration's note).
    fn kept_clear(&self) -> Vec<[f32; 4]> {
        self.card.into_iter().chain(self.titles.iter().chain(&self.notes).map(|t| t.covers)).collect()
    }
}

/// A line of text that [`draw`] writes where no label may stand: an inset's title or
/// a line of the scene's notes.
struct Written {
    text: String,
    /// Its top-left corner, pixels.
    at: (f32, f32),
    /// Its size, pixels: smaller where its room is too narrow for it (as the window
    /// does).
    px: f32,
    /// The box it covers, `[x0, y0, x1, y1]`.
    covers: [f32; 4],
}

impl Written {
    /// `text` at `at`, `size` pixels high, for text `px` high that `width` measures in
    /// lines `height` tall.
    fn new(text: &str, at: (f32, f32), size: f32, (px, width, height): (f32, impl Fn(&str) -> f32, f32)) -> Self {
        let scale = size / px;
        let covers = [at.0, at.1, at.0 + width(text) * scale, at.1 + height * scale];
        Self { text: text.to_owned(), at, px: size, covers }
    }
}

/// The inset views' titles as [`draw`] writes them, for text `px` high that `width`
/// measures in lines `height` tall.
fn inset_titles(scene: &Scene, layout: &Layout, px: f32, width: impl Fn(&str) -> f32, height: f32) -> Vec<Written> {
    scene
        .views
        .iter()
        .zip(&layout.rects)
        .skip(1)
        .filter(|(_, r)| !r.is_empty())
        .map(|(view, r)| {
            let room = r.w - px * 0.8;
            let fit = (room / (width(&view.title) * 0.9)).min(1.0);
            let size = (px * 0.9 * fit).max(8.0);
            Written::new(&view.title, (r.x + px * 0.4, r.y + px * 0.3), size, (px, &width, height))
        })
        .collect()
}

/// The lines of the scene's notes (what the picture is at this moment: the belt
/// trick's turn and q, what gimbal lock leaves undetermined) as [`draw`] writes them,
/// up from the bottom of the main view in the room left of the insets, smaller or
/// wrapped where a line would not fit; for text `px` high that `width` measures in
/// lines `height` tall.
fn note_lines(scene: &Scene, layout: &Layout, px: f32, width: impl Fn(&str) -> f32, height: f32) -> Vec<Written> {
    let main = layout.rects[0];
    let (room_w, room_h) = main.room();
    let room = room_w - px * 1.4;
    let mut bottom = main.y + room_h - px * 0.3;
    let mut out = Vec::new();
    for note in scene.notes.iter().rev() {
        let (scale, lines) = fit_note(note, room, &width);
        let size = px * scale;
        for line in lines.iter().rev() {
            bottom -= size * 1.3;
            out.push(Written::new(line, (main.x + px * 0.7, bottom), size, (px, &width, height)));
        }
    }
    out
}

/// Draws the scene's labels (placed by [`placed`]), its legend (top left), its notes
/// (bottom left) and the inset titles over `img`,
/// laid out as [`Layout`] lays the views out on an image of its size, in `theme`'s
/// colours; with the `memory` of the frames before, for an animation's frames.
pub fn draw(img: &mut image::RgbaImage, scene: &Scene, camera: &Camera, theme: Theme, memory: Option<&mut Memory>) {
    let Ok(font) = FontRef::try_from_slice(FONT) else { return };
    let (w, h) = img.dimensions();
    let layout = Layout::new(&scene.views, w, h);
    let px = text_px(w, h);
    let scaled = font.as_scaled(PxScale::from(px));
    let width = |t: &str| t.chars().map(|c| scaled.h_advance(scaled.glyph_id(c))).sum::<f32>();
    let height = scaled.ascent() - scaled.descent();
    let fixed = Fixed::new(scene, &layout, px, width, height);
    let write = |img: &mut image::RgbaImage, t: &Written| {
        let style = Style { px: t.px, centred: false, rgb: theme.plain_text_rgb(), halo: theme.halo_rgb() };
        draw_text(img, &font, &t.text, t.at, style);
    };
    // the insets' titles, then the labels clear of them, the key and the notes
    for t in &fixed.titles {
        write(img, t);
    }
    for p in placed(scene, camera, &layout, width, px * 1.15, &fixed.kept_clear(), memory) {
        let style = Style { px, centred: true, rgb: theme.text_rgb(p.label.color), halo: theme.halo_rgb() };
        draw_text(img, &font, &p.label.text, (p.px[0], p.px[1]), style);
    }
    // the scene's notes along the bottom
    for t in &fixed.notes {
        write(img, t);
    }
    // the colour key on its card, top left
    if let Some([x0, y0, x1, y1]) = fixed.card {
        for y in (y0.max(0.0) as u32)..(y1.min(h as f32) as u32) {
            for x in (x0.max(0.0) as u32)..(x1.min(w as f32) as u32) {
                let p = img.get_pixel_mut(x, y);
                for (channel, c) in p.0.iter_mut().zip(theme.card_rgb()) {
                    *channel = (f32::from(*channel) * 0.3 + f32::from(c) * 0.7).round() as u8;
                }
            }
        }
        for (k, (text, color)) in scene.legend.iter().enumerate() {
            let at = (x0 + px * 0.3, y0 + px * (0.2 + 1.25 * k as f32));
            let style = Style { px, centred: false, rgb: theme.text_rgb(*color), halo: theme.halo_rgb() };
            draw_text(img, &font, text, at, style);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::SceneDoc;

    /// The picture the placement tests lay labels out on, and its line height.
    const PICTURE: (u32, u32) = (1280, 720);
    const LINE: f32 = 18.0;

    /// Text measured at 9 px a character.
    fn width(t: &str) -> f32 {
        9.0 * t.chars().count() as f32
    }

    /// The gimbal rig in Euler sequence `seq`, playing `demo`.
    fn rig(seq: &str, demo: &str) -> SceneDoc {
        let mut doc = SceneDoc::new(crate::scene::SceneName::Gimbal);
        doc.set(&format!("gimbal.sequence=\"{seq}\"")).unwrap();
        doc.set(&format!("gimbal.demo=\"{demo}\"")).unwrap();
        doc
    }

    #[test]
    fn the_font_loads_and_text_changes_pixels_where_it_is_drawn() {
        let font = FontRef::try_from_slice(FONT).unwrap();
        let mut img = image::RgbaImage::from_pixel(200, 60, image::Rgba([0, 0, 0, 255]));
        draw_text(
            &mut img,
            &font,
            "q and −q",
            (100.0, 30.0),
            Style { px: 20.0, centred: true, rgb: [255, 255, 255], halo: [10, 10, 14] },
        );
        let lit = |x0: u32, x1: u32| {
            (x0..x1).flat_map(|x| (0..60).map(move |y| (x, y))).filter(|&(x, y)| img.get_pixel(x, y).0[0] > 128).count()
        };
        assert!(lit(60, 140) > 40, "the text is in the middle");
        assert_eq!(lit(0, 30) + lit(170, 200), 0, "and nowhere else");
    }

    #[test]
    fn labels_stay_inside_their_view_and_apart_by_whole_lines() {
        use crate::scene::{SceneName, build};
        let ((w, h), line) = (PICTURE, LINE);
        let mut moved = 0;
        let mut docs: Vec<SceneDoc> = SceneName::ALL.into_iter().map(SceneDoc::new).collect();
        docs.extend(crate::scene::params::PRESETS.iter().map(|p| SceneDoc::load(p.name).unwrap()));
        // (from the identity, −q runs to the S³ inset's edge)
        let mut line_turn = SceneDoc::new(SceneName::ExpMap);
        line_turn.set("exp-map.start_deg=[0, 0, 0]").unwrap();
        docs.push(line_turn);
        for doc in docs {
            for t in [0.0, 1.0, 2.0, 2.5, 4.0, 6.0] {
                let scene = build(&doc, t);
                let layout = Layout::new(&scene.views, w, h);
                let camera = Camera::for_view(&scene.views[0]);
                let apart = placed(&scene, &camera, &layout, width, line, &[], None);
                let anchors = placed(&scene, &camera, &layout, |_| 0.0, 0.0, &[], None);
                assert_eq!(apart.len(), anchors.len());
                for (i, (a, p)) in apart.iter().zip(&anchors).enumerate() {
                    // inside its view across, moved there only if it had to be
                    let (r, half) = (layout.rects[a.view], width(&a.label.text) * 0.5 + line * 0.2);
                    assert!(a.px[0] - half >= r.x - 1e-3 && a.px[0] + half <= r.x + r.w + 1e-3, "{:?}", a.label.text);
                    let at_edge = (a.px[0] - half - r.x).abs() < 1e-3 || (a.px[0] + half - r.x - r.w).abs() < 1e-3;
                    // (one beside its line or its point starts off its anchor: see the
                    // next tests)
                    let beside = a.label.along.is_some() || a.label.point_radius.is_some();
                    assert!(a.px[0] == p.px[0] || at_edge || beside, "{:?} moved across", a.label.text);
                    // and down or up only by whole lines
                    let dy = (a.px[1] - p.px[1]) / line;
                    assert!(beside || dy == dy.round() && dy.abs() <= 3.0, "{:?}", a.label.text);
                    moved += usize::from(dy != 0.0 && !beside);
                    // (a point's label that is not above or below it)
                    moved += usize::from(a.label.point_radius.is_some() && a.px[0] != p.px[0]);
                    // and clear of every label before it, where three lines were enough
                    for b in &apart[..i] {
                        let apart_x = (a.px[0] - b.px[0]).abs() >= (width(&a.label.text) + width(&b.label.text)) * 0.5;
                        let apart_y = (a.px[1] - b.px[1]).abs() >= line - 1e-3;
                        assert!(
                            apart_x || apart_y || dy.abs() == 3.0,
                            "{:?} t = {t}: {:?} covers {:?}",
                            doc.scene,
                            a.label.text,
                            b.label.text
                        );
                    }
                }
            }
        }
        // (the exponential map's φ meets its half-turn's label)
        assert!(moved > 0, "no label met another");
    }

    #[test]
    fn a_label_for_a_point_stands_just_outside_it_and_nearer_it_than_other_points() {
        use crate::scene::{SceneName, build};
        let ((w, h), line) = (PICTURE, LINE);
        let mut line_turn = SceneDoc::new(SceneName::ExpMap);
        line_turn.set("exp-map.start_deg=[0, 0, 0]").unwrap();
        let docs = [
            SceneDoc::new(SceneName::ExpMap),
            line_turn,
            SceneDoc::load("belt-trick").unwrap(),
            SceneDoc::load("gimbal-lock-ypr").unwrap(),
            SceneDoc::load("euler-vs-slerp").unwrap(),
            SceneDoc::load("gyro-drift").unwrap(),
        ];
        let (mut checked, mut nearer_another) = (0, Vec::new());
        for doc in &docs {
            for t in (0..24).map(|k| f64::from(k) * 0.5) {
                let scene = build(doc, t);
                let layout = Layout::new(&scene.views, w, h);
                let camera = Camera::for_view(&scene.views[0]);
                for p in placed(&scene, &camera, &layout, width, line, &[], None) {
                    let Some(radius) = p.label.point_radius else { continue };
                    let rect = layout.rects[p.view];
                    let cam = if p.view == 0 { camera } else { Camera::for_view(&scene.views[p.view]) };
                    let vp = rect.view_proj(&cam);
                    // a point as a disc on the screen: its centre, and its radius as the
                    // longest of its radii along the world's axes
                    let disc = |at: glam::DVec3, r: f64| {
                        let c = rect.project(&vp, at)?;
                        let reach = [glam::DVec3::X, glam::DVec3::Y, glam::DVec3::Z]
                            .iter()
                            .filter_map(|&u| rect.project(&vp, at + u * r))
                            .map(|e| (e[0] - c[0]).hypot(e[1] - c[1]))
                            .fold(0.0f32, f32::max);
                        Some((c, reach))
                    };
                    // how far the text's box stands off a disc (below 0: on it)
                    let half = [width(&p.label.text) * 0.5, line * 0.5];
                    let off = |(c, r): ([f32; 2], f32)| {
                        let gx = ((c[0] - p.px[0]).abs() - half[0]).max(0.0);
                        let gy = ((c[1] - p.px[1]).abs() - half[1]).max(0.0);
                        gx.hypot(gy) - r
                    };
                    let own = off(disc(p.label.position, radius).unwrap());
                    let what = format!("{:?} t = {t}: {:?}", doc.scene, p.label.text);
                    assert!(own > -1.0, "{what} on its point ({own} px)");
                    assert!(own < line * 0.6, "{what} {own} px off its point");
                    // the other points drawn in its view (not a surface drawn as one: the
                    // exponential map's ball)
                    let others = scene
                        .layers
                        .iter()
                        .filter(|l| l.view == scene.views[p.view].name)
                        .filter_map(|l| if let Content::Points(ps) = &l.content { Some(ps) } else { None })
                        .flatten()
                        .filter(|o| o.radius < 1.0 && (o.position - p.label.position).length() > 1e-9)
                        .filter_map(|o| disc(o.position, o.radius));
                    if let Some(nearer) = others.map(off).filter(|&d| d < own).reduce(f32::min) {
                        assert!(nearer > -1.0, "{what} on another point ({nearer:.1} px)");
                        nearer_another.push(format!("{what}: {own:.1} px off its point, {nearer:.1} off another"));
                    }
                    checked += 1;
                }
            }
        }
        assert!(checked >= 200, "{checked} labels checked");
        // (5 of 365, the gyro's noses as they part among them, and none on another
        // point; lifted 1.6 lines above their points, about as they stood before, 44,
        // 25 of them on another: "φ = log R" on the point of the vectors added at 2.5 s,
        // as the README's picture showed it, and the half-turns' labels over φ)
        assert!(nearer_another.len() * 20 <= checked, "{} of {checked}: {nearer_another:#?}", nearer_another.len());
        assert!(!nearer_another.iter().any(|m| m.starts_with("ExpMap t = 2.5: \"φ = log R\"")), "{nearer_another:#?}");
    }

    #[test]
    fn a_label_stands_beside_the_line_it_names_on_its_anchors_side() {
        use crate::scene::build;
        let ((w, h), line) = (PICTURE, LINE);
        let mut checked = 0;
        let mut outside = 0;
        let mut across = 0;
        let a_to_b = |a: [f32; 2], b: [f32; 2]| (b[0] - a[0]).hypot(b[1] - a[1]);
        // the rig's angles beside their axles, and Euler vs slerp's two paths' names
        // beside their paths
        for (seq, demo) in [
            ("ZYX", "into-lock"),
            ("zxz", "into-lock"),
            ("XYZ", "interpolate"),
            ("yxy", "interpolate"),
            ("ZYX", "out-of-lock"),
            ("xzx", "out-of-lock"),
        ] {
            let doc = rig(seq, demo);
            for t in [0.0, 1.5, 3.0, 4.5, 6.0, 8.0] {
                let scene = build(&doc, t);
                let layout = Layout::new(&scene.views, w, h);
                let camera = Camera::for_view(&scene.views[0]);
                for p in placed(&scene, &camera, &layout, width, line, &[], None) {
                    let Some(axle) = p.label.along else { continue };
                    // the axle on the screen, in the label's own view (an inset's seen
                    // from where it stands)
                    let rect = layout.rects[p.view];
                    let vp = if p.view == 0 {
                        rect.view_proj(&camera)
                    } else {
                        rect.view_proj(&Camera::for_view(&scene.views[p.view]))
                    };
                    let project = |x| rect.project(&vp, x).unwrap();
                    let (a, b) = (project(axle.point), project(axle.point + axle.direction));
                    let half = [width(&p.label.text) * 0.5, line * 0.5];
                    // every corner of the label's box on one side of it
                    let side = |x: f32, y: f32| ((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0])).signum();
                    let corners = [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)]
                        .map(|(sx, sy)| side(p.px[0] + sx * half[0], p.px[1] + sy * half[1]));
                    assert!(corners.iter().all(|&c| c == corners[0]), "{seq} t = {t}: {:?} on its line", p.label.text);
                    // on the side its anchor is on, where that is off the line, unless
                    // that side has no room across its view (a mark near an inset's edge)
                    let anchor = project(p.label.position);
                    let from = ((b[0] - a[0]) * (anchor[1] - a[1]) - (b[1] - a[1]) * (anchor[0] - a[0])) / a_to_b(a, b);
                    let room =
                        |c: [f32; 2]| c[0] - half[0] >= rect.x - 1e-3 && c[0] + half[0] <= rect.x + rect.w + 1e-3;
                    let dir = [(b[0] - a[0]) / a_to_b(a, b), (b[1] - a[1]) / a_to_b(a, b)];
                    let own = beside(anchor, a, dir, [half[0] + line * 0.2, half[1]], line * 0.25);
                    if from.abs() > 2.0 && corners[0] != from.signum() {
                        assert!(!room(own) && p.view != 0, "{seq} t = {t}: {:?} across its line", p.label.text);
                        across += 1;
                    } else if from.abs() > 2.0 {
                        outside += 1;
                    }
                    checked += 1;
                }
            }
        }
        assert!(checked >= 60 && outside >= 12, "{checked} labels checked, {outside} off their line");
        // (−q's mark at the S³ inset's edge, its label over on the fiber's other side)
        assert!(across > 0 && across < outside, "{across} labels moved over their line");
    }

    #[test]
    fn a_label_that_names_a_line_mostly_keeps_off_the_rings() {
        use crate::scene::build;
        let ((w, h), line) = (PICTURE, LINE);
        let (mut checked, mut on_a_ring) = (0, Vec::new());
        for seq in ["ZYX", "XYZ", "zxz", "yxy", "ZXY", "xzx"] {
            for demo in ["into-lock", "out-of-lock", "interpolate", "none"] {
                let doc = rig(seq, demo);
                for t in [0.0, 0.7, 1.5, 2.2, 3.0, 4.5, 6.0, 8.0] {
                    let scene = build(&doc, t);
                    let layout = Layout::new(&scene.views, w, h);
                    let camera = Camera::for_view(&scene.views[0]);
                    let r = layout.rects[0];
                    let vp = r.view_proj(&camera);
                    // the rings' centrelines, finely, as points on the screen
                    let mut ring_px = Vec::new();
                    for layer in scene.layers.iter().filter(|l| l.path == "rig/rings") {
                        let Content::Circles(rings) = &layer.content else { continue };
                        for c in rings {
                            ring_px.extend(c.sample(2000).into_iter().filter_map(|x| r.project(&vp, x)));
                        }
                    }
                    for p in placed(&scene, &camera, &layout, width, line, &[], None) {
                        if p.view != 0 || p.label.along.is_none() {
                            continue;
                        }
                        let half = [width(&p.label.text) * 0.5, line * 0.5];
                        let inside =
                            |q: &&[f32; 2]| (q[0] - p.px[0]).abs() < half[0] && (q[1] - p.px[1]).abs() < half[1];
                        if ring_px.iter().any(|q| inside(&q)) {
                            on_a_ring.push(format!("{seq} {demo} t = {t}: {:?}", p.label.text));
                        }
                        checked += 1;
                    }
                }
            }
        }
        // (without the slide 318 of the 528 stood on a ring, three in five; the rest
        // now are mostly in the rig's crowded middle, where no slide of a few lines
        // finds a clear place)
        assert!(checked >= 500, "{checked} labels checked");
        assert!(on_a_ring.len() * 7 <= checked, "{} of {checked} on a ring: {on_a_ring:#?}", on_a_ring.len());
    }

    #[test]
    fn a_points_label_keeps_off_the_fat_arrow_that_ends_at_it() {
        use crate::scene::build;
        let ((w, h), line) = (PICTURE, LINE);
        // the exponential map's φ = log R, the point at the tip of the arrow φ, with
        // thin lines (the axes, the turn's path, the grey line of φ₀ + t n) all round
        // it; at 2.5 s the label stood over the arrow's shaft, which counted as one
        // thin line where it is twice as wide
        let scene = build(&SceneDoc::load("exp-map").unwrap(), 2.5);
        let layout = Layout::new(&scene.views, w, h);
        let camera = Camera::for_view(&scene.views[0]);
        let r = layout.rects[0];
        let vp = r.view_proj(&camera);
        let arrow = scene
            .layers
            .iter()
            .filter(|l| l.view == scene.views[0].name)
            .find_map(|l| match &l.content {
                Content::Arrows(a) if l.path.contains("now") => a.first().copied(),
                _ => None,
            })
            .expect("the arrow φ");
        let (a, b) = (r.project(&vp, arrow.origin).unwrap(), r.project(&vp, arrow.origin + arrow.vector).unwrap());
        let labels = placed(&scene, &camera, &layout, width, line, &[], None);
        let phi = labels.iter().find(|p| p.label.text.contains("log R") && p.view == 0).expect("its label");
        let half = [width(&phi.label.text) * 0.5, line * 0.5];
        let under = clipped_length(
            a,
            b,
            [phi.px[0] - half[0], phi.px[1] - half[1]],
            [phi.px[0] + half[0], phi.px[1] + half[1]],
        );
        assert!(under == 0.0, "{:?} at {:?} covers {under:.1} px of its arrow", phi.label.text, phi.px);
    }

    #[test]
    fn an_animations_labels_keep_their_places_from_frame_to_frame() {
        use crate::scene::build;
        let (w, h) = PICTURE;
        for name in ["euler-vs-slerp", "gimbal-lock-ypr"] {
            let doc = SceneDoc::load(name).unwrap();
            // how often a label that names a line or a point moves 20 px or more in a
            // frame of 30 fps, against where its anchor moves, over ten seconds
            let jumps = |mut memory: Option<Memory>| {
                // (each label's view and whether it names a line, and its offset)
                let mut last: Vec<((usize, bool), [f32; 2])> = Vec::new();
                let (mut jumps, mut seen) = (0, 0);
                for f in 0..300 {
                    let scene = build(&doc, f64::from(f) / 30.0);
                    let layout = Layout::new(&scene.views, w, h);
                    let camera = Camera::for_view(&scene.views[0]);
                    let at = placed(&scene, &camera, &layout, width, 20.7, &[], memory.as_mut());
                    let anchors = placed(&scene, &camera, &layout, |_| 0.0, 0.0, &[], None);
                    // (each with its view and kind: where ±q's point leaves the view its
                    // label gives way to the mark's, which is another label)
                    let offsets: Vec<_> = at
                        .iter()
                        .zip(&anchors)
                        .filter(|(a, _)| a.label.along.is_some() || a.label.point_radius.is_some())
                        .map(|(a, b)| ((a.view, a.label.along.is_some()), [a.px[0] - b.px[0], a.px[1] - b.px[1]]))
                        .collect();
                    let same = offsets.len() == last.len() && offsets.iter().zip(&last).all(|(o, l)| o.0 == l.0);
                    if same {
                        for ((_, o), (_, l)) in offsets.iter().zip(&last) {
                            jumps += usize::from((o[0] - l[0]).hypot(o[1] - l[1]) >= 20.0);
                            seen += 1;
                        }
                    }
                    last = offsets;
                }
                (jumps, seen)
            };
            // and a memory of another scene, or of another shape of picture, is no
            // memory: the labels stand where they would afresh
            let scene = build(&doc, 1.0);
            let camera = Camera::for_view(&scene.views[0]);
            for (other, (ow, oh)) in [("belt-trick", (w, h)), ("gimbal-lock-ypr", (w, h)), (name, (w - 200, h))] {
                let mut memory = Memory::default();
                for t in [2.0, 4.0] {
                    let o = build(&SceneDoc::load(other).unwrap(), t);
                    let olayout = Layout::new(&o.views, ow, oh);
                    let _ = placed(&o, &Camera::for_view(&o.views[0]), &olayout, width, 20.7, &[], Some(&mut memory));
                }
                if other == name && (ow, oh) == (w, h) {
                    continue;
                }
                let layout = Layout::new(&scene.views, w, h);
                let fresh: Vec<_> =
                    placed(&scene, &camera, &layout, width, 20.7, &[], None).iter().map(|p| p.px).collect();
                let kept: Vec<_> = placed(&scene, &camera, &layout, width, 20.7, &[], Some(&mut memory))
                    .iter()
                    .map(|p| p.px)
                    .collect();
                assert_eq!(fresh, kept, "{name} after {other} at {ow}x{oh}");
            }
            // a label moved by a jump in time glides to its new place, then rests
            let mut memory = Memory::default();
            let layout = Layout::new(&scene.views, w, h);
            let _ = placed(&scene, &camera, &layout, width, 20.7, &[], Some(&mut memory));
            assert!(!memory.is_gliding(), "{name}: placed afresh, a label glides");
            let later = build(&doc, 3.5);
            let at = |m: &mut Memory| {
                placed(&later, &camera, &layout, width, 20.7, &[], Some(m)).iter().map(|p| p.px).collect::<Vec<_>>()
            };
            let first = at(&mut memory);
            assert!(memory.is_gliding(), "{name}: no label glides after a jump of 2.5 s");
            let mut frames = 1;
            while memory.is_gliding() && frames < 100 {
                let _ = at(&mut memory);
                frames += 1;
            }
            let fresh: Vec<_> = placed(&later, &camera, &layout, width, 20.7, &[], None).iter().map(|p| p.px).collect();
            assert!(frames < 40 && first != fresh, "{name}: {frames} frames to come to rest");
            let (without, seen) = jumps(None);
            let (with, _) = jumps(Some(Memory::default()));
            // (137 and 34 without, none with, of 2,079 and 1,485 label-frames, ±q's labels
            // among them; 9 and 2 with while a glide was measured from the label's place
            // on its side of its line, not from its anchor: −q's mark's label, its line
            // running down the screen, leapt over it as the line's tilt changed sides)
            assert!(
                seen >= 1000 && with * 400 <= seen,
                "{name}: {without} jumps without memory, {with} with, of {seen}"
            );
            assert!(with * 3 <= without, "{name}: {without} jumps without memory, {with} with");
        }
    }

    #[test]
    fn a_points_label_whose_number_changes_keeps_its_place_and_the_memory_stays_small() {
        use crate::scene::build;
        let (w, h) = PICTURE;
        let doc = SceneDoc::load("gyro-drift").unwrap();
        let mut memory = Memory::default();
        let (mut last, mut jumps, mut most) = (None::<[f32; 2]>, 0, 0);
        // ten seconds at 30 fps: "estimate, 12.3° off" is another text every frame
        for f in 0..300 {
            let scene = build(&doc, f64::from(f) / 30.0);
            let layout = Layout::new(&scene.views, w, h);
            let camera = Camera::for_view(&scene.views[0]);
            let at = placed(&scene, &camera, &layout, width, 20.7, &[], Some(&mut memory));
            let p = at.iter().find(|p| p.label.text.starts_with("estimate")).unwrap();
            // (from its nose as the view sees it)
            let rect = layout.rects[p.view];
            let nose = rect.project(&rect.view_proj(&camera), p.label.position).unwrap();
            let offset = [p.px[0] - nose[0], p.px[1] - nose[1]];
            if let Some(l) = last {
                jumps += usize::from((offset[0] - l[0]).hypot(offset[1] - l[1]) >= 20.0);
            }
            last = Some(offset);
            most = most.max(memory.points.len());
        }
        // (keyed by the whole text, it was placed afresh each frame, 14 jumps, and the
        // memory held a place for each text it had had)
        assert_eq!(most, 2, "the memory held {most} points' places");
        assert_eq!(jumps, 0, "the estimate's label jumped {jumps} times");
    }

    #[test]
    fn labels_stay_within_their_view_top_to_bottom() {
        use crate::scene::{SceneName, build};
        let width = |t: &str| 0.5 * 10.0 * t.chars().count() as f32;
        let mut checked = 0;
        // at 400x225 exp-map's "z" stood above the picture, pushed up off its key
        for (w, h) in [(320, 180), (400, 225), (300, 500), (640, 360)] {
            let px = text_px(w, h);
            let line = px * 1.15;
            for name in SceneName::ALL {
                for t in [0.0, 2.0, 5.0] {
                    let scene = build(&SceneDoc::new(name), t);
                    let layout = Layout::new(&scene.views, w, h);
                    let key = legend_card(&scene, &layout, px, width);
                    let camera = Camera::for_view(&scene.views[0]);
                    for p in placed(&scene, &camera, &layout, width, line, key.as_slice(), None) {
                        let r = layout.rects[p.view];
                        let (top, bottom) = (p.px[1] - line * 0.5, p.px[1] + line * 0.5);
                        assert!(
                            top >= r.y - 1e-3 && bottom <= r.y + r.h + 1e-3,
                            "{name:?} at {w}x{h}, t = {t}: {:?} from {top} to {bottom}, the view from {} to {}",
                            p.label.text,
                            r.y,
                            r.y + r.h
                        );
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 0);
    }

    #[test]
    fn labels_keep_off_the_insets_their_titles_and_the_notes_while_they_move_too() {
        use crate::scene::params::GimbalDemo;
        use crate::scene::{SceneName, build};
        let Ok(font) = FontRef::try_from_slice(FONT) else { panic!("the font loads") };
        let mut checked = 0;
        // the belt trick's "q at |x|" mark, at its inset's top edge, lay over "q(t)
        // and −q(t) on S³" in the window, and glided over it as its anchor raced along
        // the edge while q neared the pole; at 320x180 the rig's roll label stood on
        // the out-of-lock demonstration's two lines of notes; the out-of-lock rig's
        // "lost axis" ran into the S² inset in the window's 993x670 picture
        for (w, h) in [(320, 180), (993, 670), (1280, 720), (800, 800)] {
            let px = text_px(w, h);
            let scaled = font.as_scaled(PxScale::from(px));
            let width = |t: &str| t.chars().map(|c| scaled.h_advance(scaled.glyph_id(c))).sum::<f32>();
            let height = scaled.ascent() - scaled.descent();
            let line = px * 1.15;
            let scenes = [
                (SceneName::DoubleCover, GimbalDemo::None),
                (SceneName::Gimbal, GimbalDemo::IntoLock),
                (SceneName::Gimbal, GimbalDemo::OutOfLock),
                (SceneName::ExpMap, GimbalDemo::None),
            ];
            for (name, demo) in scenes {
                let mut doc = SceneDoc::new(name);
                doc.gimbal.demo = demo;
                let mut memory = Memory::default();
                for frame in 0..160 {
                    let t = f64::from(frame) / 16.0;
                    let scene = build(&doc, t);
                    let layout = Layout::new(&scene.views, w, h);
                    let camera = Camera::for_view(&scene.views[0]);
                    let fixed = Fixed::new(&scene, &layout, px, width, height);
                    let avoid = fixed.kept_clear();
                    let written: Vec<(String, [f32; 4])> =
                        fixed.titles.into_iter().chain(fixed.notes).map(|t| (t.text, t.covers)).collect();
                    // (and a label of the main view off the insets)
                    let insets: Vec<(String, [f32; 4])> = (scene.views.iter().zip(&layout.rects).skip(1))
                        .map(|(v, r)| (format!("the inset {:?}", v.title), [r.x, r.y, r.x + r.w, r.y + r.h]))
                        .collect();
                    for p in placed(&scene, &camera, &layout, width, line, &avoid, Some(&mut memory)) {
                        let half = [width(&p.label.text) * 0.5 + line * 0.2, line * 0.5];
                        let main = if p.view == 0 { &insets[..] } else { &[] };
                        for (text, [x0, y0, x1, y1]) in written.iter().chain(main) {
                            let off = p.px[0] + half[0] <= x0 + 1e-3
                                || p.px[0] - half[0] >= x1 - 1e-3
                                || p.px[1] + half[1] <= y0 + 1e-3
                                || p.px[1] - half[1] >= y1 - 1e-3;
                            assert!(
                                off,
                                "{name:?} ({demo:?}) at {w}x{h}, t = {t:.2}: {:?} over {text:?}",
                                p.label.text
                            );
                        }
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 1000, "{checked}");
    }

    #[test]
    fn labels_keep_off_the_colour_key() {
        use crate::scene::{SceneName, build};
        let width = |t: &str| 0.5 * 10.0 * t.chars().count() as f32;
        let mut checked = 0;
        // at 320x180 exp-map's key covered its "−π u, the same half-turn" label
        for (w, h) in [(320, 180), (640, 360), (1280, 720)] {
            let px = text_px(w, h);
            let line = px * 1.15;
            for name in SceneName::ALL {
                let scene = build(&SceneDoc::new(name), 2.0);
                let layout = Layout::new(&scene.views, w, h);
                let Some([x0, y0, x1, y1]) = legend_card(&scene, &layout, px, width) else { continue };
                let camera = Camera::for_view(&scene.views[0]);
                let was = placed(&scene, &camera, &layout, width, line, &[], None);
                for p in placed(&scene, &camera, &layout, width, line, &[[x0, y0, x1, y1]], None) {
                    let half = [width(&p.label.text) * 0.5 + line * 0.2, line * 0.5];
                    let off = p.px[0] + half[0] <= x0 + 1e-3
                        || p.px[0] - half[0] >= x1 - 1e-3
                        || p.px[1] + half[1] <= y0 + 1e-3
                        || p.px[1] - half[1] >= y1 - 1e-3;
                    assert!(off, "{name:?} at {w}x{h}: {:?} on the key", p.label.text);
                }
                checked += was.len();
            }
        }
        assert!(checked > 0);
    }

    #[test]
    fn labels_boxed_in_within_three_lines_find_a_clear_place_farther_off() {
        use crate::scene::{SceneName, build};
        // the exponential map in the window at UI scale 3 (a 590 × 515 picture, text
        // 20.6 px, the colour key's card and the title kept clear): "φ = log R" had
        // the card above it, the half-turn's label below and the "y" a third of a
        // pixel into its last line down, and lay over the half-turn's label
        let scene = build(&SceneDoc::new(SceneName::ExpMap), 2.0);
        let layout = Layout::new(&scene.views, 590, 515);
        let camera = Camera::for_view(&scene.views[0]);
        let (line, width) = (23.7, |t: &str| t.chars().count() as f32 * 0.52 * 20.6);
        let avoid = [[10.0, 45.0, 388.0, 157.0], [10.0, 5.0, 230.0, 40.0]];
        let labels = placed(&scene, &camera, &layout, width, line, &avoid, None);
        let boxes: Vec<([f32; 2], [f32; 2], &str)> = labels
            .iter()
            .map(|p| (p.px, [width(&p.label.text) * 0.5 + line * 0.2, line * 0.5], p.label.text.as_str()))
            .chain(avoid.iter().map(|&[x0, y0, x1, y1]| {
                ([(x0 + x1) * 0.5, (y0 + y1) * 0.5], [(x1 - x0) * 0.5, (y1 - y0) * 0.5], "the card or title")
            }))
            .collect();
        assert!(labels.iter().any(|p| p.label.text == "φ = log R"));
        for (i, a) in boxes.iter().enumerate() {
            for b in &boxes[..i] {
                let apart = (a.0[0] - b.0[0]).abs() >= a.1[0] + b.1[0] - 1e-3
                    || (a.0[1] - b.0[1]).abs() >= a.1[1] + b.1[1] - 1e-3;
                assert!(apart, "{:?} at {:?} covers {:?} at {:?}", a.2, a.0, b.2, b.0);
            }
        }
    }
}
