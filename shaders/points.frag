#version 330 core
flat in vec4 gColor;
in vec2 gCorner;
uniform float uOpacity;
out vec4 fragColor;

void main() {
    if (dot(gCorner, gCorner) > 1.0) {
        discard;
    }
    fragColor = vec4(gColor.rgb, gColor.a * uOpacity);
}
