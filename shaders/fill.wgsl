// The window's panels' background: one colour over the viewport (set to each part
// of the window around the picture in turn), under everything egui draws. egui's
// own fill of a panel runs its textured, blended, dithered shader at every pixel,
// which a software rasterizer paid about 7 ms a frame for a 396-pixel side panel of
// a 1280×720 window (a 1000-pixel one: 17 ms); this is a store a pixel.

// the colour as the window's format takes it (sRGB-encoded where the format is
// not sRGB, linear where it is), alpha 1
@group(0) @binding(0) var<uniform> fill: vec4<f32>;

@vertex
fn vs_main(@builtin(vertex_index) vi: u32) -> @builtin(position) vec4<f32> {
    // (-1,-1), (3,-1), (-1,3): one triangle over the whole viewport
    return vec4<f32>(f32(i32(vi & 1u) * 4 - 1), f32(i32(vi >> 1u) * 4 - 1), 0.0, 1.0);
}

@fragment
fn fs_main() -> @location(0) vec4<f32> {
    return fill;
}
