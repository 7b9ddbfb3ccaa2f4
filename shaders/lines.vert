#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uViewFromLocal;
uniform mat4 uClipFromView;

void main() {
    gl_Position = uClipFromView * (uViewFromLocal * vec4(aPosition, 1.0));
}
