// Shading for raycast.frag.glsl, inserted at its VP::Lighting slot when the scene is shaded;
// the march component (renderer/components/march.h) declares uLight and uGradientRamp.
// Blinn-Phong with a headlight (half vector = light = view), two-sided.
vec3 shade(vec3 colour, vec3 g, float strength, vec3 view) {
    float m = length(g);
    vec3 n = g / max(m, 1e-20);
    float d = abs(dot(n, view));
    float s = d * d;  // specular exponent 32 by squaring: pow costs a log and an exp
    s *= s;
    s *= s;
    s *= s;
    s *= s;
    vec3 lit = colour * (uLight.x + uLight.y * d) + vec3(uLight.z * s);
    return mix(colour, lit, strength);
}
