#version 330 core
// Edges as screen-aligned quads: core profile has no wide lines. The edge's color and
// width (pixels) come from texture buffers indexed by the edge number; uUniformWidthPx > 0
// draws every edge that wide instead.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform samplerBuffer uEdgeColors;
uniform vec2 uViewportPx;
uniform samplerBuffer uEdgeWidths;
uniform float uWidthScale;      // multiplies the edges' own widths
uniform float uUniformWidthPx;  // > 0: the width of every edge
uniform float uDepthBias;  // in NDC, pulls edges in front of the faces they bound
flat out vec4 gColor;
noperspective out float gAlongPx;

void main() {
    vec4 color = texelFetch(uEdgeColors, gl_PrimitiveIDIn);
    if (color.a <= 0.0) {
        return;  // hidden edge
    }
    float widthPx = uUniformWidthPx > 0.0
                        ? uUniformWidthPx
                        : texelFetch(uEdgeWidths, gl_PrimitiveIDIn).r * uWidthScale;
    if (!(widthPx > 0.0)) {
        return;
    }
    vec4 p0 = gl_in[0].gl_Position;
    vec4 p1 = gl_in[1].gl_Position;
    // Clip against the near plane (z = -w) so the division below stays valid.
    float d0 = p0.z + p0.w;
    float d1 = p1.z + p1.w;
    if (d0 < 0.0 && d1 < 0.0) {
        return;
    }
    if (d0 < 0.0) {
        p0 = mix(p0, p1, d0 / (d0 - d1));
    } else if (d1 < 0.0) {
        p1 = mix(p1, p0, d1 / (d1 - d0));
    }
    vec2 s0 = 0.5 * p0.xy / p0.w * uViewportPx;
    vec2 s1 = 0.5 * p1.xy / p1.w * uViewportPx;
    vec2 direction = s1 - s0;
    float lengthPx = length(direction);
    direction = lengthPx > 1e-6 ? direction / lengthPx : vec2(1.0, 0.0);
    vec2 offset = vec2(-direction.y, direction.x) * widthPx / uViewportPx;
    gColor = color;
    gAlongPx = 0.0;
    gl_Position = vec4(p0.xy + offset * p0.w, p0.z - uDepthBias * p0.w, p0.w);
    EmitVertex();
    gAlongPx = 0.0;
    gl_Position = vec4(p0.xy - offset * p0.w, p0.z - uDepthBias * p0.w, p0.w);
    EmitVertex();
    gAlongPx = lengthPx;
    gl_Position = vec4(p1.xy + offset * p1.w, p1.z - uDepthBias * p1.w, p1.w);
    EmitVertex();
    gAlongPx = lengthPx;
    gl_Position = vec4(p1.xy - offset * p1.w, p1.z - uDepthBias * p1.w, p1.w);
    EmitVertex();
    EndPrimitive();
}
