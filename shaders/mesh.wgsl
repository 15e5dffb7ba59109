// Triangle meshes (bodies, joints, the belt), already in world space, lit.

struct MeshIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: u32,
};

@vertex
fn vs_main(v: MeshIn) -> LitOut {
    return lit_vertex(v.position, v.normal, v.color);
}

@fragment
fn fs_main(in: LitOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    return lit_fragment(in, select(-in.normal, in.normal, front));
}
