#version 330 core
// Depth peeling's full-viewport passes: a peeled layer (straight alpha) goes under the
// layers before it with premultiplied alpha, and the accumulated layers (premultiplied
// already) go over the frame. The blend functions do the rest (see renderer.cpp).
uniform sampler2D uLayer;
uniform bool uPremultiply;
out vec4 fragColor;

void main() {
    vec4 c = texelFetch(uLayer, ivec2(gl_FragCoord.xy), 0);
    fragColor = uPremultiply ? vec4(c.rgb * c.a, c.a) : c;
}
