//! Pipelines (long-lived) and per-frame buffers.

use super::Theme;
use super::camera::Camera;
use super::layout::{Layout, ViewRect};
use super::shader_module;
use crate::scene::{Color, Content, Scene};
use bytemuck::{Pod, Zeroable};
use glam::{DVec3, Vec4};
use rayon::prelude::*;
use wgpu::util::DeviceExt;

mod cpu_splat;
mod records;
use cpu_splat::splat_keys_on_cpu;
use records::{Sight, ViewRecords};

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Globals {
    view_proj: [[f32; 4]; 4],
    eye: [f32; 4],
    light_dir: [f32; 4],
    fill_dir: [f32; 4],
    segments: [f32; 4],
    bg_top: [f32; 4],
    bg_bottom: [f32; 4],
}

/// The main view's background as the resolve composites it (shaders/resolve.wgsl).
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Backdrop {
    top: [f32; 4],
    bottom: [f32; 4],
    // x, y, width, height in pixels
    rect: [f32; 4],
}

/// One circle: 48 bytes, all the GPU needs to build its tube (40 read by the shader;
/// the first pad word holds the distance of its nearest point, for the draw order,
/// the second the points a splat takes along it: see [`Renderer::splatting`]).
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable, Debug, PartialEq)]
pub struct CircleRecord {
    center_radius: [f32; 4],
    normal_tube: [f32; 4],
    color: u32,
    lod: u32,
    pad: [u32; 2],
}

/// The segment counts [`circle_lod`] chooses from: steps of 1.5× and 1.33×, so a
/// circle takes at most that many more segments than half a pixel needs (with
/// doubling steps it took up to twice as many, 1.4× on average).
pub const LOD_MAJOR: [u32; 9] = [16, 24, 32, 48, 64, 96, 128, 192, 256];
/// Segments around a tube that [`circle_lod`] chooses from; 2 is a ribbon (see
/// [`circle_lod`]).
pub const LOD_MINOR: [u32; 7] = [RIBBON, 3, 5, 7, FAT_SIDES[0], FAT_SIDES[1], FAT_SIDES[2]];
/// The sides of a tube at least [`RIBBON_MAX_TUBE_PX`] wide: the fewest that keep its
/// outline within half a pixel of the round tube (16 up to 26 px of radius, 24 up to
/// 58), else the most. Such a tube is near the eye and large on the screen, where a
/// polygon's facets show first.
pub const FAT_SIDES: [u32; 3] = [16, 24, 32];
/// The "segments around" of a ribbon: one strip along the circle that faces the eye,
/// spans the tube's silhouette and is shaded with the round tube's normals.
pub const RIBBON: u32 = 2;
/// The widest tube, in pixels of radius, that [`circle_lod`] draws as a ribbon.
pub const RIBBON_MAX_TUBE_PX: f64 = 12.0;
/// The widest tube, in pixels of radius, that [`circle_lod`] draws as a ribbon even
/// edge-on: the fold at the tips of its outline lies within a pixel. (In the
/// window's rough picture of 10,000 fibers, a quarter of the triangles were the
/// 3-sided tubes of such circles.)
pub const RIBBON_FOLD_HIDDEN_PX: f64 = 1.0;

/// Segments along a circle and around its tube for a circle of `radius_px` and a
/// tube of `tube_px` pixels on screen whose normal makes an angle with cosine
/// `cos_view` with the line of sight: enough that the polygon stays within half a
/// pixel of the true circle, and a tube of enough sides for its width.
///
/// A tube narrower than [`RIBBON_MAX_TUBE_PX`] is a [`RIBBON`] (two triangles a
/// segment instead of a ring of six to twenty), unless the circle is seen so nearly
/// edge-on that its outline turns tighter than the tube is wide: there, at the
/// tips of the thin ellipse, a strip facing the eye folds onto itself where the
/// round tube shows its end, so the circle keeps a polygonal tube (unless the tube
/// is under [`RIBBON_FOLD_HIDDEN_PX`], the fold then within a pixel). The outline of a
/// circle of radius r seen at angle θ is an ellipse of semi-axes r and r |cos θ|,
/// whose tightest curvature radius is r cos² θ.
///
/// ```
/// use versor::render::{RIBBON, circle_lod};
/// // a circle 100 px across with a tube 1.5 px wide, face-on: 32 segments, a ribbon
/// assert_eq!(circle_lod(100.0, 1.5, 1.0), (32, RIBBON));
/// // nearly edge-on its outline turns within 1 px at the tips: a 3-sided tube
/// assert_eq!(circle_lod(100.0, 1.5, 0.1), (32, 3));
/// // unless the tube is thinner than a pixel, where the fold does not show
/// assert_eq!(circle_lod(100.0, 0.8, 0.1), (32, RIBBON));
/// // a fat tube stays a tube, of enough sides for its width
/// assert_eq!(circle_lod(100.0, 20.0, 1.0), (32, 16));
/// assert_eq!(circle_lod(100.0, 40.0, 1.0), (32, 24));
/// ```
#[must_use]
pub fn circle_lod(radius_px: f64, tube_px: f64, cos_view: f64) -> (u32, u32) {
    // an n-gon keeps a circle of radius r within half a pixel while r (1 − cos(π/n))
    // ≤ ½: the largest radius each level takes, along the circle and around the
    // tube, computed once
    fn within_half_pixel(n: u32) -> f64 {
        0.5 / (1.0 - (std::f64::consts::PI / f64::from(n)).cos())
    }
    static MAX_RADIUS_PX: std::sync::LazyLock<[f64; LOD_MAJOR.len()]> =
        std::sync::LazyLock::new(|| LOD_MAJOR.map(within_half_pixel));
    let r = radius_px.max(1.0);
    let most = LOD_MAJOR[LOD_MAJOR.len() - 1];
    let major = LOD_MAJOR.into_iter().zip(*MAX_RADIUS_PX).find(|(_, max)| r <= *max).map_or(most, |(m, _)| m);
    static MAX_TUBE_PX: std::sync::LazyLock<[f64; FAT_SIDES.len()]> =
        std::sync::LazyLock::new(|| FAT_SIDES.map(within_half_pixel));
    let tightest_px = radius_px * cos_view * cos_view;
    let minor = match tube_px {
        t if t < RIBBON_MAX_TUBE_PX && (tightest_px >= 2.0 * t || t < RIBBON_FOLD_HIDDEN_PX) => RIBBON,
        t if t < 2.0 => 3,
        t if t < 5.0 => 5,
        t if t < RIBBON_MAX_TUBE_PX => 7,
        t => FAT_SIDES.into_iter().zip(*MAX_TUBE_PX).find(|(_, max)| t <= *max).map_or(FAT_SIDES[2], |(n, _)| n),
    };
    (major, minor)
}

/// The fewest points, evenly spaced in angle, that draw a circle of `radius_px`
/// pixels seen any way (an ellipse of semi-axes a = `radius_px` ≥ b, turned any way
/// on the screen) as a curve without gaps: each step at most a pixel across and a
/// pixel down, so that the next point lands in the same pixel or a neighbour. At
/// angle u the point is (a cos u, b sin u) turned by φ; its x moves at most
/// √(a² cos² φ + b² sin² φ) ≤ a a radian, and so does its y: 2π a points. (Seen
/// edge-on and along a pixel row, the middle of the segment needs them all.) Under
/// perspective `radius_px` is taken where the circle is nearest, which bounds all
/// but the stretch towards the picture's edges: of 10,000 random fibers at 640×360,
/// 32 have a step of up to 1.07 px there, a pixel missed at most.
fn splat_points_for(radius_px: f64) -> f64 {
    std::f64::consts::TAU * radius_px
}

/// Rows of cells of a level's grid: a ring of `minor` around a tube, one strip for a
/// ribbon.
fn grid_rows(minor: u32) -> u32 {
    if minor == RIBBON { 1 } else { minor }
}

/// Sides of the prism a segment is drawn as.
const SEGMENT_SIDES: u32 = 8;
/// The inradius of that prism over the tube radius: π / (n tan(π/n)) for its
/// circumradius `polygon_radius(n)` (shaders/common.wgsl), 0.948 for 8 sides. A
/// polyline's joint is a sphere just inside it ([`JOINT_RADIUS`]): inside the prisms
/// meeting at a straight joint (one of the full radius stood out of their flat
/// sides, a bump at every point of a fat line), filling the gap at a bend.
const SEGMENT_INRADIUS: f64 = 0.948_059_448_969_277;
/// The radius of a polyline's joint sphere over the tube radius: a hair inside the
/// inradius, so that the sphere does not touch the flat sides it would otherwise
/// fight in the depth buffer.
const JOINT_RADIUS: f64 = SEGMENT_INRADIUS * 0.98;

