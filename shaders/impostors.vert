#version 330 core
// Spheres (vertices) or, with NB_CYLINDER, cylinders (edges): the positions go to the
// geometry shader in view space, which builds a box around each element.
layout(location = 0) in vec3 aPosition;
#ifndef NB_CYLINDER
layout(location = 1) in vec4 aColor;  // normalized RGBA8
layout(location = 2) in float aSize;  // diameter in world units
out vec4 vColor;
out float vSize;
#endif
uniform mat4 uViewFromLocal;
out vec3 vViewPosition;

void main() {
    vViewPosition = (uViewFromLocal * vec4(aPosition, 1.0)).xyz;
#ifndef NB_CYLINDER
    vColor = aColor;
    vSize = aSize;
#endif
}
