// Line segments as lit cylinders (or cones, for arrow heads): one record per
// segment, end points with a radius at each end, colour, and whether it is a
// ribbon.
//
// A thin cylinder is a ribbon, as a thin circle is (see circles.wgsl): one quad
// along the segment, turned to face the eye and spanning the cylinder's
// silhouette, whose fragments take the round cylinder's normal. Two triangles
// instead of both faces of an 8-sided prism.

struct SegIn {
    @location(0) a_r0: vec4<f32>,
    @location(1) b_r1: vec4<f32>,
    @location(2) color: u32,
    @location(3) ribbon: u32,
};

struct SegOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) world: vec3<f32>,
    // a prism's normal; on a ribbon, the part of the normal across it
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
    // a ribbon's direction towards the eye, across the axis (zero for a prism)
    @location(3) facing: vec3<f32>,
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
    let axis_full = s.b_r1.xyz - s.a_r0.xyz;
    let len = max(length(axis_full), 1e-9);
    let axis = axis_full / len;
    let e1 = orthogonal(axis);
    let on_axis = mix(s.a_r0.xyz, s.b_r1.xyz, t);
    var out: SegOut;
    out.color = unpack_color(s.color);
    if s.ribbon == 1u {
        // the silhouette points of a cylinder of radius r seen from the eye, at
        // r (±cos a · side + sin a · facing) where sin a = r / (distance to the axis)
        let r = s.a_r0.w;
        let to_eye = globals.eye.xyz - on_axis;
        let across = to_eye - dot(to_eye, axis) * axis;
        let d = length(across);
        let facing = select(e1, across / d, d > 1e-9);
        let side = cross(facing, axis);
        let sin_a = min(r / max(d, 1e-9), 0.999);
        let cos_a = sqrt(1.0 - sin_a * sin_a);
        let sgn = f32(around[k]) * 2.0 - 1.0;
        let world = on_axis + r * (sgn * cos_a * side + sin_a * facing);
        out.pos = globals.view_proj * vec4<f32>(world, 1.0);
        out.world = world;
        out.normal = sgn * cos_a * side;
        out.facing = facing;
        return out;
    }
    let w = TAU * f32(quad + around[k]) / f32(sides);
    let e2 = cross(axis, e1);
    let radial = e1 * cos(w) + e2 * sin(w);
    let widen = polygon_radius(sides);
    let r = mix(s.a_r0.w, s.b_r1.w, t) * widen;
    // normal of a cone: tilt the radial direction by the slope
    let slope = (s.a_r0.w - s.b_r1.w) * widen / len;
    let world = on_axis + r * radial;
    out.pos = globals.view_proj * vec4<f32>(world, 1.0);
    out.world = world;
    out.normal = normalize(radial + axis * slope);
    out.facing = vec3<f32>(0.0);
    return out;
}

@fragment
fn fs_main(in: SegOut) -> @location(0) vec4<f32> {
    // a ribbon's normal is its across part plus as much facing as makes it unit
    // (a prism's facing is zero)
    let across = min(dot(in.normal, in.normal), 1.0);
    let normal = in.normal + in.facing * sqrt(1.0 - across);
    return vec4<f32>(shade(in.color.rgb, normal, in.world), in.color.a);
}