/// (latitude rings, longitude segments) of a sphere that [`sphere_lod`] chooses from:
/// up to 96 segments, within half a pixel up to 930 px of radius (24 kept it so up to
/// 58 px only, and a ball filling the picture showed its facets).
pub const SPHERE_LOD: [(u32, u32); 9] =
    [(3, 6), (4, 8), (6, 12), (10, 16), (12, 24), (16, 32), (24, 48), (32, 64), (48, 96)];

/// The "rings and segments" of a billboard: a sphere smaller than
/// [`BILLBOARD_MAX_PX`] is drawn as one square facing the eye, at the sphere's front and
/// spanning its silhouette, whose pixels take the sphere's normal and their coverage of
/// its disc (two triangles, and a round outline at any size).
pub const BILLBOARD: (u32, u32) = (1, 1);
/// The largest sphere, in pixels of radius, drawn as a [`BILLBOARD`].
pub const BILLBOARD_MAX_PX: f64 = 12.0;
/// The widest tube, in pixels of radius where it is nearest, that a
/// [`Renderer::splatting`] draws as a curve of points: one a pixel wide.
pub const SPLAT_MAX_TUBE_PX: f64 = 0.75;
/// The most points a splatted circle takes (one a pixel of its circumference where
/// it is largest on the screen); a circle that would need more is drawn as a tube.
pub const SPLAT_MAX_POINTS: u32 = 4096;
/// The largest point, in pixels of radius, that a [`Renderer::splatting`] draws as
/// a disc of pixels.
pub const SPLAT_MAX_DOT_PX: f64 = 2.5;

/// How a view's circles are splatted (shaders/common.wgsl's `SplatView`).
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct SplatView {
    world_from_clip: [[f32; 4]; 4],
    rect: [f32; 4],
    // the clip w the depth steps span, nearest first; a and b of depth = a + b / w
    depth: [f32; 4],
    // the key's index bits, the view's width and height in pixels
    bits_width: [u32; 4],
}

/// The pipelines of [`Renderer::splatting`]: the compute pass that splats, the
/// pipeline that draws its keys, and their bind groups' layouts; and whether the
/// keys are found on the CPU instead ([`Renderer::splat_on_cpu`]).
#[derive(Clone)]
struct Splatter {
    compute: wgpu::ComputePipeline,
    composite: wgpu::RenderPipeline,
    compute_layout: wgpu::BindGroupLayout,
    composite_layout: wgpu::BindGroupLayout,
    on_cpu: bool,
}

/// Rings and segments for a sphere of `radius_px` pixels on screen: enough that its
/// outline stays within half a pixel, and within 8 % of its radius, of the true
/// circle (so a dot a few pixels across keeps its size: 64 triangles, not 320).
#[must_use]
pub fn sphere_lod(radius_px: f64) -> (u32, u32) {
    // n segments keep the outline within a fraction e of the radius while
    // 1 − cos(π/n) ≤ e: the smallest fraction each level allows, computed once
    static MIN_ERROR: std::sync::LazyLock<[f64; SPHERE_LOD.len()]> =
        std::sync::LazyLock::new(|| SPHERE_LOD.map(|(_, segs)| 1.0 - (std::f64::consts::PI / f64::from(segs)).cos()));
    let r = radius_px.max(1.0);
    let err = (0.5 / r).min(0.08);
    SPHERE_LOD
        .into_iter()
        .zip(*MIN_ERROR)
        .find(|(_, min)| *min <= err)
        .map_or(SPHERE_LOD[SPHERE_LOD.len() - 1], |(level, _)| level)
}

/// Indices of the (circle × tube) grid of one level of detail: `major × minor`
/// vertices numbered `j · major + i`, two triangles per cell, wrapping both ways
/// (a ribbon's two rows make one strip, wrapping along the circle only).
/// An indexed draw lets the rasterizer shade each grid vertex about once instead
/// of six times.
fn grid_indices(major: u32, minor: u32, out: &mut Vec<u32>) {
    for j in 0..grid_rows(minor) {
        for i in 0..major {
            let v = |i: u32, j: u32| (j % minor) * major + i % major;
            let (a, b, c, d) = (v(i, j), v(i + 1, j), v(i, j + 1), v(i + 1, j + 1));
            out.extend_from_slice(&[a, b, c, c, b, d]);
        }
    }
}

/// Every level's grid, in the order of [`LOD_MAJOR`] × [`LOD_MINOR`].
fn circle_grid_indices() -> Vec<u32> {
    let mut out = Vec::new();
    for major in LOD_MAJOR {
        for minor in LOD_MINOR {
            grid_indices(major, minor, &mut out);
        }
    }
    out
}

/// First index and index count of a level (`major | minor << 16`) in
/// [`circle_grid_indices`].
fn grid_range(lod: u32) -> (u32, u32) {
    let (major, minor) = (lod & 0xffff, lod >> 16);
    let mut first = 0;
    for m in LOD_MAJOR {
        for n in LOD_MINOR {
            if (m, n) == (major, minor) {
                return (first, m * grid_rows(n) * 6);
            }
            first += m * grid_rows(n) * 6;
        }
    }
    unreachable!("circle_lod only returns the listed levels")
}

/// A segment's fade radii where it does not fade: seen whole out to any distance.
const NO_FADE: [f32; 2] = [f32::MAX; 2];

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct SegmentRecord {
    a_r0: [f32; 4],
    b_r1: [f32; 4],
    color: u32,
    // the distances from the origin between which it fades out (`scene::Fade`);
    // `NO_FADE` for none
    fade: [f32; 2],
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct SphereRecord {
    center_radius: [f32; 4],
    color: u32,
    // rings | segments << 16
    lod: u32,
    // the radius on screen, for a billboard's margin
    radius_px: f32,
    // where a billboard stands, in radii towards the eye from the centre: 1 (its
    // front) for a point, −1 for a polyline's joint, which belongs behind the
    // cylinders meeting there and shows only in the gap at a bend
    lift: f32,
    // a joint's tube direction there (unit; zero for a point): it is shaded as the
    // tube through it, whose normals are square to it, so that where it shows
    // through between two cylinders it does not shine as a sphere would
    axis: [f32; 3],
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct MeshVertex {
    position: [f32; 3],
    normal: [f32; 3],
    color: u32,
}

fn pack(c: Color) -> u32 {
    u32::from_le_bytes(c.0)
}

fn f3(v: DVec3) -> [f32; 3] {
    v.as_vec3().to_array()
}

fn f4(v: DVec3, w: f64) -> [f32; 4] {
    let a = v.as_vec3();
    [a.x, a.y, a.z, w as f32]
}

/// What a pipeline's fragments do to the target.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Output {
    /// Replace it.
    Opaque,
    /// Blend over it by their alpha.
    Blend,
    /// Replace the samples their alpha covers (alpha to coverage; with one sample a
    /// pixel the shader drops what is less than half covered), keeping its alpha.
    Coverage,
}

#[derive(Clone)]
struct Pipelines {
    opaque: wgpu::RenderPipeline,
    translucent: wgpu::RenderPipeline,
    /// Blending where something nearer was drawn: a layer's hidden parts (see
    /// `Layer::show_hidden`), for circles and segments.
    hidden: Option<wgpu::RenderPipeline>,
}

/// The alpha of a layer's hidden parts drawn over what hides them.
const HIDDEN_ALPHA: u8 = 90;

/// The long-lived GPU state: one pipeline per shader (opaque and translucent
/// variants, and for circles and segments one drawing hidden parts), for one target
/// format and sample count. A clone shares the GPU
/// objects (a cheap way to draw with other settings).
#[derive(Clone)]
pub struct Renderer {
    layout: wgpu::BindGroupLayout,
    background: wgpu::RenderPipeline,
    // the same, leaving depth alone: the frame's first draw, over the pass's clear
    background_on_clear: wgpu::RenderPipeline,
    circles: Pipelines,
    segments: Pipelines,
    spheres: Pipelines,
    mesh: Pipelines,
    circle_layout: wgpu::BindGroupLayout,
    // where `resolves_by_shader`: the pipeline averaging a pixel's samples over the
    // main view's background, and its layout
    resolve: Option<(wgpu::RenderPipeline, wgpu::BindGroupLayout)>,
    // the (circle × tube) grid of every level of detail, one after the other
    circle_indices: wgpu::Buffer,
    // where made by `splatting`: thin circles drawn as points
    splat: Option<Splatter>,
    /// Target colour format.
    pub format: wgpu::TextureFormat,
    /// MSAA sample count.
    pub samples: u32,
    /// Levels of detail chosen as if the picture had this many times its pixels
    /// across: 1 keeps every circle's polygon within half a pixel of the true circle
    /// (and tubes with enough sides for their width); 0.5, within a pixel, for a
    /// rough picture (a third fewer triangles).
    pub detail: f64,
    /// Whether thin tubes are drawn as ribbons (see [`circle_lod`]) and small spheres
    /// as billboards (see [`BILLBOARD`]), the default: off, every circle is a
    /// polygonal tube and every sphere a polygonal mesh, as a reference for them.
    pub impostors: bool,
    /// The colours the picture is drawn in: the background, and the scene's colours
    /// as [`Theme::color`] maps them.
    pub theme: Theme,
    /// A flat colour (linear RGB) in place of the main view's background gradient,
    /// or `None` for the theme's: [`super::offscreen::Target::render_transparent`]
    /// draws a picture over black and over white.
    pub backdrop: Option<[f32; 3]>,
}

/// Whether a picture of `samples` samples a pixel on `device` is resolved by
/// [`Renderer::record_resolve`]'s shader rather than by its render pass: only on
/// Vulkan's software rasterizer (lavapipe), which compiles its own resolve shader
/// afresh in every process and never caches it (about 100 ms of every
/// `versor render`, a quarter of one that draws a single fiber). Everywhere else
/// the pass resolves, as a GPU does best (and on wgpu's GL backend over the same
/// rasterizer the shader read back an empty picture). The shader also composites
/// the main view's background ([`Renderer::record_resolve`]); the pictures agree
/// with the pass's within 1 of 255 but at some billboard and translucent edges.
#[must_use]
pub fn resolves_by_shader(device: &wgpu::Device, samples: u32) -> bool {
    let info = device.adapter_info();
    samples > 1 && info.backend == wgpu::Backend::Vulkan && info.device_type == wgpu::DeviceType::Cpu
}

/// The layout of a bind group of one uniform buffer, at binding 0, seen by the
/// `visibility` stages: the renderer's globals, the window's fill colour.
#[must_use]
pub fn uniform_layout(device: &wgpu::Device, label: &str, visibility: wgpu::ShaderStages) -> wgpu::BindGroupLayout {
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some(label),
        entries: &[wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        }],
    })
}

