// Line segments as lit cylinders (or cones, for arrow heads): one record per
// segment, end points with a radius at each end, colour, and the distances from
// the origin between which it fades out (a line cut at a view's reach; f32's
// largest, twice, for none).

struct SegIn {
    @location(0) a_r0: vec4<f32>,
    @location(1) b_r1: vec4<f32>,
    @location(2) color: u32,
    @location(3) fade: vec2<f32>,
};

struct SegOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
    @location(3) @interpolate(flat) fade: vec2<f32>,
};

struct SegFrag {
    @location(0) color: vec4<f32>,
    @builtin(sample_mask) mask: u32,
};

@vertex
fn vs_main(@builtin(vertex_index) vi: u32, s: SegIn) -> SegOut {
    let sides = u32(globals.segments.y);
    let quad = vi / 6u;
    let k = vi % 6u;
    // (along, around) corners of the quad's two triangles
    var along = array<u32, 6>(0u, 1u, 0u, 0u, 1u, 1u);
    var around = array<u32, 6>(0u, 0u, 1u, 1u, 0u, 1u);
    let t = f32(along[k]);
    let w = TAU * f32(quad + around[k]) / f32(sides);
    let axis_full = s.b_r1.xyz - s.a_r0.xyz;
    let len = max(length(axis_full), 1e-9);
    let axis = axis_full / len;
    let e1 = orthogonal(axis);
    let e2 = cross(axis, e1);
    let radial = e1 * cos(w) + e2 * sin(w);
    let widen = polygon_radius(sides);
    let r0 = near_thinned(s.a_r0.w, s.a_r0.xyz);
    let r1 = near_thinned(s.b_r1.w, s.b_r1.xyz);
    let r = mix(r0, r1, t) * widen;
    // normal of a cone: tilt the radial direction by the slope
    let slope = (r0 - r1) * widen / len;
    let normal = normalize(radial + axis * slope);
    let world = mix(s.a_r0.xyz, s.b_r1.xyz, t) + r * radial;
    let lit = lit_vertex(world, normal, s.color);
    return SegOut(lit.pos, lit.world, lit.normal, lit.color, s.fade);
}

// The share of a pixel a fading segment covers at distance `r` from the origin:
// 1 − smoothstep(from, to, r), or a cut at `from` where `to` is no farther
// (`scene::Fade`); one that does not fade comes with both at f32's largest.
fn fade_coverage(fade: vec2<f32>, r: f32) -> f32 {
    if fade.y <= fade.x {
        return select(0.0, 1.0, r < fade.x);
    }
    return 1.0 - smoothstep(fade.x, fade.y, r);
}

// Interleaved gradient noise (Jimenez 2014): a fixed value in [0, 1) for each
// pixel, evenly spread over any few neighbours, so that the picture is the same
// at every run.
fn pixel_noise(p: vec2<f32>) -> f32 {
    return fract(52.9829189 * fract(dot(floor(p), vec2<f32>(0.06711056, 0.00583715))));
}

// The samples a fragment covering `coverage` of its pixel keeps: that share of the
// pixel's samples, rounded up or down by the pixel's noise so that neighbours
// average to it, and a different run of samples in neighbouring pixels. With one
// sample a pixel, the pixel is kept or left.
fn coverage_mask(coverage: f32, p: vec2<f32>) -> u32 {
    let n = max(u32(globals.segments.x), 1u);
    let noise = pixel_noise(p);
    let kept = min(u32(floor(coverage * f32(n) + noise)), n);
    if kept >= n {
        return 0xffffffffu;
    }
    let run = (1u << kept) - 1u;
    let turn = u32(floor(pixel_noise(p.yx + vec2<f32>(17.0, 29.0)) * f32(n))) % n;
    let all = (1u << n) - 1u;
    return ((run << turn) | (run >> (n - turn))) & all;
}

@fragment
fn fs_main(in: SegOut) -> SegFrag {
    let lit = LitOut(in.pos, in.world, in.normal, in.color);
    let coverage = fade_coverage(in.fade, length(in.world));
    return SegFrag(lit_fragment(lit, in.normal), coverage_mask(coverage, in.pos.xy));
}

// The same, keeping or leaving whole pixels: for wgpu's GL backend, whose GLSL
// naga writes with a sample mask GL does not compile (gfx-rs/wgpu#4335).
@fragment
fn fs_pixels(in: SegOut) -> @location(0) vec4<f32> {
    let coverage = fade_coverage(in.fade, length(in.world));
    if coverage < 1.0 && pixel_noise(in.pos.xy) >= coverage {
        discard;
    }
    let lit = LitOut(in.pos, in.world, in.normal, in.color);
    return lit_fragment(lit, in.normal);
}
