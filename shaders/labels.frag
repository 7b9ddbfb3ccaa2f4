#version 330 core
in vec2 vTexCoord;
uniform sampler2D uImage;  // the text's coverage in alpha
uniform vec4 uColor;
out vec4 fragColor;

void main() {
    float coverage = texture(uImage, vTexCoord).a * uColor.a;
    if (coverage <= 0.0) {
        discard;  // nothing to blend around the glyphs
    }
    fragColor = vec4(uColor.rgb, coverage);
}