/// A pipeline that draws one triangle over the whole target (or viewport): `vs_main`
/// of `module` (no vertex buffers), then its fragment entry `fs_entry` with
/// `constants` for its overrides and the bind groups `binds` from 0, into one
/// `format` target of one sample with no blending, and with no depth or the
/// `depth` given. The resolve, the window's copy of the picture, and the splats'
/// composite.
#[must_use]
#[allow(clippy::too_many_arguments)]
pub fn full_target_pipeline(
    device: &wgpu::Device,
    label: &str,
    binds: &[&wgpu::BindGroupLayout],
    module: &wgpu::ShaderModule,
    fs_entry: &str,
    constants: &[(&str, f64)],
    format: wgpu::TextureFormat,
    depth: Option<wgpu::DepthStencilState>,
) -> wgpu::RenderPipeline {
    let binds: Vec<Option<&wgpu::BindGroupLayout>> = binds.iter().copied().map(Some).collect();
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(label),
        bind_group_layouts: &binds,
        immediate_size: 0,
    });
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(&layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: depth,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some(fs_entry),
            compilation_options: wgpu::PipelineCompilationOptions { constants, ..Default::default() },
            targets: &[Some(wgpu::ColorTargetState { format, blend: None, write_mask: wgpu::ColorWrites::ALL })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// Depth format of every pass.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// A frame's draws of each kind in three variants, drawn in this order: opaque,
/// translucent, and the hidden parts of layers that show them.
const VARIANTS: usize = 3;

struct ViewBuffers {
    rect: ViewRect,
    bind: wgpu::BindGroup,
    // per variant: (start, end, lod) runs of the circle and sphere buffers
    circle_draws: [Vec<(u32, u32, u32)>; VARIANTS],
    sphere_draws: [Vec<(u32, u32, u32)>; VARIANTS],
    // per variant (opaque, translucent, hidden parts): the circle records' bind
    // group, and (buffer, instance or vertex count) of the others
    circles: [Option<wgpu::BindGroup>; VARIANTS],
    segments: [Option<(wgpu::Buffer, u32)>; VARIANTS],
    spheres: [Option<(wgpu::Buffer, u32)>; VARIANTS],
    mesh: [Option<(wgpu::Buffer, u32)>; VARIANTS],
    per_segment: u32,
    // the circles splatted (see `Renderer::splatting`)
    splat: Option<ViewSplat>,
}

/// A view's splats as uploaded, before their bind groups are made: the records,
/// the [`SplatView`] uniform, how many, and the keys (found already where the
/// renderer finds them on the CPU, [`Renderer::splat_on_cpu`]).
struct SplatUpload {
    records: wgpu::Buffer,
    view: wgpu::Buffer,
    count: u32,
    keys: wgpu::Buffer,
}

/// A view's splatted circles and points: the bind groups of the compute pass and
/// of the composite, how many, and their keys, a pixel of the view each.
struct ViewSplat {
    compute: wgpu::BindGroup,
    composite: wgpu::BindGroup,
    count: u32,
    keys: wgpu::Buffer,
}

/// One draw of a frame, in drawing order. Kept as a list so that a frame can be
/// cut into several render passes ([`Frame::passes`]).
#[derive(Debug, Clone, Copy)]
enum Draw {
    /// The view's viewport and background; `on_clear` for the frame's first draw,
    /// whose depth the pass has just cleared, so that it need not write depth (a
    /// software rasterizer saves writing every sample's).
    Background {
        on_clear: bool,
    },
    Mesh(usize),
    /// (variant, first record, end record, level of detail)
    Circles(usize, u32, u32, u32),
    /// (variant, first record, end record)
    Segments(usize, u32, u32),
    /// (variant, first record, end record, level of detail)
    Spheres(usize, u32, u32, u32),
    /// The view's splatted circles, drawn from their keys.
    Splat,
}

/// The buffers of one frame, ready to draw.
pub struct Frame {
    views: Vec<ViewBuffers>,
    // (view, draw, triangles), in drawing order
    draws: Vec<(usize, Draw, u64)>,
    // where the resolve composites the main view's background: its colours and
    // place (see `Renderer::record_resolve`)
    backdrop: Option<wgpu::Buffer>,
    /// Circle records uploaded this frame.
    pub circle_count: usize,
    /// Circles and points of it splatted (see [`Renderer::splatting`]).
    pub splat_count: usize,
}

/// Records in one instanced draw at most. A software rasterizer (lavapipe) shades
/// the vertices of every instance of a draw before it rasterizes any, so its memory
/// grows with the draw: 4096 circles of a fine level were 0.6 GB. Short draws also
/// let a pass end between two.
const PER_DRAW: usize = 256;

impl Frame {
    /// Triangles the frame's draws hand to the rasterizer (before back faces are
    /// culled).
    #[must_use]
    pub fn triangles(&self) -> u64 {
        self.draws.iter().map(|d| d.2).sum()
    }

    /// The frame cut into consecutive runs of draws of about `max_triangles` each
    /// (a single draw may exceed it), to be recorded as separate render passes.
    ///
    /// Why: a software rasterizer (lavapipe) holds the triangles it has been given
    /// until the pass is drawn; passes of bounded size, each finished before the next
    /// is recorded, bound what it holds.
    #[must_use]
    pub fn passes(&self, max_triangles: u64) -> Vec<std::ops::Range<usize>> {
        let mut out = Vec::new();
        let (mut start, mut sum) = (0, 0u64);
        for (i, d) in self.draws.iter().enumerate() {
            if sum > 0 && sum + d.2 > max_triangles {
                out.push(start..i);
                (start, sum) = (i, 0);
            }
            sum += d.2;
        }
        out.push(start..self.draws.len());
        out
    }
}

/// The draws of a frame's `views` in drawing order, as (view, draw, triangles): each
/// view's background (but the main view's where the resolve `composited` it), then
/// per variant its mesh, circles, segments and spheres, the splats among the opaque
/// things, before anything blends.
fn draw_list(views: &[ViewBuffers], composited: bool) -> Vec<(usize, Draw, u64)> {
    let mut draws = Vec::new();
    for (k, v) in views.iter().enumerate().filter(|(_, v)| !v.rect.is_empty()) {
        if !(composited && k == 0) {
            draws.push((k, Draw::Background { on_clear: draws.is_empty() }, 1));
        }
        for variant in 0..VARIANTS {
            if let Some((_, n)) = &v.mesh[variant] {
                draws.push((k, Draw::Mesh(variant), u64::from(*n / 3)));
            }
            if v.circles[variant].is_some() {
                for &(start, end, lod) in &v.circle_draws[variant] {
                    let per = u64::from(grid_range(lod).1 / 3);
                    draws.push((k, Draw::Circles(variant, start, end, lod), per * u64::from(end - start)));
                }
            }
            if let Some((_, n)) = &v.segments[variant] {
                for start in (0..*n).step_by(PER_DRAW) {
                    let end = (start + PER_DRAW as u32).min(*n);
                    let tris = u64::from(v.per_segment / 3) * u64::from(end - start);
                    draws.push((k, Draw::Segments(variant, start, end), tris));
                }
            }
            for &(start, end, lod) in &v.sphere_draws[variant] {
                let per = u64::from(sphere_vertices(lod) / 3);
                draws.push((k, Draw::Spheres(variant, start, end, lod), per * u64::from(end - start)));
            }
            if variant == 0 && v.splat.is_some() {
                draws.push((k, Draw::Splat, 1));
            }
        }
    }
    draws
}

/// The order of `list` by level of detail and, within a level, near to far (or far
/// to near when `translucent`, for correct blending), as indices into it; and its
/// runs of one level in that order, at most [`PER_DRAW`] long, as (start, end, lod),
/// ordered the same way by their first record. Near to far lets the depth test
/// reject hidden fragments before they are shaded, which is most of the work when a
/// thousand tori overlap.
fn lod_runs<T>(
    list: &[T],
    translucent: bool,
    lod: impl Fn(&T) -> u32,
    near: impl Fn(&T) -> f32,
) -> (Vec<u32>, Vec<(u32, u32, u32)>) {
    // One 32-bit key per record, computed once (a comparison sort that recomputed
    // the distance in every comparison was most of a 100k-circle frame): the level
    // packed in the high half, the distance in the low one as one of 65,536 steps
    // between the nearest and the farthest record (a 10-unit scene in steps of
    // 0.00015; 64-bit keys of exact distances took twice as long to sort).
    // (every level packs: the most segments of a circle or a sphere are checked
    // against the field widths where the tables are, at compile time)
    let level_bits = |l: u32| (l & 0x1FF) | (l >> 16 & 0x7F) << 9;
    let (nearest, farthest) =
        list.iter().map(&near).filter(|d| d.is_finite()).fold((f32::MAX, f32::MIN), |(a, b), d| (a.min(d), b.max(d)));
    let scale = if farthest > nearest { 65535.0 / (farthest - nearest) } else { 0.0 };
    // (a cast saturates: a distance beyond the range, or NaN, takes an end step)
    let step = |d: f32| {
        let s = ((d - nearest) * scale) as u32;
        if translucent { 65535 - s } else { s }
    };
    let mut keys: Vec<(u32, u32)> =
        list.iter().enumerate().map(|(i, c)| (level_bits(lod(c)) << 16 | step(near(c)), i as u32)).collect();
    // a stable radix sort by the key (ties keep the index order): a few passes
    // over the list, where a comparison sort of 100k records took milliseconds
    radsort::sort_by_key(&mut keys, |k| k.0);
    let mut runs = Vec::new();
    let mut start = 0;
    while start < keys.len() {
        let level = keys[start].0 >> 16;
        let end = start + keys[start..].iter().take_while(|k| k.0 >> 16 == level).count();
        for a in (start..end).step_by(PER_DRAW) {
            runs.push((a as u32, (a + PER_DRAW).min(end) as u32, lod(&list[keys[a].1 as usize])));
        }
        start = end;
    }
    let order = |a: f32, b: f32| if translucent { b.total_cmp(&a) } else { a.total_cmp(&b) };
    let first = |r: &(u32, u32, u32)| near(&list[keys[r.0 as usize].1 as usize]);
    runs.sort_by(|a, b| order(first(a), first(b)));
    (keys.into_iter().map(|k| k.1).collect(), runs)
}

/// A buffer of `usage` holding `list` in `order` (indices into it), written in place
/// where a sorted copy would be made and then copied again, or `None` when empty.
fn upload_in_order<T: Pod>(
    device: &wgpu::Device,
    label: &str,
    list: &[T],
    order: &[u32],
    usage: wgpu::BufferUsages,
) -> Option<wgpu::Buffer> {
    if order.is_empty() {
        return None;
    }
    let size = std::mem::size_of::<T>();
    let buf = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        // (records are whole words, as a mapped buffer's size must be)
        size: (size * order.len()) as u64,
        usage,
        mapped_at_creation: true,
    });
    {
        // (as wgpu's own `create_buffer_init` does: a buffer made mapped maps)
        let mut bytes = buf.get_mapped_range_mut(..).expect("a buffer created mapped is mapped");
        for (k, &i) in order.iter().enumerate() {
            bytes.slice(k * size..(k + 1) * size).copy_from_slice(bytemuck::bytes_of(&list[i as usize]));
        }
    }
    buf.unmap();
    Some(buf)
}

