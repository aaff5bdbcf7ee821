//VP::Version
precision highp float;
// The ray caster: one full-screen pass that marches each pixel's ray front to back through the
// volume's box. What depends on the scene fills the VP:: slots, generated per layout by
// renderer/shader_generator.cpp: the uniforms of the shader components (renderer/components/:
// exactly the enabled inputs and materials, the live network, the march's own), and sample_at's
// body (one sample's fetches, network and material colours). Bricked scenes fetch through the
// page table and the brick atlas (the Atlas slot, components/brick_pages.h).
//VP::Declarations
//VP::Atlas
//VP::Lighting
//VP::March
out vec4 outColour;

bool brick_occupied(ivec3 b) {
    int i = (b.z * uBrickCount.y + b.y) * uBrickCount.x + b.x;
    uint word = uOccupancy[i >> 5];
    return ((word >> uint(i & 31)) & 1u) != 0u || !uSkipEmpty;
}

// Samples at texture coordinate p, looking along rd: premultiplied colour and opacity.
vec4 sample_at(vec3 p, vec3 rd) {
//VP::SampleBody
}

vec2 box_interval(vec3 ro, vec3 rd) {
    vec3 inv = 1.0 / rd;
    vec3 a = (uBoxMin - ro) * inv, b = (uBoxMax - ro) * inv;
    vec3 lo = min(a, b), hi = max(a, b);
    return vec2(max(max(lo.x, lo.y), max(lo.z, 0.0)), min(min(hi.x, hi.y), hi.z));
}

// The ray interval inside the cut-away region (the intersection of both half-spaces).
vec2 cut_interval(vec3 ro, vec3 rd) {
    vec2 c = vec2(-1e30, 1e30);
    for (int i = 0; i < 2; ++i) {
        vec4 plane = i == 0 ? uCut0 : uCut1;
        float s = dot(plane.xyz, ro) - plane.w, v = dot(plane.xyz, rd);
        float t = -s / v;
        if (abs(v) < 1e-12) c = s > 0.0 ? c : vec2(1e30, -1e30);
        else if (v > 0.0) c.x = max(c.x, t);
        else c.y = min(c.y, t);
    }
    return c;
}

//VP::PixelHash
// The same jitter on the CPU reference and in every frame, with no visible structure between
// neighbouring pixels.
float jitter_of(uvec2 q) {
    return float(pixel_hash(q.x, q.y) & 65535u) / 65536.0;
}

void main() {
    vec2 ndc = gl_FragCoord.xy / uViewport * 2.0 - 1.0;
    vec4 near = uInvViewProj * vec4(ndc, -1.0, 1.0);
    vec4 far = uInvViewProj * vec4(ndc, 1.0, 1.0);
    vec3 ro = near.xyz / near.w;
    vec3 rd = normalize(far.xyz / far.w - ro);
    vec2 span = box_interval(ro, rd);
    vec2 cut = cut_interval(ro, rd);
    float jitter = uStep * uJitter * jitter_of(uvec2(gl_FragCoord.xy));
    float t = span.x + jitter;
    vec3 dp = rd * uTexScale * uBrickScale;  // brick coordinates per unit of t
    vec3 exit_side = step(0.0, dp);
    vec4 acc = vec4(0.0);
    for (int i = 0; i < uMaxSteps; ++i) {
        // Breaking (not branching) is what saves work on a SIMD rasteriser: every iteration
        // costs a full sample, so empty bricks are crossed in one iteration.
        if (t > span.y || acc.a > 0.98) break;  // early termination
        t = (t >= cut.x && t < cut.y) ? cut.y : t;
        vec3 p = (ro + rd * t) * uTexScale + uTexOffset;
        vec3 q = clamp(p, 0.0, 1.0) * uBrickScale;
        ivec3 b = min(ivec3(q), uBrickCount - 1);
        bool occupied = brick_occupied(b);
        vec4 c = sample_at(p, rd) * float(t <= span.y && occupied);
        // Material opacities arrive corrected for the step (exact at probability 0 and 1).
        acc += (1.0 - acc.a) * c;
        vec3 to_exit = (vec3(b) + exit_side - q) / dp;
        float brick_exit = t + min(min(to_exit.x, to_exit.y), to_exit.z);
        t = occupied ? t + uStep : max(t + uStep, brick_exit + jitter);
    }
    outColour = vec4(acc.rgb + (1.0 - acc.a) * uBackground, 1.0);
}
