//VP::Version
precision highp float;
// The live probability at the voxel centres of slice uSlice, into a float target: the same
// generated fetches and network as the ray caster, so tests can compare it with the CPU per voxel.
//VP::Declarations
//VP::Atlas
out vec4 outColour;
void main() {
    vec3 p = vec3(gl_FragCoord.xy * uVoxel.xy, (uSlice + 0.5) * uVoxel.z);
//VP::LiveProbability
    outColour = vec4(live, 0.0, 0.0, 1.0);
}
