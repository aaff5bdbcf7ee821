//VP::Version
// The status line's triangles, in pixels from the top left.
layout(location = 0) in vec2 pixel;
uniform vec2 uViewport;
void main() {
    vec2 ndc = pixel / uViewport * 2.0 - 1.0;
    gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);  // text coordinates grow downwards
}
