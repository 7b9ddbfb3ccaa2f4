#version 330 core
// The benchmark baseline: the least a GL program can do to draw a triangle mesh.
layout(location = 0) in vec3 aPosition;
uniform mat4 uClipFromLocal;

void main() {
    gl_Position = uClipFromLocal * vec4(aPosition, 1.0);
}
