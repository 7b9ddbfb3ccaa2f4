#version 330 core
// Flat shading without per-corner normals: the face normal comes from the screen-space
// derivatives of the view-space position, and the face color from a texture buffer
// indexed by the triangle number, so vertices stay shared between faces.
in vec3 vViewPosition;
uniform samplerBuffer uTriangleColors;
uniform vec3 uLightDirections[3];  // view space, pointing towards the light
uniform vec3 uLightColors[3];
uniform vec3 uAmbient;
uniform float uOpacity;            // 1 - the mesh's transparency
uniform vec4 uTint;                // highlight: rgb, amount (0 = none)
uniform bool uLit;                 // false: unlit (the face color as is)
out vec4 fragColor;

void main() {
    vec4 base = texelFetch(uTriangleColors, gl_PrimitiveID);
    if (base.a <= 0.0) {
        discard;  // hidden face
    }
    vec3 color = base.rgb;
    if (uLit) {
        // Always faces the viewer, so both sides of a face are lit alike.
        vec3 normal = normalize(cross(dFdx(vViewPosition), dFdy(vViewPosition)));
        vec3 light = uAmbient;
        for (int i = 0; i < 3; ++i) {
            light += uLightColors[i] * max(dot(normal, uLightDirections[i]), 0.0);
        }
        color *= light;
    }
    fragColor = vec4(mix(color, uTint.rgb, uTint.a), base.a * uOpacity);
}
