#version 330 core
// A label's rectangle, facing the camera: no vertex attributes, vertex k of a triangle
// strip is corner (k & 1, k >> 1) of the rectangle, spanned in view space from the
// anchor along the view's x (width) and y (height) axes.
uniform mat4 uClipFromView;
uniform vec3 uAnchorInView;
uniform vec2 uSizeInView;  // width, height in world units
out vec2 vTexCoord;

void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
    vec3 position = uAnchorInView + vec3(corner * uSizeInView, 0.0);
    vTexCoord = vec2(corner.x, 1.0 - corner.y);  // the image's rows run top to bottom
    gl_Position = uClipFromView * vec4(position, 1.0);
}