// A level of detail packs into 16 bits for the draw-order keys of `lod_runs`: 9 bits
// for its low half (segments along a circle, a sphere's rings), 7 for its high half
// (around a tube, a sphere's segments).
const _: () = assert!(
    LOD_MAJOR[LOD_MAJOR.len() - 1] < 512
        && FAT_SIDES[FAT_SIDES.len() - 1] < 128
        && SPHERE_LOD[SPHERE_LOD.len() - 1].0 < 512
        && SPHERE_LOD[SPHERE_LOD.len() - 1].1 < 128
);

fn instance_layout(stride: usize, attrs: &[wgpu::VertexAttribute]) -> wgpu::VertexBufferLayout<'_> {
    wgpu::VertexBufferLayout {
        array_stride: stride as u64,
        step_mode: wgpu::VertexStepMode::Instance,
        attributes: attrs,
    }
}

/// The pipeline of [`Renderer::record_resolve`] and its bind group's layout (the
/// multisampled picture, the backdrop's uniform).
fn resolve_pipeline(
    device: &wgpu::Device,
    format: wgpu::TextureFormat,
    samples: u32,
) -> (wgpu::RenderPipeline, wgpu::BindGroupLayout) {
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("resolve"),
        entries: &[
            wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: false },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: true,
                },
                count: None,
            },
            wgpu::BindGroupLayoutEntry {
                binding: 1,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            },
        ],
    });
    let m = shader_module(device, "resolve");
    let pipeline = full_target_pipeline(
        device,
        "resolve",
        &[&layout],
        &m,
        "fs_main",
        &[("SAMPLES", f64::from(samples))],
        format,
        None,
    );
    (pipeline, layout)
}

