// The window's picture: the offscreen renderer's image copied into egui's render
// pass by one triangle that covers the viewport (set to the picture's pixels).
//
// `fs_main` reads texel for pixel (the picture drawn at the window's size: exact,
// no blending, no filtering, no colour conversion — a software rasterizer paid
// 30 ms a 1280×720 frame for egui's blended, filtered, dithered image); `fs_smooth`
// samples bilinearly (the rough picture, half the size each way, while moving).

struct PictureOut {
    @builtin(position) pos: vec4<f32>,
    // 0..1 across the viewport, top to bottom
    @location(0) uv: vec2<f32>,
};

@group(0) @binding(0) var picture: texture_2d<f32>;
@group(0) @binding(1) var smooth_sampler: sampler;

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
    let size = textureDimensions(picture);
    // uv · size is the texel's centre (k + ½) here, so its floor is the texel
    let texel = min(vec2<u32>(in.uv * vec2<f32>(size)), size - vec2<u32>(1u));
    return vec4<f32>(textureLoad(picture, texel, 0).rgb, 1.0);
}

@fragment
fn fs_smooth(in: PictureOut) -> @location(0) vec4<f32> {
    return vec4<f32>(textureSampleLevel(picture, smooth_sampler, in.uv, 0.0).rgb, 1.0);
}
