// The window's picture: the offscreen renderer's image copied into egui's render
// pass by one triangle that covers the viewport (set to the picture's pixels).
//
// `fs_main` reads texel for pixel (the picture drawn at the window's size: exact,
// no blending, no filtering, no colour conversion — a software rasterizer paid
// 30 ms a 1280×720 frame for egui's blended, filtered, dithered image); `fs_smooth`
// samples bilinearly (the rough picture, half the size each way, while moving).
//
// `fs_main` samples its texel with a nearest sampler at the texel's centre rather
// than loading it by index: the same texel, and Mesa's software rasterizer takes
// a sampled read quicker (a still 1280×720 frame 7.9 → 6.4 ms, two cores).

struct PictureOut {
    @builtin(position) pos: vec4<f32>,
    // 0..1 across the viewport, top to bottom
    @location(0) uv: vec2<f32>,
};

@group(0) @binding(0) var picture: texture_2d<f32>;
@group(0) @binding(1) var smooth_sampler: sampler;
@group(0) @binding(2) var nearest_sampler: sampler;

@vertex
fn vs_main(@builtin(vertex_index) vi: u32) -> PictureOut {
    // (0,0), (2,0), (0,2): one triangle over the whole viewport
    let uv = vec2<f32>(f32((vi << 1u) & 2u), f32(vi & 2u));
    var out: PictureOut;
    out.pos = vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0);
    out.uv = uv;
    return out;
}

@fragment
fn fs_main(in: PictureOut) -> @location(0) vec4<f32> {
    // the viewport is the picture's size, so uv · size is texel k's centre, k + ½,
    // at pixel k: the nearest texel is k
    return vec4<f32>(textureSample(picture, nearest_sampler, in.uv).rgb, 1.0);
}

@fragment
fn fs_smooth(in: PictureOut) -> @location(0) vec4<f32> {
    return vec4<f32>(textureSampleLevel(picture, smooth_sampler, in.uv, 0.0).rgb, 1.0);
}