impl Renderer {
    /// Builds every pipeline for `format` with `samples` MSAA samples.
    #[must_use]
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat, samples: u32) -> Self {
        // the main view's background composited by the resolve, not drawn
        let composited = resolves_by_shader(device, samples);
        // (and the splat's compute pass)
        let layout =
            uniform_layout(device, "globals", wgpu::ShaderStages::VERTEX_FRAGMENT.union(wgpu::ShaderStages::COMPUTE));
        let circle_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("circles"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Storage { read_only: true },
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let pl = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("versor"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let circle_pl = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("circles"),
            bind_group_layouts: &[Some(&layout), Some(&circle_layout)],
            immediate_size: 0,
        });
        // (a fading segment leaves out whole pixels on GL, whose shaders naga cannot
        // give a sample mask, and samples elsewhere: see shaders/segments.wgsl)
        let on_gl = device.adapter_info().backend == wgpu::Backend::Gl;
        let make = |name: &str,
                    pl: &wgpu::PipelineLayout,
                    buffers: &[wgpu::VertexBufferLayout<'_>],
                    out: Output,
                    depth_write: bool,
                    depth_compare: wgpu::CompareFunction,
                    cull: Option<wgpu::Face>| {
            let m = shader_module(device, name);
            let buffers: Vec<Option<wgpu::VertexBufferLayout<'_>>> = buffers.iter().cloned().map(Some).collect();
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(name),
                layout: Some(pl),
                vertex: wgpu::VertexState {
                    module: &m,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers: &buffers,
                },
                primitive: wgpu::PrimitiveState { cull_mode: cull, ..Default::default() },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(depth_write),
                    depth_compare: Some(depth_compare),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: samples,
                    mask: !0,
                    alpha_to_coverage_enabled: out == Output::Coverage && samples > 1,
                },
                fragment: Some(wgpu::FragmentState {
                    module: &m,
                    entry_point: Some(if name == "segments" && on_gl { "fs_pixels" } else { "fs_main" }),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend: match out {
                            Output::Blend => Some(wgpu::BlendState::ALPHA_BLENDING),
                            // where the background is composited after the picture
                            // (see `Renderer::record_resolve`), a covered sample over
                            // an empty one takes the coverage as its alpha (its colour
                            // replaced), over a drawn one keeps that one's
                            Output::Coverage if composited => Some(wgpu::BlendState {
                                color: wgpu::BlendComponent::REPLACE,
                                alpha: wgpu::BlendComponent {
                                    src_factor: wgpu::BlendFactor::One,
                                    dst_factor: wgpu::BlendFactor::One,
                                    operation: wgpu::BlendOperation::Max,
                                },
                            }),
                            _ => None,
                        },
                        // else a coverage's alpha is not the picture's: that stays opaque
                        write_mask: if out == Output::Coverage && !composited {
                            wgpu::ColorWrites::COLOR
                        } else {
                            wgpu::ColorWrites::ALL
                        },
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let segment_attrs = wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4, 2 => Uint32, 3 => Float32x2];
        let sphere_attrs = wgpu::vertex_attr_array![0 => Float32x4, 1 => Uint32, 2 => Uint32, 3 => Float32, 4 => Float32, 5 => Float32x3];
        let mesh_attrs = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Uint32];
        let segment_buf = [instance_layout(44, &segment_attrs)];
        let sphere_buf = [instance_layout(44, &sphere_attrs)];
        let mesh_buf = [wgpu::VertexBufferLayout {
            array_stride: 28,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &mesh_attrs,
        }];
        let less = wgpu::CompareFunction::Less;
        // Circles (tori) and spheres are closed and wound counter-clockwise seen from
        // outside, so their back faces can be culled: half the triangles never reach
        // the rasterizer. Segments are open cylinders and the mesh is not known to be
        // closed, so they keep both faces.
        let back = Some(wgpu::Face::Back);
        // (shader, layout, vertex buffers, output, depth write, depth test, culled face)
        type Spec<'a> = (
            &'a str,
            &'a wgpu::PipelineLayout,
            &'a [wgpu::VertexBufferLayout<'a>],
            Output,
            bool,
            wgpu::CompareFunction,
            Option<wgpu::Face>,
        );
        let both = |name: &'static str, pl, b, cull, opaque| -> [Spec<'_>; 2] {
            [(name, pl, b, opaque, true, less, cull), (name, pl, b, Output::Blend, false, less, cull)]
        };
        let always = wgpu::CompareFunction::Always;
        let greater = wgpu::CompareFunction::Greater;
        let specs: Vec<Spec<'_>> = [
            [
                ("background", &pl, &[][..], Output::Opaque, true, always, None),
                ("background", &pl, &[][..], Output::Opaque, false, always, None),
            ],
            both("circles", &circle_pl, &[][..], back, Output::Opaque),
            both("segments", &pl, &segment_buf[..], None, Output::Opaque),
            // a billboard's alpha is its coverage of the sphere's disc
            both("spheres", &pl, &sphere_buf[..], back, Output::Coverage),
            both("mesh", &pl, &mesh_buf[..], None, Output::Opaque),
            // a layer's hidden parts: where something nearer was drawn
            [
                ("circles", &circle_pl, &[][..], Output::Blend, false, greater, back),
                ("segments", &pl, &segment_buf[..], Output::Blend, false, greater, None),
            ],
        ]
        .concat();
        // built on the cores side by side: each is a shader translated and compiled
        // (on a software rasterizer 5 ms or so each, most of a window's or a
        // picture's start: 60 -> 26-34 ms in all here)
        let (resolve, built) = rayon::join(
            || composited.then(|| resolve_pipeline(device, format, samples)),
            || specs.into_par_iter().map(|(n, pl, b, o, w, c, f)| make(n, pl, b, o, w, c, f)).collect::<Vec<_>>(),
        );
        // in the order of `specs`
        let mut built = built.into_iter();
        let mut next = || built.next().expect("one pipeline per spec");
        let (background, background_on_clear) = (next(), next());
        let mut pair = || Pipelines { opaque: next(), translucent: next(), hidden: None };
        let (mut circles, mut segments, spheres, mesh) = (pair(), pair(), pair(), pair());
        (circles.hidden, segments.hidden) = (Some(next()), Some(next()));
        let circle_indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("circle grids"),
            contents: bytemuck::cast_slice(&circle_grid_indices()),
            usage: wgpu::BufferUsages::INDEX,
        });

        Self {
            resolve,
            circle_indices,
            splat: None,
            background,
            background_on_clear,
            circles,
            segments,
            spheres,
            mesh,
            circle_layout,
            layout,
            format,
            samples,
            detail: 1.0,
            impostors: true,
            theme: Theme::Dark,
            backdrop: None,
        }
    }

    /// The colour a frame's first pass clears its target to: transparent where the
    /// resolve composites the main view's background ([`Renderer::record_resolve`]),
    /// else opaque black (every view draws its own background over it).
    #[must_use]
    pub fn clear_color(&self) -> wgpu::Color {
        if self.resolve.is_some() { wgpu::Color::TRANSPARENT } else { wgpu::Color::BLACK }
    }

    /// This renderer, drawing a thin opaque circle (its tube at most
    /// [`SPLAT_MAX_TUBE_PX`] in radius where it is nearest, and not one whose hidden
    /// parts are shown) as a curve of points a pixel wide instead of a tube: a compute
    /// pass (shaders/splat.wgsl) projects points a pixel apart along it and keeps
    /// each pixel's nearest, and one triangle over the view draws them, shaded as
    /// the mean across a thin tube, at their depth among the triangles
    /// (shaders/splat_composite.wgsl). A small opaque point (at most
    /// [`SPLAT_MAX_DOT_PX`] in radius) is splatted as a disc of pixels the same way.
    /// No anti-aliasing: a rough picture's way, where a software rasterizer's cost is
    /// each triangle's set-up (10,000 fibers at 640×360: see README). Only with one
    /// sample a pixel and on a device that runs compute passes of the size it
    /// dispatches; else this renderer is returned as it is. On a software adapter
    /// the keys are found on the CPU instead ([`Renderer::splat_on_cpu`]).
    #[must_use]
    pub fn splatting(mut self, device: &wgpu::Device) -> Self {
        let limits = device.limits();
        if self.samples != 1
            || limits.max_compute_workgroups_per_dimension < 65_535
            || limits.max_compute_invocations_per_workgroup < 8
            || limits.max_storage_buffers_per_shader_stage < 2
        {
            return self;
        }
        let storage = |read_only| wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only },
            has_dynamic_offset: false,
            min_binding_size: None,
        };
        let uniform = wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        };
        // (the records, the view, the keys: written by the compute pass, read by the composite)
        let layout = |label, visibility, keys_read_only| {
            let entry = |binding, ty| wgpu::BindGroupLayoutEntry { binding, visibility, ty, count: None };
            device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some(label),
                entries: &[entry(0, storage(true)), entry(1, uniform), entry(2, storage(keys_read_only))],
            })
        };
        let compute_layout = layout("splat", wgpu::ShaderStages::COMPUTE, false);
        let composite_layout = layout("splat composite", wgpu::ShaderStages::FRAGMENT, true);
        let compute = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("splat"),
            layout: Some(&device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("splat"),
                bind_group_layouts: &[Some(&self.layout), Some(&compute_layout)],
                immediate_size: 0,
            })),
            module: &shader_module(device, "splat"),
            entry_point: Some("cs_main"),
            compilation_options: Default::default(),
            cache: None,
        });
        // (depth tested and written: the splats among the triangles)
        let depth = wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(true),
            depth_compare: Some(wgpu::CompareFunction::Less),
            stencil: Default::default(),
            bias: Default::default(),
        };
        let composite = full_target_pipeline(
            device,
            "splat composite",
            &[&self.layout, &composite_layout],
            &shader_module(device, "splat_composite"),
            "fs_main",
            &[],
            self.format,
            Some(depth),
        );
        // (on a software rasterizer the keys are found quicker on the CPU)
        let on_cpu = device.adapter_info().device_type == wgpu::DeviceType::Cpu;
        self.splat = Some(Splatter { compute, composite, compute_layout, composite_layout, on_cpu });
        self
    }

    /// This renderer, its splats' keys ([`Renderer::splatting`]) found on the CPU when
    /// `on_cpu` and uploaded with the frame, instead of by the compute pass: the same
    /// points by the same steps (a pixel's key may differ where a point falls within
    /// rounding of a pixel's edge, or two are within rounding of one depth). For a
    /// software rasterizer, which runs the compute pass's atomics lane by lane (10,000
    /// fibers at 640×360: see README); on a GPU the compute pass is quicker. A
    /// renderer that does not splat is returned as it is.
    #[must_use]
    pub fn splat_on_cpu(mut self, on_cpu: bool) -> Self {
        if let Some(sp) = &mut self.splat {
            sp.on_cpu = on_cpu;
        }
        self
    }

    /// Whether splats' keys are found on the CPU (see [`Renderer::splat_on_cpu`]).
    #[must_use]
    pub fn is_splatting_on_cpu(&self) -> bool {
        self.splat.as_ref().is_some_and(|sp| sp.on_cpu)
    }

    /// Whether thin circles are splatted (see [`Renderer::splatting`]).
    #[must_use]
    pub fn is_splatting(&self) -> bool {
        self.splat.is_some()
    }

    /// Records the compute pass that splats `frame`'s thin circles (see
    /// [`Renderer::splatting`]), to be submitted before the render pass that draws
    /// them: the frame's first. Nothing where it has none, or where their keys were
    /// found on the CPU ([`Renderer::splat_on_cpu`]).
    pub fn record_splats(&self, enc: &mut wgpu::CommandEncoder, frame: &Frame) {
        // (the frame was prepared by this renderer, which found its keys already
        // where it splats on the CPU)
        let Some(sp) = self.splat.as_ref().filter(|sp| !sp.on_cpu) else { return };
        let splats = || frame.views.iter().filter_map(|v| Some((v, v.splat.as_ref()?)));
        if splats().next().is_none() {
            return;
        }
        for (_, splat) in splats() {
            enc.clear_buffer(&splat.keys, 0, None);
        }
        let mut pass =
            enc.begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some("splat"), timestamp_writes: None });
        pass.set_pipeline(&sp.compute);
        for (v, splat) in splats() {
            pass.set_bind_group(0, &v.bind, &[]);
            pass.set_bind_group(1, &splat.compute, &[]);
            // (at most 65,535 groups a dimension: the shader counts rows of them)
            let across = splat.count.min(65_535);
            pass.dispatch_workgroups(across, splat.count.div_ceil(across), 1);
        }
    }

    /// The background of view `k` (0 the main one): its gradient's (top, bottom)
    /// colours, linear RGBA.
    fn view_background(&self, k: usize) -> ([f32; 4], [f32; 4]) {
        match self.backdrop {
            Some([r, g, b]) if k == 0 => ([r, g, b, 1.0], [r, g, b, 1.0]),
            _ => self.theme.background(k == 0),
        }
    }

    /// Records the pass that writes into `picture` (single-sampled, of this
    /// renderer's format) the mean of each pixel's samples in `msaa` (of this
    /// renderer's sample count, bindable as a texture) of `frame`, with the main
    /// view's background composited under it: that background is not drawn where
    /// the renderer resolves (a full-picture pass that a software rasterizer writes
    /// sample by sample, 43 of a one-fiber 1080p frame's 97 ms), and the samples it
    /// would have shown are left transparent. Nothing unless [`resolves_by_shader`].
    pub fn record_resolve(
        &self,
        device: &wgpu::Device,
        enc: &mut wgpu::CommandEncoder,
        frame: &Frame,
        msaa: &wgpu::TextureView,
        picture: &wgpu::TextureView,
    ) {
        let (Some((pipeline, layout)), Some(backdrop)) = (&self.resolve, &frame.backdrop) else { return };
        let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("resolve"),
            layout,
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(msaa) },
                wgpu::BindGroupEntry { binding: 1, resource: backdrop.as_entire_binding() },
            ],
        });
        let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("resolve"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: picture,
                depth_slice: None,
                resolve_target: None,
                // every pixel is written
                ops: wgpu::Operations { load: wgpu::LoadOp::Clear(wgpu::Color::BLACK), store: wgpu::StoreOp::Store },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, &bind, &[]);
        pass.draw(0..3, 0..1);
    }

    /// Uploads one frame of `scene`: the main view seen by `camera`, every other view
    /// by its own default camera, laid out by [`Layout`] on a `width` × `height`
    /// target.
    #[must_use]
    pub fn prepare(&self, device: &wgpu::Device, scene: &Scene, camera: &Camera, width: u32, height: u32) -> Frame {
        let layout = Layout::new(&scene.views, width, height);
        let limits = device.limits();
        // the views on the cores side by side (the 100k fibers of the main view and
        // their 100k base points in the S² inset are independent)
        let made: Vec<(ViewBuffers, usize, Option<SplatUpload>)> = scene
            .views
            .par_iter()
            .enumerate()
            .map(|(k, view)| {
                let rect = layout.rects[k];
                let cam = if k == 0 { *camera } else { Camera::for_view(view) };
                // (nothing splatted where the view's keys would not fit in one storage
                // buffer, nor in a view with no room, which draws nothing: its keys
                // would be an empty buffer)
                let keys_bytes = u64::from(rect.w.ceil() as u32) * u64::from(rect.h.ceil() as u32) * 4;
                let keys_fit = !rect.is_empty()
                    && keys_bytes <= limits.max_storage_buffer_binding_size.min(limits.max_buffer_size);
                let sight = Sight::new(cam, rect, self.detail, self.splat.is_some() && keys_fit);
                let layers = scene.layers.iter().filter(|l| l.view == view.name);
                let records = ViewRecords::collect(layers, &sight, &self.theme, self.impostors);
                self.upload_view(device, k, &sight, &records)
            })
            .collect();
        let circle_count = made.iter().map(|m| m.1).sum();
        let splat_count = made.iter().filter_map(|m| m.2.as_ref()).map(|s| s.count as usize).sum();
        // each view's splats' bind groups
        let views: Vec<ViewBuffers> = made
            .into_iter()
            .map(|(mut v, _, splat)| {
                if let (Some(sp), Some(SplatUpload { records, view, count, keys })) = (&self.splat, splat) {
                    let bind = |layout: &wgpu::BindGroupLayout| {
                        device.create_bind_group(&wgpu::BindGroupDescriptor {
                            label: Some("splat"),
                            layout,
                            entries: &[
                                wgpu::BindGroupEntry { binding: 0, resource: records.as_entire_binding() },
                                wgpu::BindGroupEntry { binding: 1, resource: view.as_entire_binding() },
                                wgpu::BindGroupEntry { binding: 2, resource: keys.as_entire_binding() },
                            ],
                        })
                    };
                    v.splat = Some(ViewSplat {
                        compute: bind(&sp.compute_layout),
                        composite: bind(&sp.composite_layout),
                        count,
                        keys,
                    });
                }
                v
            })
            .collect();
        // (composited by the resolve instead of drawn: see `record_resolve`)
        let composited = self.resolve.is_some();
        let backdrop = composited.then(|| {
            let (top, bottom) = self.view_background(0);
            let r = layout.rects[0];
            let b = Backdrop { top, bottom, rect: [r.x, r.y, r.w, r.h] };
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("backdrop"),
                contents: bytemuck::bytes_of(&b),
                usage: wgpu::BufferUsages::UNIFORM,
            })
        });
        let draws = draw_list(&views, composited);
        Frame { views, draws, backdrop, circle_count, splat_count }
    }

    /// Uploads view `k`'s `records`, seen through `sight`: its buffers, the circles
    /// it draws and its splats before their bind groups are made.
    fn upload_view(
        &self,
        device: &wgpu::Device,
        k: usize,
        sight: &Sight,
        records: &ViewRecords,
    ) -> (ViewBuffers, usize, Option<SplatUpload>) {
        let cam = &sight.cam;
        // one draw per run of a level of detail, near to far
        let near = |c: [f32; 4]| (glam::Vec3::new(c[0], c[1], c[2]) - cam.eye.as_vec3()).length() - c[3];
        // per variant (opaque, translucent, hidden parts): (order, runs), the last two
        // far to near, for blending
        let circle_order =
            [0, 1, 2].map(|t| lod_runs(&records.circles[t], t >= 1, |c| c.lod, |c| f32::from_bits(c.pad[0])));
        let sphere_order =
            [0, 1, 2].map(|t| lod_runs(&records.spheres[t], t >= 1, |c| c.lod, |c| near(c.center_radius)));
        let minor = SEGMENT_SIDES;
        let light = Vec4::new(0.35, -0.45, 0.82, 0.0).normalize();
        let (top, bottom) = self.view_background(k);
        let globals = Globals {
            view_proj: sight.view_proj.to_cols_array_2d(),
            eye: [cam.eye.x as f32, cam.eye.y as f32, cam.eye.z as f32, 1.0],
            light_dir: light.to_array(),
            // the fill light, from the other side and a little above
            fill_dir: Vec4::new(-light.x, -light.y, 0.3, 0.0).normalize().to_array(),
            // x: samples a pixel (a fading segment covers a share of them);
            // z: the coverage of a billboard's disc at or below which a fragment
            // is dropped (with one sample a pixel, a half-covered one)
            // w: within this distance of the eye, tubes and spheres thin
            segments: [
                self.samples as f32,
                minor as f32,
                if self.samples == 1 { 0.5 } else { 0.0 },
                sight.thin_within as f32,
            ],
            bg_top: top,
            bg_bottom: bottom,
        };
        let ubuf = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("globals"),
            contents: bytemuck::bytes_of(&globals),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("globals"),
            layout: &self.layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: ubuf.as_entire_binding() }],
        });
        fn upload<T: Pod>(device: &wgpu::Device, data: &[T]) -> Option<(wgpu::Buffer, u32)> {
            (!data.is_empty()).then(|| {
                let b = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some("instances"),
                    contents: bytemuck::cast_slice(data),
                    usage: wgpu::BufferUsages::VERTEX,
                });
                (b, data.len() as u32)
            })
        }
        let buffers = ViewBuffers {
            rect: sight.rect,
            bind,
            circles: [0, 1, 2].map(|k| {
                let order = &circle_order[k].0;
                upload_in_order(device, "circles", &records.circles[k], order, wgpu::BufferUsages::STORAGE).map(|buf| {
                    device.create_bind_group(&wgpu::BindGroupDescriptor {
                        label: Some("circles"),
                        layout: &self.circle_layout,
                        entries: &[wgpu::BindGroupEntry { binding: 0, resource: buf.as_entire_binding() }],
                    })
                })
            }),
            segments: [0, 1, 2].map(|k| upload(device, &records.segments[k])),
            spheres: [0, 1, 2].map(|k| {
                let order = &sphere_order[k].0;
                upload_in_order(device, "spheres", &records.spheres[k], order, wgpu::BufferUsages::VERTEX)
                    .map(|b| (b, order.len() as u32))
            }),
            circle_draws: circle_order.map(|o| o.1),
            sphere_draws: sphere_order.map(|o| o.1),
            mesh: [0, 1, 2].map(|k| upload(device, &records.mesh[k])),
            per_segment: minor * 6,
            splat: None,
        };
        let splats = sight.splat_view(&records.splats).map(|view| {
            let buf = |label, contents: &[u8], usage| {
                device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some(label), contents, usage })
            };
            let key_usage = wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST;
            let keys = if self.is_splatting_on_cpu() {
                let keys = splat_keys_on_cpu(&records.splats, sight.view_proj, &view);
                buf("splat keys", bytemuck::cast_slice(&keys), key_usage)
            } else {
                let [_, w, h, _] = view.bits_width;
                device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("splat keys"),
                    size: u64::from(w) * u64::from(h) * 4,
                    usage: key_usage,
                    mapped_at_creation: false,
                })
            };
            SplatUpload {
                records: buf("splats", bytemuck::cast_slice(&records.splats), wgpu::BufferUsages::STORAGE),
                view: buf("splat view", bytemuck::bytes_of(&view), wgpu::BufferUsages::UNIFORM),
                count: records.splats.len() as u32,
                keys,
            }
        });
        (buffers, records.circle_count(), splats)
    }

    /// Records the draws `part` of `frame` (one of [`Frame::passes`]) into a render
    /// pass that keeps what the earlier parts drew.
    pub fn draw_part(&self, pass: &mut wgpu::RenderPass<'_>, frame: &Frame, part: std::ops::Range<usize>) {
        fn pick(p: &Pipelines, variant: usize) -> &wgpu::RenderPipeline {
            match variant {
                0 => &p.opaque,
                1 => &p.translucent,
                // (only circles and segments have hidden parts drawn)
                _ => p.hidden.as_ref().unwrap_or(&p.translucent),
            }
        }
        let mut current = None;
        for &(k, draw, _) in frame.draws.get(part).unwrap_or_default() {
            let v = &frame.views[k];
            if current != Some(k) {
                let r = v.rect;
                pass.set_viewport(r.x, r.y, r.w, r.h, 0.0, 1.0);
                // views with no room have no draws, so w and h are at least a pixel
                pass.set_scissor_rect(r.x as u32, r.y as u32, r.w as u32, r.h as u32);
                pass.set_bind_group(0, &v.bind, &[]);
                current = Some(k);
            }
            match draw {
                Draw::Background { on_clear } => {
                    pass.set_pipeline(if on_clear { &self.background_on_clear } else { &self.background });
                    pass.draw(0..3, 0..1);
                }
                Draw::Mesh(variant) => {
                    if let Some((buf, n)) = &v.mesh[variant] {
                        pass.set_pipeline(pick(&self.mesh, variant));
                        pass.set_vertex_buffer(0, buf.slice(..));
                        pass.draw(0..*n, 0..1);
                    }
                }
                Draw::Circles(variant, start, end, lod) => {
                    if let Some(bind) = &v.circles[variant] {
                        pass.set_pipeline(pick(&self.circles, variant));
                        pass.set_bind_group(1, bind, &[]);
                        pass.set_index_buffer(self.circle_indices.slice(..), wgpu::IndexFormat::Uint32);
                        let (first, count) = grid_range(lod);
                        pass.draw_indexed(first..first + count, 0, start..end);
                    }
                }
                Draw::Segments(variant, start, end) => {
                    if let Some((buf, _)) = &v.segments[variant] {
                        pass.set_pipeline(pick(&self.segments, variant));
                        pass.set_vertex_buffer(0, buf.slice(..));
                        pass.draw(0..v.per_segment, start..end);
                    }
                }
                Draw::Spheres(variant, start, end, lod) => {
                    if let Some((buf, _)) = &v.spheres[variant] {
                        pass.set_pipeline(pick(&self.spheres, variant));
                        pass.set_vertex_buffer(0, buf.slice(..));
                        pass.draw(0..sphere_vertices(lod), start..end);
                    }
                }
                Draw::Splat => {
                    if let (Some(sp), Some(splat)) = (&self.splat, &v.splat) {
                        pass.set_pipeline(&sp.composite);
                        pass.set_bind_group(1, &splat.composite, &[]);
                        pass.draw(0..3, 0..1);
                    }
                }
            }
        }
        // The whole target again: wgpu's GL backend resolves the multisampled
        // target with a blit that the scissor still clips, so left at an inset's
        // rectangle only that inset reached the picture.
        if let Some(full) = frame.views.first().map(|v| v.rect) {
            pass.set_viewport(0.0, 0.0, full.w, full.h, 0.0, 1.0);
            pass.set_scissor_rect(0, 0, full.w as u32, full.h as u32);
        }
    }
}

