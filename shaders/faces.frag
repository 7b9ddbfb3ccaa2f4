#version 330 core
// The face was shaded per triangle in faces.vert. With NB_SPECULAR a highlight of the
// flat normal is added here, per pixel: Blinn-Phong (uShading 2) or Cook-Torrance with a
// GGX distribution, Smith-Schlick shadowing and Schlick's Fresnel term (uShading 3).
// With NB_DEPTH_PEEL it keeps only fragments in front of the opaque scene and behind the
// layer peeled before (see depth_peel_targets.h).
// With NB_SMOOTH_NORMALS colour and normal are interpolated (see faces.vert).
#ifdef NB_SMOOTH_NORMALS
#define NB_FACE_VARYING smooth
#else
#define NB_FACE_VARYING flat
#endif
NB_FACE_VARYING in vec4 vColor;
out vec4 fragColor;

#ifdef NB_DEPTH_PEEL
uniform sampler2D uOpaqueDepth;
uniform sampler2D uPeeledDepth;
uniform bool uBehindPeeled;  // false for the first layer
#endif

#ifdef NB_SPECULAR
NB_FACE_VARYING in vec3 vNormal;
in vec3 vViewPosition;
uniform vec4 uEyeInView;  // homogeneous; w = 0 for an orthographic projection
uniform vec3 uLightDirections[3];
uniform vec3 uLightColors[3];
uniform int uShading;
uniform vec4 uTint;

const float kPi = 3.14159265;
const float kShininess = 64.0;      // Blinn-Phong exponent
const float kSpecularWeight = 0.6;  // Blinn-Phong highlight strength
const float kRoughness = 0.3;       // Cook-Torrance, perceptual (alpha = roughness^2)
const float kFresnelAtZero = 0.04;  // dielectric

float cookTorrance(float nl, float nv, float nh, float hv) {
    float alpha2 = kRoughness * kRoughness * kRoughness * kRoughness;
    float d = nh * nh * (alpha2 - 1.0) + 1.0;
    float distribution = alpha2 / (kPi * d * d);
    float k = (kRoughness + 1.0) * (kRoughness + 1.0) / 8.0;
    float shadowing = nl / (nl * (1.0 - k) + k) * nv / (nv * (1.0 - k) + k);
    float fresnel = kFresnelAtZero + (1.0 - kFresnelAtZero) * pow(1.0 - hv, 5.0);
    return distribution * shadowing * fresnel / (4.0 * nv);  // times nl / nl
}

vec3 highlight() {
    vec3 n = normalize(vNormal);
    vec3 v = normalize(uEyeInView.xyz - vViewPosition * uEyeInView.w);
    float nv = max(dot(n, v), 1e-4);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 3; ++i) {
        vec3 l = normalize(uLightDirections[i]);
        float nl = dot(n, l);
        if (nl <= 0.0) {
            continue;
        }
        vec3 h = normalize(l + v);
        float nh = max(dot(n, h), 0.0);
        float amount = uShading == 2 ? kSpecularWeight * pow(nh, kShininess)
                                     : cookTorrance(nl, nv, nh, max(dot(h, v), 0.0));
        sum += uLightColors[i] * amount;
    }
    return sum;
}
#endif

void main() {
#ifdef NB_DEPTH_PEEL
    ivec2 texel = ivec2(gl_FragCoord.xy);
    if (gl_FragCoord.z >= texelFetch(uOpaqueDepth, texel, 0).r ||
        (uBehindPeeled && gl_FragCoord.z <= texelFetch(uPeeledDepth, texel, 0).r)) {
        discard;
    }
#endif
#ifdef NB_SPECULAR
    fragColor = vec4(mix(vColor.rgb + highlight(), uTint.rgb, uTint.a), vColor.a);
#else
    fragColor = vColor;
#endif
}
