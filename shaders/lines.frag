#version 330 core
flat in vec4 gColor;
uniform float uOpacity;
out vec4 fragColor;

void main() {
    fragColor = vec4(gColor.rgb, gColor.a * uOpacity);
}
