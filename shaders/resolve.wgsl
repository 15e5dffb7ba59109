// MSAA resolve: each pixel of the picture is the mean of its samples, averaged in
// linear light (loads from the sRGB target decode, the store encodes), as a
// hardware resolve of an sRGB target does. Done by a shader rather than by the
// render pass's resolve target because Mesa's software rasterizer compiles its own
// resolve shader afresh in every process (about 100 ms on two cores, never kept in
// its shader cache), while this one is cached like every other pipeline.

@group(0) @binding(0) var msaa: texture_multisampled_2d<f32>;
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
    return sum / f32(SAMPLES);
}
