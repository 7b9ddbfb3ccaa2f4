#version 330 core
in vec2 vTexCoord;
uniform sampler2D uImage;  // coverage in alpha; rgb 1 on the glyphs, 0 on their halo
uniform vec4 uColor;
uniform vec3 uHaloColor;
out vec4 fragColor;

void main() {
    vec4 texel = texture(uImage, vTexCoord);
    float coverage = texel.a * uColor.a;
    if (coverage <= 0.0) {
        discard;  // nothing to blend around the glyphs
    }
    fragColor = vec4(mix(uHaloColor, uColor.rgb, texel.r), coverage);
}
