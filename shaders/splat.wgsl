// Thin circles as curves of points: a compute pass, one workgroup a circle, that
// projects points along it (as many as its record says: each step at most a pixel
// across and a pixel down where it is largest on the screen) and keeps, in each
// pixel of the view, the key of the nearest (`splat_key`: depth, then circle) by an
// atomic max. A small point comes as a circle of radius 0 and is splatted as a disc
// of pixels. No triangles: on a software rasterizer each of a fine curve's
// triangles costs its set-up and its binning, where a point costs a few
// instructions. Order free: the max of a set is the same whatever order its
// members come in. splat_composite.wgsl draws the keys.

@group(1) @binding(0) var<storage, read> circles: array<CircleRec>;
@group(1) @binding(1) var<uniform> view: SplatView;
@group(1) @binding(2) var<storage, read_write> keys: array<atomic<u32>>;

// one SIMD row of a software rasterizer (8 lanes of 32 bits in 256), so that a
// small circle's few points do not leave most of a wider group idle
const LANES: u32 = 8u;

// The larger of the pixel's key and `key` kept in it. A plain load first: a key only
// grows, so one already as large needs no atomic (which a software rasterizer runs
// as a compare-and-swap loop, lane by lane), and most points of a dense picture are
// behind another or in a pixel their own circle's point before them took.
fn keep_nearest(pixel: u32, key: u32) {
    if atomicLoad(&keys[pixel]) < key {
        atomicMax(&keys[pixel], key);
    }
}

// Whether a point at `clip` is behind the eye, or nearer than the near plane or
// beyond the far one (wgpu's depth runs from 0 at the near plane to 1 at the far one).
fn out_of_depth(clip: vec4<f32>) -> bool {
    return clip.w <= 0.0 || clip.z < 0.0 || clip.z > clip.w;
}

// Normalized device coordinates to the view's pixels, from its top left corner.
fn to_pixels(ndc: vec2<f32>) -> vec2<f32> {
    return (ndc * vec2<f32>(0.5, -0.5) + 0.5) * view.rect.zw;
}

@compute @workgroup_size(LANES)
fn cs_main(@builtin(workgroup_id) group: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>,
           @builtin(local_invocation_index) lane: u32) {
    let ci = group.x + group.y * groups.x;
    if ci >= arrayLength(&circles) {
        return;
    }
    let c = circles[ci];
    let size = view.bits_width.yz;
    let rad = c.center_radius.w;
    let centre = globals.view_proj * vec4<f32>(c.center_radius.xyz, 1.0);
    if rad == 0.0 {
        // a point: a disc of `lod` pixels' radius (f32 bits) at the sphere's front,
        // over the square of `points` pixels a side about its centre
        if out_of_depth(centre) {
            return;
        }
        let radius_px = bitcast<f32>(c.lod);
        let side = max(c.points, 1u);
        let middle = to_pixels(centre.xy / centre.w);
        let key = splat_key(view, centre.w - c.normal_tube.w, ci + 1u);
        let reach = radius_px * radius_px;
        for (var k = lane; k < side * side; k += LANES) {
            let d = vec2<i32>(i32(k % side), i32(k / side)) - i32(side / 2u);
            let p = vec2<i32>(floor(middle)) + d;
            // the pixels whose centres the disc covers, as a sphere's billboard with
            // one sample a pixel draws them, and the one its centre is in
            let off = vec2<f32>(p) + 0.5 - middle;
            let inside = dot(off, off) <= reach || all(d == vec2<i32>(0));
            if !inside || any(p < vec2<i32>(0)) || any(p >= vec2<i32>(size)) {
                continue;
            }
            keep_nearest(u32(p.y) * size.x + u32(p.x), key);
        }
        return;
    }
    let n = normalize(c.normal_tube.xyz);
    let e1 = orthogonal(n);
    let e2 = cross(n, e1);
    let count = max(c.points, 1u);
    // the circle in clip space, centre + cos u · E1 + sin u · E2 (the projection is
    // linear before the divide), and each lane's point turned on by LANES steps a
    // time: a few multiply-adds a point instead of two sines and a matrix
    let axis1 = globals.view_proj * vec4<f32>(rad * e1, 0.0);
    let axis2 = globals.view_proj * vec4<f32>(rad * e2, 0.0);
    let step = TAU / f32(count);
    let turn = vec2<f32>(cos(step * f32(LANES)), sin(step * f32(LANES)));
    var at = vec2<f32>(cos(step * f32(lane)), sin(step * f32(lane)));
    for (var k = lane; k < count; k += LANES) {
        let clip = centre + at.x * axis1 + at.y * axis2;
        at = vec2<f32>(at.x * turn.x - at.y * turn.y, at.y * turn.x + at.x * turn.y);
        if out_of_depth(clip) {
            continue;
        }
        let ndc = clip.xy / clip.w;
        if abs(ndc.x) >= 1.0 || abs(ndc.y) >= 1.0 {
            continue;
        }
        // (the view's own pixels: its keys are its own)
        let p = min(vec2<u32>(to_pixels(ndc)), size - 1u);
        keep_nearest(p.y * size.x + p.x, splat_key(view, clip.w, ci + 1u));
    }
}
