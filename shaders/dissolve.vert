#version 450
// One triangle over the whole target, from the vertex index alone (no buffers): the dissolve's
// picture (dissolve_pass.cpp).
void main() {
  const vec2 corner = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
