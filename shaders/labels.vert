#version 330 core
// A label's rectangle, facing the camera: no vertex attributes, vertex k of a triangle
// strip is corner (k & 1, k >> 1) of the rectangle. A world-sized label is spanned in
// view space from the anchor along the view's x (width) and y (height) axes and
// depth-tested as it is. A pixel-sized one is spanned on the screen from the anchor's
// projection and shows exactly while its anchor does: the anchor, pulled 12 pixels'
// worth towards the eye, is compared with the scene's depth at its pixel (the depth test
// is off for it). Without the scene's depth the whole rectangle is depth-tested at the
// anchor pulled by the rectangle's extent, so the surface it lies on does not cut it.
uniform mat4 uClipFromView;
uniform vec3 uAnchorInView;
uniform vec2 uSizeInView;  // width, height in world units
uniform bool uPixelSized;
uniform vec2 uSizePx;      // width, height in pixels (pixel-sized labels)
uniform vec2 uOffsetPx;    // of the lower-left corner from the anchor (pixel-sized labels)
uniform vec2 uViewportPx;
uniform bool uHasSceneDepth;
uniform sampler2D uSceneDepth;  // the frame's depth so far, one sample per pixel
out vec2 vTexCoord;

const vec4 kOutside = vec4(2.0, 2.0, 2.0, 1.0);

// The window depth of the anchor pulled `pull` view units towards the eye.
float pulledDepth(float pull) {
    vec4 pulled = uClipFromView * vec4(uAnchorInView + vec3(0.0, 0.0, pull), 1.0);
    return pulled.w > 0.0 ? max(pulled.z / pulled.w, -1.0) : -1.0;
}

void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
    vTexCoord = vec2(corner.x, 1.0 - corner.y);  // the image's rows run top to bottom
    if (!uPixelSized) {
        vec3 position = uAnchorInView + vec3(corner * uSizeInView, 0.0);
        gl_Position = uClipFromView * vec4(position, 1.0);
        return;
    }
    vec4 anchor = uClipFromView * vec4(uAnchorInView, 1.0);
    if (anchor.w <= 0.0) {
        gl_Position = kOutside;  // behind the eye
        return;
    }
    vec2 anchorNdc = anchor.xy / anchor.w;
    // View units per pixel at the anchor's depth (w is the distance for a perspective,
    // 1 for an orthographic projection).
    float unitsPerPixel = 2.0 * anchor.w / (uClipFromView[1][1] * uViewportPx.y);
    float depth;
    if (uHasSceneDepth) {
        ivec2 pixel = ivec2(floor((anchorNdc * 0.5 + 0.5) * uViewportPx));
        if (any(lessThan(pixel, ivec2(0))) || any(greaterThanEqual(pixel, ivec2(uViewportPx)))) {
            gl_Position = kOutside;  // the anchor is out of view
            return;
        }
        // The pull (12 pixels' worth) and the margin cover what is drawn at the anchor
        // itself: a vertex's disc or sphere, pulled in front of the faces by 2e-4 in NDC
        // (the margin: 1.25e-4 of window depth; more would let nearby occluders through
        // at a distance, where window depths crowd together).
        depth = pulledDepth(12.0 * unitsPerPixel);
        if (depth * 0.5 + 0.5 > texelFetch(uSceneDepth, pixel, 0).r + 1.25e-4) {
            gl_Position = kOutside;  // something hides the anchor
            return;
        }
    } else {
        depth = pulledDepth(length(abs(uOffsetPx) + uSizePx) * unitsPerPixel);
    }
    vec2 ndc = anchorNdc + (uOffsetPx + corner * uSizePx) * 2.0 / uViewportPx;
    gl_Position = vec4(ndc, depth, 1.0);
}
