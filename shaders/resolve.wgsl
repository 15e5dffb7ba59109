// MSAA resolve: each pixel of the picture is the mean of its samples, averaged in
// linear light (loads from the sRGB target decode, the store encodes), as a
// hardware resolve of an sRGB target does. Done by a shader rather than by the
// render pass's resolve target because Mesa's software rasterizer compiles its own
// resolve shader afresh in every process (about 100 ms on two cores, never kept in
// its shader cache), while this one is cached like every other pipeline.
//
// The main view's background is composited here rather than drawn first: the
// samples it would have shown are transparent (premultiplied: colour and alpha 0),
// so the picture is mean + (1 − mean alpha) · background, which is what drawing it
// first gives (blending over it is associative) without a full-picture pass written
// sample by sample. The gradient is background.wgsl's.

struct Backdrop {
    top: vec4<f32>,
    bottom: vec4<f32>,
    // the main view: x, y, width, height in pixels
    rect: vec4<f32>,
};

@group(0) @binding(0) var msaa: texture_multisampled_2d<f32>;
@group(0) @binding(1) var<uniform> backdrop: Backdrop;
// the target's samples a pixel, set when the pipeline is made (a constant trip
// count, so that the loop below is unrolled)
override SAMPLES: u32 = 4u;

@vertex
fn vs_main(@builtin(vertex_index) vi: u32) -> @builtin(position) vec4<f32> {
    // (-1,-1), (3,-1), (-1,3): one triangle over the whole target
    let x = f32(i32(vi & 1u) * 4 - 1);
    let y = f32(i32(vi >> 1u) * 4 - 1);
    return vec4<f32>(x, y, 0.0, 1.0);
}

@fragment
fn fs_main(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let p = vec2<u32>(pos.xy);
    var sum = vec4<f32>(0.0);
    for (var i = 0u; i < SAMPLES; i++) {
        sum += textureLoad(msaa, p, i32(i));
    }
    let mean = sum / f32(SAMPLES);
    let r = backdrop.rect;
    let inside = all(pos.xy >= r.xy) && all(pos.xy < r.xy + r.zw);
    // background.wgsl's gradient at this pixel: its triangle's t runs from 0 at the
    // view's bottom edge (y = −1) to 1 at y = 3, so it is (y + 1) / 4 here
    let y = 1.0 - 2.0 * (pos.y - r.y) / max(r.w, 1.0);
    let t = clamp(y * 0.5 + 0.5, 0.0, 1.0) * 0.5;
    let bg = select(vec3<f32>(0.0), mix(backdrop.bottom.rgb, backdrop.top.rgb, t), inside);
    return vec4<f32>(mean.rgb + (1.0 - mean.a) * bg, 1.0);
}
