// The splatted circles (splat.wgsl) drawn into the picture: one triangle over the
// view; where a pixel holds a key, the circle's colour shaded as the mean across a
// pixel-wide tube through the point there (found again from the pixel and its
// depth), at that depth, so that the depth test orders it among everything drawn
// as triangles.

@group(1) @binding(0) var<storage, read> circles: array<CircleRec>;
@group(1) @binding(1) var<uniform> view: SplatView;
@group(1) @binding(2) var<storage, read> keys: array<u32>;

struct Splat {
    @location(0) color: vec4<f32>,
    @builtin(frag_depth) depth: f32,
};

@vertex
fn vs_main(@builtin(vertex_index) vi: u32) -> @builtin(position) vec4<f32> {
    return vec4<f32>(covering_triangle(vi), 0.0, 1.0);
}

@fragment
fn fs_main(@builtin(position) pos: vec4<f32>) -> Splat {
    // (the view's own pixels: its keys are its own)
    let size = view.bits_width.yz;
    let px = min(vec2<u32>(max(pos.xy - view.rect.xy, vec2<f32>(0.0))), size - 1u);
    let key = keys[px.y * size.x + px.x];
    let index = splat_index(view, key);
    if index == 0u {
        discard;
    }
    let c = circles[index - 1u];
    // the depth step back to a distance along the line of sight (clip w)
    let w = splat_w(view, key);
    let depth = clamp(view.depth.z + view.depth.w / w, 0.0, 1.0);
    let base = unpack_color(c.color);
    // the point itself, from the pixel's centre at that depth
    let ndc = (pos.xy - view.rect.xy) / view.rect.zw * vec2<f32>(2.0, -2.0) + vec2<f32>(-1.0, 1.0);
    let h = view.world_from_clip * vec4<f32>(ndc, depth, 1.0);
    let p = h.xyz / h.w;
    let to_eye = normalize(globals.eye.xyz - p);
    // (the eye and the half vector are the same for every normal below, and each of
    // those normals is unit; see `Facing`)
    let half_v = normalize(globals.light_dir.xyz + to_eye);
    var lit = vec3<f32>(0.0);
    if c.center_radius.w > 0.0 {
        // a pixel-wide tube's colour: the mean of its shading across its silhouette,
        // at four places evenly across it (the normal there s · side + √(1 − s²) ·
        // facing, s from −1 to 1), the tube running along the circle's tangent here
        let radial = p - c.center_radius.xyz;
        let tangent = normalize(cross(c.normal_tube.xyz, radial) + vec3<f32>(1e-12));
        let facing = normalize(to_eye - dot(to_eye, tangent) * tangent + vec3<f32>(1e-12));
        let side = cross(facing, tangent);
        let fs = facing_of(side, to_eye, half_v);
        let ff = facing_of(facing, to_eye, half_v);
        for (var k = 0; k < 4; k++) {
            let s = (f32(k) - 1.5) * 0.5;
            lit += shade_facing(base.rgb, facing_mix(fs, s, ff, sqrt(1.0 - s * s)));
        }
        lit /= 4.0;
    } else {
        // a dot: the mean over its sphere's disc, the normal towards the eye and four
        // tilted 60° from it either way
        let e1 = orthogonal(to_eye);
        let e2 = cross(to_eye, e1);
        let f0 = facing_of(to_eye, to_eye, half_v);
        let f1 = facing_of(e1, to_eye, half_v);
        let f2 = facing_of(e2, to_eye, half_v);
        let front = 0.5;
        let tilt = 0.8660254;
        lit = shade_facing(base.rgb, f0);
        lit += shade_facing(base.rgb, facing_mix(f0, front, f1, tilt)) + shade_facing(base.rgb, facing_mix(f0, front, f1, -tilt));
        lit += shade_facing(base.rgb, facing_mix(f0, front, f2, tilt)) + shade_facing(base.rgb, facing_mix(f0, front, f2, -tilt));
        lit /= 5.0;
    }
    var out: Splat;
    out.color = vec4<f32>(lit, base.a);
    out.depth = depth;
    return out;
}
