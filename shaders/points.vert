#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColor;  // normalized RGBA8
layout(location = 2) in float aSize;  // diameter in pixels
uniform mat4 uViewFromLocal;
uniform mat4 uClipFromView;
out vec4 vColor;
out float vSize;

void main() {
    gl_Position = uClipFromView * (uViewFromLocal * vec4(aPosition, 1.0));
    vColor = aColor;
    vSize = aSize;
}
