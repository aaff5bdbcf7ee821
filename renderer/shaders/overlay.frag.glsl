//VP::Version
uniform vec4 uTextColour;
out vec4 outColour;
void main() { outColour = uTextColour; }
