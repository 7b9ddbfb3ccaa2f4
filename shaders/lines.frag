#version 330 core
flat in vec4 gColor;
uniform float uOpacity;
uniform vec4 uTint;                // highlight: rgb, amount (0 = none)
out vec4 fragColor;

void main() {
    fragColor = vec4(mix(gColor.rgb, uTint.rgb, uTint.a), gColor.a * uOpacity);
}
