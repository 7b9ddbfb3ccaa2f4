#version 330 core
// The transform gizmo's handles: three axis lines from the origin (GL_LINES, 6 vertices)
// or their tips (GL_POINTS, 3 vertices), made from gl_VertexID without a vertex buffer.
uniform mat4 uClipFromWorld;
uniform vec3 uOrigin;
uniform float uLength;     // world units
uniform int uHighlight;    // the axis drawn bright (hovered or dragged), -1 none
uniform int uTips;         // 1: one vertex per axis, at its tip
uniform float uTipSizePx;
out vec3 vColor;
flat out int vTip;

void main() {
    int axis = uTips == 1 ? gl_VertexID : gl_VertexID / 2;
    float along = uTips == 1 ? 1.0 : float(gl_VertexID % 2);
    vec3 direction = vec3(axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0);
    vColor = axis == uHighlight ? vec3(1.0, 0.85, 0.1) : direction * 0.75 + vec3(0.15);
    gl_Position = uClipFromWorld * vec4(uOrigin + along * uLength * direction, 1.0);
    gl_PointSize = uTipSizePx;
    vTip = uTips;
}
