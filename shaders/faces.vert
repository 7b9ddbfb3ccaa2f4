#version 330 core
// Faces: indexed triangles sharing the mesh's vertex positions (no de-indexing).
layout(location = 0) in vec3 aPosition;
uniform mat4 uViewFromLocal;
uniform mat4 uClipFromView;
out vec3 vViewPosition;

void main() {
    vec4 viewPosition = uViewFromLocal * vec4(aPosition, 1.0);
    vViewPosition = viewPosition.xyz;
    gl_Position = uClipFromView * viewPosition;
}
