#version 330 core
// Casts the eye ray of the pixel against the sphere (or, with NB_CYLINDER, the capped
// cylinder) of its box, writes the depth of the hit and lights it like faces: three
// directional lights (Lambert) plus a Blinn-Phong highlight.
flat in vec4 gColor;
flat in vec3 gEndA;
flat in vec3 gEndB;
flat in float gRadius;
in vec3 gViewPosition;
uniform mat4 uClipFromView;
uniform vec4 uEyeInView;  // homogeneous; w = 0 for an orthographic projection
uniform vec3 uLightDirections[3];
uniform vec3 uLightColors[3];
uniform vec3 uAmbient;
uniform float uOpacity;
uniform vec4 uTint;  // highlight: rgb, amount (0 = none)
out vec4 fragColor;

const float kShininess = 64.0;
const float kSpecularWeight = 0.4;

// The nearest hit along origin + t * direction, t >= 0; false when the ray misses.
#ifdef NB_CYLINDER
bool hit(vec3 origin, vec3 direction, out float t, out vec3 normal) {
    vec3 ba = gEndB - gEndA;
    vec3 oc = origin - gEndA;
    float baba = dot(ba, ba);
    float bard = dot(ba, direction);
    float baoc = dot(ba, oc);
    float k2 = baba - bard * bard;
    float k1 = baba * dot(oc, direction) - baoc * bard;
    float k0 = baba * dot(oc, oc) - baoc * baoc - gRadius * gRadius * baba;
    if (k2 > 1e-9 * baba) {
        float h = k1 * k1 - k2 * k0;
        if (h < 0.0) {
            return false;
        }
        t = (-k1 - sqrt(h)) / k2;
        float y = baoc + t * bard;
        if (t >= 0.0 && y > 0.0 && y < baba) {
            normal = (oc + t * direction - ba * (y / baba)) / gRadius;
            return true;
        }
    }
    // The caps: the disc at A (facing away from B) or at B.
    if (abs(bard) < 1e-12) {
        return false;
    }
    bool nearA = bard > 0.0;  // the ray runs from A towards B, so it meets A's cap first
    t = ((nearA ? 0.0 : baba) - baoc) / bard;
    vec3 q = oc + t * direction - (nearA ? vec3(0.0) : ba);
    if (t < 0.0 || dot(q, q) > gRadius * gRadius) {
        return false;
    }
    normal = (nearA ? -ba : ba) / sqrt(baba);
    return true;
}
#else
bool hit(vec3 origin, vec3 direction, out float t, out vec3 normal) {
    vec3 oc = origin - gEndA;
    float b = dot(oc, direction);
    float h = b * b - (dot(oc, oc) - gRadius * gRadius);
    if (h < 0.0) {
        return false;
    }
    t = -b - sqrt(h);
    normal = (oc + t * direction) / gRadius;
    return t >= 0.0;
}
#endif

void main() {
    vec3 origin;
    vec3 direction;
    if (uEyeInView.w > 0.0) {
        origin = vec3(0.0);
        direction = normalize(gViewPosition);
    } else {
        // Orthographic: parallel rays, started in front of the box.
        direction = vec3(0.0, 0.0, -1.0);
        origin = gViewPosition - direction * (distance(gEndA, gEndB) + 4.0 * gRadius);
    }
    float t;
    vec3 normal;
    if (!hit(origin, direction, t, normal)) {
        discard;
    }
    vec3 p = origin + t * direction;
    vec4 clip = uClipFromView * vec4(p, 1.0);
    float depth = 0.5 * clip.z / clip.w + 0.5;
    if (depth < 0.0 || depth > 1.0) {
        discard;
    }
    gl_FragDepth = depth;
    normal = normalize(normal);
    vec3 view = -direction;
    vec3 light = uAmbient;
    vec3 highlight = vec3(0.0);
    for (int i = 0; i < 3; ++i) {
        float nl = dot(normal, uLightDirections[i]);
        if (nl <= 0.0) {
            continue;
        }
        light += uLightColors[i] * nl;
        vec3 l = normalize(uLightDirections[i]);
        highlight += uLightColors[i] * kSpecularWeight *
                     pow(max(dot(normal, normalize(l + view)), 0.0), kShininess);
    }
    vec3 color = gColor.rgb * light + highlight;
    fragColor = vec4(mix(color, uTint.rgb, uTint.a), gColor.a * uOpacity);
}
