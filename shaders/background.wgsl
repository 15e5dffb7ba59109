// Background: a full-viewport triangle with a vertical gradient, written at the far
// plane so that it also clears the depth of an inset view. (Where the picture is
// resolved by resolve.wgsl, the main view's is composited there instead, to the
// same gradient.)

struct BgOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) t: f32,
};

@vertex
fn vs_main(@builtin(vertex_index) vi: u32) -> BgOut {
    let corner = covering_triangle(vi);
    var out: BgOut;
    out.pos = vec4<f32>(corner, 1.0, 1.0);
    out.t = clamp(corner.y * 0.5 + 0.5, 0.0, 1.0);
    return out;
}

@fragment
fn fs_main(in: BgOut) -> @location(0) vec4<f32> {
    return vec4<f32>(mix(globals.bg_bottom.rgb, globals.bg_top.rgb, in.t), 1.0);
}
