#version 330 core
flat in vec4 gColor;
noperspective in float gAlongPx;  // pixels from the edge's first end
uniform float uOpacity;
uniform vec4 uTint;     // highlight: rgb, amount (0 = none)
uniform float uDashPx;  // > 0: dashes and gaps this long
out vec4 fragColor;

void main() {
    if (uDashPx > 0.0 && mod(gAlongPx, 2.0 * uDashPx) >= uDashPx) {
        discard;
    }
    fragColor = vec4(mix(gColor.rgb, uTint.rgb, uTint.a), gColor.a * uOpacity);
}