/// Vertices of one sphere of level `lod` (`rings | segments << 16`): two triangles
/// per cell.
fn sphere_vertices(lod: u32) -> u32 {
    (lod & 0xffff) * (lod >> 16) * 6
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circle_lod_keeps_the_polygon_within_half_a_pixel_with_the_fewest_segments() {
        for i in 0..400 {
            let r = 1.0 * 1.02f64.powi(i); // 1 px … about 2750 px
            let (major, _) = circle_lod(r, 1.0, 1.0);
            // the sag of one chord, from its midpoint: the polygon's largest error
            let sag = |m: u32| {
                let a = std::f64::consts::TAU / f64::from(m);
                r - (DVec3::new(r, 0.0, 0.0) + DVec3::new(r * a.cos(), r * a.sin(), 0.0)).length() / 2.0
            };
            if major < LOD_MAJOR[LOD_MAJOR.len() - 1] {
                assert!(sag(major) <= 0.5 + 1e-9, "r = {r}: {major} segments sag {}", sag(major));
            }
            if let Some(k) = LOD_MAJOR.iter().position(|m| *m == major).filter(|k| *k > 0) {
                assert!(sag(LOD_MAJOR[k - 1]) > 0.5 - 1e-9, "r = {r}: {} would do", LOD_MAJOR[k - 1]);
            }
        }
    }

    #[test]
    fn circle_lod_makes_a_ribbon_of_a_thin_tube_unless_the_outline_turns_tighter() {
        // the tightest radius of curvature of a circle of radius r seen at an angle
        // with cosine c, measured on its sampled outline (x, y) = (r cos u, r c sin u)
        // from three neighbouring points: R = |ab| |bc| |ca| / (4 area)
        let tightest = |r: f64, c: f64| {
            let p = |u: f64| (r * u.cos(), r * c * u.sin());
            (0..2000)
                .map(|k| {
                    let u = std::f64::consts::TAU * f64::from(k) / 2000.0;
                    let (a, b, q) = (p(u - 1e-3), p(u), p(u + 1e-3));
                    let d = |s: (f64, f64), t: (f64, f64)| (s.0 - t.0).hypot(s.1 - t.1);
                    let area = ((b.0 - a.0) * (q.1 - a.1) - (q.0 - a.0) * (b.1 - a.1)).abs() / 2.0;
                    if area == 0.0 { 0.0 } else { d(a, b) * d(b, q) * d(q, a) / (4.0 * area) }
                })
                .fold(f64::INFINITY, f64::min)
        };
        let mut last_sides = 0;
        for i in 0..120 {
            let t = 0.1 * 1.05f64.powi(i); // tube radius 0.1 … 33 px
            let (_, sides) = circle_lod(100.0, t, 0.0);
            // edge-on, a ribbon only where its fold is within a pixel
            assert_eq!(sides == RIBBON, t < RIBBON_FOLD_HIDDEN_PX, "tube {t}: {sides} sides edge-on");
            assert!(LOD_MINOR.contains(&sides) && sides >= last_sides, "tube {t}: {sides} sides");
            last_sides = sides;
            for k in 1..=20 {
                let c = f64::from(k) / 20.0;
                for r in [5.0, 50.0, 500.0] {
                    let (_, minor) = circle_lod(r, t, c);
                    let tight = tightest(r, c);
                    if minor == RIBBON {
                        assert!(
                            t < RIBBON_MAX_TUBE_PX && (tight >= 2.0 * t * 0.999 || t < RIBBON_FOLD_HIDDEN_PX),
                            "r {r}, tube {t}, cos {c}: folds"
                        );
                    } else {
                        assert!(
                            t >= RIBBON_MAX_TUBE_PX || tight < 2.0 * t * 1.001,
                            "r {r}, tube {t}, cos {c}: would do"
                        );
                        assert_eq!(minor, sides, "r {r}, tube {t}, cos {c}");
                    }
                }
            }
        }
    }

    #[test]
    fn a_fat_tube_takes_the_fewest_sides_within_half_a_pixel() {
        // the sag of one side of an n-gon of radius t, at its midpoint
        let sag = |t: f64, n: u32| t - t * (std::f64::consts::PI / f64::from(n)).cos();
        for i in 0..200 {
            let t = RIBBON_MAX_TUBE_PX * 1.02f64.powi(i); // 12 … 630 px
            let (_, n) = circle_lod(500.0, t, 1.0);
            let k = FAT_SIDES.iter().position(|s| *s == n).unwrap_or_else(|| panic!("tube {t}: {n} sides"));
            if k + 1 < FAT_SIDES.len() {
                assert!(sag(t, n) <= 0.5 + 1e-9, "tube {t}: {n} sides sag {}", sag(t, n));
            }
            if k > 0 {
                assert!(sag(t, FAT_SIDES[k - 1]) > 0.5 - 1e-9, "tube {t}: {} sides would do", FAT_SIDES[k - 1]);
            }
        }
    }

    #[test]
    fn a_joint_sphere_fits_inside_the_segment_prisms() {
        // the prism's circumradius (shaders/common.wgsl polygon_radius) times the
        // cosine of half a side's angle: its inradius
        let n = f64::from(SEGMENT_SIDES);
        let (pi, half) = (std::f64::consts::PI, std::f64::consts::PI / n);
        let inradius = pi / (n * half.sin()) * half.cos();
        assert!((SEGMENT_INRADIUS - inradius).abs() < 1e-12, "{SEGMENT_INRADIUS} against {inradius}");
    }

    #[test]
    fn grid_ranges_tile_the_index_buffer() {
        // every level's range starts where the one before ends, and a ribbon is
        // one strip of 2 triangles a segment
        let all = circle_grid_indices();
        let mut end = 0;
        for m in LOD_MAJOR {
            for n in LOD_MINOR {
                let (first, count) = grid_range(m | n << 16);
                assert_eq!(first, end);
                assert_eq!(count, m * if n == RIBBON { 1 } else { n } * 6);
                let cell = &all[first as usize..(first + count) as usize];
                assert!(cell.iter().all(|v| *v < m * n), "{m}×{n}: an index past the grid");
                end = first + count;
            }
        }
        assert_eq!(end as usize, all.len());
    }

    #[test]
    fn lod_runs_order_as_a_stable_sort_by_level_then_distance() {
        let mut state = 12345u64;
        let mut next = || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 33) as u32
        };
        // (level, distance, original index); ties and negative distances included,
        // levels as circles and spheres pack them (the most segments of each)
        const LEVELS: [u32; 4] = [16 | RIBBON << 16, 256 | 32 << 16, 48 | 96 << 16, 1 | 1 << 16];
        for (n, translucent) in [(3000, false), (3000, true), (20_000, false), (20_000, true)] {
            let list: Vec<(u32, f32, u32)> =
                (0..n).map(|i| (LEVELS[next() as usize % 4], (next() % 200) as f32 * 0.25 - 10.0, i)).collect();
            let mut want = list.clone();
            want.sort_by(|a, b| {
                let d = if translucent { b.1.total_cmp(&a.1) } else { a.1.total_cmp(&b.1) };
                a.0.cmp(&b.0).then(d)
            });
            let (order, runs) = lod_runs(&list, translucent, |c| c.0, |c| c.1);
            let got: Vec<_> = order.iter().map(|&i| list[i as usize]).collect();
            assert_eq!(got, want);
            let mut covered = vec![false; got.len()];
            for (start, end, level) in runs {
                assert!(end > start && end - start <= PER_DRAW as u32);
                for k in start..end {
                    assert_eq!(got[k as usize].0, level);
                    covered[k as usize] = true;
                }
            }
            assert!(covered.iter().all(|c| *c));
        }
    }

    #[test]
    fn a_splat_steps_at_most_a_pixel_across_and_down_around_any_ellipse() {
        // every step of the points between neighbouring pixels, for ellipses of every
        // shape turned every way; and no more points than the edge-on one needs
        let mut worst: f64 = 0.0;
        for (a, b) in [(40.0, 40.0), (40.0, 20.0), (60.0, 3.0), (25.0, 0.0), (1.5, 0.5)] {
            let n = splat_points_for(a).ceil() as usize;
            for k in 0..=36 {
                let phi = f64::from(k) * std::f64::consts::PI / 36.0;
                let at = |i: usize| {
                    let u = std::f64::consts::TAU * i as f64 / n as f64;
                    let (x, y) = (a * u.cos(), b * u.sin());
                    (x * phi.cos() - y * phi.sin(), x * phi.sin() + y * phi.cos())
                };
                for i in 0..n {
                    let (p, q) = (at(i), at(i + 1));
                    worst = worst.max((q.0 - p.0).abs()).max((q.1 - p.1).abs());
                }
            }
        }
        assert!(worst <= 1.0, "a step of {worst} px");
        // (seen edge-on along a row the bound is met: a step of close to a pixel)
        assert!(worst > 0.99, "{worst}: more points than needed");
    }

    #[test]
    fn sphere_lod_is_the_first_level_within_the_error_bound() {
        for i in 0..300 {
            let r = 1.03f64.powi(i); // 1 px … about 7000 px
            let err = (0.5 / r).min(0.08);
            // segments needed for an outline within err · r: n ≥ π / acos(1 − err)
            let need = std::f64::consts::PI / (1.0 - err).acos();
            let want = SPHERE_LOD
                .into_iter()
                .find(|(_, n)| f64::from(*n) >= need - 1e-9)
                .unwrap_or(SPHERE_LOD[SPHERE_LOD.len() - 1]);
            assert_eq!(sphere_lod(r), want, "r = {r}");
        }
    }
}
