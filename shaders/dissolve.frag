#version 450
// The outgoing shot's pixel, unfiltered (both pictures are the same size). Fixed-function
// blending weighs it against the incoming shot already in the target, by the blend constant:
// in linear light, both images being sRGB.
layout(set = 0, binding = 0) uniform sampler2D outgoing;
layout(location = 0) out vec4 colour;

void main() { colour = vec4(texelFetch(outgoing, ivec2(gl_FragCoord.xy), 0).rgb, 1.0); }
