#version 330 core
// A box around the sphere of each vertex or, with NB_CYLINDER, around the cylinder of each
// edge (color and diameter from texture buffers indexed by the edge number). The fragment
// shader casts a ray through each of its pixels, so the box only has to contain the shape.
#ifdef NB_CYLINDER
layout(lines) in;
uniform samplerBuffer uEdgeColors;
uniform samplerBuffer uEdgeWidths;
uniform float uUniformWidth;  // > 0: the diameter of every cylinder
#else
layout(points) in;
in vec4 vColor[];
in float vSize[];
#endif
layout(triangle_strip, max_vertices = 24) out;
in vec3 vViewPosition[];
uniform mat4 uClipFromView;
flat out vec4 gColor;
flat out vec3 gEndA;  // the sphere's centre, or the cylinder's axis from A to B
flat out vec3 gEndB;
flat out float gRadius;
out vec3 gViewPosition;

void main() {
#ifdef NB_CYLINDER
    vec4 color = texelFetch(uEdgeColors, gl_PrimitiveIDIn);
    float radius = 0.5 * (uUniformWidth > 0.0 ? uUniformWidth
                                              : texelFetch(uEdgeWidths, gl_PrimitiveIDIn).r);
    vec3 a = vViewPosition[0];
    vec3 b = vViewPosition[1];
#else
    vec4 color = vColor[0];
    float radius = 0.5 * vSize[0];
    vec3 a = vViewPosition[0];
    vec3 b = a;
#endif
    if (color.a <= 0.0 || !(radius > 0.0)) {
        return;  // hidden element
    }
    vec3 axis = b - a;
    float halfLength = 0.5 * length(axis);
    vec3 u = halfLength > 1e-6 * radius ? axis / (2.0 * halfLength) : vec3(0.0, 0.0, 1.0);
    vec3 helper = abs(u.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    vec3 v = normalize(cross(u, helper));
    vec3 w = cross(u, v);
    vec3 middle = 0.5 * (a + b);
    vec3 extent[3] = vec3[3](w * radius, v * radius, u * (halfLength + radius));
    // Six faces, each a strip of four corners.
    for (int face = 0; face < 6; ++face) {
        int k = face >> 1;
        float side = (face & 1) == 0 ? -1.0 : 1.0;
        for (int corner = 0; corner < 4; ++corner) {
            float c0 = float(corner & 1) * 2.0 - 1.0;
            float c1 = float(corner >> 1) * 2.0 - 1.0;
            vec3 p = middle + extent[k] * side + extent[(k + 1) % 3] * c0 +
                     extent[(k + 2) % 3] * c1;
            gColor = color;
            gEndA = a;
            gEndB = b;
            gRadius = radius;
            gViewPosition = p;
            gl_Position = uClipFromView * vec4(p, 1.0);
            EmitVertex();
        }
        EndPrimitive();
    }
}
