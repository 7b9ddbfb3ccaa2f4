#version 330 core
// Faces without an index buffer or per-face vertices: vertex k of the draw is corner k % 3
// of triangle k / 3. It reads its triangle's three vertex slots, their positions and the
// face color from texture buffers, so vertices stay shared between faces in memory, and
// shades the whole face here: the flat normal comes from the three corners, and the
// fragment shader only writes the resulting flat color. Hidden faces (alpha 0) are moved
// outside the view volume, where clipping drops them before any pixel is touched.
// With NB_XYZ_TEXELS a texel holds three values (RGB32UI, RGB32F), else one (R32UI, R32F).
// With NB_SORTED_TRIANGLES the k-th triangle drawn is the one uTriangleOrder names (a
// transparent mesh's triangles back to front). With NB_SPECULAR the fragment shader adds
// a highlight per pixel and applies the tint, so the normal and the view position go there.
// With NB_SMOOTH_NORMALS each corner is lit with its vertex's normal and the colour (and
// the normal) are interpolated across the face instead of constant on it.
#ifdef NB_SMOOTH_NORMALS
#define NB_FACE_VARYING smooth
uniform samplerBuffer uVertexNormals;  // x, y, z per vertex slot, like uPositions
uniform mat3 uNormalFromLocal;         // view from local for normals (inverse transpose)
#else
#define NB_FACE_VARYING flat
#endif
uniform usamplerBuffer uTriangleCorners;  // the vertex slots of each triangle
uniform samplerBuffer uPositions;         // x, y, z per vertex slot
uniform samplerBuffer uTriangleColors;    // RGBA8 per triangle
#ifdef NB_SORTED_TRIANGLES
uniform usamplerBuffer uTriangleOrder;    // triangle slots in drawing order
#endif
uniform mat4 uViewFromLocal;
uniform mat4 uClipFromView;
uniform vec4 uEyeInView;           // homogeneous; w = 0 for an orthographic projection
uniform vec3 uLightDirections[3];  // view space, pointing towards the light
uniform vec3 uLightColors[3];
uniform vec3 uAmbient;
uniform float uOpacity;            // 1 - the mesh's transparency
uniform vec4 uTint;                // highlight: rgb, amount (0 = none)
uniform int uShading;              // 0 unlit (the face color as is), else Lambert (+ specular)
NB_FACE_VARYING out vec4 vColor;
#ifdef NB_SPECULAR
NB_FACE_VARYING out vec3 vNormal;  // view space, turned towards the eye
out vec3 vViewPosition;
#endif

vec3 fetchXyz(samplerBuffer values, int slot) {
#ifdef NB_XYZ_TEXELS
    return texelFetch(values, slot).xyz;
#else
    return vec3(texelFetch(values, 3 * slot).r, texelFetch(values, 3 * slot + 1).r,
                texelFetch(values, 3 * slot + 2).r);
#endif
}

vec3 viewPosition(int slot) {
    return (uViewFromLocal * vec4(fetchXyz(uPositions, slot), 1.0)).xyz;
}

ivec3 cornerSlots(int triangle) {
#ifdef NB_XYZ_TEXELS
    return ivec3(texelFetch(uTriangleCorners, triangle).xyz);
#else
    return ivec3(texelFetch(uTriangleCorners, 3 * triangle).r,
                 texelFetch(uTriangleCorners, 3 * triangle + 1).r,
                 texelFetch(uTriangleCorners, 3 * triangle + 2).r);
#endif
}

void main() {
    int drawn = gl_VertexID / 3;
    int corner = gl_VertexID - 3 * drawn;
#ifdef NB_SORTED_TRIANGLES
    int triangle = int(texelFetch(uTriangleOrder, drawn).r);
#else
    int triangle = drawn;
#endif
    vec4 base = texelFetch(uTriangleColors, triangle);
    ivec3 slots = cornerSlots(triangle);
    vec3 p0 = viewPosition(slots.x);
    vec3 p1 = viewPosition(slots.y);
    vec3 p2 = viewPosition(slots.z);
    vec3 own = corner == 0 ? p0 : (corner == 1 ? p1 : p2);
    gl_Position = uClipFromView * vec4(own, 1.0);
    if (base.a <= 0.0) {
        gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    }
    vec3 color = base.rgb;
    // Turned towards the eye, so both sides of a face are lit alike.
    vec3 normal = normalize(cross(p1 - p0, p2 - p0));
    bool turned = dot(normal, uEyeInView.xyz - own * uEyeInView.w) < 0.0;
    if (turned) {
        normal = -normal;
    }
#ifdef NB_SMOOTH_NORMALS
    // Turned with its face; a vertex whose faces cancel out keeps the face's normal.
    int ownSlot = corner == 0 ? slots.x : (corner == 1 ? slots.y : slots.z);
    vec3 vertexNormal = uNormalFromLocal * fetchXyz(uVertexNormals, ownSlot);
    if (dot(vertexNormal, vertexNormal) > 1e-24) {
        normal = normalize(turned ? -vertexNormal : vertexNormal);
    }
#endif
    if (uShading != 0) {
        vec3 light = uAmbient;
        for (int i = 0; i < 3; ++i) {
            light += uLightColors[i] * max(dot(normal, uLightDirections[i]), 0.0);
        }
        color *= light;
    }
#ifdef NB_SPECULAR
    vNormal = normal;
    vViewPosition = own;
    vColor = vec4(color, base.a * uOpacity);
#else
    vColor = vec4(mix(color, uTint.rgb, uTint.a), base.a * uOpacity);
#endif
}
