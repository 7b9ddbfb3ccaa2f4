#version 330 core
// Vertices as screen-aligned squares of vSize pixels (a disc after the fragment shader
// unless uSquare): point sizes set from a shader are not portable in core profile.
// uUniformSizePx > 0 draws every vertex that size instead.
layout(points) in;
layout(triangle_strip, max_vertices = 4) out;
in vec4 vColor[];
in float vSize[];
uniform vec2 uViewportPx;
uniform float uSizeScale;      // multiplies the vertices' own sizes
uniform float uUniformSizePx;  // > 0: the size of every vertex
uniform float uDepthBias;      // in NDC, pulls points in front of the edges they end
flat out vec4 gColor;
out vec2 gCorner;

void main() {
    vec4 center = gl_in[0].gl_Position;
    float sizePx = uUniformSizePx > 0.0 ? uUniformSizePx : vSize[0] * uSizeScale;
    if (vColor[0].a <= 0.0 || center.w <= 0.0 || !(sizePx > 0.0)) {
        return;  // hidden vertex, or behind the eye
    }
    vec2 halfSize = vec2(sizePx) / uViewportPx * center.w;
    float z = center.z - uDepthBias * center.w;
    gColor = vColor[0];
    for (int i = 0; i < 4; ++i) {
        vec2 corner = vec2(float(i & 1), float(i >> 1)) * 2.0 - 1.0;
        gCorner = corner;
        gl_Position = vec4(center.xy + corner * halfSize, z, center.w);
        EmitVertex();
    }
    EndPrimitive();
}
