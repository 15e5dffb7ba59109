// Line segments as lit cylinders (or cones, for arrow heads): one record per
// segment, end points with a radius at each end, colour.

struct SegIn {
    @location(0) a_r0: vec4<f32>,
    @location(1) b_r1: vec4<f32>,
    @location(2) color: u32,
};

@vertex
fn vs_main(@builtin(vertex_index) vi: u32, s: SegIn) -> LitOut {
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
    return lit_vertex(world, normal, s.color);
}

@fragment
fn fs_main(in: LitOut) -> @location(0) vec4<f32> {
    return lit_fragment(in, in.normal);
}
