//! The wgpu renderer: draws a [`Scene`](crate::scene::Scene) with a camera, knowing
//! nothing of egui or Rerun. Long-lived pipelines ([`Renderer`]), per-frame buffers
//! ([`Frame`]), and an offscreen target that reads back an image ([`offscreen`]).
//!
//! Circles are lit tubes generated on the GPU from one 40-byte record per circle;
//! polylines and arrows are cylinder records, points are sphere records, meshes are
//! plain triangles. 4× MSAA, 32-bit depth, sRGB output.

pub mod camera;
pub mod gpu;
pub mod labels;
mod layout;
pub mod offscreen;
mod renderer;
pub mod theme;

pub use camera::Camera;
pub use gpu::Gpu;
pub use layout::{Layout, ViewRect};
pub use renderer::{
    BILLBOARD, BILLBOARD_MAX_PX, Frame, RIBBON, RIBBON_FOLD_HIDDEN_PX, RIBBON_MAX_TUBE_PX, Renderer, SPLAT_MAX_DOT_PX,
    SPLAT_MAX_POINTS, SPLAT_MAX_TUBE_PX, circle_lod, full_target_pipeline, resolves_by_shader, uniform_layout,
};
pub use theme::Theme;

/// Why rendering could not happen.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No adapter at all.
    #[error(
        "no GPU or software graphics adapter found (install Mesa's Vulkan driver, Debian package mesa-vulkan-drivers); `versor record` needs no GPU"
    )]
    NoAdapter,
    /// `WGPU_BACKEND` names nothing usable.
    #[error("WGPU_BACKEND={0:?} {1} (vulkan, metal, dx12 or gl; unset, versor picks)")]
    NoBackend(String, &'static str),
    /// `WGPU_ADAPTER_NAME` matched nothing.
    #[error("no graphics adapter matches WGPU_ADAPTER_NAME={0:?}")]
    NoMatchingAdapter(String),
    /// The adapter lacks something the renderer needs.
    #[error(
        "the graphics adapter {adapter} lacks {lacks}, which versor's renderer needs; `versor record` needs no GPU"
    )]
    Unsupported {
        /// The adapter.
        adapter: String,
        /// What it lacks.
        lacks: &'static str,
    },
    /// The device could not be opened.
    #[error("could not open the graphics device: {0}")]
    Device(String),
    /// The requested image is larger than the device allows.
    #[error("{width}x{height} is above this adapter's limit of {max} pixels a side")]
    TooLarge {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// The limit.
        max: u32,
    },
    /// The device has no memory for a target of this size.
    #[error("{width}x{height} does not fit in the graphics device's memory (it needs about {} MiB); try a smaller size", target_mib(*width, *height, *samples))]
    OutOfMemory {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// Samples a pixel of the target.
        samples: u32,
    },
    /// Reading the image back failed.
    #[error("reading the image back from the GPU failed: {0}")]
    Readback(String),
}

/// About how much device memory a `width` × `height` target of `samples` samples a
/// pixel takes: multisampled colour and depth and the resolved image, 4 bytes a
/// sample.
fn target_mib(width: u32, height: u32, samples: u32) -> u64 {
    (u64::from(width) * u64::from(height) * 4 * (2 * u64::from(samples) + 1)) >> 20
}

/// The shader source of one pipeline with the shared helpers prepended (all but
/// `picture`, `fill` and `resolve`, which draw no scene).
#[must_use]
pub fn shader_source(pipeline: &str) -> String {
    let body = match pipeline {
        "background" => include_str!("../../shaders/background.wgsl"),
        "circles" => include_str!("../../shaders/circles.wgsl"),
        "segments" => include_str!("../../shaders/segments.wgsl"),
        "spheres" => include_str!("../../shaders/spheres.wgsl"),
        "mesh" => include_str!("../../shaders/mesh.wgsl"),
        // the window's copy of a picture: no scene, no lighting
        "picture" => return include_str!("../../shaders/picture.wgsl").to_owned(),
        // the window's panels' background: one colour
        "fill" => return include_str!("../../shaders/fill.wgsl").to_owned(),
        // the mean of a pixel's samples: no scene either
        "resolve" => return include_str!("../../shaders/resolve.wgsl").to_owned(),
        // thin circles as curves of points (a compute pass), and their keys drawn
        "splat" => include_str!("../../shaders/splat.wgsl"),
        "splat_composite" => include_str!("../../shaders/splat_composite.wgsl"),
        other => panic!("unknown pipeline {other}"),
    };
    format!("{}\n{}", include_str!("../../shaders/common.wgsl"), body)
}

/// The shader module of `pipeline` (see [`shader_source`]), labelled with its name.
#[must_use]
pub fn shader_module(device: &wgpu::Device, pipeline: &str) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(pipeline),
        source: wgpu::ShaderSource::Wgsl(shader_source(pipeline).into()),
    })
}

/// The names of the pipelines, one shader file each (`picture` is the window's,
/// which copies a rendered picture into egui's render pass, and `fill` its panels'
/// background; `resolve` averages the samples of a multisampled picture into the
/// picture, over the main view's background; `splat` is a compute pipeline that
/// draws thin circles as points and `splat_composite` draws what it found, see
/// [`Renderer::splatting`]).
pub const PIPELINES: [&str; 10] =
    ["background", "circles", "segments", "spheres", "mesh", "picture", "fill", "resolve", "splat", "splat_composite"];
