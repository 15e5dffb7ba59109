// Points as lit spheres: one record per point (centre, radius, colour, a level of
// detail: rings | segments << 16, chosen on the CPU from its size on screen, and
// that size in pixels); the latitude-longitude grid is generated from vertex_index.
//
// A small sphere (level 1 | 1 << 16) is a billboard instead: one square facing the
// eye, at the sphere's front (a polyline's joint: behind its centre, so that the
// cylinders meeting there cover it but at the gap of a bend), spanning its
// silhouette and a pixel more; its
// fragments take the normal of the sphere behind them and their coverage of its
// disc, which the opaque pipeline turns into MSAA samples (alpha to coverage) and
// the translucent one blends. Two triangles instead of 36 to 9216, and a round
// outline at any size.

struct SphereIn {
    @location(0) center_radius: vec4<f32>,
    @location(1) color: u32,
    @location(2) lod: u32,
    @location(3) radius_px: f32,
    // where a billboard stands, in radii towards the eye: 1 (the front) for a
    // point, −1 (behind the centre) for a polyline's joint
    @location(4) lift: f32,
    // a joint's tube direction (zero for a point): shaded as that tube (`as_tube_normal`)
    @location(5) axis: vec3<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) vi: u32, s: SphereIn) -> RoundOut {
    let rings = s.lod & 0xffffu;
    let segs = s.lod >> 16u;
    let quad = vi / 6u;
    let k = vi % 6u;
    var di = array<u32, 6>(0u, 1u, 0u, 0u, 1u, 1u);
    var dj = array<u32, 6>(0u, 0u, 1u, 1u, 0u, 1u);
    let c = s.center_radius.xyz;
    let r = near_thinned(s.center_radius.w, c);
    if rings == 1u && segs == 1u {
        let to_eye = globals.eye.xyz - c;
        let d = length(to_eye);
        let facing = to_eye / max(d, 1e-9);
        let right = orthogonal(facing);
        let up = cross(facing, right);
        // the silhouette cone (half-angle a, sin a = r / d) cut by the plane
        // d − lift·r from the eye: a circle of radius (d − lift·r) tan a, with
        // tan a = r / √(d² − r²)
        let inside = d <= r * 1.001;
        let push = select(s.lift * r, 0.0, inside);
        let half = select((d - push) * r / sqrt(max(d * d - r * r, 1e-12)), r, inside);
        // a pixel beyond the disc, so that its edge is covered smoothly
        let m = 1.0 + 1.5 / max(s.radius_px, 0.25);
        let uv = vec2<f32>(f32(di[k]) * 2.0 - 1.0, f32(dj[k]) * 2.0 - 1.0) * m;
        let across = uv.x * right + uv.y * up;
        let world = c + push * facing + half * across;
        // the normal across it in radii; the coverage ramp centred on the edge for
        // a point, half a pixel in for a joint, which must not show past the
        // cylinders' own edges
        return round_vertex(world, across, s.color, facing, select(0.0, 0.5, s.lift < 0.0), s.axis);
    }
    let i = quad % segs + di[k];
    let j = quad / segs + dj[k];
    let lon = TAU * f32(i) / f32(segs);
    let lat = 3.14159265 * (f32(j) / f32(rings) - 0.5);
    let n = vec3<f32>(cos(lat) * cos(lon), cos(lat) * sin(lon), sin(lat));
    return round_vertex(c + r * n, n, s.color, vec3<f32>(0.0), 0.0, s.axis);
}

@fragment
fn fs_main(in: RoundOut) -> @location(0) vec4<f32> {
    // distance from the centre of a billboard's disc in radii, and a pixel of it
    // (derivatives taken before any fragment is discarded; their length, not
    // fwidth's sum, which is up to √2 too wide across a diagonal edge)
    let rho = length(in.normal);
    let pixel = length(vec2<f32>(dpdx(rho), dpdy(rho)));
    if dot(in.facing, in.facing) < 0.25 {
        return vec4<f32>(shade(in.color.rgb, as_tube_normal(normalize(in.normal), in.axis), in.world), in.color.a);
    }
    // the part of the pixel inside the edge, as for a straight edge across it
    let cover = clamp((1.0 - rho) / max(pixel, 1e-6) + 0.5 - in.ramp, 0.0, 1.0);
    // none of the disc here; with one sample a pixel, less than half of it
    if cover <= globals.segments.z {
        discard;
    }
    let n = as_tube_normal(round_normal(in.normal, in.facing), in.axis);
    return vec4<f32>(shade(in.color.rgb, n, in.world), in.color.a * cover);
}
