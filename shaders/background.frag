#version 330 core
// Vertical gradient over the whole image. A tile of a large screenshot knows where it
// sits in the image, so the gradient is continuous across tiles.
uniform vec3 uBottomColor;
uniform vec3 uTopColor;
uniform vec2 uTileOriginPx;
uniform vec2 uImageSizePx;
out vec4 fragColor;

void main() {
    float t = clamp((gl_FragCoord.y + uTileOriginPx.y) / uImageSizePx.y, 0.0, 1.0);
    fragColor = vec4(mix(uBottomColor, uTopColor, t), 1.0);
}
