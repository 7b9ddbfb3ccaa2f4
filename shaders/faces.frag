#version 330 core
// The face was shaded per triangle in faces.vert.
flat in vec4 vColor;
out vec4 fragColor;

void main() {
    fragColor = vColor;
}
