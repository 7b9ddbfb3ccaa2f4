#version 330 core
flat in vec4 gColor;
in vec2 gCorner;
uniform float uOpacity;
uniform vec4 uTint;   // highlight: rgb, amount (0 = none)
uniform bool uSquare; // false: the disc inside the square
out vec4 fragColor;

void main() {
    if (!uSquare && dot(gCorner, gCorner) > 1.0) {
        discard;
    }
    fragColor = vec4(mix(gColor.rgb, uTint.rgb, uTint.a), gColor.a * uOpacity);
}
