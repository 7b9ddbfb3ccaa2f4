#version 330 core
in vec3 vColor;
flat in int vTip;
uniform int uTipShape;  // 0: squares (translate), 1: discs (scale), 2: rings (rotate)
out vec4 fragColor;

void main() {
    float r = length(gl_PointCoord - vec2(0.5));
    if (vTip == 1 && uTipShape >= 1 && r > 0.5) {
        discard;
    }
    if (vTip == 1 && uTipShape == 2 && r < 0.28) {
        discard;
    }
    fragColor = vec4(vColor, 1.0);
}
