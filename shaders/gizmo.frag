#version 330 core
in vec3 vColor;
flat in int vTip;
uniform int uRoundTips;  // 1: the tips are discs (scale), else squares (translate)
out vec4 fragColor;

void main() {
    if (vTip == 1 && uRoundTips == 1 && length(gl_PointCoord - vec2(0.5)) > 0.5) {
        discard;
    }
    fragColor = vec4(vColor, 1.0);
}
