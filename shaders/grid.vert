#version 330 core
// The ground grid and the axes (r_grid), drawn without vertex data: gl_VertexID names the
// line and its end. Lines 0 .. 2n run along the first ground axis (x), at i - n spacings
// along the second (y, or z when y is up); lines 2n+1 .. 4n+1 the other way; then the x, y
// and z axes from the origin out to the grid's edge, drawn last so they cover the grid
// line under them (depth test GL_LEQUAL).
uniform mat4 uClipFromWorld;
uniform float uSpacing;
uniform int uHalfLines;  // n
uniform int uUpAxis;     // 1: y up (grid in the xz-plane), 2: z up (the xy-plane)
uniform vec3 uGridColor;
out vec3 vColor;

void main() {
    int line = gl_VertexID / 2;
    float end = (gl_VertexID % 2 == 0) ? -1.0 : 1.0;
    int perSide = 2 * uHalfLines + 1;
    float reach = float(uHalfLines) * uSpacing;
    vec3 u = vec3(1.0, 0.0, 0.0);
    vec3 v = uUpAxis == 1 ? vec3(0.0, 0.0, 1.0) : vec3(0.0, 1.0, 0.0);
    vec3 p;
    if (line < 2 * perSide) {
        bool alongU = line < perSide;
        float offset = float((alongU ? line : line - perSide) - uHalfLines) * uSpacing;
        p = alongU ? u * end * reach + v * offset : v * end * reach + u * offset;
        vColor = uGridColor;
    } else {
        int axis = line - 2 * perSide;  // 0 x, 1 y, 2 z
        vec3 direction = vec3(axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0);
        p = direction * max(end, 0.0) * reach;
        vColor = vec3(0.1) + 0.8 * direction;  // x red, y green, z blue
    }
    gl_Position = uClipFromWorld * vec4(p, 1.0);
}
